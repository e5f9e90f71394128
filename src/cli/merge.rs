//! `wishbone merge OUT FILES...`: joins the shards of one sweep into one file
//! (any of .csv, .jsonl, .parquet, each input by its own extension), checking
//! that every variant id is there exactly once and that all files carry the
//! same sweep hash ([`crate::sweep::merge`]); the Pareto front, if the sweep
//! has one, is marked again over all rows.

use crate::sweep::merge::merge;
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `wishbone merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The merged file (.csv, .jsonl or .parquet); it appears whole or not at all.
    out: PathBuf,
    /// The shard files.
    #[arg(required = true)]
    files: Vec<PathBuf>,
}

/// Runs the command.
pub fn run(args: &MergeArgs) -> anyhow::Result<ExitCode> {
    crate::sweep::output::Format::of(&args.out).map_err(anyhow::Error::msg)?;
    let m = merge(&args.files, Some(&args.out), true, &mut |_| {})?;
    let mut line = format!(
        "merged sweep {}: {} files, {} variants to {}; {} failed",
        m.header.sweep_hash,
        args.files.len(),
        m.rows,
        args.out.display(),
        m.failures
    );
    if !m.header.pareto.is_empty() {
        line.push_str(&format!("; {} on the Pareto front", m.on_front));
    }
    println!("{line}");
    Ok(ExitCode::SUCCESS)
}
