//! The analyses in the viewer: frequency response, Rayleigh damping and ride
//! comfort against frequency, the speed map against speed, the load sweep
//! against load factor — each a whole curve per model or load case on its
//! own abscissa timeline ([`super::paths::analysis`]), with the natural
//! frequencies, mode-exciting speeds, service loads and buckling points
//! marked — two markdown tables (ride comfort, buckling margins), and the
//! `fe_loaded` buckling mode animated like the other modes. Everything is
//! read off [`SceneAnalyses`]; nothing here computes physics.

mod buckling;
mod comfort;
mod curves;
pub mod figures;
mod frf;
mod load_sweep;
mod rayleigh;
mod speed_map;

use crate::analysis::suite::SceneAnalyses;
use crate::scene::WishboneScene;
use crate::scene::build::SolvedModel;
use rerun::{RecordingStream, RecordingStreamResult};

/// Logs every analysis of `a` (computed for scene `s` and its solved `models`).
pub fn log_analyses(
    rec: &RecordingStream,
    s: &WishboneScene,
    models: &[SolvedModel],
    a: &SceneAnalyses,
) -> RecordingStreamResult<()> {
    figures::log_figures(rec, s, models, a)?;
    frf::log_frf(rec, &a.models)?;
    rayleigh::log_rayleigh(rec, &a.models)?;
    comfort::log_psd(rec, &a.models)?;
    comfort::log_table(rec, a)?;
    speed_map::log_speed_map(rec, &a.models)?;
    load_sweep::log_sweeps(rec, &a.sweeps)?;
    load_sweep::log_table(rec, &a.sweeps)?;
    if let Some(b) = &a.buckling {
        buckling::log_buckling(rec, s, models, b)?;
    }
    Ok(())
}
