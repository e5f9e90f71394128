//! Mode shapes: every mode of every model animates sinusoidally on its own
//! timeline `mode_<model>_<n>` (a duration in seconds), a few cycles at the
//! scene's period, labelled with ω in rad/s and f in Hz. Each mode is scaled
//! to a physical peak translation of [`MODE_AMPLITUDE_M`] and drawn with the
//! scene's magnification, so FE modes show the arms bending through their
//! shape functions; the rigid model's modes move body and wheel.
//! [`animate_shape`] animates any shape so, e.g. a buckling mode.

use super::paths;
use super::pose::{Rig, pose};
use super::scene3d::{Lifetime, log_pose, log_rig};
use crate::scene::ViewSettings;
use crate::scene::build::SolvedModel;
use nalgebra::DVector;
use rerun::{RecordingStream, RecordingStreamResult};
use std::f64::consts::TAU;

/// Physical peak translation of an animated mode, m (drawn × magnification).
pub const MODE_AMPLITUDE_M: f64 = 0.005;
/// Animation frames per mode period.
pub const FRAMES_PER_PERIOD: usize = 30;

/// Frames one mode animation has.
pub fn frames_per_mode(view: &ViewSettings) -> usize {
    (view.mode_cycles * FRAMES_PER_PERIOD as f64).round() as usize + 1
}

/// The label of mode `i` (from 0) of `m`, with the published value if any.
pub fn mode_label(m: &SolvedModel, i: usize, published: Option<f64>, magnification: f64) -> String {
    let w = m.modes.omega_rad_s[i];
    let thesis = published
        .map(|p| format!(" (thesis {p:.3} rad/s)"))
        .unwrap_or_default();
    format!(
        "{} mode {}: ω = {w:.3} rad/s{thesis}, f = {:.3} Hz, drawn ×{magnification}",
        m.model.name,
        i + 1,
        w / TAU
    )
}

/// The largest drawn translation of mode shape `phi` at unit scales, m.
fn peak_translation(m: &SolvedModel, rig: &Rig, phi: &DVector<f64>) -> f64 {
    let p = pose(m, rig, phi, 1.0, 1.0);
    let arms = p
        .upper
        .iter()
        .chain(&p.lower)
        .flat_map(|(_, d)| [d[0].abs(), d[1].abs()]);
    arms.chain([p.body_dz_m.abs(), p.wheel_dz_m.abs()])
        .fold(0.0, f64::max)
}

/// Where and how one shape animates.
#[derive(Debug, Clone, Copy)]
pub struct Animation<'a> {
    /// The entity subtree the suspension is drawn under.
    pub root: &'a str,
    /// The duration timeline it animates on.
    pub timeline: &'a str,
    /// The label drawn over it.
    pub label: &'a str,
}

/// Animates shape `phi` (coordinates of `m`) as `a` says: a few cycles at
/// the scene's period, scaled to a drawn peak of [`MODE_AMPLITUDE_M`] ×
/// magnification.
pub fn animate_shape(
    rec: &RecordingStream,
    m: &SolvedModel,
    rig: &Rig,
    view: &ViewSettings,
    a: Animation,
    phi: &DVector<f64>,
) -> RecordingStreamResult<()> {
    let (root, label) = (a.root, a.label);
    let scale = MODE_AMPLITUDE_M / peak_translation(m, rig, phi).max(f64::MIN_POSITIVE);
    let timeline =
        rerun::TimelineName::try_new(a.timeline).expect("a mode timeline name is not empty");
    rec.reset_time();
    rec.set_duration_secs(timeline, 0.0);
    log_rig(rec, root, rig, 0.0, label, false, Lifetime::Temporal)?;
    for k in 0..frames_per_mode(view) {
        let t = k as f64 * view.mode_period_s / FRAMES_PER_PERIOD as f64;
        rec.set_duration_secs(timeline, t);
        let amplitude = view.magnification * scale * (TAU * t / view.mode_period_s).sin();
        log_pose(rec, root, rig, &pose(m, rig, phi, amplitude, amplitude))?;
    }
    rec.reset_time();
    Ok(())
}

/// Logs every mode of `m`; `published` are the thesis ω, rad/s.
pub fn log_modes(
    rec: &RecordingStream,
    m: &SolvedModel,
    rig: &Rig,
    view: &ViewSettings,
    published: Option<&Vec<f64>>,
) -> RecordingStreamResult<()> {
    let name = &m.model.name;
    rec.log_static(paths::modes_model(name), &rerun::ViewCoordinates::FLU())?;
    for i in 0..m.modes.omega_rad_s.len() {
        let label = mode_label(
            m,
            i,
            published.and_then(|p| p.get(i).copied()),
            view.magnification,
        );
        let (root, timeline) = (paths::mode(name, i + 1), paths::mode_timeline(name, i + 1));
        animate_shape(
            rec,
            m,
            rig,
            view,
            Animation {
                root: &root,
                timeline: &timeline,
                label: &label,
            },
            &m.modes.shape(i),
        )?;
    }
    Ok(())
}
