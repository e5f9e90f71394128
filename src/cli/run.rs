//! `wishbone run`, the main job: build the models, compute modes and loads,
//! run the analyses (frequency response, speed map, load sweep, damping,
//! comfort), simulate every model at every speed and stream it all to Rerun
//! as it steps. Sinks ([`super::sinks`]): `--spawn`, `--save`, `--connect`,
//! `--stdout`, combinable; when none is given and no viewer is on PATH the
//! recording goes to `wishbone.rrd` instead.
//!
//! The sinks are checked before any simulation work. A run ends with exit
//! 0 when complete, 2 on an error (no `--save` file is left), 130 on Ctrl-C
//! and 3 when the viewer went away; in the last two the `--save` file is
//! finalised and holds everything simulated until then.

use super::SceneArgs;
use super::loads::wishbone_scene;
use super::sinks::{self, SinkArgs, StopCheck, StopReason};
use crate::analysis::suite::scene_analyses;
use crate::dynamics::observer::Fanout;
use crate::dynamics::{Observer, Sample, simulate};
use crate::scene::WishboneScene;
use crate::scene::build::{SolvedModel, road_input};
use crate::vehicle::report::{LoadReport, load_report};
use crate::viz::{self, RerunObserver};
use clap::Args;
use std::ops::ControlFlow;
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// Exit status of a run stopped because the viewer or server went away.
pub const EXIT_VIEWER_LOST: u8 = 3;
/// Exit status of a run stopped by Ctrl-C.
pub const EXIT_INTERRUPTED: u8 = 130;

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
    /// The tab the recording opens on, on that tab's own timeline: time,
    /// modes, analyses (its figures), frf, speed-map, load-sweep, comfort,
    /// kinematics or table.
    #[arg(long, value_name = "TAB", value_parser = crate::viz::tabs::Tab::parse)]
    open_tab: Option<crate::viz::tabs::Tab>,
    #[command(flatten)]
    sinks: SinkArgs,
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

/// Simulates every model at every speed, logging as it steps, until done or
/// `stop` says so; returns the frames logged.
fn simulate_all(
    rec: &rerun::RecordingStream,
    s: &WishboneScene,
    models: &[crate::scene::build::SolvedModel],
    args: &RunArgs,
    stop: &mut StopCheck,
) -> anyhow::Result<usize> {
    let mut frames = 0;
    for &v in &s.speeds_kmh {
        let road = road_input(&s.road, v);
        for (i, m) in models.iter().enumerate() {
            if stop.reason().is_some() {
                return Ok(frames);
            }
            let spec = crate::scene::durations::run_spec(s, models, v);
            let mut logger = RerunObserver::new(rec, s, m, i, v, &road, args.realtime);
            let mut pacer = Pacer {
                start: Instant::now(),
                speed_factor: args.speed_factor,
            };
            let mut observers: Vec<&mut dyn Observer> = vec![&mut *stop, &mut logger];
            if args.realtime {
                observers.push(&mut pacer);
            }
            simulate(&m.model, &road, &spec, &mut Fanout(observers))
                .map_err(|e| anyhow::anyhow!("model `{}` at {v} km/h: {e}", m.model.name))?;
            // What was simulated is sent even when stopped early.
            frames += logger.finish()?;
        }
    }
    Ok(frames)
}

/// Logs what is known before the simulation: geometry, table, modes, analyses.
fn log_before_simulation(
    rec: &rerun::RecordingStream,
    file: &str,
    title: &str,
    s: &WishboneScene,
    models: &[SolvedModel],
    loads: &LoadReport,
) -> anyhow::Result<()> {
    viz::log_setup(rec, title, s, models, loads)?;
    let analyses =
        scene_analyses(s, models).map_err(|e| anyhow::anyhow!("{file}: analyses: {e}"))?;
    viz::log_analyses(rec, s, models, &analyses)?;
    viz::log_kinematics(rec, s)?;
    Ok(())
}

/// Runs the command.
pub fn run(args: &RunArgs) -> anyhow::Result<ExitCode> {
    sinks::install_ctrlc();
    let scene = args.scene.load_showing_loads()?;
    let s = wishbone_scene(&scene, "run")?;
    // Before any simulation work: a bad --save path or an absent viewer fails here.
    let mut sinks = args.sinks.open()?;
    let (models, failed) = super::partial::solve(&scene, &[])?;
    let loads = load_report(&s.vehicle, &s.joints, &s.speeds_kmh);
    let layout = match args.open_tab {
        Some(tab) => tab.layout(&s, &models),
        None => viz::blueprint::layout_for(&s, &models, Default::default()),
    };
    let rec = sinks.stream("wishbone", &layout)?;
    let mut stop = sinks.stop_check();
    let result = log_before_simulation(&rec, &scene.file, &scene.title, &s, &models, &loads)
        .and_then(|()| simulate_all(&rec, &s, &models, args, &mut stop));
    let flushed = rec.flush_blocking();
    // Dropping the last handle finalises the file sink (writes the footer).
    drop(rec);
    let reason = stop.reason();
    // On an error the pending --save file is dropped, which removes it.
    let frames = result?;
    if reason != Some(StopReason::ViewerLost) {
        flushed?;
    }
    let saved = sinks.save.take().map(|f| f.commit()).transpose()?;
    let saved = saved
        .map(|p| format!("; saved {}", p.display()))
        .unwrap_or_default();
    let logged = format!("{frames} frames on `{}`{saved}", viz::paths::SIM_TIME);
    Ok(match reason {
        None => {
            eprintln!(
                "logged {} models × {} speeds, {logged}",
                models.len(),
                s.speeds_kmh.len()
            );
            super::partial::finish(&failed)
        }
        Some(StopReason::Interrupted) => {
            eprintln!("interrupted: stopped after {logged}");
            ExitCode::from(EXIT_INTERRUPTED)
        }
        Some(StopReason::ViewerLost) => {
            eprintln!(
                "the viewer at {} went away: stopped after {logged}",
                sinks.live.as_deref().unwrap_or("?")
            );
            ExitCode::from(EXIT_VIEWER_LOST)
        }
    })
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

    /// `wishbone run SCENE --save FILE --open-tab TAB`, as `snapshot` runs it.
    pub fn saving(scene: SceneArgs, file: &std::path::Path, tab: crate::viz::tabs::Tab) -> RunArgs {
        RunArgs {
            scene,
            open_tab: Some(tab),
            sinks: SinkArgs::save_only(file),
            ..RunArgs::defaults()
        }
    }
}
