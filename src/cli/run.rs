//! `wishbone run`, the main job: build the models, compute modes and loads,
//! run the analyses (frequency response, speed map, load sweep, damping,
//! comfort), simulate every model at every speed and stream it all to Rerun
//! as it steps. Sinks come from `rerun::clap::RerunArgs` (`--spawn`, `--save`,
//! `--connect`, `--stdout`); when none is given and no viewer is on PATH the
//! recording goes to `wishbone.rrd` instead.

use super::loads::wishbone_scene;
use super::SceneArgs;
use crate::analysis::suite::scene_analyses;
use crate::dynamics::observer::Fanout;
use crate::dynamics::{simulate, Observer, Sample};
use crate::scene::build::{road_input, solve_scene};
use crate::scene::WishboneScene;
use crate::vehicle::report::load_report;
use crate::viz::{self, RerunObserver};
use clap::Args;
use std::ops::ControlFlow;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// The recording written when no sink is given and no viewer is on PATH.
pub const FALLBACK_RRD: &str = "wishbone.rrd";

/// Arguments of `wishbone run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Pace the simulation to wall-clock time (for live demos).
    #[arg(long)]
    realtime: bool,
    /// Simulated seconds per wall-clock second with --realtime.
    #[arg(long, value_name = "F", default_value_t = 1.0, requires = "realtime")]
    speed_factor: f64,
    #[command(flatten)]
    rerun: Option<rerun::clap::RerunArgs>,
}

/// Sleeps until simulated time catches up with wall-clock time × factor.
struct Pacer {
    start: Instant,
    speed_factor: f64,
}

impl Observer for Pacer {
    fn observe(&mut self, s: &Sample) -> ControlFlow<()> {
        let due = Duration::from_secs_f64((s.t_s / self.speed_factor).max(0.0));
        if let Some(wait) = due.checked_sub(self.start.elapsed()) {
            std::thread::sleep(wait);
        }
        ControlFlow::Continue(())
    }
}

fn viewer_on_path() -> bool {
    let exe = if cfg!(windows) { "rerun.exe" } else { "rerun" };
    std::env::var_os("PATH").is_some_and(|p| std::env::split_paths(&p).any(|d| d.join(exe).is_file()))
}

/// Opens the stream: the sink flags, else spawn, else save [`FALLBACK_RRD`].
fn open(args: &RunArgs, blueprint: rerun::blueprint::Blueprint) -> anyhow::Result<(rerun::RecordingStream, rerun::clap::ServeGuard)> {
    match &args.rerun {
        Some(r) => r.init_with_blueprint("wishbone", blueprint),
        None if viewer_on_path() => Ok((rerun::RecordingStreamBuilder::new("wishbone").with_blueprint(blueprint).spawn()?, Default::default())),
        None => {
            eprintln!("no `rerun` viewer on PATH: saving {FALLBACK_RRD}; view it with `pip install rerun-sdk==0.36.3` and `rerun {FALLBACK_RRD}`");
            Ok((rerun::RecordingStreamBuilder::new("wishbone").with_blueprint(blueprint).save(PathBuf::from(FALLBACK_RRD))?, Default::default()))
        }
    }
}

/// Simulates every model at every speed, logging as it steps; returns frames logged.
fn simulate_all(rec: &rerun::RecordingStream, s: &WishboneScene, models: &[crate::scene::build::SolvedModel], args: &RunArgs) -> anyhow::Result<usize> {
    let spec = super::simulate::spec(&s.simulation);
    let mut frames = 0;
    for &v in &s.speeds_kmh {
        let road = road_input(&s.road, v);
        for (i, m) in models.iter().enumerate() {
            let mut logger = RerunObserver::new(rec, s, m, i, v, &road, args.realtime);
            let mut pacer = Pacer { start: Instant::now(), speed_factor: args.speed_factor };
            let mut observers: Vec<&mut dyn Observer> = vec![&mut logger];
            if args.realtime {
                observers.push(&mut pacer);
            }
            simulate(&m.model, &road, &spec, &mut Fanout(observers)).map_err(|e| anyhow::anyhow!("model `{}` at {v} km/h: {e}", m.model.name))?;
            frames += logger.finish()?;
        }
    }
    Ok(frames)
}

/// Runs the command.
pub fn run(args: &RunArgs) -> anyhow::Result<ExitCode> {
    let scene = args.scene.load()?;
    let s = wishbone_scene(&scene, "run")?;
    let models = solve_scene(&scene)?;
    let loads = load_report(&s.vehicle, &s.joints, &s.speeds_kmh);
    let names: Vec<&str> = models.iter().map(|m| m.model.name.as_str()).collect();
    let (rec, _serve_guard) = open(args, viz::blueprint(&s.speeds_kmh, &names))?;
    viz::log_setup(&rec, &scene.title, &s, &models, &loads)?;
    let analyses = scene_analyses(&s, &models).map_err(|e| anyhow::anyhow!("{}: analyses: {e}", scene.file))?;
    viz::log_analyses(&rec, &s, &models, &analyses)?;
    let frames = simulate_all(&rec, &s, &models, args)?;
    rec.flush_blocking()?;
    eprintln!("logged {} models × {} speeds, {frames} frames on `{}`", models.len(), s.speeds_kmh.len(), viz::paths::SIM_TIME);
    Ok(ExitCode::SUCCESS)
}

#[derive(clap::Parser)]
struct Defaults {
    #[command(flatten)]
    args: RunArgs,
}

impl RunArgs {
    /// The arguments of a bare `wishbone` (the embedded scene, default sinks).
    pub fn defaults() -> RunArgs {
        <Defaults as clap::Parser>::parse_from(["wishbone"]).args
    }
}
