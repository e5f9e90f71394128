//! What each figure shows, built from the analyses and time responses as
//! [`Figure`]s of chart panels: the thesis' Figs 4.1–4.4 (per model and
//! speed), the Bode plot of the transmissibilities with the natural
//! frequencies marked (eq 3.40), the load sweep ω(λ) (eq 3.8), the speed
//! map (eq 3.34), the Rayleigh ξ(ω) curve (eq 3.37) and the ride-comfort
//! spectrum with the ISO 2631-1 W_k weighting.

use super::chart::{Figure, Mark, Panel, Series, num};
use super::style::{self, model_rgb};
use crate::analysis::iso2631::wk_gain;
use crate::analysis::suite::SceneAnalyses;
use crate::dynamics::RoadProfile;
use crate::dynamics::{Channel, ChannelSample};
use std::f64::consts::TAU;

fn lighter(c: style::Rgb) -> style::Rgb {
    let mix = |v: u8| ((v as u16 + 255) / 2) as u8;
    (mix(c.0), mix(c.1), mix(c.2))
}

fn series(name: String, rgb: style::Rgb, points: Vec<(f64, f64)>, dashed: bool) -> Series {
    Series {
        name,
        rgb,
        points,
        dashed,
    }
}

/// The road a run drives over, in words with its size in mm.
pub fn road_words(road: &RoadProfile) -> String {
    let mm = |m: f64| num(1e3 * m, 4);
    match road {
        RoadProfile::Sine {
            wavelength_m,
            amplitude_m,
        } => format!(
            "sine road (Y = {} mm, L_r = {} m)",
            mm(*amplitude_m),
            num(*wavelength_m, 4)
        ),
        RoadProfile::Bump {
            length_m, height_m, ..
        } => format!("{} mm bump, {} m long", mm(*height_m), num(*length_m, 4)),
        RoadProfile::Step { height_m, .. } => format!("{} mm step", mm(*height_m)),
        RoadProfile::Random(r) => format!("ISO 8608 class {:?} road", r.class),
    }
}

/// "the `model` model on `road` at `speed` km/h".
fn run_words(model: &str, road: &RoadProfile, speed_kmh: f64) -> String {
    format!(
        "{model} model, {} at {} km/h",
        road_words(road),
        num(speed_kmh, 6)
    )
}

/// Thesis Figs 4.1/4.2: road, wheel and body displacement of one model.
pub fn displacements(
    model: &str,
    road: &RoadProfile,
    speed_kmh: f64,
    run: &[ChannelSample],
) -> Figure {
    let pts = |f: fn(&ChannelSample) -> f64| run.iter().map(|c| (c.time_s, 1e3 * f(c))).collect();
    let c = model_rgb(model);
    Figure {
        title: format!(
            "Displacements vs time — {}",
            run_words(model, road, speed_kmh)
        ),
        panels: vec![Panel {
            x_label: "time t (s)".into(),
            y_label: "displacement (mm)".into(),
            series: vec![
                series("road".into(), style::ROAD, pts(|c| c.road_m), false),
                series(
                    format!("{model} wheel"),
                    lighter(c),
                    pts(|c| c.wheel_displacement_m),
                    true,
                ),
                series(
                    format!("{model} body"),
                    c,
                    pts(|c| c.body_displacement_m),
                    false,
                ),
            ],
            ..Panel::default()
        }],
        notes: vec![],
    }
}

/// Thesis Figs 4.3/4.4: body displacement, velocity and acceleration.
pub fn body_motion(
    model: &str,
    road: &RoadProfile,
    speed_kmh: f64,
    run: &[ChannelSample],
) -> Figure {
    let c = model_rgb(model);
    let panel = |label: &str, f: fn(&ChannelSample) -> f64| Panel {
        x_label: "time t (s)".into(),
        y_label: label.into(),
        series: vec![series(
            format!("{model} body"),
            c,
            run.iter().map(|s| (s.time_s, f(s))).collect(),
            false,
        )],
        ..Panel::default()
    };
    Figure {
        title: format!(
            "Body displacement, velocity and acceleration — {}",
            run_words(model, road, speed_kmh)
        ),
        panels: vec![
            panel("displacement (mm)", |s| 1e3 * s.body_displacement_m),
            panel("velocity (m/s)", |s| s.body_velocity_m_s),
            panel("acceleration (m/s²)", |s| s.body_acceleration_m_s2),
        ],
        notes: vec![],
    }
}

/// Phases in degrees, continuous (2π jumps removed), starting in (−180, 180].
pub fn unwrap_deg(rad: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(rad.len());
    let mut shift = 0.0;
    for (i, &p) in rad.iter().enumerate() {
        if i > 0 {
            let d = p + shift - (out[i - 1]).to_radians();
            shift -= TAU * (d / TAU).round();
        }
        out.push((p + shift).to_degrees());
    }
    out
}

/// Log–log Bode plot of the body and wheel transmissibility, resonances marked.
pub fn bode(a: &SceneAnalyses) -> Figure {
    let mut mag = Panel {
        x_label: "frequency f (Hz)".into(),
        y_label: "|X / Y| (m/m)".into(),
        x_log: true,
        y_log: true,
        ..Panel::default()
    };
    let mut phase = Panel {
        x_label: "frequency f (Hz)".into(),
        y_label: "phase arg(X / Y) (°)".into(),
        x_log: true,
        ..Panel::default()
    };
    let mut notes = vec![("marked: natural frequencies".to_string(), style::MARK)];
    for m in &a.models {
        let c = model_rgb(&m.name);
        let f = &m.frf.frequencies_hz;
        for (key, what, rgb, dashed) in [
            (Channel::BodyDisplacement, "body", c, false),
            (Channel::WheelDisplacement, "wheel", lighter(c), true),
        ] {
            let ch = m.frf.channel(key).expect("FRF channel");
            let name = format!("{} {what}", m.name);
            mag.series.push(series(
                name.clone(),
                rgb,
                f.iter().copied().zip(ch.magnitudes()).collect(),
                dashed,
            ));
            let deg = unwrap_deg(&ch.phases_rad());
            phase.series.push(series(
                name,
                rgb,
                f.iter().copied().zip(deg).collect(),
                dashed,
            ));
        }
        let fs: Vec<String> = m
            .resonances
            .iter()
            .map(|r| format!("f{} = {:.3} Hz", r.mode_number, r.omega_rad_s / TAU))
            .collect();
        for r in &m.resonances {
            for p in [&mut mag, &mut phase] {
                p.marks.push(Mark {
                    x: r.omega_rad_s / TAU,
                    rgb: c,
                });
            }
        }
        notes.push((format!("{}: {}", m.name, fs.join(", ")), c));
    }
    Figure {
        title: "Transmissibility from the road: magnitude and phase (Bode)".into(),
        panels: vec![mag, phase],
        notes,
    }
}

/// Natural frequencies drawn per load case: body, wheel and the first link modes.
pub const SWEEP_MODES_DRAWN: usize = 4;

/// ω of the lowest [`SWEEP_MODES_DRAWN`] modes against the load factor λ
/// (log axes, so the cases buckling at λ ≈ 3 and at λ ≈ 400 are both
/// visible), one colour and line style per case; the mode the load
/// softens falls towards zero at the case's buckling load λ_cr (marked in
/// its colour; λ = 1, the case's own loads, in grey).
///
/// Cases whose sweeps end within 5 % of each other (braking on the level
/// and downhill braking at two speeds: nearly one curve) take turns at
/// solid, dashed and marked lines so each stays visible. `compact` (slides)
/// leaves out the per-case λ_cr notes: the marks carry them.
pub fn load_sweep(a: &SceneAnalyses, compact: bool) -> Figure {
    let palette = [
        (60, 130, 230),
        (240, 140, 30),
        (60, 170, 90),
        (190, 40, 60),
        (130, 80, 190),
        (30, 160, 170),
        (140, 110, 60),
        (220, 80, 160),
        (90, 90, 90),
        (170, 170, 40),
        (0, 90, 160),
        (200, 120, 120),
    ];
    let mut p = Panel {
        x_label: "load factor λ (× the case's link loads)".into(),
        y_label: format!(
            "ω₁ body, ω₂ wheel, ω₃…ω{} links (rad/s)",
            subscript(SWEEP_MODES_DRAWN)
        ),
        x_log: true,
        y_log: true,
        marks: vec![Mark {
            x: 1.0,
            rgb: style::MARK,
        }],
        ..Panel::default()
    };
    let mut notes = vec![("grey line: λ = 1".to_string(), style::MARK)];
    let end = |sw: &crate::analysis::load_sweep::CaseSweep| {
        sw.buckling
            .as_ref()
            .map(|b| b.load_factor)
            .or(sw.load_factors.last().copied())
            .unwrap_or(1.0)
    };
    for (i, sw) in a.sweeps.iter().enumerate() {
        // Earlier cases ending within 5 % of this one: its turn of style.
        let turn = a.sweeps[..i]
            .iter()
            .filter(|o| (end(o) / end(sw) - 1.0).abs() < 0.05)
            .count();
        let c = palette[i % palette.len()];
        let name = match sw.case.speed_kmh {
            Some(v) => format!("{} {} km/h", sw.case.name, num(v, 6)),
            None => sw.case.name.clone(),
        };
        let modes = sw
            .natural_frequencies_rad_s
            .iter()
            .map(Vec::len)
            .min()
            .unwrap_or(0)
            .min(SWEEP_MODES_DRAWN);
        for k in 0..modes {
            let pts = sw
                .load_factors
                .iter()
                .zip(&sw.natural_frequencies_rad_s)
                .filter(|(l, _)| **l > 0.0)
                .map(|(l, w)| (*l, w[k]))
                .collect();
            let at = p.series.len();
            p.series.push(series(name.clone(), c, pts, turn % 3 == 1));
            if turn % 3 == 2 {
                p.marked.push(at);
            }
        }
        match &sw.buckling {
            Some(b) => {
                p.marks.push(Mark {
                    x: b.load_factor,
                    rgb: c,
                });
                if !compact {
                    notes.push((format!("{name}: λ_cr = {}", num(b.load_factor, 4)), c));
                }
            }
            None => notes.push((format!("{name}: no buckling"), c)),
        }
    }
    Figure {
        title: "Load sweep: link loads soften a mode to zero at buckling (λ_cr)".into(),
        panels: vec![p],
        notes,
    }
}

/// `n` in subscript digits.
fn subscript(n: usize) -> String {
    format!("{n}")
        .chars()
        .map(|d| ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'][d as usize - '0' as usize])
        .collect()
}

/// Steady-state amplitudes versus speed on the sine road, exciting speeds marked.
pub fn speed_map(a: &SceneAnalyses) -> Option<Figure> {
    let mut body = Panel {
        x_label: "vehicle speed V (km/h)".into(),
        y_label: "body amplitude (mm)".into(),
        ..Panel::default()
    };
    let mut wheel = Panel {
        x_label: "vehicle speed V (km/h)".into(),
        y_label: "wheel amplitude (mm)".into(),
        ..Panel::default()
    };
    let mut notes = vec![(
        "marked: speeds exciting a mode (eq 3.34)".to_string(),
        style::MARK,
    )];
    for m in &a.models {
        let sm = m.speed_map.as_ref()?;
        let c = model_rgb(&m.name);
        let v = &sm.map.speeds_km_h;
        let mm = |x: &[f64]| v.iter().copied().zip(x.iter().map(|a| 1e3 * a)).collect();
        body.series.push(series(
            format!("{} body", m.name),
            c,
            mm(&sm.map.body_displacement_m),
            false,
        ));
        wheel.series.push(series(
            format!("{} wheel", m.name),
            lighter(c),
            mm(&sm.map.wheel_displacement_m),
            true,
        ));
        let speeds: Vec<String> = sm
            .at_mode_speeds
            .speeds_km_h
            .iter()
            .map(|s| format!("{s:.1}"))
            .collect();
        for &s in &sm.at_mode_speeds.speeds_km_h {
            body.marks.push(Mark { x: s, rgb: c });
            wheel.marks.push(Mark { x: s, rgb: c });
        }
        notes.push((format!("{}: {} km/h", m.name, speeds.join(", ")), c));
    }
    Some(Figure {
        title: "Speed map: steady-state amplitudes on the sine road".into(),
        panels: vec![body, wheel],
        notes,
    })
}

/// Points per decade of the Rayleigh curve.
const RAYLEIGH_POINTS_PER_DECADE: f64 = 60.0;

/// The Rayleigh damping ratio ξ(f) (eq 3.37, the model's own
/// [`crate::model::Rayleigh::ratio_at`]) from 0.1 Hz to past the highest of
/// the `shown` lowest modes of each model, every one of those modes marked.
pub fn rayleigh(a: &SceneAnalyses, shown: usize) -> Figure {
    let mut p = Panel {
        x_label: "frequency f (Hz)".into(),
        y_label: "damping ratio ξ (–)".into(),
        x_log: true,
        y_log: true,
        ..Panel::default()
    };
    let mut notes = vec![];
    // One grid for every model, so equal curves lie on each other (and are
    // drawn so both show).
    let top_hz = a
        .models
        .iter()
        .flat_map(|m| m.rayleigh.modes.iter().take(shown.max(1)))
        .map(|d| d.natural_frequency_rad_s / TAU)
        .fold(30.0, f64::max);
    let (lo, hi) = (0.1f64.log10(), (1.25 * top_hz).log10());
    let n = ((hi - lo) * RAYLEIGH_POINTS_PER_DECADE).ceil() as usize + 1;
    for m in &a.models {
        let c = model_rgb(&m.name);
        let r = &m.rayleigh;
        let modes: Vec<_> = r.modes.iter().take(shown.max(1)).collect();
        let pts = (0..n)
            .map(|i| {
                let f = 10f64.powf(lo + (hi - lo) * i as f64 / (n - 1) as f64);
                (f, r.damping.ratio_at(TAU * f))
            })
            .collect();
        p.series
            .push(series(format!("{} ξ(ω)", m.name), c, pts, false));
        for d in &modes {
            p.marks.push(Mark {
                x: d.natural_frequency_rad_s / TAU,
                rgb: c,
            });
        }
        let xi: Vec<String> = modes.iter().map(|d| num(d.damping_ratio, 3)).collect();
        notes.push((
            format!(
                "{}: ξ = {} (modes 1–{})",
                m.name,
                xi.join(", "),
                modes.len()
            ),
            c,
        ));
    }
    Figure {
        title: "Rayleigh damping ξ(ω) = a₁/(2ω) + a₂ω/2 (eq 3.37)".into(),
        panels: vec![p],
        notes,
    }
}

/// The W_k-weighted body acceleration PSD and the W_k weighting.
pub fn comfort(a: &SceneAnalyses) -> Figure {
    let mut psd = Panel {
        x_label: "frequency f (Hz)".into(),
        y_label: "weighted PSD ((m/s²)²/Hz)".into(),
        x_log: true,
        y_log: true,
        ..Panel::default()
    };
    let mut notes = vec![];
    let mut grid = vec![];
    for m in &a.models {
        let c = model_rgb(&m.name);
        let r = &m.comfort;
        grid = r.frequencies_hz.clone();
        psd.series.push(series(
            format!("{} a_w spectrum", m.name),
            c,
            r.frequencies_hz
                .iter()
                .copied()
                .zip(r.weighted_psd_m2_per_s4_per_hz.iter().copied())
                .collect(),
            false,
        ));
        notes.push((
            format!("{}: a_w = {:.3} m/s²", m.name, r.weighted_rms_m_per_s2),
            c,
        ));
    }
    let wk = Panel {
        x_label: "frequency f (Hz)".into(),
        y_label: "|W_k| (–)".into(),
        x_log: true,
        series: vec![series(
            "W_k weighting".into(),
            style::INK,
            grid.iter().map(|&f| (f, wk_gain(f))).collect(),
            false,
        )],
        ..Panel::default()
    };
    Figure {
        title: format!(
            "Ride comfort: W_k-weighted body acceleration on an ISO 8608 class {:?} road at {} km/h",
            a.comfort_class,
            num(a.comfort_speed_kmh, 6)
        ),
        panels: vec![psd, wk],
        notes,
    }
}
