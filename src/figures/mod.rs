//! Publication figures without the viewer (`wishbone figures`): static SVG
//! and PNG charts drawn with plotters in one style ([`style`]): the time
//! responses of the thesis' Figs 4.1–4.4, the Bode plot, mode-shape
//! drawings and a contact sheet, the load sweep, the speed map, the Rayleigh
//! curve and the ride-comfort spectrum ([`catalogue`]), and the kinematic
//! curves over bump travel ([`mod@kinematics`]). SVGs carry each
//! panel's axis calibration in a `<metadata id="wishbone-axes">` element
//! (JSON), so a curve's pixels map back to numbers.

pub mod catalogue;
pub mod chart;
pub mod kinematics;
pub mod modes;
pub mod output;
pub mod style;
pub mod time;

use crate::analysis::suite::SceneAnalyses;
use crate::drawing::{FrontRig, mode_captions};
use crate::model::Rayleigh;
use crate::scene::WishboneScene;
use crate::scene::build::SolvedModel;
use chart::Figure;

/// Default picture size, px.
pub const DEFAULT_SIZE: (u32, u32) = (1600, 900);

/// What a figure is made of.
pub enum Content<'a> {
    /// Chart panels.
    Chart(Figure),
    /// A grid of mode drawings: title and rows of (model, its captions).
    Modes(
        String,
        Vec<(&'a SolvedModel, Vec<crate::drawing::ModeCaption>)>,
    ),
}

/// Everything the figures are drawn from.
pub struct Inputs<'a> {
    /// The scene.
    pub scene: &'a WishboneScene,
    /// Its solved models.
    pub models: &'a [SolvedModel],
    /// Its analyses.
    pub analyses: &'a SceneAnalyses,
    /// The kinematics figure's bump travel (min, max), m; `None`: the
    /// scene's stops, else ±80 mm ([`kinematics::travel_range_m`]).
    pub bump_travel_m: Option<(f64, f64)>,
}

/// Every figure name of a scene, in order.
pub fn names(inputs: &Inputs) -> Vec<String> {
    let mut out = Vec::new();
    for &v in &inputs.scene.speeds_kmh {
        for m in inputs.models {
            out.push(format!("displacements_{}_{}kmh", m.model.name, v.round()));
            out.push(format!("body_motion_{}_{}kmh", m.model.name, v.round()));
        }
    }
    out.push("bode".into());
    for m in inputs.models {
        out.push(format!("modes_{}", m.model.name));
    }
    out.push("mode_sheet".into());
    out.push("load_sweep".into());
    if inputs.analyses.models.iter().all(|m| m.speed_map.is_some()) {
        out.push("speed_map".into());
    }
    if has_rayleigh_damping(inputs.models) {
        out.push("rayleigh".into());
    }
    out.push("comfort".into());
    out.push("kinematics".into());
    out
}

/// Whether any model has Rayleigh damping (a₁ or a₂ ≠ 0): a scene damped by
/// its damper alone has a ξ(ω) curve of zeros, and no `rayleigh` figure.
pub fn has_rayleigh_damping(models: &[SolvedModel]) -> bool {
    models.iter().any(|m| m.model.damping != Rayleigh::NONE)
}

fn published<'a>(s: &'a WishboneScene, m: &SolvedModel) -> Option<&'a Vec<f64>> {
    s.reference.natural_frequencies_rad_s.get(&m.model.name)
}

/// The content of figure `name` (one of [`names`]).
pub fn content<'a>(name: &str, inputs: &Inputs<'a>) -> anyhow::Result<Content<'a>> {
    let s = inputs.scene;
    let a = inputs.analyses;
    let view = &s.view;
    let model = |n: &str| inputs.models.iter().find(|m| m.model.name == n);
    for &v in &s.speeds_kmh {
        for m in inputs.models {
            let tag = format!("{}_{}kmh", m.model.name, v.round());
            if name == format!("displacements_{tag}") {
                let run = time::response(s, inputs.models, m, v)?;
                return Ok(Content::Chart(catalogue::displacements(
                    &m.model.name,
                    v,
                    &run,
                )));
            }
            if name == format!("body_motion_{tag}") {
                let run = time::response(s, inputs.models, m, v)?;
                return Ok(Content::Chart(catalogue::body_motion(
                    &m.model.name,
                    v,
                    &run,
                )));
            }
        }
    }
    let drawn = format!(
        "front view, drawn ×{} at +max over the undeformed ghost",
        view.magnification
    );
    Ok(match name {
        "bode" => Content::Chart(catalogue::bode(a)),
        "load_sweep" => Content::Chart(catalogue::load_sweep(a)),
        "speed_map" => Content::Chart(
            catalogue::speed_map(a)
                .ok_or_else(|| anyhow::anyhow!("the speed map needs a sine road"))?,
        ),
        "rayleigh" => Content::Chart(catalogue::rayleigh(a)),
        "comfort" => Content::Chart(catalogue::comfort(a)),
        "kinematics" => Content::Chart(kinematics::kinematics(s, inputs.bump_travel_m)?),
        "mode_sheet" => Content::Modes(
            format!("Mode shapes of every model ({drawn})"),
            inputs
                .models
                .iter()
                .map(|m| (m, mode_captions(m, published(s, m), view.modes_per_model)))
                .collect(),
        ),
        _ => match name.strip_prefix("modes_").and_then(model) {
            Some(m) => Content::Modes(
                format!("Mode shapes of {} ({drawn})", m.model.name),
                vec![(m, mode_captions(m, published(s, m), view.modes_per_model))],
            ),
            None => anyhow::bail!("unknown figure `{name}`"),
        },
    })
}

/// The drawing geometry of the scene.
pub fn rig(inputs: &Inputs) -> FrontRig {
    crate::drawing::front_rig(inputs.scene)
}
