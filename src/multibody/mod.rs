//! The corner as a multibody system (issue 18, the physics core): the
//! sprung body on a vertical guide, the two wishbones turning about their
//! pivot axes, the unsprung body (upright + spindle + wheel + tyre) held by
//! the two ball joints and the tie rod, with the spring and damper along
//! their 3-D lines, a vertical tyre spring and gravity on every part.
//! Derivation and equation numbers: docs/multibody.md.
//!
//! Formulation: minimal coordinates q = (z_b, s), body heave and the wheel
//! centre's travel relative to the body, through the exact 3-D linkage
//! solution of [`crate::kinematics`] — exact at any amplitude the linkage
//! reaches, no constraint drift. Mass matrix from the velocity Jacobians of
//! every part (eq 10), quadratic velocity terms from their analytic
//! derivatives along s (eqs 6, 8, 11).
//!
//! | file | what |
//! |---|---|
//! | [`params`] | parts, spring, damper, tyre, gravity; defaults; validation (eqs 1–3) |
//! | [`spring`] | the spring's force law: linear or a piecewise-linear table (eq 12) |
//! | [`error`] | the typed errors: field and violated constraint |
//! | [`channels`] | the response's columns under the names, their peaks and RMS |
//! | [`motion`] | the kinematic state at one travel, velocity Jacobians and their derivatives (eqs 4–9) |
//! | [`model`] | mass matrix, velocity terms, generalized forces, energy (eqs 10–17) |
//! | [`joints`] | the force at every joint from Newton–Euler on each part (eqs 18–21) |
//! | [`statics`] | the static equilibrium under gravity (eqs 22–24) |
//! | [`linear`] | M, C, K at rest, natural frequencies, damping ratios, mode shapes (eqs 25–28) |
//! | [`linear_model`] | that linearisation as a [`crate::model::Model`] in (z_b, z_w) for `frf`, `speed-map`, `comfort`, the sweep |
//! | [`simulate`] | the time response over a road, tyre lift-off and stop contacts located (eqs 29–30) |
//! | `stepping` | one stretch of the integration, the reach watch, the event test (eqs 29–30) |
//!
//! Entry points for the integration into the scene and commands:
//! [`MultibodyParams::with_defaults`] (from a kinematics [`crate::kinematics::Corner`]
//! and quarter-car data) or the struct filled from `[multibody]`;
//! [`Multibody::new`] validates it ([`ParamsError`] names the key);
//! [`static_equilibrium`] (the `static_equilibrium` JSON block: travel,
//! spring length and force, tyre load, joint forces; a free length with no
//! equilibrium in reach is a [`ParamsError::NoEquilibrium`]);
//! [`linear::linearise`] and [`linear::Linearised::modes`] (M, C, K for
//! `modes`, `frf`, …); [`simulate::simulate`] (the time response, with
//! [`simulate::SimulationError::LeftReach`] keeping the samples so far).
//!
//! Not modelled (docs/multibody.md §9): lateral and longitudinal tyre
//! forces; the tyre's vertical force acts on the vertical line through the
//! wheel centre; the rack is fixed to the body; bushings are rigid.
//!
//! This module uses only `kinematics`, `dynamics::dopri` (the integrator),
//! `dynamics::damper` (the damper law), `dynamics::nonlinear::elements`
//! (the stop law), `model` (the linear model type) and nalgebra; no command, scene,
//! viewer or drawing types.

pub mod channels;
pub mod error;
pub mod joints;
pub mod linear;
pub mod linear_model;
pub mod model;
pub mod motion;
pub mod params;
pub mod simulate;
pub mod spring;
pub mod statics;
mod stepping;

pub use error::ParamsError;
pub use model::{Multibody, RoadPoint};
pub use params::{Inertia, MultibodyParams, Part, Spring, TireContact};
pub use spring::SpringLaw;
pub use statics::{StaticEquilibrium, static_equilibrium};

#[cfg(test)]
mod tests;
