//! The speed map against `speed_kmh`: per model each steady-state
//! amplitude on the sine road as a line, and per plot one mark series at the
//! speeds that excite a natural frequency.

use super::curves;
use crate::analysis::speed_map::SpeedMap;
use crate::analysis::suite::ModelAnalyses;
use crate::viz::paths::analysis::{MARKS, SPEED_KMH, SPEED_QUANTITIES, series, speed_map};
use crate::viz::series::model_colour;
use rerun::{RecordingStream, RecordingStreamResult};

/// The amplitudes of a map, in [`SPEED_QUANTITIES`] order.
fn amplitudes(m: &SpeedMap) -> [&[f64]; 5] {
    [
        &m.body_displacement_m,
        &m.wheel_displacement_m,
        &m.body_acceleration_m_per_s2,
        &m.suspension_travel_m,
        &m.tire_force_n,
    ]
}

/// Logs the speed maps of the models that have one (colours by position).
pub fn log_speed_map(rec: &RecordingStream, models: &[ModelAnalyses]) -> RecordingStreamResult<()> {
    for (k, (q, _)) in SPEED_QUANTITIES.iter().enumerate() {
        let plot = speed_map(q);
        let mut at = Vec::new();
        for (i, m) in models.iter().enumerate() {
            let Some(map) = &m.speed_map else { continue };
            let r = &map.map.road;
            let label = format!(
                "{}, sine road L_r = {} m, Y = {} m",
                m.name, r.wavelength_m, r.amplitude_m
            );
            curves::line(
                rec,
                &series(&plot, &m.name),
                &label,
                model_colour(i),
                SPEED_KMH,
                &map.map.speeds_km_h,
                amplitudes(&map.map)[k].iter().copied(),
            )?;
            at.extend(
                map.at_mode_speeds
                    .speeds_km_h
                    .iter()
                    .copied()
                    .zip(amplitudes(&map.at_mode_speeds)[k].iter().copied()),
            );
        }
        if models.iter().any(|m| m.speed_map.is_some()) {
            curves::marks(
                rec,
                &series(&plot, MARKS),
                "speeds exciting a natural frequency",
                SPEED_KMH,
                at,
            )?;
        }
    }
    Ok(())
}
