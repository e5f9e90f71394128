//! The recording of a sweep (`wishbone sweep … --save sweep.rrd`): the carpet
//! plot of comfort (a_w) against road holding (dynamic tire load RMS over
//! static load) and against suspension deflection RMS, one point per variant
//! coloured by a varied key, the Pareto front drawn through its variants (red),
//! the shown variant ringed in white,
//! and the time response of one chosen variant on `sim_time`. The plots are
//! 2-D views in plot units: each axis maps its data range to a fixed frame
//! with labelled ticks (the view's y grows downwards, so values are flipped).

use super::paths::SIM_TIME;
use crate::dynamics::Channels;
use crate::sweep::carpet::{Carpet, CarpetPoint};
use anyhow::Context;
use rerun::blueprint::components::PanelState;
use rerun::blueprint::{
    Blueprint, BlueprintPanel, Grid, Horizontal, SelectionPanel, Spatial2DView, TextDocumentView,
    TimePanel, TimeSeriesView, Vertical,
};
use rerun::{Color, RecordingStream};
use std::path::Path;

/// Width and height of a plot frame, in view units.
const FRAME: [f32; 2] = [800.0, 500.0];

/// The time response of the shown variant.
pub struct VariantResponse {
    /// The variant id.
    pub id: u64,
    /// Its `--set` overrides.
    pub assignments: Vec<String>,
    /// The model simulated.
    pub model: String,
    /// The speed, km/h.
    pub speed_kmh: f64,
    /// The channels.
    pub channels: Channels,
}

/// A perceptually ordered blue → green → yellow ramp (viridis end points and middle).
fn ramp(t: f64) -> Color {
    let stops = [
        (68.0, 1.0, 84.0),
        (33.0, 145.0, 140.0),
        (253.0, 231.0, 37.0),
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (i, f) = if t < 0.5 {
        (0, t * 2.0)
    } else {
        (1, t * 2.0 - 1.0)
    };
    let (a, b) = (stops[i], stops[i + 1]);
    let mix = |x: f64, y: f64| (x + (y - x) * f).round() as u8;
    Color::from_rgb(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The smallest and largest finite value of `values`.
fn extent(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        })
}

/// The plotted range of `values`: their extent padded by 4 %, widened when it is a point.
fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = extent(values);
    if !lo.is_finite() {
        (0.0, 1.0)
    } else if hi > lo {
        let pad = 0.04 * (hi - lo);
        (lo - pad, hi + pad)
    } else {
        (lo - 0.5 * lo.abs().max(1e-9), hi + 0.5 * hi.abs().max(1e-9))
    }
}

/// One carpet panel: `x` of each point against a_w.
fn log_panel(
    rec: &RecordingStream,
    root: &str,
    carpet: &Carpet,
    x_of: fn(&CarpetPoint) -> f64,
    x_title: &str,
    shown: Option<u64>,
) -> anyhow::Result<()> {
    let pts = &carpet.points;
    let (x0, x1) = range(pts.iter().map(x_of));
    let (y0, y1) = range(pts.iter().map(|p| p.a_w_m_s2));
    let (c0, c1) = extent(pts.iter().map(|p| p.colour));
    let c1 = if c1 > c0 { c1 } else { c0 + 1.0 };
    let map = |x: f64, y: f64| {
        [
            ((x - x0) / (x1 - x0)) as f32 * FRAME[0],
            FRAME[1] - ((y - y0) / (y1 - y0)) as f32 * FRAME[1],
        ]
    };
    let positions: Vec<[f32; 2]> = pts.iter().map(|p| map(x_of(p), p.a_w_m_s2)).collect();
    let colours: Vec<Color> = pts
        .iter()
        .map(|p| ramp((p.colour - c0) / (c1 - c0)))
        .collect();
    rec.log_static(
        format!("{root}/variants"),
        &rerun::Points2D::new(positions)
            .with_colors(colours)
            .with_radii([4.0]),
    )?;
    let mut front: Vec<&CarpetPoint> = pts.iter().filter(|p| p.pareto).collect();
    front.sort_by(|a, b| x_of(a).total_cmp(&x_of(b)));
    if !front.is_empty() {
        let line: Vec<[f32; 2]> = front.iter().map(|p| map(x_of(p), p.a_w_m_s2)).collect();
        rec.log_static(
            format!("{root}/pareto_front"),
            &rerun::LineStrips2D::new([line.clone()])
                .with_colors([Color::from_rgb(220, 40, 40)])
                .with_radii([1.5]),
        )?;
        rec.log_static(
            format!("{root}/pareto_front/variants"),
            &rerun::Points2D::new(line)
                .with_colors([Color::from_rgb(220, 40, 40)])
                .with_radii([6.0]),
        )?;
    }
    if let Some(p) = pts.iter().find(|p| Some(p.id) == shown) {
        rec.log_static(
            format!("{root}/shown_variant"),
            &rerun::Points2D::new([map(x_of(p), p.a_w_m_s2)])
                .with_colors([Color::from_rgb(255, 255, 255)])
                .with_radii([9.0])
                .with_labels([format!("#{} shown", p.id)]),
        )?;
    }
    let grey = Color::from_rgb(150, 150, 150);
    let [w, h] = FRAME;
    rec.log_static(
        format!("{root}/axes"),
        &rerun::LineStrips2D::new([vec![[0.0, 0.0], [0.0, h], [w, h]]])
            .with_colors([grey])
            .with_radii([1.0]),
    )?;
    let ticks = 5;
    let mut tick_pos = Vec::new();
    let mut tick_labels = Vec::new();
    for k in 0..=ticks {
        let f = k as f64 / ticks as f64;
        tick_pos.push([f as f32 * w, h + 18.0]);
        tick_labels.push(format!("{:.4}", x0 + f * (x1 - x0)));
        tick_pos.push([-50.0, h - f as f32 * h]);
        tick_labels.push(format!("{:.4}", y0 + f * (y1 - y0)));
    }
    tick_pos.push([w / 2.0, h + 50.0]);
    tick_labels.push(x_title.to_string());
    tick_pos.push([-50.0, -30.0]);
    tick_labels.push("a_w, m/s² (ISO 2631-1)".into());
    rec.log_static(
        format!("{root}/ticks"),
        &rerun::Points2D::new(tick_pos)
            .with_labels(tick_labels)
            .with_colors([grey])
            .with_radii([1.0]),
    )?;
    // The colour bar to the right of the frame.
    let bar_x = w + 110.0;
    let bar: Vec<[f32; 2]> = (0..=20).map(|k| [bar_x, h - k as f32 / 20.0 * h]).collect();
    let bar_colours: Vec<Color> = (0..=20).map(|k| ramp(k as f64 / 20.0)).collect();
    rec.log_static(
        format!("{root}/colour_bar"),
        &rerun::Points2D::new(bar)
            .with_colors(bar_colours)
            .with_radii([8.0]),
    )?;
    rec.log_static(
        format!("{root}/colour_bar/labels"),
        &rerun::Points2D::new([[bar_x, h + 40.0], [bar_x, -40.0], [bar_x, -80.0]])
            .with_labels([
                format!("{c0:.4}"),
                format!("{c1:.4}"),
                format!("colour: {}", carpet.colour_by),
            ])
            .with_colors([grey])
            .with_radii([1.0]),
    )?;
    Ok(())
}

fn summary(carpet: &Carpet, response: Option<&VariantResponse>) -> String {
    let front = carpet.points.iter().filter(|p| p.pareto).count();
    let mut md = format!(
        "# Sweep carpet\n\n{} variants drawn (failed ones left out); colour: `{}`; {} on the Pareto front (red).\n\n\
         | axis | column |\n|---|---|\n| a_w | `{}` |\n| dynamic tire load RMS / static load | `{}` |\n| deflection RMS | `{}` |\n",
        carpet.points.len(),
        carpet.colour_by,
        front,
        carpet.columns[0],
        carpet.columns[1],
        carpet.columns[2]
    );
    if let Some(r) = response {
        md.push_str(&format!(
            "\n## Variant {} (time response, model `{}`, {} km/h)\n\n`--set {}`\n",
            r.id,
            r.model,
            r.speed_kmh,
            r.assignments.join(" --set ")
        ));
    }
    md
}

fn blueprint() -> Blueprint {
    let carpets = Grid::new([
        Spatial2DView::new("a_w vs dynamic tire load")
            .with_origin("carpet/tire_load")
            .into(),
        Spatial2DView::new("a_w vs suspension deflection")
            .with_origin("carpet/travel")
            .into(),
    ]);
    let lower = Horizontal::new([
        TimeSeriesView::new("Shown variant: road and suspension deflection, mm")
            .with_origin("variant/displacement_mm")
            .into(),
        TimeSeriesView::new("Shown variant: body acceleration, m/s²")
            .with_origin("variant/body_acceleration_m_s2")
            .into(),
        TimeSeriesView::new("Shown variant: dynamic tire force, kN")
            .with_origin("variant/tire_force_kn")
            .into(),
        TextDocumentView::new("Sweep").with_origin("summary").into(),
    ])
    .with_column_shares([0.25, 0.25, 0.25, 0.25]);
    Blueprint::new(Vertical::new([carpets.into(), lower.into()]).with_row_shares([0.62, 0.38]))
        .with_auto_views(false)
        .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
        .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
        .with_time_panel(
            TimePanel::new()
                .with_timeline(SIM_TIME)
                .with_state(PanelState::Collapsed),
        )
}

/// Writes the recording to `path` (whole or not at all).
pub fn save(
    path: &Path,
    carpet: &Carpet,
    response: Option<&VariantResponse>,
) -> anyhow::Result<()> {
    let tmp = crate::atomic_file::temp_beside(path, ".wishbone-", ".rrd.part")
        .with_context(|| format!("cannot write {}", path.display()))?
        .into_temp_path();
    {
        let rec = rerun::RecordingStreamBuilder::new("wishbone_sweep")
            .with_blueprint(blueprint())
            .save(&tmp)?;
        log_panel(
            &rec,
            "carpet/tire_load",
            carpet,
            |p| p.tire_load_ratio,
            "dynamic tire load RMS / static load",
            response.map(|r| r.id),
        )?;
        log_panel(
            &rec,
            "carpet/travel",
            carpet,
            |p| p.deflection_rms_m,
            "suspension deflection RMS, m",
            response.map(|r| r.id),
        )?;
        rec.log_static(
            "summary",
            &rerun::TextDocument::from_markdown(summary(carpet, response)),
        )?;
        if let Some(r) = response {
            let ch = &r.channels;
            let time = || rerun::TimeColumn::new_duration_secs(SIM_TIME, ch.time_s.iter().copied());
            let mm = |v: &[f64]| v.iter().map(|x| x * 1000.0).collect::<Vec<f64>>();
            for (name, values) in [
                ("body_acceleration_m_s2", ch.body_acceleration_m_s2.clone()),
                (
                    "displacement_mm/suspension_deflection",
                    mm(&ch.suspension_deflection_m),
                ),
                ("displacement_mm/road", mm(&ch.road_m)),
                (
                    "tire_force_kn",
                    ch.tire_force_n.iter().map(|f| f / 1000.0).collect(),
                ),
            ] {
                rec.send_columns(
                    format!("variant/{name}"),
                    [time()],
                    rerun::Scalars::new(values.iter().copied()).columns_of_unit_batches()?,
                )?;
            }
        }
        rec.flush_blocking()?;
    }
    tmp.persist(path)
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}
