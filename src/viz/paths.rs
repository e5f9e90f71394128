//! Every entity path and timeline name of the recording, in one place, so the
//! logging code and the blueprint cannot drift apart.
//!
//! Layout of the entity tree:
//! ```text
//! /sim/<speed>/<model>/…           3-D time response (timeline `sim_time`)
//! /plots/<speed>/<quantity>/…      time series (timeline `sim_time`)
//! /modes/<model>/mode_<n>/…        the first view.modes_per_model modes (timeline `sim_time`)
//! /modes/fe_loaded/buckling/…      the buckling mode (timeline `buckling_fe_loaded`)
//! /table                           the markdown summary (static)
//! /analyses/frf/<channel>/{magnitude,phase}/<model>, …/magnitude/marks   timeline `frequency_mhz` (magnitude in dB)
//! /analyses/rayleigh/<model>, /analyses/rayleigh/marks                   timeline `frequency_mhz`
//! /analyses/comfort/psd/<model>, /analyses/comfort/table                 timeline `frequency_mhz`
//! /analyses/speed_map/<quantity>/<model>, …/<quantity>/marks             timeline `speed_kmh`
//! /analyses/load_sweep/mode_<n>/<case>, …/mode_<n>/{marks,buckling}      timelines `load_factor_permille`, `load_percent`
//! /analyses/load_sweep/table                                             margins (static)
//! ```
//!
//! The analyses' abscissae are sequence timelines whose integer value is
//! the quantity in the unit its name says: `frequency_mhz` (mHz),
//! `speed_kmh` (km/h), `load_factor_permille` (‰ of the service load λ = 1),
//! `load_percent` (% of λ_cr), so no axis shows a unit it does not mean.
//! Each series is sent whole with `send_columns`.

use crate::dynamics::Channel;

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

/// A speed as a path segment, written as given so that two speeds never
/// share one: `80_kmh`, `80.3_kmh`.
pub fn speed(speed_kmh: f64) -> String {
    format!("{speed_kmh}_kmh")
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

/// One plotted quantity (a [`quantities`] segment) at one speed.
pub fn plot(speed_kmh: f64, quantity: &str) -> String {
    format!("{}/{quantity}", plots_speed(speed_kmh))
}

/// The channels plotted on their own; road, wheel and body displacement
/// share the [`DISPLACEMENT`] plot.
pub const PLOTTED: [Channel; 4] = [
    Channel::BodyVelocity,
    Channel::BodyAcceleration,
    Channel::SuspensionDeflection,
    Channel::TireForce,
];

/// The plotted quantities: path segment (a [`Channel::key`]) and view title
/// with unit and sign convention.
pub fn quantities() -> [(&'static str, String); 5] {
    let titled = |c: Channel| {
        let unit = match c.sign() {
            Some(sign) => format!("{}, {sign}", c.unit()),
            None => c.unit().to_string(),
        };
        (c.key(), format!("{} ({unit})", c.title()))
    };
    [
        (
            DISPLACEMENT,
            "Road, wheel and body displacement (m)".to_string(),
        ),
        titled(PLOTTED[0]),
        titled(PLOTTED[1]),
        titled(PLOTTED[2]),
        titled(PLOTTED[3]),
    ]
}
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

/// Parts of one drawn suspension, relative to its root. The body and the
/// wheel are transform frames (the wheel's carries the upright's exact
/// rotation and translation); their children are static shapes.
pub mod part {
    /// Moved by the body displacement.
    pub const BODY: &str = "body";
    /// The body box (child of [`BODY`]).
    pub const BODY_BOX: &str = "body/box";
    /// Chassis brackets to the pivots and the spring tower (child of [`BODY`]).
    pub const CHASSIS: &str = "body/chassis";
    /// The inner pivots and the upper spring seat (child of [`BODY`]).
    pub const PIVOTS: &str = "body/pivots";
    /// The pivots' names, set off from them (child of [`BODY`]).
    pub const PIVOT_LABELS: &str = "body/pivot_labels";
    /// Leader lines from the pivots' names to the pivots (child of [`BODY`]).
    pub const PIVOT_LEADERS: &str = "body/pivot_leaders";
    /// Moved as the upright moves (exact kinematics).
    pub const WHEEL: &str = "wheel";
    /// The tire (child of [`WHEEL`]).
    pub const TIRE: &str = "wheel/tire";
    /// The rim rings (child of [`WHEEL`]).
    pub const RIM: &str = "wheel/rim";
    /// The upright: ball joints, spindle, steering arm (child of [`WHEEL`]).
    pub const UPRIGHT: &str = "wheel/upright";
    /// The ball joints (child of [`WHEEL`]).
    pub const BALL_JOINTS: &str = "wheel/ball_joints";
    /// The ball joints' names, set off from them (child of [`WHEEL`]).
    pub const JOINT_LABELS: &str = "wheel/joint_labels";
    /// Leader lines from the ball joints' names to the joints (child of [`WHEEL`]).
    pub const JOINT_LEADERS: &str = "wheel/joint_leaders";
    /// The tie rod, re-logged each frame.
    pub const TIE_ROD: &str = "tie_rod";
    /// The damper where it is not on the spring's line, re-logged each frame.
    pub const DAMPER: &str = "damper";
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

/// The buckling mode drawn on `model`: `/modes/fe_loaded/buckling`.
pub fn buckling(model: &str) -> String {
    format!("{}/buckling", modes_model(model))
}

/// The timeline the buckling mode animates on: `buckling_fe_loaded`.
pub fn buckling_timeline(model: &str) -> String {
    format!("buckling_{model}")
}

/// `root/part`.
pub fn join(root: &str, part: &str) -> String {
    format!("{root}/{part}")
}

/// The analyses' paths, timelines and plot titles (see the layout above).
pub mod analysis {
    /// Frequency abscissa: a sequence timeline in millihertz.
    pub const FREQUENCY_MHZ: &str = "frequency_mhz";
    /// Speed abscissa: a sequence timeline in km/h (the exciting speeds
    /// rounded to 1 km/h).
    pub const SPEED_KMH: &str = "speed_kmh";
    /// Load factor abscissa: a sequence timeline in per mille of λ = 1.
    pub const LOAD_FACTOR: &str = "load_factor_permille";
    /// Load as a percentage of the buckling load, 100 λ/λ_cr (cases that
    /// buckle): a sequence timeline in %, every case's curve on 0–100.
    pub const LOAD_PERCENT: &str = "load_percent";

    /// Integer steps per abscissa unit of `timeline` (1000 mHz per Hz, …).
    pub fn steps_per_unit(timeline: &str) -> f64 {
        match timeline {
            FREQUENCY_MHZ | LOAD_FACTOR => 1000.0,
            _ => 1.0,
        }
    }
    /// Root of the analyses.
    pub const ANALYSES: &str = "analyses";

    use crate::dynamics::Channel;

    /// Frequency response channels (path segment [`Channel::key`]) and the
    /// view title: the quantity with its unit per metre of road amplitude.
    pub const FRF_CHANNELS: [(Channel, &str); 5] = [
        (
            Channel::BodyDisplacement,
            "Body displacement transmissibility |X_body| (m/m)",
        ),
        (
            Channel::WheelDisplacement,
            "Wheel displacement transmissibility |X_wheel| (m/m)",
        ),
        (
            Channel::BodyAcceleration,
            "Body acceleration |a_body| ((m/s²)/m)",
        ),
        (
            Channel::SuspensionDeflection,
            "Suspension deflection |Δ| (m/m)",
        ),
        (Channel::TireForce, "Dynamic tire force |F_t| (N/m)"),
    ];

    /// Magnitude or phase of a frequency response channel.
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub enum Part {
        /// |H|, in the channel's unit.
        Magnitude,
        /// arg H, degrees.
        Phase,
    }

    impl Part {
        /// The path segment.
        pub fn segment(self) -> &'static str {
            match self {
                Part::Magnitude => "magnitude",
                Part::Phase => "phase",
            }
        }
    }

    /// One frequency response plot: `/analyses/frf/body_displacement/magnitude`.
    pub fn frf(channel: Channel, part: Part) -> String {
        format!("{ANALYSES}/frf/{}/{}", channel.key(), part.segment())
    }

    /// The Rayleigh ξ(ω) plot.
    pub const RAYLEIGH: &str = "analyses/rayleigh";
    /// The W_k-weighted body acceleration PSD plot.
    pub const COMFORT_PSD: &str = "analyses/comfort/psd";
    /// The ride comfort table (markdown).
    pub const COMFORT_TABLE: &str = "analyses/comfort/table";

    /// The speed map's view title of `channel`: the amplitude with its unit.
    pub fn speed_map_title(channel: Channel) -> String {
        format!("{} amplitude ({})", channel.title(), channel.unit())
    }

    /// One speed map plot: `/analyses/speed_map/tire_force`.
    pub fn speed_map(channel: Channel) -> String {
        format!("{ANALYSES}/speed_map/{}", channel.key())
    }

    /// Natural frequencies followed through the load sweep (sorted ascending).
    pub const SWEEP_MODES: usize = 3;

    /// One load sweep plot, mode `number` from 1: `/analyses/load_sweep/mode_1`.
    pub fn load_sweep(number: usize) -> String {
        format!("{ANALYSES}/load_sweep/mode_{number}")
    }

    /// The load sweep margins table (markdown).
    pub const SWEEP_TABLE: &str = "analyses/load_sweep/table";

    /// A load case as a path segment: `fe_loaded`, `cornering_80_kmh`.
    pub fn case(name: &str, speed_kmh: Option<f64>) -> String {
        match speed_kmh {
            Some(v) => format!("{name}_{}", super::speed(v)),
            None => name.to_string(),
        }
    }

    /// A static figure image: `/analyses/figures/bode`.
    pub fn figure(name: &str) -> String {
        format!("{ANALYSES}/figures/{name}")
    }

    /// The leaf of a plot's marks (resonances, mode speeds, service loads).
    pub const MARKS: &str = "marks";
    /// The leaf of the load sweep's buckling marks.
    pub const BUCKLING_MARKS: &str = "buckling";

    /// A series under its plot: `plot/model`.
    pub fn series(plot: &str, leaf: &str) -> String {
        format!("{plot}/{leaf}")
    }
}
