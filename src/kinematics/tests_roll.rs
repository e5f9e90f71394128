//! The anti-roll bar and the axle in roll against closed forms and second
//! methods (docs/kinematics.md §7): a vertical drop link on a lever arm of
//! the parallelogram (dβ/dz = f/a, K_bar = k·(2·f·y_W/a)²), finite
//! differences of the bar's angle along bump and roll sweeps, the springs'
//! roll stiffness as the second difference of their energy over the exact
//! roll, virtual work of the drop links against the bar's energy, and the
//! solid bar's G·J/L against a numerical polar moment.

use super::anti_roll_bar::{AntiRollBar, BarLinkage};
use super::axle_roll::{RollInputs, axle_roll, bar_roll, solid_bar_rate_n_m_per_rad};
use super::corner::{Corner, Part, Point};
use super::curves;
use super::solver::{Input, Linkage, State};
use super::sweep::sweep;
use super::tests::{car, parallelogram};

const K_BAR: f64 = 500.0 / (std::f64::consts::PI / 180.0); // 500 N·m/deg

/// A vertical drop link at fraction `f` of the parallelogram's lower arm
/// (radius 0.4·f from its pivot axis), the bar arm horizontal, `a` long,
/// pointing rearward from the bearing.
fn bar_on_parallelogram(f: f64, a: f64) -> AntiRollBar {
    let y = 0.3 + 0.4 * f;
    AntiRollBar {
        pivot: Point::new(-0.1 + a, 0.25, 0.45),
        arm_end: Point::new(-0.1, y, 0.45),
        link_lower: Point::new(-0.1, y, 0.2),
        link_on: Part::LowerArm,
        rate_n_m_per_rad: K_BAR,
    }
}

fn inputs() -> RollInputs {
    RollInputs {
        wheel_rate_n_per_m: 30e3,
        tire_rate_n_per_m: 230e3,
        mass_kg: 1500.0,
        gravity_m_s2: 9.81,
        cg_height_m: 0.55,
    }
}

/// The 3-D corner of the kinematics tests with a bar whose link sits on `on`.
fn car_with_bar(on: Part) -> (Corner, AntiRollBar) {
    let c3 = car();
    let lower = match on {
        Part::LowerArm => Point::new(-0.06, 0.60, 0.15),
        Part::UpperArm => Point::new(-0.05, 0.58, 0.52),
        Part::Upright => Point::new(-0.08, 0.66, 0.30),
    };
    let bar = AntiRollBar {
        pivot: Point::new(0.10, 0.30, 0.33),
        arm_end: Point::new(-0.12, 0.62, 0.36),
        link_lower: lower,
        link_on: on,
        rate_n_m_per_rad: K_BAR,
    };
    (c3, bar)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn a_vertical_drop_link_on_a_lever_arm_gives_the_closed_form_roll_stiffness() {
    for (f, a) in [(0.5, 0.2), (0.75, 0.15), (0.3, 0.25)] {
        let c = parallelogram(0.5);
        let bar = bar_on_parallelogram(f, a);
        let r = axle_roll(&c, &bar, &inputs(), Some(0.0)).unwrap();
        let y_w = c.wheel_center.y;
        // the upright translates: the link's lower end rises f per unit wheel travel
        assert!((r.drop_link_motion_ratio - f).abs() < 1e-12, "{r:?}");
        assert!(
            (r.bar_motion_ratio_rad_per_m - f / a).abs() < 1e-10,
            "{r:?}"
        );
        assert!((r.bar_lever_m - a).abs() < 1e-12);
        // K_bar = k·(2·f·y_W/a)², Milliken's k_wheel·t²/2 with the bar's
        // anti-phase wheel rate 2·k·(f/a)² and t = 2·y_W
        let closed = K_BAR * (2.0 * f * y_w / a).powi(2);
        assert!(
            rel(r.bar_n_m_per_rad, closed) < 1e-10,
            "{} {closed}",
            r.bar_n_m_per_rad
        );
        assert!(rel(r.bar_wheel_rate_n_per_m * 2.0 * y_w * y_w, closed) < 1e-10);
        // springs: k_w·t²/2; tyres in series
        assert!(rel(r.springs_n_m_per_rad, 30e3 * (2.0 * y_w).powi(2) / 2.0) < 1e-12);
        let t = 2.0 * c.contact_patch().y;
        let kt = 230e3 * t * t / 2.0;
        let ks = r.springs_n_m_per_rad + r.bar_n_m_per_rad;
        assert!(rel(r.axle_n_m_per_rad, 1.0 / (1.0 / ks + 1.0 / kt)) < 1e-12);
        // the drop link at 1°: twist 2·(f/a)·y_W·φ, force k·twist/a, in tension
        // on the rising (left) side; the exact pose differs at O(β²), the
        // arm turning by up to 4° here (the lever a·cos β)
        let phi = 1f64.to_radians();
        let twist = 2.0 * f / a * y_w * phi;
        assert!(rel(-r.twist_at_1deg_rad, twist) < 1e-3, "{r:?}");
        let arm = r.twist_at_1deg_rad / 2.0;
        assert!(
            rel(r.drop_link_force_at_1deg_n, K_BAR * twist / a) < arm * arm,
            "{r:?}"
        );
        assert!(r.drop_link_force_at_1deg_n > 0.0);
    }
}

#[test]
fn the_bar_motion_ratio_equals_the_finite_difference_of_its_angle_on_every_part() {
    for on in [Part::LowerArm, Part::UpperArm, Part::Upright] {
        let (c, bar) = car_with_bar(on);
        let r = axle_roll(&c, &bar, &inputs(), Some(0.05)).unwrap();
        let linkage = Linkage::new(&c);
        let b = BarLinkage::new(&bar).unwrap();
        let h = 1e-5;
        let bump = |z| Input {
            travel_m: z,
            ..Input::default()
        };
        let st = sweep(&linkage, &[h, -h], bump).unwrap();
        let (p, m) = (
            b.pose(&linkage, &st[0]).unwrap(),
            b.pose(&linkage, &st[1]).unwrap(),
        );
        let fd = (p.angle_rad - m.angle_rad) / (2.0 * h);
        assert!(
            rel(r.bar_motion_ratio_rad_per_m, fd) < 1e-7,
            "{on:?}: {} vs {fd}",
            r.bar_motion_ratio_rad_per_m
        );
        // the drop link's travel: the arm end's motion along the link (it is rigid)
        let design = b.pose(&linkage, &State::design()).unwrap();
        let e = design.link_axis();
        let fd_link = e.dot(&(p.link_lower - m.link_lower)) / (2.0 * h);
        assert!(rel(r.drop_link_motion_ratio, fd_link) < 1e-7, "{on:?}");
        let fd_arm = e.dot(&(p.arm_end - m.arm_end)) / (2.0 * h);
        assert!(rel(r.drop_link_motion_ratio, fd_arm) < 1e-7, "{on:?}");
        // the link keeps its length
        for pose in [p, m] {
            let l = (pose.arm_end - pose.link_lower).norm();
            assert!((l - b.link_length_m()).abs() < 1e-12);
        }
    }
}

#[test]
fn the_bar_roll_stiffness_equals_the_second_difference_of_its_energy_over_the_exact_roll() {
    for on in [Part::LowerArm, Part::UpperArm, Part::Upright] {
        let (c, bar) = car_with_bar(on);
        let r = axle_roll(&c, &bar, &inputs(), Some(0.05)).unwrap();
        let h = 1e-4;
        let pts = bar_roll(&c, &bar, &[-h, 0.0, h]).unwrap();
        let u: Vec<f64> = pts
            .iter()
            .map(|p| 0.5 * K_BAR * p.twist_rad * p.twist_rad)
            .collect();
        let fd = (u[0] - 2.0 * u[1] + u[2]) / (h * h);
        assert!(
            rel(r.bar_n_m_per_rad, fd) < 1e-5,
            "{on:?}: {} vs {fd}",
            r.bar_n_m_per_rad
        );
        assert_eq!(pts[1].twist_rad, 0.0);
    }
}

#[test]
fn the_springs_roll_stiffness_equals_the_second_difference_of_their_energy() {
    let (c, bar) = car_with_bar(Part::LowerArm);
    let linkage = Linkage::new(&c);
    let mr = linkage
        .motion_ratios(&State::design(), &Input::default())
        .unwrap()
        .0;
    let k = 40e3; // coil rate
    let rates = RollInputs {
        wheel_rate_n_per_m: k * mr * mr,
        ..inputs()
    };
    let r = axle_roll(&c, &bar, &rates, Some(0.05)).unwrap();
    let h = 1e-4;
    let roll = curves::roll(&c, &[-h, 0.0, h]).unwrap();
    let l0 = roll[1].left.spring_length_m;
    let u: Vec<f64> = roll
        .iter()
        .map(|p| {
            let (dl, dr) = (p.left.spring_length_m - l0, p.right.spring_length_m - l0);
            0.5 * k * (dl * dl + dr * dr)
        })
        .collect();
    let fd = (u[0] - 2.0 * u[1] + u[2]) / (h * h);
    assert!(
        rel(r.springs_n_m_per_rad, fd) < 1e-5,
        "{} vs {fd}",
        r.springs_n_m_per_rad
    );
}

#[test]
fn virtual_work_the_drop_links_power_is_the_rate_of_the_bars_energy() {
    for on in [Part::LowerArm, Part::UpperArm, Part::Upright] {
        let (c, bar) = car_with_bar(on);
        let linkage = Linkage::new(&c);
        let b = BarLinkage::new(&bar).unwrap();
        let phi = 2f64.to_radians();
        let h = 1e-6;
        let pts = bar_roll(&c, &bar, &[phi - h, phi, phi + h]).unwrap();
        let du = 0.5 * K_BAR * (pts[2].twist_rad.powi(2) - pts[0].twist_rad.powi(2)) / (2.0 * h);
        // each side: link force (tension +) × its lower end's speed along the link
        let roll = |x| Input {
            roll_rad: x,
            ..Input::default()
        };
        let side = |psi: f64| {
            let st = sweep(&linkage, &[psi], roll).unwrap()[0];
            let pose = b.pose(&linkage, &st).unwrap();
            let dx = linkage.roll_tangent(&st, &roll(psi)).unwrap();
            let (_, travel) = b.rates(&linkage, &st, &pose, &dx);
            (pose, travel)
        };
        let (left, left_rate) = side(phi);
        let (right, right_rate) = side(-phi);
        let twist = left.angle_rad - right.angle_rad;
        let power = b.link_force_n(&left, twist) * left_rate
            // the right side runs at −φ, its own twist the opposite
            - b.link_force_n(&right, -twist) * right_rate;
        assert!(rel(-power, du) < 1e-6, "{on:?}: {power} vs {du}");
        assert!(rel(pts[1].drop_link_force_n, b.link_force_n(&left, twist)) < 1e-12);
    }
}

#[test]
fn the_solid_bar_rate_is_g_j_over_l_with_the_polar_moment_of_the_disc() {
    // J by summing thin rings 2π r³ dr (midpoint rule) against π d⁴/32
    let (d, g, l) = (0.022, 79.3e9, 0.9);
    let n = 20_000;
    let dr = d / 2.0 / n as f64;
    let j: f64 = (0..n)
        .map(|i| {
            let r = (i as f64 + 0.5) * dr;
            std::f64::consts::TAU * r.powi(3) * dr
        })
        .sum();
    assert!(rel(solid_bar_rate_n_m_per_rad(d, g, l), g * j / l) < 1e-8);
}

#[test]
fn a_bar_geometry_that_cannot_work_is_named() {
    let mut bar = bar_on_parallelogram(0.5, 0.2);
    bar.arm_end = Point::new(bar.pivot.x, 0.5, bar.pivot.z);
    assert_eq!(BarLinkage::new(&bar).unwrap_err().point, "bar_arm_end");
    let mut bar = bar_on_parallelogram(0.5, 0.2);
    bar.link_lower = bar.arm_end;
    assert_eq!(BarLinkage::new(&bar).unwrap_err().point, "drop_link_lower");
    // the link along the arm: over centre
    let mut bar = bar_on_parallelogram(0.5, 0.2);
    bar.link_lower = bar.arm_end + (bar.arm_end - bar.pivot).normalize() * 0.2;
    let e = BarLinkage::new(&bar).unwrap_err();
    assert!(e.problem.contains("over centre"), "{e:?}");
    let mut bar = bar_on_parallelogram(0.5, 0.2);
    bar.pivot.y = -0.1;
    assert_eq!(BarLinkage::new(&bar).unwrap_err().point, "bar_pivot");
    // out of reach: the link end far below the arm
    let b = BarLinkage::new(&bar_on_parallelogram(0.5, 0.2)).unwrap();
    let e = b.angle(&Point::new(-0.1, 0.5, -1.0)).unwrap_err();
    assert!(e.contains("cannot reach"), "{e}");
}

#[test]
fn the_roll_gradient_balances_the_roll_moment_of_the_displaced_cg() {
    let c = parallelogram(0.5);
    let r = axle_roll(&c, &bar_on_parallelogram(0.5, 0.2), &inputs(), Some(0.08)).unwrap();
    // 2K·φ = W·h₁·(1 g + φ): fixed-point iteration of the moment balance
    let (w, h1) = (1500.0 * 9.81, 0.55 - 0.08);
    let mut phi = 0.0;
    for _ in 0..200 {
        phi = w * h1 * (1.0 + phi) / (2.0 * r.axle_n_m_per_rad);
    }
    assert!(rel(r.roll_gradient_rad_per_g, phi) < 1e-12, "{r:?}");
    assert!(
        axle_roll(&c, &bar_on_parallelogram(0.5, 0.2), &inputs(), None)
            .unwrap()
            .roll_gradient_rad_per_g
            .is_nan()
    );
}
