//! The viewer layout, logged by hand ([`super::blueprint_tree`]) so views
//! carry cameras and legend settings: a "Time response" tab per speed with a
//! front view in the suspension plane (the thesis' Fig. 3.5) framing every
//! model side by side and an iso view beside it, and the plots without a
//! legend over the data (titles carry the colour key); a "Mode shapes" tab
//! with one front view per displayed mode, one row per model, all animating
//! on `sim_time`; an "Analyses" tab (frequency response, speed map, load
//! sweep, damping and comfort, each on a sequence timeline in a named
//! integer unit); and a "Tables" tab with the markdown summary. The time
//! panel opens on `sim_time`, playing and looping.

use super::blueprint_tree::{Layout, Node};
use super::paths::{self, analysis as an};
use crate::analysis::suite::BUCKLING_MODEL;
use rerun::external::re_sdk_types::blueprint::archetypes::{EyeControls3D, PlotLegend, TimeAxis};
use rerun::external::re_sdk_types::blueprint::components::Eye3DKind;
use rerun::external::re_sdk_types::blueprint::components::TimeRange;
use rerun::external::re_sdk_types::datatypes::{self, TimeRangeBoundary};

/// Where the drawn suspensions are, for the cameras: the lateral and
/// vertical extent of everything drawn, m (ISO 8855 y, z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extent {
    /// Lateral range (y).
    pub y_m: [f64; 2],
    /// Height range (z).
    pub z_m: [f64; 2],
}

/// The colour key the plot titles carry instead of a legend.
pub const COLOUR_KEY: &str = "rigid blue · fe orange · fe_loaded green";

/// A camera looking rearward along −x at `e` from far enough ahead to
/// frame it (front view), or from ahead, outboard and above (iso).
/// The viewer's vertical field of view as 2 tan(fov/2), measured in its
/// screenshots (about 51°).
const FOV_SPAN: f64 = 0.96;

fn camera(e: Extent, aspect: f64, iso: bool) -> EyeControls3D {
    let (yc, zc) = ((e.y_m[0] + e.y_m[1]) / 2.0, (e.z_m[0] + e.z_m[1]) / 2.0);
    let height = (e.z_m[1] - e.z_m[0]).max((e.y_m[1] - e.y_m[0]) / aspect);
    let d = 1.1 * height / FOV_SPAN;
    let (pos, look) = if iso {
        ([1.2 * d, yc + 0.8 * d, zc + 0.75 * d], [0.0, yc, zc - 0.05])
    } else {
        ([d, yc, zc], [0.0, yc, zc])
    };
    let f = |p: [f64; 3]| [p[0] as f32, p[1] as f32, p[2] as f32];
    EyeControls3D::new()
        .with_kind(Eye3DKind::Orbital)
        .with_position(f(pos))
        .with_look_target(f(look))
        .with_eye_up([0.0f32, 0.0, 1.0])
}

/// A 3-D view framing `e` in a view of width/height `aspect`.
fn view3d(
    name: impl Into<String>,
    origin: impl Into<String>,
    e: Extent,
    aspect: f64,
    iso: bool,
) -> Node {
    Node::view("3D", name, origin).with_property("EyeControls3D", &camera(e, aspect, iso))
}

/// A time series view without a legend over its data, showing the whole
/// abscissa (a sequence timeline would otherwise show a window around the
/// cursor).
fn series(name: impl Into<String>, origin: impl Into<String>) -> Node {
    let everything = TimeRange(datatypes::TimeRange {
        start: TimeRangeBoundary::Infinite,
        end: TimeRangeBoundary::Infinite,
    });
    Node::view("TimeSeries", name, origin)
        .with_property("PlotLegend", &PlotLegend::new().with_visible(false))
        .with_property("TimeAxis", &TimeAxis::new().with_view_range(everything))
}

/// The plots of one speed, stacked.
fn plots(speed_kmh: f64) -> Node {
    let views = paths::quantities()
        .iter()
        .map(|(q, title)| series(format!("{title} — {COLOUR_KEY}"), paths::plot(speed_kmh, q)))
        .collect();
    Node::vertical(format!("Plots, {} km/h", speed_kmh.round()), views)
}

/// One speed of the time response: front and iso views, the plots beside.
fn time_response_at(speed_kmh: f64, all: Extent) -> Node {
    let v = speed_kmh.round();
    let views = Node::vertical(
        format!("3-D, {v} km/h"),
        vec![
            view3d(
                format!("Front view, {v} km/h (rigid · fe · fe_loaded)"),
                paths::sim_speed(speed_kmh),
                all,
                2.2,
                false,
            ),
            view3d(
                format!("Iso view, {v} km/h"),
                paths::sim_speed(speed_kmh),
                all,
                2.9,
                true,
            ),
        ],
    )
    .with_row_shares(&[0.58, 0.42]);
    Node::horizontal(
        format!("Time response {v} km/h"),
        vec![views, plots(speed_kmh)],
    )
    .with_col_shares(&[0.6, 0.4])
}

/// The "Mode shapes" tab: one front view per displayed mode, a row per model.
pub fn mode_views(modes: &[(String, Vec<(usize, String)>)], one: Extent) -> Node {
    let rows = modes
        .iter()
        .map(|(m, list)| {
            let views = list
                .iter()
                .map(|(n, title)| view3d(title.clone(), paths::mode(m, *n), one, 1.0, false))
                .collect();
            Node::horizontal(format!("Modes of {m}"), views)
        })
        .collect();
    Node::vertical("Mode shapes", rows)
}

/// A time series plot of `origin` titled `title`, its abscissa `x`.
fn plot(title: &str, x: &str, origin: String) -> Node {
    series(format!("{title} vs {x} — {COLOUR_KEY}"), origin)
}

/// Frequency response: magnitudes (dB) beside phases, one row per channel.
pub fn frequency_response() -> Node {
    let x = format!("{} (mHz)", an::FREQUENCY_MHZ);
    let column = |part: an::Part| {
        let views = an::FRF_CHANNELS
            .iter()
            .map(|&(key, title)| match part {
                an::Part::Magnitude => plot(&format!("{title} in dB"), &x, an::frf(key, part)),
                an::Part::Phase => plot(
                    &format!(
                        "{} phase arg H (°)",
                        title.split(" |").next().unwrap_or(title)
                    ),
                    &x,
                    an::frf(key, part),
                ),
            })
            .collect();
        Node::vertical("", views)
    };
    Node::horizontal(
        format!("Frequency response (timeline {})", an::FREQUENCY_MHZ),
        vec![column(an::Part::Magnitude), column(an::Part::Phase)],
    )
}

/// Speed map: one plot per amplitude.
pub fn speed_map() -> Node {
    let views = crate::dynamics::Channel::FREQUENCY_RESPONSE
        .iter()
        .map(|&c| {
            plot(
                &an::speed_map_title(c),
                "speed_kmh (km/h)",
                an::speed_map(c),
            )
        })
        .collect();
    Node::grid(format!("Speed map (timeline {})", an::SPEED_KMH), views)
}

/// Load sweep: one plot per followed mode, the buckling mode and the margins.
pub fn load_sweep(models: &[&str], one: Extent) -> Node {
    let views = (1..=an::SWEEP_MODES)
        .map(|n| {
            plot(
                &format!("Natural frequency ω{n} (rad/s)"),
                &format!(
                    "{} (‰ of λ = 1) or {} (% of λ_cr)",
                    an::LOAD_FACTOR,
                    an::LOAD_PERCENT
                ),
                an::load_sweep(n),
            )
        })
        .collect();
    let mut side = vec![Node::view(
        "TextDocument",
        "Buckling margins",
        an::SWEEP_TABLE,
    )];
    if models.contains(&BUCKLING_MODEL.name()) {
        let title = format!(
            "Buckling mode of {BUCKLING_MODEL} (timeline {})",
            paths::buckling_timeline(BUCKLING_MODEL.name())
        );
        side.insert(
            0,
            view3d(
                title,
                paths::buckling(BUCKLING_MODEL.name()),
                one,
                1.0,
                false,
            ),
        );
    }
    Node::horizontal(
        format!(
            "Load sweep (timeline {} or {})",
            an::LOAD_FACTOR,
            an::LOAD_PERCENT
        ),
        vec![Node::vertical("", views), Node::vertical("", side)],
    )
}

/// Damping curve (where a model has Rayleigh damping) and ride comfort.
pub fn damping_and_comfort(rayleigh: bool) -> Node {
    let x = format!("{} (mHz)", an::FREQUENCY_MHZ);
    let mut plots = vec![plot(
        "W_k-weighted body acceleration PSD in dB re 1 (m/s²)²/Hz",
        &x,
        an::COMFORT_PSD.into(),
    )];
    if rayleigh {
        plots.insert(
            0,
            plot("Rayleigh damping ratio ξ (–)", &x, an::RAYLEIGH.into()),
        );
    }
    Node::horizontal(
        format!("Damping and comfort (timeline {})", an::FREQUENCY_MHZ),
        vec![
            Node::vertical("", plots),
            Node::view("TextDocument", "Ride comfort a_w", an::COMFORT_TABLE),
        ],
    )
}

/// The static figures as images (visible on any timeline): those of
/// [`super::analyses::figures::SHOWN`] the scene has, without the Rayleigh
/// curve where no model has Rayleigh damping.
pub fn figures(rayleigh: bool) -> Node {
    let views = super::analyses::figures::SHOWN
        .iter()
        .filter(|n| rayleigh || **n != "rayleigh")
        .map(|n| Node::view("2D", n.replace('_', " "), an::figure(n)))
        .collect();
    Node::grid("Figures (static, log axes)", views)
}

/// The "Analyses" tab: the static figures, then one sub-tab per abscissa;
/// `active` picks the sub-tab shown first.
pub fn analyses(models: &[&str], one: Extent, active: usize, rayleigh: bool) -> Node {
    Node::tabs(
        "Analyses",
        vec![
            figures(rayleigh),
            frequency_response(),
            speed_map(),
            load_sweep(models, one),
            damping_and_comfort(rayleigh),
        ],
    )
    .with_active(active)
}

/// What the layout needs to know about the recording.
pub struct LayoutInput<'a> {
    /// Scene speeds, km/h.
    pub speeds_kmh: &'a [f64],
    /// Model names.
    pub models: &'a [&'a str],
    /// Displayed modes per model: (model, [(number, title)]).
    pub modes: Vec<(String, Vec<(usize, String)>)>,
    /// Extent of all models side by side.
    pub all: Extent,
    /// Extent of one model.
    pub one: Extent,
    /// Whether any model has Rayleigh damping (else no ξ(ω) curve is shown).
    pub rayleigh: bool,
}

/// Which tab a recording opens on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Opening {
    /// 0 time response, 1 mode shapes, 2 analyses, 3 kinematics, 4 tables.
    pub tab: usize,
    /// Analyses sub-tab: 0 figures, 1 frequency response, 2 speed map, 3 load sweep, 4 damping and comfort.
    pub analyses_tab: usize,
}

/// The whole layout, opening as `open` says.
pub fn layout(input: &LayoutInput, open: Opening) -> Layout {
    let time = Node::tabs(
        "Time response",
        input
            .speeds_kmh
            .iter()
            .map(|&v| time_response_at(v, input.all))
            .collect(),
    );
    let root = Node::tabs(
        "",
        vec![
            time,
            mode_views(&input.modes, input.one),
            analyses(input.models, input.one, open.analyses_tab, input.rayleigh),
            super::kinematics::tab(),
            Node::view("TextDocument", "Frequencies, loads, scene", paths::TABLE),
        ],
    )
    .with_active(open.tab);
    Layout {
        root,
        timeline: paths::SIM_TIME.into(),
        play: true,
    }
}

/// The layout of scene `s` with its solved `models`, opening as `open` says.
pub fn layout_for(
    s: &crate::scene::WishboneScene,
    models: &[crate::scene::build::SolvedModel],
    open: Opening,
) -> Layout {
    let rig = crate::drawing::front_rig(s);
    let y = rig.lateral_extent_m();
    let one = Extent {
        y_m: [y[0] - 0.05, y[1] + 0.05],
        z_m: [-0.05, rig.body_z_m()[1] + 0.1],
    };
    let half = (models.len() as f64 - 1.0) / 2.0 * s.view.model_spacing_m;
    let all = Extent {
        y_m: [one.y_m[0] - half, one.y_m[1] + half],
        ..one
    };
    let names: Vec<&str> = models.iter().map(|m| m.model.name.as_str()).collect();
    let modes = models
        .iter()
        .map(|m| {
            let published = s.reference.natural_frequencies_rad_s.get(&m.model.name);
            let list = crate::drawing::mode_captions(m, published, s.view.modes_per_model)
                .into_iter()
                .map(|c| (c.number, c.line()))
                .collect();
            (m.model.name.clone(), list)
        })
        .collect();
    layout(
        &LayoutInput {
            speeds_kmh: &s.speeds_kmh,
            models: &names,
            modes,
            all,
            one,
            rayleigh: crate::figures::has_rayleigh_damping(models),
        },
        open,
    )
}
