//! Ride comfort: the W_k-weighted body acceleration PSD per model against
//! `frequency_hz`, and a markdown table of a_w with the ISO 2631-1 Annex C
//! comfort band(s).

use super::curves;
use crate::analysis::suite::{ModelAnalyses, SceneAnalyses};
use crate::viz::paths::analysis::{COMFORT_PSD, COMFORT_TABLE, FREQUENCY_MHZ, series};
use crate::viz::series::model_colour;
use rerun::{RecordingStream, RecordingStreamResult};
use std::fmt::Write;

/// Logs the weighted PSD of every model (colours by position).
pub fn log_psd(rec: &RecordingStream, models: &[ModelAnalyses]) -> RecordingStreamResult<()> {
    for (i, m) in models.iter().enumerate() {
        let r = &m.comfort;
        let label = format!("{}: a_w = {:.3} m/s²", m.name, r.weighted_rms_m_per_s2);
        curves::line(
            rec,
            &series(COMFORT_PSD, &m.name),
            &label,
            model_colour(i),
            FREQUENCY_MHZ,
            &r.frequencies_hz,
            r.weighted_psd_m2_per_s4_per_hz
                .iter()
                .map(|p| 10.0 * p.log10()),
        )?;
    }
    Ok(())
}

/// The comfort table (pure).
pub fn comfort_table(a: &SceneAnalyses) -> String {
    let mut md = format!(
        "## Ride comfort\n\nISO 8608 class {:?} road at {} km/h; body acceleration weighted by W_k (ISO 2631-1 Annex A), integrated spectrally.\n\n",
        a.comfort_class, a.comfort_speed_kmh
    );
    md.push_str("| model | a_w (m/s²) | unweighted RMS (m/s²) | comfort (ISO 2631-1 Annex C) |\n|---|---:|---:|---|\n");
    for m in &a.models {
        let c = &m.comfort;
        let bands: Vec<&str> = c.comfort_bands.iter().map(|b| b.label()).collect();
        let _ = writeln!(
            md,
            "| {} | {:.4} | {:.4} | {} |",
            m.name,
            c.weighted_rms_m_per_s2,
            c.unweighted_rms_m_per_s2,
            bands.join(" / ")
        );
    }
    md
}

/// Logs the comfort table.
pub fn log_table(rec: &RecordingStream, a: &SceneAnalyses) -> RecordingStreamResult<()> {
    rec.log_static(
        COMFORT_TABLE,
        &rerun::TextDocument::from_markdown(comfort_table(a)),
    )
}
