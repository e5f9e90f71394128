//! The `frame` template as written: a general plane frame for verifying the
//! FE core on textbook cases.
#![allow(missing_docs)] // every key is documented in scenes/README.md

use super::raw::{RawDamping, RawSection};
use serde::Deserialize;
use std::collections::BTreeMap;

/// `template = "frame"`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFrame {
    pub title: Option<String>,
    #[serde(default = "frame_name")]
    pub model_name: String,
    pub sections: BTreeMap<String, RawSection>,
    pub nodes: Vec<RawNode>,
    pub elements: Vec<RawElement>,
    #[serde(default)]
    pub supports: Vec<RawSupport>,
    #[serde(default)]
    pub ties: Vec<RawTie>,
    #[serde(default)]
    pub springs: Vec<RawSpring>,
    #[serde(default)]
    pub masses: Vec<RawMass>,
    pub damping: Option<RawDamping>,
    #[serde(default)]
    pub view: super::raw::RawView,
}

fn frame_name() -> String {
    "frame".into()
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawNode {
    pub name: String,
    pub at_m: [f64; 2],
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawElement {
    pub name: Option<String>,
    pub from: String,
    pub to: String,
    pub section: String,
    #[serde(default = "one")]
    pub divisions: i64,
    #[serde(default)]
    pub axial_force_n: f64,
    #[serde(default)]
    pub hinge_start: bool,
    #[serde(default)]
    pub hinge_end: bool,
}

fn one() -> i64 {
    1
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSupport {
    pub node: String,
    pub fix: Vec<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTie {
    pub nodes: [String; 2],
    pub dofs: Vec<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSpring {
    pub node: String,
    pub dof: String,
    pub to_node: Option<String>,
    pub to_dof: Option<String>,
    pub stiffness_n_per_m: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMass {
    pub node: String,
    pub mass_kg: f64,
    #[serde(default = "translations")]
    pub dofs: Vec<String>,
}

fn translations() -> Vec<String> {
    vec!["u".into(), "v".into()]
}
