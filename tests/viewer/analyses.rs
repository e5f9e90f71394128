//! The analyses in the viewer: logged into memory from the thesis
//! scene's results, and a recording of the Analyses tab alone, opened in the
//! real viewer for a screenshot.

use wishbone::analysis::suite::{SceneAnalyses, scene_analyses};
use wishbone::scene::build::{SolvedModel, solve_scene};
use wishbone::scene::{SceneKind, WishboneScene, load_embedded_thesis};
use wishbone::viz::log_analyses;

pub fn thesis() -> (WishboneScene, Vec<SolvedModel>, SceneAnalyses) {
    let scene = load_embedded_thesis(&[]).unwrap();
    let SceneKind::DoubleWishbone(s) = scene.kind.clone() else {
        panic!("wishbone scene")
    };
    let models = solve_scene(&scene).unwrap();
    let analyses = scene_analyses(&s, &models).unwrap();
    (*s, models, analyses)
}

#[test]
fn the_thesis_analyses_log_into_memory() {
    let (s, models, a) = thesis();
    let (rec, storage) = rerun::RecordingStreamBuilder::new("wishbone_test")
        .memory()
        .unwrap();
    log_analyses(&rec, &s, &models, &a).unwrap();
    rec.flush_blocking().unwrap();
    // FRF: 3 models × 5 channels × (magnitude, phase, marks) × (style, data);
    // plus damping, comfort, speed map, load sweep and the buckling frames.
    let messages = storage.take().len();
    assert!(
        messages > 3 * 5 * 3 * 2,
        "the analyses logged only {messages} messages"
    );
}

#[test]
fn a_screenshot_of_the_analyses_tab_shows_the_curves() {
    let dir = tempfile::tempdir().unwrap();
    let rrd = super::presentation::save_tab(
        dir.path(),
        wishbone::viz::blueprint::Opening {
            tab: 2,
            analyses_tab: 1,
        },
        wishbone::viz::paths::analysis::FREQUENCY_MHZ,
    );
    let png = super::presentation::screenshot(dir.path(), &rrd, "analyses.png");
    // The plots (right of the tab bar, the whole window) carry curves: many
    // colours, the dark background not nearly everything.
    let (colours, commonest) = super::colour_stats(&png, 0.0..1.0, 0.05..0.95);
    assert!(colours > 100, "the analyses tab has only {colours} colours");
    assert!(
        commonest < 0.95,
        "one colour covers {:.0} % of the analyses tab",
        commonest * 100.0
    );
    // Every plot of the frequency response sub-tab (5 rows × magnitude, phase) has a curve.
    for row in 0..5 {
        for col in 0..2 {
            let (x0, y0) = (col as f64 * 0.5, 0.12 + row as f64 * 0.165);
            let (n, _) = super::colour_stats(&png, x0 + 0.05..x0 + 0.45, y0 + 0.04..y0 + 0.13);
            assert!(
                n > 12,
                "frequency response plot row {row} column {col} looks empty ({n} colours)"
            );
        }
    }
}

/// A scene damped by its damper alone (the starter car, a₁ = a₂ = 0) logs
/// no Rayleigh ξ(ω) curve and no Rayleigh figure (a curve of zeros says
/// nothing); the thesis scene logs both.
#[test]
fn the_rayleigh_curve_is_logged_only_where_a_model_has_rayleigh_damping() {
    let rerun = super::rerun_cli();
    let dir = tempfile::tempdir().unwrap();
    let rayleigh_rows = |scene: &str| {
        let scene = if scene == "thesis" {
            load_embedded_thesis(&[]).unwrap()
        } else {
            wishbone::scene::load(&crate::util::scene_path(scene), &[]).unwrap()
        };
        let SceneKind::DoubleWishbone(s) = scene.kind.clone() else {
            panic!("wishbone scene")
        };
        let models = solve_scene(&scene).unwrap();
        let a = scene_analyses(&s, &models).unwrap();
        let rrd = dir.path().join("analyses.rrd");
        let rec = rerun::RecordingStreamBuilder::new("wishbone_test")
            .save(&rrd)
            .unwrap();
        log_analyses(&rec, &s, &models, &a).unwrap();
        rec.flush_blocking().unwrap();
        drop(rec);
        let (ok, print) = super::rerun_out(&rerun, &["rrd", "print", "analyses.rrd"], dir.path());
        assert!(ok, "rrd print failed: {print}");
        let curve = super::rows_of(&print, "/analyses/rayleigh/rigid");
        let figure = super::rows_of(&print, "/analyses/figures/rayleigh");
        let bode = super::rows_of(&print, "/analyses/figures/bode");
        (curve, figure, bode)
    };
    let (curve, figure, bode) = rayleigh_rows("thesis");
    assert!(
        curve > 0 && figure > 0 && bode > 0,
        "thesis: {curve} {figure} {bode}"
    );
    let (curve, figure, bode) = rayleigh_rows("starter/passenger_car.toml");
    assert_eq!((curve, figure), (0, 0), "starter");
    assert!(bode > 0);
}
