//! What the analysis commands (`frf`, `speed-map`, `load-sweep`, `comfort`)
//! share: output flags, model selection, flag checks and CSV writing.

use super::output::{AtomicFile, print_json};
use crate::provenance::Provenance;
use anyhow::Context;
use clap::Args;
use std::io::Write;
use std::path::PathBuf;

/// `--json` and `--csv FILE`.
#[derive(Debug, Clone, Args)]
pub struct OutputArgs {
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Write the curves to this CSV file (it appears whole or not at all).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
}

impl OutputArgs {
    /// Writes the CSV (the `#` provenance lines, header and rows) if asked,
    /// then prints JSON (with its `provenance`) or runs `table`.
    pub fn emit(
        &self,
        provenance: &Provenance,
        csv: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
        json: impl FnOnce() -> serde_json::Value,
        table: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    ) -> anyhow::Result<()> {
        if let Some(path) = &self.csv {
            let mut file = AtomicFile::create(path)?;
            provenance
                .write_csv_lines(file.writer())
                .and_then(|()| csv(file.writer()))
                .with_context(|| format!("cannot write {}", path.display()))?;
            file.commit()?;
        }
        if self.json {
            print_json(&provenance.stamp(json()))
        } else {
            table(&mut std::io::stdout().lock())?;
            Ok(())
        }
    }
}

/// `value` of `flag` must be finite and > 0.
pub fn positive(flag: &str, value: f64) -> anyhow::Result<f64> {
    anyhow::ensure!(
        value.is_finite() && value > 0.0,
        "{flag}: must be > 0, got {value}"
    );
    Ok(value)
}

/// `value` of `flag` must be a speed in (0, 400] km/h, the range of the
/// scene's `vehicle.speeds_kmh`.
pub fn speed_in_range(flag: &str, value: f64) -> anyhow::Result<f64> {
    let max = crate::scene::validate::MAX_SPEED_KMH;
    anyhow::ensure!(
        value.is_finite() && value > 0.0 && value <= max,
        "{flag}: must lie in (0, {max}], got {value}"
    );
    Ok(value)
}

/// `value` of `flag` must be a count in `[lo, hi]`.
pub fn count(flag: &str, value: usize, lo: usize, hi: usize) -> anyhow::Result<usize> {
    anyhow::ensure!(
        (lo..=hi).contains(&value),
        "{flag}: must be a whole number in [{lo}, {hi}], got {value}"
    );
    Ok(value)
}

/// A frequency band `--f-min-hz` < `--f-max-hz`, both > 0.
pub fn band(f_min_hz: f64, f_max_hz: f64) -> anyhow::Result<(f64, f64)> {
    positive("--f-min-hz", f_min_hz)?;
    positive("--f-max-hz", f_max_hz)?;
    anyhow::ensure!(
        f_max_hz > f_min_hz,
        "--f-max-hz: must be greater than --f-min-hz = {f_min_hz}, got {f_max_hz}"
    );
    Ok((f_min_hz, f_max_hz))
}

/// The largest grid any analysis command accepts.
pub const MAX_POINTS: usize = 100_000;

/// Formats a number for CSV: plain decimal notation (`2.0756`, not
/// `2.0756e0`), the shortest form that reads back as the same f64.
pub fn num(v: f64) -> String {
    format!("{v}")
}
