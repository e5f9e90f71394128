//! The integration tests, one binary, grouped by intent. Unit tests of the
//! numerical kernels live next to the code (`cargo test --lib`).

mod util;
mod closed_form;
mod reference_frames;
mod response;
mod scenes;
mod thesis;
mod invariants;
mod loads;
mod readme;
#[cfg(feature = "viz")]
mod viewer;
mod analysis;
mod bad_input;
mod fuzz;
mod numerical_guards;
mod determinism;
