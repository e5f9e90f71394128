//! Frequency response per unit road amplitude, solved directly from the
//! equation of motion (thesis eq 3.40) with harmonic road input
//! y_g = Y e^{iωt}, q = X Y e^{iωt}:
//!
//! ```text
//! (K + S − ω² M + iω C) X = r,    C = a₁ M + a₂ (K + S)   (eq 3.36)
//! ```
//!
//! by complex LU at each frequency (no modal truncation). Channels, each per
//! metre of road amplitude: body and wheel displacement transmissibility
//! X_body, X_wheel (m/m), body acceleration −ω² X_body (m/s² per m),
//! suspension deflection (probe · X, m/m) and dynamic tire force
//! k_t (1 − X_wheel) (N/m, compression positive). A damped tyre (the
//! multibody's linearisation, c_t) adds iωc_t to the wheel's road input and
//! to the tire force's k_t.

use nalgebra::{Complex, DMatrix, DVector};

use super::AnalysisError;
use crate::dynamics::Channel;
use crate::model::{Model, QuarterCarOutputs};

/// One complex output per grid frequency, per unit road amplitude.
#[derive(Debug, Clone, PartialEq)]
pub struct ComplexChannel {
    /// The channel's name, a [`Channel::key`].
    pub name: String,
    /// Unit of the values, a [`Channel::unit_per_road_m`]: `"m/m"`,
    /// `"(m/s²)/m"`, `"N/m"`.
    pub unit: String,
    /// The complex response at each grid frequency.
    pub values: Vec<Complex<f64>>,
}

impl ComplexChannel {
    /// Magnitudes |H|, in the channel's unit.
    pub fn magnitudes(&self) -> Vec<f64> {
        self.values.iter().map(|h| h.norm()).collect()
    }

    /// Phases arg H, rad, in (−π, π], relative to the road displacement.
    pub fn phases_rad(&self) -> Vec<f64> {
        self.values.iter().map(|h| h.arg()).collect()
    }
}

/// The quarter-car outputs at one frequency, per unit road amplitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuarterCarResponse {
    /// Body displacement transmissibility X_body, m/m.
    pub body_displacement: Complex<f64>,
    /// Wheel displacement transmissibility X_wheel, m/m.
    pub wheel_displacement: Complex<f64>,
    /// Body acceleration −ω² X_body, (m/s²)/m.
    pub body_acceleration: Complex<f64>,
    /// Suspension deflection, m/m, compression positive.
    pub suspension_deflection: Complex<f64>,
    /// Dynamic tire force k_t (1 − X_wheel), N/m, compression positive.
    pub tire_force: Complex<f64>,
}

impl QuarterCarResponse {
    /// The response of `channel` at `omega_rad_s` (the frequency this
    /// response was solved at): the road is 1, the body velocity iω X_body.
    pub fn value(&self, channel: Channel, omega_rad_s: f64) -> Complex<f64> {
        match channel {
            Channel::Road => Complex::new(1.0, 0.0),
            Channel::BodyDisplacement => self.body_displacement,
            Channel::BodyVelocity => self.body_displacement * Complex::new(0.0, omega_rad_s),
            Channel::BodyAcceleration => self.body_acceleration,
            Channel::WheelDisplacement => self.wheel_displacement,
            Channel::SuspensionDeflection => self.suspension_deflection,
            Channel::TireForce => self.tire_force,
        }
    }
}

/// A model's frequency response on a grid.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse {
    /// The model's name.
    pub model: String,
    /// The grid, Hz.
    pub frequencies_hz: Vec<f64>,
    /// The output channels ([`Channel::FREQUENCY_RESPONSE`]), each with one
    /// value per grid frequency.
    pub channels: Vec<ComplexChannel>,
}

impl FrequencyResponse {
    /// The values of `channel`, if present.
    pub fn channel(&self, channel: Channel) -> Option<&ComplexChannel> {
        self.channels.iter().find(|c| c.name == channel.key())
    }
}

/// `points` frequencies, Hz, spaced evenly in log f from `f_min_hz` to
/// `f_max_hz` inclusive.
pub fn log_grid(f_min_hz: f64, f_max_hz: f64, points: usize) -> Result<Vec<f64>, AnalysisError> {
    super::error::check_grid(
        "f_min_hz",
        "0 < f_min_hz < f_max_hz",
        f_min_hz,
        f_max_hz,
        points,
    )?;
    let ratio = (f_max_hz / f_min_hz).ln();
    Ok((0..points)
        .map(|i| f_min_hz * (ratio * i as f64 / (points - 1) as f64).exp())
        .collect())
}

/// The complex coordinate amplitudes X per unit road amplitude at
/// `omega_rad_s`: the solution of (K + S − ω²M + iωC) X = r.
pub fn coordinate_response(
    model: &Model,
    omega_rad_s: f64,
) -> Result<DVector<Complex<f64>>, AnalysisError> {
    let stiffness = model.total_stiffness();
    let damping = model.damping_matrix();
    solve_dynamic(&stiffness, &damping, model, omega_rad_s)
}

/// The quarter-car outputs per unit road amplitude at `omega_rad_s`.
pub fn quarter_car_response(
    model: &Model,
    omega_rad_s: f64,
) -> Result<QuarterCarResponse, AnalysisError> {
    let outputs = outputs_of(model)?;
    let x = coordinate_response(model, omega_rad_s)?;
    Ok(outputs_from(outputs, &x, omega_rad_s))
}

/// The frequency response of `model` at each of `frequencies_hz`: the
/// dense LU for small models, modal superposition for large ones
/// ([`super::modal_frf::ResponseSolver::new`]).
pub fn frequency_response(
    model: &Model,
    frequencies_hz: &[f64],
) -> Result<FrequencyResponse, AnalysisError> {
    super::modal_frf::ResponseSolver::new(model).frequency_response(frequencies_hz)
}

/// The response of `model` on `frequencies_hz` with `point` giving the
/// outputs at each ω.
pub(crate) fn response_on_grid(
    model: &Model,
    frequencies_hz: &[f64],
    mut point: impl FnMut(f64) -> Result<QuarterCarResponse, AnalysisError>,
) -> Result<FrequencyResponse, AnalysisError> {
    outputs_of(model)?;
    let mut points = Vec::with_capacity(frequencies_hz.len());
    for &f in frequencies_hz {
        let omega = 2.0 * std::f64::consts::PI * f;
        points.push(point(omega)?);
    }
    let channel = |c: Channel| ComplexChannel {
        name: c.key().into(),
        unit: c.unit_per_road_m().into(),
        values: points
            .iter()
            .zip(frequencies_hz)
            .map(|(p, f)| p.value(c, 2.0 * std::f64::consts::PI * f))
            .collect(),
    };
    Ok(FrequencyResponse {
        model: model.name.clone(),
        frequencies_hz: frequencies_hz.to_vec(),
        channels: Channel::FREQUENCY_RESPONSE.map(channel).to_vec(),
    })
}

pub(crate) fn outputs_of(model: &Model) -> Result<&QuarterCarOutputs, AnalysisError> {
    model
        .outputs
        .as_ref()
        .ok_or_else(|| AnalysisError::NoQuarterCarOutputs {
            model: model.name.clone(),
        })
}

pub(crate) fn solve_dynamic(
    stiffness: &DMatrix<f64>,
    damping: &DMatrix<f64>,
    model: &Model,
    omega_rad_s: f64,
) -> Result<DVector<Complex<f64>>, AnalysisError> {
    let n = model.dof_count();
    let dynamic = DMatrix::from_fn(n, n, |i, j| {
        Complex::new(
            stiffness[(i, j)] - omega_rad_s * omega_rad_s * model.mass[(i, j)],
            omega_rad_s * damping[(i, j)],
        )
    });
    let mut r = model.road_input_n_per_m.map(|v| Complex::new(v, 0.0));
    // a damped tyre: the road's velocity iω·y_g through c_t on the wheel
    if let Some(o) = model
        .outputs
        .as_ref()
        .filter(|o| o.tire_damping_n_s_per_m != 0.0)
    {
        r[o.wheel_dof] += Complex::new(0.0, omega_rad_s * o.tire_damping_n_s_per_m);
    }
    let x = dynamic
        .lu()
        .solve(&r)
        .ok_or(AnalysisError::SingularDynamicStiffness {
            frequency_hz: omega_rad_s / (2.0 * std::f64::consts::PI),
        })?;
    if x.iter().all(|v| v.re.is_finite() && v.im.is_finite()) {
        Ok(x)
    } else {
        Err(AnalysisError::SingularDynamicStiffness {
            frequency_hz: omega_rad_s / (2.0 * std::f64::consts::PI),
        })
    }
}

pub(crate) fn outputs_from(
    outputs: &QuarterCarOutputs,
    x: &DVector<Complex<f64>>,
    omega_rad_s: f64,
) -> QuarterCarResponse {
    let body = x[outputs.body_dof];
    let wheel = x[outputs.wheel_dof];
    let deflection = outputs
        .suspension_deflection
        .weights
        .iter()
        .zip(x.iter())
        .map(|(w, xi)| xi * *w)
        .sum();
    QuarterCarResponse {
        body_displacement: body,
        wheel_displacement: wheel,
        body_acceleration: body * (-omega_rad_s * omega_rad_s),
        suspension_deflection: deflection,
        tire_force: if outputs.tire_damping_n_s_per_m == 0.0 {
            (Complex::new(1.0, 0.0) - wheel) * outputs.tire_stiffness_n_per_m
        } else {
            (Complex::new(1.0, 0.0) - wheel)
                * Complex::new(
                    outputs.tire_stiffness_n_per_m,
                    omega_rad_s * outputs.tire_damping_n_s_per_m,
                )
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::test_models::*;
    use std::f64::consts::PI;

    /// Body-mode peak of |X_body| and wheel-mode peak of |X_wheel| sit near the
    /// damped natural frequencies ω_d = ω_n √(1 − ξ²), ξ from eq 3.37. Base
    /// excitation through the tire and stiffness-proportional damping move a
    /// transmissibility peak off ω_d by a few per cent at ξ ≈ 0.2, hence 5 %.
    #[test]
    fn peaks_sit_near_the_damped_resonances() {
        let model = quarter_car_2dof();
        let omega_n = crate::modal::solve(&model).unwrap().omega_rad_s;
        let damped: Vec<f64> = omega_n
            .iter()
            .map(|&w| w * (1.0 - model.damping.ratio_at(w).powi(2)).sqrt())
            .collect();
        let peak_rad_s = |name: Channel, lo_hz: f64, hi_hz: f64| {
            let grid = log_grid(lo_hz, hi_hz, 4000).unwrap();
            let r = frequency_response(&model, &grid).unwrap();
            let mags = r.channel(name).unwrap().magnitudes();
            let j = (0..mags.len())
                .max_by(|&a, &b| mags[a].total_cmp(&mags[b]))
                .unwrap();
            assert!(j > 0 && j < mags.len() - 1, "{name}: peak at the grid edge");
            2.0 * PI * grid[j]
        };
        let body_peak = peak_rad_s(Channel::BodyDisplacement, 0.5, 4.0);
        let wheel_peak = peak_rad_s(Channel::WheelDisplacement, 6.0, 30.0);
        eprintln!(
            "body peak {body_peak:.4} vs ω_d {:.4}; wheel peak {wheel_peak:.4} vs ω_d {:.4}",
            damped[0], damped[1]
        );
        assert!((body_peak / damped[0] - 1.0).abs() < 0.05);
        assert!((wheel_peak / damped[1] - 1.0).abs() < 0.05);
    }

    /// The closed form of docs/derivations.md (Section 4.2.2, L_r = 6 m, ω_e
    /// of eq 3.34): |X_body| = 0.1935 at 80 km/h and 0.0885 at 120 km/h (0.05 %).
    #[test]
    fn transmissibility_at_thesis_speeds() {
        let model = quarter_car_2dof();
        for (speed_km_h, expected) in [(80.0, 0.1935), (120.0, 0.0885)] {
            let omega = 2.0 * PI * (speed_km_h / 3.6) / thesis_road().wavelength_m;
            let x = quarter_car_response(&model, omega)
                .unwrap()
                .body_displacement
                .norm();
            eprintln!("{speed_km_h} km/h: |X_body| = {x:.6}");
            assert!((x / expected - 1.0).abs() < 5e-4, "{speed_km_h} km/h: {x}");
        }
    }

    #[test]
    fn log_grid_is_geometric_and_inclusive() {
        let g = log_grid(0.5, 80.0, 5).unwrap();
        assert!((g[0] - 0.5).abs() < 1e-15 && (g[4] - 80.0).abs() < 1e-12);
        let r = g[1] / g[0];
        assert!(g.windows(2).all(|w| (w[1] / w[0] - r).abs() < 1e-12));
        assert_eq!(
            log_grid(2.0, 1.0, 5).unwrap_err().to_string(),
            "parameter f_min_hz = 2 must satisfy: 0 < f_min_hz < f_max_hz"
        );
    }

    #[test]
    fn model_without_outputs_is_refused() {
        let mut model = quarter_car_2dof();
        model.outputs = None;
        assert_eq!(
            frequency_response(&model, &[1.0]).unwrap_err(),
            AnalysisError::NoQuarterCarOutputs {
                model: "rigid".into()
            }
        );
    }
}
