//! The Rerun visualisation: the only module that names `rerun` (built with
//! the `viz` feature). It reads solved models, loads and simulation samples
//! and never feeds anything back into the physics.
//!
//! - [`paths`]: every entity path and timeline name.
//! - [`geometry`]: the static shapes (body box, road ribbon); the moving
//!   parts come from [`crate::drawing`].
//! - [`scene3d`]: the 3-D suspension drawn from the exact kinematics
//!   ([`mod@crate::drawing::exact_rig`]) — static shapes moved by transforms.
//! - [`labels`]: where the hardpoint names stand, clear of each other.
//! - [`modes`]: the displayed modes' animations, all on `sim_time`.
//! - [`series`]: time-series plots on `sim_time`.
//! - [`table`]: the markdown frequency/loads/scene summary.
//! - [`analyses`]: frequency response, speed map, load sweep, damping curve,
//!   ride comfort and the buckling mode, each on a sequence timeline in a
//!   named integer unit, and the static figures as images.
//! - [`kinematics`]: the Kinematics tab — the corner through bump travel on
//!   the sequence timeline `travel_mm`, with its curves.
//! - [`mod@blueprint`]: the default layout, logged by hand through
//!   [`blueprint_tree`] so views carry cameras and legend settings.
//! - [`recording`]: the entry — setup logging and the simulation observer.
//!
//! Frame: ISO 8855 vehicle axes, x forward, y left, z up
//! (`ViewCoordinates::FLU`); the suspension plane is y–z, plane coordinate 0
//! is lateral y and 1 is height z; the models stand side by side across (y).

pub mod analyses;
pub mod blueprint;
pub mod blueprint_tree;
pub mod geometry;
pub mod kinematics;
pub mod labels;
pub mod modes;
pub mod paths;
pub mod recording;
pub mod scene3d;
pub mod series;
pub mod sweep;
pub mod table;
pub mod tabs;

pub use analyses::log_analyses;
pub use kinematics::log_kinematics;
pub use recording::{RerunObserver, log_setup};
