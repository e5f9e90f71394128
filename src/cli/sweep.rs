//! `wishbone sweep`: a design study over numeric scene keys — a grid
//! (`--vary KEY=START:STOP:N`, repeatable) or a Latin hypercube (`--vary
//! KEY=START:STOP … --lhs N --seed S`) — each variant measured by the metric
//! groups of [`crate::sweep::metrics`], rows streamed in id order to CSV,
//! JSON lines or Parquet, one shard of it when asked (`--shard`, Slurm job
//! arrays, Kubernetes Indexed Jobs), the Pareto front marked, and with the
//! `viz` feature the carpet plot saved as a Rerun recording.

use super::SceneArgs;
use crate::analysis::ride_comfort::RoadClass;
use crate::scene::load::{EMBEDDED_NAME, THESIS_SCENE};
use crate::sweep::design::Design;
use crate::sweep::merge::merge;
use crate::sweep::output::SweepWriter;
use crate::sweep::plan::{Plan, SweepRequest};
use crate::sweep::shard::Shard;
use crate::sweep::spec::parse_axis;
use crate::sweep::table::Row;
use anyhow::Context;
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};

/// Arguments of `wishbone sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// A varied key: `KEY=START:STOP:N` (grid) or `KEY=START:STOP` with --lhs (repeatable).
    #[arg(long = "vary", value_name = "KEY=START:STOP[:N]", required = true)]
    vary: Vec<String>,
    /// A Latin hypercube of N variants instead of the grid.
    #[arg(long, value_name = "N")]
    lhs: Option<usize>,
    /// Seed of the Latin hypercube.
    #[arg(long, default_value_t = 0, requires = "lhs")]
    seed: u64,
    /// Metric groups, comma-separated: modes, ride, comfort, buckling, kinematics (default: all).
    /// `kinematics`: the design-point motion ratios, wheel, ride rate and frequency, camber gain,
    /// bump steer, roll-centre height, static camber, toe, caster, KPI, scrub radius, trail,
    /// anti-dive and roll camber; with an [anti_roll_bar] also the roll stiffness, the
    /// bar's motion ratios, the drop-link force at 1° and the roll gradient.
    #[arg(long, value_delimiter = ',', value_name = "LIST")]
    metrics: Option<Vec<String>>,
    /// ISO 8608 road class A–H of the comfort metrics (default: the scene's ISO 8608 road, else C).
    #[arg(long)]
    class: Option<String>,
    /// Log-spaced points of the comfort metrics' integral over 0.5–80 Hz (as `comfort --points`).
    #[arg(long, default_value_t = crate::analysis::suite::COMFORT_POINTS)]
    comfort_points: usize,
    /// Output file, .csv, .jsonl or .parquet (default: CSV on stdout).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Compute only shard I of N (I from 0).
    #[arg(long, value_name = "I/N")]
    shard: Option<String>,
    /// The number of shards when the index comes from JOB_COMPLETION_INDEX (Kubernetes Indexed Job).
    #[arg(long, value_name = "N")]
    shard_count: Option<u64>,
    /// Worker threads (default: every core).
    #[arg(long, value_name = "T")]
    threads: Option<usize>,
    /// A key that follows another: `KEY=SOURCE` keeps the scene's KEY − SOURCE, `KEY=SOURCE+OFFSET` sets it (repeatable), e.g. a pivot axis moved as a whole.
    #[arg(long = "link", value_name = "KEY=SOURCE[+OFFSET]")]
    link: Vec<String>,
    /// Mark the non-dominated variants of these metrics (minimised; `max:NAME` maximised).
    #[arg(long, value_delimiter = ',', value_name = "M,M")]
    pareto: Vec<String>,
    /// Save the carpet plot and one variant's time response to this Rerun recording.
    #[cfg(feature = "viz")]
    #[arg(long, value_name = "FILE.rrd")]
    save: Option<PathBuf>,
    /// The model of the carpet plot.
    #[cfg(feature = "viz")]
    #[arg(long, default_value = "rigid", requires = "save")]
    carpet_model: String,
    /// The varied key that colours the carpet (default: the first).
    #[cfg(feature = "viz")]
    #[arg(long, value_name = "KEY", requires = "save")]
    colour_by: Option<String>,
    /// The variant whose time response is saved (default: the first on the front, else 0).
    #[cfg(feature = "viz")]
    #[arg(long, value_name = "ID", requires = "save")]
    show_variant: Option<u64>,
}

fn request(args: &SweepArgs) -> anyhow::Result<SweepRequest> {
    let (file, text) = match &args.scene.scene {
        Some(p) => (
            p.display().to_string(),
            std::fs::read_to_string(p)
                .with_context(|| format!("{}: cannot read the scene file", p.display()))?,
        ),
        None => (EMBEDDED_NAME.to_string(), THESIS_SCENE.to_string()),
    };
    let axes = args
        .vary
        .iter()
        .map(|v| parse_axis(v, args.lhs.is_some()))
        .collect::<Result<Vec<_>, _>>()
        .map_err(anyhow::Error::msg)?;
    let design = match args.lhs {
        Some(n) => Design::lhs(axes, n, args.seed),
        None => Design::grid(axes),
    }
    .map_err(anyhow::Error::msg)?;
    let class = args
        .class
        .as_deref()
        .map(|c| {
            RoadClass::from_letter(c)
                .ok_or_else(|| anyhow::anyhow!("--class: must be one of A–H, got `{c}`"))
        })
        .transpose()?;
    Ok(SweepRequest {
        file,
        text,
        sets: args.scene.set.clone(),
        design,
        metrics: args.metrics.clone(),
        class,
        pareto: args.pareto.clone(),
        links: args
            .link
            .iter()
            .map(|l| crate::sweep::link::parse_link(l))
            .collect::<Result<Vec<_>, _>>()
            .map_err(anyhow::Error::msg)?,
        comfort_points: super::analysis_args::count(
            "--comfort-points",
            args.comfort_points,
            2,
            super::analysis_args::MAX_POINTS,
        )?,
        provenance: Some(args.scene.provenance("sweep")?),
    })
}

static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Ctrl-C stops the sweep after the chunk in flight; the output file is then
/// not written (its temporary file is removed).
fn install_ctrlc() {
    let _ = ctrlc::set_handler(|| {
        if INTERRUPTED.swap(true, Ordering::SeqCst) {
            std::process::exit(130);
        }
        eprintln!(
            "interrupted: stopping after the variants in flight (Ctrl-C again to quit at once)"
        );
    });
}

/// The error of an interrupted sweep (exit 130).
fn interrupted(done: u64, total: u64) -> anyhow::Error {
    let message = format!("interrupted after {done} of {total} variants: no output written");
    anyhow::Error::new(super::Interrupted).context(message)
}

/// Runs the command.
pub fn run(args: &SweepArgs) -> anyhow::Result<ExitCode> {
    let req = request(args)?;
    let shard = Shard::resolve(args.shard.as_deref(), args.shard_count, |k| {
        std::env::var(k).ok()
    })
    .map_err(anyhow::Error::msg)?;
    if let Some(t) = args.threads {
        anyhow::ensure!(
            (1..=1024).contains(&t),
            "--threads: must be a whole number in [1, 1024], got {t}"
        );
    }
    if let Some(p) = &args.out {
        crate::sweep::output::Format::of(p).map_err(|e| anyhow::anyhow!("--out: {e}"))?;
    }
    let plan = Plan::new(&req).map_err(anyhow::Error::msg)?;
    #[cfg(feature = "viz")]
    let mut carpet = match &args.save {
        Some(_) => Some(
            crate::sweep::carpet::CarpetSpec::new(
                &plan.header,
                &args.carpet_model,
                args.colour_by.as_deref(),
            )
            .map_err(anyhow::Error::msg)?,
        ),
        None => None,
    };
    #[cfg(feature = "viz")]
    if let Some(id) = args.show_variant {
        anyhow::ensure!(
            id < plan.header.variants,
            "--show-variant: {id} is not a variant id (the sweep has {})",
            plan.header.variants
        );
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.unwrap_or(0))
        .build()?;
    let ids = shard.ids(plan.header.variants);
    let bar = progress_bar(ids.end - ids.start);
    install_ctrlc();
    let total = ids.end - ids.start;
    let check = |r: &Row| -> anyhow::Result<()> {
        if INTERRUPTED.load(Ordering::SeqCst) {
            return Err(interrupted(r.id - ids.start, total));
        }
        Ok(())
    };
    let mut failures = 0u64;
    let mut observe = |r: &Row| {
        failures += u64::from(r.error.is_some());
        #[cfg(feature = "viz")]
        if let Some(c) = carpet.as_mut() {
            c.push(r);
        }
    };
    let mut on_front = None;
    if plan.header.pareto.is_empty() {
        let mut writer = SweepWriter::create(args.out.as_deref(), &plan.header)?;
        plan.run(
            ids.clone(),
            &pool,
            |r| {
                check(&r)?;
                observe(&r);
                writer.push(r)
            },
            |n| bar.inc(n),
        )?;
        writer.commit()?;
    } else {
        // First pass into a temporary file, then the front over all rows.
        let dir = tempfile::tempdir()?;
        let ext = args
            .out
            .as_deref()
            .and_then(|p| p.extension())
            .and_then(|e| e.to_str())
            .unwrap_or("csv");
        let first = dir.path().join(format!("rows.{ext}"));
        let mut writer = SweepWriter::create(Some(&first), &plan.header)?;
        plan.run(
            ids.clone(),
            &pool,
            |r| {
                check(&r)?;
                writer.push(r)
            },
            |n| bar.inc(n),
        )?;
        writer.commit()?;
        let merged = merge(&[first], args.out.as_deref(), false, &mut observe)?;
        on_front = Some(merged.on_front);
    }
    bar.finish_and_clear();
    let rows = ids.end - ids.start;
    let place = args
        .out
        .as_ref()
        .map_or("stdout".to_string(), |p| p.display().to_string());
    let mut summary = format!(
        "sweep {}: {rows} of {} variants (ids {}–{}) to {place}; {failures} failed",
        plan.header.sweep_hash,
        plan.header.variants,
        ids.start,
        ids.end.saturating_sub(1).max(ids.start)
    );
    if let Some(n) = on_front {
        summary.push_str(&format!("; {n} on the Pareto front"));
    }
    #[cfg(feature = "viz")]
    if let (Some(path), Some(c)) = (&args.save, carpet) {
        let carpet = c.finish();
        let shown = args
            .show_variant
            .or_else(|| carpet.points.iter().find(|p| p.pareto).map(|p| p.id))
            .unwrap_or(ids.start);
        let response = variant_response(&plan, shown, &args.carpet_model)?;
        crate::viz::sweep::save(path, &carpet, Some(&response))?;
        summary.push_str(&format!(
            "; carpet and variant {shown} saved to {}",
            path.display()
        ));
    }
    if args.out.is_some() {
        println!("{summary}");
    } else {
        eprintln!("{summary}");
    }
    Ok(ExitCode::SUCCESS)
}

/// A progress bar with ETA on a terminal, hidden otherwise.
fn progress_bar(len: u64) -> indicatif::ProgressBar {
    super::output::progress_bar(len, "{bar:40} {pos}/{len} variants, {per_sec:0}, ETA {eta}")
}

/// The time response of variant `id`'s `model` at the scene's first speed
/// on the scene's road, as `wishbone simulate` computes it.
#[cfg(feature = "viz")]
fn variant_response(
    plan: &Plan,
    id: u64,
    model: &str,
) -> anyhow::Result<crate::viz::sweep::VariantResponse> {
    use crate::dynamics::{ChannelSample, Channels, simulate};
    use crate::scene::build::{road_input, solve_scene};
    let scene = plan
        .scene(id)
        .map_err(|e| anyhow::anyhow!("--show-variant {id}: {e}"))?;
    let s = super::loads::wishbone_scene(&scene, "sweep")?;
    let solved = solve_scene(&scene)?;
    let m = solved
        .iter()
        .find(|m| m.model.name == model)
        .ok_or_else(|| anyhow::anyhow!("--carpet-model: no model `{model}`"))?;
    let outputs = m
        .model
        .outputs
        .clone()
        .expect("wishbone models have outputs");
    let speed_kmh = s.speeds_kmh[0];
    let mut channels = Channels::new(&outputs);
    let mut collect = |sample: &crate::dynamics::Sample| {
        channels.push(ChannelSample::new(&outputs, sample));
        std::ops::ControlFlow::Continue(())
    };
    simulate(
        &m.model,
        &road_input(&s.road, speed_kmh),
        // the duration `simulate` runs this road for (a bump or step road:
        // until the event has settled)
        &crate::scene::durations::run_spec(&s, &solved, speed_kmh),
        &mut collect,
    )?;
    Ok(crate::viz::sweep::VariantResponse {
        id,
        assignments: plan.assignments(id),
        model: model.into(),
        speed_kmh,
        channels,
    })
}
