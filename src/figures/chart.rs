//! A figure of stacked line-chart panels drawn with plotters: a title, axis
//! labels with units, linear or logarithmic axes, solid and dashed series,
//! vertical marks, and the legend in a strip to the right, outside the data.
//! Each panel's axis calibration (two pixel–value pairs per axis) is
//! returned so the SVG can carry it for machine checks.
//!
//! No noise is drawn as signal: a panel whose curves span less than the
//! axis can resolve (1e-9 of their magnitude, or of 1 unit: float
//! round-off such as the ±3·10⁻¹⁵° camber of a parallelogram) is drawn
//! flat at its value and says so in the legend ("— constant 0"); tick labels are rounded to
//! the axis' span (no "-1e-17") and written as decimals or m·10ⁿ. Every
//! legend entry has its own colour, and a curve lying on an earlier one of
//! its panel is drawn a step lighter ([`Stroke`]) so both stay visible.

use super::style::{self, FONT, Look, Rgb, Style};
use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;

/// One curve.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// Colour.
    pub rgb: Rgb,
    /// (x, y) points in the panel's units.
    pub points: Vec<(f64, f64)>,
    /// Dashed (e.g. the wheel beside the solid body).
    pub dashed: bool,
}

/// A vertical mark at `x` (a natural frequency, an exciting speed).
#[derive(Debug, Clone)]
pub struct Mark {
    /// Where, in x units.
    pub x: f64,
    /// Colour.
    pub rgb: Rgb,
}

/// One panel.
#[derive(Debug, Clone, Default)]
pub struct Panel {
    /// x axis label with unit.
    pub x_label: String,
    /// y axis label with unit.
    pub y_label: String,
    /// Logarithmic x.
    pub x_log: bool,
    /// Logarithmic y.
    pub y_log: bool,
    /// The curves.
    pub series: Vec<Series>,
    /// Vertical marks.
    pub marks: Vec<Mark>,
    /// Indices into `series` also drawn with point markers.
    pub marked: Vec<usize>,
}

/// A figure: title, panels stacked top to bottom (more than four: in two
/// columns, row by row), extra legend lines.
#[derive(Debug, Clone, Default)]
pub struct Figure {
    /// Title.
    pub title: String,
    /// Panels.
    pub panels: Vec<Panel>,
    /// Extra lines under the legend (e.g. the marked frequencies).
    pub notes: Vec<(String, Rgb)>,
}

/// One axis: pixel and value at both ends of the plotting area.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Axis {
    /// Pixel at the low end.
    pub px0: f64,
    /// Pixel at the high end.
    pub px1: f64,
    /// Value at the low end.
    pub v0: f64,
    /// Value at the high end.
    pub v1: f64,
    /// Logarithmic.
    pub log: bool,
}

/// A panel's calibration and its series (name and colour).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Calibration {
    /// x axis.
    pub x: Axis,
    /// y axis.
    pub y: Axis,
    /// `(name, #RRGGBB, dashed)` in drawing order.
    pub series: Vec<(String, String, bool)>,
}

/// Converts any drawing error.
pub fn err<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow::anyhow!("drawing failed: {e:?}")
}

/// `n` in superscript digits (⁻¹²).
pub fn superscript(n: i64) -> String {
    format!("{n}")
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            d => ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'][d as usize - '0' as usize],
        })
        .collect()
}

/// `v` with at most `digits` significant digits, trailing zeros dropped,
/// in plain decimals (`0.5`, `80`, `1234.5`): for numbers in text.
pub fn num(v: f64, digits: usize) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == 0.0 {
        return "0".into();
    }
    let mag = v.abs().log10().floor() as i64;
    let decimals = (digits as i64 - 1 - mag).clamp(0, 12) as usize;
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" { "0".into() } else { s }
}

/// A short number for a tick label: decimals with at most 4 places, or
/// m·10ⁿ outside 10⁻³…10⁵.
pub fn tick(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        let e = a.log10().floor();
        let m = v / 10f64.powf(e);
        let (m, e) = if (m.abs() - 10.0).abs() < 1e-6 {
            (m / 10.0, e + 1.0)
        } else {
            (m, e)
        };
        let sign = if v < 0.0 { "−" } else { "" };
        if (m.abs() - 1.0).abs() < 1e-6 {
            format!("{sign}10{}", superscript(e as i64))
        } else {
            format!("{sign}{}·10{}", num(m.abs(), 3), superscript(e as i64))
        }
    } else {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    }
}

/// A tick label on a linear axis spanning `span`: round-off below 10⁻⁴ of
/// the span is dropped first, so a tick at 0 reads "0", not "-1e-17".
pub fn tick_on(v: f64, span: f64) -> String {
    if !(span.is_finite() && span > 0.0) {
        return tick(v);
    }
    let q = 10f64.powf(span.log10().floor() - 4.0);
    let r = (v / q).round() * q;
    if r.abs() < q / 2.0 {
        return "0".into();
    }
    // Back to the shortest decimals of the rounded multiple.
    tick(num(r, 15).parse().unwrap_or(r))
}

/// The value a panel's curves are drawn at when together they span less
/// than the axis resolves: 1e-9 of their magnitude (at least of 1 unit).
/// `None` for a panel with a real spread (or a log axis).
pub fn flat_value(p: &Panel) -> Option<f64> {
    if p.y_log {
        return None;
    }
    let ys: Vec<f64> = p
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|q| q.1))
        .filter(|v| v.is_finite())
        .collect();
    if ys.len() < 2 {
        return None;
    }
    let (lo, hi) = ys
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &y| {
            (a.min(y), b.max(y))
        });
    let res = 1e-9 * lo.abs().max(hi.abs()).max(1.0);
    if hi - lo > res {
        return None;
    }
    let mean = ys.iter().sum::<f64>() / ys.len() as f64;
    Some(if mean.abs() <= res { 0.0 } else { mean })
}

/// `p` drawn flat at `v`: every curve at `v`, named so.
fn flattened(p: &Panel, v: f64) -> Panel {
    let mut p = p.clone();
    for s in &mut p.series {
        for q in &mut s.points {
            q.1 = v;
        }
        s.name = format!("{} — constant {}", s.name, num(v, 6));
    }
    p
}

/// How a curve is stroked: a curve lying on an earlier one of its panel
/// (within a line width over nine tenths of its points) is drawn thin with
/// circle markers over it, so both stay visible.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    /// A full line.
    Solid,
    /// Long dashes.
    Dashed,
    /// A full line under half as wide, with circle markers.
    Thin,
}

/// Whether pixel paths `a` and `b` lie on each other.
fn same_path(a: &[(i32, i32)], b: &[(i32, i32)], tol: i32) -> bool {
    a.len() == b.len()
        && a.len() > 1
        && a.iter()
            .zip(b)
            .filter(|(p, q)| (p.0 - q.0).abs() <= tol && (p.1 - q.1).abs() <= tol)
            .count()
            * 10
            >= a.len() * 9
}

/// Colours no other legend entry has, for entries that would share one.
const SPARE: [Rgb; 8] = [
    (190, 40, 60),
    (130, 80, 190),
    (30, 160, 170),
    (140, 110, 60),
    (220, 80, 160),
    (90, 90, 90),
    (0, 90, 160),
    (170, 170, 40),
];

/// `fig` with every legend entry (series name) in its own colour.
pub fn legible(fig: &Figure) -> Figure {
    let mut fig = fig.clone();
    let mut owner: Vec<(String, Rgb)> = Vec::new();
    let mut spare = SPARE.iter().copied();
    for p in &mut fig.panels {
        for s in &mut p.series {
            if let Some((_, c)) = owner.iter().find(|(n, _)| *n == s.name) {
                s.rgb = *c;
                continue;
            }
            if owner.iter().any(|(_, c)| *c == s.rgb) {
                let used = |c: &Rgb| owner.iter().any(|(_, o)| o == c);
                if let Some(c) = spare.by_ref().find(|c| !used(c)) {
                    s.rgb = c;
                }
            }
            owner.push((s.name.clone(), s.rgb));
        }
    }
    fig
}

fn range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return if log { (0.1, 1.0) } else { (0.0, 1.0) };
    }
    if log {
        let (l, h) = (lo.log10(), hi.log10());
        let pad = ((h - l) * 0.04).max(0.05);
        (10f64.powf(l - pad), 10f64.powf(h + pad))
    } else {
        let pad = ((hi - lo) * 0.05)
            .max(hi.abs().max(lo.abs()) * 1e-3)
            .max(1e-12);
        (lo - pad, hi + pad)
    }
}

fn rgb(c: Rgb) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

/// Splits `text` into lines no wider than `width` px in `font` (at
/// spaces; a single word wider than that stays whole).
pub fn wrap_px<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    font: &TextStyle,
    width: f64,
) -> Vec<String> {
    let wide = |t: &str| {
        area.estimate_text_size(t, font)
            .map(|(w, _)| w as f64 > width)
            .unwrap_or(false)
    };
    // "f2 = 12.763 Hz" stays on one line: "=" and units hold to their number.
    const UNITS: [&str; 9] = ["Hz", "km/h", "mm", "m", "s", "rad/s", "°", "kN", "N"];
    let mut words: Vec<String> = vec![];
    for w in text.split(' ') {
        let glue = w == "="
            || words.last().is_some_and(|l: &String| l.ends_with('='))
            || UNITS
                .iter()
                .any(|u| w.trim_end_matches([',', ';', ')']) == *u);
        match words.last_mut() {
            Some(l) if glue => {
                l.push(' ');
                l.push_str(w);
            }
            _ => words.push(w.to_string()),
        }
    }
    let mut lines: Vec<String> = vec![];
    let mut line = String::new();
    for word in &words {
        let word = word.as_str();
        let tried = if line.is_empty() {
            word.to_string()
        } else {
            format!("{line} {word}")
        };
        if !line.is_empty() && wide(&tried) {
            lines.push(std::mem::replace(&mut line, word.to_string()));
        } else {
            line = tried;
        }
    }
    lines.push(line);
    lines
}

/// Draws `fig` on `root` (any backend), text scaled by `scale` (1 at
/// 1600×900); returns each panel's calibration.
pub fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
    scale: f64,
    look: &Look,
) -> anyhow::Result<Vec<Calibration>> {
    style::register_font();
    let flat: Vec<Option<f64>> = fig.panels.iter().map(flat_value).collect();
    let fig = &legible(&Figure {
        panels: fig
            .panels
            .iter()
            .zip(&flat)
            .map(|(p, f)| f.map_or_else(|| p.clone(), |v| flattened(p, v)))
            .collect(),
        ..fig.clone()
    });
    root.fill(&WHITE).map_err(err)?;
    let (w, h) = root.dim_in_pixel();
    let px = |v: f64| (v * scale).round() as i32;
    let title_font = (FONT, look.text(look.title_px, scale))
        .into_font()
        .color(&rgb(style::INK));
    // On a slide a title too wide for the picture goes on two lines.
    let title_lines = match look.style {
        Style::Paper => vec![fig.title.clone()],
        Style::Slide => wrap_px(
            root,
            &fig.title,
            &title_font,
            w as f64 - 2.0 * px(30.0) as f64,
        ),
    };
    let line_h = look.title_px * 1.2;
    let title_h = px(look.title_px * 1.8 + line_h * (title_lines.len() as f64 - 1.0)) as u32;
    let (title, body) = root.split_vertically(title_h);
    for (k, t) in title_lines.iter().enumerate() {
        title
            .draw_text(
                t,
                &title_font,
                (px(30.0), px(look.title_px * 0.4 + line_h * k as f64)),
            )
            .map_err(err)?;
    }
    let legend_share = match look.style {
        Style::Paper => 0.25,
        Style::Slide => 0.3,
    };
    let legend_w = (w as f64 * legend_share).round() as u32;
    let (plots, legend) = body.split_horizontally(w - legend_w);
    let mut strokes: Vec<Drawn> = Vec::new();
    let n = fig.panels.len().max(1);
    // more than four panels: two columns, row by row
    let rows = if n > 4 {
        plots.split_evenly((n.div_ceil(2), 2))
    } else {
        plots.split_evenly((n, 1))
    };
    let _ = h;
    let mut out = Vec::new();
    for ((p, area), flat) in fig.panels.iter().zip(&rows).zip(&flat) {
        let xs = p.series.iter().flat_map(|s| s.points.iter().map(|q| q.0));
        let ys = p.series.iter().flat_map(|s| s.points.iter().map(|q| q.1));
        let (x0, x1) = range(xs, p.x_log);
        let (x0, x1) = if p.x_log {
            (x0, x1)
        } else {
            tight(p).unwrap_or((x0, x1))
        };
        let mut p = p.clone();
        // A log axis spanning under 1.5 decades gets too few labels: draw it linear.
        if p.y_log {
            let (lo, hi) = range(
                p.series.iter().flat_map(|s| s.points.iter().map(|q| q.1)),
                true,
            );
            p.y_log = (hi / lo).log10() >= 1.5;
        }
        let p = &p;
        let (y0, y1) = match flat {
            // A flat panel: one unit (or half its value) either side.
            Some(v) => {
                let half = if *v == 0.0 { 1.0 } else { 0.5 * v.abs() };
                (v - half, v + half)
            }
            None => range(ys, p.y_log),
        };
        let (cal, drawn) = match (p.x_log, p.y_log) {
            (false, false) => panel(area, p, x0..x1, y0..y1, scale, look)?,
            (true, false) => panel(area, p, (x0..x1).log_scale(), y0..y1, scale, look)?,
            (false, true) => panel(area, p, x0..x1, (y0..y1).log_scale(), scale, look)?,
            (true, true) => panel(
                area,
                p,
                (x0..x1).log_scale(),
                (y0..y1).log_scale(),
                scale,
                look,
            )?,
        };
        for d in drawn {
            if !strokes.iter().any(|e| e.name == d.name) {
                strokes.push(d);
            }
        }
        out.push(cal);
        let c = out.last_mut().expect("pushed");
        c.x.v0 = x0;
        c.x.v1 = x1;
        c.y.v0 = y0;
        c.y.v1 = y1;
    }
    draw_legend(&legend, &strokes, &fig.notes, scale, look)?;
    Ok(out)
}

/// A legend entry: a series as drawn.
#[derive(Debug, Clone)]
struct Drawn {
    name: String,
    rgb: Rgb,
    stroke: Stroke,
    marked: bool,
}

/// Strokes `pts` (picture px) in `stroke` on `area`.
fn stroke_path<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    pts: &[(i32, i32)],
    c: Rgb,
    stroke: Stroke,
    scale: f64,
    look: &Look,
) -> anyhow::Result<()> {
    let px = |v: f64| (v * scale).round() as i32;
    let width = match stroke {
        Stroke::Thin => 0.45 * look.line_px,
        _ => look.line_px,
    };
    let st = ShapeStyle::from(&rgb(c)).stroke_width(px(width).max(1) as u32);
    match stroke {
        Stroke::Solid | Stroke::Thin => area.draw(&PathElement::new(pts.to_vec(), st)).map_err(err),
        Stroke::Dashed => area
            .draw(&plotters::element::DashedPathElement::new(
                pts.to_vec(),
                px(look.dash_px.0).max(1),
                px(look.dash_px.1).max(1),
                st,
            ))
            .map_err(err),
    }
}

/// Circle markers along `pts` (picture px), one every `gap` px of path,
/// the first `offset` px in.
fn markers<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    pts: &[(i32, i32)],
    c: Rgb,
    gap: f64,
    offset: f64,
    scale: f64,
    look: &Look,
) -> anyhow::Result<()> {
    let px = |v: f64| (v * scale).round() as i32;
    let shape = ShapeStyle::from(&rgb(c)).stroke_width(px(look.line_px * 0.7).max(1) as u32);
    let r = px(look.line_px * 2.2).max(3);
    let mut next = offset;
    let mut walked = 0.0;
    for w in pts.windows(2) {
        let d = (((w[1].0 - w[0].0) as f64).powi(2) + ((w[1].1 - w[0].1) as f64).powi(2)).sqrt();
        walked += d;
        if walked >= next {
            area.draw(&Circle::new(w[1], r, shape)).map_err(err)?;
            next = walked + gap;
        }
    }
    Ok(())
}

/// A linear x range that ends where the data ends (time, speed).
fn tight(p: &Panel) -> Option<(f64, f64)> {
    let xs = p.series.iter().flat_map(|s| s.points.iter().map(|q| q.0));
    let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    (lo.is_finite() && hi > lo).then_some((lo, hi))
}

fn panel<DB, X, Y>(
    area: &DrawingArea<DB, Shift>,
    p: &Panel,
    x: X,
    y: Y,
    scale: f64,
    look: &Look,
) -> anyhow::Result<(Calibration, Vec<Drawn>)>
where
    DB: DrawingBackend,
    X: AsRangedCoord<Value = f64>,
    Y: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    let px = |v: f64| (v * scale).round() as i32;
    let mut chart = ChartBuilder::on(area)
        .margin_left(px(20.0))
        .margin_right(px(30.0))
        .margin_top(px(12.0))
        .margin_bottom(px(8.0))
        .x_label_area_size(px(look.x_area_px))
        .y_label_area_size(px(look.y_area_px))
        .build_cartesian_2d(x, y)
        .map_err(err)?;
    let span = |r: std::ops::Range<f64>, log: bool| if log { 0.0 } else { (r.end - r.start).abs() };
    let (x_span, y_span) = (
        span(chart.x_range(), p.x_log),
        span(chart.y_range(), p.y_log),
    );
    let fmt_x = |v: &f64| tick_on(*v, x_span);
    let fmt_y = |v: &f64| tick_on(*v, y_span);
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(p.x_label.clone())
        .y_desc(p.y_label.clone())
        .x_label_formatter(&fmt_x)
        .y_label_formatter(&fmt_y)
        .x_labels(look.x_ticks)
        .y_labels(look.y_ticks)
        .label_style(
            (FONT, look.text(look.tick_px, scale))
                .into_font()
                .color(&rgb(style::INK)),
        )
        .axis_desc_style(
            (FONT, look.text(look.label_px, scale))
                .into_font()
                .color(&rgb(style::INK)),
        )
        .bold_line_style(RGBColor(215, 215, 215))
        .light_line_style(RGBColor(240, 240, 240));
    match look.style {
        Style::Paper => mesh.axis_style(rgb(style::INK)),
        Style::Slide => mesh
            .axis_style(
                ShapeStyle::from(&rgb(style::INK)).stroke_width(px(look.axis_px).max(1) as u32),
            )
            .light_line_style(TRANSPARENT),
    };
    mesh.draw().map_err(err)?;
    let (ylo, yhi) = {
        let r = chart.y_range();
        (r.start, r.end)
    };
    for m in &p.marks {
        let st = ShapeStyle::from(&rgb(m.rgb)).stroke_width(px(look.mark_px).max(1) as u32);
        chart
            .draw_series(DashedLineSeries::new(
                [(m.x, ylo), (m.x, yhi)],
                px(6.0),
                px(5.0),
                st,
            ))
            .map_err(err)?;
    }
    let mut series = Vec::new();
    let mut drawn = Vec::new();
    let finite = |q: &&(f64, f64)| q.0.is_finite() && q.1.is_finite();
    let paths: Vec<Vec<(i32, i32)>> = p
        .series
        .iter()
        .map(|s| {
            s.points
                .iter()
                .filter(finite)
                .map(|q| chart.backend_coord(q))
                .collect()
        })
        .collect();
    let tol = px(look.line_px).max(2);
    let plot = chart.plotting_area().strip_coord_spec();
    // Pixel paths are in the whole picture's coordinates; draw them on the
    // plotting area through its offset, clipped to it.
    let (ox, oy) = plot.get_base_pixel();
    for (k, s) in p.series.iter().enumerate() {
        let dups = (0..k)
            .filter(|&j| same_path(&paths[j], &paths[k], tol))
            .count();
        let stroke = match (dups, s.dashed) {
            (0, false) => Stroke::Solid,
            (0, true) => Stroke::Dashed,
            _ => Stroke::Thin,
        };
        let marked = p.marked.contains(&k) || stroke == Stroke::Thin;
        let local: Vec<(i32, i32)> = paths[k].iter().map(|q| (q.0 - ox, q.1 - oy)).collect();
        stroke_path(&plot, &local, s.rgb, stroke, scale, look)?;
        if marked {
            let gap = look.line_px * 14.0 * scale;
            markers(
                &plot,
                &local,
                s.rgb,
                gap,
                gap * (0.3 + 0.35 * dups as f64),
                scale,
                look,
            )?;
        }
        series.push((s.name.clone(), style::hex(s.rgb), stroke != Stroke::Solid));
        drawn.push(Drawn {
            name: s.name.clone(),
            rgb: s.rgb,
            stroke,
            marked,
        });
    }
    let xr = chart.x_range();
    let a = chart.backend_coord(&(xr.start, ylo));
    let b = chart.backend_coord(&(xr.end, yhi));
    let cal = Calibration {
        x: Axis {
            px0: a.0 as f64,
            px1: b.0 as f64,
            v0: 0.0,
            v1: 0.0,
            log: p.x_log,
        },
        y: Axis {
            px0: a.1 as f64,
            px1: b.1 as f64,
            v0: 0.0,
            v1: 0.0,
            log: p.y_log,
        },
        series,
    };
    Ok((cal, drawn))
}

fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Drawn],
    notes: &[(String, Rgb)],
    scale: f64,
    look: &Look,
) -> anyhow::Result<()> {
    let px = |v: f64| (v * scale).round() as i32;
    let font = (FONT, look.text(look.legend_px, scale))
        .into_font()
        .color(&rgb(style::INK));
    let (w, _) = area.dim_in_pixel();
    let slide = look.style == Style::Slide;
    let mut y = px(20.0);
    for e in entries {
        let mid = if slide {
            y + px(look.legend_px * 0.5)
        } else {
            y + px(10.0)
        };
        let sample = [(px(10.0), mid), (px(58.0), mid)];
        stroke_path(area, &sample, e.rgb, e.stroke, scale, look)?;
        if e.marked {
            let shape =
                ShapeStyle::from(&rgb(e.rgb)).stroke_width(px(look.line_px * 0.7).max(1) as u32);
            area.draw(&Circle::new(
                (px(34.0), mid),
                px(look.line_px * 2.2).max(3),
                shape,
            ))
            .map_err(err)?;
        }
        let lines = if slide {
            wrap_px(area, &e.name, &font, w as f64 - px(78.0) as f64)
        } else {
            vec![e.name.clone()]
        };
        for l in &lines {
            area.draw_text(l, &font, (px(68.0), y)).map_err(err)?;
            y += px(look.legend_px * 1.6);
        }
    }
    y += px(14.0);
    let small = (FONT, look.text(look.note_px, scale)).into_font();
    for (note, c) in notes {
        let lines = if slide {
            wrap_px(
                area,
                note,
                &small.clone().into(),
                w as f64 - px(20.0) as f64,
            )
        } else {
            vec![note.clone()]
        };
        for l in &lines {
            area.draw_text(l, &small.color(&rgb(*c)), (px(10.0), y))
                .map_err(err)?;
            y += px(look.note_px * 1.5);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_text_are_short_decimals() {
        assert_eq!(num(0.5000000000000001, 6), "0.5");
        assert_eq!(num(0.1 + 0.2, 6), "0.3");
        assert_eq!(num(80.00000000000001, 6), "80");
        assert_eq!(num(403.6982049050014, 4), "403.7");
        assert_eq!(num(-2e-28, 6), "0");
        assert_eq!(num(1234567.0, 3), "1234567");
    }

    /// A tick that should be 0 reads "0" (plotters hands ±10⁻¹⁷ on a
    /// ±0.2 axis); others keep their decimals, and small or large values
    /// read m·10ⁿ, never e-notation.
    #[test]
    fn ticks_read_as_plain_numbers() {
        assert_eq!(tick_on(-1e-17, 0.4), "0");
        assert_eq!(tick_on(0.1 + 0.2, 1.0), "0.3");
        assert_eq!(tick_on(-0.2 + 1e-16, 0.4), "-0.2");
        assert_eq!(tick(2e-5), "2·10⁻⁵");
        assert_eq!(tick(-2.5e-5), "−2.5·10⁻⁵");
        assert_eq!(tick(1e-12), "10⁻¹²");
        assert_eq!(tick(9.9999999e5), "10⁶");
        assert_eq!(tick(12.5), "12.5");
        for v in [3e-7, 4.2e8, -7.7e-9] {
            assert!(!tick(v).contains('e'), "{}", tick(v));
        }
    }

    fn flat_panel(ys: &[f64]) -> Panel {
        Panel {
            series: vec![Series {
                name: "camber".into(),
                rgb: (0, 0, 0),
                points: ys.iter().enumerate().map(|(i, y)| (i as f64, *y)).collect(),
                dashed: false,
            }],
            ..Panel::default()
        }
    }

    /// Round-off (±3·10⁻¹⁵ about 0, or 10⁻¹² on 1500) is flat; a real
    /// millimetre-sized curve, or a small one on a log axis, is not.
    #[test]
    fn round_off_is_drawn_flat_and_signal_is_not() {
        assert_eq!(flat_value(&flat_panel(&[3e-15, -3e-15, 1e-15])), Some(0.0));
        let v = flat_value(&flat_panel(&[1500.0, 1500.0 + 1e-12])).unwrap();
        assert!((v - 1500.0).abs() < 1e-9);
        assert_eq!(flat_value(&flat_panel(&[0.0, -8.2, -2.0])), None);
        let mut small = flat_panel(&[1e-12, 2e-12]);
        small.y_log = true;
        assert_eq!(flat_value(&small), None);
        let p = flattened(&flat_panel(&[3e-15, -3e-15]), 0.0);
        assert_eq!(p.series[0].name, "camber — constant 0");
        assert!(p.series[0].points.iter().all(|q| q.1 == 0.0));
    }

    /// Two names sharing a colour get two colours; a name keeps one colour.
    #[test]
    fn legends_get_their_own_colours_and_hidden_curves_show() {
        let s = |name: &str, rgb: Rgb, k: f64| Series {
            name: name.into(),
            rgb,
            points: (0..20).map(|i| (i as f64, k * i as f64)).collect(),
            dashed: false,
        };
        let fig = Figure {
            panels: vec![
                Panel {
                    series: vec![s("rigid", (1, 2, 3), 1.0), s("fe", (9, 9, 9), 1.0)],
                    ..Panel::default()
                },
                Panel {
                    series: vec![s("toe", (1, 2, 3), 2.0), s("rigid", (7, 7, 7), 3.0)],
                    ..Panel::default()
                },
            ],
            ..Figure::default()
        };
        let out = legible(&fig);
        let (a, b) = (&out.panels[0], &out.panels[1]);
        assert!(b.series[0].rgb != (1, 2, 3), "toe kept rigid's colour");
        assert_eq!(b.series[1].rgb, (1, 2, 3), "rigid keeps one colour");
        assert_eq!((a.series[0].rgb, a.series[1].rgb), ((1, 2, 3), (9, 9, 9)));
    }

    /// A curve lying on an earlier one is drawn thin (one polyline, under
    /// half the width) with circle markers; the earlier one stays full.
    #[test]
    fn a_curve_lying_on_another_stays_visible() {
        let s = |name: &str, rgb: Rgb| Series {
            name: name.into(),
            rgb,
            points: (0..50)
                .map(|i| (i as f64, (i as f64 / 8.0).sin()))
                .collect(),
            dashed: false,
        };
        let fig = Figure {
            panels: vec![Panel {
                series: vec![s("rigid", (10, 20, 30)), s("fe", (200, 100, 0))],
                ..Panel::default()
            }],
            ..Figure::default()
        };
        let mut text = String::new();
        {
            let root = SVGBackend::with_string(&mut text, (800, 450)).into_drawing_area();
            draw_figure(&root, &fig, 0.5, &Look::paper()).unwrap();
            root.present().unwrap();
        }
        let doc = roxmltree::Document::parse(&text).unwrap();
        let width = |hex: &str| -> Vec<f64> {
            doc.descendants()
                .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(hex))
                .filter(|n| n.attribute("points").unwrap().split_whitespace().count() == 50)
                .map(|n| n.attribute("stroke-width").unwrap().parse().unwrap())
                .collect()
        };
        let (a, b) = (width("#0A141E"), width("#C86400"));
        assert_eq!((a.len(), b.len()), (1, 1), "{a:?} {b:?}");
        assert!(b[0] < 0.5 * a[0] + 0.5, "{} vs {}", b[0], a[0]);
        let circles = doc
            .descendants()
            .filter(|n| n.has_tag_name("circle") && n.attribute("stroke") == Some("#C86400"))
            .count();
        assert!(circles >= 4, "{circles} markers");
    }
}
