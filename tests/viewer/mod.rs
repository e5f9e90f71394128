//! The 3-D simulator against the real Rerun viewer CLI (issue 4): a saved
//! recording verifies and holds the expected entities, timelines and frame
//! counts; a live stream to a gRPC server holds the same; a screenshot of
//! the default layout shows geometry; the logging layer alone, into
//! memory; and the sinks under faults and interruptions (issue 5). The viewer is found through `WISHBONE_RERUN` or `PATH`; without
//! it the viewer tests fail and say how to provision it (`bash .ci/run`).

mod analyses;
mod cli;
mod interruptions;
mod memory;

use std::path::{Path, PathBuf};
use std::process::Command;

/// The pinned viewer CLI; panics with how to install it when it is missing.
pub fn rerun_cli() -> PathBuf {
    let found = std::env::var_os("WISHBONE_RERUN").map(PathBuf::from).or_else(|| {
        let path = std::env::var_os("PATH")?;
        std::env::split_paths(&path).map(|d| d.join("rerun")).find(|p| p.is_file())
    });
    found.expect("the viewer tests need the Rerun CLI 0.36.3: run `bash .ci/run`, or `pip install rerun-sdk==0.36.3` and put `rerun` on PATH (or set WISHBONE_RERUN)")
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
