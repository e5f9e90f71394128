//! No display: with `rerun` on PATH but no display, a plain
//! `wishbone run` saves `wishbone.rrd` and says so on one line; an explicit
//! `--spawn` fails at once with a clear error and leaves nothing.

use super::rerun_cli;
use crate::util::wishbone_bin;
use std::process::Command;

fn headless(dir: &std::path::Path, args: &[&str]) -> std::process::Output {
    let bin_dir = rerun_cli().parent().unwrap().to_path_buf();
    Command::new(wishbone_bin())
        .args(args)
        .current_dir(dir)
        .env("PATH", bin_dir)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("wishbone runs")
}

#[test]
fn without_a_display_run_saves_wishbone_rrd_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let out = headless(
        dir.path(),
        &["run", "--set", "simulation.duration_s=0.2", "--quiet"],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let notes: Vec<&str> = stderr
        .lines()
        .filter(|l| l.contains("no display"))
        .collect();
    assert_eq!(notes.len(), 1, "{stderr}");
    assert!(notes[0].contains("saving wishbone.rrd"), "{stderr}");
    let rrd = dir.path().join("wishbone.rrd");
    assert!(rrd.metadata().unwrap().len() > 1000, "{stderr}");
}

#[test]
fn an_explicit_spawn_without_a_display_fails_clearly() {
    let dir = tempfile::tempdir().unwrap();
    let out = headless(dir.path(), &["run", "--spawn", "--quiet"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("--spawn: there is no display"), "{stderr}");
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}
