//! The parameters' conventions and defaults against closed forms: the
//! product of inertia's sign (Ixy = ∫xy dm, tensor entry −Ixy), the
//! slender-rod arms, the wheel disc, the spring table's force, energy and
//! inverse.

use super::{car, p};
use crate::multibody::params::{Inertia, Part, combine};
use crate::multibody::spring::SpringLaw;
use nalgebra::{Matrix3, Vector3};

#[test]
fn products_of_inertia_are_integrals_of_xy_with_the_tensor_entry_negated() {
    // two point masses m at ±(a, a, 0): Ixy = ∫xy dm = 2ma², Ixx = Iyy = 2ma², Izz = 4ma²
    let (m, a) = (3.0, 0.2);
    let part = combine(&[
        (m, p(a, a, 0.0), Matrix3::zeros()),
        (m, p(-a, -a, 0.0), Matrix3::zeros()),
    ]);
    let i = part.inertia_kg_m2;
    let want = 2.0 * m * a * a;
    for (got, w) in [
        (i.ixy, want),
        (i.ixx, want),
        (i.iyy, want),
        (i.izz, 2.0 * want),
    ] {
        assert!((got - w).abs() < 1e-15, "{i:?}");
    }
    assert!(i.ixz == 0.0 && i.iyz == 0.0);
    assert_eq!(i.tensor()[(0, 1)], -i.ixy);
    // the scene's order [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] round-trips
    let c = [1.0, 2.0, 2.5, 0.1, -0.2, 0.3];
    assert_eq!(Inertia::from_components(c).components(), c);
    assert_eq!(
        Inertia::from_tensor(&Inertia::from_components(c).tensor()).components(),
        c
    );
}

#[test]
fn default_arms_are_two_slender_rods_and_the_upright_a_wheel_disc() {
    // a symmetric wishbone: legs from (±h, 0, 0) to (0, w, 0), length λ = √(h² + w²)
    let (h, w, mu) = (0.15, 0.4, 2.0);
    let arm = Part::slender_wishbone(&p(h, 0.0, 0.0), &p(-h, 0.0, 0.0), &p(0.0, w, 0.0), mu);
    let len = (h * h + w * w).sqrt();
    let leg = mu * len;
    assert!((arm.mass_kg - 2.0 * leg).abs() < 1e-14);
    assert!((arm.com_m - p(0.0, w / 2.0, 0.0)).norm() < 1e-15);
    // about z through the centre: each leg m λ²/12 + m (h/2)² (its midpoint at x = ±h/2)
    let izz = 2.0 * (leg * len * len / 12.0 + leg * (h / 2.0).powi(2));
    assert!(
        (arm.inertia_kg_m2.izz - izz).abs() < 1e-14,
        "{:?}",
        arm.inertia_kg_m2
    );
    // a flat part: Izz = Ixx + Iyy; it passes validation
    let i = arm.inertia_kg_m2;
    assert!((i.izz - i.ixx - i.iyy).abs() < 1e-14);
    arm.validate("lower_arm", false).unwrap();
    // the disc: ½mr² about the spin axis, ¼mr² about a diameter
    let c = car();
    let disc = Part::wheel_disc(&c, 20.0);
    let s = c.spin_axis();
    let t = disc.inertia_kg_m2.tensor();
    let r = c.tire_radius_m;
    assert!((s.dot(&(t * s)) - 0.5 * 20.0 * r * r).abs() < 1e-12);
    let d = s.cross(&Vector3::z()).normalize();
    assert!((d.dot(&(t * d)) - 0.25 * 20.0 * r * r).abs() < 1e-12);
    assert_eq!(disc.com_m, c.wheel_center);
}

#[test]
fn the_spring_table_interpolates_integrates_and_inverts() {
    let law = SpringLaw::Table {
        deflection_m: vec![0.0, 0.02, 0.05],
        force_n: vec![100.0, 500.0, 2000.0],
    };
    // inside: linear interpolation; beyond: the end slopes continue
    assert!((law.force_n(0.01) - 300.0).abs() < 1e-12);
    assert!((law.force_n(0.06) - (2000.0 + 0.01 * 50_000.0)).abs() < 1e-9);
    assert!((law.force_n(-0.01) - (100.0 - 0.01 * 20_000.0)).abs() < 1e-9);
    assert!((law.rate_n_per_m(0.03) - 50_000.0).abs() < 1e-9);
    // the energy is the area under the force: trapezoids 0–0.02 and 0.02–0.03
    let e = 0.5 * (100.0 + 500.0) * 0.02 + 0.5 * (500.0 + 1000.0) * 0.01;
    assert!((law.energy_j(0.03) - e).abs() < 1e-12);
    let back = -0.5 * (100.0 + (100.0 - 0.01 * 20_000.0)) * 0.01;
    assert!((law.energy_j(-0.01) - back).abs() < 1e-12);
    for d in [-0.02, 0.0, 0.013, 0.02, 0.041, 0.09] {
        assert!((law.deflection_for_m(law.force_n(d)) - d).abs() < 1e-14);
    }
}
