//! Mode-shape figures: each displayed mode as a front-view line drawing at
//! its +max extreme over the undeformed ghost, with its caption
//! ([`crate::drawing::caption`]); one row per model, or a contact sheet of
//! every model's displayed modes.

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
    // Paper: a 20 px title and two 15 px lines of detail in 64 px.
    let (title_dy, detail_dy) = match look.style {
        Style::Paper => (26.0, 19.0),
        Style::Slide => (look.caption_px * 1.25, look.detail_px * 1.2),
    };
    let text_h = match look.style {
        Style::Paper => (64.0 * scale).round(),
        Style::Slide => {
            ((title_dy + detail_dy * look.detail_lines as f64 + 0.3 * look.detail_px) * scale)
                .round()
        }
    };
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
    let title = if slide {
        super::chart::wrap_px(area, &caption.title(), &big, room)
            .into_iter()
            .next()
            .unwrap_or_default()
    } else {
        caption.title()
    };
    area.draw_text(&title, &big, ((8.0 * scale) as i32, y))
        .map_err(err)?;
    let lines = if slide {
        super::chart::wrap_px(area, &caption.detail(), &small, room)
    } else {
        let chars = (room / (15.0 * scale * 0.56)).max(10.0) as usize;
        wrap(&caption.detail(), chars)
    };
    for (k, l) in lines.iter().take(look.detail_lines).enumerate() {
        let dy = ((title_dy + detail_dy * k as f64) * scale) as i32;
        area.draw_text(l, &small, ((8.0 * scale) as i32, y + dy))
            .map_err(err)?;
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
    let title_h = (look.title_px * 1.8 * scale) as u32;
    let (top, body) = root.split_vertically(title_h);
    let ink = RGBColor(style::INK.0, style::INK.1, style::INK.2);
    top.draw_text(
        title,
        &(
            FONT,
            match look.style {
                Style::Paper => (look.title_px * scale) as i32,
                Style::Slide => look.text(look.title_px, scale),
            },
        )
            .into_font()
            .color(&ink),
        (
            (30.0 * scale) as i32,
            (look.title_px * 0.4 * scale) as i32,
        ),
    )
    .map_err(err)?;
    let cols = rows.iter().map(|r| r.1.len()).max().unwrap_or(1).max(1);
    let cells = body.split_evenly((rows.len().max(1), cols));
    for (r, (m, caps)) in rows.iter().enumerate() {
        for (c, cap) in caps.iter().enumerate() {
            let cell = &cells[r * cols + c];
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
