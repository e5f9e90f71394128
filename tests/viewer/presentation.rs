//! The recording opens ready for a slide, judged in screenshots of
//! the real viewer region by region: the front view shows every model, the
//! Mode shapes tab has every displayed mode's view non-empty, and the
//! layout carries its cameras and legend settings in the blueprint.

use super::analyses::thesis;
use super::{arm_orange, colour_stats, count_pixels, rerun_cli, spring_green};
use std::path::{Path, PathBuf};
use std::process::Command;
use wishbone::viz::blueprint::{Opening, layout_for};
use wishbone::viz::blueprint_tree::send_layout;
use wishbone::viz::{log_analyses, log_setup};

/// Saves the thesis scene's setup and analyses (no simulation) under the
/// default layout opened on tab `open`, on `timeline` (paused unless `sim_time`).
pub fn save_tab(dir: &Path, open: Opening, timeline: &str) -> PathBuf {
    let (s, models, a) = thesis();
    let path = dir.join(format!("tab{}_{}.rrd", open.tab, open.analyses_tab));
    let rec = rerun::RecordingStreamBuilder::new("wishbone")
        .save(&path)
        .unwrap();
    let mut layout = layout_for(&s, &models, open);
    layout.play = timeline == wishbone::viz::paths::SIM_TIME;
    layout.timeline = timeline.into();
    send_layout(&rec, "wishbone", &layout).unwrap();
    let loads = wishbone::vehicle::report::load_report(&s.vehicle, &s.joints, &s.speeds_kmh);
    log_setup(&rec, "thesis", &s, &models, &loads).unwrap();
    log_analyses(&rec, &s, &models, &a).unwrap();
    rec.flush_blocking().unwrap();
    drop(rec);
    path
}

/// A 1600×900 screenshot of `rrd` (kept in `WISHBONE_SHOT_DIR` as `keep_as`).
pub fn screenshot(dir: &Path, rrd: &Path, keep_as: &str) -> Vec<u8> {
    let rerun = rerun_cli();
    assert!(
        Command::new("xvfb-run").arg("--help").output().is_ok(),
        "the screenshot tests need xvfb-run: run `bash .ci/run`"
    );
    let shot = dir.join(keep_as);
    let _display = super::XVFB.lock().unwrap_or_else(|e| e.into_inner());
    let _ = Command::new("xvfb-run")
        .args([
            "-a",
            rerun.to_str().unwrap(),
            rrd.to_str().unwrap(),
            // its own port: a viewer or server another test left on 9876 would take the data
            "--port",
            "auto",
            "--screenshot-to",
        ])
        .arg(&shot)
        .args(["--window-size", "1600x900"])
        .current_dir(dir)
        .output()
        .unwrap();
    let png = std::fs::read(&shot).expect("a screenshot was written");
    assert_eq!(&png[1..4], b"PNG");
    if let Some(keep) = std::env::var_os("WISHBONE_SHOT_DIR") {
        std::fs::copy(&shot, Path::new(&keep).join(keep_as)).unwrap();
    }
    png
}

#[test]
fn the_time_response_opens_on_a_front_view_showing_every_model() {
    let dir = tempfile::tempdir().unwrap();
    let out = crate::util::run_in(dir.path(), &["run", "--save", "run.rrd"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let png = screenshot(dir.path(), &dir.path().join("run.rrd"), "front_view.png");
    // The front view (top left) in three lateral thirds, one per model: each
    // holds drawn parts (many colours, not all background).
    for third in 0..3 {
        let x0 = 0.02 + third as f64 * 0.19;
        let (arms, spring) = (
            count_pixels(&png, x0..x0 + 0.19, 0.15..0.55, arm_orange),
            count_pixels(&png, x0..x0 + 0.19, 0.15..0.55, spring_green),
        );
        assert!(
            arms > 200 && spring > 100,
            "front view third {third} shows no suspension ({arms} arm, {spring} spring pixels)"
        );
    }
    // The iso view below it and the plots beside are drawn too.
    let arms = count_pixels(&png, 0.02..0.58, 0.65..0.95, arm_orange);
    assert!(arms > 200, "the iso view shows no arms ({arms} pixels)");
    let (n, _) = colour_stats(&png, 0.62..0.98, 0.1..0.95);
    assert!(n > 40, "the plots look empty ({n} colours)");
}

#[test]
fn the_mode_shapes_tab_shows_every_displayed_mode_of_every_model() {
    let dir = tempfile::tempdir().unwrap();
    let rrd = save_tab(
        dir.path(),
        Opening {
            tab: 1,
            analyses_tab: 0,
        },
        wishbone::viz::paths::SIM_TIME,
    );
    let png = screenshot(dir.path(), &rrd, "mode_shapes.png");
    // One row per model (rigid 2 modes, fe and fe_loaded 4), below the tab bar.
    let (top, bottom) = (0.07, 0.97);
    let row_h = (bottom - top) / 3.0;
    for (row, modes) in [2usize, 4, 4].into_iter().enumerate() {
        for col in 0..modes {
            let w = 1.0 / modes as f64;
            let (x0, y0) = (col as f64 * w, top + row as f64 * row_h);
            let (xs, ys) = (x0..x0 + w, y0 + 0.1 * row_h..y0 + row_h);
            let arms = count_pixels(&png, xs.clone(), ys.clone(), arm_orange);
            let spring = count_pixels(&png, xs, ys, spring_green);
            assert!(
                arms > 200 && spring > 100,
                "mode view row {row} column {col} shows no suspension ({arms} arm, {spring} spring pixels)"
            );
        }
    }
}

#[test]
fn the_analyses_tab_opens_on_the_static_figures() {
    let dir = tempfile::tempdir().unwrap();
    let rrd = save_tab(
        dir.path(),
        Opening {
            tab: 2,
            analyses_tab: 0,
        },
        wishbone::viz::paths::SIM_TIME,
    );
    let png = screenshot(dir.path(), &rrd, "analyses_figures.png");
    // A grid of five images (3 + 2): each cell drawn, light figure background and curves.
    for (x, y) in [
        (0.0, 0.1),
        (0.34, 0.1),
        (0.67, 0.1),
        (0.0, 0.55),
        (0.5, 0.55),
    ] {
        let (n, _) = colour_stats(&png, x + 0.05..x + 0.28, y + 0.08..y + 0.35);
        assert!(n > 20, "the figure at ({x}, {y}) looks empty ({n} colours)");
    }
}
