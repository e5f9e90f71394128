//! Mode-shape figures: each displayed mode as a front-view line drawing at
//! its +max extreme over the undeformed ghost, with its caption
//! ([`crate::drawing::caption`]); one model's modes in the grid that draws
//! them largest in the picture ([`grid_for`]), or a contact sheet of every
//! model's displayed modes, a row each.

use super::chart::err;
use super::style::{self, FONT, Look, Rgb, Style};
use crate::drawing::{
    FrontRig, ModeCaption, Part, Stroke, View, draw_model, mode_scale, picture_bounds, project,
};
use crate::scene::build::SolvedModel;
use nalgebra::DVector;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Maps picture metres into a pixel box, aspect kept, y up.
#[derive(Debug, Clone, Copy)]
pub struct Fit {
    scale: f64,
    ox: f64,
    oy: f64,
}

impl Fit {
    /// Fits picture box `b` into `w × h` px with `margin` px.
    pub fn new(b: [f64; 4], w: f64, h: f64, margin: f64) -> Fit {
        let scale = ((w - 2.0 * margin) / (b[2] - b[0])).min((h - 2.0 * margin) / (b[3] - b[1]));
        let ox = (w - scale * (b[2] - b[0])) / 2.0 - scale * b[0];
        let oy = (h + scale * (b[3] - b[1])) / 2.0 + scale * b[1];
        Fit { scale, ox, oy }
    }

    /// Pixel of picture point `q`.
    pub fn px(&self, q: [f64; 2]) -> (f64, f64) {
        (self.ox + self.scale * q[0], self.oy - self.scale * q[1])
    }

    /// The same fit moved down by `dy_px`.
    pub fn shifted(self, dy_px: f64) -> Fit {
        Fit {
            oy: self.oy + dy_px,
            ..self
        }
    }

    /// Pixels per metre.
    pub fn scale(&self) -> f64 {
        self.scale
    }
}

fn rgba(c: Rgb, a: f64) -> RGBAColor {
    RGBAColor(c.0, c.1, c.2, a)
}

/// Draws `parts` (front view) on `area` through `fit`; `ghost` draws them
/// pale, outlines only.
fn draw_parts<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    fit: &Fit,
    parts: &[Part],
    ghost: bool,
    line_px: f64,
) -> anyhow::Result<()> {
    for p in parts {
        let pts: Vec<(i32, i32)> = p
            .points
            .iter()
            .map(|q| {
                let (x, y) = fit.px(project(View::Front, *q).0);
                (x.round() as i32, y.round() as i32)
            })
            .collect();
        let c = if ghost {
            style::GHOST
        } else {
            style::part_rgb(p.kind)
        };
        let width = (line_px * if ghost { 0.7 } else { 1.0 }).max(1.0) as u32;
        match p.stroke {
            Stroke::Fill => {
                let alpha = if ghost { 0.25 } else { 0.85 };
                area.draw(&Polygon::new(pts, rgba(c, alpha).filled()))
                    .map_err(err)?;
            }
            Stroke::Line => {
                area.draw(&PathElement::new(pts, rgba(c, 1.0).stroke_width(width)))
                    .map_err(err)?;
            }
            Stroke::Dot => {
                for q in pts {
                    area.draw(&Circle::new(
                        q,
                        (line_px * 1.3) as i32,
                        rgba(c, 1.0).filled(),
                    ))
                    .map_err(err)?;
                }
            }
        }
    }
    Ok(())
}

/// Splits `text` into lines of at most about `chars` characters, at ", " or "; ".
pub fn wrap(text: &str, chars: usize) -> Vec<String> {
    let mut lines = vec![String::new()];
    for piece in text.split_inclusive([',', ';']) {
        let last = lines.last_mut().expect("one line");
        if !last.is_empty() && last.chars().count() + piece.chars().count() > chars {
            lines.push(piece.trim_start().to_string());
        } else {
            last.push_str(piece);
        }
    }
    lines
}

/// The caption's line steps under a mode drawing, px at 1600×900: title
/// to first detail line, detail to detail (paper: a 20 px title and two
/// 15 px lines of detail in 64 px).
fn text_steps(look: &Look) -> (f64, f64) {
    match look.style {
        Style::Paper => (26.0, 19.0),
        Style::Slide => (look.caption_px * 1.2, look.detail_px * 1.2),
    }
}

/// Lines of caption a slide keeps under a mode drawing.
const SLIDE_LINES: usize = 4;

/// A slide's caption, f first: "fe 3: 723.7 Hz" and "ξ = 10.2,
/// upper-link bending" (ξ ≥ 1 is overdamped), each wrapped to the cell.
pub fn slide_caption(c: &ModeCaption) -> [String; 2] {
    let num = super::chart::num;
    let first = format!("{} {}: {} Hz", c.model, c.number, num(c.frequency_hz(), 4));
    let xi = format!("ξ = {}", num(c.damping_ratio, 3));
    let second = match &c.name {
        Some(n) => format!("{xi}, {n}"),
        None => xi,
    };
    [first, second]
}

/// The height of the caption under a mode drawing, picture px.
fn caption_px(look: &Look, scale: f64) -> f64 {
    let (title_dy, _) = text_steps(look);
    match look.style {
        Style::Paper => (64.0 * scale).round(),
        Style::Slide => ((title_dy * SLIDE_LINES as f64 + 0.3 * look.detail_px) * scale).round(),
    }
}

/// The (rows, columns) that draw `n` cells of a `bounds` picture (metres)
/// largest in `w × h` px, each cell losing `text_px` to its caption.
pub fn grid_for(n: usize, bounds: [f64; 4], w: f64, h: f64, text_px: f64) -> (usize, usize) {
    let n = n.max(1);
    let (bw, bh) = (bounds[2] - bounds[0], bounds[3] - bounds[1]);
    (1..=n)
        .map(|cols| {
            let rows = n.div_ceil(cols);
            let fit = (w / cols as f64 / bw).min((h / rows as f64 - text_px).max(0.0) / bh);
            ((rows, cols), fit)
        })
        // The largest drawing; of equal ones, the grid with fewest empty cells.
        .max_by(|a, b| {
            a.1.total_cmp(&b.1)
                .then((b.0.0 * b.0.1).cmp(&(a.0.0 * a.0.1)))
        })
        .map(|x| x.0)
        .unwrap_or((1, n))
}

/// One mode cell: ghost, the mode at +max, caption below.
pub fn draw_mode<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    m: &SolvedModel,
    rig: &FrontRig,
    caption: &ModeCaption,
    magnification: f64,
    scale: f64,
    look: &Look,
) -> anyhow::Result<()> {
    let (w, h) = area.dim_in_pixel();
    let slide = look.style == Style::Slide;
    let (title_dy, detail_dy) = text_steps(look);
    let text_h = caption_px(look, scale);
    let reach = magnification * crate::drawing::MODE_AMPLITUDE_M;
    let fit = Fit::new(
        picture_bounds(rig, View::Front, reach),
        w as f64,
        h as f64 - text_h,
        6.0 * scale,
    );
    let zero = DVector::zeros(m.model.dof_count());
    let line = (look.line_px * scale).max(1.0);
    draw_parts(
        area,
        &fit,
        &draw_model(m, rig, &zero, 1.0, 1.0, Some(0.0)),
        true,
        line,
    )?;
    let phi = m.modes.shape(caption.number - 1);
    let k = mode_scale(m, &phi, magnification);
    draw_parts(
        area,
        &fit,
        &draw_model(m, rig, &(phi * k), 1.0, 1.0, Some(0.0)),
        false,
        line,
    )?;
    let ink = RGBColor(style::INK.0, style::INK.1, style::INK.2);
    let y = (h as f64 - text_h) as i32;
    let big = (FONT, look.text(look.caption_px, scale))
        .into_font()
        .color(&ink);
    let small = (FONT, look.text(look.detail_px, scale))
        .into_font()
        .color(&ink);
    let room = w as f64 - 16.0 * scale;
    let x = (8.0 * scale) as i32;
    if slide {
        let [first, second] = slide_caption(caption);
        let mut lines = super::chart::wrap_px(area, &first, &big, room);
        let rest = super::chart::wrap_px(area, &second, &small, room);
        if lines.len() + rest.len() > SLIDE_LINES {
            // No room for the mode's name: f and ξ only.
            lines.extend(
                rest.into_iter()
                    .take(1)
                    .map(|l| l.split(',').next().unwrap_or_default().to_string()),
            );
        } else {
            lines.extend(rest);
        }
        for (k, l) in lines.iter().take(SLIDE_LINES).enumerate() {
            let dy = (title_dy * k as f64 * scale) as i32;
            area.draw_text(l, &big, (x, y + dy)).map_err(err)?;
        }
        return Ok(());
    }
    area.draw_text(&caption.title(), &big, (x, y))
        .map_err(err)?;
    let chars = (room / (15.0 * scale * 0.56)).max(10.0) as usize;
    for (k, l) in wrap(&caption.detail(), chars)
        .iter()
        .take(look.detail_lines)
        .enumerate()
    {
        let dy = ((title_dy + detail_dy * k as f64) * scale) as i32;
        area.draw_text(l, &small, (x, y + dy)).map_err(err)?;
    }
    Ok(())
}

/// A grid of mode cells: `rows` of (model, captions), title on top.
pub fn draw_mode_grid<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    rows: &[(&SolvedModel, Vec<ModeCaption>)],
    rig: &FrontRig,
    magnification: f64,
    scale: f64,
    look: &Look,
) -> anyhow::Result<()> {
    style::register_font();
    root.fill(&WHITE).map_err(err)?;
    let ink = RGBColor(style::INK.0, style::INK.1, style::INK.2);
    let font = (
        FONT,
        match look.style {
            Style::Paper => (look.title_px * scale) as i32,
            Style::Slide => look.text(look.title_px, scale),
        },
    )
        .into_font()
        .color(&ink);
    let (w, _) = root.dim_in_pixel();
    let lines = match look.style {
        Style::Paper => vec![title.to_string()],
        Style::Slide => super::chart::wrap_px(root, title, &font, w as f64 - 60.0 * scale),
    };
    let line_h = look.title_px * 1.2;
    let title_h = ((look.title_px * 1.8 + line_h * (lines.len() as f64 - 1.0)) * scale) as u32;
    let (top, body) = root.split_vertically(title_h);
    for (k, l) in lines.iter().enumerate() {
        top.draw_text(
            l,
            &font,
            (
                (30.0 * scale) as i32,
                ((look.title_px * 0.4 + line_h * k as f64) * scale) as i32,
            ),
        )
        .map_err(err)?;
    }
    let widest = rows.iter().map(|r| r.1.len()).max().unwrap_or(1).max(1);
    // One model, or any on a slide: the modes in turn in the grid that
    // draws them largest; several on paper: a row each.
    let flowing = rows.len() == 1 || look.style == Style::Slide;
    let (grid_rows, cols) = if flowing {
        let (w, h) = body.dim_in_pixel();
        let reach = magnification * crate::drawing::MODE_AMPLITUDE_M;
        grid_for(
            rows.iter().map(|r| r.1.len()).sum(),
            picture_bounds(rig, View::Front, reach),
            w as f64,
            h as f64,
            caption_px(look, scale),
        )
    } else {
        (rows.len().max(1), widest)
    };
    let cells = body.split_evenly((grid_rows, cols));
    let mut next = 0;
    for (r, (m, caps)) in rows.iter().enumerate() {
        for (c, cap) in caps.iter().enumerate() {
            let at = if flowing { next } else { r * cols + c };
            next += 1;
            let cell = &cells[at];
            let cell = cell.margin(4, 4, 4, 4);
            draw_mode(&cell, m, rig, cap, magnification, scale, look)?;
            let (w, h) = cell.dim_in_pixel();
            cell.draw(&Rectangle::new(
                [(0, 0), (w as i32 - 1, h as i32 - 1)],
                RGBColor(225, 225, 225),
            ))
            .map_err(err)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::grid_for;

    /// Four drawings 1 m wide, 0.7 m high in 1600 × 828 px with 64 px of
    /// caption each: in a row each is 400 px wide (400 px/m); in 2 × 2,
    /// min(800 / 1, (414 − 64) / 0.7) = 500 px/m; in a column,
    /// (207 − 64) / 0.7 = 204 px/m. The grid is 2 × 2.
    #[test]
    fn four_modes_fill_a_wide_picture_two_by_two() {
        assert_eq!(
            grid_for(4, [0.0, 0.0, 1.0, 0.7], 1600.0, 828.0, 64.0),
            (2, 2)
        );
        // Tall drawings stay in one row.
        assert_eq!(
            grid_for(4, [0.0, 0.0, 0.3, 1.0], 1600.0, 828.0, 64.0),
            (1, 4)
        );
        assert_eq!(
            grid_for(1, [0.0, 0.0, 1.0, 1.0], 800.0, 400.0, 10.0),
            (1, 1)
        );
    }
}
