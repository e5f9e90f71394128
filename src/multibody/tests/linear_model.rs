//! The linearisation as a [`crate::model::Model`] (`linear_model.rs`): its
//! frequency response against a harmonic run of the nonlinear model itself
//! at small amplitude (the second method: the time integration of eqs
//! 10–17, nothing of the linearisation), against the 2×2 complex solve in
//! the linearisation's own coordinates (z_b, s), and its modes against
//! det(K − ω²M) = 0 of eq 28.

use super::conservative_params;
use crate::analysis::frequency_response::quarter_car_response;
use crate::multibody::linear::linearise;
use crate::multibody::linear_model::{check_congruence, quarter_car_model};
use crate::multibody::model::{Multibody, RoadPoint};
use crate::multibody::simulate::{SimSettings, simulate};
use crate::multibody::statics::static_equilibrium;
use nalgebra::{Complex, Matrix2, Vector2};
use std::f64::consts::TAU;

fn damped_params() -> crate::multibody::MultibodyParams {
    let mut params = conservative_params();
    params.damper = crate::dynamics::damper::DamperLaw::Linear(3000.0);
    params.tire_damping_n_s_per_m = 150.0;
    params
}

#[test]
fn the_model_is_the_linearisation_in_body_and_wheel_coordinates() {
    let model = Multibody::new(&damped_params()).unwrap();
    let eq = static_equilibrium(&model).unwrap();
    let lin = linearise(&model, &eq);
    let m = quarter_car_model(&model, &eq, &lin);
    // the damper's line and the tyre's c_t rebuild Tᵀ C T
    let c = check_congruence(&m, &lin);
    assert!(c < 1e-12, "damping split {c:e}");
    // the undamped modes of M_x, K_x are those of eq 28
    let modes = crate::modal::solve(&m).unwrap();
    let want = lin.undamped_rad_s();
    for (i, w) in want.iter().enumerate() {
        let rel = (modes.omega_rad_s[i] - w).abs() / w;
        assert!(rel < 1e-12, "mode {i}: {rel:e}");
    }
    // the response in (z_b, s) by its own 2×2 complex solve,
    // (K − ω²M + iωC) q = k_u + iω c_u, z_w = z_b + s
    let (k_t, c_t) = (lin.road_stiffness_n_per_m[1], lin.road_damping_n_s_per_m[1]);
    let spring_rate = eq.motion.spring.rate;
    for f in [0.3, 1.2, 4.0, 11.0, 25.0] {
        let w = TAU * f;
        let cx = |a: &Matrix2<f64>, b: &Matrix2<f64>, c: &Matrix2<f64>| {
            Matrix2::from_fn(|i, j| Complex::new(a[(i, j)] - w * w * b[(i, j)], w * c[(i, j)]))
        };
        let d = cx(&lin.stiffness, &lin.mass, &lin.damping);
        let r = Vector2::from_fn(|i, _| {
            Complex::new(
                lin.road_stiffness_n_per_m[i],
                w * lin.road_damping_n_s_per_m[i],
            )
        });
        let q = d.lu().solve(&r).unwrap();
        let h = quarter_car_response(&m, w).unwrap();
        let wheel = q[0] + q[1];
        let pairs = [
            ("body", h.body_displacement, q[0]),
            ("wheel", h.wheel_displacement, wheel),
            (
                "tire",
                h.tire_force,
                (Complex::new(1.0, 0.0) - wheel) * Complex::new(k_t, w * c_t),
            ),
            ("deflection", h.suspension_deflection, q[1] * (-spring_rate)),
        ];
        for (name, got, want) in pairs {
            let rel = (got - want).norm() / want.norm();
            assert!(rel < 1e-10, "{f} Hz {name}: {got} vs {want} ({rel:e})");
        }
    }
}

/// Least-squares a·sin ωt + b·cos ωt + c over `(t, v)`: the complex
/// amplitude a + ib relative to sin ωt (the road's phase).
fn harmonic(samples: &[(f64, f64)], w: f64) -> Complex<f64> {
    let mut n = nalgebra::Matrix3::zeros();
    let mut r = nalgebra::Vector3::zeros();
    for &(t, v) in samples {
        let row = nalgebra::Vector3::new((w * t).sin(), (w * t).cos(), 1.0);
        n += row * row.transpose();
        r += row * v;
    }
    let x = n.lu().solve(&r).unwrap();
    Complex::new(x[0], x[1])
}

#[test]
fn the_frequency_response_is_that_of_a_small_harmonic_run_of_the_nonlinear_model() {
    // A road Y sin ωt, Y = 10 µm, from rest; after 9 s the free motion has
    // died out, and the last second's fundamental, per metre of road, is
    // the response. Measured: 1e-7 to 1e-6 relative at 2 Hz (after 5 s the
    // transient still leaves 7e-4 in the body's, whatever Y: the leakage,
    // not the nonlinearity, sets the time); asserted 1e-5 and 1e-5 rad.
    let model = Multibody::new(&damped_params()).unwrap();
    let eq = static_equilibrium(&model).unwrap();
    let lin = linearise(&model, &eq);
    let m = quarter_car_model(&model, &eq, &lin);
    let k_s = model
        .params
        .spring
        .law
        .rate_n_per_m(eq.forces.spring_deflection_m);
    let y = 1e-5;
    for f in [2.0, 9.0] {
        let w = TAU * f;
        let road = move |t: f64| RoadPoint {
            height_m: y * (w * t).sin(),
            rate_m_per_s: y * w * (w * t).cos(),
        };
        let settings = SimSettings {
            duration_s: 10.0,
            output_dt_s: 1e-3,
            rtol: 1e-11,
            atol: 1e-16,
            ..SimSettings::default()
        };
        let r = simulate(&model, &road, &settings).unwrap();
        let last: Vec<_> = r.samples.iter().filter(|s| s.t_s >= 9.0 - 1e-9).collect();
        let fit = |v: &dyn Fn(&crate::multibody::simulate::Sample) -> f64| {
            let pts: Vec<(f64, f64)> = last.iter().map(|s| (s.t_s, v(s))).collect();
            harmonic(&pts, w) / y
        };
        let h = quarter_car_response(&m, w).unwrap();
        let pairs = [
            ("body", h.body_displacement, fit(&|s| s.body_displacement_m)),
            (
                "wheel",
                h.wheel_displacement,
                fit(&|s| s.wheel_displacement_m),
            ),
            ("tire", h.tire_force, fit(&|s| s.tire_force_n)),
            (
                "spring force",
                h.suspension_deflection * k_s,
                fit(&|s| s.spring_force_n - eq.spring_force_n),
            ),
        ];
        for (name, frf, run) in pairs {
            let rel = (frf.norm() - run.norm()).abs() / run.norm();
            let phase = (frf / run).arg().abs();
            eprintln!(
                "{f} Hz {name}: |H| {:.6e} vs run {:.6e} ({rel:.1e}), phase {:.4} vs {:.4} rad",
                frf.norm(),
                run.norm(),
                frf.arg(),
                run.arg()
            );
            assert!(rel < 1e-5, "{f} Hz {name}: {rel:e}");
            assert!(phase < 1e-5, "{f} Hz {name}: phase off by {phase:e} rad");
        }
    }
}
