//! One style for every figure and animation frame: the model palette (the
//! viewer's series colours: rigid blue, fe orange, fe_loaded green), part
//! colours for the front-view drawings, text sizes, and the embedded open
//! font (DejaVu Sans, licence in `assets/fonts/DejaVuSans-LICENSE.txt`) so
//! PNGs need no system font.

use crate::model_id::ModelId;
use std::sync::Once;

/// An RGB colour.
pub type Rgb = (u8, u8, u8);

/// The font family name figures ask for.
pub const FONT: &str = "sans-serif";
/// DejaVu Sans, embedded.
pub static FONT_TTF: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Registers the embedded font with plotters (once).
pub fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        for style in [
            plotters::style::FontStyle::Normal,
            plotters::style::FontStyle::Bold,
            plotters::style::FontStyle::Italic,
        ] {
            plotters::style::register_font(FONT, style, FONT_TTF)
                .unwrap_or_else(|_| panic!("the embedded DejaVu Sans parses"));
        }
    });
}

/// The colour of model `name` (the viewer's series colours), grey when unknown.
pub fn model_rgb(name: &str) -> Rgb {
    match ModelId::from_name(name) {
        Some(ModelId::Rigid) => (60, 130, 230),
        Some(ModelId::Fe) => (240, 140, 30),
        Some(ModelId::FeLoaded) => (60, 190, 90),
        None => (110, 110, 110),
    }
}

/// Road series.
pub const ROAD: Rgb = (150, 150, 150);
/// Axis text, frames.
pub const INK: Rgb = (30, 30, 30);
/// The undeformed ghost of a mode drawing.
pub const GHOST: Rgb = (185, 185, 190);
/// Marks (natural frequencies, exciting speeds).
pub const MARK: Rgb = (120, 120, 120);
/// A hex colour `#RRGGBB`.
pub fn hex(c: Rgb) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// Colours of a front-view drawing's parts (light background).
pub fn part_rgb(kind: crate::drawing::PartKind) -> Rgb {
    use crate::drawing::PartKind::*;
    match kind {
        Body => (150, 170, 200),
        Chassis => (60, 75, 100),
        UpperArm => (235, 130, 20),
        LowerArm => (205, 80, 35),
        Upright => (190, 30, 55),
        TieRod => (150, 100, 190),
        Spring => (40, 160, 70),
        Tire => (55, 55, 60),
        Rim => (175, 175, 185),
        Road => (150, 150, 150),
        Joint => (20, 20, 20),
    }
}

/// Title text height, px at 1600×900 (scaled with the figure).
pub const TITLE_PX: f64 = 34.0;
/// Axis label text height, px.
pub const LABEL_PX: f64 = 24.0;
/// Tick text height, px.
pub const TICK_PX: f64 = 20.0;
