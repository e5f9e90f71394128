//! The kinematic state's derivatives along s against central differences of
//! exactly solved poses (eqs 5–9): centre-of-mass velocities and
//! accelerations, angular rates and their derivatives, spring and damper
//! length rates and curvatures, and the parallelogram's closed forms.

use super::{car_params, parallelogram, progressive};
use crate::multibody::model::Multibody;
use crate::multibody::params::{MultibodyParams, Part, Spring};
use nalgebra::{Rotation3, Vector3};

fn close(a: &Vector3<f64>, b: &Vector3<f64>, tol: f64, what: &str) {
    let scale = a.norm().max(b.norm()).max(1e-3);
    assert!(
        (a - b).norm() <= tol * scale,
        "{what}: analytic {a:?} vs difference {b:?}"
    );
}

#[test]
fn jacobians_and_their_derivatives_match_finite_differences() {
    let model = Multibody::new(&car_params()).unwrap();
    let h = 1e-5;
    for s in [-0.06, 0.0, 0.045] {
        let m = model.motion_at(s).unwrap();
        let (mp, mm) = (
            model.motion_at(s + h).unwrap(),
            model.motion_at(s - h).unwrap(),
        );
        for i in 0..3 {
            let (a, b, c) = (&m.parts[i], &mp.parts[i], &mm.parts[i]);
            close(
                &a.com.v,
                &((b.com.p - c.com.p) / (2.0 * h)),
                1e-8,
                "com velocity",
            );
            close(
                &a.com.a,
                &((b.com.v - c.com.v) / (2.0 * h)),
                1e-7,
                "com acceleration",
            );
            close(
                &a.wd,
                &((b.w - c.w) / (2.0 * h)),
                1e-7,
                "angular rate derivative",
            );
        }
        // the upright's angular rate from its rotation: R(s+h)·R(s−h)ᵀ = exp(2h·[ω]×)
        // + O(h³), its skew part sin(2h|ω|)·[ω̂]× (not acos of the trace:
        // that loses half the digits at small angles)
        let r = |mo: &crate::multibody::motion::Motion| mo.state.upright.to_rotation_matrix();
        let turn: Rotation3<f64> = r(&mp) * r(&mm).inverse();
        let t = turn.matrix();
        let vee = Vector3::new(
            t[(2, 1)] - t[(1, 2)],
            t[(0, 2)] - t[(2, 0)],
            t[(1, 0)] - t[(0, 1)],
        ) / 2.0;
        close(&m.parts[2].w, &(vee / (2.0 * h)), 1e-8, "upright ω");
        for (a, b, c) in [
            (m.spring, mp.spring, mm.spring),
            (m.damper, mp.damper, mm.damper),
        ] {
            let rate = (b.length_m - c.length_m) / (2.0 * h);
            assert!(
                (a.rate - rate).abs() < 1e-8 * a.rate.abs(),
                "{} vs {rate}",
                a.rate
            );
            let curv = (b.rate - c.rate) / (2.0 * h);
            assert!(
                (a.curvature_per_m - curv).abs() < 1e-6 * curv.abs().max(1e-2),
                "{} vs {curv}",
                a.curvature_per_m
            );
        }
        // the wheel centre rises one for one with s (the driver, eq 4)
        assert!((m.wheel_center.v.z - 1.0).abs() < 1e-12);
        assert!(m.wheel_center.a.z.abs() < 1e-10);
    }
}

#[test]
fn parallelogram_arms_turn_as_asin_and_the_upright_translates() {
    let c = parallelogram(0.5);
    let mut params = MultibodyParams::with_defaults(&c, 300.0, 40.0, 0.0, 2e4, 2e5, 0.0);
    params.lower_arm = Part::massless(c.lca_outer);
    params.upper_arm = Part::massless(c.uca_outer);
    params.spring = Spring {
        law: progressive(),
        free_length_m: None,
    };
    let model = Multibody::new(&params).unwrap();
    for s in [-0.2, -0.05, 0.0, 0.1, 0.3] {
        let m = model.motion_at(s).unwrap();
        // B on a circle of radius ℓ: elevation φ = asin(s/ℓ), dφ/ds = 1/(ℓ cos φ),
        // d²φ/ds² = s/(ℓ³ cos³φ); θ = ±φ (the axis points along −x)
        let l: f64 = 0.4;
        let th = (s / l).asin();
        let d1 = 1.0 / (l * th.cos());
        let d2 = s / (l * l * l * th.cos().powi(3));
        assert!((m.state.theta_lower.abs() - th.abs()).abs() < 1e-12);
        assert!((m.dx[0].abs() - d1).abs() < 1e-9 * d1);
        assert!((m.ddx[0].abs() - d2.abs()).abs() < 1e-9 * d1);
        assert!(m.parts[2].w.norm() < 1e-12 && m.parts[2].wd.norm() < 1e-10);
        // the wheel centre moves on a circle: dy/ds = −tan θ, d²y/ds² = −1/(ℓ cos³θ)
        let w = &m.wheel_center;
        assert!((w.v.y + th.tan()).abs() < 1e-9);
        assert!((w.a.y + 1.0 / (l * th.cos().powi(3))).abs() < 1e-8);
    }
}
