//! One style for every figure and animation frame: the model palette (the
//! viewer's series colours: rigid blue, fe orange, fe_loaded green), part
//! colours for the front-view drawings, text sizes and line widths in two
//! looks ([`Look::paper`], [`Look::slide`]), and the embedded open font
//! (DejaVu Sans, licence in `assets/fonts/DejaVuSans-LICENSE.txt`) so PNGs
//! need no system font.
//!
//! Sizes are px of a 1600×900 picture and scale with the picture
//! ([`crate::figures::output::scale_of`]). A picture shown full width on a
//! 13.33 × 7.5 in (16:9) slide has 1600 / 13.33 = 120 px per inch, so one
//! point (1/72 in) is 5/3 px and 18 pt is a 30 px em; in general an em of
//! `h` px in a picture of scale `s` reads `0.6 h / s` pt ([`points`]).
//! Text heights here are plotters' font sizes, which are [`PLOTTERS_EM`]
//! times the em (the SVG's `font-size`): the paper look's 34, 24, 20 and
//! 16 are 16.5, 11.6, 9.7 and 7.7 pt on the slide.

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

/// Title text height, px at 1600×900 (scaled with the figure), paper look.
pub const TITLE_PX: f64 = 34.0;
/// Axis label text height, px, paper look.
pub const LABEL_PX: f64 = 24.0;
/// Tick text height, px, paper look.
pub const TICK_PX: f64 = 20.0;

/// The width of the slide a picture is sized for, inches (16:9).
pub const SLIDE_WIDTH_IN: f64 = 13.333;
/// The height of that slide, inches.
pub const SLIDE_HEIGHT_IN: f64 = 7.5;
/// The smallest text a slide style draws, pt.
pub const SLIDE_MIN_PT: f64 = 18.0;
/// A plotters font size over the em it draws (its SVG `font-size` is the
/// size / 1.24, and its bitmap text matches that).
pub const PLOTTERS_EM: f64 = 1.24;

/// The size in points of a text `h_px` high in a `w × h` px picture shown as
/// large as fits on a 13.33 × 7.5 in slide.
pub fn points(h_px: f64, size: (u32, u32)) -> f64 {
    let in_per_px = (SLIDE_WIDTH_IN / size.0 as f64).min(SLIDE_HEIGHT_IN / size.1 as f64);
    h_px * in_per_px * 72.0
}

/// Today's figures (`paper`) or large text for a lecture hall (`slide`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// Text 10–20 pt on a 13.33 in slide: for papers and reading on screen.
    Paper,
    /// Every text ≥ 18 pt on a 13.33 in slide, thicker lines, fewer ticks.
    Slide,
}

impl Style {
    /// Parses `paper` or `slide`.
    pub fn parse(text: &str) -> Option<Style> {
        match text {
            "paper" => Some(Style::Paper),
            "slide" => Some(Style::Slide),
            _ => None,
        }
    }
}

/// Text heights, line widths, gaps and tick counts of a figure, px of a
/// 1600×900 picture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Look {
    /// Which style.
    pub style: Style,
    /// Title text height.
    pub title_px: f64,
    /// Axis label text height.
    pub label_px: f64,
    /// Tick label text height.
    pub tick_px: f64,
    /// Legend entry text height.
    pub legend_px: f64,
    /// Legend note text height.
    pub note_px: f64,
    /// Mode cell title text height.
    pub caption_px: f64,
    /// Mode cell detail text height.
    pub detail_px: f64,
    /// Curve width.
    pub line_px: f64,
    /// Mark (vertical dashed line) width.
    pub mark_px: f64,
    /// Axis line width.
    pub axis_px: f64,
    /// Dash and gap of a dashed curve.
    pub dash_px: (f64, f64),
    /// Height of the x tick-and-label strip under a panel.
    pub x_area_px: f64,
    /// Width of the y tick-and-label strip left of a panel.
    pub y_area_px: f64,
    /// Most tick labels on an x axis.
    pub x_ticks: usize,
    /// Most tick labels on a y axis.
    pub y_ticks: usize,
    /// Lines of mode detail text under a mode drawing.
    pub detail_lines: usize,
}

impl Look {
    /// Today's figures: 34 px title, 24 px labels, 20 px ticks and legend,
    /// 16 px notes (20, 14, 12 and 10 pt on a 13.33 in slide).
    pub const fn paper() -> Look {
        Look {
            style: Style::Paper,
            title_px: TITLE_PX,
            label_px: LABEL_PX,
            tick_px: TICK_PX,
            legend_px: TICK_PX,
            note_px: 16.0,
            caption_px: 20.0,
            detail_px: 15.0,
            line_px: 3.0,
            mark_px: 1.5,
            axis_px: 1.0,
            dash_px: (12.0, 7.0),
            x_area_px: 62.0,
            y_area_px: 110.0,
            x_ticks: 10,
            y_ticks: 6,
            detail_lines: 2,
        }
    }

    /// Slides: no em under 30 px (18 pt on a 13.33 in slide), title em
    /// 38 px (23 pt), axis labels 32 px (19 pt), lines 5 px, at most 6 × 5
    /// tick labels.
    pub const fn slide() -> Look {
        const E: f64 = PLOTTERS_EM;
        Look {
            style: Style::Slide,
            title_px: 38.0 * E,
            label_px: 32.0 * E,
            tick_px: 30.0 * E,
            legend_px: 30.0 * E,
            note_px: 30.0 * E,
            caption_px: 30.0 * E,
            detail_px: 30.0 * E,
            line_px: 5.0,
            mark_px: 2.5,
            axis_px: 2.0,
            dash_px: (18.0, 10.0),
            x_area_px: (30.0 + 32.0) * E + 24.0,
            y_area_px: (3.4 * 30.0 + 32.0) * E,
            x_ticks: 6,
            y_ticks: 5,
            detail_lines: 1,
        }
    }

    /// The look of `style`.
    pub const fn of(style: Style) -> Look {
        match style {
            Style::Paper => Look::paper(),
            Style::Slide => Look::slide(),
        }
    }

    /// Every text (and the strips that hold it) `factor` times larger.
    pub fn font_scaled(self, factor: f64) -> Look {
        if factor == 1.0 {
            return self;
        }
        Look {
            title_px: self.title_px * factor,
            label_px: self.label_px * factor,
            tick_px: self.tick_px * factor,
            legend_px: self.legend_px * factor,
            note_px: self.note_px * factor,
            caption_px: self.caption_px * factor,
            detail_px: self.detail_px * factor,
            x_area_px: self.x_area_px * factor,
            y_area_px: self.y_area_px * factor,
            ..self
        }
    }

    /// A text height in picture px at picture scale `scale`: rounded
    /// (paper, as always), rounded up on slides so no text falls under its
    /// nominal size.
    pub fn text(&self, v: f64, scale: f64) -> i32 {
        match self.style {
            Style::Paper => (v * scale).round() as i32,
            Style::Slide => (v * scale - 1e-9).ceil() as i32,
        }
    }
}

impl Default for Look {
    fn default() -> Look {
        Look::paper()
    }
}
