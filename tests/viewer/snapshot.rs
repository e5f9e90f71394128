//! `wishbone snapshot`: the real viewer's pictures of the tabs asked for,
//! each at the size asked for and showing its tab's content (judged region
//! by region as the screenshot tests do), and bad arguments refused.

use super::{arm_orange, colour_stats, count_pixels, rerun_cli, spring_green};
use crate::util::run_in;

fn png_size(png: &[u8]) -> (u32, u32) {
    let reader = png::Decoder::new(std::io::Cursor::new(png))
        .read_info()
        .unwrap();
    let info = reader.info();
    (info.width, info.height)
}

#[test]
fn snapshot_takes_each_tab_asked_for_with_its_content() {
    let dir = tempfile::tempdir().unwrap();
    let rerun = rerun_cli();
    let _display = super::XVFB.lock().unwrap_or_else(|e| e.into_inner());
    let out = std::process::Command::new(crate::util::wishbone_bin())
        .args([
            "snapshot",
            "--tab",
            "modes",
            "--tab",
            "frf",
            "--out",
            "shots/new",
            "--size",
            "1280x720",
        ])
        .env("WISHBONE_RERUN", &rerun)
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        printed.lines().collect::<Vec<_>>(),
        ["shots/new/modes.png", "shots/new/frf.png"]
    );
    // nothing but the pictures is left in the folder
    let mut names: Vec<String> = std::fs::read_dir(dir.path().join("shots/new"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["frf.png", "modes.png"]);

    let modes = std::fs::read(dir.path().join("shots/new/modes.png")).unwrap();
    assert_eq!(png_size(&modes), (1280, 720), "the size asked for");
    // the Mode shapes tab: a row per model, each with arms and a spring
    let (top, bottom) = (0.07, 0.97);
    let row_h = (bottom - top) / 3.0;
    for row in 0..3 {
        let ys = top + row as f64 * row_h..top + (row + 1) as f64 * row_h;
        let arms = count_pixels(&modes, 0.0..1.0, ys.clone(), arm_orange);
        let spring = count_pixels(&modes, 0.0..1.0, ys, spring_green);
        assert!(
            arms > 200 && spring > 100,
            "modes row {row}: no suspension ({arms} arm, {spring} spring pixels)"
        );
    }
    // the frequency response sub-tab on its own timeline: curves, not empty plots
    let frf = std::fs::read(dir.path().join("shots/new/frf.png")).unwrap();
    assert_eq!(png_size(&frf), (1280, 720));
    let (colours, commonest) = colour_stats(&frf, 0.0..1.0, 0.05..0.95);
    assert!(
        colours > 100 && commonest < 0.95,
        "the frf tab looks empty ({colours} colours, {:.0} % one colour)",
        commonest * 100.0
    );
}

#[test]
fn snapshot_refuses_an_unknown_tab_or_size_before_writing_anything() {
    let dir = tempfile::tempdir().unwrap();
    for (args, needle) in [
        (
            vec!["snapshot", "--tab", "mode", "--out", "shots"],
            "no tab `mode`; one of time, modes,",
        ),
        (
            vec!["snapshot", "--size", "10x10", "--out", "shots"],
            "each side a whole number of pixels in 200–4096",
        ),
        (
            vec!["snapshot", "no_such.toml", "--out", "shots"],
            "no_such.toml",
        ),
    ] {
        let out = run_in(dir.path(), &args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!dir.path().join("shots").exists(), "{args:?}");
    }
}
