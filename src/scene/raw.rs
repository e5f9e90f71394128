//! The scene file as written: serde structs that mirror the TOML keys and
//! reject unknown ones. Nothing here is checked beyond its type; `validate`
//! turns it into the SI scene. Keys carry their unit in the name.
#![allow(missing_docs)] // every key is documented in scenes/README.md

use serde::Deserialize;

/// `template = "double_wishbone"`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawWishbone {
    pub title: Option<String>,
    pub vehicle: RawVehicle,
    #[serde(default)]
    pub joint_geometry: RawJointGeometry,
    pub quarter_car: RawQuarterCar,
    pub coil_spring: Option<RawCoilSpring>,
    pub links: RawLinks,
    pub hardpoints: RawHardpoints,
    pub damping: RawDamping,
    pub stops: Option<RawStops>,
    pub multibody: Option<RawMultibody>,
    pub anti_roll_bar: Option<RawAntiRollBar>,
    pub link_loads: RawLinkLoads,
    pub road: RawRoad,
    #[serde(default)]
    pub simulation: RawSimulation,
    #[serde(default)]
    pub view: RawView,
    #[serde(default)]
    pub reference: RawReference,
    #[serde(default)]
    pub warnings: RawWarnings,
}

/// `[warnings]`: sanity warnings the scene knows of and silences, by name.
#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct RawWarnings {
    #[serde(default)]
    pub allow: Vec<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawVehicle {
    /// `passenger`, `race` or `off_road`: the sanity warnings' ranges.
    pub class: Option<String>,
    pub mass_kg: f64,
    #[serde(default = "gravity")]
    pub gravity_m_s2: f64,
    pub width_m: f64,
    pub track_m: f64,
    pub height_m: f64,
    pub cg_height_m: f64,
    pub wheelbase_m: f64,
    pub cg_to_front_axle_m: f64,
    pub cg_to_rear_axle_m: f64,
    pub tire_road_friction: f64,
    pub curve_radius_m: f64,
    pub downhill_grade_deg: f64,
    #[serde(default)]
    pub bank_angle_deg: f64,
    pub rolling_resistance: f64,
    pub drag_coefficient: f64,
    pub air_density_kg_m3: f64,
    #[serde(default = "frontal_area_fraction")]
    pub frontal_area_fraction: f64,
    pub braking_deceleration_m_s2: f64,
    pub speeds_kmh: Vec<f64>,
}

fn gravity() -> f64 {
    9.81
}

fn frontal_area_fraction() -> f64 {
    0.80
}

/// The lever arms a, b, c, d follow from `[hardpoints]`; only δ may be overridden.
#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct RawJointGeometry {
    pub upper_link_angle_deg: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawQuarterCar {
    pub body_mass_kg: f64,
    pub wheel_mass_kg: f64,
    /// Exactly one of the coil rate and the wheel rate.
    pub spring_rate_n_per_m: Option<f64>,
    pub wheel_rate_n_per_m: Option<f64>,
    pub tire_rate_n_per_m: f64,
    pub tire_contact: Option<String>,
    /// The tyre's vertical damping (the multibody model), N·s/m.
    pub tire_damping_n_s_per_m: Option<f64>,
}

/// `[anti_roll_bar]`: a U-bar on the body and its drop link (issue 19 §2).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAntiRollBar {
    pub bar_pivot_m: [f64; 3],
    pub bar_arm_end_m: [f64; 3],
    pub drop_link_lower_m: [f64; 3],
    #[serde(default = "lower_arm")]
    pub drop_link_on: String,
    pub torsional_rate_n_m_per_deg: Option<f64>,
    pub diameter_m: Option<f64>,
    pub shear_modulus_pa: Option<f64>,
    pub active_length_m: Option<f64>,
}

fn lower_arm() -> String {
    "lower_arm".into()
}

/// `[multibody]`: the corner as a multibody system (issue 18).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMultibody {
    pub body_mass_kg: Option<f64>,
    pub lower_arm: Option<RawPart>,
    pub upper_arm: Option<RawPart>,
    pub upright: Option<RawPart>,
    pub spring: Option<RawMultibodySpring>,
}

/// One rigid part of `[multibody]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawPart {
    pub mass_kg: f64,
    pub com_m: [f64; 3],
    pub inertia_kg_m2: [f64; 6],
}

/// `[multibody] spring`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMultibodySpring {
    pub free_length_m: Option<f64>,
    pub deflection_m: Option<Vec<f64>>,
    pub force_n: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCoilSpring {
    pub wire_diameter_m: f64,
    pub shear_modulus_pa: f64,
    pub active_coils: f64,
    pub coil_radius_m: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSection {
    pub youngs_modulus_pa: f64,
    pub area_m2: f64,
    pub second_moment_m4: f64,
    pub density_kg_m3: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawLinks {
    pub section: RawSection,
    #[serde(default = "two")]
    pub elements_per_arm: i64,
}

fn two() -> i64 {
    2
}

/// One corner in 3-D, ISO 8855 (x forward, y left, z up), m.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawHardpoints {
    pub lca_front_m: [f64; 3],
    pub lca_rear_m: [f64; 3],
    pub lca_outer_m: [f64; 3],
    pub uca_front_m: [f64; 3],
    pub uca_rear_m: [f64; 3],
    pub uca_outer_m: [f64; 3],
    pub tierod_inner_m: [f64; 3],
    pub tierod_outer_m: [f64; 3],
    pub spring_lower_m: [f64; 3],
    pub spring_upper_m: [f64; 3],
    pub spring_arm: Option<String>,
    /// `"direct"` (default), `"pushrod"` or `"pullrod"`.
    pub actuation: Option<String>,
    /// `"lower_arm"`, `"upper_arm"` or `"upright"`.
    pub pushrod_on: Option<String>,
    pub pushrod_outer_m: Option<[f64; 3]>,
    pub pushrod_inner_m: Option<[f64; 3]>,
    pub rocker_pivot_m: Option<[f64; 3]>,
    pub rocker_axis_m: Option<[f64; 3]>,
    pub damper_lower_m: Option<[f64; 3]>,
    pub damper_upper_m: Option<[f64; 3]>,
    pub wheel_center_m: [f64; 3],
    pub spindle_inner_m: [f64; 3],
    pub tire_radius_m: f64,
    pub tire_width_m: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawDamping {
    pub model: Option<String>,
    pub ratio: Option<f64>,
    pub a1_per_s: Option<f64>,
    pub a2_s: Option<f64>,
    pub reference_ratio: Option<f64>,
    pub coefficient_n_s_per_m: Option<f64>,
    pub bump: Option<RawDamperBranch>,
    pub rebound: Option<RawDamperBranch>,
}

/// One branch of a damper force–velocity table.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawDamperBranch {
    pub velocity_m_s: Vec<f64>,
    pub force_n: Vec<f64>,
}

/// `[stops]`: bump and rebound stops on the suspension travel.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawStops {
    pub bump_travel_m: f64,
    pub rebound_travel_m: f64,
    pub bump_rate_n_per_m: f64,
    #[serde(default)]
    pub bump_cubic_n_per_m3: f64,
    pub rebound_rate_n_per_m: f64,
    #[serde(default)]
    pub rebound_cubic_n_per_m3: f64,
}

#[derive(Debug, Deserialize)]
#[serde(tag = "source", rename_all = "snake_case", deny_unknown_fields)]
pub enum RawLinkLoads {
    Explicit { upper_n: f64, lower_n: f64 },
    Vehicle { speed_kmh: f64 },
}

#[derive(Debug, Deserialize)]
#[serde(tag = "profile", rename_all = "snake_case", deny_unknown_fields)]
pub enum RawRoad {
    Sine {
        wavelength_m: f64,
        amplitude_m: f64,
    },
    Bump {
        length_m: f64,
        height_m: f64,
        start_m: f64,
    },
    Step {
        height_m: f64,
        start_m: f64,
    },
    Iso8608 {
        class: String,
        seed: u64,
    },
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSimulation {
    pub duration_s: Option<f64>,
    #[serde(default = "output_hz")]
    pub output_hz: f64,
    #[serde(default = "integrator")]
    pub integrator: String,
    #[serde(default = "rtol")]
    pub relative_tolerance: f64,
    #[serde(default = "atol")]
    pub absolute_tolerance: f64,
    #[serde(default = "max_steps")]
    pub max_steps: i64,
}

impl Default for RawSimulation {
    fn default() -> Self {
        RawSimulation {
            duration_s: None,
            output_hz: output_hz(),
            integrator: integrator(),
            relative_tolerance: rtol(),
            absolute_tolerance: atol(),
            max_steps: max_steps(),
        }
    }
}

fn output_hz() -> f64 {
    200.0
}
fn integrator() -> String {
    "auto".into()
}
fn rtol() -> f64 {
    1e-8
}
fn atol() -> f64 {
    1e-12
}
fn max_steps() -> i64 {
    5_000_000
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawView {
    #[serde(default = "magnification")]
    pub magnification: f64,
    #[serde(default = "mode_cycles")]
    pub mode_cycles: f64,
    #[serde(default = "mode_period_s")]
    pub mode_period_s: f64,
    #[serde(default = "model_spacing_m")]
    pub model_spacing_m: f64,
    #[serde(default = "frame_hz")]
    pub frame_hz: f64,
    #[serde(default = "plot_hz")]
    pub plot_hz: f64,
    #[serde(default = "modes_per_model")]
    pub modes_per_model: i64,
}

impl Default for RawView {
    fn default() -> Self {
        RawView {
            magnification: magnification(),
            mode_cycles: mode_cycles(),
            mode_period_s: mode_period_s(),
            model_spacing_m: model_spacing_m(),
            frame_hz: frame_hz(),
            plot_hz: plot_hz(),
            modes_per_model: modes_per_model(),
        }
    }
}

fn magnification() -> f64 {
    20.0
}
fn mode_cycles() -> f64 {
    3.0
}
fn mode_period_s() -> f64 {
    1.0
}
fn plot_hz() -> f64 {
    200.0
}
fn frame_hz() -> f64 {
    50.0
}
fn model_spacing_m() -> f64 {
    1.6
}
fn modes_per_model() -> i64 {
    4
}

/// Published values shown beside the computed ones (display only).
#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct RawReference {
    pub source: Option<String>,
    #[serde(default)]
    pub natural_frequencies_rad_s: std::collections::BTreeMap<String, Vec<f64>>,
    pub inputs_digest: Option<String>,
}
