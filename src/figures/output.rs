//! Figure files: SVG through plotters' SVG backend (text as `<text>`, no
//! font needed to read it; the axis calibration appended as metadata) and
//! PNG rasterised from that SVG, anti-aliased, by resvg with the embedded
//! font ([`super::rasterise`]), encoded with the `png` crate. Files are
//! written to a temporary name and renamed, so a failed figure leaves
//! nothing half-written.

use super::chart::{Calibration, draw_figure};
use super::modes::draw_mode_grid;
use super::style::Look;
use super::{Content, Inputs};
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// SVG, PNG or both.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Scalable vector graphics.
    Svg,
    /// Portable network graphics.
    Png,
    /// One of each.
    Both,
}

impl Format {
    /// The extensions written.
    pub fn extensions(self) -> &'static [&'static str] {
        match self {
            Format::Svg => &["svg"],
            Format::Png => &["png"],
            Format::Both => &["svg", "png"],
        }
    }
}

/// Text and line scale of a picture `size` (1 at 1600×900).
pub fn scale_of(size: (u32, u32)) -> f64 {
    (size.0 as f64 / 1600.0)
        .min(size.1 as f64 / 900.0)
        .max(0.25)
}

/// The scale a `look` draws a picture `size` at: [`scale_of`] on paper; on
/// a slide the larger of the two ratios, since a picture not 16:9 is fitted
/// to the slide by its longer side and its text must stay ≥ 18 pt there.
pub fn scale_in(size: (u32, u32), look: &Look) -> f64 {
    match look.style {
        super::style::Style::Paper => scale_of(size),
        super::style::Style::Slide => (size.0 as f64 / 1600.0)
            .max(size.1 as f64 / 900.0)
            .max(0.25),
    }
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    c: &Content,
    inputs: &Inputs,
    scale: f64,
    look: &Look,
) -> anyhow::Result<Vec<Calibration>> {
    let out = match c {
        Content::Chart(f) => draw_figure(&root, f, scale, look)?,
        Content::Modes(title, rows) => {
            let rig = super::rig(inputs);
            draw_mode_grid(
                &root,
                title,
                rows,
                &rig,
                inputs.scene.view.magnification,
                scale,
                look,
            )?;
            vec![]
        }
    };
    root.present().map_err(super::chart::err)?;
    Ok(out)
}

/// The SVG text of `c` in the paper look.
pub fn svg(c: &Content, inputs: &Inputs, size: (u32, u32)) -> anyhow::Result<String> {
    svg_in(c, inputs, size, &Look::paper())
}

/// The SVG text of `c` in `look`.
pub fn svg_in(
    c: &Content,
    inputs: &Inputs,
    size: (u32, u32),
    look: &Look,
) -> anyhow::Result<String> {
    let mut text = String::new();
    let cal = {
        let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
        draw(root, c, inputs, scale_in(size, look), look)?
    };
    if !cal.is_empty() {
        let meta = format!(
            "<metadata id=\"wishbone-axes\">{}</metadata>\n</svg>",
            serde_json::to_string(&cal)?
                .replace('&', "&amp;")
                .replace('<', "&lt;")
        );
        if let Some(i) = text.rfind("</svg>") {
            text.replace_range(i.., &meta);
        }
    }
    Ok(text)
}

/// The PNG bytes of `c` in the paper look.
pub fn png(c: &Content, inputs: &Inputs, size: (u32, u32)) -> anyhow::Result<Vec<u8>> {
    png_in(c, inputs, size, &Look::paper())
}

/// The PNG bytes of `c` in `look`: its SVG, rasterised.
pub fn png_in(
    c: &Content,
    inputs: &Inputs,
    size: (u32, u32),
    look: &Look,
) -> anyhow::Result<Vec<u8>> {
    super::rasterise::png(&svg_in(c, inputs, size, look)?)
}

/// PNG-encodes an RGB buffer.
pub fn encode_png(rgb: &[u8], size: (u32, u32)) -> anyhow::Result<Vec<u8>> {
    let mut out = Vec::new();
    let mut enc = ::png::Encoder::new(&mut out, size.0, size.1);
    enc.set_color(::png::ColorType::Rgb);
    enc.set_depth(::png::BitDepth::Eight);
    let mut w = enc.write_header()?;
    w.write_image_data(rgb)?;
    w.finish()?;
    Ok(out)
}

/// Writes `bytes` to `path` atomically (temporary file in the same folder, renamed).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    let dir = crate::atomic_file::folder_of(path);
    let mut tmp = crate::atomic_file::temp_beside(path, ".wishbone-", ".part")
        .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", dir.display()))?;
    std::io::Write::write_all(&mut tmp, bytes)?;
    tmp.persist(path)
        .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", path.display()))?;
    readable(path)
}

/// Gives a finished file the usual permissions (temporary files are 0600).
pub fn readable(path: &Path) -> anyhow::Result<()> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o644))?;
    }
    let _ = path;
    Ok(())
}

/// Renders figure `name` into `dir` in `format`; returns the files written.
pub fn render(
    name: &str,
    inputs: &Inputs,
    dir: &Path,
    format: Format,
    size: (u32, u32),
    look: &Look,
) -> anyhow::Result<Vec<PathBuf>> {
    let c = super::content_in(name, inputs, look)?;
    // One drawing: the PNG is the SVG rasterised.
    let svg = svg_in(&c, inputs, size, look)?;
    let mut out = Vec::new();
    for ext in format.extensions() {
        let path = dir.join(format!("{name}.{ext}"));
        let bytes = match *ext {
            "svg" => svg.clone().into_bytes(),
            _ => super::rasterise::png(&svg)?,
        };
        write_atomic(&path, &bytes)?;
        out.push(path);
    }
    Ok(out)
}
