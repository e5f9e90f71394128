//! Viewer-independent drawings of the suspension for the static figures and
//! the CPU-rendered animations (no `rerun`, no `glam`): the parts of one
//! model — body, chassis brackets, A-arms, upright, coil spring, tire, rim,
//! road — as polylines in plain `f64`, for a displacement or a mode shape,
//! projected to a front view (the suspension plane of the thesis' Fig. 3.5)
//! or an isometric one, and the captions of the modes.
//!
//! - [`rig`]: the drawing geometry, read from a scene through one adapter,
//!   [`rig::front_rig`].
//! - [`mod@parts`]: the parts of a drawn state in 3-D (x forward, y left, z up).
//! - [`mod@project`]: front and iso projections to 2-D.
//! - [`mod@exact_rig`], [`mod@exact_parts`], [`exact_animation`]: the exact-kinematic
//!   drawing of a state (the linkage solved for the wheel's travel relative
//!   to the body), frame by frame, warning once where it is out of reach.
//! - [`coil`]: the coil spring between its seats (viewer and CPU drawings).
//! - [`caption`]: mode number, name, f, ξ, thesis value; overdamped modes.

pub mod caption;
pub mod coil;
pub mod exact_animation;
pub mod exact_parts;
pub mod exact_rig;
pub mod parts;
pub mod project;
pub mod rig;

pub use caption::{ModeCaption, mode_captions};
pub use exact_animation::ExactAnimation;
pub use exact_parts::exact_parts;
pub use exact_rig::{ExactRig, ExactState, exact_rig, exact_state};
pub use parts::{
    DrawnState, MODE_AMPLITUDE_M, Part, PartKind, Stroke, draw_model, drawn_state, mode_scale,
    parts, picture_bounds,
};
pub use project::{View, project};
pub use rig::{FrontRig, front_rig};
