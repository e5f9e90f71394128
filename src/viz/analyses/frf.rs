//! The frequency response per model against `frequency_hz`: the magnitude
//! of each channel as a line with the natural frequencies inside the grid
//! marked, and the phase (degrees, wrapped to (−180°, 180°]) as markers so
//! the wrap draws no false vertical line.

use super::curves;
use crate::analysis::frequency_response::QuarterCarResponse;
use crate::analysis::suite::ModelAnalyses;
use crate::viz::paths::analysis::{frf, series, Part, FREQUENCY_HZ, FRF_CHANNELS};
use crate::viz::series::model_colour;
use nalgebra::Complex;
use rerun::{RecordingStream, RecordingStreamResult};
use std::f64::consts::TAU;

/// The value of channel `key` in a response.
fn pick(r: &QuarterCarResponse, key: &str) -> Complex<f64> {
    match key {
        "body_displacement" => r.body_displacement,
        "wheel_displacement" => r.wheel_displacement,
        "body_acceleration" => r.body_acceleration,
        "suspension_deflection" => r.suspension_deflection,
        _ => r.tire_force,
    }
}

/// Logs the frequency response of model number `index`.
pub fn log_frf(rec: &RecordingStream, index: usize, m: &ModelAnalyses) -> RecordingStreamResult<()> {
    let (name, colour) = (&m.name, model_colour(index));
    let f = &m.frf.frequencies_hz;
    for (key, _) in FRF_CHANNELS {
        let c = m.frf.channel(key).expect("the frequency response has every quarter-car channel");
        let magnitude = frf(key, Part::Magnitude);
        curves::line(rec, &series(&magnitude, name), &format!("{name} |H| ({})", c.unit), colour, FREQUENCY_HZ, f, c.magnitudes())?;
        let phase = series(&frf(key, Part::Phase), name);
        curves::marker_style(rec, &phase, &format!("{name} arg H (°)"), colour, 1.5)?;
        curves::send(rec, &phase, FREQUENCY_HZ, f, c.phases_rad().into_iter().map(f64::to_degrees))?;
        let at: Vec<f64> = m.resonances.iter().map(|r| r.omega_rad_s / TAU).collect();
        let modes = m.resonances.iter().map(|r| format!("{:.2}", r.omega_rad_s / TAU)).collect::<Vec<_>>().join(", ");
        let label = format!("{name} natural frequencies {modes} Hz");
        curves::markers(rec, &series(&magnitude, &format!("{name}/modes")), &label, colour, FREQUENCY_HZ, &at, m.resonances.iter().map(|r| pick(&r.response, key).norm()))?;
    }
    Ok(())
}
