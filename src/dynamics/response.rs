//! One time-response run of a model at a speed, with the summary the thesis
//! reads off Figures 4.1–4.12: the steady-state amplitude of each channel
//! (fitted over the last whole periods of a sinusoidal road) and its peak.

use super::channels::channel_names;
use super::observer::{Fanout, Observer};
use super::road::RoadInput;
use super::simulate::{RunStats, SimulationError, SimulationSpec, simulate};
use super::steady_state::{SteadyStateObserver, whole_period_window_start};
use crate::model::Model;

/// The summary of one run.
#[derive(Debug, Clone)]
pub struct ResponseSummary {
    /// What the run cost.
    pub stats: RunStats,
    /// Excitation frequency ω_e = 2πV/L_r, rad/s (sinusoidal roads).
    pub excitation_rad_s: Option<f64>,
    /// Channel names (time first).
    pub names: Vec<String>,
    /// Steady-state amplitude per channel (sinusoidal roads), same order.
    pub amplitudes: Vec<Option<f64>>,
    /// Peak |value| per channel, same order.
    pub peaks: Vec<Option<f64>>,
}

impl ResponseSummary {
    /// Amplitude of channel `name`.
    pub fn amplitude(&self, name: &str) -> Option<f64> {
        self.names
            .iter()
            .position(|n| n == name)
            .and_then(|i| self.amplitudes[i])
    }

    /// Peak of channel `name`.
    pub fn peak(&self, name: &str) -> Option<f64> {
        self.names
            .iter()
            .position(|n| n == name)
            .and_then(|i| self.peaks[i])
    }
}

/// The fit uses whole periods within the last half of the run, after the
/// start-up transient (time constant 1/(ξω₁) ≈ 0.55 s for the thesis car).
pub const FIT_WINDOW_FRACTION: f64 = 0.5;

/// Runs `model` over `road`, handing every sample also to `extra`.
pub fn run_response(
    model: &Model,
    road: &RoadInput,
    spec: &SimulationSpec,
    extra: &mut dyn Observer,
) -> Result<ResponseSummary, SimulationError> {
    let outputs = model
        .outputs
        .as_ref()
        .ok_or_else(|| SimulationError::InvalidModel {
            model: model.name.clone(),
            reason: "it has no body or wheel to report".into(),
        })?;
    let excitation = road.excitation_rad_s();
    let window = excitation.and_then(|w| {
        whole_period_window_start(w, spec.duration_s, FIT_WINDOW_FRACTION * spec.duration_s)
    });
    let mut fit = SteadyStateObserver::new(
        outputs,
        excitation.unwrap_or(1.0),
        window.unwrap_or(f64::INFINITY),
    );
    let stats = simulate(model, road, spec, &mut Fanout(vec![&mut fit, extra]))?;
    let names = channel_names(outputs);
    let amplitudes = names
        .iter()
        .map(|n| window.and_then(|_| fit.amplitude(n)))
        .collect();
    let peaks = names.iter().map(|n| fit.peak(n)).collect();
    Ok(ResponseSummary {
        stats,
        excitation_rad_s: excitation,
        names,
        amplitudes,
        peaks,
    })
}
