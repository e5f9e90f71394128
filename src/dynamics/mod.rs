//! Response to base excitation, thesis Sections 3.4 and 3.5.2: road profiles,
//! integrators of M q̈ + C q̇ + (K + S) q = r · y_g(t), and the output channels.
//!
//! - [`road`], [`iso8608`]: what the tire rolls over.
//! - [`system`]: the validated matrices shared by the integrators;
//!   [`system_error`]: why a model cannot be integrated.
//! - [`exact`] (default, with [`expm`]; its loop batched for large models
//!   in `exact_batch`), [`dopri`], [`newmark`]: integrators.
//! - [`channel`]: the output quantities (key, unit, title).
//! - [`observer`], [`channels`], [`steady_state`]: the streaming results.
//! - [`simulate`](mod@simulate): the run loop.
//! - [`damper`], [`nonlinear`]: the damper law, tyre lift-off, stops, and
//!   the event-locating and Newton integrators for them.
//! - [`reference_models`]: hand-built systems for tests and benchmarks.

pub mod channel;
pub mod channels;
pub mod damper;
pub mod dopri;
pub mod exact;
mod exact_batch;
pub mod expm;
pub mod iso8608;
pub mod newmark;
pub mod nonlinear;
pub mod observer;
pub mod reference_models;
pub mod response;
pub mod ride_metrics;
pub mod road;
pub mod simulate;
pub mod steady_state;
pub mod system;
pub mod system_error;

#[cfg(test)]
mod fe_tests;
#[cfg(test)]
mod tests;

pub use channel::Channel;
pub use channels::{ChannelSample, Channels, channel_names};
pub use iso8608::{Iso8608Class, Iso8608Road};
pub use observer::{Discard, Observer, Sample};
pub use road::{RoadInput, RoadProfile};
pub use simulate::{IntegratorKind, RunStats, SimulationError, SimulationSpec, simulate};
pub use steady_state::SteadyStateObserver;
