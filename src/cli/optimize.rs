//! `wishbone optimize`: scene keys set free within bounds (`--free`), others
//! following them (`--link`), moved until the corner's exact kinematics meet
//! the targets (`--target`, `--weight`) or come as close as the bounds
//! allow; prints each target's value and residual, the keys and points
//! moved, the bounds that stop an unmet target, and writes the optimised
//! scene (`--out`). The optimiser is [`crate::optimize`]; docs/optimize.md.

use super::SceneArgs;
use super::output::{AtomicFile, print_json};
use crate::optimize::metric::{At, Sweep};
use crate::optimize::objective::{Problem, Request};
use crate::optimize::solve::{Bound, Outcome, Settings, optimize};
use crate::optimize::write;
use crate::scene::load::{EMBEDDED_NAME, THESIS_SCENE, parse};
use crate::sweep::link;
use anyhow::Context;
use clap::Args;
use serde_json::{Value, json};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `wishbone optimize`.
#[derive(Debug, Args)]
#[command(after_long_help = crate::optimize::metrics_help())]
pub struct OptimizeArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// A target: `METRIC[@AT]=VALUE[±TOL]` (`+-` for `±`), e.g. `camber_gain_deg_per_m=-20±0.2`, `toe_deg@-25:25mm=0` (repeatable; the metrics: --help).
    #[arg(
        long = "target",
        value_name = "METRIC[@AT]=VALUE[±TOL]",
        required = true,
        allow_hyphen_values = true
    )]
    target: Vec<String>,
    /// A key the optimiser may move, with its bounds: `KEY=MIN:MAX`, e.g. `hardpoints.tierod_inner_m.2=0.17:0.21` (repeatable).
    #[arg(
        long = "free",
        value_name = "KEY=MIN:MAX",
        required = true,
        allow_hyphen_values = true
    )]
    free: Vec<String>,
    /// A key that follows another: `KEY=SOURCE` keeps the scene's KEY − SOURCE, `KEY=SOURCE+OFFSET` sets it (repeatable), e.g. a pivot axis moved as a whole.
    #[arg(long = "link", value_name = "KEY=SOURCE[+OFFSET]")]
    link: Vec<String>,
    /// A target's weight in the cost: `METRIC[@AT]=W` (without @: every target of the metric; default 1).
    #[arg(long = "weight", value_name = "METRIC[@AT]=W")]
    weight: Vec<String>,
    /// The most objective evaluations.
    #[arg(long, default_value_t = 5000)]
    max_evaluations: usize,
    /// Write the optimised scene here (the scene file with the changed values, comments kept).
    #[arg(long, value_name = "FILE.toml")]
    out: Option<PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// Runs the command.
pub fn run(args: &OptimizeArgs) -> anyhow::Result<ExitCode> {
    super::analysis_args::count("--max-evaluations", args.max_evaluations, 10, 10_000_000)?;
    let (file, text) = match &args.scene.scene {
        Some(p) => (p.display().to_string(), std::fs::read_to_string(p).ok()),
        None => (EMBEDDED_NAME.to_string(), Some(THESIS_SCENE.to_string())),
    };
    let base = args.scene.load()?;
    super::loads::wishbone_scene(&base, "optimize")?;
    let text = text.expect("a scene that loaded was read");
    let problem = Problem::new(&Request {
        file: &file,
        text: &text,
        sets: &args.scene.set,
        targets: &args.target,
        weights: &args.weight,
        free: &args.free,
        links: &args.link,
    })
    .map_err(|e| anyhow::anyhow!("{file}: {e}"))?;
    let bar = progress_bar(args.max_evaluations as u64);
    let outcome = optimize(
        &problem,
        Settings {
            max_evaluations: args.max_evaluations,
        },
        &|n| bar.set_position(n as u64),
    )
    .map_err(|e| anyhow::anyhow!("{file}: {e}"))?;
    bar.finish_and_clear();
    if let Some(out) = &args.out {
        write_scene(args, &problem, &outcome, &text, out)?;
    }
    if args.json {
        let provenance = args.scene.provenance("optimize")?;
        print_json(&provenance.stamp(to_json(&problem, &outcome, args.out.as_ref())))?;
    } else {
        print_table(
            &mut std::io::stdout().lock(),
            &base.title,
            &problem,
            &outcome,
            args.out.as_ref(),
        )?;
    }
    Ok(ExitCode::SUCCESS)
}

/// A progress bar of evaluations on a terminal, hidden otherwise.
fn progress_bar(len: u64) -> indicatif::ProgressBar {
    super::output::progress_bar(len, "{bar:40} {pos} evaluations (at most {len}), {elapsed}")
}

/// Writes the optimised scene to `out`: the scene text with `--set` and the
/// optimum's values, read back and checked to give the reported readings
/// before it is written.
fn write_scene(
    args: &OptimizeArgs,
    problem: &Problem,
    outcome: &Outcome,
    text: &str,
    out: &std::path::Path,
) -> anyhow::Result<()> {
    let (sets, _) = problem
        .assignments(&outcome.best.x)
        .map_err(anyhow::Error::msg)?;
    let all: Vec<String> = args.scene.set.iter().cloned().chain(sets).collect();
    let mut header = vec![format!(
        "Optimised by `wishbone optimize` from {}:",
        problem.file
    )];
    for t in &problem.targets {
        header.push(format!("  --target {}", t.text));
    }
    for f in &problem.free {
        header.push(format!("  --free {}={}:{}", f.key, f.min, f.max));
    }
    for l in &problem.links {
        header.push(format!("  --link {}={}{:+}", l.key, l.source, l.offset()));
    }
    for s in &args.scene.set {
        header.push(format!("  --set {s}"));
    }
    let written = write::rewrite(text, &all, &header)
        .map_err(|e| anyhow::anyhow!("{}: cannot write the optimised scene: {e}", problem.file))?;
    // the file must give what is reported
    let name = out.display().to_string();
    let back = parse(&name, &written, &[])
        .map_err(|e| anyhow::anyhow!("the optimised scene does not read back: {e}"))?;
    let again = problem
        .evaluate_scene(&back, outcome.best.x.clone(), outcome.best.linked.clone())
        .map_err(|e| anyhow::anyhow!("the optimised scene does not read back: {e}"))?;
    anyhow::ensure!(
        again.readings == outcome.best.readings,
        "the optimised scene read back gives other values than the optimum (a bug)"
    );
    let mut f = AtomicFile::create(out)?;
    f.writer()
        .write_all(written.as_bytes())
        .with_context(|| format!("cannot write {}", out.display()))?;
    f.commit()
}

fn at_json(at: &At) -> Value {
    let sweep = |s: Sweep| match s {
        Sweep::Bump => "bump",
        Sweep::Roll => "roll",
        Sweep::Steer => "steer",
    };
    let unit = |s: Sweep, v: f64| match s {
        Sweep::Roll => v.to_degrees(),
        _ => v,
    };
    let suffix = |s: Sweep| match s {
        Sweep::Roll => "deg",
        _ => "m",
    };
    match *at {
        At::Design => Value::Null,
        At::Point(s, v) => json!({"sweep": sweep(s), format!("value_{}", suffix(s)): unit(s, v)}),
        At::Range(s, a, b) => json!({
            "sweep": sweep(s),
            format!("from_{}", suffix(s)): unit(s, a),
            format!("to_{}", suffix(s)): unit(s, b),
            "points": crate::optimize::metric::RANGE_POINTS,
        }),
    }
}

/// A point's scene key (`hardpoints.uca_front_m`) and coordinate of a free
/// or linked key `hardpoints.uca_front_m.2`.
fn point_of(key: &str) -> Option<(&str, usize)> {
    let (point, i) = key.rsplit_once('.')?;
    let i: usize = i.parse().ok()?;
    (point.starts_with("hardpoints.") && point.ends_with("_m") && i < 3).then_some((point, i))
}

/// Every moved key: (key, start, end, what it is), free keys first.
fn moved(problem: &Problem, outcome: &Outcome) -> Vec<(String, f64, f64, String)> {
    let mut out = Vec::new();
    for (i, f) in problem.free.iter().enumerate() {
        let bound = outcome.at_bound[i]
            .map(|b| format!("at its {} bound", b.as_str()))
            .unwrap_or_default();
        out.push((f.key.clone(), f.start, outcome.best.x[i], bound));
    }
    for (l, v) in problem.links.iter().zip(&outcome.best.linked) {
        let start = link::number_at(&problem.table, &l.key)
            .unwrap_or_else(|| v - moved_source(problem, outcome, &l.source));
        out.push((
            l.key.clone(),
            start,
            *v,
            format!("follows {}{:+}", l.source, l.offset()),
        ));
    }
    out
}

/// How far key `source` moved (0 for a key neither free nor linked).
fn moved_source(problem: &Problem, outcome: &Outcome, source: &str) -> f64 {
    if let Some(i) = problem.free.iter().position(|f| f.key == source) {
        return outcome.best.x[i] - problem.free[i].start;
    }
    if let Some(i) = problem.links.iter().position(|l| l.key == source) {
        return moved_source(problem, outcome, &problem.links[i].source);
    }
    0.0
}

/// The moved hardpoints: point key and its change (x, y, z), m.
fn moved_points(problem: &Problem, outcome: &Outcome) -> Vec<(String, [f64; 3])> {
    let mut out: Vec<(String, [f64; 3])> = Vec::new();
    for (key, start, end, _) in moved(problem, outcome) {
        if let Some((point, i)) = point_of(&key) {
            let d = match out.iter_mut().find(|(p, _)| p == point) {
                Some((_, d)) => d,
                None => {
                    out.push((point.to_string(), [0.0; 3]));
                    &mut out.last_mut().expect("just pushed").1
                }
            };
            d[i] = end - start;
        }
    }
    out
}

fn limit_text(problem: &Problem, outcome: &Outcome, j: usize) -> String {
    let keys = &outcome.limited_by[j];
    if outcome.unmoved[j] {
        return "none of the free keys moves it: free a key it depends on".into();
    }
    if keys.is_empty() {
        return "the best compromise: no bound stops it (the targets pull against each other, or the free keys cannot move it further)".into();
    }
    let names: Vec<String> = keys
        .iter()
        .map(|&i| {
            format!(
                "`{}` is at its {} bound",
                problem.free[i].key,
                outcome.at_bound[i].map_or("", Bound::as_str)
            )
        })
        .collect();
    format!("the best compromise; {}", names.join(", "))
}

fn to_json(problem: &Problem, outcome: &Outcome, out: Option<&PathBuf>) -> Value {
    let best = &outcome.best;
    let targets: Vec<Value> = problem
        .targets
        .iter()
        .enumerate()
        .map(|(j, t)| {
            let r = &best.readings[j];
            let s = &outcome.start.readings[j];
            json!({
                "target": t.text,
                "metric": t.ask.metric.name,
                "unit": t.ask.metric.unit,
                "at": at_json(&t.ask.at),
                "value": t.value,
                "tolerance": t.tolerance,
                "weight": t.weight,
                "start": s.value,
                "start_residual": s.residual,
                "achieved": r.value,
                "residual": r.residual,
                "values": r.values,
                "met": r.met,
                "limited_by": outcome.limited_by[j].iter().map(|&i| json!({
                    "key": problem.free[i].key,
                    "bound": outcome.at_bound[i].map(Bound::as_str),
                })).collect::<Vec<_>>(),
                "note": (!r.met).then(|| limit_text(problem, outcome, j)),
            })
        })
        .collect();
    let free: Vec<Value> = problem
        .free
        .iter()
        .enumerate()
        .map(|(i, f)| {
            json!({
                "key": f.key,
                "min": f.min,
                "max": f.max,
                "start": f.start,
                "value": best.x[i],
                "change": best.x[i] - f.start,
                "at_bound": outcome.at_bound[i].map(Bound::as_str),
            })
        })
        .collect();
    let linked: Vec<Value> = moved(problem, outcome)
        .into_iter()
        .skip(problem.free.len())
        .zip(&problem.links)
        .map(|((key, start, end, _), l)| {
            json!({
                "key": key,
                "follows": l.source,
                "offset": l.offset(),
                "start": start,
                "value": end,
                "change": end - start,
            })
        })
        .collect();
    let points: Vec<Value> = moved_points(problem, outcome)
        .into_iter()
        .map(|(p, d)| {
            json!({
                "point": p,
                "change_m": d,
                "distance_m": (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt(),
            })
        })
        .collect();
    json!({
        "scene": problem.file,
        "all_met": best.readings.iter().all(|r| r.met),
        "converged": outcome.converged,
        "evaluations": outcome.evaluations,
        "rounds": outcome.rounds,
        "start_cost": outcome.start.cost,
        "cost": best.cost,
        "targets": targets,
        "free": free,
        "linked": linked,
        "points": points,
        "out": out.map(|p| p.display().to_string()),
    })
}

/// Decimals to show a metric with: two more than its tolerance has.
fn decimals(tolerance: f64) -> usize {
    ((-tolerance.log10()).ceil() as i64 + 2).clamp(0, 12) as usize
}

fn print_table(
    w: &mut dyn Write,
    title: &str,
    problem: &Problem,
    outcome: &Outcome,
    out: Option<&PathBuf>,
) -> std::io::Result<()> {
    let best = &outcome.best;
    let met = best.readings.iter().filter(|r| r.met).count();
    writeln!(
        w,
        "{title}: {met} of {} targets met; free keys {}, linked {} ({} evaluations, {} rounds, {})",
        problem.targets.len(),
        problem.free.len(),
        problem.links.len(),
        outcome.evaluations,
        outcome.rounds,
        if outcome.converged {
            "converged"
        } else {
            "stopped at the evaluation budget"
        }
    )?;
    writeln!(w, "\nTargets (a range: its mean, and the RMS residual)")?;
    writeln!(
        w,
        "  {:<32} {:>12} {:>12} {:>12} {:>12} {:>10}  {:<5}",
        "target", "value", "start", "achieved", "residual", "TOL", "unit"
    )?;
    for (j, t) in problem.targets.iter().enumerate() {
        let (r, s) = (&best.readings[j], &outcome.start.readings[j]);
        let d = decimals(t.tolerance);
        writeln!(
            w,
            "  {:<32} {:>12.d$} {:>12.d$} {:>12.d$} {:>12.d$} {:>10}  {:<5} {}",
            t.name(),
            t.value,
            s.value,
            r.value,
            r.residual,
            t.tolerance,
            t.ask.metric.unit,
            if r.met { "met" } else { "NOT MET" }
        )?;
        if !r.met {
            writeln!(w, "    {}", limit_text(problem, outcome, j))?;
        }
    }
    writeln!(w, "\nMoved keys")?;
    for (key, start, end, note) in moved(problem, outcome) {
        let change = if key.ends_with("_m") || point_of(&key).is_some() {
            format!("{:+.3} mm", (end - start) * 1e3)
        } else {
            format!("{:+}", end - start)
        };
        writeln!(w, "  {key:<36} {start} → {end}  ({change})  {note}")?;
    }
    let points = moved_points(problem, outcome);
    if !points.is_empty() {
        writeln!(w, "\nMoved points, mm (x forward, y left, z up)")?;
        for (p, d) in points {
            let dist = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            writeln!(
                w,
                "  {p:<36} Δ ({:+.3}, {:+.3}, {:+.3})  |Δ| {:.3}",
                d[0] * 1e3,
                d[1] * 1e3,
                d[2] * 1e3,
                dist * 1e3
            )?;
        }
    }
    writeln!(
        w,
        "\ncost Σ W·(residual/TOL)²: {:.6e} at the start, {:.6e} at the optimum",
        outcome.start.cost, best.cost
    )?;
    if let Some(p) = out {
        writeln!(w, "optimised scene written to {}", p.display())?;
    }
    Ok(())
}
