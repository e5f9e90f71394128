//! The analyses in the viewer: logged into memory from the thesis
//! scene's results, and a recording of the Analyses tab alone, opened in the
//! real viewer for a screenshot.

use super::rerun_cli;
use rerun::blueprint::components::{PanelState, PlayState};
use rerun::blueprint::{Blueprint, BlueprintPanel, ContainerLike, SelectionPanel, TimePanel};
use std::path::Path;
use std::process::Command;
use wishbone::analysis::suite::{SceneAnalyses, scene_analyses};
use wishbone::scene::build::{SolvedModel, solve_scene};
use wishbone::scene::{SceneKind, WishboneScene, load_embedded_thesis};
use wishbone::viz::paths::analysis::FREQUENCY_HZ;
use wishbone::viz::{blueprint, log_analyses};

fn thesis() -> (WishboneScene, Vec<SolvedModel>, SceneAnalyses) {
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

/// Saves a recording of the analyses alone under a layout of `tab` alone,
/// paused on `timeline`, the side panels collapsed.
pub fn save_analyses(
    dir: &Path,
    tab: impl FnOnce(&[&str]) -> ContainerLike,
    timeline: &str,
) -> std::path::PathBuf {
    let (s, models, a) = thesis();
    let names: Vec<&str> = models.iter().map(|m| m.model.name.as_str()).collect();
    let time = TimePanel::new()
        .with_timeline(timeline)
        .with_state(PanelState::Collapsed)
        .with_play_state(PlayState::Paused);
    let layout = Blueprint::new(tab(&names))
        .with_auto_views(false)
        .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
        .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
        .with_time_panel(time);
    let path = dir.join("analyses.rrd");
    let rec = rerun::RecordingStreamBuilder::new("wishbone")
        .with_blueprint(layout)
        .save(&path)
        .unwrap();
    log_analyses(&rec, &s, &models, &a).unwrap();
    rec.flush_blocking().unwrap();
    path
}

#[test]
fn a_screenshot_of_the_analyses_tab_shows_the_curves() {
    let rerun = rerun_cli();
    assert!(
        Command::new("xvfb-run").arg("--help").output().is_ok(),
        "the screenshot test needs xvfb-run: run `bash .ci/run`"
    );
    let dir = tempfile::tempdir().unwrap();
    let rrd = save_analyses(dir.path(), blueprint::analyses, FREQUENCY_HZ);
    let _display = super::XVFB.lock().unwrap_or_else(|e| e.into_inner());
    let _ = Command::new("xvfb-run")
        .args([
            "-a",
            rerun.to_str().unwrap(),
            rrd.to_str().unwrap(),
            "--screenshot-to",
            "shot.png",
            "--window-size",
            "1600x900",
        ])
        .current_dir(dir.path())
        .output()
        .unwrap();
    let png = std::fs::read(dir.path().join("shot.png")).expect("a screenshot was written");
    assert_eq!(&png[1..4], b"PNG");
    // The plots (right of the tab bar, the whole window) carry curves: many
    // colours, the dark background not nearly everything.
    let (colours, commonest) = super::colour_stats(&png, 0.0..1.0, 0.05..0.95);
    assert!(colours > 100, "the analyses tab has only {colours} colours");
    assert!(
        commonest < 0.95,
        "one colour covers {:.0} % of the analyses tab",
        commonest * 100.0
    );
    // WISHBONE_SHOT_DIR keeps the screenshot (e.g. to refresh assets/analyses.png).
    if let Some(keep) = std::env::var_os("WISHBONE_SHOT_DIR") {
        std::fs::copy(
            dir.path().join("shot.png"),
            Path::new(&keep).join("analyses.png"),
        )
        .unwrap();
    }
}
