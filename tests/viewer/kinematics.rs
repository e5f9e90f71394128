//! The Kinematics tab: the corner through bump travel logged on
//! the sequence timeline `travel_mm`, and a screenshot of the tab alone in
//! the real viewer.

use super::{rerun_cli, rerun_out, rows_of};
use std::path::Path;
use std::process::Command;
use wishbone::scene::{SceneKind, load};
use wishbone::viz::blueprint_tree::{Layout, send_layout};
use wishbone::viz::kinematics::{CORNER, CURVE_NAMES, CURVES, TRAVEL_MM, TRAVEL_RANGE_MM, tab};
use wishbone::viz::log_kinematics;

/// Saves the kinematics of `scene` under a layout of the Kinematics tab
/// alone, paused on `travel_mm`, the side panels collapsed.
fn save(dir: &Path, scene: &str) -> std::path::PathBuf {
    let scene = load(&crate::util::scene_path(scene), &[]).unwrap();
    let SceneKind::DoubleWishbone(s) = scene.kind else {
        panic!("wishbone scene")
    };
    let layout = Layout {
        root: tab(),
        timeline: TRAVEL_MM.into(),
        play: false,
    };
    let rrd = dir.join("kinematics.rrd");
    let rec = rerun::RecordingStreamBuilder::new("wishbone")
        .save(&rrd)
        .unwrap();
    send_layout(&rec, "wishbone", &layout).unwrap();
    log_kinematics(&rec, &s).unwrap();
    rec.flush_blocking().unwrap();
    rrd
}

#[test]
fn the_corner_and_its_curves_log_one_frame_per_millimetre() {
    let rerun = rerun_cli();
    let dir = tempfile::tempdir().unwrap();
    save(dir.path(), "thesis.toml");
    let (ok, print) = rerun_out(&rerun, &["rrd", "print", "kinematics.rrd"], dir.path());
    assert!(ok, "rrd print failed: {print}");
    let frames = (2 * TRAVEL_RANGE_MM + 1) as usize;
    for part in [
        "arms",
        "upright",
        "tie_rod",
        "spring",
        "tire",
        "construction",
    ] {
        let entity = format!("/{CORNER}/{part}");
        assert_eq!(rows_of(&print, &entity), frames, "{entity}");
    }
    // every curve has its style and a value per frame (the thesis roll centre is always defined)
    for (name, _) in CURVE_NAMES {
        let entity = format!("/{CURVES}/{name}");
        assert_eq!(rows_of(&print, &entity), 1 + frames, "{entity}");
    }
}

#[test]
fn a_screenshot_of_the_kinematics_tab_shows_the_corner_and_the_curves() {
    let rerun = rerun_cli();
    assert!(
        Command::new("xvfb-run").arg("--help").output().is_ok(),
        "the screenshot test needs xvfb-run: run `bash .ci/run`"
    );
    let dir = tempfile::tempdir().unwrap();
    let rrd = save(dir.path(), "passenger_car.toml");
    let _display = super::XVFB.lock().unwrap_or_else(|e| e.into_inner());
    let _ = Command::new("xvfb-run")
        .args([
            "-a",
            rerun.to_str().unwrap(),
            rrd.to_str().unwrap(),
            "--port",
            "auto",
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
    // the 3-D corner (left) and the plots (right) both carry drawing
    for (name, x) in [("corner", 0.0..0.5), ("curves", 0.5..1.0)] {
        let (colours, commonest) = super::colour_stats(&png, x, 0.05..0.95);
        assert!(colours > 30, "the {name} half has only {colours} colours");
        assert!(
            commonest < 0.97,
            "one colour covers {:.0} % of the {name} half",
            commonest * 100.0
        );
    }
    if let Some(keep) = std::env::var_os("WISHBONE_SHOT_DIR") {
        std::fs::copy(
            dir.path().join("shot.png"),
            Path::new(&keep).join("kinematics.png"),
        )
        .unwrap();
    }
}
