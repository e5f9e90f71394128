//! `wishbone frf`: the frequency response of each model per unit road
//! amplitude, solved directly from (K + S − ω²M + iωC)X = r (thesis eq 3.40,
//! [`crate::analysis::frequency_response`]), on a log grid, with the natural
//! frequencies marked, and the Rayleigh damping curve ξ(ω) = a₁/(2ω) + a₂ω/2
//! (eq 3.37, [`crate::analysis::rayleigh_curve`]) on the same grid.

use super::SceneArgs;
use super::analysis_args::{MAX_POINTS, OutputArgs, band, count, num};
use crate::analysis::frequency_response::{
    FrequencyResponse, QuarterCarResponse, frequency_response, log_grid, quarter_car_response,
};
use crate::analysis::rayleigh_curve::{RayleighCurve, rayleigh_curve};
use crate::dynamics::Channel;
use crate::scene::build::SolvedModel;
use clap::Args;
use nalgebra::Complex;
use serde_json::{Map, Value, json};
use std::f64::consts::PI;
use std::io::Write;
use std::process::ExitCode;

/// Arguments of `wishbone frf`.
#[derive(Debug, Args)]
pub struct FrfArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Model (repeatable): rigid, fe, fe_loaded, multibody (with a `[multibody]` table). Default: all.
    #[arg(long = "model", value_name = "NAME")]
    models: Vec<String>,
    /// Lowest grid frequency, Hz.
    #[arg(long, default_value_t = crate::analysis::suite::FRF_F_MIN_HZ)]
    f_min_hz: f64,
    /// Highest grid frequency, Hz.
    #[arg(long, default_value_t = crate::analysis::suite::FRF_F_MAX_HZ)]
    f_max_hz: f64,
    /// Grid points, log-spaced, ends included.
    #[arg(long, default_value_t = crate::analysis::suite::FRF_POINTS)]
    points: usize,
    #[command(flatten)]
    out: OutputArgs,
}

/// The channels in output order (keys [`Channel::key`], units
/// [`Channel::unit_per_road_m`]).
const CHANNELS: [Channel; 5] = Channel::FREQUENCY_RESPONSE;

/// One model's results.
struct ModelFrf {
    solved: SolvedModel,
    response: FrequencyResponse,
    /// Natural frequencies inside the grid: (mode number from 1, ω rad/s, response there).
    resonances: Vec<(usize, f64, QuarterCarResponse)>,
    curve: RayleighCurve,
}

/// Runs the command.
pub fn run(args: &FrfArgs) -> anyhow::Result<ExitCode> {
    let (f_min, f_max) = band(args.f_min_hz, args.f_max_hz)?;
    let points = count("--points", args.points, 2, MAX_POINTS)?;
    let scene = args.scene.load()?;
    super::loads::wishbone_scene(&scene, "frf")?;
    let grid = log_grid(f_min, f_max, points)?;
    let omega_grid: Vec<f64> = grid.iter().map(|f| 2.0 * PI * f).collect();
    let mut results = Vec::new();
    for solved in super::json_multibody::linear_models(&scene, &args.models)? {
        let response = frequency_response(&solved.model, &grid)?;
        let mut resonances = Vec::new();
        for (i, &w) in solved.modes.omega_rad_s.iter().enumerate() {
            let f = w / (2.0 * PI);
            if (f_min..=f_max).contains(&f) {
                resonances.push((i + 1, w, quarter_car_response(&solved.model, w)?));
            }
        }
        let curve = rayleigh_curve(solved.model.damping, &omega_grid, &solved.modes.omega_rad_s);
        results.push(ModelFrf {
            solved,
            response,
            resonances,
            curve,
        });
    }
    args.out.emit(
        &args.scene.provenance("frf")?,
        |w| write_csv(w, &results),
        || to_json(f_min, f_max, &results),
        |w| print_table(w, &results),
    )?;
    Ok(ExitCode::SUCCESS)
}

/// The damping ratio shown at mode `mode` (from 1) of frequency `w`: the
/// Rayleigh ratio of eq 3.37 (the thesis' models), or for the multibody,
/// whose damping is its damper's and its tyre's, the diagonal modal estimate
/// of [`crate::model::Model::damping_ratio`] (`modes` gives the exact ξ
/// from the complex eigenvalues).
fn resonance_ratio(r: &ModelFrf, mode: usize, w: f64) -> f64 {
    let m = &r.solved.model;
    match m.kind {
        crate::model::ModelKind::Multibody => m.damping_ratio(w, &r.solved.modes.shape(mode - 1)),
        _ => m.damping.ratio_at(w),
    }
}

fn mag_phase(h: Complex<f64>) -> Value {
    json!({ "magnitude": h.norm(), "phase_rad": h.arg() })
}

fn to_json(f_min: f64, f_max: f64, results: &[ModelFrf]) -> Value {
    let models: Vec<Value> = results
        .iter()
        .map(|r| {
            let m = &r.solved.model;
            let mut channels = Map::new();
            for c in &r.response.channels {
                channels.insert(c.name.clone(), json!({ "unit": c.unit, "magnitude": c.magnitudes(), "phase_rad": c.phases_rad() }));
            }
            let resonances: Vec<Value> = r
                .resonances
                .iter()
                .map(|(mode, w, h)| {
                    let mut v = json!({ "mode": mode, "omega_rad_s": w, "frequency_hz": w / (2.0 * PI), "damping_ratio": resonance_ratio(r, *mode, *w) });
                    for c in CHANNELS {
                        v[c.key()] = mag_phase(h.value(c, *w));
                    }
                    v
                })
                .collect();
            let c = &r.curve;
            json!({
                "name": m.name,
                "kind": m.kind.as_str(),
                "natural_frequencies_rad_s": r.solved.modes.omega_rad_s,
                "natural_frequencies_hz": r.solved.modes.frequencies_hz(),
                "frequencies_hz": r.response.frequencies_hz,
                "channels": channels,
                "resonances": resonances,
                "damping_curve": {
                    "a1_per_s": c.damping.a1_per_s,
                    "a2_s": c.damping.a2_s,
                    "frequencies_rad_s": c.frequencies_rad_s,
                    "damping_ratios": c.damping_ratios,
                    "minimum_rad_s": c.minimum_frequency_rad_s,
                    "modes": c.modes.iter().map(|d| json!({ "mode": d.mode_index + 1, "omega_rad_s": d.natural_frequency_rad_s, "damping_ratio": d.damping_ratio })).collect::<Vec<_>>(),
                },
            })
        })
        .collect();
    json!({ "grid": { "f_min_hz": f_min, "f_max_hz": f_max, "points": results.first().map_or(0, |r| r.response.frequencies_hz.len()) }, "models": models })
}

/// Rows `model,point,frequency_hz,<channel>_magnitude,<channel>_phase_rad…,damping_ratio`;
/// `point` is `grid` or `mode_N` (a natural frequency inside the grid).
fn write_csv(w: &mut dyn Write, results: &[ModelFrf]) -> std::io::Result<()> {
    let mut header = vec!["model".to_string(), "point".into(), "frequency_hz".into()];
    for c in CHANNELS {
        header.push(format!("{}_magnitude", c.key()));
        header.push(format!("{}_phase_rad", c.key()));
    }
    header.push("damping_ratio".into());
    writeln!(w, "{}", header.join(","))?;
    for r in results {
        let m = &r.solved.model;
        let row = |w: &mut dyn Write, point: &str, f: f64, values: &[Complex<f64>]| {
            let mut line = format!("{},{point},{}", m.name, num(f));
            for h in values {
                line.push_str(&format!(",{},{}", num(h.norm()), num(h.arg())));
            }
            line.push_str(&format!(",{}", num(m.damping.ratio_at(2.0 * PI * f))));
            writeln!(w, "{line}")
        };
        for (j, &f) in r.response.frequencies_hz.iter().enumerate() {
            let values: Vec<Complex<f64>> =
                r.response.channels.iter().map(|c| c.values[j]).collect();
            row(w, "grid", f, &values)?;
        }
        for (mode, omega, h) in &r.resonances {
            let values: Vec<Complex<f64>> = CHANNELS.map(|c| h.value(c, *omega)).to_vec();
            row(w, &format!("mode_{mode}"), omega / (2.0 * PI), &values)?;
        }
    }
    Ok(())
}

fn print_table(w: &mut dyn Write, results: &[ModelFrf]) -> std::io::Result<()> {
    for r in results {
        let m = &r.solved.model;
        let g = &r.response.frequencies_hz;
        writeln!(
            w,
            "\nmodel `{}`: frequency response per metre of road, {} points {:.3}–{:.3} Hz",
            m.name,
            g.len(),
            g[0],
            g[g.len() - 1]
        )?;
        writeln!(
            w,
            "  {:>6} {:>10} {:>7}  {:>10} {:>10} {:>12} {:>10} {:>12}",
            "mode", "f (Hz)", "ξ", "|X_body|", "|X_wheel|", "|a_body|", "|defl|", "|F_tire| N/m"
        )?;
        for (mode, omega, h) in &r.resonances {
            writeln!(
                w,
                "  {:>6} {:>10.4} {:>7.4}  {:>10.4} {:>10.4} {:>12.4} {:>10.4} {:>12.1}",
                mode,
                omega / (2.0 * PI),
                resonance_ratio(r, *mode, *omega),
                h.body_displacement.norm(),
                h.wheel_displacement.norm(),
                h.body_acceleration.norm(),
                h.suspension_deflection.norm(),
                h.tire_force.norm()
            )?;
        }
        if let Some(w_min) = r.curve.minimum_frequency_rad_s {
            writeln!(
                w,
                "  Rayleigh ξ(ω) = a₁/(2ω) + a₂ω/2 is least, {:.4}, at {:.3} Hz",
                m.damping.ratio_at(w_min),
                w_min / (2.0 * PI)
            )?;
        }
    }
    writeln!(w, "\n(the whole curves: --json or --csv FILE)")
}
