//! # wishbone
//!
//! A quarter-car double wishbone suspension after the thesis "Dynamic analysis
//! of double wishbone suspension": vehicle load cases (Ch. 2), the rigid 2-DOF
//! model and the plane-frame finite-element model with flexible, axially
//! loaded links (Ch. 3), their natural frequencies, mode shapes and response
//! to a road, streamed to the Rerun viewer.
//!
//! ## Conventions
//! - SI units everywhere inside; a quantity's unit is in its name
//!   (`mass_kg`, `stiffness_n_per_m`) or documented at the field.
//! - The plane of the suspension is the vehicle's y–z plane (ISO 8855: x
//!   forward, y left, z up). Plane-frame coordinates are (lateral, vertical).
//! - Axial forces are tension positive.
//!
//! ## The modules, in layer order
//! Each module uses only those above it (tests and the test-support module
//! [`dynamics::reference_models`] aside).
//!
//! | layer | module | what it is |
//! |---|---|---|
//! | data | [`atomic_file`] | files that appear whole or not at all (a temporary file beside the target, renamed) |
//! | data | [`model`] | a linear model as the matrices of eq 3.40: M, K, S, Rayleigh C, road input r, output probes |
//! | data | [`provenance`] | what every output records of its inputs: program version, scene file and its SHA-256, the overrides |
//! | data | [`model_id`] | the models of the double wishbone template: rigid, fe, fe_loaded |
//! | numerics | [`linalg`] | variable-band (skyline) matrices, subspace iteration and Lanczos for the lowest modes of large models |
//! | physics | [`vehicle`] | vehicle load cases, wheel loads and ball-joint forces (Ch. 2) |
//! | physics | [`coil_spring`] | the coil spring rate (eq 3.12) |
//! | physics | [`rigid`] | the rigid-link 2-DOF quarter car (Section 3.3.2) |
//! | physics | [`fe`] | plane-frame finite elements and the FE double wishbone (Sections 3.2, 3.3.3) |
//! | physics | [`modal`] | natural frequencies and mode shapes (Section 3.5.1) |
//! | physics | [`damping`] | Rayleigh coefficients from damping ratios (Section 3.3.4) |
//! | physics | [`dynamics`] | roads, the damper, tyre contact and stops, linear and nonlinear time integration of the response (Section 3.5.2) |
//! | physics | [`kinematics`] | the 3-D corner: exact linkage solution over bump, roll and steer, K&C outputs, motion ratios (docs/kinematics.md) |
//! | physics | [`multibody`] | the corner as a multibody system in minimal coordinates: statics with joint forces, linearisation, time response (docs/multibody.md) |
//! | input | [`scene`] | scene files: parse, validate, build the models |
//! | input | [`hardpoints`] | hardpoint files of other tools (Adams/Car `.sub`, `name,x,y,z` tables) in and out: frames, units, the imported scene |
//! | analyses | [`analysis`] | frequency response, speed map, load sweep to buckling, ride comfort |
//! | studies | [`sweep`] | design studies over scene keys: grid / Latin hypercube, metric groups, shards, files, Pareto front |
//! | presentation | [`drawing`] | the parts of a drawn suspension as plain 2-D polylines (front / iso), mode captions |
//! | presentation | [`figures`] | static figures with plotters (SVG, PNG) |
//! | presentation | [`animate`] | CPU-rendered GIF / MP4 animations (tiny-skia, gif, ffmpeg) |
//! | viewer | `viz` (feature `viz`) | logging everything to Rerun |
//! | program | [`cli`] | the `wishbone` commands |
//!
//! ## Where each thesis equation is implemented
//!
//! | eqs | what | module · function |
//! |---|---|---|
//! | 2.1–2.4 | static axle and wheel loads | [`vehicle::static_loads::static_loads`] |
//! | 2.5–2.6 | Case 1, braking on level ground | [`vehicle::load_cases::braking_level`] |
//! | 2.7–2.12 | Case 2, cornering on a bank | [`vehicle::load_cases::cornering`] |
//! | 2.13–2.14 | Case 3, downhill grade | [`vehicle::load_cases::downhill`] |
//! | 2.15–2.23 | Case 4, braking downhill (2.19–2.20: [`vehicle::load_cases::drag_n`]) | [`vehicle::load_cases::downhill_braking`] |
//! | Table 4.2 | dynamic wheel load G_dyn, S_dyn | [`vehicle::wheel_load::dynamic_wheel_load`] |
//! | 2.24–2.26 | ball-joint forces A, B (2.24 corrected) | [`vehicle::joint_forces::joint_forces`] |
//! | 3.1–3.5 | element shape functions (drawing a bent member) | [`fe::layout::local_displacement`] |
//! | 3.6 | element elastic stiffness | [`fe::element::local_elastic_stiffness`] |
//! | 3.8 | element geometric stiffness | [`fe::element::local_geometric_stiffness`] |
//! | 3.10 | element consistent mass | [`fe::element::local_consistent_mass`] |
//! | 3.11 | spring element | [`fe::frame::Spring`], added in [`fe::assembly::assemble`] |
//! | 3.12 | coil spring rate | [`coil_spring::CoilSpring::rate_n_per_m`] |
//! | 3.13–3.20 | rotation to global axes | [`fe::element::rotation`], [`fe::element::to_global`] |
//! | 3.21–3.33 | rigid 2-DOF model (3.30: its equation of motion) | [`rigid::rigid_model`] |
//! | 3.34 | road excitation frequency ω_e = 2πV/L_r | [`dynamics::road::RoadInput::excitation_rad_s`], [`analysis::speed_map::excitation_frequency_rad_s`] |
//! | 3.36 | Rayleigh damping matrix | [`model::Model::damping_matrix`] |
//! | 3.37 | modal damping ratio | [`model::Rayleigh::ratio_at`] |
//! | 3.38 | a₁, a₂ from two ratios | [`damping::rayleigh_for_two_modes`] |
//! | 3.39 | a₁, a₂ from one ratio | [`damping::rayleigh_equal_ratio`] |
//! | 3.40 | equation of motion | [`model::Model`]; harmonic steady state: [`analysis::frequency_response::coordinate_response`] |
//! | 3.41 | natural frequencies, mode shapes | [`modal::solve`] |
//! | 3.42–3.47 | time response in first-order form | [`dynamics::simulate()`] (exact: [`dynamics::exact`], Runge–Kutta as in the thesis: [`dynamics::dopri`]) |
//!
//! ## The dependency rule
//! The physics core (`model`, `linalg`, `vehicle`, `coil_spring`, `rigid`, `fe`,
//! `modal`, `damping`, `dynamics`, `kinematics`, `multibody`, `scene`, `hardpoints`, `analysis`,
//! `sweep`) and the viewer-free presentation layer (`drawing`, `figures`,
//! `animate`: plotters, tiny-skia, gif) use no viewer types.
//! Only `viz` and the viewer parts of `cli` (`cli/run.rs`, the `run`
//! command, and `cli/sinks.rs`, where its recording goes), all built with the
//! `viz` feature, name the `rerun` crate; `cargo test --no-default-features
//! --lib` builds and tests the core alone.
#![warn(missing_docs)]

pub mod analysis;
pub mod animate;
pub mod atomic_file;
pub mod cli;
pub mod coil_spring;
pub mod damping;
pub mod drawing;
pub mod dynamics;
pub mod fe;
pub mod figures;
pub mod hardpoints;
pub mod kinematics;
pub mod linalg;
pub mod modal;
pub mod model;
pub mod model_id;
pub mod multibody;
pub mod provenance;
pub mod rigid;
pub mod scene;
pub mod sweep;
pub mod vehicle;
#[cfg(feature = "viz")]
pub mod viz;
