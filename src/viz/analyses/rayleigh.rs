//! The Rayleigh damping curve ξ(ω) = a₁/(2ω) + a₂ω/2 per model against
//! `frequency_hz` (f = ω/2π), with the damping ratio of each mode inside
//! the plotted range marked.

use super::curves;
use crate::analysis::suite::ModelAnalyses;
use crate::viz::paths::analysis::{series, FREQUENCY_HZ, RAYLEIGH};
use crate::viz::series::model_colour;
use rerun::{RecordingStream, RecordingStreamResult};
use std::f64::consts::TAU;

/// Logs the damping curve of model number `index`.
pub fn log_rayleigh(rec: &RecordingStream, index: usize, m: &ModelAnalyses) -> RecordingStreamResult<()> {
    let (name, colour, c) = (&m.name, model_colour(index), &m.rayleigh);
    let f: Vec<f64> = c.frequencies_rad_s.iter().map(|w| w / TAU).collect();
    let label = format!("{name} ξ(ω), a₁ = {:.4} 1/s, a₂ = {:.6} s", c.damping.a1_per_s, c.damping.a2_s);
    curves::line(rec, &series(RAYLEIGH, name), &label, colour, FREQUENCY_HZ, &f, c.damping_ratios.iter().copied())?;
    let (lo, hi) = (f.first().copied().unwrap_or(0.0), f.last().copied().unwrap_or(0.0));
    let shown: Vec<_> = c.modes.iter().filter(|d| (lo..=hi).contains(&(d.natural_frequency_rad_s / TAU))).collect();
    let at: Vec<f64> = shown.iter().map(|d| d.natural_frequency_rad_s / TAU).collect();
    let ratios = shown.iter().map(|d| format!("ξ{} = {:.3}", d.mode_index + 1, d.damping_ratio)).collect::<Vec<_>>().join(", ");
    curves::markers(rec, &series(RAYLEIGH, &format!("{name}/modes")), &format!("{name} modes: {ratios}"), colour, FREQUENCY_HZ, &at, shown.iter().map(|d| d.damping_ratio))
}
