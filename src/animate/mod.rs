//! Animations rendered on the CPU without the viewer (`wishbone animate`):
//! a mode shape oscillating between its ±max over the undeformed ghost, or a
//! model's time response to the scene's road, drawn with the exact
//! kinematics ([`mod@crate::drawing::exact_parts`]: the wheel's travel relative
//! to the body drives the 3-D linkage each frame) from the front or an iso
//! camera ([`raster`]), and
//! written as a looping GIF ([`encode::Gif`]) or, through `ffmpeg`, an MP4
//! ([`encode::Mp4`]). `magnify` draws the motion larger (a wheel's 15 mm
//! is 5 px at true scale) and `slow_motion` stretches time (a bump impact
//! falls in 1–2 frames at real time); both are written in the caption.

pub mod encode;
pub mod raster;

use crate::drawing::exact_rig::design_state;
use crate::drawing::{
    ExactAnimation, ExactRig, ExactState, FrontRig, ModeCaption, View, drawn_state, exact_parts,
    exact_rig, mode_captions, mode_scale, picture_bounds,
};
use crate::dynamics::{Observer, Sample, simulate};
use crate::figures::modes::Fit;
use crate::scene::WishboneScene;
use crate::scene::build::{SolvedModel, road_input};
use nalgebra::DVector;
use std::f64::consts::TAU;
use std::ops::ControlFlow;
use tiny_skia::{Color, Pixmap};

/// What is animated.
#[derive(Debug, Clone, PartialEq)]
pub enum Subject {
    /// Mode `number` (from 1) of `model`.
    Mode {
        /// Model name.
        model: String,
        /// Mode number, from 1.
        number: usize,
    },
    /// The time response of `model` at `speed_kmh`.
    Response {
        /// Model name.
        model: String,
        /// Vehicle speed, km/h.
        speed_kmh: f64,
    },
}

/// How it is rendered.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Frames per second.
    pub fps: f64,
    /// Frame size, px.
    pub size: (u32, u32),
    /// Mode periods shown (modes only).
    pub cycles: f64,
    /// Camera.
    pub view: View,
    /// Displacements drawn this many times larger (1: true scale).
    pub magnify: f64,
    /// Time shown this many times slower (1: real time).
    pub slow_motion: f64,
}

/// How a frame is drawn, for its caption: the camera, the magnification
/// and the time scale ("iso view, motion ×5, slow motion ×1/4").
pub fn drawing_words(set: &Settings) -> String {
    let mut out = match set.view {
        View::Front => "front view".to_string(),
        View::Iso => "iso view".to_string(),
    };
    let num = crate::figures::chart::num;
    if set.magnify != 1.0 {
        out += &format!(", motion ×{}", num(set.magnify, 4));
    }
    if set.slow_motion != 1.0 {
        out += &format!(", slow motion ×1/{}", num(set.slow_motion, 4));
    }
    out
}

/// The frames of an animation, handed one by one (RGB, row-major) to `sink`;
/// returns the frame count.
pub fn render(
    s: &WishboneScene,
    models: &[SolvedModel],
    subject: &Subject,
    set: &Settings,
    sink: &mut dyn FnMut(&[u8]) -> anyhow::Result<()>,
) -> anyhow::Result<usize> {
    let rig = exact_rig(s);
    let name = match subject {
        Subject::Mode { model, .. } | Subject::Response { model, .. } => model,
    };
    let m = models
        .iter()
        .find(|m| &m.model.name == name)
        .ok_or_else(|| {
            let known: Vec<&str> = models.iter().map(|m| m.model.name.as_str()).collect();
            anyhow::anyhow!(
                "unknown model `{name}`; the models are: {}",
                known.join(", ")
            )
        })?;
    match subject {
        Subject::Mode { number, .. } => mode_frames(s, m, &rig, *number, set, sink),
        Subject::Response { speed_kmh, .. } => {
            response_frames(s, models, m, &rig, *speed_kmh, set, sink)
        }
    }
}

fn frame(
    rig: &ExactRig,
    set: &Settings,
    fit: &Fit,
    ghost: &ExactState,
    state: &ExactState,
    road_m: f64,
    caption: &[(String, f64)],
) -> anyhow::Result<Vec<u8>> {
    let (w, h) = set.size;
    let mut pix =
        Pixmap::new(w, h).ok_or_else(|| anyhow::anyhow!("--size: {w}x{h} is too large"))?;
    pix.fill(Color::WHITE);
    let line = (2.5 * w.min(h * 16 / 9) as f64 / 960.0).max(1.0);
    raster::draw_parts(
        &mut pix,
        fit,
        set.view,
        &exact_parts(rig, ghost, Some(0.0)),
        true,
        line,
    );
    raster::draw_parts(
        &mut pix,
        fit,
        set.view,
        &exact_parts(rig, state, Some(road_m)),
        false,
        line,
    );
    raster::draw_caption(&mut pix, caption)?;
    Ok(raster::to_rgb(&pix))
}

fn fit_for(rig: &FrontRig, set: &Settings, reach_m: f64, caption_px: f64) -> Fit {
    let (w, h) = (set.size.0 as f64, set.size.1 as f64);
    let b = picture_bounds(rig, set.view, reach_m);
    let mut f = Fit::new(b, w, h - caption_px, 0.03 * w.min(h));
    // Below the caption.
    f = f.shifted(caption_px);
    f
}

fn text_px(set: &Settings) -> f64 {
    (set.size.1 as f64 / 22.0).clamp(10.0, 48.0)
}

/// Prints the animation's out-of-reach warning, if it has one.
fn warn(a: &mut ExactAnimation) {
    if let Some(w) = a.take_warning() {
        eprintln!("warning: {w}");
    }
}

fn mode_frames(
    s: &WishboneScene,
    m: &SolvedModel,
    rig: &ExactRig,
    number: usize,
    set: &Settings,
    sink: &mut dyn FnMut(&[u8]) -> anyhow::Result<()>,
) -> anyhow::Result<usize> {
    let count = m.modes.omega_rad_s.len();
    if number == 0 || number > count {
        anyhow::bail!(
            "--mode: model `{}` has modes 1–{count}, got {number}",
            m.model.name
        );
    }
    let published = s.reference.natural_frequencies_rad_s.get(&m.model.name);
    let c: ModeCaption = mode_captions(m, published, number)
        .pop()
        .expect("mode exists");
    let phi = m.modes.shape(number - 1);
    let drawn_x = s.view.magnification * set.magnify;
    let k = mode_scale(m, &phi, drawn_x);
    let ghost = design_state(rig);
    let t = text_px(set);
    let view = match set.view {
        View::Front => "front-view",
        View::Iso => "iso-view",
    };
    let period_s = s.view.mode_period_s * set.slow_motion;
    let caption = vec![
        (c.title(), t),
        (c.detail(), 0.7 * t),
        (
            format!(
                "{view} drawing ×{} (peak {:.0} mm drawn), undeformed ghost in grey, one period in {} s",
                crate::figures::chart::num(drawn_x, 4),
                1e3 * k * drawn_state(m, &phi, 1.0, 1.0).peak_m(),
                crate::figures::chart::num(period_s, 4)
            ),
            0.6 * t,
        ),
    ];
    let fit = fit_for(
        &rig.front,
        set,
        drawn_x * crate::drawing::MODE_AMPLITUDE_M,
        3.6 * t,
    );
    let n = ((set.fps * period_s * set.cycles).round() as usize).max(2);
    let mut anim = ExactAnimation::new(rig, m, format!("mode {number} of `{}`", m.model.name));
    for i in 0..n {
        let x = i as f64 / n as f64;
        let a = if c.overdamped() {
            // No oscillation: released from +max, it creeps back to rest.
            k * (-5.0 * x).exp()
        } else {
            k * (TAU * set.cycles * x).sin()
        };
        let st = anim.state(&phi, a, a, || format!("frame {i}"));
        warn(&mut anim);
        sink(&frame(rig, set, &fit, &ghost, &st, 0.0, &caption)?)?;
    }
    Ok(n)
}

/// Keeps the coordinates at each frame time.
struct AtFrames {
    period_s: f64,
    next_s: f64,
    states: Vec<(f64, DVector<f64>, f64)>,
}

impl Observer for AtFrames {
    fn observe(&mut self, s: &Sample) -> ControlFlow<()> {
        if s.t_s >= self.next_s - 1e-9 {
            self.states.push((s.t_s, s.q.clone(), s.road_m));
            self.next_s += self.period_s;
        }
        ControlFlow::Continue(())
    }
}

fn response_frames(
    s: &WishboneScene,
    models: &[SolvedModel],
    m: &SolvedModel,
    rig: &ExactRig,
    speed_kmh: f64,
    set: &Settings,
    sink: &mut dyn FnMut(&[u8]) -> anyhow::Result<()>,
) -> anyhow::Result<usize> {
    let spec = crate::scene::durations::run_spec(s, models, speed_kmh);
    let road = road_input(&s.road, speed_kmh);
    // Simulated time per frame: slow motion shows less of it.
    let mut keep = AtFrames {
        period_s: 1.0 / (set.fps * set.slow_motion),
        next_s: 0.0,
        states: Vec::new(),
    };
    simulate(&m.model, &road, &spec, &mut keep)
        .map_err(|e| anyhow::anyhow!("model `{}` at {speed_kmh} km/h: {e}", m.model.name))?;
    let ghost = design_state(rig);
    let t = text_px(set);
    let out = m.model.outputs.as_ref().expect("outputs");
    // The picture holds the largest magnified excursion of the run.
    let excursion_m = keep
        .states
        .iter()
        .map(|(_, q, h)| q[out.wheel_dof].abs().max(h.abs()))
        .fold(0.0, f64::max);
    let fit = fit_for(
        &rig.front,
        set,
        (set.magnify * excursion_m + 0.02).max(0.06),
        3.0 * t,
    );
    let n = keep.states.len();
    let mut anim = ExactAnimation::new(
        rig,
        m,
        format!("model `{}` at {speed_kmh} km/h", m.model.name),
    );
    let how = drawing_words(set);
    for (time, q, h) in &keep.states {
        let st = anim.state(q, set.magnify, s.view.magnification, || {
            format!("t = {time:.2} s")
        });
        warn(&mut anim);
        let wheel_dz_m = q[out.wheel_dof];
        let body_dz_m = st.body_dz_m / set.magnify;
        let caption = vec![
            (
                format!("{} at {speed_kmh} km/h — t = {time:.2} s", m.model.name),
                t,
            ),
            (
                format!(
                    "body {:+.1} mm, wheel {:+.1} mm, road {:+.1} mm ({how}{}, exact linkage; link bending ×{}){}",
                    1e3 * body_dz_m,
                    1e3 * wheel_dz_m,
                    1e3 * h,
                    if set.magnify == 1.0 {
                        ", true scale"
                    } else {
                        ""
                    },
                    crate::figures::chart::num(s.view.magnification, 4),
                    match &st.clamp {
                        Some(c) => format!(
                            " — travel beyond reach, linkage drawn at {:+.1} mm",
                            1e3 * c.reached_m
                        ),
                        None => String::new(),
                    }
                ),
                0.65 * t,
            ),
        ];
        sink(&frame(
            rig,
            set,
            &fit,
            &ghost,
            &st,
            set.magnify * *h,
            &caption,
        )?)?;
    }
    Ok(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(view: View, magnify: f64, slow_motion: f64) -> Settings {
        Settings {
            fps: 30.0,
            size: (320, 180),
            cycles: 1.0,
            view,
            magnify,
            slow_motion,
        }
    }

    /// The caption names the camera, and the magnification and time scale
    /// when they are not 1.
    #[test]
    fn the_caption_says_how_the_frame_is_drawn() {
        assert_eq!(drawing_words(&set(View::Front, 1.0, 1.0)), "front view");
        assert_eq!(drawing_words(&set(View::Iso, 1.0, 1.0)), "iso view");
        assert_eq!(
            drawing_words(&set(View::Iso, 5.0, 4.0)),
            "iso view, motion ×5, slow motion ×1/4"
        );
    }
}
