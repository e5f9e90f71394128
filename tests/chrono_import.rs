//! `wishbone import chrono` on two of Project Chrono's DoubleWishbone
//! suspensions (tests/chrono/: the HMMWV front, with a spring curve, and the
//! generic one, with a spring coefficient; only the numbers the importer
//! reads, credited in each file's "Note"): the written scene loads and its
//! multibody model runs; hardpoints, masses and inertias round-trip, the
//! inertias through Chrono's arm frames computed here from the file's
//! points (ChDoubleWishbone::InitializeSide); the sprung mass the importer
//! chooses holds the design pose (checked by `loads`' Newton solve); bad
//! input exits 2 naming the file and the field, writing nothing.

use crate::util::{repo_root, run_in};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn fixture(name: &str) -> PathBuf {
    repo_root().join("tests/chrono").join(name)
}

fn json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn v3(v: &Value) -> [f64; 3] {
    [0, 1, 2].map(|i| v[i].as_f64().unwrap())
}

fn toml_v3(v: &toml::Value) -> [f64; 3] {
    let a = v.as_array().unwrap();
    [0, 1, 2].map(|i| a[i].as_float().unwrap())
}

/// Imports `file` with `args` into `dir/out.toml`; the scene as TOML.
fn import(dir: &Path, file: &Path, args: &[&str]) -> toml::Table {
    let mut a = vec!["import", "chrono", file.to_str().unwrap()];
    a.extend_from_slice(args);
    a.extend(["--out", "out.toml"]);
    let out = run_in(dir, &a);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::read_to_string(dir.join("out.toml"))
        .unwrap()
        .parse()
        .unwrap()
}

fn wishbone_json(dir: &Path, args: &[&str]) -> Value {
    let out = run_in(dir, args);
    assert!(
        out.status.success(),
        "wishbone {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

type M3 = [[f64; 3]; 3];

fn mat_mul(a: &M3, b: &M3) -> M3 {
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

fn transpose(a: &M3) -> M3 {
    let mut t = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            t[i][j] = a[j][i];
        }
    }
    t
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    a.map(|x| x / n)
}

/// The scene's [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (products ∫xy dm) as a tensor.
fn scene_tensor(v: &toml::Value) -> M3 {
    let a: Vec<f64> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_float().unwrap())
        .collect();
    [
        [a[0], -a[3], -a[4]],
        [-a[3], a[1], -a[5]],
        [-a[4], -a[5], a[2]],
    ]
}

/// Chrono's arm frame: x = F − B, z = (B − U) × (F − U), y = z × x, as columns.
fn arm_frame(f: [f64; 3], b: [f64; 3], u: [f64; 3]) -> M3 {
    let w = unit(cross(sub(b, u), sub(f, u)));
    let x = unit(sub(f, b));
    let y = cross(w, x);
    [[x[0], y[0], w[0]], [x[1], y[1], w[1]], [x[2], y[2], w[2]]]
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol, "{what}: {a} vs {b}");
}

#[test]
fn the_hmmwv_front_imports_and_its_multibody_runs() {
    let dir = tempfile::tempdir().unwrap();
    let file = fixture("HMMWV_DoubleWishboneFront.json");
    let src = json(&file);
    let r = 0.4699;
    let scene = import(dir.path(), &file, &["--tire-radius-m", "0.4699"]);
    // the ground: the wheel centre less the radius (camber 0)
    let wc = v3(&src["Spindle"]["COM"]);
    let ground = wc[2] - r;
    let hp = &scene["hardpoints"];
    for (key, block, field) in [
        ("lca_front_m", "Lower Control Arm", "Location Chassis Front"),
        ("lca_rear_m", "Lower Control Arm", "Location Chassis Back"),
        ("lca_outer_m", "Lower Control Arm", "Location Upright"),
        ("uca_front_m", "Upper Control Arm", "Location Chassis Front"),
        ("uca_rear_m", "Upper Control Arm", "Location Chassis Back"),
        ("uca_outer_m", "Upper Control Arm", "Location Upright"),
        ("tierod_inner_m", "Tierod", "Location Chassis"),
        ("tierod_outer_m", "Tierod", "Location Upright"),
        ("spring_upper_m", "Spring", "Location Chassis"),
        ("spring_lower_m", "Spring", "Location Arm"),
        ("damper_upper_m", "Shock", "Location Chassis"),
        ("damper_lower_m", "Shock", "Location Arm"),
        ("wheel_center_m", "Spindle", "COM"),
    ] {
        let want = v3(&src[block][field]);
        let got = toml_v3(&hp[key]);
        for i in 0..3 {
            let w = if i == 2 { want[i] - ground } else { want[i] };
            close(got[i], w, 1e-9, key);
        }
    }
    close(hp["tire_radius_m"].as_float().unwrap(), r, 1e-12, "radius");
    let mb = &scene["multibody"];
    // masses and centres round-trip; the unsprung body is upright + spindle
    for (key, block) in [
        ("lower_arm", "Lower Control Arm"),
        ("upper_arm", "Upper Control Arm"),
    ] {
        let p = &mb[key];
        close(
            p["mass_kg"].as_float().unwrap(),
            src[block]["Mass"].as_f64().unwrap(),
            1e-12,
            key,
        );
        let c = toml_v3(&p["com_m"]);
        let want = v3(&src[block]["COM"]);
        for i in 0..3 {
            close(
                c[i],
                if i == 2 { want[i] - ground } else { want[i] },
                1e-9,
                key,
            );
        }
    }
    let (mu, ms) = (
        src["Upright"]["Mass"].as_f64().unwrap(),
        src["Spindle"]["Mass"].as_f64().unwrap(),
    );
    close(
        mb["upright"]["mass_kg"].as_float().unwrap(),
        mu + ms,
        1e-9,
        "unsprung",
    );
    close(
        scene["quarter_car"]["wheel_mass_kg"].as_float().unwrap(),
        mu + ms,
        1e-9,
        "wheel mass",
    );
    // the arms' inertias: Chrono gives them in the arm's frame; the scene's
    // tensor turned back by that frame (computed here) is diagonal with
    // Chrono's moments — the two smaller raised to the flat-body limit where
    // Chrono's break the triangle inequality (both arms of this file do)
    for (key, block, a) in [
        ("lower_arm", "Lower Control Arm", "Lower Control Arm"),
        ("upper_arm", "Upper Control Arm", "Upper Control Arm"),
    ] {
        let b = &src[a];
        let rot = arm_frame(
            v3(&b["Location Chassis Front"]),
            v3(&b["Location Chassis Back"]),
            v3(&b["Location Upright"]),
        );
        let i = scene_tensor(&mb[key]["inertia_kg_m2"]);
        let body = mat_mul(&transpose(&rot), &mat_mul(&i, &rot));
        let m = v3(&src[block]["Moments of Inertia"]);
        let excess = m[2] - m[0] - m[1];
        assert!(excess > 0.0, "{key}: the file's moments are unphysical");
        let want = [m[0] + excess / 2.0, m[1] + excess / 2.0, m[2]];
        for (r, row) in body.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                let w = if r == c { want[r] } else { 0.0 };
                close(*v, w, 1e-9, &format!("{key} [{r}][{c}]"));
            }
        }
    }
    // the sprung mass chosen holds the design pose: loads' Newton solve stays there
    let loads = wishbone_json(dir.path(), &["loads", "out.toml", "--json"]);
    let eq = &loads["multibody"]["static_equilibrium"];
    assert!(eq["wheel_travel_m"].as_f64().unwrap().abs() < 1e-9, "{eq}");
    let body = mb["body_mass_kg"].as_float().unwrap();
    let arms = mb["lower_arm"]["mass_kg"].as_float().unwrap()
        + mb["upper_arm"]["mass_kg"].as_float().unwrap();
    let total = body + arms + mu + ms;
    close(
        loads["multibody"]["total_mass_kg"].as_f64().unwrap(),
        total,
        1e-9,
        "total mass",
    );
    close(
        eq["tire_force_n"].as_f64().unwrap(),
        total * 9.81,
        1e-6 * total * 9.81,
        "tyre load",
    );
    // the spring: Chrono's free length and curve, δ = −x, F = −f(x)
    close(
        eq["spring_free_length_m"].as_f64().unwrap(),
        src["Spring"]["Free Length"].as_f64().unwrap(),
        1e-12,
        "free length",
    );
    let curve = src["Spring"]["Spring Curve Data"].as_array().unwrap();
    let delta =
        eq["spring_free_length_m"].as_f64().unwrap() - eq["spring_length_m"].as_f64().unwrap();
    let x = -delta;
    let k = curve
        .windows(2)
        .find(|w| (w[0][0].as_f64().unwrap()..=w[1][0].as_f64().unwrap()).contains(&x))
        .expect("the design deflection is inside the curve");
    let (x0, f0, x1, f1) = (
        k[0][0].as_f64().unwrap(),
        k[0][1].as_f64().unwrap(),
        k[1][0].as_f64().unwrap(),
        k[1][1].as_f64().unwrap(),
    );
    let f = f0 + (f1 - f0) * (x - x0) / (x1 - x0);
    close(
        eq["spring_force_n"].as_f64().unwrap(),
        -f,
        1e-6 * f.abs(),
        "spring force",
    );
    // the multibody runs: its modes, and a bump
    let modes = wishbone_json(
        dir.path(),
        &["modes", "out.toml", "--json", "--model", "multibody"],
    );
    let w = &modes["models"][0]["natural_frequencies_hz"];
    assert!(w[0].as_f64().unwrap() > 0.3 && w[1].as_f64().unwrap() > w[0].as_f64().unwrap());
    let sim = wishbone_json(
        dir.path(),
        &[
            "simulate",
            "out.toml",
            "--model",
            "multibody",
            "--speed-kmh",
            "20",
            "--duration-s",
            "1",
            "--json",
        ],
    );
    assert_eq!(sim["runs"][0]["completed"], true);
    // the shock
    close(
        scene["damping"]["coefficient_n_s_per_m"]
            .as_float()
            .unwrap(),
        src["Shock"]["Damping Coefficient"].as_f64().unwrap(),
        1e-9,
        "shock",
    );
}

#[test]
fn the_generic_double_wishbone_imports_with_a_given_ground_and_masses() {
    let dir = tempfile::tempdir().unwrap();
    let file = fixture("DoubleWishbone.json");
    let src = json(&file);
    let scene = import(
        dir.path(),
        &file,
        &[
            "--ground-z",
            "-0.45",
            "--body-mass-kg",
            "500",
            "--wheel-mass-kg",
            "60",
        ],
    );
    let hp = &scene["hardpoints"];
    let wc = v3(&src["Spindle"]["COM"]);
    let got = toml_v3(&hp["wheel_center_m"]);
    close(got[2], wc[2] + 0.45, 1e-12, "wheel centre z");
    // the radius is the wheel centre's height (camber 0)
    close(
        hp["tire_radius_m"].as_float().unwrap(),
        wc[2] + 0.45,
        1e-9,
        "radius",
    );
    let mb = &scene["multibody"];
    close(mb["body_mass_kg"].as_float().unwrap(), 500.0, 0.0, "body");
    close(
        scene["quarter_car"]["body_mass_kg"].as_float().unwrap(),
        500.0,
        0.0,
        "body",
    );
    let unsprung =
        src["Upright"]["Mass"].as_f64().unwrap() + src["Spindle"]["Mass"].as_f64().unwrap() + 60.0;
    close(
        mb["upright"]["mass_kg"].as_float().unwrap(),
        unsprung,
        1e-9,
        "unsprung",
    );
    // the linear spring: the coil rate in quarter_car, the free length in [multibody]
    close(
        scene["quarter_car"]["spring_rate_n_per_m"]
            .as_float()
            .unwrap(),
        src["Spring"]["Spring Coefficient"].as_f64().unwrap(),
        1e-6,
        "coil",
    );
    let loads = wishbone_json(dir.path(), &["loads", "out.toml", "--json"]);
    let eq = &loads["multibody"]["static_equilibrium"];
    close(
        eq["spring_free_length_m"].as_f64().unwrap(),
        src["Spring"]["Free Length"].as_f64().unwrap(),
        1e-12,
        "free length",
    );
    // with the given mass the corner settles where spring and weight balance
    let k = src["Spring"]["Spring Coefficient"].as_f64().unwrap();
    close(
        eq["spring_force_n"].as_f64().unwrap(),
        k * (eq["spring_free_length_m"].as_f64().unwrap()
            - eq["spring_length_m"].as_f64().unwrap()),
        1e-6,
        "spring law",
    );
    let modes = wishbone_json(dir.path(), &["modes", "out.toml", "--json"]);
    let names: Vec<&str> = modes["models"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["rigid", "fe", "fe_loaded", "multibody"]);
}

/// "Vehicle-Frame Inertia": true takes the tensors as they are, the
/// products' sign flipped to the scene's ∫xy dm.
#[test]
fn vehicle_frame_inertias_are_taken_as_given() {
    let dir = tempfile::tempdir().unwrap();
    let mut src = json(&fixture("DoubleWishbone.json"));
    src["Vehicle-Frame Inertia"] = Value::Bool(true);
    src["Upper Control Arm"]["Moments of Inertia"] = serde_json::json!([0.03, 0.04, 0.06]);
    src["Upper Control Arm"]["Products of Inertia"] = serde_json::json!([0.001, -0.002, 0.003]);
    src["Lower Control Arm"]["Moments of Inertia"] = serde_json::json!([0.4, 0.5, 0.8]);
    let path = dir.path().join("vf.json");
    std::fs::write(&path, serde_json::to_string_pretty(&src).unwrap()).unwrap();
    let scene = import(
        dir.path(),
        &path,
        &["--tire-radius-m", "0.45", "--body-mass-kg", "400"],
    );
    let i: Vec<f64> = scene["multibody"]["upper_arm"]["inertia_kg_m2"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_float().unwrap())
        .collect();
    for (got, want) in i.iter().zip([0.03, 0.04, 0.06, -0.001, 0.002, -0.003]) {
        close(*got, want, 1e-12, "upper arm");
    }
}

#[test]
fn bad_chrono_input_exits_2_naming_the_file_and_field() {
    let dir = tempfile::tempdir().unwrap();
    let good = json(&fixture("DoubleWishbone.json"));
    let write = |name: &str, v: &Value| {
        let p = dir.path().join(name);
        std::fs::write(&p, serde_json::to_string_pretty(v).unwrap()).unwrap();
        p
    };
    let mut cases: Vec<(PathBuf, Vec<&str>, &str, &str)> = Vec::new();
    let not_json = dir.path().join("not.json");
    std::fs::write(&not_json, "{ \"Template\": ").unwrap();
    cases.push((
        not_json,
        vec!["--tire-radius-m", "0.45"],
        "not.json",
        "not valid JSON",
    ));
    let mut v = good.clone();
    v["Template"] = Value::from("MacPhersonStrut");
    cases.push((
        write("strut.json", &v),
        vec!["--tire-radius-m", "0.45"],
        "Template",
        "only Chrono's `DoubleWishbone`",
    ));
    let mut v = good.clone();
    v["Spring"].as_object_mut().unwrap().remove("Free Length");
    cases.push((
        write("nofree.json", &v),
        vec!["--tire-radius-m", "0.45"],
        "Spring.Free Length",
        "missing",
    ));
    let mut v = good.clone();
    v["Lower Control Arm"]["Mass"] = Value::from(-3.0);
    cases.push((
        write("negmass.json", &v),
        vec!["--tire-radius-m", "0.45"],
        "Lower Control Arm.Mass",
        "must be > 0",
    ));
    let mut v = good.clone();
    v["Spring"]
        .as_object_mut()
        .unwrap()
        .remove("Spring Coefficient");
    v["Spring"]["Spring Curve Data"] = serde_json::json!([[0.0, 0.0], [-0.1, 100.0]]);
    cases.push((
        write("curve.json", &v),
        vec!["--tire-radius-m", "0.45"],
        "Spring.Spring Curve Data",
        "not monotonic",
    ));
    let mut v = good.clone();
    v["Upper Control Arm"]["Location Upright"] =
        v["Upper Control Arm"]["Location Chassis Front"].clone();
    cases.push((
        write("line.json", &v),
        vec!["--tire-radius-m", "0.45"],
        "Upper Control Arm.Location Upright",
        "on a line",
    ));
    let file = fixture("DoubleWishbone.json");
    cases.push((file.clone(), vec![], "--tire-radius-m", "no tyre"));
    cases.push((
        file.clone(),
        vec!["--tire-radius-m", "0.45", "--body-mass-kg=-1"],
        "--body-mass-kg",
        "must be > 0",
    ));
    cases.push((
        file.clone(),
        vec!["--tire-radius-m", "0.45", "--wheel-mass-kg=0"],
        "--wheel-mass-kg",
        "must be > 0",
    ));
    for (path, extra, field, problem) in &cases {
        let mut a = vec!["import", "chrono", path.to_str().unwrap()];
        a.extend(extra.iter().copied());
        a.extend(["--out", "bad.toml"]);
        let out = run_in(dir.path(), &a);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{path:?} {extra:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(
            err.contains(path.file_name().unwrap().to_str().unwrap()),
            "{err}"
        );
        assert!(err.contains(field), "want {field}: {err}");
        assert!(err.contains(problem), "want {problem}: {err}");
        assert!(!dir.path().join("bad.toml").exists(), "nothing written");
    }
}
