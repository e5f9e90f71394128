//! The model `multibody` (issue 18) through the commands, on
//! `scenes/passenger_car.toml` (which has a `[multibody]` table): `loads`'
//! static equilibrium against the Newton balance of each part computed here
//! from the scene's own numbers, `modes` against the rigid model's closed
//! form where the two must agree (the thesis' parallelogram corner, massless
//! arms, no preload), `simulate`'s peaks and RMS against its own CSV, a run
//! that leaves the linkage's reach (exit 5, samples kept), and bad input for
//! each new key (exit 2, file and key named, no panic).

use crate::util::{rel, run, run_json, scene_path};
use serde_json::Value;

const G: f64 = 9.81;

pub(crate) fn scene() -> String {
    scene_path("passenger_car.toml")
        .to_str()
        .unwrap()
        .to_string()
}

pub(crate) fn thesis() -> String {
    scene_path("thesis.toml").to_str().unwrap().to_string()
}

/// The `--set` overrides that make both arms massless (and inertia-free).
pub(crate) fn massless_arms() -> (String, String) {
    let massless = |arm: &str| {
        format!(
            "multibody.{arm}={{mass_kg=0.0,com_m=[0.0,0.3,0.3],inertia_kg_m2=[0.0,0.0,0.0,0.0,0.0,0.0]}}"
        )
    };
    (massless("lower_arm"), massless("upper_arm"))
}

fn v3(v: &Value) -> [f64; 3] {
    let a = v.as_array().expect("an [x, y, z]");
    [0, 1, 2].map(|i| a[i].as_f64().unwrap())
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    a.map(|x| x / n)
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// The scene's hardpoints, from the TOML itself.
fn hardpoint(name: &str) -> [f64; 3] {
    let text = std::fs::read_to_string(scene_path("passenger_car.toml")).unwrap();
    let t: toml::Table = text.parse().unwrap();
    let a = t["hardpoints"][name].as_array().unwrap();
    [0, 1, 2].map(|i| a[i].as_float().unwrap())
}

#[test]
fn loads_statics_balance_every_part() {
    let doc = run_json(&["loads", &scene(), "--json"]);
    let eq = &doc["multibody"]["static_equilibrium"];
    let j = &eq["joint_forces_n"];
    // the free length was chosen for the design pose: it stays there
    assert_eq!(eq["free_length_from_equilibrium"], true);
    assert!(eq["wheel_travel_m"].as_f64().unwrap().abs() < 1e-9);
    let (su, sl) = (hardpoint("spring_upper_m"), hardpoint("spring_lower_m"));
    let spring_len = norm(sub(su, sl));
    assert!((eq["spring_length_m"].as_f64().unwrap() - spring_len).abs() < 1e-9);
    // the tyre carries the whole corner: body 400 kg + upright 40 kg + two arms
    let kg_per_m = 7850.0 * 3.5e-4;
    let leg = |a: &str, b: &str| norm(sub(hardpoint(a), hardpoint(b)));
    let lower_kg =
        kg_per_m * (leg("lca_front_m", "lca_outer_m") + leg("lca_rear_m", "lca_outer_m"));
    let upper_kg =
        kg_per_m * (leg("uca_front_m", "uca_outer_m") + leg("uca_rear_m", "uca_outer_m"));
    let (body_kg, upright_kg) = (400.0, 40.0);
    let total = body_kg + upright_kg + lower_kg + upper_kg;
    assert!(rel(doc["multibody"]["total_mass_kg"].as_f64().unwrap(), total) < 1e-12);
    let tire = eq["tire_force_n"].as_f64().unwrap();
    assert!(rel(tire, total * G) < 1e-9, "tyre {tire} vs {}", total * G);
    // the upright: ball joints + tie rod (−τ·ê_T, ê_T rack → upright) + tyre + weight = 0
    let e_t = unit(sub(
        hardpoint("tierod_outer_m"),
        hardpoint("tierod_inner_m"),
    ));
    let tau = j["tierod_n"].as_f64().unwrap();
    let (fb, fa) = (v3(&j["lca_outer"]), v3(&j["uca_outer"]));
    for i in 0..3 {
        let vertical = if i == 2 { tire - upright_kg * G } else { 0.0 };
        let sum = fb[i] + fa[i] - tau * e_t[i] + vertical;
        assert!(sum.abs() < 1e-6, "upright balance [{i}]: {sum} N");
    }
    // the lower arm: pivots (body on arm) − ball joint + spring on its seat + weight = 0
    let spring = eq["spring_force_n"].as_f64().unwrap();
    let u = unit(sub(su, sl));
    let (lf, lr) = (v3(&j["lca_front"]), v3(&j["lca_rear"]));
    for i in 0..3 {
        let weight = if i == 2 { -lower_kg * G } else { 0.0 };
        let sum = lf[i] + lr[i] - fb[i] - spring * u[i] + weight;
        assert!(sum.abs() < 1e-6, "lower arm balance [{i}]: {sum} N");
    }
    // the upper arm: pivots − ball joint + weight = 0
    let (uf, ur) = (v3(&j["uca_front"]), v3(&j["uca_rear"]));
    for i in 0..3 {
        let weight = if i == 2 { -upper_kg * G } else { 0.0 };
        let sum = uf[i] + ur[i] - fa[i] + weight;
        assert!(sum.abs() < 1e-6, "upper arm balance [{i}]: {sum} N");
    }
    // the table says it, and says why the free length is what it is
    let (out, _dir) = run(&["loads", &scene()]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("Multibody corner at rest under gravity"),
        "{text}"
    );
    assert!(text.contains("chosen so that the design pose is in static equilibrium"));
    // a given free length is used as given
    let doc = run_json(&[
        "loads",
        &scene(),
        "--json",
        "--set",
        "multibody.spring={free_length_m=0.58}",
    ]);
    let eq = &doc["multibody"]["static_equilibrium"];
    assert_eq!(eq["free_length_from_equilibrium"], false);
    assert_eq!(eq["spring_free_length_m"].as_f64().unwrap(), 0.58);
    assert!(
        eq["wheel_travel_m"].as_f64().unwrap() < 0.0,
        "a longer spring lifts the body"
    );
}

/// The thesis' parallelogram corner with massless arms and (almost) no
/// gravity: the multibody's frequencies equal the rigid model's closed form.
#[test]
fn modes_match_the_rigid_closed_form_on_the_thesis_corner() {
    let (lower, upper) = massless_arms();
    let doc = run_json(&[
        "modes",
        &thesis(),
        "--json",
        "--model",
        "rigid",
        "--model",
        "multibody",
        "--set",
        &lower,
        "--set",
        &upper,
        "--set",
        "vehicle.gravity_m_s2=1e-9",
    ]);
    let models = doc["models"].as_array().unwrap();
    assert_eq!(models.len(), 2);
    assert_eq!(models[1]["name"], "multibody");
    // the rigid closed form of eq 3.31: the 2-DOF quarter car with the wheel rate
    let s = &doc["suspension"];
    let k = s["wheel_rate_n_per_m"].as_f64().unwrap();
    let kt = s["tire_rate_n_per_m"].as_f64().unwrap();
    let text = std::fs::read_to_string(scene_path("thesis.toml")).unwrap();
    let t: toml::Table = text.parse().unwrap();
    let q = &t["quarter_car"];
    let (mb, mw) = (
        q["body_mass_kg"].as_float().unwrap(),
        q["wheel_mass_kg"].as_float().unwrap(),
    );
    let (a, b, c) = (mb * mw, -(mb * (k + kt) + mw * k), k * kt);
    let d = (b * b - 4.0 * a * c).sqrt();
    let closed = [((-b - d) / (2.0 * a)).sqrt(), ((-b + d) / (2.0 * a)).sqrt()];
    let w = |m: &Value, i: usize| m["natural_frequencies_rad_s"][i].as_f64().unwrap();
    for (i, c) in closed.iter().enumerate() {
        assert!(rel(w(&models[0], i), *c) < 1e-9, "rigid {i}");
        assert!(
            rel(w(&models[1], i), *c) < 1e-9,
            "multibody mode {i}: {} vs {c}",
            w(&models[1], i)
        );
    }
    // explicit Rayleigh coefficients put no damper on the multibody
    assert!(models[1]["damping_ratios"][0].as_f64().unwrap().abs() < 1e-9);
}

#[test]
fn modes_of_the_passenger_car_list_the_multibody_last() {
    let doc = run_json(&["modes", &scene(), "--json"]);
    let models = doc["models"].as_array().unwrap();
    let names: Vec<&str> = models.iter().map(|m| m["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["rigid", "fe", "fe_loaded", "multibody"]);
    let m = &models[3];
    assert_eq!(m["dof_count"], 2);
    // the frequencies are those of the printed M and K with the printed C
    // (ξ from the complex eigenvalues): check ω_n² ζ-free via det(K − ω²M)
    // with the damping removed
    let undamped = run_json(&[
        "modes",
        &scene(),
        "--json",
        "--model",
        "multibody",
        "--set",
        "damping.ratio=0.0",
    ]);
    let u = &undamped["models"][0];
    let mat =
        |v: &Value| -> [[f64; 2]; 2] { [0, 1].map(|r| [0, 1].map(|c| v[r][c].as_f64().unwrap())) };
    let mm = mat(&u["linearised"]["mass_kg"]);
    let kk = mat(&u["linearised"]["stiffness_n_per_m"]);
    let a = mm[0][0] * mm[1][1] - mm[0][1] * mm[1][0];
    let b =
        -(mm[0][0] * kk[1][1] + mm[1][1] * kk[0][0] - mm[0][1] * kk[1][0] - mm[1][0] * kk[0][1]);
    let c = kk[0][0] * kk[1][1] - kk[0][1] * kk[1][0];
    let d = (b * b - 4.0 * a * c).sqrt();
    let closed = [((-b - d) / (2.0 * a)).sqrt(), ((-b + d) / (2.0 * a)).sqrt()];
    for (i, w) in closed.iter().enumerate() {
        let got = u["natural_frequencies_rad_s"][i].as_f64().unwrap();
        assert!(rel(got, *w) < 1e-7, "mode {i}: {got} vs {w}");
        // the undamped shape: (K − ω²M)·φ = 0
        let phi = [
            u["modes"][i]["shape"]["body.z"].as_f64().unwrap(),
            u["modes"][i]["shape"]["wheel.travel"].as_f64().unwrap(),
        ];
        let r0 = (kk[0][0] - w * w * mm[0][0]) * phi[0] + (kk[0][1] - w * w * mm[0][1]) * phi[1];
        assert!(
            r0.abs() < 1e-6 * kk[0][0].abs().max(kk[1][1].abs()),
            "shape {i}"
        );
    }
    // the damped body mode: the sized damper gives the rigid model's ξ = 0.3 nearly
    let xi = m["damping_ratios"][0].as_f64().unwrap();
    assert!((0.2..0.4).contains(&xi), "{xi}");
    let (out, _dir) = run(&["modes", &scene()]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("model `multibody`"), "{text}");
}

fn csv_rows(path: &std::path::Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = crate::util::csv_table(&text).into_iter();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (header, rows)
}

#[test]
fn simulate_peaks_and_rms_are_those_of_its_own_csv() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("mb.csv");
    let (out, _d) = run(&[
        "simulate",
        &scene(),
        "--model",
        "multibody",
        "--speed-kmh",
        "30",
        "--duration-s",
        "1.5",
        "--set",
        "road={profile=\"bump\",length_m=0.5,height_m=0.04,start_m=2.0}",
        "--json",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    let runs = doc["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 1);
    let r = &runs[0];
    assert_eq!(r["model"], "multibody");
    assert_eq!(r["completed"], true);
    assert!(r["static_equilibrium"]["joint_forces_n"]["lca_outer"].is_array());
    let (header, rows) = csv_rows(&csv);
    assert_eq!(rows.len(), r["steps"].as_u64().unwrap() as usize);
    for col in [
        "body_displacement_m",
        "wheel_displacement_m",
        "tire_force_n",
        "spring_force_n",
        "damper_force_n",
        "camber_deg",
        "toe_deg",
        "half_track_change_m",
        "joint_force_lca_outer_z_n",
        "joint_force_uca_rear_x_n",
        "tierod_force_n",
    ] {
        let i = header
            .iter()
            .position(|h| h == col)
            .unwrap_or_else(|| panic!("{col}"));
        let v: Vec<f64> = rows.iter().map(|r| r[i].parse().unwrap()).collect();
        let peak = v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let rms = (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
        let (p, q) = (
            r["peak"][col].as_f64().unwrap(),
            r["rms"][col].as_f64().unwrap(),
        );
        assert!(rel(p, peak) < 1e-12, "{col} peak {p} vs {peak}");
        assert!(rel(q, rms) < 1e-9, "{col} rms {q} vs {rms}");
    }
    // the bump moves the wheel: a response, starting from rest
    assert!(r["peak"]["wheel_displacement_m"].as_f64().unwrap() > 0.01);
    let first_tire = rows[0][header.iter().position(|h| h == "tire_force_n").unwrap()]
        .parse::<f64>()
        .unwrap();
    assert_eq!(first_tire, 0.0);
}

#[test]
fn a_run_that_leaves_the_reach_keeps_its_samples_and_exits_5() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("mb.csv");
    let (out, _d) = run(&[
        "simulate",
        &scene(),
        "--model",
        "multibody",
        "--speed-kmh",
        "40",
        "--duration-s",
        "1",
        "--set",
        "road={profile=\"bump\",length_m=0.5,height_m=0.6,start_m=1.0}",
        "--json",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(5));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("leaves the linkage's reach"), "{err}");
    assert!(err.contains("passenger_car.toml"), "{err}");
    assert!(!err.contains("panicked"));
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    let r = &doc["runs"][0];
    assert_eq!(r["completed"], false);
    let steps = r["steps"].as_u64().unwrap() as usize;
    assert!(steps > 10);
    let (_, rows) = csv_rows(&csv);
    assert_eq!(rows.len(), steps);
}

/// Each new key broken: exit 2, one line naming the file and the key and
/// the constraint, no panic.
#[test]
fn bad_multibody_keys_exit_2_naming_file_and_key() {
    let part = |arm: &str, mass: f64, inertia: &str| {
        format!("multibody.{arm}={{mass_kg={mass:?},com_m=[0.0,0.6,0.2],inertia_kg_m2={inertia}}}")
    };
    let cases: Vec<(String, &str, &str)> = vec![
        (
            part("lower_arm", -1.0, "[0.1,0.1,0.1,0.0,0.0,0.0]"),
            "multibody.lower_arm.mass_kg",
            "≥ 0",
        ),
        (
            part("upper_arm", 2.0, "[-0.1,0.1,0.1,0.0,0.0,0.0]"),
            "multibody.upper_arm.inertia_kg_m2",
            "not positive definite",
        ),
        (
            part("upright", 20.0, "[1.0,0.1,0.1,0.0,0.0,0.0]"),
            "multibody.upright.inertia_kg_m2",
            "triangle inequality",
        ),
        (
            part("upright", 0.0, "[0.0,0.0,0.0,0.0,0.0,0.0]"),
            "multibody.upright.mass_kg",
            "> 0",
        ),
        (
            "multibody.body_mass_kg=0.0".into(),
            "multibody.body_mass_kg",
            "> 0",
        ),
        (
            "multibody.spring={deflection_m=[0.0,0.1,0.05],force_n=[0.0,100.0,200.0]}".into(),
            "multibody.spring.deflection_m",
            "not monotonic",
        ),
        (
            "multibody.spring={deflection_m=[0.0,0.1],force_n=[0.0,100.0,200.0]}".into(),
            "multibody.spring.force_n",
            "pair up",
        ),
        (
            "multibody.spring={deflection_m=[0.0,0.1]}".into(),
            "multibody.spring.force_n",
            "missing",
        ),
        (
            "multibody.spring={free_length_m=-0.5}".into(),
            "multibody.spring.free_length_m",
            "> 0",
        ),
        (
            "multibody.spring={free_length_m=0.1}".into(),
            "multibody.spring.free_length_m",
            "the search reached wheel travel",
        ),
        (
            "quarter_car.tire_damping_n_s_per_m=-3.0".into(),
            "quarter_car.tire_damping_n_s_per_m",
            "≥ 0",
        ),
        (
            "multibody.upright={mass_kg=20.0}".into(),
            "multibody.upright",
            "missing field",
        ),
        ("multibody.mass=3.0".into(), "multibody", "unknown field"),
    ];
    for (set, key, problem) in &cases {
        let (out, _d) = run(&["modes", &scene(), "--set", set]);
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(out.status.code(), Some(2), "{set}: {err}");
        assert!(!err.contains("panicked"), "{set}: {err}");
        assert!(err.starts_with("error: "), "{set}: {err}");
        assert!(err.contains("passenger_car.toml"), "{set}: {err}");
        assert!(err.contains(key), "{set}: want {key}: {err}");
        assert!(err.contains(problem), "{set}: want {problem}: {err}");
    }
    // tyre damping without a [multibody] table, and --model multibody without one
    let (out, _d) = run(&[
        "modes",
        &thesis(),
        "--set",
        "quarter_car.tire_damping_n_s_per_m=10.0",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8(out.stderr)
            .unwrap()
            .contains("quarter_car.tire_damping_n_s_per_m")
    );
    let (out, _d) = run(&["simulate", &thesis(), "--model", "multibody"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("thesis.toml: multibody:"), "{err}");
}

/// `quarter_car.tire_damping_n_s_per_m` reaches the multibody: the wheel
/// hop's damping rises, and the linearised C gains the tyre's c_t on the
/// wheel's vertical motion (z_b + s: c_t on every entry).
#[test]
fn tyre_damping_damps_the_wheel_hop() {
    let modes = |set: &str| {
        let doc = run_json(&[
            "modes",
            &scene(),
            "--json",
            "--model",
            "multibody",
            "--set",
            set,
        ]);
        doc["models"][0].clone()
    };
    let (without, with) = (
        modes("quarter_car.tire_damping_n_s_per_m=0.0"),
        modes("quarter_car.tire_damping_n_s_per_m=500.0"),
    );
    let xi = |m: &Value| m["damping_ratios"][1].as_f64().unwrap();
    assert!(
        xi(&with) > xi(&without) + 0.01,
        "{} vs {}",
        xi(&with),
        xi(&without)
    );
    for (r, c) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
        let c0 = without["linearised"]["damping_n_s_per_m"][r][c]
            .as_f64()
            .unwrap();
        let c1 = with["linearised"]["damping_n_s_per_m"][r][c]
            .as_f64()
            .unwrap();
        assert!((c1 - c0 - 500.0).abs() < 1e-6, "C[{r}][{c}]: {c1} − {c0}");
    }
}
