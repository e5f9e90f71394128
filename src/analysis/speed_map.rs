//! Speed map: the steady-state response to a sinusoidal road of wavelength
//! L_r and amplitude Y as the vehicle speed V varies. The road excites at
//! ω_e = 2πV/L_r (thesis eq 3.34), so each natural frequency ω_n is excited
//! at the speed V_n = ω_n L_r / (2π).
//!
//! Amplitudes are |H(ω_e)| · Y with H from [`super::frequency_response`].

use std::f64::consts::PI;

use super::AnalysisError;
use super::modal_frf::ResponseSolver;
use crate::dynamics::Channel;
use crate::model::Model;

/// Metres per second in one km/h.
pub const M_PER_S_PER_KM_H: f64 = 1.0 / 3.6;

/// A sinusoidal road profile y_g(x) = Y sin(2πx / L_r) (thesis Section 4.2.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SinusoidalRoad {
    /// Wavelength L_r, m.
    pub wavelength_m: f64,
    /// Amplitude Y, m.
    pub amplitude_m: f64,
}

/// The speed that excites one natural frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeSpeed {
    /// Mode number, 0-based, in ascending frequency order.
    pub mode_index: usize,
    /// Natural frequency ω_n, rad/s.
    pub natural_frequency_rad_s: f64,
    /// The speed V_n = ω_n L_r / (2π), km/h.
    pub speed_km_h: f64,
}

/// Response amplitudes versus speed.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedMap {
    /// The road.
    pub road: SinusoidalRoad,
    /// The speed grid, km/h.
    pub speeds_km_h: Vec<f64>,
    /// Excitation frequency ω_e at each speed, rad/s.
    pub excitation_frequencies_rad_s: Vec<f64>,
    /// Body displacement amplitude, m.
    pub body_displacement_m: Vec<f64>,
    /// Body acceleration amplitude, m/s².
    pub body_acceleration_m_per_s2: Vec<f64>,
    /// Wheel displacement amplitude, m.
    pub wheel_displacement_m: Vec<f64>,
    /// Suspension deflection amplitude, m.
    pub suspension_deflection_m: Vec<f64>,
    /// Dynamic tire force amplitude, N.
    pub tire_force_n: Vec<f64>,
    /// The speed exciting each natural frequency.
    pub mode_speeds: Vec<ModeSpeed>,
}

impl SpeedMap {
    /// The amplitude series of each [`Channel::FREQUENCY_RESPONSE`] channel, in
    /// that order.
    pub fn columns(&self) -> [(Channel, &[f64]); 5] {
        [
            (Channel::BodyDisplacement, &self.body_displacement_m),
            (Channel::WheelDisplacement, &self.wheel_displacement_m),
            (Channel::BodyAcceleration, &self.body_acceleration_m_per_s2),
            (Channel::SuspensionDeflection, &self.suspension_deflection_m),
            (Channel::TireForce, &self.tire_force_n),
        ]
    }
}

/// Excitation frequency ω_e = 2πV/L_r, rad/s (eq 3.34).
pub fn excitation_frequency_rad_s(speed_m_s: f64, wavelength_m: f64) -> f64 {
    2.0 * PI * speed_m_s / wavelength_m
}

/// The speed V = ω L_r / (2π), m/s, at which the road excites `omega_rad_s`.
pub fn exciting_speed_m_s(omega_rad_s: f64, wavelength_m: f64) -> f64 {
    omega_rad_s * wavelength_m / (2.0 * PI)
}

/// `points` speeds, km/h, evenly spaced from `min_km_h` to `max_km_h` inclusive.
pub fn speed_grid_km_h(
    min_km_h: f64,
    max_km_h: f64,
    points: usize,
) -> Result<Vec<f64>, AnalysisError> {
    super::error::check_grid(
        "min_km_h",
        "0 < min_km_h < max_km_h",
        min_km_h,
        max_km_h,
        points,
    )?;
    let step = (max_km_h - min_km_h) / (points - 1) as f64;
    Ok((0..points).map(|i| min_km_h + step * i as f64).collect())
}

/// The speed map of `model` on `road` at each of `speeds_km_h`, marking the
/// speeds that excite `natural_frequencies_rad_s` (ascending).
pub fn speed_map(
    model: &Model,
    road: SinusoidalRoad,
    speeds_km_h: &[f64],
    natural_frequencies_rad_s: &[f64],
) -> Result<SpeedMap, AnalysisError> {
    let solver = ResponseSolver::new(model);
    speed_map_with(&solver, road, speeds_km_h, natural_frequencies_rad_s)
}

/// [`speed_map`] with a given solver (one decomposition for many maps).
pub fn speed_map_with(
    solver: &ResponseSolver,
    road: SinusoidalRoad,
    speeds_km_h: &[f64],
    natural_frequencies_rad_s: &[f64],
) -> Result<SpeedMap, AnalysisError> {
    if !(road.wavelength_m > 0.0) {
        return Err(AnalysisError::InvalidParameter {
            name: "wavelength_m",
            constraint: "wavelength_m > 0",
            value: road.wavelength_m,
        });
    }
    let y = road.amplitude_m;
    let mut map = SpeedMap {
        road,
        speeds_km_h: speeds_km_h.to_vec(),
        excitation_frequencies_rad_s: Vec::with_capacity(speeds_km_h.len()),
        body_displacement_m: Vec::with_capacity(speeds_km_h.len()),
        body_acceleration_m_per_s2: Vec::with_capacity(speeds_km_h.len()),
        wheel_displacement_m: Vec::with_capacity(speeds_km_h.len()),
        suspension_deflection_m: Vec::with_capacity(speeds_km_h.len()),
        tire_force_n: Vec::with_capacity(speeds_km_h.len()),
        mode_speeds: mode_speeds(natural_frequencies_rad_s, road.wavelength_m),
    };
    for &v in speeds_km_h {
        let omega = excitation_frequency_rad_s(v * M_PER_S_PER_KM_H, road.wavelength_m);
        let h = solver.quarter_car_response(omega)?;
        map.excitation_frequencies_rad_s.push(omega);
        map.body_displacement_m.push(h.body_displacement.norm() * y);
        map.body_acceleration_m_per_s2
            .push(h.body_acceleration.norm() * y);
        map.wheel_displacement_m
            .push(h.wheel_displacement.norm() * y);
        map.suspension_deflection_m
            .push(h.suspension_deflection.norm() * y);
        map.tire_force_n.push(h.tire_force.norm() * y);
    }
    Ok(map)
}

/// The speed that excites each of `natural_frequencies_rad_s` on a road of
/// wavelength `wavelength_m`.
pub fn mode_speeds(natural_frequencies_rad_s: &[f64], wavelength_m: f64) -> Vec<ModeSpeed> {
    natural_frequencies_rad_s
        .iter()
        .enumerate()
        .map(|(mode_index, &w)| ModeSpeed {
            mode_index,
            natural_frequency_rad_s: w,
            speed_km_h: exciting_speed_m_s(w, wavelength_m) / M_PER_S_PER_KM_H,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::frequency_response::frequency_response;
    use crate::analysis::test_models::{quarter_car_2dof, thesis_road};

    /// Eq 3.34 inverted: 2π V_n / L_r = ω_n for every mode; the thesis' rigid
    /// model (ω = 9.101, 80.190 rad/s) is excited at 31.3 and 275.6 km/h.
    #[test]
    fn mode_speeds_excite_their_natural_frequencies() {
        let model = quarter_car_2dof();
        let w = crate::modal::solve(&model).unwrap().omega_rad_s;
        let speeds = mode_speeds(&w, thesis_road().wavelength_m);
        for s in &speeds {
            let omega_e = 2.0 * PI * (s.speed_km_h / 3.6) / thesis_road().wavelength_m;
            assert!((omega_e / w[s.mode_index] - 1.0).abs() < 1e-14);
        }
        eprintln!("mode speeds: {speeds:?}");
        assert!((speeds[0].speed_km_h - 9.101 * 6.0 * 3.6 / (2.0 * PI)).abs() < 0.01);
    }

    /// The thesis' excitation frequencies (Section 4.2.2): 23.272 and 34.908
    /// rad/s at 80 and 120 km/h on L_r = 6 m (printed to 3 decimals, rounded
    /// up; exact 23.2711 and 34.9066).
    #[test]
    fn excitation_frequencies_match_the_thesis() {
        let w80 = excitation_frequency_rad_s(80.0 * M_PER_S_PER_KM_H, 6.0);
        let w120 = excitation_frequency_rad_s(120.0 * M_PER_S_PER_KM_H, 6.0);
        assert!(
            (w80 - 23.272).abs() < 1.5e-3 && (w120 - 34.908).abs() < 1.5e-3,
            "{w80} {w120}"
        );
    }

    /// Speed map at 80 and 120 km/h equals the frequency response at ω_e
    /// times Y; body amplitudes are 0.1935·Y and 0.0885·Y (the closed form of
    /// docs/derivations.md).
    #[test]
    fn amplitudes_equal_the_frequency_response_at_the_excitation() {
        let model = quarter_car_2dof();
        let map = speed_map(&model, thesis_road(), &[80.0, 120.0], &[]).unwrap();
        let freqs_hz: Vec<f64> = map
            .excitation_frequencies_rad_s
            .iter()
            .map(|w| w / (2.0 * PI))
            .collect();
        let fr = frequency_response(&model, &freqs_hz).unwrap();
        let y = thesis_road().amplitude_m;
        for j in 0..2 {
            for (c, amplitudes) in map.columns() {
                let at = fr.channel(c).unwrap().values[j].norm() * y;
                assert!((amplitudes[j] / at - 1.0).abs() < 1e-12, "{c}");
            }
        }
        for (j, expected) in [(0, 0.1935), (1, 0.0885)] {
            assert!((map.body_displacement_m[j] / (expected * y) - 1.0).abs() < 5e-4);
        }
        eprintln!(
            "80/120 km/h: body {:?} m, acc {:?} m/s², deflection {:?} m, tire {:?} N",
            map.body_displacement_m,
            map.body_acceleration_m_per_s2,
            map.suspension_deflection_m,
            map.tire_force_n
        );
    }

    #[test]
    fn speed_grid_is_even_and_inclusive() {
        let g = speed_grid_km_h(5.0, 200.0, 40).unwrap();
        assert_eq!(g.len(), 40);
        assert!((g[0] - 5.0).abs() < 1e-12 && (g[39] - 200.0).abs() < 1e-12);
        assert!(speed_grid_km_h(0.0, 200.0, 40).is_err());
    }
}
