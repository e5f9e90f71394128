//! Ride comfort on a random road, computed spectrally: the W_k-weighted RMS
//! body acceleration a_w (ISO 2631-1:1997 clause 6.1) for a vehicle at speed
//! V on an ISO 8608:1995 road class, with the Annex C comfort band(s).
//!
//! The road's displacement PSD (ISO 8608, eq 3 with waviness w = 2):
//!
//! ```text
//! G_d(n) = G_d(n₀) (n / n₀)^(−w),   n₀ = 0.1 cycles/m,
//! G_d(n₀) = 16·10⁻⁶ · 4^k m³ for class A (k = 0) … H (k = 7)   (class geometric means)
//! ```
//!
//! At speed V the temporal frequency is f = nV and the PSD in time is
//! G(f) = G_d(f/V)/V (m²/Hz). For a linear vehicle with body acceleration
//! response H_acc(f) per metre of road,
//!
//! ```text
//! a_w² = ∫ |W_k(f)|² |H_acc(f)|² G(f) df        (trapezoidal rule on the grid)
//! ```
//!
//! The inputs are explicit (grid, response, class, speed) so that a
//! time-domain simulation on a generated road can be checked against it.

use nalgebra::Complex;

use super::AnalysisError;
use super::iso2631::{ComfortBand, comfort_bands, wk_gain};
use super::modal_frf::ResponseSolver;
use crate::dynamics::Channel;
use crate::model::Model;

pub use crate::dynamics::iso8608::{N0_CYCLES_PER_M, WAVINESS};

/// The ISO 8608 road class: the one type of the project,
/// [`crate::dynamics::iso8608::Iso8608Class`] (G_d(n₀) = 16·10⁻⁶ · 4^k m³).
pub use crate::dynamics::iso8608::Iso8608Class as RoadClass;

/// Spatial displacement PSD G_d(n), m³, at `n_cycles_per_m`.
pub fn displacement_psd_m3(class: RoadClass, n_cycles_per_m: f64) -> f64 {
    class.psd_m3(n_cycles_per_m)
}

/// Temporal displacement PSD G(f) = G_d(f/V)/V, m²/Hz, seen at `speed_m_s`.
pub fn temporal_psd_m2_per_hz(class: RoadClass, frequency_hz: f64, speed_m_s: f64) -> f64 {
    displacement_psd_m3(class, frequency_hz / speed_m_s) / speed_m_s
}

/// Ride comfort at one speed on one road class.
#[derive(Debug, Clone, PartialEq)]
pub struct RideComfort {
    /// The road class.
    pub road_class: RoadClass,
    /// Vehicle speed, m/s.
    pub speed_m_s: f64,
    /// The frequency grid, Hz.
    pub frequencies_hz: Vec<f64>,
    /// |W_k|² |H_acc|² G at each grid frequency, (m/s²)²/Hz.
    pub weighted_psd_m2_per_s4_per_hz: Vec<f64>,
    /// Unweighted RMS body acceleration over the grid, m/s².
    pub unweighted_rms_m_per_s2: f64,
    /// W_k-weighted RMS body acceleration a_w, m/s².
    pub weighted_rms_m_per_s2: f64,
    /// The ISO 2631-1 Annex C band(s) a_w falls in.
    pub comfort_bands: Vec<ComfortBand>,
}

/// Ride comfort from a body acceleration response `body_acceleration_per_m`
/// (per metre of road displacement) at `frequencies_hz` (ascending; ISO
/// 2631-1 evaluates 0.5–80 Hz), on `class` at `speed_m_s`.
pub fn ride_comfort(
    frequencies_hz: &[f64],
    body_acceleration_per_m: &[Complex<f64>],
    class: RoadClass,
    speed_m_s: f64,
) -> Result<RideComfort, AnalysisError> {
    if body_acceleration_per_m.len() != frequencies_hz.len() {
        return Err(AnalysisError::DimensionMismatch {
            what: "body acceleration response versus frequency grid",
            expected: frequencies_hz.len(),
            found: body_acceleration_per_m.len(),
        });
    }
    if !(speed_m_s > 0.0) {
        return Err(AnalysisError::InvalidParameter {
            name: "speed_m_s",
            constraint: "speed_m_s > 0",
            value: speed_m_s,
        });
    }
    if !(frequencies_hz.first().is_some_and(|&f| f > 0.0)
        && frequencies_hz.windows(2).all(|w| w[1] > w[0]))
    {
        return Err(AnalysisError::InvalidParameter {
            name: "frequencies_hz",
            constraint: "positive and strictly ascending",
            value: frequencies_hz.first().copied().unwrap_or(f64::NAN),
        });
    }
    let unweighted: Vec<f64> = frequencies_hz
        .iter()
        .zip(body_acceleration_per_m)
        .map(|(&f, h)| h.norm_sqr() * temporal_psd_m2_per_hz(class, f, speed_m_s))
        .collect();
    let weighted: Vec<f64> = frequencies_hz
        .iter()
        .zip(&unweighted)
        .map(|(&f, g)| wk_gain(f).powi(2) * g)
        .collect();
    let a_w = trapezoid(frequencies_hz, &weighted).sqrt();
    Ok(RideComfort {
        road_class: class,
        speed_m_s,
        frequencies_hz: frequencies_hz.to_vec(),
        unweighted_rms_m_per_s2: trapezoid(frequencies_hz, &unweighted).sqrt(),
        weighted_rms_m_per_s2: a_w,
        comfort_bands: comfort_bands(a_w),
        weighted_psd_m2_per_s4_per_hz: weighted,
    })
}

/// Ride comfort of `model` (its body acceleration frequency response on
/// `frequencies_hz`) on `class` at `speed_m_s`.
pub fn ride_comfort_of_model(
    model: &Model,
    class: RoadClass,
    speed_m_s: f64,
    frequencies_hz: &[f64],
) -> Result<RideComfort, AnalysisError> {
    ride_comfort_with(
        &ResponseSolver::new(model),
        class,
        speed_m_s,
        frequencies_hz,
    )
}

/// [`ride_comfort_of_model`] with a given solver.
pub fn ride_comfort_with(
    solver: &ResponseSolver,
    class: RoadClass,
    speed_m_s: f64,
    frequencies_hz: &[f64],
) -> Result<RideComfort, AnalysisError> {
    let response = solver.frequency_response(frequencies_hz)?;
    let acc = response
        .channel(Channel::BodyAcceleration)
        .expect("frequency_response emits body acceleration");
    ride_comfort(frequencies_hz, &acc.values, class, speed_m_s)
}

fn trapezoid(x: &[f64], y: &[f64]) -> f64 {
    x.windows(2)
        .zip(y.windows(2))
        .map(|(x, y)| 0.5 * (x[1] - x[0]) * (y[0] + y[1]))
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::frequency_response::{log_grid, quarter_car_response};
    use crate::analysis::iso2631::weighted_rms_m_per_s2;
    use crate::analysis::test_models::quarter_car_2dof;
    use rand::{Rng, SeedableRng};
    use std::f64::consts::PI;

    /// ISO 8608 Table (degree of roughness, geometric mean G_d(n₀)):
    /// A 16, B 64, C 256, D 1024, E 4096, F 16384, G 65536, H 262144 ×10⁻⁶ m³.
    #[test]
    fn class_reference_psds_follow_iso_8608() {
        let expected = [
            16.0, 64.0, 256.0, 1024.0, 4096.0, 16384.0, 65536.0, 262144.0,
        ];
        for (class, e) in RoadClass::ALL.iter().zip(expected) {
            assert!((class.reference_psd_m3() / (e * 1e-6) - 1.0).abs() < 1e-12);
        }
        assert_eq!(RoadClass::from_letter("c"), Some(RoadClass::C));
        assert_eq!(RoadClass::from_letter("I"), None);
        // Slope −2: a decade up in n is 100× down in G_d.
        assert!(
            (displacement_psd_m3(RoadClass::B, 1.0) / displacement_psd_m3(RoadClass::B, 0.1)
                - 0.01)
                .abs()
                < 1e-15
        );
    }

    /// The variance of the road between two wavenumbers is the same in space
    /// and in time (f = nV): ∫G(f)df over [n₁V, n₂V] = G_d(n₀)n₀²(1/n₁ − 1/n₂).
    #[test]
    fn temporal_psd_keeps_the_road_variance() {
        let (v, n1, n2) = (80.0 / 3.6, 0.05, 2.0);
        let grid = log_grid(n1 * v, n2 * v, 20001).unwrap();
        let g: Vec<f64> = grid
            .iter()
            .map(|&f| temporal_psd_m2_per_hz(RoadClass::C, f, v))
            .collect();
        let numeric = trapezoid(&grid, &g);
        let exact = RoadClass::C.reference_psd_m3() * 0.01 * (1.0 / n1 - 1.0 / n2);
        assert!((numeric / exact - 1.0).abs() < 1e-6, "{numeric} {exact}");
    }

    /// Deterministic time-domain check of the spectral sum: a road of
    /// sinusoids at f_k = k/T (k·0.25 Hz, 0.5–80 Hz) with amplitudes
    /// √(2 G(f_k) Δf) and seeded random phases; the body acceleration is the
    /// exact steady state Σ |H(f_k)| A_k sin(…+arg H); the W_k filter in time
    /// and its RMS over T = 40 s (whole periods of every component) must equal
    /// √(Σ |W_k|²|H|²G Δf) from `ride_comfort`.
    #[test]
    fn spectral_sum_equals_time_domain_weighting_of_a_harmonic_road() {
        let model = quarter_car_2dof();
        let (class, v, df) = (RoadClass::C, 80.0 / 3.6, 0.25);
        let freqs: Vec<f64> = (2..=320).map(|k| k as f64 * df).collect();
        let h: Vec<Complex<f64>> = freqs
            .iter()
            .map(|&f| {
                quarter_car_response(&model, 2.0 * PI * f)
                    .unwrap()
                    .body_acceleration
            })
            .collect();
        let comfort = ride_comfort(&freqs, &h, class, v).unwrap();
        let spectral = comfort
            .weighted_psd_m2_per_s4_per_hz
            .iter()
            .map(|g| g * df)
            .sum::<f64>()
            .sqrt();

        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2631);
        let comps: Vec<(f64, f64, f64)> = freqs
            .iter()
            .zip(&h)
            .map(|(&f, h)| {
                let amp = (2.0 * temporal_psd_m2_per_hz(class, f, v) * df).sqrt() * h.norm();
                (2.0 * PI * f, amp, rng.random::<f64>() * 2.0 * PI + h.arg())
            })
            .collect();
        let fs = 1000.0;
        let signal: Vec<f64> = (0..(60.0 * fs) as usize)
            .map(|i| {
                let t = i as f64 / fs;
                comps.iter().map(|(w, a, p)| a * (w * t + p).sin()).sum()
            })
            .collect();
        let time_domain = weighted_rms_m_per_s2(&signal, fs, 20.0).unwrap();
        eprintln!("a_w spectral {spectral:.5} m/s², time domain {time_domain:.5} m/s²");
        assert!((time_domain / spectral - 1.0).abs() < 2e-3);
    }

    /// With waviness 2, G(f) = G_d(n₀) n₀² V / f² while H_acc(f) does not
    /// depend on V: a_w ∝ √V, and a_w doubles per class (G_d × 4).
    #[test]
    fn scales_with_root_speed_and_class() {
        let model = quarter_car_2dof();
        let grid = log_grid(0.5, 80.0, 800).unwrap();
        let at = |c, v| {
            ride_comfort_of_model(&model, c, v, &grid)
                .unwrap()
                .weighted_rms_m_per_s2
        };
        let base = at(RoadClass::B, 20.0);
        assert!((at(RoadClass::B, 80.0) / base - 2.0).abs() < 1e-12);
        assert!((at(RoadClass::D, 20.0) / base - 4.0).abs() < 1e-12);
    }

    /// The trapezoidal integral converges on a log grid: 800 and 3200 points
    /// over 0.5–80 Hz agree to 0.1 %.
    #[test]
    fn integral_is_grid_converged_and_banded() {
        let model = quarter_car_2dof();
        let coarse = ride_comfort_of_model(
            &model,
            RoadClass::C,
            80.0 / 3.6,
            &log_grid(0.5, 80.0, 800).unwrap(),
        )
        .unwrap();
        let fine = ride_comfort_of_model(
            &model,
            RoadClass::C,
            80.0 / 3.6,
            &log_grid(0.5, 80.0, 3200).unwrap(),
        )
        .unwrap();
        eprintln!(
            "class C, 80 km/h: a_w = {:.4} m/s² (unweighted {:.4}), bands {:?}",
            fine.weighted_rms_m_per_s2, fine.unweighted_rms_m_per_s2, fine.comfort_bands
        );
        assert!((coarse.weighted_rms_m_per_s2 / fine.weighted_rms_m_per_s2 - 1.0).abs() < 1e-3);
        assert_eq!(
            fine.comfort_bands,
            comfort_bands(fine.weighted_rms_m_per_s2)
        );
        assert!(fine.weighted_rms_m_per_s2 < fine.unweighted_rms_m_per_s2);
    }

    #[test]
    fn mismatched_inputs_are_refused() {
        let err =
            ride_comfort(&[1.0, 2.0], &[Complex::new(1.0, 0.0)], RoadClass::A, 10.0).unwrap_err();
        assert_eq!(
            err.to_string(),
            "body acceleration response versus frequency grid: expected size 2, found 1"
        );
        assert!(
            ride_comfort(
                &[2.0, 1.0],
                &[Complex::new(1.0, 0.0); 2],
                RoadClass::A,
                10.0
            )
            .is_err()
        );
    }
}
