//! Isolation of failing models: a model that cannot be solved
//! (a buckled `fe_loaded`, a singular matrix) is reported with its reason
//! while the others run and print. When some but not all models failed the
//! command exits with [`EXIT_SOME_MODELS_FAILED`]; when all failed, with the
//! first one's error (exit 2) as before.

use crate::scene::Scene;
use crate::scene::build::{ModelFailure, SolvedModel, solve_each};
use std::process::ExitCode;

/// Exit status when some models failed and the others were printed.
pub const EXIT_SOME_MODELS_FAILED: u8 = 4;

/// The solved models named by `wanted` (all when empty) and the failures
/// among them; an error when every one of them failed.
pub fn solve(
    scene: &Scene,
    wanted: &[String],
) -> anyhow::Result<(Vec<SolvedModel>, Vec<ModelFailure>)> {
    let mut ok = Vec::new();
    let mut failed = Vec::new();
    for m in solve_each(scene)? {
        let name = match &m {
            Ok(s) => s.model.name.clone(),
            Err(f) => f.model.name().to_string(),
        };
        if !wanted.is_empty() && !wanted.contains(&name) {
            continue;
        }
        match m {
            Ok(s) => ok.push(s),
            Err(f) => failed.push(f),
        }
    }
    if ok.is_empty() && !failed.is_empty() {
        return Err(failed.swap_remove(0).error.into());
    }
    Ok((ok, failed))
}

/// Reports the failures on stderr (one `error:` line each) and gives the
/// exit code: success when there were none.
pub fn finish(failed: &[ModelFailure]) -> ExitCode {
    for f in failed {
        eprintln!("error: {} (the other models ran)", f.error);
    }
    if failed.is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(EXIT_SOME_MODELS_FAILED)
    }
}
