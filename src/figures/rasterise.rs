//! PNG figures rasterised from their SVG with resvg: anti-aliased lines and
//! text, the same picture as the SVG (one drawing, two encodings). The text
//! is set in the embedded DejaVu Sans ([`super::style::FONT_TTF`]) loaded
//! into resvg's own font database, which holds no other font, so a PNG
//! looks the same on every machine and needs no system font.

use super::style::FONT_TTF;
use resvg::{tiny_skia, usvg};
use std::sync::{Arc, OnceLock};

/// The family name of the embedded font.
pub const FAMILY: &str = "DejaVu Sans";

/// A font database holding the embedded font alone, as every generic family.
fn fonts() -> Arc<usvg::fontdb::Database> {
    static DB: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = usvg::fontdb::Database::new();
        db.load_font_data(FONT_TTF.to_vec());
        db.set_sans_serif_family(FAMILY);
        db.set_serif_family(FAMILY);
        db.set_monospace_family(FAMILY);
        Arc::new(db)
    })
    .clone()
}

/// The family names of every face in the database.
pub fn font_families() -> Vec<String> {
    fonts()
        .faces()
        .flat_map(|f| f.families.iter().map(|(n, _)| n.clone()))
        .collect()
}

fn tree(svg: &str) -> anyhow::Result<usvg::Tree> {
    let opt = usvg::Options {
        font_family: FAMILY.into(),
        fontdb: fonts(),
        ..usvg::Options::default()
    };
    usvg::Tree::from_str(svg, &opt)
        .map_err(|e| anyhow::anyhow!("the figure's SVG does not parse: {e}"))
}

/// Renders `svg` over what `pix` holds, its top left at the pixmap's.
pub fn render_over(svg: &str, pix: &mut tiny_skia::Pixmap) -> anyhow::Result<()> {
    resvg::render(
        &tree(svg)?,
        tiny_skia::Transform::identity(),
        &mut pix.as_mut(),
    );
    Ok(())
}

/// `svg` rendered at its own size over white, as RGB bytes, row-major.
pub fn rgb(svg: &str) -> anyhow::Result<((u32, u32), Vec<u8>)> {
    let tree = tree(svg)?;
    let size = tree.size().to_int_size();
    let (w, h) = (size.width(), size.height());
    let mut pix = tiny_skia::Pixmap::new(w, h)
        .ok_or_else(|| anyhow::anyhow!("a {w}x{h} picture is too large"))?;
    pix.fill(tiny_skia::Color::WHITE);
    resvg::render(&tree, tiny_skia::Transform::identity(), &mut pix.as_mut());
    let out = pix
        .pixels()
        .iter()
        .flat_map(|p| {
            // Opaque over the white fill: premultiplied = straight.
            [p.red(), p.green(), p.blue()]
        })
        .collect();
    Ok(((w, h), out))
}

/// `svg` as PNG bytes.
pub fn png(svg: &str) -> anyhow::Result<Vec<u8>> {
    let (size, rgb) = rgb(svg)?;
    super::output::encode_png(&rgb, size)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The database holds the embedded font and nothing from the system.
    #[test]
    fn only_the_embedded_font_is_known() {
        let families = font_families();
        assert!(!families.is_empty());
        assert!(families.iter().all(|f| f == FAMILY), "{families:?}");
    }

    /// Text is drawn (in the embedded font) and lines are anti-aliased:
    /// a black line drawn at a half-pixel offset leaves grey pixels.
    #[test]
    fn text_is_drawn_and_edges_are_smoothed() {
        let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="200" height="80" viewBox="0 0 200 80">
<text x="10" y="40" font-family="sans-serif" font-size="30">Hz</text>
<line x1="0" y1="70.5" x2="200" y2="75" stroke="black" stroke-width="2"/>
</svg>"#;
        let ((w, h), px) = rgb(svg).unwrap();
        assert_eq!((w, h), (200, 80));
        let at = |x: usize, y: usize| px[3 * (y * w as usize + x)];
        let text_dark = (15..40)
            .flat_map(|y| (10..60).map(move |x| (x, y)))
            .filter(|&(x, y)| at(x, y) < 100)
            .count();
        assert!(text_dark > 30, "no text drawn: {text_dark} dark pixels");
        let grey = (60..80)
            .flat_map(|y| (0..200).map(move |x| (x, y)))
            .filter(|&(x, y)| (30..225).contains(&at(x, y)))
            .count();
        assert!(grey > 50, "aliased: {grey} grey pixels on the slanted line");
    }
}
