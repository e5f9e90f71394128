//! `wishbone optimize`, end to end on the real binary: a known geometry
//! recovered from a perturbed start; a target the bounds cannot meet, its
//! best compromise and the bound that stops it, checked against the
//! `kinematics` command at both bounds; the written scene measured again
//! by `wishbone kinematics --json` (points, a range's RMS, a linked axis);
//! the same inputs giving byte-identical output. Bad input: tests/bad_input.rs.

use crate::util::{run, run_in, run_json, scene_path};
use serde_json::Value;

fn pc() -> String {
    scene_path("passenger_car.toml").display().to_string()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// `a` and `b` equal to a few ulps (JSON's float parsing may miss by one).
fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-12 * b.abs().max(1e-3),
        "{what}: {a:e} vs {b:e}"
    );
}

fn design(scene: &str, sets: &[&str]) -> Value {
    let mut args = vec!["kinematics", scene, "--json", "--points", "3"];
    for s in sets {
        args.extend(["--set", s]);
    }
    run_json(&args)["design"].clone()
}

fn point(toml: &toml::Table, name: &str, i: usize) -> f64 {
    toml["hardpoints"][name][i].as_float().unwrap()
}

#[test]
fn recovers_a_known_geometry_from_a_perturbed_start() {
    let scene = pc();
    let d = design(&scene, &[]);
    let (gain, steer) = (
        f(&d["camber_gain_deg_per_m"]),
        f(&d["bump_steer_deg_per_m"]),
    );
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("back.toml");
    let targets = [
        format!("camber_gain_deg_per_m={gain}±0.01"),
        format!("bump_steer_deg_per_m={steer}±0.01"),
    ];
    let out_s = out.display().to_string();
    let args = [
        "optimize",
        &scene,
        "--set",
        "hardpoints.uca_front_m.2=0.497",
        "--set",
        "hardpoints.tierod_inner_m.2=0.183",
        "--target",
        &targets[0],
        "--target",
        &targets[1],
        "--free",
        "hardpoints.uca_front_m.2=0.46:0.52",
        "--free",
        "hardpoints.tierod_inner_m.2=0.17:0.21",
        "--out",
        &out_s,
        "--json",
    ];
    let r = run_json(&args);
    // the perturbed start misses both
    let start = design(
        &scene,
        &[
            "hardpoints.uca_front_m.2=0.497",
            "hardpoints.tierod_inner_m.2=0.183",
        ],
    );
    close(
        f(&r["targets"][0]["start"]),
        f(&start["camber_gain_deg_per_m"]),
        "start gain",
    );
    assert!((f(&start["camber_gain_deg_per_m"]) - gain).abs() > 1.0);
    assert!((f(&start["bump_steer_deg_per_m"]) - steer).abs() > 1.0);
    assert_eq!(r["all_met"], true, "{r:#}");
    for (t, want) in r["targets"].as_array().unwrap().iter().zip([gain, steer]) {
        let (achieved, residual) = (f(&t["achieved"]), f(&t["residual"]));
        assert!(residual.abs() <= 0.01, "{t}");
        close(achieved - want, residual, "residual = achieved − target");
        assert_eq!(t["met"], true);
    }
    // the metrics are met by the original points (a 2 × 2 problem: one solution near)
    let original: toml::Table = std::fs::read_to_string(&scene).unwrap().parse().unwrap();
    let back: toml::Table = std::fs::read_to_string(&out).unwrap().parse().unwrap();
    for (name, i) in [("uca_front_m", 2), ("tierod_inner_m", 2)] {
        let (a, b) = (point(&back, name, i), point(&original, name, i));
        assert!((a - b).abs() < 1e-7, "{name}.{i}: {a} vs {b}");
    }
    // the moved points' changes as reported
    let free = r["free"].as_array().unwrap();
    close(
        f(&free[0]["change"]),
        f(&free[0]["value"]) - 0.497,
        "change",
    );
    close(
        f(&free[0]["value"]),
        point(&back, "uca_front_m", 2),
        "written",
    );
    // the written scene, measured again, gives the reported values
    let again = design(&out_s, &[]);
    close(
        f(&again["camber_gain_deg_per_m"]),
        f(&r["targets"][0]["achieved"]),
        "gain",
    );
    close(
        f(&again["bump_steer_deg_per_m"]),
        f(&r["targets"][1]["achieved"]),
        "steer",
    );
    // the scene's comments stay; the header says how it was made
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(
        text.starts_with("# Optimised by `wishbone optimize`"),
        "{text}"
    );
    assert!(text.contains("[R] J. Reimpell, H. Stoll"), "{text}");
    assert!(text.contains("# B, inside the wheel: a small scrub radius [R]"));
}

#[test]
fn a_target_the_bounds_cannot_meet_gives_the_best_compromise_and_names_the_bound() {
    let scene = pc();
    let key = "hardpoints.tierod_inner_m.2";
    let r = run_json(&[
        "optimize",
        &scene,
        "--target",
        "bump_steer_deg_per_m=-50",
        "--target",
        "spring_motion_ratio=0.64",
        "--free",
        "hardpoints.tierod_inner_m.2=0.185:0.195",
        "--free",
        "hardpoints.spring_lower_m.1=0.55:0.65",
        "--json",
    ]);
    let t = &r["targets"][0];
    assert_eq!(r["all_met"], false);
    assert_eq!(t["met"], false);
    assert_eq!(t["limited_by"][0]["key"], key, "{t}");
    assert_eq!(t["limited_by"][0]["bound"], "upper");
    let note = t["note"].as_str().unwrap();
    assert!(
        note.contains(&format!(
            "the best compromise; `{key}` is at its upper bound"
        )),
        "{note}"
    );
    assert_eq!(r["free"][0]["value"], 0.195);
    assert_eq!(r["free"][0]["at_bound"], "upper");
    // the met target has no note and no limit
    assert_eq!(r["targets"][1]["met"], true);
    assert!(r["targets"][1]["note"].is_null());
    assert!(r["targets"][1]["limited_by"].as_array().unwrap().is_empty());
    // independently: the kinematics command at the optimum and at the other bound
    let seat = format!("hardpoints.spring_lower_m.1={}", f(&r["free"][1]["value"]));
    let at = |z: f64| {
        let set = format!("{key}={z}");
        f(&design(&scene, &[&set, &seat])["bump_steer_deg_per_m"])
    };
    let (upper, lower) = (at(0.195), at(0.185));
    close(f(&t["achieved"]), upper, "achieved at the upper bound");
    assert!(
        (upper + 50.0).abs() < (lower + 50.0).abs(),
        "{upper} {lower}"
    );
    // and the table says it in words
    let (out, _dir) = run(&[
        "optimize",
        &scene,
        "--target",
        "bump_steer_deg_per_m=-50",
        "--free",
        "hardpoints.tierod_inner_m.2=0.185:0.195",
    ]);
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(table.contains("NOT MET"), "{table}");
    assert!(
        table.contains("`hardpoints.tierod_inner_m.2` is at its upper bound"),
        "{table}"
    );
}

#[test]
fn the_written_scene_reproduces_point_range_and_linked_targets() {
    let scene = pc();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("tuned.toml");
    let out_s = out.display().to_string();
    let r = run_json(&[
        "optimize",
        &scene,
        "--target",
        "toe_deg@-25:25mm=0±0.002",
        "--target",
        "camber_deg@30mm=-0.9±0.01",
        "--target",
        "roll_centre_height_m=0.07±0.002",
        "--weight",
        "toe_deg=4",
        "--free",
        "hardpoints.tierod_inner_m.2=0.17:0.21",
        "--free",
        "hardpoints.tierod_inner_m.1=0.34:0.42",
        "--free",
        "hardpoints.uca_front_m.2=0.46:0.52",
        "--link",
        "hardpoints.uca_rear_m.2=hardpoints.uca_front_m.2",
        "--out",
        &out_s,
        "--json",
    ]);
    assert_eq!(r["targets"][0]["weight"], 4.0);
    let back: toml::Table = std::fs::read_to_string(&out).unwrap().parse().unwrap();
    // the linked pivot moved with its partner: the axis' slope as in the scene (0.500 − 0.485)
    close(
        point(&back, "uca_rear_m", 2) - point(&back, "uca_front_m", 2),
        0.015,
        "linked offset",
    );
    let linked = &r["linked"][0];
    assert_eq!(linked["key"], "hardpoints.uca_rear_m.2");
    close(
        f(&linked["value"]),
        point(&back, "uca_rear_m", 2),
        "linked value",
    );
    close(
        f(&linked["change"]),
        f(&r["free"][2]["change"]),
        "moved as a whole",
    );
    // the range: the RMS of toe over 11 points of the bump curve of the written scene
    let k = run_json(&[
        "kinematics",
        &out_s,
        "--json",
        "--bump-mm",
        "-25:25",
        "--points",
        "11",
    ]);
    let toe: Vec<f64> = k["bump"]["toe_deg"]
        .as_array()
        .unwrap()
        .iter()
        .map(f)
        .collect();
    let rms = (toe.iter().map(|t| t * t).sum::<f64>() / toe.len() as f64).sqrt();
    let t0 = &r["targets"][0];
    assert!(
        (f(&t0["residual"]) - rms).abs() < 1e-12,
        "{} vs {rms}",
        t0["residual"]
    );
    for (a, b) in t0["values"].as_array().unwrap().iter().zip(&toe) {
        assert!((f(a) - b).abs() < 1e-12);
    }
    let mean = toe.iter().sum::<f64>() / toe.len() as f64;
    assert!((f(&t0["achieved"]) - mean).abs() < 1e-12);
    // a point of the bump curve and a design value
    let k = run_json(&[
        "kinematics",
        &out_s,
        "--json",
        "--bump-mm",
        "0:30",
        "--points",
        "2",
    ]);
    close(
        f(&r["targets"][1]["achieved"]),
        f(&k["bump"]["camber_deg"][1]),
        "camber at 30 mm",
    );
    close(
        f(&r["targets"][2]["achieved"]),
        f(&k["design"]["roll_centre_height_m"]),
        "roll-centre height",
    );
    // every target's residual and verdict follow from its value
    for t in r["targets"].as_array().unwrap() {
        let met = f(&t["residual"]).abs() <= f(&t["tolerance"]);
        assert_eq!(t["met"], met, "{t}");
    }
}

#[test]
fn the_same_inputs_give_byte_identical_output() {
    let scene = pc();
    let dir = tempfile::tempdir().unwrap();
    let go = |json: bool| {
        let mut args = vec![
            "optimize",
            scene.as_str(),
            "--target",
            "camber_gain_deg_per_m=-22",
            "--target",
            "toe_deg@-20:20mm=0",
            "--free",
            "hardpoints.uca_front_m.2=0.46:0.52",
            "--free",
            "hardpoints.tierod_inner_m.2=0.17:0.21",
            "--out",
            "o.toml",
        ];
        if json {
            args.push("--json");
        }
        let out = run_in(dir.path(), &args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        (
            out.stdout,
            std::fs::read(dir.path().join("o.toml")).unwrap(),
        )
    };
    for json in [false, true] {
        let (a, fa) = go(json);
        let (b, fb) = go(json);
        assert_eq!(a, b, "stdout differs");
        assert_eq!(fa, fb, "the written scene differs");
    }
}

#[test]
fn the_help_lists_every_metric() {
    let (out, _dir) = run(&["optimize", "--help"]);
    let help = String::from_utf8_lossy(&out.stdout);
    for m in &wishbone::optimize::metric::METRICS {
        assert!(help.contains(m.name), "{} missing from --help", m.name);
    }
    let doc = std::fs::read_to_string(crate::util::repo_root().join("docs/optimize.md")).unwrap();
    for m in &wishbone::optimize::metric::METRICS {
        assert!(
            doc.contains(&format!("`{}`", m.name)),
            "{} missing from docs/optimize.md",
            m.name
        );
    }
}
