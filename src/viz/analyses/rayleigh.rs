//! The Rayleigh damping curve ξ(ω) = a₁/(2ω) + a₂ω/2 per model against
//! `frequency_hz` (f = ω/2π), with every model's modes inside the plotted
//! range marked at their damping ratio.

use super::curves;
use crate::analysis::suite::ModelAnalyses;
use crate::model::Rayleigh;
use crate::viz::paths::analysis::{FREQUENCY_MHZ, MARKS, RAYLEIGH, series};
use crate::viz::series::model_colour;
use rerun::{RecordingStream, RecordingStreamResult};
use std::f64::consts::TAU;

/// Logs the damping curve of every model (colours by position); nothing
/// where no model has Rayleigh damping (a curve of zeros says nothing).
pub fn log_rayleigh(rec: &RecordingStream, models: &[ModelAnalyses]) -> RecordingStreamResult<()> {
    if models.iter().all(|m| m.rayleigh.damping == Rayleigh::NONE) {
        return Ok(());
    }
    let mut at = Vec::new();
    for (i, m) in models.iter().enumerate() {
        let c = &m.rayleigh;
        let f: Vec<f64> = c.frequencies_rad_s.iter().map(|w| w / TAU).collect();
        let label = format!(
            "{}: a₁ = {:.4} 1/s, a₂ = {:.6} s",
            m.name, c.damping.a1_per_s, c.damping.a2_s
        );
        curves::line(
            rec,
            &series(RAYLEIGH, &m.name),
            &label,
            model_colour(i),
            FREQUENCY_MHZ,
            &f,
            c.damping_ratios.iter().copied(),
        )?;
        let (lo, hi) = (
            f.first().copied().unwrap_or(0.0),
            f.last().copied().unwrap_or(0.0),
        );
        at.extend(
            c.modes
                .iter()
                .map(|d| (d.natural_frequency_rad_s / TAU, d.damping_ratio))
                .filter(|(f, _)| (lo..=hi).contains(f)),
        );
    }
    curves::marks(
        rec,
        &series(RAYLEIGH, MARKS),
        "modes' damping ratios",
        FREQUENCY_MHZ,
        at,
    )
}
