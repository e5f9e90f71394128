//! Helpers shared by the integration tests: run the real `wishbone` binary
//! in a temporary directory and read what it printed.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The binary cargo built for these tests (`WISHBONE_BIN` overrides it,
/// e.g. a copy taken when several checkouts share one target directory).
pub fn wishbone_bin() -> PathBuf {
    std::env::var_os("WISHBONE_BIN")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_BIN_EXE_wishbone")))
}

/// The repository root (where `scenes/` lives).
pub fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A path under `scenes/`.
pub fn scene_path(rel: &str) -> PathBuf {
    repo_root().join("scenes").join(rel)
}

/// Runs `wishbone` with `args` in `dir`.
pub fn run_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(wishbone_bin())
        .args(args)
        .current_dir(dir)
        .env_remove("RUST_LOG")
        .output()
        .expect("the wishbone binary runs")
}

/// Runs `wishbone` with `args` in a fresh temporary directory; returns the
/// output and the directory (kept alive by the caller).
pub fn run(args: &[&str]) -> (Output, tempfile::TempDir) {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = run_in(dir.path(), args);
    (out, dir)
}

/// Runs `wishbone` expecting success and parses its stdout as JSON.
pub fn run_json(args: &[&str]) -> serde_json::Value {
    let (out, _dir) = run(args);
    assert!(
        out.status.success(),
        "wishbone {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "wishbone {args:?} printed no JSON ({e}): {}",
            String::from_utf8_lossy(&out.stdout)
        )
    })
}

/// Relative difference |a − b| / |b|.
pub fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// The header and rows of a CSV file the program wrote: its leading `#`
/// lines (the provenance) left out.
pub fn csv_table(text: &str) -> Vec<&str> {
    text.lines().skip_while(|l| l.starts_with('#')).collect()
}
