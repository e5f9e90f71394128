//! The analysis commands (`frf`, `speed-map`, `load-sweep`, `comfort`) of the
//! real binary, each printed number checked against a source of its own: a
//! closed form derived here, the time integrators of `wishbone simulate`, the
//! `modes` command, Euler's column formula, or a time-domain W_k filter.

use crate::closed_form::{closed_form, data};
use crate::util::{rel, run, run_json, scene_path};
use nalgebra::Complex;
use serde_json::Value;
use std::f64::consts::PI;
use std::sync::OnceLock;
use wishbone::analysis::iso2631::weighted_rms_m_per_s2;

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn model<'a>(doc: &'a Value, name: &str) -> &'a Value {
    doc["models"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == name)
        .unwrap_or_else(|| panic!("no model {name}"))
}

const CHANNELS: [&str; 5] = [
    "body_displacement",
    "wheel_displacement",
    "body_acceleration",
    "suspension_deflection",
    "tire_force",
];

fn complex_at(channel: &Value, j: usize) -> Complex<f64> {
    Complex::from_polar(
        channel["magnitude"][j].as_f64().unwrap(),
        channel["phase_rad"][j].as_f64().unwrap(),
    )
}

/// The 2-DOF frequency response equals the closed form at every
/// grid point (≤ 1e-9 relative, magnitude and phase together); the marked
/// natural frequencies are the roots of m_c m_t ω⁴ − (m_c(k/4 + k_t) + m_t k/4) ω² + (k/4) k_t = 0;
/// the damping curve is eq 3.37.
#[test]
fn frf_of_the_rigid_model_equals_the_closed_form() {
    let doc = run_json(&[
        "frf",
        "--json",
        "--model",
        "rigid",
        "--f-min-hz",
        "0.05",
        "--f-max-hz",
        "200",
        "--points",
        "500",
    ]);
    let m = model(&doc, "rigid");
    let f = floats(&m["frequencies_hz"]);
    assert_eq!(f.len(), 500);
    assert!(rel(f[0], 0.05) < 1e-14 && rel(f[499], 200.0) < 1e-12);
    let mut worst = 0.0f64;
    for (j, &fj) in f.iter().enumerate() {
        let expected = closed_form(2.0 * PI * fj);
        for (name, e) in CHANNELS.iter().zip(expected) {
            worst = worst.max((complex_at(&m["channels"][name], j) - e).norm() / e.norm());
        }
    }
    eprintln!("rigid FRF vs closed form: worst relative error {worst:.2e}");
    assert!(worst <= 1e-9, "{worst:e}");

    let k4 = data().k_n_m / 4.0;
    let (a, b, c) = (
        data().mc_kg * data().mt_kg,
        -(data().mc_kg * (k4 + data().kt_n_m) + data().mt_kg * k4),
        k4 * data().kt_n_m,
    );
    let disc = (b * b - 4.0 * a * c).sqrt();
    let roots = [
        ((-b - disc) / (2.0 * a)).sqrt(),
        ((-b + disc) / (2.0 * a)).sqrt(),
    ];
    let marked = m["resonances"].as_array().unwrap();
    assert_eq!(marked.len(), 2);
    for (r, w) in marked.iter().zip(roots) {
        assert!(rel(r["omega_rad_s"].as_f64().unwrap(), w) < 1e-9);
        let e = closed_form(w);
        let h = Complex::from_polar(
            r["body_displacement"]["magnitude"].as_f64().unwrap(),
            r["body_displacement"]["phase_rad"].as_f64().unwrap(),
        );
        assert!((h - e[0]).norm() / e[0].norm() < 1e-9);
    }
    let curve = &m["damping_curve"];
    for (w, xi) in floats(&curve["frequencies_rad_s"])
        .iter()
        .zip(floats(&curve["damping_ratios"]))
    {
        assert!(rel(xi, data().a1_per_s / (2.0 * w) + data().a2_s * w / 2.0) < 1e-12);
    }
    assert!(
        rel(
            curve["minimum_rad_s"].as_f64().unwrap(),
            (data().a1_per_s / data().a2_s).sqrt()
        ) < 1e-12
    );
}

/// `wishbone simulate --json --output-hz 2000 --duration-s 10` at 80 and 120 km/h, once.
fn simulated() -> &'static Value {
    static DOC: OnceLock<Value> = OnceLock::new();
    DOC.get_or_init(|| {
        run_json(&[
            "simulate",
            "--json",
            "--output-hz",
            "2000",
            "--duration-s",
            "10",
            "--speed-kmh",
            "80",
            "--speed-kmh",
            "120",
        ])
    })
}

fn simulated_amplitude(model: &str, speed_kmh: f64, key: &str) -> f64 {
    let runs = simulated()["runs"].as_array().unwrap();
    let r = runs
        .iter()
        .find(|r| r["model"] == model && r["speed_kmh"].as_f64() == Some(speed_kmh))
        .unwrap();
    r["steady_state_amplitude"][key].as_f64().unwrap()
}

const AMPLITUDE_KEYS: [(&str, &str); 5] = [
    ("body_displacement", "body_displacement_m"),
    ("wheel_displacement", "wheel_displacement_m"),
    ("body_acceleration", "body_acceleration_m_s2"),
    ("suspension_deflection", "suspension_deflection_m"),
    ("tire_force", "tire_force_n"),
];

/// The time-domain steady-state amplitudes lie on the frequency
/// response curve at 80 and 120 km/h (≤ 0.05 %), for every model and channel.
/// The grid is given its ends at the two excitation frequencies ω_e = 2πV/L_r.
#[test]
fn time_domain_amplitudes_lie_on_the_frf() {
    let fe = |v: f64| v / 3.6 / data().wavelength_m;
    let (f80, f120) = (format!("{:?}", fe(80.0)), format!("{:?}", fe(120.0)));
    let doc = run_json(&[
        "frf",
        "--json",
        "--f-min-hz",
        &f80,
        "--f-max-hz",
        &f120,
        "--points",
        "2",
    ]);
    let mut worst = 0.0f64;
    for name in ["rigid", "fe", "fe_loaded"] {
        let m = model(&doc, name);
        for (j, speed) in [(0, 80.0), (1, 120.0)] {
            for (channel, key) in AMPLITUDE_KEYS {
                let curve =
                    m["channels"][channel]["magnitude"][j].as_f64().unwrap() * data().amplitude_m;
                let sim = simulated_amplitude(name, speed, key);
                let e = rel(sim, curve);
                assert!(
                    e <= 5e-4,
                    "{name} {speed} km/h {key}: simulate {sim} vs FRF {curve} ({e:.2e})"
                );
                worst = worst.max(e);
            }
        }
    }
    eprintln!("simulate vs FRF at 80/120 km/h: worst relative difference {worst:.2e}");
}

/// The speed map at 80 and 120 km/h equals `simulate`'s amplitudes
/// (≤ 0.05 %); each mode's exciting speed is V = ω_n L_r/(2π) with ω_n from
/// `wishbone modes`.
#[test]
fn speed_map_matches_simulate_and_marks_mode_speeds() {
    let doc = run_json(&["speed-map", "--json"]);
    assert_eq!(
        doc["road"]["wavelength_m"].as_f64(),
        Some(data().wavelength_m)
    );
    let modes = run_json(&["modes", "--json"]);
    let mut worst = 0.0f64;
    for name in ["rigid", "fe", "fe_loaded"] {
        let m = model(&doc, name);
        let speeds = floats(&m["speeds_kmh"]);
        assert_eq!(speeds.len(), 196);
        assert!(rel(speeds[0], 5.0) < 1e-15 && rel(speeds[195], 200.0) < 1e-15);
        for speed in [80.0, 120.0] {
            let j = speeds
                .iter()
                .position(|&v| v == speed)
                .expect("the 1 km/h grid holds 80 and 120");
            assert!(
                rel(
                    m["excitation_rad_s"][j].as_f64().unwrap(),
                    2.0 * PI * speed / 3.6 / data().wavelength_m
                ) < 1e-14
            );
            for (_, key) in AMPLITUDE_KEYS {
                let e = rel(
                    m[key][j].as_f64().unwrap(),
                    simulated_amplitude(name, speed, key),
                );
                assert!(e <= 5e-4, "{name} {speed} {key}: {e:.2e}");
                worst = worst.max(e);
            }
        }
        let omega = floats(&model(&modes, name)["natural_frequencies_rad_s"]);
        let marked = m["mode_speeds"].as_array().unwrap();
        assert_eq!(marked.len(), omega.len());
        for (s, w) in marked.iter().zip(&omega) {
            let v = w * data().wavelength_m / (2.0 * PI) * 3.6;
            assert!(rel(s["speed_kmh"].as_f64().unwrap(), v) < 1e-12);
            assert_eq!(s["in_range"].as_bool(), Some((5.0..=200.0).contains(&v)));
        }
    }
    eprintln!("speed map vs simulate at 80/120 km/h: worst relative difference {worst:.2e}");
}

/// The thesis' loaded case sits on the thesis scene's sweep at
/// λ = 1. The `fe_loaded` case is swept along the Table 4.3 80 km/h forces
/// (A_x = 2927 N, −B_x = −12009 N); at λ = 1 its frequencies are those of the
/// `fe_loaded` model of `wishbone modes`, at λ = 0 those of `fe`.
#[test]
fn thesis_loaded_case_sits_on_the_sweep_at_unit_load() {
    let doc = run_json(&["load-sweep", "--json", "--case", "fe_loaded"]);
    let modes = run_json(&["modes", "--json"]);
    let case = &doc["cases"][0];
    assert_eq!(case["name"], "fe_loaded");
    assert_eq!(case["link_axial_forces_n"]["upper"].as_f64(), Some(2927.0));
    assert_eq!(
        case["link_axial_forces_n"]["lower"].as_f64(),
        Some(-12009.0)
    );
    let unit = case["unit_load_index"].as_u64().unwrap() as usize;
    assert_eq!(case["load_factors"][unit].as_f64(), Some(1.0));
    for (row, name) in [(unit, "fe_loaded"), (0, "fe")] {
        let swept = floats(&case["natural_frequencies_rad_s"][row]);
        let solved = floats(&model(&modes, name)["natural_frequencies_rad_s"]);
        assert_eq!(swept.len(), solved.len());
        for i in 0..4 {
            assert!(
                rel(swept[i], solved[i]) < 1e-9,
                "{name} mode {}: {} vs {}",
                i + 1,
                swept[i],
                solved[i]
            );
        }
    }
    let lambda = case["buckling_load_factor"].as_f64().unwrap();
    assert!(
        lambda > 1.0,
        "the thesis car does not buckle under its own loads"
    );
    for l in case["links"].as_array().unwrap() {
        assert!(rel(l["load_ratio"].as_f64().unwrap(), 1.0 / lambda) < 1e-12);
        assert!(
            rel(
                l["critical_axial_force_n"].as_f64().unwrap(),
                lambda * l["axial_force_n"].as_f64().unwrap()
            ) < 1e-12
        );
    }
    eprintln!("thesis fe_loaded case: λ_cr = {lambda:.4}");
}

/// On the pinned–pinned column (scenes/reference/column.toml,
/// E = 210 GPa, I = 1.2e-7 m⁴, L = 2 m, P = −31 089.25 N) λ_cr = π²EI/(P L²)
/// within 0.5 %; the link's Euler load is π²EI/L²; ω₁² falls linearly with λ
/// to zero at λ_cr (ω₁²(λ) = ω₁²(0)(1 − λ/λ_cr), within 0.5 % of ω₁²(0)),
/// from ω₁(0) = π²√(EI/(ρA L⁴)).
#[test]
fn column_buckles_at_the_euler_load_and_omega_squared_is_linear() {
    let path = scene_path("reference/column.toml");
    let doc = run_json(&[
        "load-sweep",
        path.to_str().unwrap(),
        "--json",
        "--points",
        "40",
    ]);
    let case = &doc["cases"][0];
    let (e, i, l, p) = (2.1e11, 1.2e-7, 2.0, 31089.25);
    let euler = PI * PI * e * i / (l * l);
    let lambda = case["buckling_load_factor"].as_f64().unwrap();
    eprintln!(
        "column λ_cr = {lambda:.6}, Euler {:.6} ({:.2e})",
        euler / p,
        rel(lambda, euler / p)
    );
    assert!(rel(lambda, euler / p) < 5e-3);
    let link = &case["links"][0];
    assert!(rel(link["euler_load_n"].as_f64().unwrap(), euler) < 1e-12);
    assert!(rel(link["euler_ratio"].as_f64().unwrap(), p / euler) < 1e-12);
    assert!(rel(link["length_m"].as_f64().unwrap(), l) < 1e-12);
    let w2: Vec<f64> = case["omega_squared_rad2_s2"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r[0].as_f64().unwrap())
        .collect();
    let w1_exact = PI * PI * (e * i / (7830.0 * 6.0e-4 * l.powi(4))).sqrt();
    assert!(rel(w2[0].sqrt(), w1_exact) < 5e-3);
    let mut worst = 0.0f64;
    for (lf, w) in floats(&case["load_factors"]).iter().zip(&w2) {
        assert!(*lf < lambda);
        worst = worst.max((w - w2[0] * (1.0 - lf / lambda)).abs() / w2[0]);
    }
    eprintln!("column ω₁² vs linear: worst {worst:.2e} of ω₁²(0)");
    assert!(worst < 5e-3);
}

/// The thesis road of the scene with an ISO 8608 road in its place.
fn iso_scene(dir: &std::path::Path, class: &str, seed: u64) -> std::path::PathBuf {
    let text = wishbone::scene::THESIS_SCENE;
    let start = text.find("[road]").unwrap();
    let end = start + text[start..].find("\n\n").unwrap();
    let scene = format!(
        "{}[road]\nprofile = \"iso8608\"\nclass = \"{class}\"\nseed = {seed}{}",
        &text[..start],
        &text[end..]
    );
    let path = dir.join("iso.toml");
    std::fs::write(&path, scene).unwrap();
    path
}

/// A second method for ride comfort: `wishbone simulate` over a seeded ISO
/// 8608 class C road at 80 km/h, its body acceleration through the digital
/// W_k filter (ISO 2631-1 Annex A, bilinear), RMS over one whole period of the
/// generated road (500 m = 22.5 s, after 8 s of settling). The spectral a_w
/// of `wishbone comfort` over the road's band (0.011–2.83 cycles/m at V)
/// must agree within 0.5 % (measured: 0.01 %; the road is a finite sum of
/// harmonics, the integral a trapezoidal rule, the integrator holds the road
/// first-order, the digital W_k is a bilinear approximation).
/// The band `comfort` names must be ISO 2631-1 Annex C's for that a_w.
#[test]
fn comfort_agrees_with_a_time_domain_w_k_filter_on_a_seeded_road() {
    let dir = tempfile::tempdir().unwrap();
    let scene = iso_scene(dir.path(), "C", 8608);
    let v = 80.0 / 3.6;
    let (f_lo, f_hi) = (format!("{:?}", 0.011 * v), format!("{:?}", 2.83 * v));
    let spectral = run_json(&[
        "comfort",
        scene.to_str().unwrap(),
        "--json",
        "--speed-kmh",
        "80",
        "--f-min-hz",
        &f_lo,
        "--f-max-hz",
        &f_hi,
        "--points",
        "4000",
    ]);
    assert_eq!(spectral["road_class"], "C");
    let (settle_s, period_s, fs) = (8.0, 500.0 / v, 1000.0);
    let csv = dir.path().join("iso.csv");
    let duration = format!("{:?}", settle_s + period_s);
    for name in ["rigid", "fe_loaded"] {
        let (out, _d) = run(&[
            "simulate",
            scene.to_str().unwrap(),
            "--model",
            name,
            "--speed-kmh",
            "80",
            "--duration-s",
            &duration,
            "--output-hz",
            "1000",
            "--csv",
            csv.to_str().unwrap(),
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = std::fs::read_to_string(&csv).unwrap();
        let mut lines = crate::util::csv_table(&text).into_iter();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let col = header
            .iter()
            .position(|h| *h == "body_acceleration_m_s2")
            .unwrap();
        let acc: Vec<f64> = lines
            .map(|l| l.split(',').nth(col).unwrap().parse().unwrap())
            .collect();
        // One whole road period after the settling time: drop the last sample (t = T).
        let time_domain = weighted_rms_m_per_s2(&acc[..acc.len() - 1], fs, settle_s).unwrap();
        let m = model(&spectral, name);
        let a_w = m["weighted_rms_m_s2"].as_f64().unwrap();
        eprintln!(
            "{name}: a_w spectral {a_w:.5} m/s², time domain {time_domain:.5} m/s² ({:+.2} %)",
            (time_domain / a_w - 1.0) * 100.0
        );
        assert!(rel(time_domain, a_w) < 5e-3);
        // ISO 2631-1 Annex C (C.2.3).
        let annex_c = [
            ("not uncomfortable", 0.0, 0.315),
            ("a little uncomfortable", 0.315, 0.63),
            ("fairly uncomfortable", 0.5, 1.0),
            ("uncomfortable", 0.8, 1.6),
            ("very uncomfortable", 1.25, 2.5),
            ("extremely uncomfortable", 2.0, f64::INFINITY),
        ];
        let expected: Vec<&str> = annex_c
            .iter()
            .filter(|(_, lo, hi)| a_w >= *lo && a_w < *hi)
            .map(|b| b.0)
            .collect();
        let named: Vec<&str> = m["comfort_bands"]
            .as_array()
            .unwrap()
            .iter()
            .map(|b| b.as_str().unwrap())
            .collect();
        assert_eq!(named, expected);
    }
}

/// Bad input exits 2 with a message naming the flag or the scene key; a CSV
/// into a missing directory is refused before any work and leaves nothing.
#[test]
fn bad_input_is_refused_with_the_flag_or_key_named() {
    for (args, needle) in [
        (vec!["frf", "--f-min-hz", "0"], "--f-min-hz"),
        (
            vec!["frf", "--f-min-hz", "10", "--f-max-hz", "5"],
            "--f-max-hz",
        ),
        (vec!["frf", "--points", "1"], "--points"),
        (vec!["speed-map", "--min-kmh=-5"], "--min-kmh"),
        (
            vec!["speed-map", "--set", "road.wavelength_m=0"],
            "road.wavelength_m",
        ),
        (vec!["load-sweep", "--case", "parking"], "--case"),
        (
            vec!["load-sweep", "--set", "links.section.second_moment_m4=-1"],
            "links.section.second_moment_m4",
        ),
        (
            vec!["load-sweep", "--stable-max-load-factor", "0"],
            "--stable-max-load-factor",
        ),
        (vec!["load-sweep", "--modes", "0"], "--modes"),
        (vec!["load-sweep", "--modes", "15"], "--modes"),
        (vec!["comfort", "--class", "Z"], "--class"),
        (vec!["comfort", "--speed-kmh=-80"], "--speed-kmh"),
        // speed 0 is refused by every command with the range of vehicle.speeds_kmh
        (
            vec!["comfort", "--speed-kmh", "0"],
            "--speed-kmh: must lie in (0, 400], got 0",
        ),
        (
            vec!["speed-map", "--speed-kmh", "0"],
            "--speed-kmh: must lie in (0, 400], got 0",
        ),
        (
            vec!["speed-map", "--min-kmh", "0"],
            "--min-kmh: must lie in (0, 400], got 0",
        ),
        (vec!["frf", "--csv", "no/such/dir/frf.csv"], "no/such/dir"),
    ] {
        let (out, dir) = run(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(needle),
            "{args:?}: `{err}` should name {needle}"
        );
        assert!(!dir.path().join("no").exists());
    }
    let (out, _d) = run(&["frf", scene_path("reference/column.toml").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("double_wishbone"));
}

/// The CSV files hold the same numbers as the JSON: one row per grid point
/// (and, for `frf`, one per marked natural frequency).
#[test]
fn csv_files_carry_the_json_numbers() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("frf.csv");
    let doc = run_json(&[
        "frf",
        "--json",
        "--model",
        "rigid",
        "--points",
        "50",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<Vec<&str>> = crate::util::csv_table(&text)
        .into_iter()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 50 + 2);
    let m = model(&doc, "rigid");
    let mag = floats(&m["channels"]["body_acceleration"]["magnitude"]);
    let header: Vec<&str> = crate::util::csv_table(&text)[0].split(',').collect();
    let col = header
        .iter()
        .position(|h| *h == "body_acceleration_magnitude")
        .unwrap();
    for (row, expected) in rows.iter().zip(&mag) {
        assert_eq!(row[1], "grid");
        // serde_json's default float parser may be one ulp off; the CSV's is exact.
        assert!(rel(row[col].parse::<f64>().unwrap(), *expected) < 1e-15);
    }
    assert_eq!(rows[50][1], "mode_1");

    for (args, expected_rows) in [
        (vec!["speed-map", "--model", "rigid"], 196),
        (vec!["comfort", "--model", "rigid", "--points", "100"], 100),
        (
            vec!["load-sweep", "--case", "fe_loaded", "--points", "10"],
            11 * 14,
        ),
    ] {
        let path = dir.path().join("out.csv");
        let mut full = args.clone();
        full.extend(["--csv", path.to_str().unwrap()]);
        let (out, _d) = run(&full);
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert_eq!(
            crate::util::csv_table(&std::fs::read_to_string(&path).unwrap()).len(),
            expected_rows + 1,
            "{args:?}"
        );
    }
}

/// One name and one definition for the ride's tire load ratio: `simulate`'s
/// `ride.tire_load_rms_ratio` and the sweep's
/// `comfort.<model>.<V>kmh.tire_load_rms_ratio` are both the dynamic tire
/// force's RMS over the static wheel load g·uᵀMu. On the seeded class C road
/// (a finite sum of harmonics) the time-domain RMS over one road period
/// after settling, from `simulate`'s CSV over its JSON `static_wheel_load_n`,
/// equals the sweep's spectral ratio within 0.1 % (measured: 0.025 % or
/// less) on every model — also on the FE models, whose links add 0.47 % to
/// (m_c + m_t)·g, a difference this tolerance would catch.
#[test]
fn simulate_and_sweep_give_the_same_tire_load_ratio() {
    let dir = tempfile::tempdir().unwrap();
    let scene = iso_scene(dir.path(), "C", 8608);
    let scene = scene.to_str().unwrap();
    let (settle_s, period_s) = (8.0, 500.0 / (80.0 / 3.6));
    let duration = format!("{:?}", settle_s + period_s);
    let sweep = dir.path().join("sweep.csv");
    let (out, _d) = run(&[
        "sweep",
        scene,
        "--quiet",
        "--vary",
        "quarter_car.body_mass_kg=750:751:2",
        "--metrics",
        "comfort",
        "--class",
        "C",
        "--comfort-points",
        "4000",
        "--out",
        sweep.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&sweep).unwrap();
    let table = crate::util::csv_table(&text);
    let header: Vec<&str> = table[0].split(',').collect();
    let variant0: Vec<&str> = table[1].split(',').collect();
    assert_eq!(variant0[1], "750", "variant 0 is the scene's own body mass");
    let csv = dir.path().join("run.csv");
    for name in ["rigid", "fe", "fe_loaded"] {
        let doc = run_json(&[
            "simulate",
            scene,
            "--quiet",
            "--model",
            name,
            "--speed-kmh",
            "80",
            "--duration-s",
            &duration,
            "--output-hz",
            "1000",
            "--csv",
            csv.to_str().unwrap(),
            "--json",
        ]);
        let ride = &doc["runs"][0]["ride"];
        let static_n = ride["static_wheel_load_n"].as_f64().unwrap();
        let text = std::fs::read_to_string(&csv).unwrap();
        let rows = crate::util::csv_table(&text);
        let cols: Vec<&str> = rows[0].split(',').collect();
        let at = |c: &str| cols.iter().position(|h| *h == c).unwrap();
        let (t, f) = (at("time_s"), at("tire_force_n"));
        let force: Vec<f64> = rows[1..]
            .iter()
            .map(|l| l.split(',').collect::<Vec<_>>())
            .filter(|r| r[t].parse::<f64>().unwrap() >= settle_s)
            .map(|r| r[f].parse().unwrap())
            .collect();
        // one whole road period: drop the last sample (t = T)
        let force = &force[..force.len() - 1];
        let rms = (force.iter().map(|x| x * x).sum::<f64>() / force.len() as f64).sqrt();
        let column = format!("comfort.{name}.80kmh.tire_load_rms_ratio");
        let spectral: f64 = variant0[header.iter().position(|h| *h == column).unwrap()]
            .parse()
            .unwrap();
        eprintln!(
            "{name}: time domain {:.6}, sweep {spectral:.6}",
            rms / static_n
        );
        assert!(rel(rms / static_n, spectral) < 1e-3, "{name}");
        // the JSON's whole-run figure is the same ratio over every sample
        let all: Vec<f64> = rows[1..]
            .iter()
            .map(|l| l.split(',').nth(f).unwrap().parse().unwrap())
            .collect();
        let rms_all = (all.iter().map(|x| x * x).sum::<f64>() / all.len() as f64).sqrt();
        let whole = ride["tire_load_rms_ratio"].as_f64().unwrap();
        assert!(rel(rms_all / static_n, whole) < 1e-9, "{name}: {whole}");
    }
}
