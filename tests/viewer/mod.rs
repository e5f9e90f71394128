//! The 3-D simulator against the real Rerun viewer CLI (issue 4): a saved
//! recording verifies and holds the expected entities, timelines and frame
//! counts; a live stream to a gRPC server holds the same; a screenshot of
//! the default layout shows geometry; and the logging layer alone, into
//! memory. The viewer is found through `WISHBONE_RERUN` or `PATH`; the
//! viewer tests are skipped (with a message) when it is missing.

mod cli;
mod memory;

use std::path::{Path, PathBuf};
use std::process::Command;

/// The pinned viewer CLI, if installed.
pub fn rerun_cli() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("WISHBONE_RERUN") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path).map(|d| d.join("rerun")).find(|p| p.is_file())
}

/// Runs `rerun args…` and returns stdout (stderr appended on failure).
pub fn rerun_out(rerun: &Path, args: &[&str], dir: &Path) -> (bool, String) {
    let out = Command::new(rerun).args(args).current_dir(dir).output().expect("rerun runs");
    let mut text = String::from_utf8_lossy(&out.stdout).into_owned();
    if !out.status.success() {
        text.push_str(&String::from_utf8_lossy(&out.stderr));
    }
    (out.status.success(), text)
}

/// Rows logged to `entity` according to `rerun rrd print` of `rrd`.
pub fn rows_of(print: &str, entity: &str) -> usize {
    print
        .lines()
        .filter(|l| l.contains(&format!(" - {entity} - ")))
        .filter_map(|l| l.split(" with ").nth(1)?.split(' ').next()?.parse::<usize>().ok())
        .sum()
}
