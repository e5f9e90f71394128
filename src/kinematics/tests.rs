//! The kinematics against closed forms (docs/kinematics.md §6): the
//! parallelogram, the planar short/long-arm linkage, the spring at a
//! fraction of a horizontal arm, virtual work, finite differences of the
//! Jacobian and of the motion ratio, constraint lengths along a sweep, and
//! left/right mirror symmetry.

use super::corner::{Corner, Point, SpringArm, check, mirror};
use super::curves::{self, Context};
use super::design::design;
use super::solver::{Input, Linkage, State, Vector5};
use super::sweep::sweep;

fn p(x: f64, y: f64, z: f64) -> Point {
    Point::new(x, y, z)
}

/// Equal, parallel arms of length 0.4 m about x-axes, a tie rod parallel to
/// them: the upright translates. Spring vertical at `f` along the lower arm
/// (motion ratio f). Also the multibody tests' parallelogram.
pub(crate) fn parallelogram(f: f64) -> Corner {
    Corner {
        lca_front: p(0.15, 0.3, 0.2),
        lca_rear: p(-0.15, 0.3, 0.2),
        lca_outer: p(0.0, 0.7, 0.2),
        uca_front: p(0.15, 0.3, 0.5),
        uca_rear: p(-0.15, 0.3, 0.5),
        uca_outer: p(0.0, 0.7, 0.5),
        tierod_inner: p(-0.15, 0.3, 0.35),
        tierod_outer: p(-0.15, 0.7, 0.35),
        spring_lower: p(0.0, 0.3 + 0.4 * f, 0.2),
        spring_upper: p(0.0, 0.3 + 0.4 * f, 0.6),
        damper_lower: p(0.05, 0.3 + 0.4 * f, 0.2),
        damper_upper: p(0.05, 0.3 + 0.4 * f, 0.6),
        spring_arm: SpringArm::Lower,
        rocker: None,
        wheel_center: p(0.0, 0.8, 0.3),
        spindle_inner: p(0.0, 0.7, 0.3),
        tire_radius_m: 0.3,
        tire_width_m: 0.2,
    }
}

/// A planar short/long-arm linkage (pivot axes along x), zero camber, the
/// tie rod along x on a lateral steering arm (so the design velocity is planar).
fn sla() -> Corner {
    Corner {
        lca_front: p(0.2, 0.25, 0.15),
        lca_rear: p(-0.2, 0.25, 0.15),
        lca_outer: p(0.0, 0.72, 0.12),
        uca_front: p(0.2, 0.40, 0.50),
        uca_rear: p(-0.2, 0.40, 0.50),
        uca_outer: p(0.0, 0.66, 0.45),
        tierod_inner: p(-0.25, 0.55, 0.28),
        tierod_outer: p(0.0, 0.55, 0.28),
        spring_lower: p(0.0, 0.55, 0.14),
        spring_upper: p(0.02, 0.50, 0.65),
        damper_lower: p(0.03, 0.60, 0.13),
        damper_upper: p(0.05, 0.52, 0.66),
        spring_arm: SpringArm::Lower,
        rocker: None,
        wheel_center: p(0.0, 0.80, 0.31),
        spindle_inner: p(0.0, 0.70, 0.31),
        tire_radius_m: 0.31,
        tire_width_m: 0.2,
    }
}

/// A 3-D corner: inclined, swept pivot axes, caster, KPI, a tie rod ahead
/// of the axle, spring on the lower arm.
pub(crate) fn car() -> Corner {
    Corner {
        lca_front: p(0.20, 0.36, 0.17),
        lca_rear: p(-0.18, 0.38, 0.19),
        lca_outer: p(0.005, 0.73, 0.13),
        uca_front: p(0.10, 0.45, 0.52),
        uca_rear: p(-0.14, 0.47, 0.54),
        uca_outer: p(-0.02, 0.67, 0.50),
        tierod_inner: p(0.13, 0.38, 0.20),
        tierod_outer: p(0.14, 0.70, 0.17),
        spring_lower: p(0.0, 0.56, 0.15),
        spring_upper: p(0.0, 0.53, 0.62),
        damper_lower: p(0.0, 0.58, 0.15),
        damper_upper: p(-0.01, 0.55, 0.64),
        spring_arm: SpringArm::Lower,
        rocker: None,
        wheel_center: p(0.0, 0.78, 0.31),
        spindle_inner: p(0.0, 0.70, 0.312),
        tire_radius_m: 0.31,
        tire_width_m: 0.215,
    }
}

fn bump_input(z: f64) -> Input {
    Input {
        travel_m: z,
        ..Input::default()
    }
}

#[test]
fn the_test_corners_pass_the_geometry_checks() {
    for c in [parallelogram(0.5), sla(), car()] {
        check(&c).unwrap();
        design(&c).unwrap();
    }
}

#[test]
fn parallelogram_keeps_camber_and_moves_half_track_by_l_one_minus_cos() {
    let c = parallelogram(0.5);
    let travel: Vec<f64> = (-8..=8).map(|i| i as f64 * 0.01).collect();
    let ctx = Context {
        spring_rate_n_per_m: 1e5,
        wheelbase_m: 2.7,
        cg_height_m: 0.55,
        front_brake_fraction: 0.7,
    };
    let points = curves::bump(&c, &ctx, &travel).unwrap();
    for pt in &points {
        let theta = (pt.travel_m / 0.4).asin();
        let m = &pt.metrics;
        assert!(m.camber_rad.abs() < 1e-12, "camber {}", m.camber_rad);
        assert!(m.toe_rad.abs() < 1e-12, "toe {}", m.toe_rad);
        let closed = -0.4 * (1.0 - theta.cos());
        assert!((pt.half_track_change_m - closed).abs() < 1e-12);
        // parallel arms: the instant centre is at infinity, the roll centre on the ground line along the arms
        if pt.travel_m == 0.0 {
            assert!(m.fv_instant_centre.is_none());
            assert!(m.swing_arm_m().is_infinite());
        }
    }
}

#[test]
fn vertical_spring_at_fraction_f_of_a_horizontal_arm_has_motion_ratio_f() {
    for f in [0.3, 0.5, 0.8] {
        let d = design(&parallelogram(f)).unwrap();
        assert!(
            (d.spring_motion_ratio - f).abs() < 1e-12,
            "{f}: {}",
            d.spring_motion_ratio
        );
        assert!((d.damper_motion_ratio - f).abs() < 1e-12);
    }
}

#[test]
fn virtual_work_spring_force_times_motion_ratio_is_the_wheel_force() {
    // Planar SLA at a point off design: the energy E(z) = ½k(L − L₀)², its
    // central difference dE/dz from exact poses is the vertical wheel force;
    // it must equal F_spring·MR with the analytic motion ratio.
    let c = sla();
    let link = Linkage::new(&c);
    let (k, free) = (8.0e4, 0.60);
    let length = |z: f64| {
        let s = sweep(&link, &[z], bump_input).unwrap()[0];
        let pose = link.pose(&s, &bump_input(z));
        (c.spring_upper - pose.spring_lower).norm()
    };
    for z in [-0.04, 0.0, 0.03] {
        let h = 1e-5;
        let energy = |z| 0.5 * k * (length(z) - free).powi(2);
        // the upward wheel force that holds the spring: F·δz = δE
        let wheel_force = (energy(z + h) - energy(z - h)) / (2.0 * h);
        let s = sweep(&link, &[z], bump_input).unwrap()[0];
        let (mr, _) = link.motion_ratios(&s, &bump_input(z)).unwrap();
        let spring_force = k * (free - length(z));
        assert!(
            (spring_force * mr - wheel_force).abs() < 1e-6 * spring_force.abs(),
            "z {z}: {} vs {wheel_force}",
            spring_force * mr
        );
    }
}

#[test]
fn planar_sla_camber_gain_is_minus_one_over_the_swing_arm_and_the_roll_centre_is_on_the_line() {
    let c = sla();
    let d = design(&c).unwrap();
    // the front-view instant centre by hand: the two arm lines (pivot → ball joint)
    let line = |a: Point, b: Point| (a.y, a.z, b.y - a.y, b.z - a.z);
    let (y1, z1, dy1, dz1) = line(c.lca_front, c.lca_outer);
    let (y2, z2, dy2, dz2) = line(c.uca_front, c.uca_outer);
    // y1 + s·dy1 = y2 + t·dy2, z1 + s·dz1 = z2 + t·dz2
    let det = dy1 * -dz2 + dy2 * dz1;
    let s = ((y2 - y1) * -dz2 + dy2 * (z2 - z1)) / det;
    let (yic, zic) = (y1 + s * dy1, z1 + s * dz1);
    let ic = d.metrics.fv_instant_centre.unwrap();
    assert!((ic[0] - yic).abs() < 1e-12 && (ic[1] - zic).abs() < 1e-12);
    let cp = c.contact_patch();
    let swing_arm = cp.y - yic;
    assert!((d.camber_gain_rad_per_m - -1.0 / swing_arm).abs() < 1e-12 * (1.0 / swing_arm).abs());
    // the roll centre: the line from the contact patch (y_c, 0) through the IC, at y = 0, above the road
    let rc = (0.0 - cp.y) * (zic - cp.z) / (yic - cp.y);
    assert!((d.roll_centre_height_m().unwrap() - rc).abs() < 1e-12);
    // a planar linkage has no bump steer
    assert!(d.bump_steer_rad_per_m.abs() < 1e-12);
}

#[test]
fn analytic_jacobian_equals_finite_differences() {
    for c in [sla(), car()] {
        let link = Linkage::new(&c);
        let input = Input {
            travel_m: 0.03,
            roll_rad: 0.02,
            rack_m: 0.01,
        };
        let st = sweep(&link, &[1.0], |s| Input {
            travel_m: 0.03 * s,
            roll_rad: 0.02 * s,
            rack_m: 0.01 * s,
        })
        .unwrap()[0];
        let (_, j) = link.residual_and_jacobian(&st, &input);
        let h = 1e-6;
        for k in 0..5 {
            let mut e = Vector5::zeros();
            e[k] = h;
            let plus = link.residual(&st.step(&e), &input);
            let minus = link.residual(&st.step(&-e), &input);
            let fd = (plus - minus) / (2.0 * h);
            for i in 0..5 {
                assert!(
                    (fd[i] - j[(i, k)]).abs() < 1e-8,
                    "J[{i},{k}] {} vs {}",
                    j[(i, k)],
                    fd[i]
                );
            }
        }
    }
}

#[test]
fn motion_ratio_equals_the_finite_difference_of_spring_length() {
    let c = car();
    let link = Linkage::new(&c);
    let h = 1e-5;
    let states = sweep(&link, &[-h, 0.0, h, 0.05 - h, 0.05, 0.05 + h], bump_input).unwrap();
    let len = |i: usize, z: f64| {
        let pose = link.pose(&states[i], &bump_input(z));
        (c.spring_upper - pose.spring_lower).norm()
    };
    for (mid, z) in [(1, 0.0), (4, 0.05)] {
        let fd = -(len(mid + 1, z + h) - len(mid - 1, z - h)) / (2.0 * h);
        let (mr, _) = link.motion_ratios(&states[mid], &bump_input(z)).unwrap();
        assert!((mr - fd).abs() < 1e-8, "{mr} vs {fd}");
    }
}

#[test]
fn every_constraint_length_is_kept_along_sweeps_to_1e_12_m() {
    let c = car();
    let link = Linkage::new(&c);
    let d0 = State::design();
    let base = link.pose(&d0, &Input::default());
    let lengths = |pose: &super::solver::Pose| {
        [
            (pose.lca_outer - c.lca_front).norm(),
            (pose.lca_outer - c.lca_rear).norm(),
            (pose.uca_outer - c.uca_front).norm(),
            (pose.uca_outer - c.uca_rear).norm(),
            (pose.uca_outer - pose.lca_outer).norm(),
            (pose.tierod_outer - pose.tierod_inner).norm(),
            (pose.wheel_center - pose.lca_outer).norm(),
            (pose.wheel_center - pose.uca_outer).norm(),
            (pose.wheel_center - pose.tierod_outer).norm(),
            (pose.spindle_inner - pose.tierod_outer).norm(),
            (pose.spring_lower - c.lca_front).norm(),
            (pose.spring_lower - c.lca_rear).norm(),
        ]
    };
    let want = lengths(&base);
    let travel: Vec<f64> = (-40..=40).map(|i| i as f64 * 2e-3).collect();
    for (values, make) in [
        (travel.clone(), bump_input as fn(f64) -> Input),
        (
            travel.iter().map(|t| t * 0.5).collect(),
            (|r| Input {
                roll_rad: r,
                ..Input::default()
            }) as fn(f64) -> Input,
        ),
        (
            travel.iter().map(|t| t * 0.5).collect(),
            (|r| Input {
                rack_m: r,
                ..Input::default()
            }) as fn(f64) -> Input,
        ),
    ] {
        let states = sweep(&link, &values, make).unwrap();
        for (st, &v) in states.iter().zip(&values) {
            let got = lengths(&link.pose(st, &make(v)));
            for (g, w) in got.iter().zip(&want) {
                assert!((g - w).abs() < 1e-12, "{g} vs {w} at {v}");
            }
            // and the driven wheel-centre height is met
            assert!(link.residual(st, &make(v)).amax() <= 1e-12);
        }
    }
}

#[test]
fn the_right_corner_is_the_mirror_of_the_left() {
    let left = car();
    let m = |q: &Point| mirror(q);
    let right = Corner {
        lca_front: m(&left.lca_front),
        lca_rear: m(&left.lca_rear),
        lca_outer: m(&left.lca_outer),
        uca_front: m(&left.uca_front),
        uca_rear: m(&left.uca_rear),
        uca_outer: m(&left.uca_outer),
        tierod_inner: m(&left.tierod_inner),
        tierod_outer: m(&left.tierod_outer),
        spring_lower: m(&left.spring_lower),
        spring_upper: m(&left.spring_upper),
        damper_lower: m(&left.damper_lower),
        damper_upper: m(&left.damper_upper),
        wheel_center: m(&left.wheel_center),
        spindle_inner: m(&left.spindle_inner),
        ..left
    };
    let (l, r) = (Linkage::new(&left), Linkage::new(&right));
    let travel = [-0.06, -0.02, 0.0, 0.03, 0.07];
    let sl = sweep(&l, &travel, bump_input).unwrap();
    let sr = sweep(&r, &travel, bump_input).unwrap();
    for ((a, b), &z) in sl.iter().zip(&sr).zip(&travel) {
        let (pa, pb) = (l.pose(a, &bump_input(z)), r.pose(b, &bump_input(z)));
        for (u, v) in [
            (pa.wheel_center, pb.wheel_center),
            (pa.uca_outer, pb.uca_outer),
            (pa.tierod_outer, pb.tierod_outer),
            (pa.spindle_inner, pb.spindle_inner),
            (pa.spring_lower, pb.spring_lower),
        ] {
            assert!((mirror(&u) - v).norm() < 1e-12);
        }
        let (ma, mb) = (
            l.motion_ratios(a, &bump_input(z)).unwrap(),
            r.motion_ratios(b, &bump_input(z)).unwrap(),
        );
        assert!((ma.0 - mb.0).abs() < 1e-12);
    }
}

#[test]
fn a_travel_beyond_reach_is_an_error_naming_how_far_it_got() {
    let c = parallelogram(0.5);
    let link = Linkage::new(&c);
    // the ball joint is 0.4 m from its axis: the wheel cannot rise more than 0.4 m
    let e = sweep(&link, &[0.1, 0.5], bump_input).unwrap_err();
    assert_eq!(e.target, 0.5);
    assert!(e.reached > 0.39 && e.reached < 0.5, "{e:?}");
    assert!(e.reason.contains("over centre"), "{}", e.reason);
}

#[test]
fn a_static_3d_corner_reports_its_caster_kpi_and_trail_by_their_definitions() {
    let c = car();
    let d = design(&c).unwrap();
    let k = (c.uca_outer - c.lca_outer).normalize();
    // caster: side-view lean of the axis top rearward; KPI: front-view lean inboard
    assert!((d.metrics.caster_rad - (-k.x / k.z).atan()).abs() < 1e-12);
    assert!((d.metrics.kingpin_rad - (-k.y / k.z).atan()).abs() < 1e-12);
    // the steering axis meets the ground (z of the contact patch) at
    let cp = c.contact_patch();
    let t = (cp.z - c.lca_outer.z) / k.z;
    let g = c.lca_outer + k * t;
    let s = c.spin_axis();
    let lat = Point::new(s.x, s.y, 0.0).normalize();
    let heading = Point::new(lat.y, -lat.x, 0.0);
    assert!((d.metrics.scrub_radius_m - (cp - g).dot(&lat)).abs() < 1e-12);
    assert!((d.metrics.mechanical_trail_m - (g - cp).dot(&heading)).abs() < 1e-12);
    // the design camber and toe from the spin axis
    assert!((d.metrics.camber_rad - -(s.z).asin()).abs() < 1e-12);
    assert!((d.metrics.toe_rad - (s.x / s.y).atan()).abs() < 1e-12);
}

#[test]
fn a_spring_on_the_upper_arm_has_the_motion_ratio_of_its_fraction_too() {
    for f in [0.4, 0.7] {
        let c = Corner {
            spring_arm: SpringArm::Upper,
            rocker: None,
            spring_lower: p(0.0, 0.3 + 0.4 * f, 0.5),
            spring_upper: p(0.0, 0.3 + 0.4 * f, 0.9),
            damper_lower: p(0.0, 0.3 + 0.4 * f, 0.5),
            damper_upper: p(0.0, 0.3 + 0.4 * f, 0.9),
            ..parallelogram(0.5)
        };
        let d = design(&c).unwrap();
        assert!(
            (d.spring_motion_ratio - f).abs() < 1e-12,
            "{f}: {}",
            d.spring_motion_ratio
        );
    }
}
