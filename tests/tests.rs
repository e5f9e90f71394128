//! The integration tests, one binary, grouped by intent. Unit tests of the
//! numerical kernels live next to the code (`cargo test --lib`).

mod actuation;
mod analysis;
mod animation_timing;
mod anti_roll_bar;
mod bad_input;
mod chrono_import;
mod closed_form;
mod cluster;
mod determinism;
mod exact_animation;
mod figure_content;
mod fuzz;
mod hardpoint_io;
mod invariants;
mod isolation;
mod kinematics;
mod large_mesh;
mod loads;
mod multibody;
mod multibody_exudyn;
mod multibody_linear;
mod numerical_guards;
mod optimize;
mod presentation_files;
mod provenance;
mod readme;
mod reference_frames;
mod response;
mod scenes;
mod slide_figures;
mod sweep;
mod thesis;
mod util;
#[cfg(feature = "viz")]
mod viewer;
