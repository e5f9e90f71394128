//! Numerical guards: the integrators stop with an error naming the model, the
//! time and the channel on NaN or infinity, and the model, time and budget
//! when rk45 runs out of steps; memory does not grow with the simulated time.
//!
//! The memory bound: the integrators stream one sample at a time to their
//! observers and keep only the state (O(n) for n coordinates) and the model's
//! n×n matrices; the steady-state fit accumulates 3×3 normal equations and a
//! peak per channel; `simulate` keeps one summary per (model, speed) and
//! streams the CSV through a buffered writer. So a run's memory is
//! O(n² + channels + models·speeds), independent of duration and output rate.

use crate::util::run;
use nalgebra::DVector;
use wishbone::dynamics::observer::Discard;
use wishbone::dynamics::road::{RoadInput, RoadProfile};
use wishbone::dynamics::simulate::{IntegratorKind, SimulationError, SimulationSpec, simulate};
use wishbone::scene::build::solve_scene;
use wishbone::scene::load_embedded_thesis;

const INTEGRATORS: [IntegratorKind; 3] = [
    IntegratorKind::Exact,
    IntegratorKind::Newmark,
    IntegratorKind::Rk45,
];

fn thesis_models() -> Vec<wishbone::model::Model> {
    solve_scene(&load_embedded_thesis(&[]).unwrap())
        .unwrap()
        .into_iter()
        .map(|m| m.model)
        .collect()
}

fn sine(speed_kmh: f64) -> RoadInput {
    RoadInput::from_kmh(
        RoadProfile::Sine {
            wavelength_m: 6.0,
            amplitude_m: 0.02,
        },
        speed_kmh,
    )
}

fn spec(kind: IntegratorKind, duration_s: f64) -> SimulationSpec {
    SimulationSpec {
        duration_s,
        output_hz: 1000.0,
        integrator: kind,
        ..SimulationSpec::default()
    }
}

#[test]
fn nan_or_infinite_initial_state_is_named_with_model_time_and_channel() {
    for model in thesis_models() {
        let n = model.dof_count();
        for kind in INTEGRATORS {
            for (bad, what) in [(f64::NAN, "displacement"), (f64::INFINITY, "velocity")] {
                let (mut q, mut qd) = (DVector::zeros(n), DVector::zeros(n));
                if what == "displacement" {
                    q[n - 1] = bad
                } else {
                    qd[n - 1] = bad
                }
                let mut s = spec(kind, 0.1);
                s.initial = Some((q, qd));
                let err = simulate(&model, &sine(80.0), &s, &mut Discard).unwrap_err();
                let msg = err.to_string();
                let SimulationError::NonFinite {
                    model: m,
                    t_s,
                    channel,
                } = &err
                else {
                    panic!("{kind:?} {}: {err:?}", model.name)
                };
                assert_eq!(m, &model.name);
                assert!(t_s.is_finite() && *t_s <= 0.1, "{msg}");
                assert!(
                    channel.contains("dof")
                        && msg.contains(&format!("model `{}`", model.name))
                        && msg.contains("t = "),
                    "{kind:?}: {msg}"
                );
                // the exact integrator mixes coordinates through the modal
                // transform, so the first bad channel may be another dof or a velocity
                if kind != IntegratorKind::Exact {
                    assert!(channel.starts_with(what), "{kind:?} {}: {msg}", model.name);
                }
            }
        }
    }
}

#[test]
fn nan_or_infinite_road_and_matrices_are_refused_before_the_run() {
    let model = thesis_models().remove(1);
    for kind in INTEGRATORS {
        let road = RoadInput::from_kmh(
            RoadProfile::Sine {
                wavelength_m: 6.0,
                amplitude_m: f64::INFINITY,
            },
            80.0,
        );
        let err = simulate(&model, &road, &spec(kind, 0.1), &mut Discard).unwrap_err();
        assert!(
            matches!(err, SimulationError::InvalidRoad(_))
                && err.to_string().contains("amplitude_m"),
            "{err}"
        );
        let err = simulate(&model, &sine(f64::NAN), &spec(kind, 0.1), &mut Discard).unwrap_err();
        assert!(
            matches!(err, SimulationError::InvalidRoad(_)) && err.to_string().contains("speed"),
            "{err}"
        );
        let mut bad = model.clone();
        bad.elastic_stiffness[(0, 0)] = f64::NAN;
        let err = simulate(&bad, &sine(80.0), &spec(kind, 0.1), &mut Discard).unwrap_err();
        let msg = err.to_string();
        assert!(msg.contains("model `fe`"), "{kind:?}: {msg}");
        assert!(
            matches!(
                err,
                SimulationError::InvalidModel { .. } | SimulationError::NonFinite { .. }
            ),
            "{kind:?}: {msg}"
        );
    }
}

#[test]
fn a_diverging_fe_model_stops_with_model_time_and_channel() {
    // Negative stiffness: the response grows exponentially until it overflows.
    let mut model = thesis_models().remove(1);
    model.name = "fe_unstable".into();
    model.elastic_stiffness *= -1.0;
    model.damping = wishbone::model::Rayleigh::NONE;
    for kind in INTEGRATORS {
        let err = simulate(&model, &sine(80.0), &spec(kind, 50.0), &mut Discard).unwrap_err();
        let msg = err.to_string();
        println!("{kind:?}: {msg}");
        assert!(msg.contains("model `fe_unstable`"), "{kind:?}: {msg}");
        match &err {
            SimulationError::NonFinite { t_s, channel, .. } => assert!(
                *t_s > 0.0 && *t_s < 50.0 && channel.contains("dof"),
                "{msg}"
            ),
            SimulationError::InvalidModel { .. }
            | SimulationError::StepSizeTooSmall { .. }
            | SimulationError::StepBudgetExceeded { .. } => {}
            other => panic!("{kind:?}: {other:?}"),
        }
    }
}

#[test]
fn rk45_step_budget_on_the_fe_model_exits_2_naming_model_time_and_budget() {
    let (out, dir) = run(&[
        "simulate",
        "--integrator",
        "rk45",
        "--set",
        "simulation.max_steps=100",
        "--model",
        "fe",
        "--csv",
        "out.csv",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    for want in [
        "<embedded scenes/thesis.toml>: simulation:",
        "model `fe`",
        "exceeded its budget of 100 steps",
        "at t = ",
        "simulation.max_steps",
    ] {
        assert!(stderr.contains(want), "missing `{want}`: {stderr}");
    }
    // the CSV was being written to a temporary file: it is gone, nothing is left
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert!(left.is_empty(), "left behind: {left:?}");
}

/// The peak resident memory (VmHWM, kB) of `wishbone args`, polled from
/// /proc while it runs.
#[cfg(target_os = "linux")]
fn peak_rss_kb(args: &[&str]) -> u64 {
    let dir = tempfile::tempdir().unwrap();
    let mut child = std::process::Command::new(crate::util::wishbone_bin())
        .args(args)
        .current_dir(dir.path())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let status_path = format!("/proc/{}/status", child.id());
    let mut peak = 0;
    loop {
        if let Ok(s) = std::fs::read_to_string(&status_path)
            && let Some(kb) = s
                .lines()
                .find_map(|l| l.strip_prefix("VmHWM:"))
                .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
        {
            peak = peak.max(kb);
        }
        if let Some(status) = child.try_wait().unwrap() {
            assert!(status.success(), "wishbone {args:?} failed");
            return peak;
        }
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
}

#[cfg(target_os = "linux")]
#[test]
fn memory_does_not_grow_with_simulated_time() {
    // 5 s and 200 s of the rigid model at 1 kHz, every sample written to CSV:
    // 5 001 and 200 001 samples. Storing them (12 channels × 8 bytes) would
    // cost ≥ 19 MB more for the long run.
    let run = |d: &str| {
        peak_rss_kb(&[
            "simulate",
            "--model",
            "rigid",
            "--speed-kmh",
            "80",
            "--duration-s",
            d,
            "--json",
            "--csv",
            "out.csv",
        ])
    };
    let (short, long) = (run("5"), run("200"));
    println!("peak RSS: {short} kB for 5 s, {long} kB for 200 s");
    assert!(short > 0 && long > 0);
    assert!(
        long < short + 4096,
        "peak RSS grew from {short} kB to {long} kB"
    );
}
