//! Every entity path and timeline name of the recording, in one place, so the
//! logging code and the blueprint cannot drift apart.
//!
//! Layout of the entity tree:
//! ```text
//! /sim/<speed>/<model>/…           3-D time response (timeline `sim_time`)
//! /plots/<speed>/<quantity>/…      time series (timeline `sim_time`)
//! /modes/<model>/mode_<n>/…        mode animations (timeline `mode_<model>_<n>`)
//! /table                           the markdown summary (static)
//! ```

/// The time-response timeline, seconds of simulated time.
pub const SIM_TIME: &str = "sim_time";
/// Root of the 3-D time response.
pub const SIM: &str = "sim";
/// Root of the plots.
pub const PLOTS: &str = "plots";
/// Root of the mode animations.
pub const MODES: &str = "modes";
/// The markdown summary.
pub const TABLE: &str = "table";

/// A speed as a path segment, e.g. `80_kmh`.
pub fn speed(speed_kmh: f64) -> String {
    format!("{}_kmh", speed_kmh.round() as i64)
}

/// The 3-D subtree of one speed: `/sim/80_kmh`.
pub fn sim_speed(speed_kmh: f64) -> String {
    format!("{SIM}/{}", speed(speed_kmh))
}

/// The 3-D subtree of one model at one speed: `/sim/80_kmh/rigid`.
pub fn sim_model(speed_kmh: f64, model: &str) -> String {
    format!("{}/{model}", sim_speed(speed_kmh))
}

/// The plots of one speed: `/plots/80_kmh`.
pub fn plots_speed(speed_kmh: f64) -> String {
    format!("{PLOTS}/{}", speed(speed_kmh))
}

/// One plotted quantity (a [`QUANTITIES`] key) at one speed.
pub fn plot(speed_kmh: f64, quantity: &str) -> String {
    format!("{}/{quantity}", plots_speed(speed_kmh))
}

/// The plotted quantities: path segment and view title (with unit).
pub const QUANTITIES: [(&str, &str); 5] = [
    (DISPLACEMENT, "Road, wheel and body displacement (m)"),
    ("body_velocity", "Body velocity (m/s)"),
    ("body_acceleration", "Body acceleration (m/s²)"),
    ("suspension_deflection", "Suspension deflection (m, compression +)"),
    ("tire_force", "Dynamic tire force (N, compression +)"),
];
/// The displacement plot's path segment.
pub const DISPLACEMENT: &str = "displacement";

/// The mode subtree of one model: `/modes/fe`.
pub fn modes_model(model: &str) -> String {
    format!("{MODES}/{model}")
}

/// One mode (numbered from 1) of one model: `/modes/fe/mode_3`.
pub fn mode(model: &str, number: usize) -> String {
    format!("{}/mode_{number}", modes_model(model))
}

/// The timeline a mode animates on: `mode_fe_3`.
pub fn mode_timeline(model: &str, number: usize) -> String {
    format!("mode_{model}_{number}")
}

/// Parts of one drawn suspension, relative to its root. The body and the
/// wheel are transform frames; their children are static shapes.
pub mod part {
    /// Moved by the body displacement.
    pub const BODY: &str = "body";
    /// The body box (child of [`BODY`]).
    pub const BODY_BOX: &str = "body/box";
    /// Chassis brackets to the pivots and the spring tower (child of [`BODY`]).
    pub const CHASSIS: &str = "body/chassis";
    /// The inner pivots and the upper spring seat (child of [`BODY`]).
    pub const PIVOTS: &str = "body/pivots";
    /// Moved by the wheel displacement.
    pub const WHEEL: &str = "wheel";
    /// The tire (child of [`WHEEL`]).
    pub const TIRE: &str = "wheel/tire";
    /// The rim rings (child of [`WHEEL`]).
    pub const RIM: &str = "wheel/rim";
    /// The upright between the ball joints (child of [`WHEEL`]).
    pub const UPRIGHT: &str = "wheel/upright";
    /// The ball joints (child of [`WHEEL`]).
    pub const BALL_JOINTS: &str = "wheel/ball_joints";
    /// The upper A-arm, re-logged each frame.
    pub const UPPER_ARM: &str = "upper_arm";
    /// The lower A-arm, re-logged each frame.
    pub const LOWER_ARM: &str = "lower_arm";
    /// The coil spring helix, re-logged each frame.
    pub const SPRING: &str = "spring";
    /// The road surface under the tire, re-logged each frame.
    pub const ROAD: &str = "road";
    /// The model's name label.
    pub const LABEL: &str = "label";
}

/// `root/part`.
pub fn join(root: &str, part: &str) -> String {
    format!("{root}/{part}")
}
