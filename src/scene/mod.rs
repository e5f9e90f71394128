//! Scenes: TOML files that name a template and give its numbers.
//!
//! Reading goes in three steps, each in its own file: `load` parses the TOML
//! and applies `--set` overrides (`overrides`), `raw`/`raw_frame` mirror the
//! keys with serde (unknown keys rejected), and `validate`/`validate_frame`
//! check every value and produce the SI scene below, which cannot hold a
//! missing key or an angle in degrees. `build` turns a scene into models.
//! Every key is documented in `scenes/README.md`.

pub mod build;
pub mod build_suspension;
pub mod durations;
pub mod error;
pub mod load;
pub mod overrides;
pub mod plain_words;
pub mod raw;
pub mod raw_frame;
pub mod reference_digest;
pub mod sanity;
pub mod suggest;
pub mod validate;
pub mod validate_actuation;
pub mod validate_anti_roll_bar;
pub mod validate_corner;
pub mod validate_damping;
pub mod validate_frame;
pub mod validate_multibody;
pub mod validate_section;
pub mod vehicle_class;

pub use error::SceneError;
pub use load::{THESIS_SCENE, load, load_embedded_thesis};

use crate::coil_spring::CoilSpring;
use crate::dynamics::road::RoadProfile;
use crate::dynamics::simulate::{IntegratorKind, SimulationSpec};
use crate::fe::element::Section;
use crate::fe::frame::Frame;
use crate::fe::wishbone::{Hardpoints, LinkForces};
use crate::model::Rayleigh;
use crate::rigid::QuarterCar;
use crate::vehicle::Vehicle;
use crate::vehicle::joint_forces::JointGeometry;
use std::collections::BTreeMap;

/// A validated scene.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The file it came from, for messages.
    pub file: String,
    /// Its title.
    pub title: String,
    /// The template and its data.
    pub kind: SceneKind,
}

/// The two templates.
#[derive(Debug, Clone)]
pub enum SceneKind {
    /// `double_wishbone`: the thesis quarter car.
    DoubleWishbone(Box<WishboneScene>),
    /// `frame`: a general plane frame.
    Frame(Box<FrameScene>),
}

/// How damping is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampingSpec {
    /// Damping ratio ξ of the first two modes (eq 3.39): the one the
    /// coefficients follow from, or with explicit ones the reported
    /// `reference_ratio`; `None` when there is none to report.
    pub ratio: Option<f64>,
    /// Explicit Rayleigh coefficients; when given they are used, and the
    /// coefficients from `ratio` are reported beside them.
    pub explicit: Option<Rayleigh>,
}

/// How a damper between body and wheel is given.
#[derive(Debug, Clone, PartialEq)]
pub enum DamperSpec {
    /// Linear, sized so that the rigid model's body mode has this ratio.
    BodyRatio(f64),
    /// A force–velocity law.
    Law(crate::dynamics::damper::DamperLaw),
}

/// The tyre's contact with the road.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TireContact {
    /// The thesis' linear tyre (it pulls the wheel down when unloaded).
    Linear,
    /// The tyre lifts off instead of pulling.
    Unilateral,
}

/// Where the link axial forces come from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LinkLoadSource {
    /// Given in the scene, N, tension positive.
    Explicit(LinkForces),
    /// From the vehicle load analysis at this speed, km/h.
    Vehicle {
        /// Vehicle speed, km/h.
        speed_kmh: f64,
    },
}

/// Time-response settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationSettings {
    /// Simulated time, s (5 s when not given).
    pub duration_s: f64,
    /// Whether `duration_s` was left out: bump and step roads then run
    /// until the event is over and settled ([`durations`]).
    pub duration_auto: bool,
    /// Output samples per second, Hz.
    pub output_hz: f64,
    /// Integrator.
    pub integrator: IntegratorKind,
    /// Relative tolerance of the adaptive integrator.
    pub relative_tolerance: f64,
    /// Absolute tolerance of the adaptive integrator.
    pub absolute_tolerance: f64,
    /// Step budget of the adaptive integrator.
    pub max_steps: usize,
}

impl SimulationSettings {
    /// The integrator's spec of these settings, from rest.
    pub fn spec(&self) -> SimulationSpec {
        SimulationSpec {
            duration_s: self.duration_s,
            output_hz: self.output_hz,
            integrator: self.integrator,
            rtol: self.relative_tolerance,
            atol: self.absolute_tolerance,
            max_steps: self.max_steps as u64,
            initial: None,
        }
    }
}

/// Viewer settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewSettings {
    /// Displacement magnification of drawn deformations.
    pub magnification: f64,
    /// Cycles each mode animates.
    pub mode_cycles: f64,
    /// Period of one mode animation cycle on its timeline, s.
    pub mode_period_s: f64,
    /// Fore–aft offset between models drawn side by side, m.
    pub model_spacing_m: f64,
    /// Rate of the 3-D frames on `sim_time`, Hz (plots get every output step).
    pub frame_hz: f64,
    /// Rate of the plotted time series, Hz (at most the output rate).
    pub plot_hz: f64,
    /// The lowest modes of each model that are displayed and animated.
    pub modes_per_model: usize,
}

/// Geometry used only for drawing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrawingGeometry {
    /// Wheel centre (lateral, vertical), m.
    pub wheel_center_m: [f64; 2],
    /// Tire radius, m.
    pub wheel_radius_m: f64,
    /// Tire width, m.
    pub tire_width_m: f64,
    /// Fore–aft distance between an A-arm's two inner pivots, m.
    pub arm_spread_m: f64,
    /// Upper spring seat on the body (lateral, vertical), m.
    pub spring_top_m: [f64; 2],
}

/// The `double_wishbone` template, validated.
#[derive(Debug, Clone)]
pub struct WishboneScene {
    /// Table 4.1 data.
    pub vehicle: Vehicle,
    /// Speeds analysed, km/h.
    pub speeds_kmh: Vec<f64>,
    /// Figure 2.10(b) link parameters used by the load analysis: those of
    /// the hardpoints, δ overridden where the scene says so.
    pub joints: JointGeometry,
    /// Figure 2.10(b) link parameters as the hardpoints give them.
    pub joints_from_hardpoints: JointGeometry,
    /// The 3-D corner (ISO 8855), the one description of the geometry.
    pub corner: crate::kinematics::Corner,
    /// Its kinematic design values.
    pub kinematics: crate::kinematics::Design,
    /// Motion ratios, wheel, ride rate and ride frequency at design.
    pub rates: crate::kinematics::Rates,
    /// Table 4.4 data.
    pub quarter_car: QuarterCar,
    /// Eq 3.12 coil data, if given.
    pub coil: Option<CoilSpring>,
    /// Table 4.5 link section.
    pub section: Section,
    /// Elements per arm.
    pub elements_per_arm: usize,
    /// The front-view projection of the corner: the FE and rigid models' plane.
    pub hardpoints: Hardpoints,
    /// Front-view drawing geometry, from the corner.
    pub drawing: DrawingGeometry,
    /// Rayleigh damping (all zero with `damping.model = "damper"`).
    pub damping: DampingSpec,
    /// The damper between body and wheel (`damping.model = "damper"`).
    pub damper: Option<DamperSpec>,
    /// Bump and rebound stops.
    pub stops: Option<crate::dynamics::nonlinear::elements::Stops>,
    /// Whether the tyre can lift off.
    pub tire_contact: TireContact,
    /// Link axial forces for `fe_loaded`.
    pub link_loads: LinkLoadSource,
    /// The multibody corner (`[multibody]`), validated; `None` without the table.
    pub multibody: Option<Box<crate::multibody::MultibodyParams>>,
    /// The anti-roll bar (`[anti_roll_bar]`) and the axle in roll; `None`
    /// without the table.
    pub anti_roll_bar: Option<AntiRollBarScene>,
    /// `vehicle.class`: the ranges of the sanity warnings.
    pub vehicle_class: vehicle_class::VehicleClass,
    /// The key that gave the spring rate: `quarter_car.spring_rate_n_per_m`
    /// (the coil) or `quarter_car.wheel_rate_n_per_m`, for messages.
    pub spring_rate_key: &'static str,
    /// Road.
    pub road: RoadProfile,
    /// Time response.
    pub simulation: SimulationSettings,
    /// The sanity warnings `[warnings] allow` silences (names of
    /// [`sanity::ALLOWABLE`]).
    pub allowed_warnings: Vec<String>,
    /// Viewer.
    pub view: ViewSettings,
    /// Published values to show beside computed ones.
    pub reference: Reference,
}

/// `[anti_roll_bar]`, validated, and what it gives the axle in roll.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AntiRollBarScene {
    /// The bar and its drop link.
    pub bar: crate::kinematics::anti_roll_bar::AntiRollBar,
    /// The axle's roll stiffness, the bar's motion ratios, the drop-link
    /// force at 1° and the roll gradient, at design.
    pub roll: crate::kinematics::axle_roll::AxleRoll,
}

/// Published values a scene shows beside computed ones.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Reference {
    /// Where they come from.
    pub source: Option<String>,
    /// Model name → natural frequencies, rad/s.
    pub natural_frequencies_rad_s: BTreeMap<String, Vec<f64>>,
    /// The digest of the car they were published for ([`reference_digest`]).
    pub inputs_digest: Option<String>,
    /// Why they are not shown, when the car differs.
    pub withheld: Option<String>,
}

/// The `frame` template, validated.
#[derive(Debug, Clone)]
pub struct FrameScene {
    /// Model name.
    pub model_name: String,
    /// The frame.
    pub frame: Frame,
    /// Damping, if any.
    pub damping: Option<DampingSpec>,
    /// Viewer.
    pub view: ViewSettings,
}
