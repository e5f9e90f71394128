//! The time response through the real binary (`wishbone simulate`): the
//! closed-form 2-DOF transmissibility, two integrators agreeing, the thesis'
//! observations of Section 4.5, and the CSV columns.

use crate::util::{rel, run, run_json};

/// |X_body/Y| and |X_wheel/Y| of the 2-DOF model at `omega`, rad/s.
fn closed_form(omega: f64) -> (f64, f64) {
    let [body, wheel, ..] = crate::closed_form::closed_form(omega);
    (body.norm(), wheel.norm())
}

fn runs(args: &[&str]) -> Vec<serde_json::Value> {
    let mut all = vec!["simulate", "--json"];
    all.extend_from_slice(args);
    run_json(&all)["runs"].as_array().unwrap().clone()
}

fn amp(r: &serde_json::Value, key: &str) -> f64 {
    r["steady_state_amplitude"][key]
        .as_f64()
        .unwrap_or_else(|| panic!("no {key} amplitude in {r}"))
}

#[test]
fn rigid_steady_state_matches_the_closed_form_transmissibility() {
    // docs/derivations.md: |X_body/Y| = 0.1935 (80 km/h) and 0.0885 (120 km/h), Y = 0.02 m.
    for r in runs(&[
        "--model",
        "rigid",
        "--duration-s",
        "10",
        "--output-hz",
        "2000",
    ]) {
        let w = r["excitation_rad_s"].as_f64().unwrap();
        let (body, wheel) = closed_form(w);
        let y = crate::closed_form::data().amplitude_m;
        assert!(rel(amp(&r, "body_displacement_m"), y * body) <= 5e-4, "{r}");
        assert!(
            rel(amp(&r, "wheel_displacement_m"), y * wheel) <= 5e-4,
            "{r}"
        );
        assert!(rel(amp(&r, "body_acceleration_m_s2"), y * body * w * w) <= 5e-4);
        let published = if r["speed_kmh"].as_f64() == Some(80.0) {
            0.1935
        } else {
            0.0885
        };
        assert!(
            rel(body, published) <= 5e-4,
            "closed form {body} vs {published}"
        );
    }
}

#[test]
fn excitation_frequencies_match_section_4_2_2() {
    // ω_e = 2πV/L_r (eq 3.34): 23.272 and 34.908 rad/s.
    let r = runs(&["--model", "rigid", "--duration-s", "0.1"]);
    assert!(rel(r[0]["excitation_rad_s"].as_f64().unwrap(), 23.272) < 1e-4);
    assert!(rel(r[1]["excitation_rad_s"].as_f64().unwrap(), 34.908) < 1e-4);
}

#[test]
fn exact_and_dormand_prince_agree_on_the_rigid_model() {
    let set = [
        "--set",
        "simulation.relative_tolerance=1e-10",
        "--set",
        "simulation.absolute_tolerance=1e-13",
    ];
    let mut a = vec![
        "--model",
        "rigid",
        "--speed-kmh",
        "80",
        "--duration-s",
        "5",
        "--output-hz",
        "20000",
    ];
    a.extend_from_slice(&set);
    let exact = &runs(&a)[0];
    a.extend_from_slice(&["--integrator", "rk45"]);
    let rk = &runs(&a)[0];
    assert_eq!(rk["integrator"], "rk45");
    assert!(rk["rhs_evaluations"].as_u64().unwrap() > 0);
    for key in [
        "body_displacement_m",
        "wheel_displacement_m",
        "body_acceleration_m_s2",
    ] {
        assert!(
            rel(
                rk["peak"][key].as_f64().unwrap(),
                exact["peak"][key].as_f64().unwrap()
            ) < 1e-6,
            "{key}"
        );
        assert!(rel(amp(rk, key), amp(exact, key)) < 1e-6, "{key}");
    }
}

#[test]
fn exact_hold_error_shrinks_fourfold_when_the_step_halves() {
    let (body, _) = closed_form(crate::closed_form::excitation_rad_s(80.0));
    let err = |hz: &str| {
        (amp(
            &runs(&[
                "--model",
                "rigid",
                "--speed-kmh",
                "80",
                "--duration-s",
                "10",
                "--output-hz",
                hz,
            ])[0],
            "body_displacement_m",
        ) - crate::closed_form::data().amplitude_m * body)
            .abs()
    };
    let ratio = err("250") / err("500");
    assert!((3.6..=4.4).contains(&ratio), "hold error ratio {ratio}");
}

#[test]
fn thesis_observations_of_section_4_5_hold_for_every_model() {
    let all = runs(&[]);
    assert_eq!(all.len(), 6);
    for model in ["rigid", "fe", "fe_loaded"] {
        let at = |v: f64| {
            all.iter()
                .find(|r| r["model"] == model && r["speed_kmh"].as_f64() == Some(v))
                .unwrap()
        };
        let (slow, fast) = (at(80.0), at(120.0));
        // "when the speed of the car increases, the amplitude of the car body decreases"
        assert!(
            amp(fast, "body_displacement_m") < amp(slow, "body_displacement_m"),
            "{model}"
        );
        // "the displacements amplitude of the car body is lower than those of the tire"
        for r in [slow, fast] {
            assert!(
                amp(r, "body_displacement_m") < amp(r, "wheel_displacement_m"),
                "{model}"
            );
        }
    }
    // "the displacements amplitude of the car body for all model are close":
    // unloaded FE within 2 % of rigid; the loaded FE, whose first mode is 12 % lower, within 30 %.
    for v in [80.0, 120.0] {
        let body = |m: &str| {
            amp(
                all.iter()
                    .find(|r| r["model"] == m && r["speed_kmh"].as_f64() == Some(v))
                    .unwrap(),
                "body_displacement_m",
            )
        };
        assert!(rel(body("fe"), body("rigid")) < 0.02, "fe vs rigid at {v}");
        assert!(
            rel(body("fe_loaded"), body("rigid")) < 0.30,
            "fe_loaded vs rigid at {v}"
        );
        assert!(body("fe_loaded") < body("fe"));
    }
}

#[test]
fn fe_with_stiff_massless_arms_reproduces_the_rigid_time_response() {
    let stiff = [
        "--set",
        "links.section.density_kg_m3=0",
        "--set",
        "links.section.youngs_modulus_pa=2.1e15",
    ];
    let mut a = vec!["--speed-kmh", "80", "--duration-s", "3"];
    a.extend_from_slice(&stiff);
    let all = runs(&a);
    let (rigid, fe) = (&all[0], &all[1]);
    for key in [
        "body_displacement_m",
        "wheel_displacement_m",
        "body_velocity_m_s",
        "body_acceleration_m_s2",
        "suspension_deflection_m",
        "tire_force_n",
    ] {
        assert!(
            rel(
                fe["peak"][key].as_f64().unwrap(),
                rigid["peak"][key].as_f64().unwrap()
            ) < 1e-5,
            "{key}"
        );
    }
}

#[test]
fn csv_has_one_row_per_step_and_the_promised_columns() {
    let (out, dir) = run(&[
        "simulate",
        "--model",
        "fe",
        "--speed-kmh",
        "80",
        "--duration-s",
        "0.5",
        "--output-hz",
        "100",
        "--csv",
        "fe.csv",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(dir.path().join("fe.csv")).unwrap();
    let mut lines = crate::util::csv_table(&text).into_iter();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    for col in [
        "time_s",
        "road_m",
        "body_displacement_m",
        "body_velocity_m_s",
        "body_acceleration_m_s2",
        "wheel_displacement_m",
        "suspension_deflection_m",
        "tire_force_n",
        "link_axial_force_upper_n",
        "link_axial_force_lower_n",
    ] {
        assert!(header.contains(&col), "missing column {col}");
    }
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 51);
    assert!(rows.iter().all(|r| r.len() == header.len() && r[0] == "fe"));
    // the road column is y = Y sin(ω_e t)
    let t = header.iter().position(|c| *c == "time_s").unwrap();
    let y = header.iter().position(|c| *c == "road_m").unwrap();
    for r in &rows {
        let (t, y): (f64, f64) = (r[t].parse().unwrap(), r[y].parse().unwrap());
        let road = crate::closed_form::data().amplitude_m
            * (crate::closed_form::excitation_rad_s(80.0) * t).sin();
        assert!((y - road).abs() < 1e-12);
    }
}

#[test]
fn a_whole_road_table_can_be_swapped_with_set() {
    // A bump: no steady state to fit (amplitudes null), but peaks.
    let r = &runs(&[
        "--model",
        "rigid",
        "--speed-kmh",
        "60",
        "--duration-s",
        "3",
        "--set",
        "road={profile=\"bump\", length_m=0.5, height_m=0.05, start_m=5}",
    ])[0];
    assert!(r["excitation_rad_s"].is_null());
    assert!(r["steady_state_amplitude"]["body_displacement_m"].is_null());
    let peak = r["peak"]["body_displacement_m"].as_f64().unwrap();
    // a 5 cm bump moves the body, by less than the bump (the suspension isolates it)
    assert!(peak > 0.0 && peak < 0.05, "{peak}");
    // the wheel follows the bump more closely than the body
    assert!(r["peak"]["wheel_displacement_m"].as_f64().unwrap() > peak);
}

fn steady<'a>(r: &'a serde_json::Value, part: &str, key: &str) -> &'a serde_json::Value {
    &r["steady_state"][part][key]
}

/// The exact steady state printed beside the fit is the closed form of
/// docs/derivations.md (|H(ω_e)|·Y, every channel); the default 5 s run at
/// 80 km/h has not settled (its start-up transient still moves the last two
/// periods' amplitudes apart by more than 10⁻⁴), a 20 s run has, and then
/// the fit lies within the exact integrator's hold error (ω_e·Δt)²/12 of it.
#[test]
fn the_exact_steady_state_is_the_closed_form_and_the_fit_says_whether_it_settled() {
    let y = crate::closed_form::data().amplitude_m;
    let short = runs(&["--model", "rigid"]);
    let long = runs(&["--model", "rigid", "--duration-s", "20"]);
    for r in short.iter().chain(&long) {
        let w = r["excitation_rad_s"].as_f64().unwrap();
        let [body, wheel, accel, deflection, tire] = crate::closed_form::closed_form(w);
        for (key, h) in [
            ("body_displacement_m", body),
            ("body_velocity_m_s", body * w),
            ("body_acceleration_m_s2", accel),
            ("wheel_displacement_m", wheel),
            ("suspension_deflection_m", deflection),
            ("tire_force_n", tire),
        ] {
            let exact = steady(r, "harmonic_amplitude", key).as_f64().unwrap();
            assert!(rel(exact, y * h.norm()) < 1e-12, "{key}: {exact}");
        }
    }
    let at80 = |all: &[serde_json::Value]| {
        all.iter()
            .find(|r| r["speed_kmh"].as_f64() == Some(80.0))
            .unwrap()
            .clone()
    };
    let (short80, long80) = (at80(&short), at80(&long));
    assert_eq!(short80["steady_state"]["settled"], false);
    let change = steady(
        &short80,
        "last_two_periods_relative_change",
        "body_displacement_m",
    )
    .as_f64()
    .unwrap();
    assert!(change > 1e-4, "{change}");
    assert_eq!(long80["steady_state"]["settled"], true);
    let w = long80["excitation_rad_s"].as_f64().unwrap();
    let hold = (w * 1e-3).powi(2) / 12.0;
    for key in ["body_displacement_m", "wheel_displacement_m"] {
        let exact = steady(&long80, "harmonic_amplitude", key).as_f64().unwrap();
        assert!(rel(amp(&long80, key), exact) < 2.0 * hold, "{key}");
    }
    // Not settled, the fit is off by more than the hold error.
    let exact = steady(&short80, "harmonic_amplitude", "body_displacement_m")
        .as_f64()
        .unwrap();
    assert!(rel(amp(&short80, "body_displacement_m"), exact) > 2.0 * hold);
}

/// The README's row of amplitudes per model ("body amplitude falls with
/// speed …") holds the exact steady state `simulate` prints, to its digits.
#[test]
fn readme_amplitudes_are_the_exact_steady_state() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let row = readme
        .lines()
        .find(|l| l.starts_with("| body amplitude falls with speed"))
        .expect("the README row of amplitudes");
    let all = runs(&[]);
    for model in ["rigid", "fe", "fe_loaded"] {
        let at = |v: f64| {
            let r = all
                .iter()
                .find(|r| r["model"] == model && r["speed_kmh"].as_f64() == Some(v))
                .unwrap();
            steady(r, "harmonic_amplitude", "body_displacement_m")
                .as_f64()
                .unwrap()
                * 1e3
        };
        let printed = format!("{model} {:.3} / {:.3}", at(80.0), at(120.0));
        assert!(row.contains(&printed), "README lacks `{printed}`: {row}");
    }
    // The paragraph on `simulate`'s two blocks quotes the rigid model at
    // 80 km/h: the 5 s fit, the exact value, the 20 s fit.
    let body = |args: &[&str]| {
        let mut a = vec!["--model", "rigid", "--speed-kmh", "80"];
        a.extend_from_slice(args);
        let r = &runs(&a)[0];
        let exact = steady(r, "harmonic_amplitude", "body_displacement_m")
            .as_f64()
            .unwrap();
        (amp(r, "body_displacement_m") * 1e3, exact * 1e3)
    };
    let (fit5, exact) = body(&[]);
    let (fit20, _) = body(&["--duration-s", "20"]);
    for quoted in [
        format!("of {fit5:.4} mm while"),
        format!("frequency response: {exact:.4} mm"),
        format!("fits {fit20:.4} mm"),
    ] {
        assert!(readme.contains(&quoted), "README lacks `{quoted}`");
    }
}
