//! The integration tests, one binary, grouped by intent. Unit tests of the
//! numerical kernels live next to the code (`cargo test --lib`).

mod actuation;
mod analysis;
mod bad_input;
mod closed_form;
mod cluster;
mod determinism;
mod exact_animation;
mod fuzz;
mod hardpoint_io;
mod invariants;
mod isolation;
mod kinematics;
mod large_mesh;
mod loads;
mod multibody;
mod numerical_guards;
mod presentation_files;
mod readme;
mod reference_frames;
mod response;
mod scenes;
mod sweep;
mod thesis;
mod util;
#[cfg(feature = "viz")]
mod viewer;
