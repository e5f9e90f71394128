//! What `wishbone simulate` says about the steady state of a sinusoidal run,
//! beside the time-domain fit ([`crate::dynamics::response`]): whether the
//! run has settled (its last two periods give the same amplitude to
//! [`SETTLED_RELATIVE`], [`SettlingCheck`]) and the exact steady-state
//! amplitude the fit tends to, |H(ω_e)|·Y from the frequency response
//! (thesis eq 3.40 at ω_e of eq 3.34, [`quarter_car_response`]).

use crate::analysis::frequency_response::quarter_car_response;
use crate::dynamics::Channel;
use crate::dynamics::road::RoadProfile;
use crate::dynamics::steady_state::{SETTLED_RELATIVE, SettlingCheck};
use crate::model::Model;
use serde_json::{Map, Value, json};

/// The channels of the summary, in order; their JSON keys are
/// [`Channel::column`].
pub const SUMMARY_KEYS: [Channel; 6] = Channel::SUMMARY;

/// The steady state of one sinusoidal run.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyState {
    /// The exact harmonic amplitude per [`SUMMARY_KEYS`] channel.
    pub harmonic: Vec<f64>,
    /// |A_last − A_previous|/A_last of the last two whole periods per
    /// channel; `None` if the run is shorter than two periods.
    pub change: Option<Vec<f64>>,
}

impl SteadyState {
    /// The exact amplitude of `channel`.
    pub fn harmonic(&self, channel: Channel) -> Option<f64> {
        SUMMARY_KEYS
            .iter()
            .position(|k| *k == channel)
            .map(|i| self.harmonic[i])
    }

    /// The largest change over the channels; `None` if unknown.
    pub fn largest_change(&self) -> Option<f64> {
        self.change
            .as_ref()
            .map(|c| c.iter().copied().fold(0.0, f64::max))
    }

    /// Whether every channel has settled to [`SETTLED_RELATIVE`].
    pub fn settled(&self) -> bool {
        self.largest_change().is_some_and(|c| c <= SETTLED_RELATIVE)
    }

    /// The JSON object of the contract: `harmonic_amplitude` per key,
    /// `last_two_periods_relative_change` per key, `settled`.
    pub fn to_json(&self) -> Value {
        let per_key = |v: &[f64]| {
            SUMMARY_KEYS
                .iter()
                .zip(v)
                .map(|(k, x)| (k.column().to_string(), json!(x)))
                .collect::<Map<_, _>>()
        };
        json!({
            "harmonic_amplitude": per_key(&self.harmonic),
            "last_two_periods_relative_change": self.change.as_deref().map(per_key),
            "settled": self.settled(),
            "settled_relative": SETTLED_RELATIVE,
        })
    }
}

/// A settling check for `model` on `road` for a run that ends at `end_s`,
/// or `None` if the road is no sine or the run holds fewer than two periods.
pub fn settling_check(
    model: &Model,
    road: &crate::dynamics::road::RoadInput,
    end_s: f64,
) -> Option<SettlingCheck> {
    let w = road.excitation_rad_s()?;
    SettlingCheck::new(model.outputs.as_ref()?, w, end_s)
}

/// The steady state of `model` at `omega_rad_s` on `profile` (a sine), with
/// the run's settling `check`; `None` for other roads or a model without
/// quarter-car outputs.
pub fn steady_state(
    model: &Model,
    profile: &RoadProfile,
    omega_rad_s: Option<f64>,
    check: Option<&SettlingCheck>,
) -> Option<SteadyState> {
    let RoadProfile::Sine { amplitude_m, .. } = profile else {
        return None;
    };
    let w = omega_rad_s?;
    let h = quarter_car_response(model, w).ok()?;
    let harmonic = SUMMARY_KEYS
        .map(|c| h.value(c, w).norm() * amplitude_m)
        .to_vec();
    let change = check.and_then(|c| {
        SUMMARY_KEYS
            .iter()
            .map(|&k| c.relative_change(k))
            .collect::<Option<Vec<f64>>>()
    });
    Some(SteadyState { harmonic, change })
}
