//! The pushrod (pullrod) and rocker against closed forms and second methods
//! (docs/kinematics.md §8): a rocker with the rod square to its arm gives
//! the lever ratio; the rates equal finite differences of solved poses; the
//! forces satisfy virtual work and the rocker's moment balance; the rod
//! keeps its length along a sweep; a rocker driven over centre stops the
//! sweep with a reason that names it.

use super::actuation::actuation;
use super::corner::{Corner, Point, Rocker, RodKind, RodMount, SpringArm, check};
use super::design::design;
use super::solver::{Input, Linkage, State};
use super::sweep::sweep;
use super::tests::parallelogram;
use nalgebra::Vector3;

fn p(x: f64, y: f64, z: f64) -> Point {
    Point::new(x, y, z)
}

fn bump(z: f64) -> Input {
    Input {
        travel_m: z,
        ..Input::default()
    }
}

/// The thesis-like parallelogram (level arms 0.4 m, pivot axes along x)
/// with a pushrod from the lower arm 0.3 m out from its pivot axis to a
/// rocker on an axis along x: the rocker's arm to the rod `r_p` and to the
/// spring seat `r_s`, each square to the rod and to the spring's line.
fn lever_corner(r_p: f64, r_s: f64) -> Corner {
    let outer = p(0.0, 0.6, 0.2);
    let inner = p(0.0, 0.4, 0.7);
    let u = (inner - outer).normalize();
    // in the y–z plane, square to the rod
    let n = Vector3::new(0.0, -u.z, u.y);
    let n = if n.y > 0.0 { n } else { -n };
    let pivot = inner - n * r_p;
    // the spring seat straight above the pivot, the spring level inboard
    let seat = pivot + Vector3::z() * r_s;
    let top = seat - Vector3::y() * 0.2;
    Corner {
        spring_lower: seat,
        spring_upper: top,
        damper_lower: seat,
        damper_upper: top,
        spring_arm: SpringArm::Lower,
        rocker: Some(Rocker {
            kind: RodKind::Pushrod,
            mount: RodMount::LowerArm,
            rod_outer: outer,
            rod_inner: inner,
            pivot,
            axis_point: pivot + Vector3::x() * 0.05,
        }),
        ..parallelogram(0.5)
    }
}

/// A 3-D corner (swept, inclined pivot axes, caster, KPI) with a rod on
/// `mount` and a rocker on an inclined axis; the damper on its own line.
fn rocker_car(mount: RodMount) -> Corner {
    let (kind, rocker, spring, damper) = match mount {
        RodMount::UpperArm => (
            RodKind::Pullrod,
            Rocker {
                kind: RodKind::Pullrod,
                mount,
                rod_outer: p(-0.01, 0.62, 0.51),
                rod_inner: p(0.0, 0.44, 0.10),
                pivot: p(0.0, 0.40, 0.12),
                axis_point: p(0.08, 0.41, 0.125),
            },
            (p(0.0, 0.40, 0.06), p(0.0, 0.62, 0.065)),
            (p(0.01, 0.37, 0.08), p(0.01, 0.60, 0.0)),
        ),
        _ => (
            RodKind::Pushrod,
            Rocker {
                kind: RodKind::Pushrod,
                mount,
                rod_outer: if mount == RodMount::Upright {
                    p(0.02, 0.70, 0.16)
                } else {
                    p(0.0, 0.66, 0.15)
                },
                rod_inner: p(0.0, 0.44, 0.66),
                pivot: p(0.0, 0.40, 0.62),
                axis_point: p(0.08, 0.41, 0.63),
            },
            (p(0.0, 0.38, 0.68), p(0.0, 0.10, 0.70)),
            (p(0.01, 0.42, 0.60), p(0.01, 0.12, 0.55)),
        ),
    };
    let _ = kind;
    Corner {
        lca_front: p(0.20, 0.36, 0.17),
        lca_rear: p(-0.18, 0.38, 0.19),
        lca_outer: p(0.005, 0.73, 0.13),
        uca_front: p(0.10, 0.45, 0.52),
        uca_rear: p(-0.14, 0.47, 0.54),
        uca_outer: p(-0.02, 0.67, 0.50),
        tierod_inner: p(0.13, 0.38, 0.20),
        tierod_outer: p(0.14, 0.70, 0.17),
        spring_lower: spring.0,
        spring_upper: spring.1,
        damper_lower: damper.0,
        damper_upper: damper.1,
        spring_arm: SpringArm::Lower,
        rocker: Some(rocker),
        wheel_center: p(0.0, 0.78, 0.31),
        spindle_inner: p(0.0, 0.70, 0.312),
        tire_radius_m: 0.31,
        tire_width_m: 0.215,
    }
}

const MOUNTS: [RodMount; 3] = [RodMount::LowerArm, RodMount::UpperArm, RodMount::Upright];

#[test]
fn the_rocker_corners_pass_the_geometry_checks() {
    for c in MOUNTS
        .map(rocker_car)
        .into_iter()
        .chain([lever_corner(0.05, 0.07)])
    {
        check(&c).unwrap();
        design(&c).unwrap();
    }
}

/// With the rod square to the rocker's arm and the spring square to its
/// own, the rocker ratio is the lever ratio r_s/r_p, and the rod's ratio is
/// the outer end's vertical rate (0.3/0.4 of the wheel's, the parallelogram's
/// upright translating) times the rod's vertical direction cosine.
#[test]
fn a_rocker_square_to_rod_and_spring_has_the_lever_ratio() {
    for (r_p, r_s) in [(0.05, 0.07), (0.06, 0.045)] {
        let c = lever_corner(r_p, r_s);
        let linkage = Linkage::new(&c);
        let a = actuation(&linkage, &State::design(), &Input::default(), 1000.0).unwrap();
        assert!(
            (a.rocker_ratio.abs() - r_s / r_p).abs() < 1e-12,
            "{} vs {}",
            a.rocker_ratio,
            r_s / r_p
        );
        let r = c.rocker.unwrap();
        let cos_z = (r.rod_inner - r.rod_outer).normalize().z;
        assert!(
            (a.pushrod_ratio - 0.75 * cos_z).abs() < 1e-12,
            "{}",
            a.pushrod_ratio
        );
        assert!(
            (a.spring_motion_ratio.abs() - 0.75 * cos_z * r_s / r_p).abs() < 1e-12,
            "{}",
            a.spring_motion_ratio
        );
        assert_eq!(a.rocker_angle_rad, 0.0);
    }
}

/// The solved pose at travel `z` from the design position.
fn solve_at(linkage: &Linkage, z: f64) -> State {
    sweep(linkage, &[z], bump).unwrap()[0]
}

#[test]
fn ratios_equal_finite_differences_of_solved_poses() {
    let h = 1e-4;
    for mount in MOUNTS {
        let c = rocker_car(mount);
        let linkage = Linkage::new(&c);
        let r = linkage.rocker().copied().unwrap();
        for z in [-0.04, 0.0, 0.03] {
            let (lo2, lo, mid, hi, hi2) = (
                solve_at(&linkage, z - 2.0 * h),
                solve_at(&linkage, z - h),
                solve_at(&linkage, z),
                solve_at(&linkage, z + h),
                solve_at(&linkage, z + 2.0 * h),
            );
            let a = actuation(&linkage, &mid, &bump(z), 1.0).unwrap();
            let length = |st: &State, top: &Point, spring: bool| {
                let pose = linkage.pose(st, &bump(0.0));
                let seat = if spring {
                    pose.spring_lower
                } else {
                    pose.damper_lower
                };
                (top - seat).norm()
            };
            // central differences over h and 2h, Richardson-extrapolated: O(h⁴)
            let fd = |f: &dyn Fn(&State) -> f64| {
                let d1 = (f(&hi) - f(&lo)) / (2.0 * h);
                let d2 = (f(&hi2) - f(&lo2)) / (4.0 * h);
                (4.0 * d1 - d2) / 3.0
            };
            let spring = -fd(&|s| length(s, &c.spring_upper, true));
            let damper = -fd(&|s| length(s, &c.damper_upper, false));
            let angle = fd(&|s| s.theta_rocker);
            // the rod's outer end moved along the rod toward the rocker, in its working sense
            let inner = r.rotate(&r.rod_inner, mid.theta_rocker);
            let toward = (inner - linkage.rod_outer(&mid)).normalize();
            let rod = r.kind.sense() * fd(&|s| toward.dot(&linkage.rod_outer(s)));
            let what = format!("{mount:?} at {z} m");
            assert!(
                (a.spring_motion_ratio - spring).abs() < 1e-8,
                "{what}: spring {} vs {spring}",
                a.spring_motion_ratio
            );
            assert!(
                (a.damper_motion_ratio - damper).abs() < 1e-8,
                "{what}: damper {} vs {damper}",
                a.damper_motion_ratio
            );
            assert!(
                (a.pushrod_ratio - rod).abs() < 1e-8,
                "{what}: rod {} vs {rod}",
                a.pushrod_ratio
            );
            let rate = linkage.rocker_rate(&mid, &bump(z)).unwrap();
            assert!(
                (rate - angle).abs() < 1e-7,
                "{what}: rocker rate {rate} vs {angle}"
            );
            assert!((a.rocker_angle_rad - mid.theta_rocker).abs() == 0.0);
            // the installation ratio is the product of the rod's and the rocker's
            assert!((a.pushrod_ratio * a.rocker_ratio - a.spring_motion_ratio).abs() < 1e-14);
            // the pullrod pulls, the pushrods push, and each spring compresses in bump
            assert!(
                a.pushrod_ratio > 0.0 && a.spring_motion_ratio > 0.0,
                "{what}: {a:?}"
            );
        }
    }
}

/// Virtual work over a small travel: the rod's force times its travel and
/// the spring's force times its compression each equal the wheel load
/// times the wheel's travel; and the rocker's moments about its axis
/// balance (the rod's against the spring's), from the geometry alone.
#[test]
fn forces_satisfy_virtual_work_and_the_rockers_moment_balance() {
    let (h, load) = (1e-5, 650.0);
    for mount in MOUNTS {
        let c = rocker_car(mount);
        let linkage = Linkage::new(&c);
        let r = linkage.rocker().copied().unwrap();
        let (lo, mid, hi) = (
            solve_at(&linkage, -h),
            State::design(),
            solve_at(&linkage, h),
        );
        let a = actuation(&linkage, &mid, &Input::default(), load).unwrap();
        let toward = (r.rod_inner - r.rod_outer).normalize();
        let rod_travel =
            r.kind.sense() * toward.dot(&(linkage.rod_outer(&hi) - linkage.rod_outer(&lo)));
        let spring_len =
            |s: &State| (c.spring_upper - linkage.pose(s, &bump(0.0)).spring_lower).norm();
        let spring_travel = spring_len(&lo) - spring_len(&hi);
        let wheel_work = load * 2.0 * h;
        assert!(
            (a.pushrod_force_n * rod_travel - wheel_work).abs() < 1e-6 * wheel_work,
            "{mount:?}"
        );
        assert!(
            (a.spring_force_n * spring_travel - wheel_work).abs() < 1e-6 * wheel_work,
            "{mount:?}"
        );
        assert!(
            (a.pushrod_force_n * rod_travel - a.spring_force_n * spring_travel).abs()
                < 1e-6 * wheel_work,
            "{mount:?}: rod {} × {rod_travel} vs spring {} × {spring_travel}",
            a.pushrod_force_n,
            a.spring_force_n
        );
        // moments about the rocker axis: the rod's push (or pull) at its inner end, the spring's on its seat
        let axis = r.axis();
        let arm = |q: &Point| q - r.pivot();
        let rod_force = toward * (r.kind.sense() * a.pushrod_force_n);
        let spring_axis = (c.spring_upper - c.spring_lower).normalize();
        let spring_force = -spring_axis * a.spring_force_n;
        let m_rod = axis.dot(&arm(&r.rod_inner).cross(&rod_force));
        let m_spring = axis.dot(&arm(&c.spring_lower).cross(&spring_force));
        assert!(
            (m_rod + m_spring).abs() < 1e-10 * m_rod.abs(),
            "{mount:?}: {m_rod} + {m_spring}"
        );
        // the pivot carries the rest: its reaction balances the two forces
        assert!(((rod_force + spring_force).norm() - a.rocker_pivot_force_n).abs() < 1e-9 * load);
    }
}

#[test]
fn the_rod_keeps_its_length_along_a_sweep() {
    for mount in MOUNTS {
        let c = rocker_car(mount);
        let linkage = Linkage::new(&c);
        // (the lower arm's small rocker goes over centre at 56 mm)
        let travel: Vec<f64> = (-5..=5).map(|i| i as f64 * 0.01).collect();
        let states = sweep(&linkage, &travel, bump).unwrap();
        let r = linkage.rocker().copied().unwrap();
        for (z, st) in travel.iter().zip(&states) {
            assert!(linkage.residual(st, &bump(*z)).amax() <= 1e-12);
            assert!(linkage.rocker_residual(st).abs() <= 1e-12);
            let inner = r.rotate(&r.rod_inner, st.theta_rocker);
            let length = (inner - linkage.rod_outer(st)).norm();
            assert!(
                (length - r.length_m).abs() < 1e-11,
                "{mount:?} at {z}: {length}"
            );
            // the seats stay on the rocker: their distances from the pivot axis hold
            let pose = linkage.pose(st, &bump(*z));
            let d = |q: &Point| super::corner::distance_to_axis(q, &r.pivot(), &r.axis());
            assert!((d(&pose.spring_lower) - d(&c.spring_lower)).abs() < 1e-12);
        }
    }
}

/// A rocker arm of 20 mm to the rod turns past square to the rod after
/// about 20 mm of rod travel: the bump sweep stops there and says so.
#[test]
fn a_rocker_driven_over_centre_stops_the_sweep_naming_it() {
    let c = lever_corner(0.02, 0.03);
    let linkage = Linkage::new(&c);
    let e = sweep(&linkage, &[0.08], bump).unwrap_err();
    assert!(e.reason.contains("the pushrod and rocker"), "{}", e.reason);
    assert!(e.reason.contains("rocker"), "{}", e.reason);
    // the rod is 0.75·cos_z of the wheel travel; the arm lines up with the rod
    // after about r_p of rod travel (more, as the rod tilts)
    let r = c.rocker.unwrap();
    let cos_z = (r.rod_inner - r.rod_outer).normalize().z;
    let fold = 0.02 / (0.75 * cos_z);
    assert!(
        e.reached > 0.5 * fold && e.reached < 1.5 * fold,
        "{} vs {fold}",
        e.reached
    );
}
