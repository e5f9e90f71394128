//! `wishbone run` against the real viewer CLI.

use super::{colour_stats, rerun_cli, rerun_out, rows_of};
use crate::util::run_in;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Entities every recording of the thesis scene holds.
const ENTITIES: [&str; 14] = [
    "/sim/80_kmh/rigid/body/box",
    "/sim/80_kmh/fe/tie_rod",
    "/sim/120_kmh/fe_loaded/wheel/upright",
    "/sim/80_kmh/fe/upper_arm",
    "/sim/80_kmh/fe_loaded/lower_arm",
    "/sim/120_kmh/fe/spring",
    "/sim/120_kmh/rigid/wheel/tire",
    "/sim/80_kmh/fe/road",
    "/plots/80_kmh/displacement/road",
    "/plots/80_kmh/displacement/fe/body",
    "/plots/120_kmh/tire_force/fe_loaded",
    "/modes/fe/mode_1/upper_arm",
    "/modes/rigid/mode_2/body",
    "/table",
];

/// Entities of the analyses.
const ANALYSIS_ENTITIES: [&str; 12] = [
    "/analyses/frf/body_displacement/magnitude/rigid",
    "/analyses/frf/tire_force/phase/fe_loaded",
    "/analyses/frf/body_acceleration/magnitude/marks",
    "/analyses/rayleigh/fe",
    "/analyses/rayleigh/marks",
    "/analyses/comfort/psd/fe_loaded",
    "/analyses/comfort/table",
    "/analyses/speed_map/tire_force/fe",
    "/analyses/speed_map/body_acceleration/marks",
    "/analyses/load_sweep/mode_1/combined_120_kmh",
    "/analyses/load_sweep/mode_1/buckling",
    "/modes/fe_loaded/buckling/upper_arm",
];

fn check_recording(rerun: &std::path::Path, dir: &std::path::Path, rrd: &str) {
    let (ok, stats) = rerun_out(rerun, &["rrd", "stats", rrd], dir);
    assert!(ok, "rrd stats failed: {stats}");
    for e in ENTITIES.iter().chain(&ANALYSIS_ENTITIES) {
        assert!(stats.contains(&format!("{e}:")), "{rrd} lacks {e}");
    }
    // Only the first view.modes_per_model = 4 modes are drawn, all on sim_time.
    assert!(
        stats.contains("/modes/fe/mode_4/upper_arm:"),
        "{rrd} lacks fe mode 4"
    );
    assert!(
        !stats.contains("/modes/fe/mode_5/"),
        "{rrd} draws more than 4 modes"
    );
    assert!(
        !stats.contains("mode_fe_1:"),
        "{rrd} still has a timeline per mode"
    );
    for t in [
        "sim_time:",
        "frequency_mhz:",
        "speed_kmh:",
        "load_factor_permille:",
        "load_percent:",
        "buckling_fe_loaded:",
    ] {
        assert!(stats.contains(t), "{rrd} lacks timeline {t}");
    }
    let (ok, print) = rerun_out(rerun, &["rrd", "print", rrd], dir);
    assert!(ok, "rrd print failed");
    // 5 s of 3-D frames at view.frame_hz = 50 Hz: 251 per model and speed;
    // A mode on sim_time: 30 frames per view.mode_period_s = 1 s over the
    // 5 s simulated, + 1; an overdamped mode (fe mode 3, ξ ≈ 10) is one still frame.
    assert_eq!(rows_of(&print, "/sim/80_kmh/fe/spring"), 251);
    assert_eq!(rows_of(&print, "/sim/120_kmh/rigid/upper_arm"), 251);
    // The series: its static style row plus one scalar per plotted step (5 s at view.plot_hz = 200 Hz).
    assert_eq!(rows_of(&print, "/plots/80_kmh/tire_force/fe"), 1 + 1001);
    assert_eq!(rows_of(&print, "/modes/fe/mode_1/spring"), 151);
    assert_eq!(rows_of(&print, "/modes/fe/mode_3/spring"), 1);
    assert_eq!(rows_of(&print, "/modes/fe_loaded/buckling/spring"), 91);
    // A whole curve: its static style row plus one scalar per grid point
    // (400 frequencies, 196 speeds, 50 load factors and λ = 1).
    assert_eq!(
        rows_of(&print, "/analyses/frf/tire_force/magnitude/fe"),
        1 + 400
    );
    assert_eq!(
        rows_of(&print, "/analyses/speed_map/tire_force/fe"),
        1 + 196
    );
    assert_eq!(
        rows_of(&print, "/analyses/load_sweep/mode_1/fe_loaded"),
        1 + 51
    );
}

#[test]
fn a_saved_recording_verifies_and_holds_every_entity_timeline_and_frame() {
    let rerun = rerun_cli();
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(dir.path(), &["run", "--save", "out.rrd"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (ok, text) = rerun_out(&rerun, &["rrd", "verify", "out.rrd"], dir.path());
    assert!(ok, "rrd verify: {text}");
    check_recording(&rerun, dir.path(), "out.rrd");
}

#[test]
fn a_live_stream_reaches_a_grpc_server() {
    let rerun = rerun_cli();
    let dir = tempfile::tempdir().unwrap();
    let port = 19000 + (std::process::id() % 1000) as u16;
    let mut server = Command::new(&rerun)
        .args([
            "--serve-grpc",
            "--port",
            &port.to_string(),
            "--save",
            "live.rrd",
        ])
        .current_dir(dir.path())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_secs(2));
    let url = format!("rerun+http://127.0.0.1:{port}/proxy");
    let out = run_in(dir.path(), &["run", "--connect", &url]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::thread::sleep(Duration::from_secs(2));
    // SIGINT lets the server finish writing live.rrd.
    let _ = Command::new("kill")
        .args(["-INT", &server.id().to_string()])
        .status();
    let deadline = Instant::now() + Duration::from_secs(20);
    while server.try_wait().unwrap().is_none() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(100));
    }
    let _ = server.kill();
    check_recording(&rerun, dir.path(), "live.rrd");
}

#[test]
fn a_screenshot_of_the_default_layout_shows_geometry() {
    let rerun = rerun_cli();
    assert!(
        Command::new("xvfb-run").arg("--help").output().is_ok(),
        "the screenshot test needs xvfb-run: run `bash .ci/run`"
    );
    let dir = tempfile::tempdir().unwrap();
    assert!(
        run_in(dir.path(), &["run", "--save", "out.rrd"])
            .status
            .success()
    );
    // The viewer exits non-zero after saving the screenshot; judge the file.
    let _display = super::XVFB.lock().unwrap_or_else(|e| e.into_inner());
    let _ = Command::new("xvfb-run")
        .args([
            "-a",
            rerun.to_str().unwrap(),
            "out.rrd",
            // its own port: a viewer or server another test left on 9876 would take the data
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
    // The 3-D views (front above iso, left ~60 % of the window, below the
    // tab bars) show geometry: many colours, the arms' orange and the
    // springs' green (region by region: tests/viewer/presentation.rs).
    let (colours, _) = colour_stats(&png, 0.02..0.60, 0.12..0.95);
    assert!(colours > 500, "the 3-D view has only {colours} colours");
    let arms = super::count_pixels(&png, 0.02..0.60, 0.12..0.95, super::arm_orange);
    let springs = super::count_pixels(&png, 0.02..0.60, 0.12..0.95, super::spring_green);
    assert!(
        arms > 1000 && springs > 500,
        "the 3-D views show no suspension ({arms} arm, {springs} spring pixels)"
    );
}
