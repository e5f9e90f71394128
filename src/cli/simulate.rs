//! `wishbone simulate`: the time response of each model at each speed over
//! the scene's road (thesis §3.5.2, §§4.2.2, 4.3.2, 4.4.2), with a summary
//! table or JSON, and optionally every output step as CSV.

use super::SceneArgs;
use super::output::{AtomicFile, print_json};
use super::steady::{self, SUMMARY_KEYS, SteadyState};
use crate::dynamics::Channel;
use crate::dynamics::channels::{ChannelSample, FIXED_CHANNEL_NAMES, link_column};
use crate::dynamics::observer::{Fanout, Observer, Sample};
use crate::dynamics::response::{ResponseSummary, run_response};
use crate::model_id::ModelId;
use crate::scene::WishboneScene;
use crate::scene::build::{MULTIBODY, SolvedModel, road_input};
use crate::scene::build_suspension::static_wheel_load_n;
use anyhow::Context;
use clap::Args;
use serde_json::{Value, json};
use std::io::Write;
use std::ops::ControlFlow;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `wishbone simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Model to run (repeatable): rigid, fe, fe_loaded, multibody (with a `[multibody]` table). Default: all.
    #[arg(long = "model", value_name = "NAME")]
    models: Vec<String>,
    /// Vehicle speed, km/h (repeatable). Default: the scene's `vehicle.speeds_kmh`.
    #[arg(long = "speed-kmh", value_name = "V", allow_negative_numbers = true)]
    speeds_kmh: Vec<f64>,
    /// Simulated time, s (the scene's `simulation.duration_s`).
    #[arg(long, allow_negative_numbers = true)]
    duration_s: Option<f64>,
    /// Output samples per second (the scene's `simulation.output_hz`).
    #[arg(long, allow_negative_numbers = true)]
    output_hz: Option<f64>,
    /// Integrator: exact, rk45 or newmark (the scene's `simulation.integrator`).
    #[arg(long)]
    integrator: Option<String>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Write every output step of every run to this CSV file.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
}

/// The scene overrides the command-line flags stand for, so that they are
/// validated exactly like the scene keys.
fn overrides(args: &SimulateArgs) -> Vec<String> {
    let mut set = Vec::new();
    if let Some(d) = args.duration_s {
        set.push(format!("simulation.duration_s={}", toml_float(d)));
    }
    if let Some(f) = args.output_hz {
        set.push(format!("simulation.output_hz={}", toml_float(f)));
    }
    if let Some(i) = &args.integrator {
        set.push(format!(
            "simulation.integrator={}",
            toml::Value::String(i.clone())
        ));
    }
    if !args.speeds_kmh.is_empty() {
        let list: Vec<String> = args.speeds_kmh.iter().map(|&v| toml_float(v)).collect();
        set.push(format!("vehicle.speeds_kmh=[{}]", list.join(", ")));
    }
    set
}

/// `v` as a TOML float (`nan`, `inf` and `-inf` included), so that a flag
/// reaches validation with its value rather than failing as a string.
fn toml_float(v: f64) -> String {
    match v {
        v if v.is_nan() => "nan".into(),
        v if v.is_infinite() => {
            if v > 0.0 {
                "inf".into()
            } else {
                "-inf".into()
            }
        }
        v => format!("{v:?}"),
    }
}

/// The models named by `wanted` (all when empty), or an error naming the unknown one.
pub fn select_models(
    file: &str,
    models: Vec<SolvedModel>,
    wanted: &[String],
) -> anyhow::Result<Vec<SolvedModel>> {
    for w in wanted {
        anyhow::ensure!(
            ModelId::from_name(w).is_some() || w == MULTIBODY,
            "{file}: --model: unknown model `{w}`: expected one of {}, {MULTIBODY}",
            ModelId::names()
        );
    }
    Ok(models
        .into_iter()
        .filter(|m| wanted.is_empty() || wanted.contains(&m.model.name))
        .collect())
}

/// Runs the command.
pub fn run(args: &SimulateArgs) -> anyhow::Result<ExitCode> {
    let mut scene_args = args.scene.clone();
    scene_args.flags = overrides(args);
    let scene = scene_args.load()?;
    let s = super::loads::wishbone_scene(&scene, "simulate")?;
    select_models(&scene.file, Vec::new(), &args.models)?;
    let multibody = super::json_multibody::solve_wanted(&scene, &args.models)?;
    let (models, failed) = super::partial::solve(&scene, &args.models)?;
    let provenance = scene_args.provenance("simulate")?;
    let mut csv = args.csv.as_deref().map(AtomicFile::create).transpose()?;
    if let Some(file) = csv.as_mut() {
        provenance.write_csv_lines(file.writer())?;
        write_csv_header(file.writer(), multibody.is_some())?;
    }
    let spec = s.simulation.spec();
    let duration = |speed| crate::scene::durations::run_duration_s(&s, &models, speed);
    let total: u64 = s
        .speeds_kmh
        .iter()
        .map(|&v| (duration(v) * spec.output_hz) as u64 + 1)
        .sum::<u64>()
        * models.len() as u64;
    let progress = Progress::new(total);
    progress.bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} steps {msg}")
            .expect("valid template"),
    );
    let mut runs = Vec::new();
    for m in &models {
        for &speed in &s.speeds_kmh {
            progress
                .bar
                .set_message(format!("{} at {speed} km/h", m.model.name));
            let road = road_input(&s.road, speed);
            let mut sink = RunSink {
                csv: csv.as_mut().map(|f| f.writer()),
                model: m,
                speed_kmh: speed,
                progress: &progress,
                error: None,
            };
            let run_spec = crate::scene::durations::run_spec(&s, &models, speed);
            let static_load =
                static_wheel_load_n(&m.model, s.vehicle.gravity_m_s2).unwrap_or(f64::NAN);
            let mut check = steady::settling_check(&m.model, &road, run_spec.duration_s);
            let mut observers: Vec<&mut dyn Observer> = vec![&mut sink];
            observers.extend(check.as_mut().map(|c| c as &mut dyn Observer));
            let summary = run_response(
                &m.model,
                &road,
                &run_spec,
                static_load,
                &mut Fanout(observers),
            )
            .with_context(|| {
                format!(
                    "{}: simulation: simulating `{}` at {speed} km/h",
                    scene.file, m.model.name
                )
            })?;
            if let Some(e) = sink.error {
                return Err(e).context("writing the CSV file");
            }
            let steady =
                steady::steady_state(&m.model, &s.road, summary.excitation_rad_s, check.as_ref());
            let integrator = spec.integrator.resolve(&m.model).as_str();
            runs.push((
                m.model.name.clone(),
                speed,
                integrator,
                run_spec.duration_s,
                summary,
                steady,
            ));
        }
    }
    progress.bar.finish_and_clear();
    let mut multibody_runs = Vec::new();
    if let Some(mb) = &multibody {
        for &speed in &s.speeds_kmh {
            let r = super::simulate_multibody::run(&s, mb, speed);
            if let Some(file) = csv.as_mut() {
                super::simulate_multibody::write_csv(file.writer(), &r, LINK_COLUMNS.len())
                    .context("writing the CSV file")?;
            }
            multibody_runs.push(r);
        }
    }
    if let Some(file) = csv {
        file.commit()?;
    }
    if args.json {
        let mut list: Vec<Value> = runs
            .iter()
            .map(|(m, v, i, d, r, st)| run_json(m, *v, i, *d, r, &s, st.as_ref()))
            .collect();
        list.extend(
            multibody_runs
                .iter()
                .map(super::simulate_multibody::run_json),
        );
        print_json(&provenance.stamp(json!({ "runs": list })))?;
    } else {
        let out = &mut std::io::stdout().lock();
        if !runs.is_empty() || multibody_runs.is_empty() {
            print_table(out, &s, &runs)?;
        }
        if !multibody_runs.is_empty() {
            super::simulate_multibody::print_table(out, &multibody_runs)?;
        }
    }
    let code = super::partial::finish(&failed);
    let mut stopped = false;
    for r in &multibody_runs {
        if let Some(why) = &r.stopped {
            stopped = true;
            eprintln!(
                "error: {}: model `{MULTIBODY}` at {} km/h: {why}",
                scene.file, r.speed_kmh
            );
        }
    }
    if stopped {
        return Ok(ExitCode::from(super::simulate_multibody::EXIT_LEFT_REACH));
    }
    Ok(code)
}

/// One run: model, speed (km/h), integrator, duration (s), the time-domain
/// summary, the exact steady state.
pub type Run = (
    String,
    f64,
    &'static str,
    f64,
    ResponseSummary,
    Option<SteadyState>,
);

fn run_json(
    model: &str,
    speed_kmh: f64,
    integrator: &str,
    duration_s: f64,
    r: &ResponseSummary,
    s: &WishboneScene,
    steady: Option<&SteadyState>,
) -> Value {
    let pick = |f: &dyn Fn(Channel) -> Option<f64>| {
        SUMMARY_KEYS
            .iter()
            .map(|&k| (k.column().to_string(), json!(f(k))))
            .collect::<serde_json::Map<_, _>>()
    };
    json!({
        "model": model,
        "speed_kmh": speed_kmh,
        "excitation_rad_s": r.excitation_rad_s,
        "integrator": integrator,
        "steps": r.stats.output_steps,
        "integrator_steps": r.stats.integrator_steps,
        "rhs_evaluations": r.stats.rhs_evaluations,
        "steady_state_amplitude": pick(&|k| r.amplitude(k)),
        "peak": pick(&|k| r.peak(k)),
        "steady_state": steady.map(SteadyState::to_json),
        "duration_s": duration_s,
        "ride": super::simulate_ride::ride_json(r, s),
    })
}

/// The links of the CSV's link columns (empty for the rigid model).
const LINK_COLUMNS: [&str; 2] = crate::fe::wishbone::LINKS;

fn write_csv_header(w: &mut dyn Write, multibody: bool) -> std::io::Result<()> {
    let mut cols = vec!["model".to_string(), "speed_kmh".into()];
    cols.extend(FIXED_CHANNEL_NAMES.map(String::from));
    cols.extend(LINK_COLUMNS.map(link_column));
    if multibody {
        cols.extend(super::simulate_multibody::extra_columns());
    }
    writeln!(w, "{}", cols.join(","))
}

/// A progress bar that appears only on a terminal and only once a run has
/// taken longer than [`Progress::DELAY`].
struct Progress {
    bar: indicatif::ProgressBar,
    started: std::time::Instant,
    shown: std::cell::Cell<bool>,
}

impl Progress {
    const DELAY: std::time::Duration = std::time::Duration::from_millis(500);

    fn new(total: u64) -> Self {
        let bar = indicatif::ProgressBar::with_draw_target(
            Some(total),
            indicatif::ProgressDrawTarget::hidden(),
        );
        Progress {
            bar,
            started: std::time::Instant::now(),
            shown: std::cell::Cell::new(false),
        }
    }

    fn step(&self) {
        self.bar.inc(1);
        if !self.shown.get() && self.started.elapsed() > Self::DELAY {
            self.shown.set(true);
            if std::io::IsTerminal::is_terminal(&std::io::stderr()) {
                self.bar
                    .set_draw_target(indicatif::ProgressDrawTarget::stderr());
            }
        }
    }
}

/// Writes CSV rows and advances the progress bar.
struct RunSink<'a> {
    csv: Option<&'a mut dyn Write>,
    model: &'a SolvedModel,
    speed_kmh: f64,
    progress: &'a Progress,
    error: Option<std::io::Error>,
}

impl Observer for RunSink<'_> {
    fn observe(&mut self, sample: &Sample) -> ControlFlow<()> {
        self.progress.step();
        if let (Some(w), Some(outputs)) = (self.csv.as_mut(), self.model.model.outputs.as_ref()) {
            let c = ChannelSample::new(outputs, sample);
            let mut row = format!("{},{}", self.model.model.name, self.speed_kmh);
            for v in &c.values()[..FIXED_CHANNEL_NAMES.len()] {
                row.push_str(&format!(",{v}"));
            }
            for i in 0..LINK_COLUMNS.len() {
                row.push(',');
                if let Some(v) = c.link_axial_force_n.get(i) {
                    row.push_str(&format!("{v}"));
                }
            }
            if let Err(e) = writeln!(w, "{row}") {
                self.error = Some(e);
                return ControlFlow::Break(());
            }
        }
        ControlFlow::Continue(())
    }
}

fn print_table(out: &mut dyn Write, s: &WishboneScene, runs: &[Run]) -> std::io::Result<()> {
    writeln!(
        out,
        "Time response, road: {}; {} at {} Hz ({})",
        s.road,
        super::simulate_ride::durations_text(s, runs),
        s.simulation.output_hz,
        super::simulate_ride::integrators_text(s, runs)
    )?;
    writeln!(
        out,
        "  {:<10} {:>7} {:>9} {:>7}   {:>11} {:>11} {:>11} {:>11}   settled",
        "model", "km/h", "ω_e rad/s", "steps", "body mm", "wheel mm", "body m/s²", "tire N"
    )?;
    let mm = |v: Option<f64>| {
        v.map(|x| format!("{:.4}", x * 1e3))
            .unwrap_or_else(|| "—".into())
    };
    let plain = |v: Option<f64>| v.map(|x| format!("{x:.4}")).unwrap_or_else(|| "—".into());
    for (m, v, _, _, r, st) in runs {
        // amplitudes for a sinusoidal road, peaks otherwise
        let get = |k: Channel| r.amplitude(k).or(r.peak(k));
        let settled = match st.as_ref().and_then(SteadyState::largest_change) {
            Some(c) if st.as_ref().is_some_and(SteadyState::settled) => format!("yes ({c:.1e})"),
            Some(c) => format!("no ({c:.1e})"),
            None => "—".into(),
        };
        writeln!(
            out,
            "  {:<10} {:>7} {:>9} {:>7}   {:>11} {:>11} {:>11} {:>11}   {}",
            m,
            v,
            plain(r.excitation_rad_s),
            r.stats.output_steps,
            mm(get(Channel::BodyDisplacement)),
            mm(get(Channel::WheelDisplacement)),
            plain(get(Channel::BodyAcceleration)),
            plain(get(Channel::TireForce)),
            settled
        )?;
    }
    writeln!(
        out,
        "  (time domain: steady-state amplitudes fitted over the last whole periods of the run's second half for a sinusoidal road, peaks otherwise; settled: the last two periods' amplitudes agree to {:.0e}, in brackets their largest relative difference)",
        crate::dynamics::steady_state::SETTLED_RELATIVE
    )?;
    if runs.iter().any(|r| r.5.is_some()) {
        writeln!(
            out,
            "Exact steady state |H(ω_e)|·Y from the frequency response (the fit tends to it as the start-up transient dies out, within the integrator's error):"
        )?;
        writeln!(
            out,
            "  {:<10} {:>7}   {:>11} {:>11} {:>11} {:>11}",
            "model", "km/h", "body mm", "wheel mm", "body m/s²", "tire N"
        )?;
        for (m, v, _, _, _, st) in runs {
            if let Some(st) = st {
                writeln!(
                    out,
                    "  {:<10} {:>7}   {:>11} {:>11} {:>11} {:>11}",
                    m,
                    v,
                    mm(st.harmonic(Channel::BodyDisplacement)),
                    mm(st.harmonic(Channel::WheelDisplacement)),
                    plain(st.harmonic(Channel::BodyAcceleration)),
                    plain(st.harmonic(Channel::TireForce))
                )?;
            }
        }
    }
    super::simulate_ride::print_ride(out, s, runs)?;
    Ok(())
}
