//! The speed map of one model against `speed_kmh`: each steady-state
//! amplitude on the sine road as a line, with the speeds that excite a
//! natural frequency marked on it.

use super::curves;
use crate::analysis::suite::ModelSpeedMap;
use crate::analysis::speed_map::SpeedMap;
use crate::viz::paths::analysis::{series, speed_map, SPEED_KMH, SPEED_QUANTITIES};
use crate::viz::series::model_colour;
use rerun::{RecordingStream, RecordingStreamResult};

/// The amplitudes of a map, in [`SPEED_QUANTITIES`] order.
fn amplitudes(m: &SpeedMap) -> [&[f64]; 5] {
    [&m.body_displacement_m, &m.wheel_displacement_m, &m.body_acceleration_m_per_s2, &m.suspension_travel_m, &m.tire_force_n]
}

/// Logs the speed map of model number `index`, `name`.
pub fn log_speed_map(rec: &RecordingStream, index: usize, name: &str, m: &ModelSpeedMap) -> RecordingStreamResult<()> {
    let colour = model_colour(index);
    let r = &m.map.road;
    let marks = &m.at_mode_speeds;
    let modes: Vec<String> = marks.speeds_km_h.iter().filter_map(|v| m.map.mode_speeds.iter().find(|s| s.speed_km_h == *v)).map(|s| format!("mode {} at {:.1} km/h", s.mode_index + 1, s.speed_km_h)).collect();
    let marker_name = format!("{name}: {}", if modes.is_empty() { "no mode excited in range".into() } else { modes.join(", ") });
    for (((q, title), line), at_modes) in SPEED_QUANTITIES.iter().zip(amplitudes(&m.map)).zip(amplitudes(marks)) {
        let plot = speed_map(q);
        let unit = title.rsplit_once('(').map_or("", |(_, u)| u.trim_end_matches(')'));
        let label = format!("{name} ({unit}), L_r = {} m, Y = {} m", r.wavelength_m, r.amplitude_m);
        curves::line(rec, &series(&plot, name), &label, colour, SPEED_KMH, &m.map.speeds_km_h, line.iter().copied())?;
        curves::markers(rec, &series(&plot, &format!("{name}/mode_speeds")), &marker_name, colour, SPEED_KMH, &marks.speeds_km_h, at_modes.iter().copied())?;
    }
    Ok(())
}
