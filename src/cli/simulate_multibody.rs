//! `wishbone simulate --model multibody`: the multibody corner's time
//! response over the scene's road at each speed (issue 18,
//! [`crate::multibody::simulate`]), from its static equilibrium, with the
//! usual columns and its own (spring, damper and joint forces, camber, toe,
//! half-track change), their peaks and RMS, and the static equilibrium per
//! run. A run that leaves the linkage's reach (or whose integrator gives up)
//! keeps its samples so far; the command then prints what it has and exits
//! with [`EXIT_LEFT_REACH`].

use super::json_multibody::static_equilibrium;
use crate::dynamics::channels::FIXED_CHANNEL_NAMES;
use crate::multibody::simulate::{Response, SimSettings, SimulationError, simulate};
use crate::multibody::{RoadPoint, channels};
use crate::scene::WishboneScene;
use crate::scene::build::{MULTIBODY, SolvedMultibody, road_input};
use serde_json::{Value, json};
use std::io::Write;

/// Exit status when a multibody run stopped early (it left the linkage's
/// reach, or its integrator gave up): what ran is printed and written.
pub const EXIT_LEFT_REACH: u8 = 5;

/// One multibody run: its speed, duration, the response (complete or up to
/// where it stopped) and why it stopped early.
#[derive(Debug, Clone)]
pub struct MultibodyRun {
    /// Vehicle speed, km/h.
    pub speed_kmh: f64,
    /// Simulated time asked for, s.
    pub duration_s: f64,
    /// The samples (all, or those up to the stop).
    pub response: Response,
    /// Why it stopped early, if it did.
    pub stopped: Option<String>,
}

/// The multibody's own CSV columns, after the usual ones (the usual ones it
/// shares are not repeated).
pub fn extra_columns() -> Vec<String> {
    channels::names()
        .into_iter()
        .filter(|n| !FIXED_CHANNEL_NAMES.contains(&n.as_str()))
        .collect()
}

/// The simulated time at `speed_kmh`: the scene's, or with it left out on a
/// bump or step road the event's end plus five time constants 1/(ξω) of
/// the multibody's first mode, at least 1 s (as
/// [`crate::scene::durations::run_duration_s`] does with the rigid model's).
pub fn duration_s(s: &WishboneScene, m: &SolvedMultibody, speed_kmh: f64) -> f64 {
    use crate::scene::durations::SETTLING_TIME_CONSTANTS;
    use crate::scene::validate::DEFAULT_DURATION_S;
    crate::scene::durations::event_duration_s(s, speed_kmh, || match m.modes.first() {
        Some(mode) if mode.damping_ratio > 0.0 => (SETTLING_TIME_CONSTANTS
            / (mode.damping_ratio * mode.natural_hz * std::f64::consts::TAU))
            .max(1.0),
        _ => DEFAULT_DURATION_S,
    })
}

/// Runs the multibody at `speed_kmh` over the scene's road.
pub fn run(s: &WishboneScene, m: &SolvedMultibody, speed_kmh: f64) -> MultibodyRun {
    let road = road_input(&s.road, speed_kmh);
    let h = 1e-6;
    let profile = |t: f64| RoadPoint {
        height_m: road.height_at(t),
        rate_m_per_s: (road.height_at(t + h) - road.height_at((t - h).max(0.0)))
            / (t + h - (t - h).max(0.0)),
    };
    let duration_s = duration_s(s, m, speed_kmh);
    let settings = SimSettings {
        duration_s,
        output_dt_s: 1.0 / s.simulation.output_hz,
        rtol: s.simulation.relative_tolerance,
        atol: s.simulation.absolute_tolerance,
        max_steps_per_output: s.simulation.max_steps as u64,
        initial: None,
    };
    let (response, stopped) = match simulate(&m.model, &profile, &settings) {
        Ok(r) => (r, None),
        Err(e) => {
            let message = e.to_string();
            match e {
                SimulationError::LeftReach { partial, .. }
                | SimulationError::Integrator { partial, .. } => (*partial, Some(message)),
                SimulationError::Params(_) => (
                    Response {
                        equilibrium: m.equilibrium.clone(),
                        samples: Vec::new(),
                        events: Vec::new(),
                        stats: Default::default(),
                    },
                    Some(message),
                ),
            }
        }
    };
    MultibodyRun {
        speed_kmh,
        duration_s,
        response,
        stopped,
    }
}

/// The CSV rows of a run: model, speed, the usual columns (time, road,
/// body displacement, velocity and acceleration, wheel displacement,
/// suspension deflection = the wheel centre's travel relative to the body
/// from rest, tyre force), then an empty cell per link column, then
/// [`extra_columns`].
pub fn write_csv(w: &mut dyn Write, r: &MultibodyRun, link_columns: usize) -> std::io::Result<()> {
    let extra = extra_columns();
    let names = channels::names();
    let s0 = r.response.equilibrium.q[1];
    for smp in &r.response.samples {
        let fixed = [
            smp.t_s,
            smp.road_m,
            smp.body_displacement_m,
            smp.qd[0],
            smp.qdd[0],
            smp.wheel_displacement_m,
            smp.q[1] - s0,
            smp.tire_force_n,
        ];
        let mut row = format!("{MULTIBODY},{}", r.speed_kmh);
        for v in fixed {
            row.push_str(&format!(",{v}"));
        }
        for _ in 0..link_columns {
            row.push(',');
        }
        let values = channels::values(smp);
        for col in &extra {
            let i = names.iter().position(|n| n == col).expect("a channel");
            row.push_str(&format!(",{}", values[i]));
        }
        writeln!(w, "{row}")?;
    }
    Ok(())
}

/// One run in `simulate --json`: its peaks (largest magnitude), minima,
/// maxima and RMS of every column, the static equilibrium, the events.
pub fn run_json(r: &MultibodyRun) -> Value {
    let summary = channels::summarize(&r.response.samples);
    let pick = |f: &dyn Fn(&channels::ChannelSummary) -> f64| {
        summary
            .iter()
            .map(|c| (c.name.clone(), json!(f(c))))
            .collect::<serde_json::Map<_, _>>()
    };
    let st = &r.response.stats;
    json!({
        "model": MULTIBODY,
        "speed_kmh": r.speed_kmh,
        "integrator": "rk45",
        "duration_s": r.duration_s,
        "steps": r.response.samples.len(),
        "integrator_steps": st.accepted_steps + st.rejected_steps,
        "rhs_evaluations": st.rhs_evaluations,
        "peak": pick(&|c| c.peak),
        "min": pick(&|c| c.min),
        "max": pick(&|c| c.max),
        "rms": pick(&|c| c.rms),
        "static_equilibrium": static_equilibrium(&r.response.equilibrium),
        "events": r.response.events.iter().map(|e| json!({ "t_s": e.t_s, "element": e.element, "engaged": e.engaged })).collect::<Vec<_>>(),
        "completed": r.stopped.is_none(),
        "stopped": r.stopped,
    })
}

/// The runs as rows of `simulate`'s table, then one line per early stop.
pub fn print_table(out: &mut dyn Write, runs: &[MultibodyRun]) -> std::io::Result<()> {
    writeln!(
        out,
        "Multibody corner (model `{MULTIBODY}`, rk45 from the static equilibrium), peaks:"
    )?;
    writeln!(
        out,
        "  {:<10} {:>7} {:>7}   {:>11} {:>11} {:>11} {:>11} {:>11} {:>13} {:>11}",
        "model",
        "km/h",
        "steps",
        "body mm",
        "wheel mm",
        "tire N",
        "spring N",
        "damper N",
        "lca_outer N",
        "tie rod N"
    )?;
    for r in runs {
        let summary = channels::summarize(&r.response.samples);
        let peak = |name: &str| {
            summary
                .iter()
                .find(|c| c.name == name)
                .map(|c| c.peak)
                .unwrap_or(f64::NAN)
        };
        let lca = r
            .response
            .samples
            .iter()
            .map(|s| s.joints.lca_outer_n.norm())
            .fold(f64::NAN, f64::max);
        writeln!(
            out,
            "  {:<10} {:>7} {:>7}   {:>11.4} {:>11.4} {:>11.1} {:>11.1} {:>11.1} {:>13.1} {:>11.1}",
            MULTIBODY,
            r.speed_kmh,
            r.response.samples.len(),
            peak("body_displacement_m") * 1e3,
            peak("wheel_displacement_m") * 1e3,
            peak("tire_force_n"),
            peak("spring_force_n"),
            peak("damper_force_n"),
            lca,
            peak("tierod_force_n")
        )?;
    }
    writeln!(
        out,
        "  (displacements and the tyre force from the static equilibrium; spring and damper forces total along their lines, compression +; lca_outer: the largest magnitude of the lower ball joint's force; tie rod tension +)"
    )?;
    if let Some(r) = runs.first() {
        writeln!(
            out,
            "  at rest: {}",
            super::json_multibody::free_length_line(&r.response.equilibrium)
        )?;
    }
    for r in runs {
        if let Some(why) = &r.stopped {
            writeln!(
                out,
                "  at {} km/h the run stopped early: {why}",
                r.speed_kmh
            )?;
        }
    }
    Ok(())
}
