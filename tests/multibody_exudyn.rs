//! The model `multibody` (issue 18) against an independent multibody
//! engine: the same corner built in Exudyn 1.13.6 by
//! tests/exudyn/quarter_car.py (redundant coordinates, Lagrange multipliers,
//! revolute/spherical joints and a distance constraint, spring-damper
//! connectors between the 3-D points), from the numbers of
//! `scenes/passenger_car.toml` with arms and an upright whose inertias have
//! products, a linear damper and a damped tyre.
//!
//! The Python with exudyn (and scipy) is `WISHBONE_EXUDYN_PYTHON`; unset,
//! the test says so and passes, unless `WISHBONE_REQUIRE_EXUDYN=1` (as
//! `.ci/run` sets), where an unavailable engine fails it.
//!
//! Tolerances, and what was measured (docs/multibody.md §10.1):
//! - static equilibrium: displacements 1e-9 m, spring and tyre forces and
//!   every joint force 1e-7 relative to the tyre load (measured: 1e-12);
//! - undamped frequencies at the preloaded equilibrium, from Exudyn's free
//!   vibration: 1e-5 relative (measured 1e-7 body, 3e-7 wheel hop);
//!   Exudyn's `ComputeODE2Eigenvalues` there leaves out the constraint
//!   forces' geometric stiffness (0.4 % low on the body mode); without
//!   preload it is the whole linearisation: 1e-10 (measured 4e-13, 6e-14);
//! - a 40 mm bump at 30 km/h over 2 s: body and wheel displacement and the
//!   tyre force within 5e-5 of their peaks at every millisecond (measured
//!   1e-5 at Exudyn's step of 0.1 ms, falling as the step squared).

use crate::util::{repo_root, run, run_json, scene_path};
use serde_json::{Value, json};
use std::path::PathBuf;
use std::process::Command;

/// The Python that has exudyn, or `None` (with a note) when the test is to
/// be skipped.
fn exudyn_python() -> Option<PathBuf> {
    let required = std::env::var("WISHBONE_REQUIRE_EXUDYN").is_ok_and(|v| v == "1");
    let Some(python) = std::env::var_os("WISHBONE_EXUDYN_PYTHON") else {
        assert!(
            !required,
            "WISHBONE_REQUIRE_EXUDYN=1 but WISHBONE_EXUDYN_PYTHON is not set"
        );
        eprintln!(
            "note: WISHBONE_EXUDYN_PYTHON is not set: the comparison with Exudyn is skipped (set it to a Python with exudyn==1.13.6 and scipy)"
        );
        return None;
    };
    let python = PathBuf::from(python);
    let ok = Command::new(&python)
        .args(["-c", "import exudyn, scipy"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        assert!(
            !required,
            "WISHBONE_REQUIRE_EXUDYN=1 but {} cannot import exudyn and scipy",
            python.display()
        );
        eprintln!(
            "note: {} cannot import exudyn and scipy: the comparison with Exudyn is skipped",
            python.display()
        );
        return None;
    }
    Some(python)
}

fn scene() -> String {
    scene_path("passenger_car.toml")
        .to_str()
        .unwrap()
        .to_string()
}

/// The parts, damper and tyre damping of the comparison, as `--set`s and
/// as the engine's input.
const LOWER: &str =
    "{mass_kg=3.2,com_m=[0.01,0.58,0.145],inertia_kg_m2=[0.05,0.03,0.07,0.004,-0.002,0.001]}";
const UPPER: &str =
    "{mass_kg=2.1,com_m=[-0.02,0.57,0.495],inertia_kg_m2=[0.03,0.015,0.04,-0.003,0.001,0.002]}";
const UPRIGHT: &str =
    "{mass_kg=40.0,com_m=[0.0,0.76,0.316],inertia_kg_m2=[1.2,2.0,1.2,0.05,0.02,-0.03]}";
const DAMPER_N_S_PER_M: f64 = 2500.0;
const TIRE_DAMPING_N_S_PER_M: f64 = 100.0;

fn sets(gravity: Option<&str>) -> Vec<String> {
    let mut v: Vec<String> = [
        format!("multibody.lower_arm={LOWER}"),
        format!("multibody.upper_arm={UPPER}"),
        format!("multibody.upright={UPRIGHT}"),
        format!("damping={{model=\"damper\",coefficient_n_s_per_m={DAMPER_N_S_PER_M:?}}}"),
        format!("quarter_car.tire_damping_n_s_per_m={TIRE_DAMPING_N_S_PER_M:?}"),
        "simulation.integrator=\"auto\"".into(),
    ]
    .into_iter()
    .flat_map(|s| ["--set".to_string(), s])
    .collect();
    if let Some(g) = gravity {
        v.extend(["--set".into(), format!("vehicle.gravity_m_s2={g}")]);
    }
    v
}

fn wishbone(args: &[&str], extra: &[String]) -> Value {
    let mut a: Vec<&str> = args.to_vec();
    a.extend(extra.iter().map(String::as_str));
    run_json(&a)
}

/// A part's TOML inline table as JSON.
fn part(toml_inline: &str) -> Value {
    let t: toml::Table = format!("p = {toml_inline}").parse().unwrap();
    let p = &t["p"];
    let floats = |k: &str| -> Vec<f64> {
        p[k].as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_float().unwrap())
            .collect()
    };
    json!({ "mass_kg": p["mass_kg"].as_float().unwrap(), "com_m": floats("com_m"), "inertia_kg_m2": floats("inertia_kg_m2") })
}

/// The engine's input for the scene under `extra`.
fn engine_input(extra: &[String], gravity: f64) -> Value {
    let text = std::fs::read_to_string(scene_path("passenger_car.toml")).unwrap();
    let t: toml::Table = text.parse().unwrap();
    let mut hardpoints = serde_json::Map::new();
    for (k, v) in t["hardpoints"].as_table().unwrap() {
        if let (Some(name), Some(a)) = (k.strip_suffix("_m"), v.as_array()) {
            let xyz: Vec<f64> = a.iter().map(|x| x.as_float().unwrap()).collect();
            hardpoints.insert(name.to_string(), json!(xyz));
        }
    }
    let loads = wishbone(&["loads", &scene(), "--json"], extra);
    let modes = wishbone(
        &["modes", &scene(), "--json", "--model", "multibody"],
        extra,
    );
    let eq = &loads["multibody"]["static_equilibrium"];
    json!({
        "hardpoints": hardpoints,
        "spring_arm": t["hardpoints"].get("spring_arm").and_then(|v| v.as_str()).unwrap_or("lower"),
        "body_mass_kg": t["multibody"]["body_mass_kg"].as_float().unwrap(),
        "parts": { "lower_arm": part(LOWER), "upper_arm": part(UPPER), "upright": part(UPRIGHT) },
        "spring": {
            "rate_n_per_m": modes["suspension"]["spring_rate_n_per_m"],
            "free_length_m": eq["spring_free_length_m"],
        },
        "damper_n_s_per_m": DAMPER_N_S_PER_M,
        "tire_rate_n_per_m": modes["suspension"]["tire_rate_n_per_m"],
        "tire_damping_n_s_per_m": TIRE_DAMPING_N_S_PER_M,
        "gravity_m_s2": gravity,
    })
}

fn run_engine(python: &PathBuf, input: &Value, bump: bool) -> Value {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("corner.json");
    std::fs::write(&path, serde_json::to_string_pretty(input).unwrap()).unwrap();
    let script = repo_root().join("tests/exudyn/quarter_car.py");
    let mut cmd = Command::new(python);
    // Exudyn may write solution files: into the scratch directory
    cmd.current_dir(dir.path())
        .arg("-W")
        .arg("ignore")
        .arg(&script)
        .arg(&path);
    if bump {
        cmd.arg("--bump");
    }
    let out = cmd.output().expect("the Python runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("a number: {v}"))
}

/// wishbone's undamped frequencies of the multibody, Hz: det(K − ω²M) = 0
/// (eq 28) of the M and K that `modes --json` prints, solved here.
fn undamped_hz(extra: &[String]) -> Vec<f64> {
    let modes = wishbone(
        &["modes", &scene(), "--json", "--model", "multibody"],
        extra,
    );
    let l = &modes["models"][0]["linearised"];
    let mat = |k: &str| -> [[f64; 2]; 2] { [0, 1].map(|r| [0, 1].map(|c| f(&l[k][r][c]))) };
    let (m, k) = (mat("mass_kg"), mat("stiffness_n_per_m"));
    let a = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let b = -(m[0][0] * k[1][1] + m[1][1] * k[0][0] - m[0][1] * k[1][0] - m[1][0] * k[0][1]);
    let c = k[0][0] * k[1][1] - k[0][1] * k[1][0];
    let d = (b * b - 4.0 * a * c).sqrt();
    // the larger root without cancellation, the smaller from the product
    let hi = (-b + d) / (2.0 * a);
    let lo = c / (a * hi);
    [lo, hi]
        .iter()
        .map(|w2| w2.sqrt() / std::f64::consts::TAU)
        .collect()
}

#[test]
fn the_multibody_agrees_with_exudyn() {
    let Some(python) = exudyn_python() else {
        return;
    };
    let extra = sets(None);
    let mut input = engine_input(&extra, 9.81);
    input["free_vibration"] = json!({ "load_n": [-4.0, 2.0], "duration_s": 3.0, "step_s": 5e-5 });
    let (speed_kmh, start_m, length_m, height_m) = (30.0, 2.0, 0.5, 0.04);
    input["bump"] = json!({
        "speed_m_s": speed_kmh / 3.6, "start_m": start_m, "length_m": length_m, "height_m": height_m,
        "duration_s": 2.0, "step_s": 1e-4, "output_dt_s": 1e-3,
    });
    let exu = run_engine(&python, &input, true);
    eprintln!("Exudyn {}", exu["exudyn_version"]);

    // statics
    let loads = wishbone(&["loads", &scene(), "--json"], &extra);
    let w = &loads["multibody"]["static_equilibrium"];
    let e = &exu["static"];
    let load = f(&w["tire_force_n"]);
    assert!(f(&e["upright_balance_n"]) < 1e-7 * load, "{e}");
    for arm in ["lca", "uca"] {
        let b = &e["arm_balance_n_nm"][arm];
        assert!(
            f(&b[0]) < 1e-7 * load && f(&b[1]) < 1e-7 * load,
            "{arm}: {b}"
        );
    }
    for key in ["body_displacement_m", "wheel_travel_m", "spring_length_m"] {
        let d = (f(&w[key]) - f(&e[key])).abs();
        eprintln!("static {key}: wishbone {}, Exudyn {}", w[key], e[key]);
        assert!(d < 1e-9, "{key}: {} vs {}", w[key], e[key]);
    }
    let mut worst = 0.0f64;
    for key in ["spring_force_n", "tire_force_n"] {
        let d = (f(&w[key]) - f(&e[key])).abs();
        worst = worst.max(d);
        assert!(d < 1e-7 * load, "{key}: {} vs {}", w[key], e[key]);
    }
    let (wj, ej) = (&w["joint_forces_n"], &e["joint_forces_n"]);
    for joint in [
        "lca_outer",
        "uca_outer",
        "lca_front",
        "lca_rear",
        "uca_front",
        "uca_rear",
    ] {
        for i in 0..3 {
            let d = (f(&wj[joint][i]) - f(&ej[joint][i])).abs();
            worst = worst.max(d);
            assert!(
                d < 1e-7 * load,
                "{joint}[{i}]: {} vs {}",
                wj[joint],
                ej[joint]
            );
        }
    }
    let d = (f(&wj["tierod_n"]) - f(&ej["tierod_n"])).abs();
    worst = worst.max(d);
    assert!(
        d < 1e-7 * load,
        "tie rod: {} vs {}",
        wj["tierod_n"],
        ej["tierod_n"]
    );
    eprintln!("static forces: largest difference {worst:.2e} N (tyre load {load:.1} N)");

    // the undamped frequencies at the preloaded equilibrium
    let want = undamped_hz(&extra);
    let free = &exu["free_vibration"]["frequencies_hz"];
    let eig = &exu["eigenvalues_hz"];
    for (i, w) in want.iter().enumerate() {
        let rel = (f(&free[i]) - w).abs() / w;
        eprintln!(
            "mode {i}: wishbone {w:.9} Hz, Exudyn free vibration {:.9} Hz ({rel:.1e}), ComputeODE2Eigenvalues {:.9} Hz",
            f(&free[i]),
            f(&eig[i])
        );
        assert!(rel < 1e-5, "mode {i}: {w} vs {}", free[i]);
    }

    // the bump, from the static equilibrium
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("bump.csv");
    let mut args: Vec<String> = [
        "simulate",
        &scene(),
        "--model",
        "multibody",
        "--speed-kmh",
        "30",
        "--duration-s",
        "2",
        "--set",
        &format!(
            "road={{profile=\"bump\",length_m={length_m:?},height_m={height_m:?},start_m={start_m:?}}}"
        ),
        "--set",
        "simulation.output_hz=1000.0",
        "--csv",
        csv.to_str().unwrap(),
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    args.extend(extra.iter().cloned());
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    let (out, _d) = run(&a);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let b = &exu["bump"];
    let times = b["t_s"].as_array().unwrap();
    assert_eq!(rows.len(), times.len(), "one sample per millisecond");
    for name in [
        "body_displacement_m",
        "wheel_displacement_m",
        "tire_force_n",
    ] {
        let c = header.iter().position(|h| *h == name).unwrap();
        let ours: Vec<f64> = rows.iter().map(|r| r[c].parse().unwrap()).collect();
        let theirs: Vec<f64> = b[name].as_array().unwrap().iter().map(f).collect();
        let peak = ours.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let diff = ours
            .iter()
            .zip(&theirs)
            .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
        eprintln!(
            "bump {name}: peak {peak:.6e}, largest difference {diff:.3e} ({:.1e} of the peak)",
            diff / peak
        );
        assert!(diff < 5e-5 * peak, "{name}: {diff} of {peak}");
    }
    eprintln!(
        "Exudyn's bump solve: {:.2} s at a {} s step",
        f(&b["wall_s"]),
        b["step_s"]
    );
}

/// Without gravity and preload Exudyn's own linearisation
/// (`ComputeODE2Eigenvalues`, projected on the constraints' null space) is
/// the whole story: it equals wishbone's eq 28.
#[test]
fn without_preload_exudyns_eigenvalues_are_the_multibodys() {
    let Some(python) = exudyn_python() else {
        return;
    };
    let extra = sets(Some("1e-9"));
    let input = engine_input(&extra, 1e-9);
    let exu = run_engine(&python, &input, false);
    let want = undamped_hz(&extra);
    for (i, w) in want.iter().enumerate() {
        let got = f(&exu["eigenvalues_hz"][i]);
        let rel = (got - w).abs() / w;
        eprintln!("mode {i}: wishbone {w:.10} Hz, Exudyn {got:.10} Hz ({rel:.1e})");
        assert!(rel < 1e-10, "mode {i}: {w} vs {got}");
    }
}
