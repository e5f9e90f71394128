//! `wishbone speed-map`: steady-state amplitudes on a sinusoidal road versus
//! vehicle speed, excitation ω_e = 2πV/L_r (thesis eq 3.34,
//! [`crate::analysis::speed_map`]), with the speed that excites each natural
//! frequency.

use super::SceneArgs;
use super::analysis_args::{MAX_POINTS, OutputArgs, count, num, positive, speed_in_range};
use crate::analysis::speed_map::{SinusoidalRoad, SpeedMap, speed_grid_km_h, speed_map};
use crate::dynamics::Channel;
use crate::dynamics::road::RoadProfile;
use clap::Args;
use serde_json::{Value, json};
use std::io::Write;
use std::process::ExitCode;

/// Arguments of `wishbone speed-map`.
#[derive(Debug, Args)]
pub struct SpeedMapArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Model (repeatable): rigid, fe, fe_loaded, multibody (with a `[multibody]` table). Default: all.
    #[arg(long = "model", value_name = "NAME")]
    models: Vec<String>,
    /// Lowest speed, km/h.
    #[arg(long, default_value_t = crate::analysis::suite::SPEED_MIN_KMH)]
    min_kmh: f64,
    /// Highest speed, km/h.
    #[arg(long, default_value_t = crate::analysis::suite::SPEED_MAX_KMH)]
    max_kmh: f64,
    /// Speeds, evenly spaced, ends included (196: every 1 km/h from 5 to 200).
    #[arg(long, default_value_t = crate::analysis::suite::SPEED_POINTS)]
    points: usize,
    /// Exact speeds instead of the grid, km/h (repeatable).
    #[arg(long = "speed-kmh", value_name = "V")]
    speeds_kmh: Vec<f64>,
    /// Road wavelength L_r, m (default: the scene's sine road).
    #[arg(long)]
    wavelength_m: Option<f64>,
    /// Road amplitude Y, m (default: the scene's sine road).
    #[arg(long)]
    amplitude_m: Option<f64>,
    #[command(flatten)]
    out: OutputArgs,
}

/// Runs the command.
pub fn run(args: &SpeedMapArgs) -> anyhow::Result<ExitCode> {
    let scene = args.scene.load()?;
    let s = super::loads::wishbone_scene(&scene, "speed-map")?;
    let scene_sine = match s.road {
        RoadProfile::Sine {
            wavelength_m,
            amplitude_m,
        } => Some((wavelength_m, amplitude_m)),
        _ => None,
    };
    let need = |flag: &str| {
        anyhow::anyhow!(
            "{}: road.profile: the scene's road is not a sine; give {flag}",
            scene.file
        )
    };
    let road = SinusoidalRoad {
        wavelength_m: positive(
            "--wavelength-m",
            args.wavelength_m
                .or(scene_sine.map(|r| r.0))
                .ok_or_else(|| need("--wavelength-m"))?,
        )?,
        amplitude_m: positive(
            "--amplitude-m",
            args.amplitude_m
                .or(scene_sine.map(|r| r.1))
                .ok_or_else(|| need("--amplitude-m"))?,
        )?,
    };
    let speeds = if args.speeds_kmh.is_empty() {
        speed_in_range("--min-kmh", args.min_kmh)?;
        speed_in_range("--max-kmh", args.max_kmh)?;
        anyhow::ensure!(
            args.max_kmh > args.min_kmh,
            "--max-kmh: must be greater than --min-kmh = {}, got {}",
            args.min_kmh,
            args.max_kmh
        );
        speed_grid_km_h(
            args.min_kmh,
            args.max_kmh,
            count("--points", args.points, 2, MAX_POINTS)?,
        )?
    } else {
        for v in &args.speeds_kmh {
            speed_in_range("--speed-kmh", *v)?;
        }
        args.speeds_kmh.clone()
    };
    let mut maps = Vec::new();
    for m in super::json_multibody::linear_models(&scene, &args.models)? {
        let map = speed_map(&m.model, road, &speeds, &m.modes.omega_rad_s)?;
        maps.push((m.model.name.clone(), map));
    }
    args.out.emit(
        &args.scene.provenance("speed-map")?,
        |w| write_csv(w, &maps),
        || to_json(road, &speeds, &maps),
        |w| print_table(w, &maps),
    )?;
    Ok(ExitCode::SUCCESS)
}

fn to_json(road: SinusoidalRoad, speeds: &[f64], maps: &[(String, SpeedMap)]) -> Value {
    let (lo, hi) = (
        speeds.iter().copied().fold(f64::INFINITY, f64::min),
        speeds.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    let models: Vec<Value> = maps
        .iter()
        .map(|(name, m)| {
            let mut v = json!({
                "name": name,
                "speeds_kmh": m.speeds_km_h,
                "excitation_rad_s": m.excitation_frequencies_rad_s,
                "mode_speeds": m.mode_speeds.iter().map(|s| json!({
                    "mode": s.mode_index + 1,
                    "natural_frequency_rad_s": s.natural_frequency_rad_s,
                    "speed_kmh": s.speed_km_h,
                    "in_range": (lo..=hi).contains(&s.speed_km_h),
                })).collect::<Vec<_>>(),
            });
            // JSON/CSV keys: the channel columns, as in the `simulate` summary
            for (c, amplitudes) in m.columns() {
                v[c.column()] = json!(amplitudes);
            }
            v
        })
        .collect();
    json!({ "road": { "wavelength_m": road.wavelength_m, "amplitude_m": road.amplitude_m }, "models": models })
}

fn write_csv(w: &mut dyn Write, maps: &[(String, SpeedMap)]) -> std::io::Result<()> {
    let keys: Vec<&str> = Channel::FREQUENCY_RESPONSE.map(Channel::column).to_vec();
    writeln!(w, "model,speed_kmh,excitation_rad_s,{}", keys.join(","))?;
    for (name, m) in maps {
        for j in 0..m.speeds_km_h.len() {
            let values: Vec<String> = m.columns().iter().map(|(_, v)| num(v[j])).collect();
            writeln!(
                w,
                "{name},{},{},{}",
                num(m.speeds_km_h[j]),
                num(m.excitation_frequencies_rad_s[j]),
                values.join(",")
            )?;
        }
    }
    Ok(())
}

fn print_table(w: &mut dyn Write, maps: &[(String, SpeedMap)]) -> std::io::Result<()> {
    for (name, m) in maps {
        let r = &m.road;
        writeln!(
            w,
            "\nmodel `{name}` on a sine road L_r = {} m, Y = {} m",
            r.wavelength_m, r.amplitude_m
        )?;
        let lo = m.speeds_km_h.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = m
            .speeds_km_h
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        for s in m
            .mode_speeds
            .iter()
            .filter(|s| (lo..=hi).contains(&s.speed_km_h))
        {
            writeln!(
                w,
                "  mode {} (ω = {:.3} rad/s) is excited at {:.1} km/h",
                s.mode_index + 1,
                s.natural_frequency_rad_s,
                s.speed_km_h
            )?;
        }
        // The speeds where each amplitude peaks.
        for (c, v) in m.columns() {
            let key = c.column();
            if let Some(j) = (0..v.len()).max_by(|&a, &b| v[a].total_cmp(&v[b])) {
                writeln!(
                    w,
                    "  {key:<24} largest {:>12.5e} at {:>6.1} km/h",
                    v[j], m.speeds_km_h[j]
                )?;
            }
        }
    }
    writeln!(w, "\n(the whole map: --json or --csv FILE)")
}
