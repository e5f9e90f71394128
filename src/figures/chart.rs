//! A figure of stacked line-chart panels drawn with plotters: a title, axis
//! labels with units, linear or logarithmic axes, solid and dashed series,
//! vertical marks, and the legend in a strip to the right, outside the data.
//! Each panel's axis calibration (two pixel–value pairs per axis) is
//! returned so the SVG can carry it for machine checks.

use super::style::{self, FONT, Rgb};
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

/// A short number for a tick label.
pub fn tick(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        let e = a.log10().round();
        if (a / 10f64.powf(e) - 1.0).abs() < 1e-6 {
            let sup: String = format!("{}", e as i64)
                .chars()
                .map(|c| match c {
                    '-' => '⁻',
                    d => ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹']
                        [d as usize - '0' as usize],
                })
                .collect();
            format!("{}10{sup}", if v < 0.0 { "−" } else { "" })
        } else {
            format!("{v:.0e}")
        }
    } else {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    }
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

/// Draws `fig` on `root` (any backend), text scaled by `scale` (1 at
/// 1600×900); returns each panel's calibration.
pub fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
    scale: f64,
) -> anyhow::Result<Vec<Calibration>> {
    style::register_font();
    root.fill(&WHITE).map_err(err)?;
    let (w, h) = root.dim_in_pixel();
    let px = |v: f64| (v * scale).round() as i32;
    let title_h = px(style::TITLE_PX * 1.8) as u32;
    let (title, body) = root.split_vertically(title_h);
    title
        .draw_text(
            &fig.title,
            &(FONT, px(style::TITLE_PX))
                .into_font()
                .color(&rgb(style::INK)),
            (px(30.0), px(style::TITLE_PX * 0.4)),
        )
        .map_err(err)?;
    let legend_w = (w as f64 * 0.25).round() as u32;
    let (plots, legend) = body.split_horizontally(w - legend_w);
    draw_legend(&legend, fig, scale)?;
    let n = fig.panels.len().max(1);
    // more than four panels: two columns, row by row
    let rows = if n > 4 {
        plots.split_evenly((n.div_ceil(2), 2))
    } else {
        plots.split_evenly((n, 1))
    };
    let _ = h;
    let mut out = Vec::new();
    for (p, area) in fig.panels.iter().zip(&rows) {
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
        let (y0, y1) = range(ys, p.y_log);
        out.push(match (p.x_log, p.y_log) {
            (false, false) => panel(area, p, x0..x1, y0..y1, scale)?,
            (true, false) => panel(area, p, (x0..x1).log_scale(), y0..y1, scale)?,
            (false, true) => panel(area, p, x0..x1, (y0..y1).log_scale(), scale)?,
            (true, true) => panel(area, p, (x0..x1).log_scale(), (y0..y1).log_scale(), scale)?,
        });
        let c = out.last_mut().expect("pushed");
        c.x.v0 = x0;
        c.x.v1 = x1;
        c.y.v0 = y0;
        c.y.v1 = y1;
    }
    Ok(out)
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
) -> anyhow::Result<Calibration>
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
        .x_label_area_size(px(62.0))
        .y_label_area_size(px(110.0))
        .build_cartesian_2d(x, y)
        .map_err(err)?;
    let fmt = |v: &f64| tick(*v);
    chart
        .configure_mesh()
        .x_desc(p.x_label.clone())
        .y_desc(p.y_label.clone())
        .x_label_formatter(&fmt)
        .y_label_formatter(&fmt)
        .x_labels(10)
        .y_labels(6)
        .label_style(
            (FONT, px(style::TICK_PX))
                .into_font()
                .color(&rgb(style::INK)),
        )
        .axis_desc_style(
            (FONT, px(style::LABEL_PX))
                .into_font()
                .color(&rgb(style::INK)),
        )
        .bold_line_style(RGBColor(215, 215, 215))
        .light_line_style(RGBColor(240, 240, 240))
        .axis_style(rgb(style::INK))
        .draw()
        .map_err(err)?;
    let (ylo, yhi) = {
        let r = chart.y_range();
        (r.start, r.end)
    };
    for m in &p.marks {
        let st = ShapeStyle::from(&rgb(m.rgb)).stroke_width(px(1.5).max(1) as u32);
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
    for s in &p.series {
        let st = ShapeStyle::from(&rgb(s.rgb)).stroke_width(px(3.0).max(1) as u32);
        let pts = s
            .points
            .iter()
            .copied()
            .filter(|q| q.0.is_finite() && q.1.is_finite());
        if s.dashed {
            chart
                .draw_series(DashedLineSeries::new(pts, px(12.0), px(7.0), st))
                .map_err(err)?;
        } else {
            chart.draw_series(LineSeries::new(pts, st)).map_err(err)?;
        }
        series.push((s.name.clone(), style::hex(s.rgb), s.dashed));
    }
    let xr = chart.x_range();
    let a = chart.backend_coord(&(xr.start, ylo));
    let b = chart.backend_coord(&(xr.end, yhi));
    Ok(Calibration {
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
    })
}

fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    fig: &Figure,
    scale: f64,
) -> anyhow::Result<()> {
    let px = |v: f64| (v * scale).round() as i32;
    let mut seen: Vec<(String, Rgb, bool)> = Vec::new();
    for s in fig.panels.iter().flat_map(|p| &p.series) {
        if !seen.iter().any(|(n, _, _)| *n == s.name) {
            seen.push((s.name.clone(), s.rgb, s.dashed));
        }
    }
    let font = (FONT, px(style::TICK_PX))
        .into_font()
        .color(&rgb(style::INK));
    let mut y = px(20.0);
    for (name, c, dashed) in &seen {
        let st = ShapeStyle::from(&rgb(*c)).stroke_width(px(3.0).max(1) as u32);
        let line = [(px(10.0), y + px(10.0)), (px(58.0), y + px(10.0))];
        if *dashed {
            area.draw(&PathElement::new(vec![line[0], (px(26.0), line[0].1)], st))
                .map_err(err)?;
            area.draw(&PathElement::new(vec![(px(40.0), line[0].1), line[1]], st))
                .map_err(err)?;
        } else {
            area.draw(&PathElement::new(line.to_vec(), st))
                .map_err(err)?;
        }
        area.draw_text(name, &font, (px(68.0), y)).map_err(err)?;
        y += px(32.0);
    }
    y += px(14.0);
    let small = (FONT, px(style::TICK_PX * 0.8)).into_font();
    for (note, c) in &fig.notes {
        area.draw_text(note, &small.color(&rgb(*c)), (px(10.0), y))
            .map_err(err)?;
        y += px(24.0);
    }
    Ok(())
}
