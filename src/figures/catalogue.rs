//! What each figure shows, built from the analyses and time responses as
//! [`Figure`]s of chart panels: the thesis' Figs 4.1–4.4 (per model and
//! speed), the Bode plot of the transmissibilities with the natural
//! frequencies marked (eq 3.40), the load sweep ω(λ) (eq 3.8), the speed
//! map (eq 3.34), the Rayleigh ξ(ω) curve (eq 3.37) and the ride-comfort
//! spectrum with the ISO 2631-1 W_k weighting.

use super::chart::{Figure, Mark, Panel, Series};
use super::style::{self, model_rgb};
use crate::analysis::iso2631::wk_gain;
use crate::analysis::suite::SceneAnalyses;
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

/// Thesis Figs 4.1/4.2: road, wheel and body displacement of one model.
pub fn displacements(model: &str, speed_kmh: f64, run: &[ChannelSample]) -> Figure {
    let pts = |f: fn(&ChannelSample) -> f64| run.iter().map(|c| (c.time_s, 1e3 * f(c))).collect();
    let c = model_rgb(model);
    Figure {
        title: format!("Displacements vs time — {model}, V = {speed_kmh} km/h"),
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
pub fn body_motion(model: &str, speed_kmh: f64, run: &[ChannelSample]) -> Figure {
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
            "Body displacement, velocity and acceleration — {model}, V = {speed_kmh} km/h"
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

/// ω of the first modes versus load factor λ per load case.
pub fn load_sweep(a: &SceneAnalyses) -> Figure {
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
    let mut panels: Vec<Panel> = (0..2)
        .map(|k| Panel {
            x_label: "load as a share of the buckling load, 100 λ/λ_cr (%)".into(),
            y_label: format!("ω{} (rad/s)", k + 1),
            ..Panel::default()
        })
        .collect();
    let mut notes = vec![];
    for (i, sw) in a.sweeps.iter().enumerate() {
        let c = palette[i % palette.len()];
        let name = match sw.case.speed_kmh {
            Some(v) => format!("{} {v} km/h", sw.case.name),
            None => sw.case.name.clone(),
        };
        let Some(b) = &sw.buckling else {
            notes.push((format!("{name}: no buckling (not shown)"), c));
            continue;
        };
        for (k, p) in panels.iter_mut().enumerate() {
            let pts = sw
                .load_factors
                .iter()
                .zip(&sw.natural_frequencies_rad_s)
                .filter_map(|(l, w)| w.get(k).map(|w| (100.0 * l / b.load_factor, *w)))
                .collect();
            p.series.push(series(name.clone(), c, pts, false));
        }
        notes.push((format!("{name}: λ_cr = {:.3}", b.load_factor), c));
    }
    Figure {
        title: "Load sweep: natural frequencies as the link loads grow towards buckling".into(),
        panels,
        notes,
    }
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

/// The Rayleigh damping ratio ξ(f) with each model's modes marked.
pub fn rayleigh(a: &SceneAnalyses) -> Figure {
    let mut p = Panel {
        x_label: "frequency f (Hz)".into(),
        y_label: "damping ratio ξ (–)".into(),
        x_log: true,
        y_log: true,
        ..Panel::default()
    };
    let mut notes = vec![];
    for m in &a.models {
        let c = model_rgb(&m.name);
        let r = &m.rayleigh;
        let pts = r
            .frequencies_rad_s
            .iter()
            .map(|w| w / TAU)
            .zip(r.damping_ratios.iter().copied())
            .collect();
        p.series
            .push(series(format!("{} ξ(ω)", m.name), c, pts, false));
        for d in r
            .modes
            .iter()
            .filter(|d| d.natural_frequency_rad_s / TAU <= 30.0)
        {
            p.marks.push(Mark {
                x: d.natural_frequency_rad_s / TAU,
                rgb: c,
            });
            notes.push((
                format!(
                    "{} mode {}: ξ = {:.3}",
                    m.name,
                    d.mode_index + 1,
                    d.damping_ratio
                ),
                c,
            ));
        }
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
            a.comfort_class, a.comfort_speed_kmh
        ),
        panels: vec![psd, wk],
        notes,
    }
}
