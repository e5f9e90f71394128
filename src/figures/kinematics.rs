//! The kinematic curves as a figure: camber, toe (bump steer) and
//! half-track change of the corner against wheel-centre travel, from the
//! exact 3-D solution ([`crate::kinematics::curves::bump`], the
//! `kinematics` command's bump sweep; conventions in docs/kinematics.md).

use super::chart::{Figure, Panel, Series};
use super::style::model_rgb;
use crate::kinematics::{curves, scene::context};
use crate::scene::WishboneScene;

/// The travel the figure spans, mm either side of design (the Kinematics
/// tab's range).
pub const TRAVEL_MM: f64 = 80.0;
/// Points of the bump sweep drawn (one per mm).
pub const POINTS: usize = 161;

/// The bump sweep of `s` as a three-panel figure.
pub fn kinematics(s: &WishboneScene) -> anyhow::Result<Figure> {
    let travel: Vec<f64> = (0..POINTS)
        .map(|i| (-TRAVEL_MM + 2.0 * TRAVEL_MM * i as f64 / (POINTS - 1) as f64) / 1000.0)
        .collect();
    let sweep = curves::bump(&s.corner, &context(s), &travel).map_err(|e| {
        anyhow::anyhow!(
            "kinematics figure: the linkage reaches {:.1} mm of the {:.1} mm asked for: {}",
            e.reached * 1000.0,
            e.target * 1000.0,
            e.reason
        )
    })?;
    let rgb = model_rgb(crate::model_id::ModelId::Rigid.name());
    let panel = |y_label: &str, name: &str, f: &dyn Fn(&curves::BumpPoint) -> f64| Panel {
        x_label: "wheel-centre travel (mm, bump +)".into(),
        y_label: y_label.into(),
        series: vec![Series {
            name: name.into(),
            rgb,
            points: sweep.iter().map(|p| (p.travel_m * 1000.0, f(p))).collect(),
            dashed: false,
        }],
        ..Panel::default()
    };
    Ok(Figure {
        title: "Kinematics over bump travel (exact 3-D solution; SAE J670 / ISO 8855 signs)".into(),
        panels: vec![
            panel("camber (°)", "camber γ: top inboard −", &|p| {
                p.metrics.camber_rad.to_degrees()
            }),
            panel("toe (°)", "toe (bump steer): toe-in +", &|p| {
                p.metrics.toe_rad.to_degrees()
            }),
            panel("half-track (mm)", "half-track change: outward +", &|p| {
                p.half_track_change_m * 1000.0
            }),
        ],
        notes: vec![],
    })
}
