//! The speed map against `speed_kmh`: per model each steady-state
//! amplitude on the sine road as a line, and per plot one mark series at the
//! speeds that excite a natural frequency.

use super::curves;
use crate::analysis::suite::ModelAnalyses;
use crate::dynamics::Channel;
use crate::viz::paths::analysis::{MARKS, SPEED_KMH, series, speed_map};
use crate::viz::series::model_colour;
use rerun::{RecordingStream, RecordingStreamResult};

/// Logs the speed maps of the models that have one (colours by position).
pub fn log_speed_map(rec: &RecordingStream, models: &[ModelAnalyses]) -> RecordingStreamResult<()> {
    for (k, &channel) in Channel::FREQUENCY_RESPONSE.iter().enumerate() {
        let plot = speed_map(channel);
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
                map.map.columns()[k].1.iter().copied(),
            )?;
            at.extend(
                map.at_mode_speeds
                    .speeds_km_h
                    .iter()
                    .copied()
                    .zip(map.at_mode_speeds.columns()[k].1.iter().copied()),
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
