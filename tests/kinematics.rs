//! The 3-D kinematics through the real binary: the thesis corner (a level
//! parallelogram, spring vertical in the middle of the lower arm) against
//! its closed forms, the rates `modes` and `loads` print, the lever arms
//! of eqs 2.24–2.26 from the hardpoints, the one-of-two spring keys, and the
//! CSV. The solver's own closed-form tests are in `src/kinematics/tests.rs`.

use crate::util::{rel, repo_root, run, run_json, scene_path};
use wishbone::scene::load::parse;

/// Table 4.4: k, k_t, m_c.
const K: f64 = 340.0e3;
const KT: f64 = 235.0e3;
const MC: f64 = 750.0;

/// Wheel rate k·f² with f = 0.5 (eq 3.26, 3.32: k/4), ride rate k_w·k_t/(k_w + k_t), f = √(K/m)/2π.
fn closed_form_rates() -> (f64, f64, f64) {
    let kw = K / 4.0;
    let ride = kw * KT / (kw + KT);
    (kw, ride, (ride / MC).sqrt() / (2.0 * std::f64::consts::PI))
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn modes_and_loads_print_the_motion_ratio_wheel_rate_ride_rate_and_ride_frequency() {
    let (kw, ride, hz) = closed_form_rates();
    for doc in [
        run_json(&["modes", "--json"]),
        run_json(&["loads", "--json"]),
    ] {
        let s = &doc["suspension"];
        assert!((f(&s["spring_motion_ratio"]) - 0.5).abs() < 1e-12);
        assert!((f(&s["damper_motion_ratio"]) - 0.5).abs() < 1e-12);
        assert!(rel(f(&s["wheel_rate_n_per_m"]), kw) < 1e-12);
        assert!(rel(f(&s["ride_rate_n_per_m"]), ride) < 1e-12);
        assert!(rel(f(&s["ride_frequency_hz"]), hz) < 1e-12);
        assert_eq!(f(&s["spring_rate_n_per_m"]), K);
    }
    let line = format!(
        "motion ratio 0.5000 (damper 0.5000), wheel rate k·MR² = {:.1} N/mm (coil 340.0 N/mm), ride rate {:.1} N/mm with the tire, ride frequency {:.3} Hz",
        kw / 1e3,
        ride / 1e3,
        hz
    );
    for command in ["modes", "loads"] {
        let (out, _dir) = run(&[command]);
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(text.contains(&line), "`{command}` lacks `{line}`:\n{text}");
    }
}

#[test]
fn the_lever_arms_of_table_4_3_follow_from_the_hardpoints_and_loads_reports_the_delta_override() {
    let doc = run_json(&["loads", "--json"]);
    let g = &doc["joint_geometry"];
    // Table 4.3 caption, mm → m
    for (key, caption) in [
        ("a_m", 0.15468),
        ("b_m", 0.09668),
        ("c_m", 0.24817),
        ("d_m", 0.26567),
    ] {
        assert!((f(&g["from_hardpoints"][key]) - caption).abs() < 1e-12);
        assert_eq!(g["used"][key], g["from_hardpoints"][key]);
    }
    // the drawn upper arm is level; the forces use δ = 9°
    assert!(f(&g["from_hardpoints"]["upper_link_angle_deg"]).abs() < 1e-12);
    assert!((f(&g["used"]["upper_link_angle_deg"]) - 9.0).abs() < 1e-12);
    assert!((f(&g["upper_link_angle_override_deg"]) - 9.0).abs() < 1e-12);
    let (out, _dir) = run(&["loads"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("a = 154.68 mm, b = 96.68 mm, c = 248.17 mm, d = 265.67 mm"));
    assert!(text.contains("the hardpoints give 0.000°, a difference of +9.000°"));
}

#[test]
fn the_thesis_parallelogram_matches_its_closed_forms_along_bump() {
    let doc = run_json(&["kinematics", "--json", "--points", "17"]);
    let b = &doc["bump"];
    let n = b["travel_m"].as_array().unwrap().len();
    assert_eq!(n, 17);
    let col = |k: &str, i: usize| f(&b[k][i]);
    for i in 0..n {
        let z = col("travel_m", i);
        // both arms 0.4 m, level at design: θ = asin(z / 0.4), the upright translates
        let th = (z / 0.4).asin();
        assert!(col("camber_deg", i).abs() < 1e-10);
        assert!(col("toe_deg", i).abs() < 1e-10);
        assert!((col("half_track_change_m", i) + 0.4 * (1.0 - th.cos())).abs() < 1e-12);
        assert!(col("wheel_recession_m", i).abs() < 1e-12);
        // the spring seat at 0.2 m along the lower arm, the top fixed at (0.5, 0.76):
        // L(θ) = √((0.2(cos θ − 1))² + (0.76 − 0.26567 − 0.2 sin θ)²), MR = −(dL/dθ)/(dz/dθ)
        let (dy, dz) = (0.2 * (th.cos() - 1.0), 0.76 - 0.26567 - 0.2 * th.sin());
        let length = dy.hypot(dz);
        let dl = (dy * -0.2 * th.sin() + dz * -0.2 * th.cos()) / length;
        let mr = -dl / (0.4 * th.cos());
        assert!(
            (col("spring_motion_ratio", i) - mr).abs() < 1e-12,
            "z {z}: {} vs {mr}",
            col("spring_motion_ratio", i)
        );
        assert!(rel(col("wheel_rate_n_per_m", i), K * mr * mr) < 1e-12);
        // the instant centre is at infinity; the roll centre lies on the line from the
        // contact patch along the arms: −y_c·tan θ above the road
        assert!(b["fv_instant_centre_m"][i].is_null());
        let yc = 0.79668 - 0.4 * (1.0 - th.cos());
        assert!((col("roll_centre_height_m", i) + yc * th.tan()).abs() < 1e-12);
        // the side view: level arms, no anti-dive
        assert!(col("anti_dive_percent", i).abs() < 1e-12);
    }
    let d = &doc["design"];
    assert!(d["fv_swing_arm_m"].is_null());
    // KPI of the steering axis B → A: atan((a − b)/c) with Table 4.3's a − b = 58 mm, c = 248.17 mm
    assert!((f(&d["kingpin_deg"]) - (0.058f64 / 0.24817).atan().to_degrees()).abs() < 1e-10);
    // scrub radius: the axis meets the ground (a − b)·d/c outboard of B, the contact patch is b outboard
    assert!((f(&d["scrub_radius_m"]) - (0.09668 - 0.058 * 0.26567 / 0.24817)).abs() < 1e-12);
    assert!(f(&d["caster_deg"]).abs() < 1e-12);
}

#[test]
fn roll_and_steer_mirror_left_and_right() {
    let doc = run_json(&[
        "kinematics",
        scene_path("passenger_car.toml").to_str().unwrap(),
        "--json",
        "--points",
        "9",
    ]);
    let r = &doc["roll"];
    let s = &doc["steer"];
    for i in 0..9 {
        let j = 8 - i;
        // the right wheel at +φ is the left wheel at −φ (a symmetric axle)
        assert!((f(&r["camber_right_deg"][i]) - f(&r["camber_deg"][j])).abs() < 1e-12);
        assert!((f(&r["toe_right_deg"][i]) - f(&r["toe_deg"][j])).abs() < 1e-12);
        assert!((f(&s["toe_right_deg"][i]) - f(&s["toe_left_deg"][j])).abs() < 1e-12);
        // the roll centre moves sideways antisymmetrically, its height symmetrically
        assert!((f(&r["roll_centre_y_m"][i]) + f(&r["roll_centre_y_m"][j])).abs() < 1e-9);
        assert!((f(&r["roll_centre_height_m"][i]) - f(&r["roll_centre_height_m"][j])).abs() < 1e-9);
    }
    // at zero roll the kinematic roll centre is the symmetric one of the design block
    assert!(f(&r["roll_centre_y_m"][4]).abs() < 1e-12);
    assert!(
        (f(&r["roll_centre_height_m"][4]) - f(&doc["design"]["roll_centre_height_m"])).abs()
            < 1e-12
    );
    assert!(s["ackermann_percent"][4].is_null());
}

#[test]
fn ackermann_percent_follows_its_definition() {
    let doc = run_json(&[
        "kinematics",
        scene_path("passenger_car.toml").to_str().unwrap(),
        "--json",
        "--points",
        "5",
    ]);
    let s = &doc["steer"];
    let track = f(&doc["design"]["track_m"]);
    for i in [0, 1, 3, 4] {
        let (l, r) = (
            f(&s["steer_left_deg"][i]).to_radians(),
            f(&s["steer_right_deg"][i]).to_radians(),
        );
        let (inner, outer) = if l + r > 0.0 { (l, r) } else { (-r, -l) };
        // ideal: cot δ_o − cot δ_i = track / wheelbase (2.700 m in the scene)
        let ideal = (1.0 / (1.0 / outer.tan() - track / 2.7)).atan();
        let want = 100.0 * (inner - outer) / (ideal - outer);
        assert!((f(&s["ackermann_percent"][i]) - want).abs() < 1e-9);
    }
}

#[test]
fn a_wheel_rate_instead_of_the_coil_rate_gives_the_same_car_and_exactly_one_is_required() {
    let text = std::fs::read_to_string(repo_root().join("scenes/thesis.toml")).unwrap();
    let coil = "spring_rate_n_per_m = 340.0e3";
    assert!(text.contains(coil));
    let wheel = parse(
        "w.toml",
        &text.replace(coil, "wheel_rate_n_per_m = 85.0e3"),
        &[],
    )
    .unwrap();
    let given = parse("c.toml", &text, &[]).unwrap();
    let (a, b) = (
        wishbone::scene::build::solve_scene(&wheel).unwrap(),
        wishbone::scene::build::solve_scene(&given).unwrap(),
    );
    for (x, y) in a.iter().zip(&b) {
        for (wa, wb) in x.modes.omega_rad_s.iter().zip(&y.modes.omega_rad_s) {
            assert!(rel(*wa, *wb) < 1e-12);
        }
    }
    let e = parse("n.toml", &text.replace(coil, ""), &[]).unwrap_err();
    assert_eq!(e.key, "quarter_car.spring_rate_n_per_m");
    assert!(e.problem.contains("missing: give spring_rate_n_per_m"));
    // the passenger car gives its wheel rate: k = k_w / MR²
    let doc = run_json(&[
        "modes",
        scene_path("passenger_car.toml").to_str().unwrap(),
        "--json",
    ]);
    let s = &doc["suspension"];
    let mr = f(&s["spring_motion_ratio"]);
    assert!(rel(f(&s["wheel_rate_n_per_m"]), 30.0e3) < 1e-12);
    assert!(rel(f(&s["spring_rate_n_per_m"]), 30.0e3 / (mr * mr)) < 1e-12);
}

#[test]
fn the_csv_has_one_row_per_sweep_point_and_the_json_values() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("k.csv");
    let doc = run_json(&[
        "kinematics",
        "--points",
        "7",
        "--json",
        "--csv",
        path.to_str().unwrap(),
    ]);
    let csv = std::fs::read_to_string(&path).unwrap();
    let lines = crate::util::csv_table(&csv);
    assert_eq!(lines.len(), 1 + 3 * 7);
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(header[0], "sweep");
    let at = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let row: Vec<&str> = lines[3].split(',').collect();
    assert_eq!(row[0], "bump");
    let mr: f64 = row[at("spring_motion_ratio")].parse().unwrap();
    assert_eq!(mr, f(&doc["bump"]["spring_motion_ratio"][2]));
    let steer: Vec<&str> = lines[1 + 14].split(',').collect();
    assert_eq!(steer[0], "steer");
}

#[test]
fn help_states_the_sign_conventions() {
    for flag in ["-h", "--help"] {
        let (out, _dir) = run(&["kinematics", flag]);
        let text = String::from_utf8_lossy(&out.stdout);
        for phrase in [
            "SAE J670 / ISO 8855",
            "toe + toe-in",
            "camber − top inboard",
        ] {
            assert!(
                text.contains(phrase),
                "`kinematics {flag}` lacks `{phrase}`"
            );
        }
    }
}

#[test]
fn anti_dive_follows_the_side_view_instant_centre_by_hand() {
    // The passenger car's arms are inclined in side view. By hand: each arm's
    // plane (pivot axis + ball joint) cut by the longitudinal plane through the
    // contact patch; the lines' intersection is the side-view IC; anti-dive =
    // tan θ · L/H · β · 100 with β = (L_R + H·a/g)/L (the scene's vehicle data).
    let doc = run_json(&[
        "kinematics",
        scene_path("passenger_car.toml").to_str().unwrap(),
        "--json",
        "--points",
        "3",
    ]);
    let d = &doc["design"];
    let cp: Vec<f64> = d["contact_patch_m"]
        .as_array()
        .unwrap()
        .iter()
        .map(f)
        .collect();
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    // (front, rear, outer) of each arm, from scenes/passenger_car.toml
    let line = |front: [f64; 3], rear: [f64; 3], outer: [f64; 3]| {
        let n = cross(sub(rear, front), sub(outer, front));
        let c = n[0] * front[0] + n[1] * front[1] + n[2] * front[2] - n[1] * cp[1];
        (n[0], n[2], c)
    };
    let (a1, b1, c1) = line(
        [0.2, 0.36, 0.155],
        [-0.18, 0.38, 0.165],
        [0.005, 0.75, 0.135],
    );
    let (a2, b2, c2) = line([0.1, 0.46, 0.485], [-0.14, 0.47, 0.5], [-0.02, 0.69, 0.505]);
    let det = a1 * b2 - a2 * b1;
    let (x, z) = ((c1 * b2 - c2 * b1) / det, (a1 * c2 - a2 * c1) / det);
    let ic = d["sv_instant_centre_m"].as_array().unwrap();
    assert!((f(&ic[0]) - x).abs() < 1e-9 && (f(&ic[1]) - z).abs() < 1e-9);
    let tan = (z - cp[2]) / (cp[0] - x);
    let (l, h, lr, a) = (2.7, 0.55, 1.6, 5.8 / 9.81);
    let beta = (lr + h * a) / l;
    assert!((f(&d["front_brake_fraction"]) - beta).abs() < 1e-12);
    let want = 100.0 * tan * l / h * beta;
    assert!(
        (f(&d["anti_dive_percent"]) - want).abs() < 1e-9,
        "{} vs {want}",
        d["anti_dive_percent"]
    );
}

#[test]
fn the_design_metrics_for_parameter_studies_are_those_kinematics_prints() {
    let scene = wishbone::scene::load(&scene_path("passenger_car.toml"), &[]).unwrap();
    let wishbone::scene::SceneKind::DoubleWishbone(s) = scene.kind else {
        panic!("wishbone scene")
    };
    let m = wishbone::kinematics::scene::design_metrics(&s);
    let doc = run_json(&[
        "kinematics",
        scene_path("passenger_car.toml").to_str().unwrap(),
        "--json",
        "--points",
        "3",
    ]);
    let d = &doc["design"];
    assert_eq!(m.camber_gain_deg_per_m, f(&d["camber_gain_deg_per_m"]));
    assert_eq!(m.bump_steer_deg_per_m, f(&d["bump_steer_deg_per_m"]));
    assert_eq!(m.roll_centre_height_m, f(&d["roll_centre_height_m"]));
    assert_eq!(m.spring_motion_ratio, f(&d["spring_motion_ratio"]));
    assert_eq!(m.wheel_rate_n_per_m, f(&d["wheel_rate_n_per_m"]));
    assert_eq!(
        wishbone::kinematics::scene::motion_ratios(&s),
        (m.spring_motion_ratio, m.damper_motion_ratio)
    );
    // the exact camber gain at design against a central difference of the bump curve
    let b = run_json(&[
        "kinematics",
        scene_path("passenger_car.toml").to_str().unwrap(),
        "--json",
        "--bump-mm",
        "-0.01:0.01",
        "--points",
        "3",
    ]);
    let camber = &b["bump"]["camber_deg"];
    let fd = (f(&camber[2]) - f(&camber[0])) / 2e-5;
    assert!((fd - m.camber_gain_deg_per_m).abs() < 1e-5 * m.camber_gain_deg_per_m.abs());
}

/// The sweeps beyond reach that were bad input before (issue 19 §5): each
/// keeps the other sweeps' results, its unreached points `null` with the
/// reason, one `error:` line on stderr, exit 3.
#[test]
fn a_sweep_beyond_reach_keeps_the_others_and_exits_3() {
    let thesis = scene_path("thesis.toml").display().to_string();
    let car = scene_path("passenger_car.toml").display().to_string();
    let cases: [(&str, &[&str], &str, &str, &str); 4] = [
        (
            &thesis,
            &["--bump-mm", "-80:500"],
            "bump",
            "--bump-mm",
            "mm of bump travel (solved up to +400.00 mm): the upper arm passes over centre",
        ),
        (
            &thesis,
            &["--rack-mm", "-300:300"],
            "steer",
            "--rack-mm",
            "the tie rod lines up with the steering arm",
        ),
        (
            &thesis,
            &["--set", "hardpoints.tierod_inner_m=[-0.15, 0.62, 0.39]"],
            "bump",
            "--bump-mm",
            "of bump travel (solved up to -66.63 mm): the tie rod lines up with the steering arm",
        ),
        (
            &car,
            &["--roll-deg", "-20:20"],
            "roll",
            "--roll-deg",
            "° of body roll (solved up to +18.09 °): the tie rod (335.7 mm) cannot follow",
        ),
    ];
    for (scene, extra, sweep, flag, problem) in cases {
        let mut args = vec!["kinematics", scene, "--points", "11"];
        args.extend_from_slice(extra);
        let complete = {
            // the same sweeps, the failing one's range cut to what the default gives
            let mut a = args.clone();
            a.retain(|x| {
                !["-80:500", "-300:300", "-20:20"].contains(x)
                    && !["--bump-mm", "--rack-mm", "--roll-deg"].contains(x)
            });
            a.push("--json");
            let (o, _d) = run(&a);
            o
        };
        args.push("--json");
        let (o, _d) = run(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(3), "{args:?}: {err}");
        let lines: Vec<&str> = err.lines().filter(|l| l.starts_with("error:")).collect();
        let sides = doc_sides(&o.stdout);
        assert_eq!(lines.len(), sides, "{err}");
        assert!(
            lines[0].starts_with(&format!("error: {scene}: {flag}: the linkage cannot reach"))
                && lines[0].contains(problem),
            "{err}"
        );
        let doc: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let u = &doc["unreached"][0];
        assert_eq!(u["sweep"], sweep);
        assert_eq!(u["flag"], flag);
        assert!(
            lines[0].ends_with(&format!(
                "{} (the other sweeps' results are printed)",
                u["reason"].as_str().unwrap()
            )),
            "{u} {}",
            lines[0]
        );
        // the unreached points are null beyond the reached value, numbers up to it
        let (block, param, value) = match sweep {
            "bump" => ("bump", "travel_m", "camber_deg"),
            "roll" => ("roll", "roll_deg", "camber_deg"),
            _ => ("steer", "rack_m", "toe_left_deg"),
        };
        let scale = if sweep == "roll" {
            1f64.to_degrees()
        } else {
            1.0
        };
        // each side's reach (the whole range where that side did not stop)
        let mut reach = [f64::NEG_INFINITY, f64::INFINITY];
        for u in doc["unreached"].as_array().unwrap() {
            let reached = u["reached"].as_f64().unwrap() * scale;
            if u["target"].as_f64().unwrap() > 0.0 {
                reach[1] = reached;
            } else {
                reach[0] = reached;
            }
        }
        let params = doc[block][param].as_array().unwrap();
        let values = doc[block][value].as_array().unwrap();
        assert_eq!(params.len(), 11);
        let mut nulls = 0;
        for (p, v) in params.iter().zip(values) {
            let p = p.as_f64().unwrap();
            let beyond = p > reach[1] || p < reach[0];
            assert_eq!(
                v.is_null(),
                beyond,
                "{block}.{value} at {p}: {v} (reach {reach:?})"
            );
            nulls += v.is_null() as usize;
        }
        assert!(nulls > 0);
        // the other sweeps are those of a run without the failing range
        let whole: serde_json::Value = serde_json::from_slice(&complete.stdout).unwrap();
        for other in ["bump", "roll", "steer"].iter().filter(|b| **b != block) {
            if extra[0] == "--set" {
                continue; // the corner itself fails its bump: no complete run to compare
            }
            assert_eq!(doc[*other], whole[*other], "{other}");
        }
        assert_eq!(doc["design"], whole["design"]);
    }
    // the table says it too, and the exit status is the same
    let (o, _d) = run(&["kinematics", "--bump-mm", "-80:500", "--points", "5"]);
    assert_eq!(o.status.code(), Some(3));
    let table = String::from_utf8_lossy(&o.stdout);
    assert!(table.contains("   500.0 beyond reach"), "{table}");
    assert!(
        table.contains("beyond reach (--bump-mm): the upper arm passes over centre"),
        "{table}"
    );
    assert!(
        table.contains("\nRoll\n") && table.contains("\nSteer\n"),
        "{table}"
    );
}

/// The number of sides that stopped short in a `kinematics --json` output.
fn doc_sides(stdout: &[u8]) -> usize {
    let doc: serde_json::Value = serde_json::from_slice(stdout).unwrap();
    doc["unreached"].as_array().map_or(0, Vec::len)
}
