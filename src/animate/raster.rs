//! One animation frame on the CPU: the parts of [`crate::drawing`]
//! rasterised anti-aliased with tiny-skia (the undeformed ghost first, then
//! the drawn state, painter's order by depth for the iso view), and the
//! caption drawn over it as SVG text rasterised by resvg in the embedded
//! font ([`crate::figures::rasterise`]: anti-aliased, decimal points on the
//! baseline).

use crate::drawing::{Part, Stroke, View, project};
use crate::figures::modes::Fit;
use crate::figures::style::{self, FONT, Rgb};
use tiny_skia::{FillRule, LineCap, LineJoin, Paint, PathBuilder, Pixmap, Transform};

fn paint(c: Rgb, alpha: f64) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(c.0, c.1, c.2, (alpha * 255.0).round() as u8);
    p.anti_alias = true;
    p
}

/// Draws `parts` seen from `view` onto `pix` through `fit`.
pub fn draw_parts(
    pix: &mut Pixmap,
    fit: &Fit,
    view: View,
    parts: &[Part],
    ghost: bool,
    line_px: f64,
) {
    let mut order: Vec<(f64, &Part)> = parts
        .iter()
        .map(|p| {
            let depth = p.points.iter().map(|q| project(view, *q).1).sum::<f64>()
                / p.points.len().max(1) as f64;
            (depth, p)
        })
        .collect();
    if view == View::Iso {
        order.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    for (_, p) in order {
        let pts: Vec<(f32, f32)> = p
            .points
            .iter()
            .map(|q| {
                let (x, y) = fit.px(project(view, *q).0);
                (x as f32, y as f32)
            })
            .collect();
        let c = if ghost {
            style::GHOST
        } else {
            style::part_rgb(p.kind)
        };
        match p.stroke {
            Stroke::Dot => {
                for (x, y) in pts {
                    if let Some(path) = PathBuilder::from_circle(x, y, (1.4 * line_px) as f32) {
                        pix.fill_path(
                            &path,
                            &paint(c, 1.0),
                            FillRule::Winding,
                            Transform::identity(),
                            None,
                        );
                    }
                }
            }
            _ => {
                let mut b = PathBuilder::new();
                let Some(&(x0, y0)) = pts.first() else {
                    continue;
                };
                b.move_to(x0, y0);
                for &(x, y) in &pts[1..] {
                    b.line_to(x, y);
                }
                if p.stroke == Stroke::Fill {
                    b.close();
                }
                let Some(path) = b.finish() else { continue };
                if p.stroke == Stroke::Fill {
                    let a = if ghost { 0.25 } else { 0.9 };
                    pix.fill_path(
                        &path,
                        &paint(c, a),
                        FillRule::Winding,
                        Transform::identity(),
                        None,
                    );
                } else {
                    let stroke = tiny_skia::Stroke {
                        width: (line_px * if ghost { 0.7 } else { 1.0 }) as f32,
                        line_cap: LineCap::Round,
                        line_join: LineJoin::Round,
                        ..Default::default()
                    };
                    pix.stroke_path(&path, &paint(c, 1.0), &stroke, Transform::identity(), None);
                }
            }
        }
    }
}

/// The pixmap as RGB bytes over white.
pub fn to_rgb(pix: &Pixmap) -> Vec<u8> {
    pix.pixels()
        .iter()
        .flat_map(|p| {
            let c = p.demultiply();
            let a = c.alpha() as u32;
            let over = |v: u8| ((v as u32 * a + 255 * (255 - a)) / 255) as u8;
            [over(c.red()), over(c.green()), over(c.blue())]
        })
        .collect()
}

/// `text` escaped for XML character data.
fn xml(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Draws caption lines (text, px height as plotters sizes it: 1.24 em) at
/// the top left of `pix`.
pub fn draw_caption(pix: &mut Pixmap, lines: &[(String, f64)]) -> anyhow::Result<()> {
    let (w, h) = (pix.width(), pix.height());
    let ink = style::hex(style::INK);
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">"
    );
    let mut y = 0.3 * lines.first().map_or(0.0, |l| l.1);
    for (text, size) in lines {
        let em = size / style::PLOTTERS_EM;
        svg += &format!(
            "<text x=\"{:.1}\" y=\"{:.1}\" font-family=\"{FONT}\" font-size=\"{em:.2}\" fill=\"{ink}\">{}</text>",
            0.6 * size,
            y + 0.95 * em,
            xml(text)
        );
        y += 1.35 * size;
    }
    svg += "</svg>";
    crate::figures::rasterise::render_over(&svg, pix)
}
