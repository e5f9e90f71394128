//! Figures for a lecture hall (`figures --style slide`), read back from the
//! SVG: every text's size in points, on a 13.33 × 7.5 in slide the picture
//! fills (1600 px wide: 120 px per inch, 18 pt = 30 px), is at least 18 pt;
//! the paper style is the default's output, byte for byte; `--font-scale`
//! scales the text.

use crate::util::run_in;
use std::path::Path;

fn ok(dir: &Path, args: &[&str]) {
    let out = run_in(dir, args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// (font size in pt on the slide, the text) of every `<text>` of `svg`.
pub fn text_points(svg: &str) -> Vec<(f64, String)> {
    let doc = roxmltree::Document::parse(svg).expect("the SVG parses");
    let root = doc.root_element();
    let dim = |k: &str| -> f64 { root.attribute(k).unwrap().parse().unwrap() };
    let (w, h) = (dim("width"), dim("height"));
    // The picture as large as fits on the slide: inches per pixel.
    let in_per_px = (13.333 / w).min(7.5 / h);
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| {
            let px: f64 = n
                .attribute("font-size")
                .unwrap_or_else(|| panic!("a text without font-size: {n:?}"))
                .trim_end_matches("px")
                .parse()
                .unwrap();
            let text: String = n.descendants().filter_map(|t| t.text()).collect();
            (px * in_per_px * 72.0, text)
        })
        .collect()
}

fn smallest(svg: &str) -> (f64, String) {
    text_points(svg)
        .into_iter()
        .filter(|(_, t)| !t.trim().is_empty())
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .expect("the figure has text")
}

#[test]
fn every_slide_text_is_at_least_18_pt() {
    let dir = tempfile::tempdir().unwrap();
    ok(dir.path(), &["figures", "--style", "slide", "--out", "s"]);
    let mut count = 0;
    for e in std::fs::read_dir(dir.path().join("s")).unwrap() {
        let path = e.unwrap().path();
        let svg = std::fs::read_to_string(&path).unwrap();
        let texts = text_points(&svg);
        assert!(
            texts.len() >= 3,
            "{}: {} texts",
            path.display(),
            texts.len()
        );
        for (pt, text) in texts {
            assert!(
                pt >= 18.0 - 1e-9,
                "{}: `{text}` is {pt:.1} pt",
                path.display()
            );
        }
        count += 1;
    }
    assert!(count >= 20, "only {count} figures");
    // At another picture size the floor holds too (text rounded up, not down).
    ok(
        dir.path(),
        &[
            "figures",
            "--style",
            "slide",
            "--size",
            "1000x700",
            "--only",
            "bode",
            "--only",
            "mode_sheet",
            "--out",
            "t",
        ],
    );
    for name in ["bode", "mode_sheet"] {
        let svg = std::fs::read_to_string(dir.path().join(format!("t/{name}.svg"))).unwrap();
        let (pt, text) = smallest(&svg);
        assert!(
            pt >= 18.0 - 1e-9,
            "{name} at 1000x700: `{text}` is {pt:.2} pt"
        );
    }
}

/// Paper is the default, byte for byte, and has text a slide cannot use
/// (so the slide test above measures a difference); `--font-scale 1.5`
/// makes the smallest text 1.5 times larger.
#[test]
fn paper_is_the_default_and_font_scale_scales_the_text() {
    let dir = tempfile::tempdir().unwrap();
    ok(dir.path(), &["figures", "--only", "bode", "--out", "d"]);
    ok(
        dir.path(),
        &[
            "figures", "--only", "bode", "--style", "paper", "--out", "p",
        ],
    );
    ok(
        dir.path(),
        &[
            "figures",
            "--only",
            "bode",
            "--font-scale",
            "1.5",
            "--out",
            "f",
        ],
    );
    let read = |d: &str| std::fs::read_to_string(dir.path().join(d).join("bode.svg")).unwrap();
    assert_eq!(read("d"), read("p"), "--style paper is not the default");
    let (paper_pt, _) = smallest(&read("p"));
    assert!(paper_pt < 18.0, "paper's smallest text is {paper_pt} pt");
    let (big_pt, _) = smallest(&read("f"));
    // Sizes are whole pixels: 1.5 × 16 px = 24 px exactly.
    assert!(
        (big_pt / paper_pt - 1.5).abs() < 1e-9,
        "{big_pt} / {paper_pt}"
    );
}
