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
//! ## The dependency rule
//! The physics core (`scene`, `vehicle`, `fe`, `rigid`, `modal`, `damping`,
//! `dynamics`, `analysis`) and the viewer-free presentation layer (`drawing`,
//! `figures`, `animate`: plotters, tiny-skia, gif) use no viewer types. Only `viz`, built with the
//! `viz` feature, names `rerun` or `glam`; `cargo test --no-default-features
//! --lib` builds and tests the core alone.
#![warn(missing_docs)]

pub mod analysis;
pub mod animate;
pub mod cli;
pub mod damping;
pub mod drawing;
pub mod dynamics;
pub mod fe;
pub mod figures;
pub mod modal;
pub mod model;
pub mod rigid;
pub mod scene;
pub mod vehicle;
#[cfg(feature = "viz")]
pub mod viz;
