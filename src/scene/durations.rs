//! How long a run lasts when `simulation.duration_s` is left out: a bump or
//! step road runs until the wheel has passed the event and
//! the body mode has settled, five time constants 1/(ξ₁ω₁) of the rigid
//! model's first mode (e^−5 < 1 % of the transient left); other roads run
//! [`super::validate::DEFAULT_DURATION_S`].

use super::WishboneScene;
use super::build::SolvedModel;
use super::validate::{DEFAULT_DURATION_S, MAX_DURATION_S};
use crate::dynamics::road::RoadProfile;
use crate::dynamics::simulate::SimulationSpec;

/// Time constants of the body mode allowed for settling.
pub const SETTLING_TIME_CONSTANTS: f64 = 5.0;

/// The time the body mode takes to settle, s: 5/(ξ₁ω₁) of the first model's
/// first mode (the rigid model of a `double_wishbone` scene), at least 1 s.
pub fn settling_s(models: &[SolvedModel]) -> f64 {
    let Some(m) = models.first() else {
        return DEFAULT_DURATION_S;
    };
    let (w, phi) = (m.modes.omega_rad_s[0], m.modes.shape(0));
    let xi = m.model.damping_ratio(w, &phi);
    if xi <= 0.0 {
        return DEFAULT_DURATION_S;
    }
    (SETTLING_TIME_CONSTANTS / (xi * w)).max(1.0)
}

/// The integrator's spec of a run at `speed_kmh`: the scene's settings with
/// the duration of [`run_duration_s`]. Every command that simulates the
/// scene's road (`run`, `simulate`, `figures`, `animate`) runs this spec.
pub fn run_spec(s: &WishboneScene, models: &[SolvedModel], speed_kmh: f64) -> SimulationSpec {
    SimulationSpec {
        duration_s: run_duration_s(s, models, speed_kmh),
        ..s.simulation.spec()
    }
}

/// The simulated time of a run at `speed_kmh`, s: the scene's duration, or
/// for a bump or step road with no duration given, the time to the event's
/// end plus [`settling_s`], rounded up to 0.1 s.
pub fn run_duration_s(s: &WishboneScene, models: &[SolvedModel], speed_kmh: f64) -> f64 {
    event_duration_s(s, speed_kmh, || settling_s(models))
}

/// [`run_duration_s`] with the settling time `settle_s` of another model
/// (the multibody's own first mode), asked for only on a bump or step road.
pub fn event_duration_s(s: &WishboneScene, speed_kmh: f64, settle_s: impl FnOnce() -> f64) -> f64 {
    if !s.simulation.duration_auto {
        return s.simulation.duration_s;
    }
    let end_m = match s.road {
        RoadProfile::Bump {
            length_m, start_m, ..
        } => start_m + length_m,
        RoadProfile::Step { start_m, .. } => start_m,
        _ => return s.simulation.duration_s,
    };
    let v = speed_kmh / 3.6;
    if v <= 0.0 {
        return s.simulation.duration_s;
    }
    let t = end_m / v + settle_s();
    ((t * 10.0).ceil() / 10.0).min(MAX_DURATION_S)
}
