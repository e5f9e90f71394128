//! Suspension kinematics of one double wishbone corner in 3-D: the
//! hardpoints (ISO 8855 frame), the exact position solution (a rigid upright
//! on two ball joints and a tie rod, each arm turning about its pivot axis,
//! Newton's method with the analytic Jacobian), the standard K&C outputs
//! against bump, roll and rack travel, and the motion ratios and wheel rate
//! that feed the quarter car. Derivations and conventions: docs/kinematics.md.
//!
//! Small public surface for the other parts of the program:
//! - [`design::design`]: design-point values of a corner (motion ratios,
//!   camber gain, bump steer, roll-centre height, static geometry);
//! - [`design::Rates`]: wheel rate k·MR², ride rate, ride frequency;
//! - [`curves::bump`], [`curves::roll`], [`curves::steer`]: the sweeps;
//! - [`solver::Linkage`]: one pose at a time;
//! - [`follow::Follower`]: a travel history frame by frame (the animations);
//! - [`anti_roll_bar`], [`axle_roll`]: the anti-roll bar driven by the
//!   corner and the axle's roll stiffness and roll gradient.
//!
//! No viewer types here: the module uses nalgebra only.

pub mod actuation;
pub mod anti_roll_bar;
pub mod axle_roll;
pub mod corner;
pub mod curves;
pub mod design;
pub mod follow;
pub mod metrics;
pub mod rocker;
pub mod scene;
pub mod solver;
pub mod sweep;

pub use corner::{Corner, Part, SpringArm};
pub use design::{Design, Rates, design};

#[cfg(test)]
pub(crate) mod tests;
#[cfg(test)]
mod tests_rocker;
#[cfg(test)]
mod tests_roll;
