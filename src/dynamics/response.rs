//! One time-response run of a model at a speed, with the summary the thesis
//! reads off Figures 4.1–4.12: the steady-state amplitude of each channel
//! (fitted over the last whole periods of a sinusoidal road) and its peak.

use super::channel::Channel;
use super::channels::channel_names;
use super::nonlinear::SwitchEvent;
use super::observer::{Fanout, Observer};
use super::ride_metrics::{RideMetrics, RideSummary};
use super::road::RoadInput;
use super::simulate::{RunStats, SimulationError, SimulationSpec, simulate_reporting};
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
    /// Road holding, travel and comfort figures.
    pub ride: RideSummary,
    /// The static wheel load the tyre figures refer to, N.
    pub static_load_n: f64,
    /// When the wheel first left the ground and for how long in all, s: from
    /// located events with a unilateral tyre; with the linear tyre, the
    /// output samples where it would have had to pull.
    pub lift_off: Option<(f64, f64)>,
    /// Switching instants of the nonlinear path (empty for linear runs).
    pub events: Vec<SwitchEvent>,
}

impl ResponseSummary {
    /// Amplitude of `channel`.
    pub fn amplitude(&self, channel: Channel) -> Option<f64> {
        self.index(channel).and_then(|i| self.amplitudes[i])
    }

    /// Peak of `channel`.
    pub fn peak(&self, channel: Channel) -> Option<f64> {
        self.index(channel).and_then(|i| self.peaks[i])
    }

    fn index(&self, channel: Channel) -> Option<usize> {
        self.names.iter().position(|n| n == channel.column())
    }
}

/// The fit uses whole periods within the last half of the run, after the
/// start-up transient (time constant 1/(ξω₁) ≈ 0.55 s for the thesis car).
pub const FIT_WINDOW_FRACTION: f64 = 0.5;

/// Runs `model` over `road`, handing every sample also to `extra`;
/// `static_load_n` is the static wheel load the tyre figures refer to.
pub fn run_response(
    model: &Model,
    road: &RoadInput,
    spec: &SimulationSpec,
    static_load_n: f64,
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
    let mut ride = RideMetrics::new(outputs, static_load_n, 1.0 / spec.output_hz);
    let (stats, report) = simulate_reporting(
        model,
        road,
        spec,
        &mut Fanout(vec![&mut fit, &mut ride, extra]),
    )?;
    let events = report.map(|r| r.events).unwrap_or_default();
    let lift_off = if outputs.tire_static_load_n.is_some() {
        airborne(&events, stats.output_steps as f64 / spec.output_hz)
    } else {
        ride.first_unloaded_s.map(|t| (t, ride.unloaded_s))
    };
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
        ride: ride.summary(),
        static_load_n,
        lift_off,
        events,
    })
}

/// First lift-off and total time airborne from the tyre's switching
/// instants, up to `end_s`.
pub fn airborne(events: &[SwitchEvent], end_s: f64) -> Option<(f64, f64)> {
    let mut first = None;
    let mut since = None;
    let mut total = 0.0;
    for e in events.iter().filter(|e| e.element == "tyre") {
        if e.engaged {
            first.get_or_insert(e.t_s);
            since = Some(e.t_s);
        } else if let Some(t0) = since.take() {
            total += e.t_s - t0;
        }
    }
    if let Some(t0) = since {
        total += end_s - t0;
    }
    first.map(|f| (f, total))
}
