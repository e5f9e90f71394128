//! The linearisation: the parallelogram with massless arms against the
//! rigid 2-DOF closed form, the analytic M, C, K against central
//! differences of the generalized forces, the damping ratios against the
//! one-mode closed form.

use super::{car_params, parallelogram, thesis};
use crate::multibody::linear::{finite_difference, linearise};
use crate::multibody::model::Multibody;
use crate::multibody::params::{MultibodyParams, Part};
use crate::multibody::statics::static_equilibrium;
use nalgebra::Matrix2;

/// The rigid 2-DOF quarter car (body m_b, wheel m_w, wheel rate k_w between
/// them, tyre k_t to the road): the roots of
/// m_b m_w ω⁴ − (m_b(k_w + k_t) + m_w k_w) ω² + k_w k_t = 0, rad/s.
fn rigid_two_dof(mb: f64, mw: f64, kw: f64, kt: f64) -> [f64; 2] {
    let (a, b, c) = (mb * mw, -(mb * (kw + kt) + mw * kw), kw * kt);
    let d = (b * b - 4.0 * a * c).sqrt();
    let hi = (-b + d) / (2.0 * a);
    let lo = c / (a * hi);
    [lo.sqrt(), hi.sqrt()]
}

#[test]
fn massless_parallelogram_without_gravity_has_the_rigid_models_frequencies() {
    // the thesis corner with Table 4.4's quarter car (motion ratio 0.5),
    // and a parallelogram with its spring at 0.7 of the arm
    let cases = [
        (thesis(), 0.5, (750.0, 50.0, 340e3, 235e3)),
        (parallelogram(0.7), 0.7, (350.0, 45.0, 28_000.0, 210_000.0)),
    ];
    for (c, f, (mb, mw, k, kt)) in cases {
        let mut params = MultibodyParams::with_defaults(&c, mb, mw, 0.0, k, kt, 0.0);
        params.lower_arm = Part::massless(c.lca_outer);
        params.upper_arm = Part::massless(c.uca_outer);
        let model = Multibody::new(&params).unwrap();
        let eq = static_equilibrium(&model).unwrap();
        assert_eq!(eq.spring_force_n, 0.0, "no preload");
        let lin = linearise(&model, &eq);
        // wheel rate k·MR², MR = f for a vertical spring at fraction f of a level arm
        let want = rigid_two_dof(mb, mw, k * f * f, kt);
        let got = lin.undamped_rad_s();
        for i in 0..2 {
            let rel = (got[i] - want[i]).abs() / want[i];
            assert!(
                rel < 1e-9,
                "f {f} mode {i}: {} vs {} rad/s ({rel:e})",
                got[i],
                want[i]
            );
        }
        // the damped eigen-solution agrees with no damping
        let modes = lin.modes();
        for i in 0..2 {
            let hz = want[i] / (2.0 * std::f64::consts::PI);
            assert!((modes[i].natural_hz - hz).abs() < 1e-9 * hz);
            assert!(modes[i].damping_ratio.abs() < 1e-9);
        }
        // body-dominated first mode: the body and wheel move together, s small
        assert!(modes[0].shape[0].abs() > modes[0].shape[1].abs());
    }
}

#[test]
fn analytic_linearisation_matches_central_differences() {
    let model = Multibody::new(&car_params()).unwrap();
    let eq = static_equilibrium(&model).unwrap();
    let a = linearise(&model, &eq);
    let d = finite_difference(&model, &eq, 1e-6, 1e-4).unwrap();
    let cmp = |x: &Matrix2<f64>, y: &Matrix2<f64>, what: &str| {
        let scale = x.amax();
        assert!(
            (x - y).amax() <= 1e-6 * scale,
            "{what}: analytic {x} vs differences {y}"
        );
    };
    cmp(&a.stiffness, &d.stiffness, "K");
    cmp(&a.damping, &d.damping, "C");
    assert!((a.road_stiffness_n_per_m - d.road_stiffness_n_per_m).amax() < 1e-6 * 250_000.0);
    assert!((a.road_damping_n_s_per_m - d.road_damping_n_s_per_m).amax() < 1e-6 * 150.0);
    // K is symmetric, M positive definite
    assert!((a.stiffness[(0, 1)] - a.stiffness[(1, 0)]).abs() < 1e-12 * a.stiffness.amax());
    assert!(a.mass.determinant() > 0.0 && a.mass[(0, 0)] > 0.0);
}

#[test]
fn damping_ratios_are_the_one_mode_closed_form_when_the_body_is_held() {
    // A heavy body decouples the wheel: ζ ≈ c_s/(2√(k_s m_s)) of the s-row,
    // exact for the 1-DOF s-equation taken alone; compare the modes of the
    // s-row alone against that closed form.
    let model = Multibody::new(&car_params()).unwrap();
    let eq = static_equilibrium(&model).unwrap();
    let mut lin = linearise(&model, &eq);
    let (m, c, k) = (lin.mass[(1, 1)], lin.damping[(1, 1)], lin.stiffness[(1, 1)]);
    // hold the body: a huge body mass, no coupling
    lin.mass = Matrix2::new(1e12, 0.0, 0.0, m);
    lin.damping = Matrix2::new(0.0, 0.0, 0.0, c);
    lin.stiffness = Matrix2::new(1.0, 0.0, 0.0, k);
    let modes = lin.modes();
    let wheel = &modes[1];
    let wn = (k / m).sqrt();
    assert!((wheel.natural_hz * 2.0 * std::f64::consts::PI - wn).abs() < 1e-9 * wn);
    let zeta = c / (2.0 * (k * m).sqrt());
    assert!(
        (wheel.damping_ratio - zeta).abs() < 1e-9,
        "{} vs {zeta}",
        wheel.damping_ratio
    );
}
