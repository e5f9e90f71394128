//! Road holding and travel on an ISO 8608 random road, spectrally like ride
//! comfort ([`crate::analysis::ride_comfort`]): the RMS of a response channel
//! H(f) per metre of road is
//!
//! ```text
//! σ² = ∫ |H(f)|² G(f) df,   G(f) = G_d(f/V)/V   (ISO 8608, trapezoidal rule on the grid)
//! ```
//!
//! applied to the dynamic tire force (reported over the static wheel load
//! (m_c + m_t)·g) and to the suspension deflection (the travel). Checked
//! against the stationary covariance of the state-space model (a Lyapunov
//! equation), a second method.

use crate::analysis::ride_comfort::{RoadClass, temporal_psd_m2_per_hz};
use nalgebra::Complex;

/// √∫|H|²G df over `frequencies_hz` (ascending) on `class` at `speed_m_s`.
pub fn random_road_rms(
    frequencies_hz: &[f64],
    response_per_m: &[Complex<f64>],
    class: RoadClass,
    speed_m_s: f64,
) -> f64 {
    let g: Vec<f64> = frequencies_hz
        .iter()
        .zip(response_per_m)
        .map(|(&f, h)| h.norm_sqr() * temporal_psd_m2_per_hz(class, f, speed_m_s))
        .collect();
    frequencies_hz
        .windows(2)
        .zip(g.windows(2))
        .map(|(x, y)| 0.5 * (x[1] - x[0]) * (y[0] + y[1]))
        .sum::<f64>()
        .sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::frequency_response::{frequency_response, log_grid};
    use crate::dynamics::Channel;
    use crate::dynamics::reference_models::thesis_rigid_2dof as quarter_car_2dof;
    use nalgebra::DMatrix;
    use std::f64::consts::PI;

    /// With waviness 2 the road velocity is white: its one-sided PSD is
    /// (2πf)²G(f) = 4π² G_d(n₀) n₀² V, a white noise of two-sided intensity
    /// q = 2π² G_d(n₀) n₀² V. The state x = (q, q̇, y_g) obeys ẋ = A x + b w and
    /// its stationary covariance P solves A P + P Aᵀ + q b bᵀ = 0; the tire
    /// force k_t(y_g − x_w) and the deflection have variances cᵀ P c. The
    /// spectral RMS on a wide grid must agree.
    #[test]
    fn spectral_rms_equals_the_lyapunov_covariance() {
        let mut model = quarter_car_2dof();
        model.damping = crate::model::Rayleigh {
            a1_per_s: 3.236,
            a2_s: 0.0045,
        };
        let (class, v) = (RoadClass::C, 80.0 / 3.6);
        let grid = log_grid(1e-3, 3e3, 60_000).unwrap();
        let frf = frequency_response(&model, &grid).unwrap();
        let rms =
            |name: Channel| random_road_rms(&grid, &frf.channel(name).unwrap().values, class, v);

        let n = model.dof_count();
        let m_inv = model.mass.clone().try_inverse().unwrap();
        let k = model.total_stiffness();
        let c = model.damping_matrix();
        let s = 2 * n + 1;
        let mut a = DMatrix::<f64>::zeros(s, s);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
        }
        let mk = -&m_inv * &k;
        let mc = -&m_inv * &c;
        let mr = &m_inv * &model.road_input_n_per_m;
        for i in 0..n {
            for j in 0..n {
                a[(n + i, j)] = mk[(i, j)];
                a[(n + i, n + j)] = mc[(i, j)];
            }
            a[(n + i, 2 * n)] = mr[i];
        }
        // A leak ε ≪ the grid's lowest ω keeps y_g stationary (PSD q/(ω² + ε²)).
        a[(2 * n, 2 * n)] = -1e-4;
        let q = 2.0 * PI * PI * class.reference_psd_m3() * 0.01 * v;
        // (I ⊗ A + A ⊗ I) vec P = −q vec(b bᵀ), b = e_y.
        let id = DMatrix::<f64>::identity(s, s);
        let big = id.kronecker(&a) + a.kronecker(&id);
        let mut rhs = nalgebra::DVector::<f64>::zeros(s * s);
        rhs[(2 * n) * s + 2 * n] = -q;
        let p = big.lu().solve(&rhs).unwrap();
        let p = DMatrix::from_column_slice(s, s, p.as_slice());
        let out = model.outputs.clone().unwrap();
        let var = |cv: &nalgebra::DVector<f64>| (cv.transpose() * &p * cv)[(0, 0)];
        let mut tire = nalgebra::DVector::zeros(s);
        tire[out.wheel_dof] = -out.tire_stiffness_n_per_m;
        tire[2 * n] = out.tire_stiffness_n_per_m;
        let mut defl = nalgebra::DVector::zeros(s);
        for i in 0..n {
            defl[i] = out.suspension_deflection.weights[i];
        }
        let (tire_ref, defl_ref) = (var(&tire).sqrt(), var(&defl).sqrt());
        eprintln!(
            "tire force RMS {:.2} N (Lyapunov {tire_ref:.2}), deflection RMS {:.5} m ({defl_ref:.5})",
            rms(Channel::TireForce),
            rms(Channel::SuspensionDeflection)
        );
        assert!((rms(Channel::TireForce) / tire_ref - 1.0).abs() < 2e-3);
        assert!((rms(Channel::SuspensionDeflection) / defl_ref - 1.0).abs() < 2e-3);
    }
}
