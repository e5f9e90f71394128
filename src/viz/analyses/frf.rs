//! The frequency response against `frequency_hz`: per model the magnitude
//! of each channel as a line and the phase (degrees, wrapped to
//! (−180°, 180°]) as markers, so the wrap draws no false vertical line; per
//! magnitude plot one mark series at every model's natural frequencies
//! inside the grid.

use super::curves;
use crate::analysis::suite::ModelAnalyses;
use crate::viz::paths::analysis::{FREQUENCY_MHZ, FRF_CHANNELS, MARKS, Part, frf, series};
use crate::viz::series::model_colour;
use rerun::{RecordingStream, RecordingStreamResult};
use std::f64::consts::TAU;

/// Logs the frequency response of every model (colours by position).
pub fn log_frf(rec: &RecordingStream, models: &[ModelAnalyses]) -> RecordingStreamResult<()> {
    for (key, _) in FRF_CHANNELS {
        let magnitude = frf(key, Part::Magnitude);
        for (i, m) in models.iter().enumerate() {
            let (name, colour, f) = (&m.name, model_colour(i), &m.frf.frequencies_hz);
            let c = m
                .frf
                .channel(key)
                .expect("the frequency response has every quarter-car channel");
            curves::line(
                rec,
                &series(&magnitude, name),
                name,
                colour,
                FREQUENCY_MHZ,
                f,
                c.magnitudes().into_iter().map(curves::db),
            )?;
            let phase = series(&frf(key, Part::Phase), name);
            curves::marker_style(rec, &phase, name, colour, 1.5)?;
            curves::send(
                rec,
                &phase,
                FREQUENCY_MHZ,
                f,
                c.phases_rad().into_iter().map(f64::to_degrees),
            )?;
        }
        let at = models
            .iter()
            .flat_map(|m| {
                m.resonances.iter().map(|r| {
                    (
                        r.omega_rad_s / TAU,
                        curves::db(r.response.value(key, r.omega_rad_s).norm()),
                    )
                })
            })
            .collect();
        curves::marks(
            rec,
            &series(&magnitude, MARKS),
            "natural frequencies",
            FREQUENCY_MHZ,
            at,
        )?;
    }
    Ok(())
}
