//! `wishbone comfort`: ride comfort on an ISO 8608 random road, computed
//! spectrally — a_w² = ∫|W_k|²|H_acc|²G df (ISO 2631-1:1997 clause 6.1 with
//! the W_k weighting of Annex A; road PSD of ISO 8608) — and the ISO 2631-1
//! Annex C comfort band(s), per model ([`crate::analysis::ride_comfort`]).

use super::SceneArgs;
use super::analysis_args::{MAX_POINTS, OutputArgs, band, count, num, speed_in_range};
use crate::analysis::frequency_response::log_grid;
use crate::analysis::ride_comfort::{RideComfort, RoadClass, ride_comfort_of_model};
use crate::dynamics::road::RoadProfile;
use clap::Args;
use serde_json::{Value, json};
use std::io::Write;
use std::process::ExitCode;

/// Arguments of `wishbone comfort`.
#[derive(Debug, Args)]
pub struct ComfortArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Model (repeatable): rigid, fe, fe_loaded, multibody (with a `[multibody]` table). Default: all.
    #[arg(long = "model", value_name = "NAME")]
    models: Vec<String>,
    /// ISO 8608 road class A–H (default: the scene's ISO 8608 road, else C).
    #[arg(long)]
    class: Option<String>,
    /// Vehicle speed, km/h (default: the scene's first speed).
    #[arg(long)]
    speed_kmh: Option<f64>,
    /// Lowest frequency of the integral, Hz (ISO 2631-1: 0.5).
    #[arg(long, default_value_t = crate::analysis::suite::COMFORT_F_MIN_HZ)]
    f_min_hz: f64,
    /// Highest frequency of the integral, Hz (ISO 2631-1: 80).
    #[arg(long, default_value_t = crate::analysis::suite::COMFORT_F_MAX_HZ)]
    f_max_hz: f64,
    /// Log-spaced points of the integral.
    #[arg(long, default_value_t = crate::analysis::suite::COMFORT_POINTS)]
    points: usize,
    #[command(flatten)]
    out: OutputArgs,
}

/// Runs the command.
pub fn run(args: &ComfortArgs) -> anyhow::Result<ExitCode> {
    let (f_min, f_max) = band(args.f_min_hz, args.f_max_hz)?;
    let points = count("--points", args.points, 2, MAX_POINTS)?;
    let scene = args.scene.load()?;
    let s = super::loads::wishbone_scene(&scene, "comfort")?;
    let class = match (&args.class, &s.road) {
        (Some(letter), _) => RoadClass::from_letter(letter)
            .ok_or_else(|| anyhow::anyhow!("--class: must be one of A–H, got `{letter}`"))?,
        (None, RoadProfile::Random(r)) => r.class,
        (None, _) => RoadClass::C,
    };
    let speed_kmh = match args.speed_kmh {
        Some(v) => speed_in_range("--speed-kmh", v)?,
        None => s.speeds_kmh[0],
    };
    let grid = log_grid(f_min, f_max, points)?;
    let mut results = Vec::new();
    for m in super::json_multibody::linear_models(&scene, &args.models)? {
        results.push((
            m.model.name.clone(),
            ride_comfort_of_model(&m.model, class, speed_kmh / 3.6, &grid)?,
        ));
    }
    args.out.emit(
        &args.scene.provenance("comfort")?,
        |w| write_csv(w, &results),
        || to_json(class, speed_kmh, f_min, f_max, &results),
        |w| print_table(w, class, speed_kmh, &results),
    )?;
    Ok(ExitCode::SUCCESS)
}

fn bands(r: &RideComfort) -> Vec<&'static str> {
    r.comfort_bands.iter().map(|b| b.label()).collect()
}

fn to_json(
    class: RoadClass,
    speed_kmh: f64,
    f_min: f64,
    f_max: f64,
    results: &[(String, RideComfort)],
) -> Value {
    let models: Vec<Value> = results
        .iter()
        .map(|(name, r)| {
            json!({
                "name": name,
                "weighted_rms_m_s2": r.weighted_rms_m_per_s2,
                "unweighted_rms_m_s2": r.unweighted_rms_m_per_s2,
                "comfort_bands": bands(r),
                "frequencies_hz": r.frequencies_hz,
                "weighted_psd_m2_s4_per_hz": r.weighted_psd_m2_per_s4_per_hz,
            })
        })
        .collect();
    json!({
        "road_class": format!("{class:?}"),
        "reference_psd_m3": class.reference_psd_m3(),
        "speed_kmh": speed_kmh,
        "grid": { "f_min_hz": f_min, "f_max_hz": f_max, "points": results.first().map_or(0, |r| r.1.frequencies_hz.len()) },
        "models": models,
    })
}

fn write_csv(w: &mut dyn Write, results: &[(String, RideComfort)]) -> std::io::Result<()> {
    writeln!(w, "model,frequency_hz,weighted_psd_m2_s4_per_hz")?;
    for (name, r) in results {
        for (f, g) in r
            .frequencies_hz
            .iter()
            .zip(&r.weighted_psd_m2_per_s4_per_hz)
        {
            writeln!(w, "{name},{},{}", num(*f), num(*g))?;
        }
    }
    Ok(())
}

fn print_table(
    w: &mut dyn Write,
    class: RoadClass,
    speed_kmh: f64,
    results: &[(String, RideComfort)],
) -> std::io::Result<()> {
    writeln!(
        w,
        "Ride comfort on an ISO 8608 class {class:?} road at {speed_kmh} km/h (W_k, ISO 2631-1)"
    )?;
    writeln!(
        w,
        "  {:<10} {:>12} {:>14}  comfort (Annex C)",
        "model", "a_w m/s²", "unweighted"
    )?;
    for (name, r) in results {
        writeln!(
            w,
            "  {:<10} {:>12.4} {:>14.4}  {}",
            name,
            r.weighted_rms_m_per_s2,
            r.unweighted_rms_m_per_s2,
            bands(r).join(" / ")
        )?;
    }
    Ok(())
}
