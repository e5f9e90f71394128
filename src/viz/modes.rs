//! Mode shapes: the first `view.modes_per_model` modes of every model
//! animate sinusoidally on `sim_time` (so play animates them all at once),
//! looping at the scene's period, each captioned by
//! [`crate::drawing::caption`] (number, name, f, ξ, thesis value); an
//! overdamped mode is drawn still. Each mode is scaled
//! to a physical peak translation of [`MODE_AMPLITUDE_M`] and drawn with the
//! scene's magnification, so FE modes show the arms bending through their
//! shape functions; the rigid model's modes move body and wheel. The mode's
//! wheel-minus-body amplitude drives the exact linkage
//! ([`mod@crate::drawing::exact_rig`]), so the arms swing about their pivot axes.
//! [`animate_shape`] animates any shape so, e.g. a buckling mode.

use super::paths;
use super::scene3d::{Lifetime, log_pose, log_rig};
use crate::drawing::{ExactAnimation, ExactRig as Rig, drawn_state, mode_captions};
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

/// The largest drawn translation of mode shape `phi` at unit scales (the
/// planar drawing: body, wheel and link displacements), m.
fn peak_translation(m: &SolvedModel, phi: &DVector<f64>) -> f64 {
    drawn_state(m, phi, 1.0, 1.0).peak_m()
}

/// Prints the animation's out-of-reach warning, if it has one.
fn warn(a: &mut ExactAnimation) {
    if let Some(w) = a.take_warning() {
        eprintln!("warning: {w}");
    }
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
    let scale = MODE_AMPLITUDE_M / peak_translation(m, phi).max(f64::MIN_POSITIVE);
    let mut anim = ExactAnimation::new(rig, m, format!("`{root}` of `{}`", m.model.name));
    let timeline =
        rerun::TimelineName::try_new(a.timeline).expect("a mode timeline name is not empty");
    rec.reset_time();
    rec.set_duration_secs(timeline, 0.0);
    log_rig(rec, root, rig, 0.0, label, false, Lifetime::Temporal)?;
    for k in 0..frames_per_mode(view) {
        let t = k as f64 * view.mode_period_s / FRAMES_PER_PERIOD as f64;
        rec.set_duration_secs(timeline, t);
        let amplitude = view.magnification * scale * (TAU * t / view.mode_period_s).sin();
        let st = anim.state(phi, amplitude, amplitude, || format!("t = {t:.2} s"));
        log_pose(rec, root, rig, &st)?;
    }
    warn(&mut anim);
    rec.reset_time();
    Ok(())
}

/// The longest stretch of `sim_time` the mode animations cover, s: a long
/// run (e.g. 600 s) would otherwise log 30 frames per second of every
/// displayed mode for all of it (tens of MB that `rerun rrd verify` takes
/// minutes over); past it the modes rest at their undeformed shape.
pub const MAX_MODE_ANIMATION_S: f64 = 20.0;

/// Logs the first `view.modes_per_model` modes of `m`, each under its own
/// root, all on `sim_time` so pressing play animates every displayed mode
/// at once, looping every `view.mode_period_s` over `duration_s` (at most
/// [`MAX_MODE_ANIMATION_S`]). An
/// overdamped mode (ξ ≥ 1) is drawn still at its peak deflection: it does
/// not oscillate. `published` are the thesis ω, rad/s.
pub fn log_modes(
    rec: &RecordingStream,
    m: &SolvedModel,
    rig: &Rig,
    view: &ViewSettings,
    duration_s: f64,
    published: Option<&Vec<f64>>,
) -> RecordingStreamResult<()> {
    let name = &m.model.name;
    rec.log_static(paths::modes_model(name), &rerun::ViewCoordinates::FLU())?;
    let sim_time = paths::SIM_TIME;
    for c in mode_captions(m, published, view.modes_per_model) {
        let root = paths::mode(name, c.number);
        let label = match (c.overdamped(), &c.name) {
            (true, _) => format!("mode {} · overdamped, not oscillating", c.number),
            (false, Some(n)) => format!("mode {} · {n} · {:.3} Hz", c.number, c.frequency_hz()),
            (false, None) => format!("mode {} · {:.3} Hz", c.number, c.frequency_hz()),
        };
        log_rig(rec, &root, rig, 0.0, &label, false, Lifetime::Static)?;
        let phi = m.modes.shape(c.number - 1);
        let scale = MODE_AMPLITUDE_M / peak_translation(m, &phi).max(f64::MIN_POSITIVE);
        let peak = view.magnification * scale;
        let mut anim = ExactAnimation::new(rig, m, format!("mode {} of `{name}`", c.number));
        rec.reset_time();
        if c.overdamped() {
            rec.set_duration_secs(sim_time, 0.0);
            log_pose(
                rec,
                &root,
                rig,
                &anim.state(&phi, peak, peak, || "its peak".into()),
            )?;
            warn(&mut anim);
            continue;
        }
        let animated_s = duration_s.min(MAX_MODE_ANIMATION_S);
        let frames = (animated_s / view.mode_period_s * FRAMES_PER_PERIOD as f64).ceil() as usize;
        for k in 0..=frames.max(FRAMES_PER_PERIOD) {
            let t = k as f64 * view.mode_period_s / FRAMES_PER_PERIOD as f64;
            rec.set_duration_secs(sim_time, t);
            let a = peak * (TAU * t / view.mode_period_s).sin();
            let st = anim.state(&phi, a, a, || format!("t = {t:.2} s"));
            log_pose(rec, &root, rig, &st)?;
        }
        warn(&mut anim);
    }
    rec.reset_time();
    Ok(())
}
