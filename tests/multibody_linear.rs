//! The multibody corner linearised at rest (issue 18) through `frf`,
//! `speed-map`, `comfort` and the sweep's metric groups: against the rigid
//! model where the two must agree (the thesis' parallelogram corner,
//! massless arms, no preload, the same damper), against a 2×2 complex solve
//! written here from the M, C, K that `modes --json` prints, against a
//! small harmonic run of `simulate --model multibody` (the nonlinear model
//! integrated in time), and the thesis scene without a `[multibody]` table
//! keeps its three models.

use crate::multibody::{scene as passenger, thesis};
use crate::util::{rel, run, run_json};
use serde_json::Value;
use std::f64::consts::TAU;

fn names(doc: &Value) -> Vec<String> {
    doc["models"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["name"].as_str().unwrap().to_string())
        .collect()
}

/// A complex number as (re, im).
#[derive(Debug, Clone, Copy, PartialEq)]
struct C(f64, f64);

impl C {
    fn add(self, o: C) -> C {
        C(self.0 + o.0, self.1 + o.1)
    }
    fn sub(self, o: C) -> C {
        C(self.0 - o.0, self.1 - o.1)
    }
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn div(self, o: C) -> C {
        let d = o.0 * o.0 + o.1 * o.1;
        C(
            (self.0 * o.0 + self.1 * o.1) / d,
            (self.1 * o.0 - self.0 * o.1) / d,
        )
    }
    fn norm(self) -> f64 {
        self.0.hypot(self.1)
    }
    fn polar(magnitude: f64, phase: f64) -> C {
        C(magnitude * phase.cos(), magnitude * phase.sin())
    }
}

/// The linearisation `modes --json` prints for the model `multibody`.
struct Linear {
    m: [[f64; 2]; 2],
    c: [[f64; 2]; 2],
    k: [[f64; 2]; 2],
}

fn linear(doc: &Value) -> Linear {
    let m = doc["models"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "multibody")
        .expect("the multibody model");
    let mat = |key: &str| -> [[f64; 2]; 2] {
        let v = &m["linearised"][key];
        [0, 1].map(|r| [0, 1].map(|c| v[r][c].as_f64().unwrap()))
    };
    Linear {
        m: mat("mass_kg"),
        c: mat("damping_n_s_per_m"),
        k: mat("stiffness_n_per_m"),
    }
}

/// (body, wheel centre, tyre force) per metre of road at ω from
/// (K − ω²M + iωC) q = (k_t + iωc_t)(1, 1) in q = (z_b, s), z_w = z_b + s
/// (Cramer's rule); k_t and c_t are K₀₀ and C₀₀ (docs/multibody.md §7).
fn solve(l: &Linear, w: f64) -> (C, C, C) {
    let a = |i: usize, j: usize| C(l.k[i][j] - w * w * l.m[i][j], w * l.c[i][j]);
    let tyre = C(l.k[0][0], w * l.c[0][0]);
    let det = a(0, 0).mul(a(1, 1)).sub(a(0, 1).mul(a(1, 0)));
    let zb = tyre.mul(a(1, 1)).sub(a(0, 1).mul(tyre)).div(det);
    let s = a(0, 0).mul(tyre).sub(tyre.mul(a(1, 0))).div(det);
    let zw = zb.add(s);
    (zb, zw, C(1.0, 0.0).sub(zw).mul(tyre))
}

fn channel(m: &Value, key: &str, j: usize) -> C {
    let c = &m["channels"][key];
    C::polar(
        c["magnitude"][j].as_f64().unwrap(),
        c["phase_rad"][j].as_f64().unwrap(),
    )
}

/// The thesis' parallelogram corner with massless arms, (almost) no gravity
/// and a linear damper: the multibody's frequency response equals the rigid
/// model's with the same wheel rate and damper on every channel and grid
/// point to 1e-6.
#[test]
fn the_multibody_frf_equals_the_rigid_models_on_the_massless_parallelogram() {
    let (lower, upper) = crate::multibody::massless_arms();
    let doc = run_json(&[
        "frf",
        &thesis(),
        "--json",
        "--model",
        "rigid",
        "--model",
        "multibody",
        "--points",
        "120",
        "--set",
        &lower,
        "--set",
        &upper,
        "--set",
        "vehicle.gravity_m_s2=1e-9",
        "--set",
        "damping={model=\"damper\",coefficient_n_s_per_m=1500.0}",
        "--set",
        "simulation.integrator=\"auto\"",
    ]);
    assert_eq!(names(&doc), ["rigid", "multibody"]);
    let (rigid, mb) = (&doc["models"][0], &doc["models"][1]);
    assert_eq!(mb["kind"], "multibody");
    let points = rigid["frequencies_hz"].as_array().unwrap().len();
    assert_eq!(points, 120);
    let mut worst = 0.0f64;
    for key in [
        "body_displacement",
        "wheel_displacement",
        "body_acceleration",
        "suspension_deflection",
        "tire_force",
    ] {
        for j in 0..points {
            let (a, b) = (channel(rigid, key, j), channel(mb, key, j));
            let d = a.sub(b).norm() / a.norm();
            worst = worst.max(d);
            assert!(d < 1e-6, "{key} at point {j}: {a:?} vs {b:?} ({d:e})");
        }
    }
    eprintln!("multibody vs rigid frf: largest relative difference {worst:.1e}");
    for i in 0..2 {
        let w = |m: &Value| m["natural_frequencies_rad_s"][i].as_f64().unwrap();
        assert!(rel(w(rigid), w(mb)) < 1e-9, "mode {i}");
    }
}

/// The passenger car (with a `[multibody]` table and a damped tyre): each
/// analysis lists the multibody last, and its numbers are those of the
/// printed linearisation solved here.
#[test]
fn frf_speed_map_and_comfort_carry_the_printed_linearisation() {
    let tyre = "quarter_car.tire_damping_n_s_per_m=300.0";
    let l = linear(&run_json(&[
        "modes",
        &passenger(),
        "--json",
        "--model",
        "multibody",
        "--set",
        tyre,
    ]));
    assert!(
        (l.c[0][0] - 300.0).abs() < 1e-9,
        "c_t on the wheel: {}",
        l.c[0][0]
    );
    // frf: every grid point
    let frf = run_json(&[
        "frf",
        &passenger(),
        "--json",
        "--points",
        "60",
        "--set",
        tyre,
    ]);
    assert_eq!(names(&frf), ["rigid", "fe", "fe_loaded", "multibody"]);
    let m = &frf["models"][3];
    for (j, f) in m["frequencies_hz"].as_array().unwrap().iter().enumerate() {
        let w = TAU * f.as_f64().unwrap();
        let (zb, zw, tire) = solve(&l, w);
        for (key, want) in [
            ("body_displacement", zb),
            ("wheel_displacement", zw),
            ("body_acceleration", zb.mul(C(-w * w, 0.0))),
            ("tire_force", tire),
        ] {
            let got = channel(m, key, j);
            let d = got.sub(want).norm() / want.norm();
            assert!(d < 1e-9, "{key} at {} Hz: {got:?} vs {want:?}", w / TAU);
        }
    }
    // the undamped frequencies of the printed M, K
    let (mm, kk) = (l.m, l.k);
    let a = mm[0][0] * mm[1][1] - mm[0][1] * mm[1][0];
    let b =
        -(mm[0][0] * kk[1][1] + mm[1][1] * kk[0][0] - mm[0][1] * kk[1][0] - mm[1][0] * kk[0][1]);
    let c = kk[0][0] * kk[1][1] - kk[0][1] * kk[1][0];
    let d = (b * b - 4.0 * a * c).sqrt();
    for (i, w2) in [(-b - d) / (2.0 * a), (-b + d) / (2.0 * a)]
        .iter()
        .enumerate()
    {
        let got = m["natural_frequencies_rad_s"][i].as_f64().unwrap();
        assert!(rel(got, w2.sqrt()) < 1e-9, "mode {i}: {got}");
    }
    // the resonances' ξ: the diagonal modal estimate φᵀCφ/(2ω) of the
    // printed M, C, K, φ the undamped mode with φᵀMφ = 1
    for res in m["resonances"].as_array().unwrap() {
        let w = res["omega_rad_s"].as_f64().unwrap();
        let d = [0, 1].map(|i| [0, 1].map(|j| l.k[i][j] - w * w * l.m[i][j]));
        let phi = [d[0][1], -d[0][0]];
        let quad = |a: &[[f64; 2]; 2]| {
            (0..2)
                .map(|i| (0..2).map(|j| phi[i] * a[i][j] * phi[j]).sum::<f64>())
                .sum::<f64>()
        };
        let xi = quad(&l.c) / quad(&l.m) / (2.0 * w);
        let got = res["damping_ratio"].as_f64().unwrap();
        assert!(rel(got, xi) < 1e-7, "mode {}: ξ {got} vs {xi}", res["mode"]);
    }
    // speed-map: Y·|X_body(2πV/L)| at chosen speeds
    let map = run_json(&[
        "speed-map",
        &passenger(),
        "--json",
        "--speed-kmh",
        "30",
        "--speed-kmh",
        "95",
        "--wavelength-m",
        "4.0",
        "--amplitude-m",
        "0.01",
        "--set",
        tyre,
    ]);
    assert_eq!(names(&map), ["rigid", "fe", "fe_loaded", "multibody"]);
    let m = &map["models"][3];
    for (j, v) in [30.0, 95.0].iter().enumerate() {
        let w = TAU * (v / 3.6) / 4.0;
        let (zb, zw, tire) = solve(&l, w);
        for (key, want) in [
            ("body_displacement_m", zb),
            ("wheel_displacement_m", zw),
            ("tire_force_n", tire),
        ] {
            let got = m[key][j].as_f64().unwrap();
            assert!(rel(got, 0.01 * want.norm()) < 1e-9, "{key} at {v} km/h");
        }
    }
    // comfort: the weighted PSD over |H_acc|² is |W_k|²·G(f), the same for
    // every model
    let comfort = run_json(&[
        "comfort",
        &passenger(),
        "--json",
        "--points",
        "40",
        "--set",
        tyre,
    ]);
    assert_eq!(names(&comfort), ["rigid", "fe", "fe_loaded", "multibody"]);
    let rigid_frf = run_json(&[
        "frf",
        &passenger(),
        "--json",
        "--model",
        "rigid",
        "--f-min-hz",
        "0.5",
        "--f-max-hz",
        "80",
        "--points",
        "40",
    ]);
    let (cr, cm) = (&comfort["models"][0], &comfort["models"][3]);
    let a_mb = cm["weighted_rms_m_s2"].as_f64().unwrap();
    assert!(a_mb > 0.0 && a_mb != cr["weighted_rms_m_s2"].as_f64().unwrap());
    for (j, f) in cm["frequencies_hz"].as_array().unwrap().iter().enumerate() {
        let w = TAU * f.as_f64().unwrap();
        let h_mb = solve(&l, w).0.norm() * w * w;
        let h_rigid = rigid_frf["models"][0]["channels"]["body_acceleration"]["magnitude"][j]
            .as_f64()
            .unwrap();
        let psd = |m: &Value| m["weighted_psd_m2_s4_per_hz"][j].as_f64().unwrap();
        let (a, b) = (psd(cm) / (h_mb * h_mb), psd(cr) / (h_rigid * h_rigid));
        assert!(rel(a, b) < 1e-9, "{} Hz: {a} vs {b}", w / TAU);
    }
    // and only where asked for
    let only = run_json(&["frf", &passenger(), "--json", "--model", "multibody"]);
    assert_eq!(names(&only), ["multibody"]);
}

/// The thesis scene has no `[multibody]` table: the analyses keep their
/// three models, and asking for the multibody is a scene error.
#[test]
fn the_thesis_analyses_have_no_multibody() {
    let t = thesis();
    for cmd in ["frf", "speed-map", "comfort"] {
        let doc = run_json(&[cmd, &t, "--json"]);
        assert_eq!(names(&doc), ["rigid", "fe", "fe_loaded"], "{cmd}");
    }
    let (out, _d) = run(&["frf", &thesis(), "--model", "multibody"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("thesis.toml: multibody:"), "{err}");
}

/// Least-squares a·sin ωt + b·cos ωt + c over `(t, v)`: a + ib, relative to
/// sin ωt (normal equations, 3×3, by Cramer's rule).
fn harmonic(samples: &[(f64, f64)], w: f64) -> C {
    let mut n = [[0.0; 3]; 3];
    let mut r = [0.0; 3];
    for &(t, v) in samples {
        let row = [(w * t).sin(), (w * t).cos(), 1.0];
        for i in 0..3 {
            r[i] += row[i] * v;
            for j in 0..3 {
                n[i][j] += row[i] * row[j];
            }
        }
    }
    let det = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(&n);
    let col = |k: usize| {
        let mut m = n;
        for i in 0..3 {
            m[i][k] = r[i];
        }
        det(&m) / d
    };
    C(col(0), col(1))
}

/// `simulate --model multibody` on a 20 µm sine road at 2 Hz: after the
/// free motion has died out, the fundamental of each column over the road's
/// is the `frf` of the linearisation at 2 Hz (the spring force's is k_s
/// times the spring's compression). Measured 1.5e-9 to 5.8e-9 relative;
/// asserted 1e-7.
#[test]
fn a_small_harmonic_run_of_the_nonlinear_model_gives_its_frf() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("mb.csv");
    let (out, _d) = run(&[
        "simulate",
        &passenger(),
        "--model",
        "multibody",
        "--speed-kmh",
        "36",
        "--duration-s",
        "8",
        "--set",
        "road={profile=\"sine\",wavelength_m=5.0,amplitude_m=2e-5}",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .skip(1)
                .map(|v| v.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap() - 1;
    let w = TAU * (36.0 / 3.6) / 5.0;
    let fit = |name: &str| {
        let (t, c) = (col("time_s"), col(name));
        let pts: Vec<(f64, f64)> = rows
            .iter()
            .filter(|r| r[t] >= 7.0)
            .map(|r| (r[t], r[c]))
            .collect();
        harmonic(&pts, w)
    };
    let road = fit("road_m");
    let frf = run_json(&[
        "frf",
        &passenger(),
        "--json",
        "--model",
        "multibody",
        "--f-min-hz",
        "1",
        "--f-max-hz",
        "4",
        "--points",
        "3",
    ]);
    let m = &frf["models"][0];
    assert!((m["frequencies_hz"][1].as_f64().unwrap() - 2.0).abs() < 1e-12);
    // the coil rate (the scene has no spring table)
    let modes = run_json(&["modes", &passenger(), "--json", "--model", "multibody"]);
    let k_s = modes["suspension"]["spring_rate_n_per_m"].as_f64().unwrap();
    for (name, key, scale) in [
        ("body_displacement_m", "body_displacement", 1.0),
        ("wheel_displacement_m", "wheel_displacement", 1.0),
        ("tire_force_n", "tire_force", 1.0),
        ("spring_force_n", "suspension_deflection", k_s),
    ] {
        let run = fit(name).div(road);
        let want = channel(m, key, 1).mul(C(scale, 0.0));
        let d = run.sub(want).norm() / want.norm();
        eprintln!("{name}: run {run:?}, frf {want:?}: {d:.1e}");
        assert!(d < 1e-7, "{name}: {run:?} vs {want:?} ({d:e})");
    }
}

/// A sweep of the passenger car has the multibody's columns in its
/// `modes`, `ride` and `comfort` groups, equal to the single-run commands'
/// JSON for the same `--set` (modes as `modes --json` gives them, from the
/// complex eigenvalues; the ride frequency and transmissibility as `frf`).
#[test]
fn a_sweep_row_has_the_multibodys_columns_equal_to_the_single_runs() {
    let dir = tempfile::tempdir().unwrap();
    let key = "quarter_car.tire_rate_n_per_m";
    let out = crate::util::run_in(
        dir.path(),
        &[
            "sweep",
            &passenger(),
            "--vary",
            &format!("{key}=2.2e5:2.4e5:2"),
            "--metrics",
            "modes,ride,comfort",
            "--out",
            "r.jsonl",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut header = None;
    let mut rows = Vec::new();
    wishbone::sweep::output::read(
        &dir.path().join("r.jsonl"),
        |h| {
            header = Some(h.clone());
            Ok(())
        },
        |r| {
            rows.push(r);
            Ok(())
        },
    )
    .unwrap();
    let h = header.unwrap();
    let metric = |r: &wishbone::sweep::table::Row, name: &str| {
        r.metrics[h
            .metric_index(name)
            .unwrap_or_else(|| panic!("no column {name}"))]
    };
    let same = |a: f64, b: f64, what: &str| {
        assert!(
            a == b || ((a - b) / b).abs() <= 4.0 * f64::EPSILON,
            "{what}: sweep {a:e}, single run {b:e}"
        );
    };
    let r = &rows[1];
    assert!(r.error.is_none(), "{:?}", r.error);
    let set = format!("{key}={:?}", r.parameters[0]);
    let with = |cmd: &[&str]| {
        let mut a = vec![cmd[0], passenger_str()];
        a.extend_from_slice(&cmd[1..]);
        a.extend(["--set", &set]);
        run_json(&a)
    };
    let modes = with(&["modes", "--json", "--model", "multibody"]);
    let m = &modes["models"][0];
    for i in 0..2 {
        same(
            metric(r, &format!("modes.multibody.{}.omega_rad_s", i + 1)),
            m["natural_frequencies_rad_s"][i].as_f64().unwrap(),
            "ω",
        );
        same(
            metric(r, &format!("modes.multibody.{}.damping_ratio", i + 1)),
            m["damping_ratios"][i].as_f64().unwrap(),
            "ξ",
        );
    }
    let frf = with(&["frf", "--json", "--model", "multibody"]);
    let f = &frf["models"][0];
    same(
        metric(r, "ride.multibody.frequency_hz"),
        f["natural_frequencies_hz"][0].as_f64().unwrap(),
        "ride frequency",
    );
    same(
        metric(r, "ride.multibody.body_transmissibility"),
        f["resonances"][0]["body_displacement"]["magnitude"]
            .as_f64()
            .unwrap(),
        "transmissibility",
    );
    for speed in ["80", "120"] {
        let c = with(&[
            "comfort",
            "--json",
            "--model",
            "multibody",
            "--speed-kmh",
            speed,
        ]);
        same(
            metric(r, &format!("comfort.multibody.{speed}kmh.a_w_m_s2")),
            c["models"][0]["weighted_rms_m_s2"].as_f64().unwrap(),
            "a_w",
        );
    }
}

fn passenger_str() -> &'static str {
    static PATH: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    PATH.get_or_init(passenger)
}
