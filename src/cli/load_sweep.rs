//! `wishbone load-sweep`: natural frequencies of the FE model as each load
//! case's link forces grow by a factor λ from 0 to the linear buckling factor
//! λ_cr of (K + λS₁)φ = 0 ([`crate::analysis::link_load_cases`],
//! [`crate::analysis::load_sweep`]), with the buckling mode and each link's
//! P/P_cr. A `frame` scene gives one case: its members' axial forces.

use super::SceneArgs;
use super::analysis_args::{MAX_POINTS, OutputArgs, count, num, positive};
use crate::analysis::link_load_cases::UnitLoadModel;
use crate::analysis::link_load_cases::{
    LoadCase, frame_unit_load_model, wishbone_load_cases, wishbone_unit_load_model,
};
use crate::analysis::load_sweep::{CaseSweep, SweepSettings, sweep_case};
use crate::analysis::load_sweep_lowest::sweep_case_shown;
use crate::linalg::DENSE_MAX_DOFS;
use crate::scene::{SceneError, SceneKind};
use clap::Args;
use serde_json::{Map, Value, json};
use std::io::Write;
use std::process::ExitCode;

/// Arguments of `wishbone load-sweep`.
#[derive(Debug, Args)]
pub struct LoadSweepArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Load case (repeatable): braking_level, downhill, cornering,
    /// downhill_braking, combined, fe_loaded (frame scenes: scene). Default: all.
    #[arg(long = "case", value_name = "NAME")]
    cases: Vec<String>,
    /// Load factors per case, evenly spaced in [0, λ_cr) (λ = 1 is added).
    #[arg(long, default_value_t = crate::analysis::suite::SWEEP.points)]
    points: usize,
    /// Where to stop a case whose links are all in tension (it never buckles).
    #[arg(long, default_value_t = crate::analysis::suite::SWEEP.stable_max_load_factor)]
    stable_max_load_factor: f64,
    /// Keep only the lowest N natural frequencies per load factor (default:
    /// all). On a model of more than 64 coordinates (a fine mesh) this takes
    /// the lowest-modes solvers (subspace iteration, Lanczos for λ_cr), which
    /// are hundreds of times faster than the full dense sweep.
    #[arg(long, value_name = "N")]
    modes: Option<usize>,
    #[command(flatten)]
    out: OutputArgs,
}

/// Runs the command.
pub fn run(args: &LoadSweepArgs) -> anyhow::Result<ExitCode> {
    let settings = SweepSettings {
        points: count("--points", args.points, 1, MAX_POINTS)?,
        stable_max_load_factor: positive("--stable-max-load-factor", args.stable_max_load_factor)?,
    };
    let scene = args.scene.load()?;
    let error = |key: &str, problem: String| SceneError {
        file: scene.file.clone(),
        key: key.into(),
        problem,
    };
    let (model_name, model, cases) = match &scene.kind {
        SceneKind::DoubleWishbone(s) => (
            crate::model_id::ModelId::Fe.name().to_string(),
            wishbone_unit_load_model(s).map_err(|e| error("links", e.to_string()))?,
            wishbone_load_cases(s),
        ),
        SceneKind::Frame(f) => {
            let (model, case) =
                frame_unit_load_model(f).map_err(|e| error("elements", e.to_string()))?;
            (f.model_name.clone(), model, vec![case])
        }
    };
    let names: Vec<&str> = cases.iter().map(|c| c.name.as_str()).collect();
    for c in &args.cases {
        anyhow::ensure!(
            names.contains(&c.as_str()),
            "--case: unknown load case `{c}`: expected one of {}",
            dedup(&names).join(", ")
        );
    }
    let chosen: Vec<&LoadCase> = cases
        .iter()
        .filter(|c| args.cases.is_empty() || args.cases.contains(&c.name))
        .collect();
    let dofs = model.mass.nrows();
    let modes = args
        .modes
        .map(|n| count("--modes", n, 1, dofs))
        .transpose()?;
    if modes.is_none() && dofs > DENSE_MAX_DOFS && !args.scene.quiet {
        eprintln!(
            "note: model `{model_name}` has {dofs} coordinates: the full sweep solves all {dofs} \
             frequencies at every load factor; `--modes N` keeps the lowest N, much faster"
        );
    }
    let sweeps = chosen
        .iter()
        .map(|c| sweep(&model, c, settings, modes))
        .collect::<Result<Vec<_>, _>>()?;
    let labels = &model.dof_labels;
    args.out.emit(
        &args.scene.provenance("load-sweep")?,
        |w| write_csv(w, &sweeps),
        || to_json(&model_name, labels, &sweeps),
        |w| print_table(w, &model_name, &sweeps),
    )?;
    Ok(ExitCode::SUCCESS)
}

/// One case's sweep: every frequency (dense), or the lowest `modes` ones
/// (the lowest-modes solvers on a model of more than [`DENSE_MAX_DOFS`]
/// coordinates, the dense rows cut to `modes` on a smaller one).
fn sweep(
    model: &UnitLoadModel,
    case: &LoadCase,
    settings: SweepSettings,
    modes: Option<usize>,
) -> Result<CaseSweep, crate::analysis::AnalysisError> {
    let Some(n) = modes else {
        return sweep_case(model, case, settings);
    };
    let mut s = sweep_case_shown(model, case, settings, n)?;
    for row in s
        .natural_frequencies_rad_s
        .iter_mut()
        .chain(s.omega_squared_rad2_per_s2.iter_mut())
    {
        row.truncate(n);
    }
    Ok(s)
}

fn dedup<'a>(names: &[&'a str]) -> Vec<&'a str> {
    let mut out: Vec<&str> = Vec::new();
    for n in names {
        if !out.contains(n) {
            out.push(n);
        }
    }
    out
}

fn to_json(model: &str, labels: &[String], sweeps: &[CaseSweep]) -> Value {
    let cases: Vec<Value> = sweeps
        .iter()
        .map(|s| {
            let c = &s.case;
            let forces: Map<String, Value> = c.link_forces_n.iter().map(|(n, p)| (n.clone(), json!(p))).collect();
            let mode = s.buckling.as_ref().map(|b| labels.iter().cloned().zip(b.mode_shape.iter().map(|v| json!(v))).collect::<Map<_, _>>());
            json!({
                "name": c.name,
                "speed_kmh": c.speed_kmh,
                "wheel_load_n": c.wheel_load.map(|w| json!({ "vertical": w.vertical_n, "lateral": w.lateral_n })),
                "link_axial_forces_n": forces,
                "buckling_load_factor": s.buckling.as_ref().map(|b| b.load_factor),
                "buckling_mode": mode,
                "links": s.links.iter().map(|l| json!({
                    "name": l.name,
                    "axial_force_n": l.axial_force_n,
                    "critical_axial_force_n": l.critical_axial_force_n,
                    "load_ratio": l.load_ratio,
                    "length_m": l.length_m,
                    "euler_load_n": l.euler_load_n,
                    "euler_ratio": l.euler_ratio,
                })).collect::<Vec<_>>(),
                "unit_load_index": s.unit_load_index,
                "load_factors": s.load_factors,
                "natural_frequencies_rad_s": s.natural_frequencies_rad_s,
                "omega_squared_rad2_s2": s.omega_squared_rad2_per_s2,
            })
        })
        .collect();
    json!({ "model": model, "dof_labels": labels, "cases": cases })
}

/// Rows `case,speed_kmh,load_factor,mode,omega_rad_s,omega_squared_rad2_s2`.
fn write_csv(w: &mut dyn Write, sweeps: &[CaseSweep]) -> std::io::Result<()> {
    writeln!(
        w,
        "case,speed_kmh,load_factor,mode,omega_rad_s,omega_squared_rad2_s2"
    )?;
    for s in sweeps {
        let speed = s.case.speed_kmh.map(num).unwrap_or_default();
        for (l, row) in s.load_factors.iter().zip(&s.natural_frequencies_rad_s) {
            for (i, w_rad) in row.iter().enumerate() {
                writeln!(
                    w,
                    "{},{speed},{},{},{},{}",
                    s.case.name,
                    num(*l),
                    i + 1,
                    num(*w_rad),
                    num(w_rad * w_rad)
                )?;
            }
        }
    }
    Ok(())
}

fn print_table(w: &mut dyn Write, model: &str, sweeps: &[CaseSweep]) -> std::io::Result<()> {
    writeln!(
        w,
        "Load sweep of model `{model}`: (K + λS₁ − ω²M)φ = 0 up to λ_cr of (K + λS₁)φ = 0"
    )?;
    writeln!(
        w,
        "  {:<17} {:>6} {:>10} {:>10} {:>11} {:>10} {:>10} {:>10}",
        "case", "km/h", "P_upper N", "P_lower N", "λ_cr", "P/P_cr", "ω₁(0)", "ω₁(1)"
    )?;
    for s in sweeps {
        let p = |i: usize| {
            s.case
                .link_forces_n
                .get(i)
                .map(|f| format!("{:.1}", f.1))
                .unwrap_or_default()
        };
        let lambda = s
            .buckling
            .as_ref()
            .map(|b| format!("{:.3}", b.load_factor))
            .unwrap_or_else(|| "none".into());
        let ratio = s
            .links
            .first()
            .map(|l| format!("{:.5}", l.load_ratio))
            .unwrap_or_default();
        let w1 = |i: Option<usize>| {
            i.and_then(|i| s.natural_frequencies_rad_s[i].first())
                .map(|w| format!("{w:.4}"))
                .unwrap_or_else(|| "—".into())
        };
        let speed = s
            .case
            .speed_kmh
            .map(|v| format!("{v}"))
            .unwrap_or_else(|| "—".into());
        writeln!(
            w,
            "  {:<17} {:>6} {:>10} {:>10} {:>11} {:>10} {:>10} {:>10}",
            s.case.name,
            speed,
            p(0),
            p(1),
            lambda,
            ratio,
            w1(Some(0)),
            w1(s.unit_load_index)
        )?;
    }
    writeln!(
        w,
        "  (P/P_cr = 1/λ_cr for every link; each link's own Euler ratio and the ω(λ) curves: --json or --csv FILE)"
    )
}
