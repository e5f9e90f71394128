//! Hardpoints in and out (docs/hardpoints.md): `wishbone import adams|csv`
//! on the fixtures in `tests/hardpoints/` (the passenger-car corner of
//! `scenes/passenger_car.toml` written as an Adams/Car subsystem, x rearward,
//! y right, mm, origin 105 mm above the ground; and as a `name,x,y,z` table
//! with OptimumK-style names), the round trip import → export → import, bad
//! input (exit 2, file and line named, nothing written), the frame checks at
//! scene load and the unknown-key suggestion.

use crate::util::{repo_root, run_in, scene_path};
use std::path::{Path, PathBuf};
use std::process::Output;

fn fixture(name: &str) -> PathBuf {
    repo_root().join("tests/hardpoints").join(name)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn ok(dir: &Path, args: &[&str]) -> Output {
    let o = run_in(dir, args);
    assert!(
        o.status.success(),
        "wishbone {args:?} failed: {}",
        stderr(&o)
    );
    o
}

fn refused(dir: &Path, args: &[&str]) -> String {
    let o = run_in(dir, args);
    assert_eq!(
        o.status.code(),
        Some(2),
        "wishbone {args:?}: {}",
        stderr(&o)
    );
    assert!(o.stdout.is_empty(), "{args:?} printed a scene");
    let e = stderr(&o);
    assert!(!e.contains("panicked"), "{e}");
    e
}

/// The `[hardpoints]` points of a scene file, by key.
fn points(path: &Path) -> Vec<(String, [f64; 3])> {
    let t: toml::Table = std::fs::read_to_string(path).unwrap().parse().unwrap();
    let h = t["hardpoints"].as_table().unwrap();
    let mut out: Vec<_> = h
        .iter()
        .filter_map(|(k, v)| {
            let a = v.as_array()?;
            let f = |i: usize| {
                a[i].as_float()
                    .unwrap_or_else(|| a[i].as_integer().unwrap() as f64)
            };
            Some((k.clone(), [f(0), f(1), f(2)]))
        })
        .collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

fn scalar(path: &Path, table: &str, key: &str) -> f64 {
    let t: toml::Table = std::fs::read_to_string(path).unwrap().parse().unwrap();
    t[table][key].as_float().unwrap()
}

fn assert_same(a: &[(String, [f64; 3])], b: &[(String, [f64; 3])], tol: f64) {
    assert_eq!(
        a.iter().map(|p| &p.0).collect::<Vec<_>>(),
        b.iter().map(|p| &p.0).collect::<Vec<_>>()
    );
    for ((k, p), (_, q)) in a.iter().zip(b) {
        for i in 0..3 {
            assert!((p[i] - q[i]).abs() <= tol, "{k}[{i}]: {} vs {}", p[i], q[i]);
        }
    }
}

const PASSENGER_CAR: &str = "passenger_car.toml";

#[test]
fn an_adams_subsystem_imports_to_the_passenger_car_corner() {
    let dir = tempfile::tempdir().unwrap();
    let sub = fixture("front_suspension.sub");
    let out = dir.path().join("front.toml");
    let o = ok(
        dir.path(),
        &[
            "import",
            "adams",
            sub.to_str().unwrap(),
            "--ground-z",
            "-105",
            "--tire-radius-m",
            "0.316",
            "--tire-width-m",
            "0.205",
            "--fill-missing",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    let e = stderr(&o);
    // the spindle is not in an Adams subsystem: suggested, and said so
    assert!(e.contains("spindle_inner_m is SUGGESTED"), "{e}");
    assert!(
        e.contains("not used by the scene: drive_shaft_inr, subframe_front"),
        "{e}"
    );
    assert!(!e.contains("warning"), "{e}");
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.contains("# SUGGESTED"), "{text}");
    assert!(
        text.contains("spindle_inner_m = [0.0, 0.68, 0.316]"),
        "{text}"
    );
    assert!(text.contains("`lca_front`, line 27"), "{text}");
    // the points are scenes/passenger_car.toml's, to the last bit
    assert_same(&points(&out), &points(&scene_path(PASSENGER_CAR)), 1e-12);
    assert!((scalar(&out, "vehicle", "track_m") - 1.56).abs() < 1e-12);
    // it loads, as every command loads it, without a warning
    for cmd in [["modes", "--json"], ["kinematics", "--json"]] {
        let o = ok(dir.path(), &[cmd[0], cmd[1], out.to_str().unwrap()]);
        assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
    }
    // the contact patch gives the same ground as --ground-z
    let again = dir.path().join("again.toml");
    ok(
        dir.path(),
        &[
            "import",
            "adams",
            sub.to_str().unwrap(),
            "--tire-radius-m",
            "0.316",
            "--fill-missing",
            "--out",
            again.to_str().unwrap(),
        ],
    );
    assert_same(&points(&again), &points(&out), 1e-12);
    // hpl_ prefixes (template names) read the same
    let hpl = dir.path().join("hpl.sub");
    let t = std::fs::read_to_string(&sub)
        .unwrap()
        .replace("\n '", "\n 'hpl_");
    std::fs::write(&hpl, t).unwrap();
    let from_hpl = dir.path().join("hpl.toml");
    ok(
        dir.path(),
        &[
            "import",
            "adams",
            "hpl.sub",
            "--ground-z",
            "-105mm",
            "--tire-radius-m",
            "0.316",
            "--fill-missing",
            "--out",
            from_hpl.to_str().unwrap(),
        ],
    );
    assert_same(&points(&from_hpl), &points(&out), 1e-12);
}

#[test]
fn a_missing_point_is_refused_with_its_suggestion_and_nothing_written() {
    let dir = tempfile::tempdir().unwrap();
    let sub = fixture("front_suspension.sub");
    let e = refused(
        dir.path(),
        &[
            "import",
            "adams",
            sub.to_str().unwrap(),
            "--ground-z",
            "-105",
            "--out",
            "x.toml",
        ],
    );
    assert!(
        e.contains("hardpoints.spindle_inner_m: missing; suggested: on the wheel's spin axis 100 mm inboard of the wheel centre, [0.0, 0.68, 0.316] m: the file's static camber_angle 0.0° on line 45, toe_angle 0.0° on line 46"),
        "{e}"
    );
    assert!(
        e.contains("nothing was written") && e.contains("--fill-missing"),
        "{e}"
    );
    assert!(!dir.path().join("x.toml").exists());
    // an arm pivot has no suggestion: refused even with --fill-missing
    let t = std::fs::read_to_string(&sub).unwrap();
    let t: String = t
        .lines()
        .filter(|l| !l.contains("'uca_rear'"))
        .map(|l| format!("{l}\n"))
        .collect();
    std::fs::write(dir.path().join("no_uca_rear.sub"), t).unwrap();
    let e = refused(
        dir.path(),
        &[
            "import",
            "adams",
            "no_uca_rear.sub",
            "--fill-missing",
            "--out",
            "x.toml",
        ],
    );
    assert!(
        e.contains("hardpoints.uca_rear_m: missing; no suggestion"),
        "{e}"
    );
    assert!(!dir.path().join("x.toml").exists());
}

#[test]
fn the_spindle_follows_the_files_static_camber_and_toe() {
    let dir = tempfile::tempdir().unwrap();
    let sub = std::fs::read_to_string(fixture("front_suspension.sub"))
        .unwrap()
        .replace(
            "'camber_angle'          'left/right'      'real'       0.0",
            "'camber_angle'          'left/right'      'real'       -1.5",
        )
        .replace(
            "'toe_angle'             'left/right'      'real'       0.0",
            "'toe_angle'             'left/right'      'real'       0.25",
        );
    std::fs::write(dir.path().join("aligned.sub"), sub).unwrap();
    ok(
        dir.path(),
        &[
            "import",
            "adams",
            "aligned.sub",
            "--ground-z",
            "-105",
            "--fill-missing",
            "--out",
            "a.toml",
        ],
    );
    let o = ok(dir.path(), &["kinematics", "--json", "a.toml"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let d = &v["design"];
    assert!(
        (d["camber_deg"].as_f64().unwrap() - -1.5).abs() < 1e-6,
        "{d}"
    );
    assert!((d["toe_deg"].as_f64().unwrap() - 0.25).abs() < 1e-6, "{d}");
    // the radius derived from --ground-z puts the cambered wheel on the ground
    assert!(
        d["contact_patch_m"][2].as_f64().unwrap().abs() < 1e-8,
        "{d}"
    );
    // degrees are the default; radians are converted
    let sub = std::fs::read_to_string(dir.path().join("aligned.sub"))
        .unwrap()
        .replace("'degrees'", "'radians'")
        .replace("-1.5\n", "-0.02\n")
        .replace("0.25\n", "0.004\n");
    std::fs::write(dir.path().join("rad.sub"), sub).unwrap();
    ok(
        dir.path(),
        &[
            "import",
            "adams",
            "rad.sub",
            "--ground-z",
            "-105",
            "--fill-missing",
            "--out",
            "r.toml",
        ],
    );
    let o = ok(dir.path(), &["kinematics", "--json", "r.toml"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let camber = v["design"]["camber_deg"].as_f64().unwrap();
    assert!((camber - (-0.02f64).to_degrees()).abs() < 1e-6, "{camber}");
}

#[test]
fn without_a_ground_the_scene_warns_where_the_contact_patch_is() {
    let dir = tempfile::tempdir().unwrap();
    let sub = fixture("front_suspension.sub");
    let o = ok(
        dir.path(),
        &[
            "import",
            "adams",
            sub.to_str().unwrap(),
            "--fill-missing",
            "--out",
            "f.toml",
        ],
    );
    let e = stderr(&o);
    assert!(
        e.contains("the ground is taken as z = 0 of the file's frame"),
        "{e}"
    );
    assert!(
        e.contains("the contact patch is 105.0 mm below the frame's origin"),
        "{e}"
    );
    // the scene says so too, and the tyre is the starter's
    let text = std::fs::read_to_string(dir.path().join("f.toml")).unwrap();
    assert!(
        text.contains("# WARNING: ") && text.contains("the ground is taken as z = 0"),
        "{text}"
    );
    assert!(text.contains("tire_radius_m = 0.316                    # unloaded tyre radius, m: FROM THE STARTER SCENE"), "{text}");
    let o = ok(dir.path(), &["modes", "f.toml"]);
    assert!(stderr(&o).contains("hardpoints.wheel_center_m, hardpoints.tire_radius_m: the contact patch is 105.0 mm below the frame's origin"), "{}", stderr(&o));
}

#[test]
fn a_table_imports_in_its_frame_and_unit() {
    let dir = tempfile::tempdir().unwrap();
    let csv = fixture("points_mm.csv");
    let o = ok(
        dir.path(),
        &[
            "import",
            "csv",
            csv.to_str().unwrap(),
            "--frame",
            "x-rearward,y-right,z-up",
            "--units",
            "mm",
            "--out",
            "t.toml",
        ],
    );
    assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
    let t = dir.path().join("t.toml");
    assert_same(&points(&t), &points(&scene_path(PASSENGER_CAR)), 1e-12);
    assert!((scalar(&t, "hardpoints", "tire_radius_m") - 0.316).abs() < 1e-15);
    // without --out the scene goes to stdout, the same scene
    let o = ok(
        dir.path(),
        &[
            "import",
            "csv",
            csv.to_str().unwrap(),
            "--frame",
            "x-rearward,y-right,z-up",
            "--units",
            "mm",
        ],
    );
    std::fs::write(dir.path().join("stdout.toml"), &o.stdout).unwrap();
    assert_same(&points(&dir.path().join("stdout.toml")), &points(&t), 0.0);
    // an x that is not flipped does not go through silently
    let o = ok(
        dir.path(),
        &[
            "import",
            "csv",
            csv.to_str().unwrap(),
            "--frame",
            "x-forward,y-right,z-up",
            "--units",
            "mm",
            "--out",
            "wrong.toml",
        ],
    );
    let e = stderr(&o);
    assert!(
        e.contains("hardpoints.lca_front_m, hardpoints.lca_rear_m: the front pivot is 380.0 mm behind the rear one: x may point rearward"),
        "{e}"
    );
    // the frame and unit must be said
    let o = run_in(
        dir.path(),
        &["import", "csv", csv.to_str().unwrap(), "--units", "mm"],
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--frame"), "{}", stderr(&o));
}

#[test]
fn import_export_import_is_the_identity() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let sub = fixture("front_suspension.sub");
    ok(
        d,
        &[
            "import",
            "adams",
            sub.to_str().unwrap(),
            "--ground-z",
            "-105",
            "--tire-radius-m",
            "0.316",
            "--fill-missing",
            "--out",
            "a.toml",
        ],
    );
    // Adams: x rearward, y right, mm
    ok(d, &["export", "adams", "a.toml", "--out", "a.sub"]);
    let text = std::fs::read_to_string(d.join("a.sub")).unwrap();
    assert!(text.contains(" LENGTH  =  'mm'"), "{text}");
    assert!(text.contains("'lca_front'"), "{text}");
    assert!(
        text.contains("[PARAMETER]") && text.contains("'camber_angle'"),
        "{text}"
    );
    ok(
        d,
        &[
            "import",
            "adams",
            "a.sub",
            "--tire-radius-m",
            "0.316",
            "--out",
            "b.toml",
        ],
    );
    assert_same(&points(&d.join("b.toml")), &points(&d.join("a.toml")), 1e-9);
    // CSV in another frame and inches, and the default ISO metres
    for flags in [
        vec!["--frame", "x-rearward,y-right,z-up", "--units", "in"],
        vec!["--frame", "x-forward,y-left,z-up", "--units", "m"],
    ] {
        let mut export = vec!["export", "csv", "a.toml", "--out", "a.csv"];
        export.extend(&flags);
        ok(d, &export);
        let mut import = vec!["import", "csv", "a.csv", "--out", "c.toml", "--force"];
        import.extend(&flags);
        ok(d, &import);
        assert_same(&points(&d.join("c.toml")), &points(&d.join("a.toml")), 1e-9);
    }
    // the default CSV is ISO 8855 in metres
    ok(
        d,
        &[
            "export",
            "csv",
            scene_path(PASSENGER_CAR).to_str().unwrap(),
            "--out",
            "p.csv",
        ],
    );
    let text = std::fs::read_to_string(d.join("p.csv")).unwrap();
    assert!(
        text.starts_with("name,x,y,z\nlca_front,0.2,0.36,0.155\n"),
        "{text}"
    );
    // an existing scene is not overwritten without --force
    let e = refused(
        d,
        &[
            "import",
            "csv",
            "p.csv",
            "--frame",
            "x-forward",
            "--units",
            "m",
            "--out",
            "a.toml",
        ],
    );
    assert!(e.contains("exists already"), "{e}");
}

#[test]
fn bad_files_name_the_file_the_line_and_the_problem() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let sub = std::fs::read_to_string(fixture("front_suspension.sub")).unwrap();
    let cases: [(&str, String, &str); 6] = [
        (
            "no_block.sub",
            sub.replace("[HARDPOINT]", "[HARDPOINTS]"),
            "no_block.sub: [HARDPOINT]: no [HARDPOINT] block",
        ),
        (
            "bad_units.sub",
            sub.replace("'mm'", "'furlong'"),
            "bad_units.sub: line 12: [UNITS] LENGTH: `furlong` is not a length unit",
        ),
        (
            "no_units.sub",
            sub.replace(" LENGTH  =  'mm'\n", ""),
            "no_units.sub: [UNITS]: no [UNITS] block with LENGTH",
        ),
        (
            "not_a_number.sub",
            sub.replace("-750.0", "-75O.0"),
            "not_a_number.sub: line 29: lca_outer y_value: `-75O.0` is not a number",
        ),
        (
            "duplicate.sub",
            sub.replace("'lca_rear'", "'lca_front'"),
            "duplicate.sub: line 28: lca_front: `lca_front` is given twice: here and on line 27",
        ),
        (
            "short_row.sub",
            sub.replace("-100.0       -460.0", "-100.0"),
            "short_row.sub: line 30: [HARDPOINT] uca_front: 4 values where the header has 5 columns",
        ),
    ];
    for (name, text, want) in cases {
        std::fs::write(d.join(name), text).unwrap();
        let e = refused(
            d,
            &["import", "adams", name, "--fill-missing", "--out", "x.toml"],
        );
        assert!(e.contains(want), "{name}: {e}");
        assert!(!d.join("x.toml").exists(), "{name}");
    }
    // CSV: a non-number, a bad unit, a bad frame, an unreadable file
    std::fs::write(d.join("bad.csv"), "name,x,y,z\nlca_front,0.2,zero,0.1\n").unwrap();
    let e = refused(
        d,
        &[
            "import",
            "csv",
            "bad.csv",
            "--frame",
            "x-forward",
            "--units",
            "m",
        ],
    );
    assert!(
        e.contains("bad.csv: line 2: lca_front y: `zero` is not a number"),
        "{e}"
    );
    let e = refused(
        d,
        &[
            "import",
            "csv",
            "bad.csv",
            "--frame",
            "x-forward",
            "--units",
            "furlong",
        ],
    );
    assert!(
        e.contains("bad.csv: --units: `furlong` is not a length unit"),
        "{e}"
    );
    let e = refused(
        d,
        &[
            "import", "csv", "bad.csv", "--frame", "x-back", "--units", "m",
        ],
    );
    assert!(
        e.contains("bad.csv: --frame: `x-back` is not an axis"),
        "{e}"
    );
    let e = refused(
        d,
        &[
            "import",
            "csv",
            "none.csv",
            "--frame",
            "x-forward",
            "--units",
            "m",
        ],
    );
    assert!(e.contains("none.csv: cannot read the file"), "{e}");
    let e = refused(
        d,
        &[
            "import",
            "adams",
            fixture("front_suspension.sub").to_str().unwrap(),
            "--ground-z",
            "low",
        ],
    );
    assert!(e.contains("--ground-z: `low` is not a length"), "{e}");
    // a unit slip (mm read as m) gives a scene that does not load: refused
    let csv = fixture("points_mm.csv");
    let e = refused(
        d,
        &[
            "import",
            "csv",
            csv.to_str().unwrap(),
            "--frame",
            "x-rearward,y-right",
            "--units",
            "m",
            "--out",
            "x.toml",
        ],
    );
    assert!(
        e.contains("the imported scene does not load, so nothing was written"),
        "{e}"
    );
    assert!(
        e.contains("must lie in [-10, 10]") && e.contains("lengths in m;"),
        "{e}"
    );
    assert!(!d.join("x.toml").exists());
}

#[test]
fn the_frame_checks_warn_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_path(PASSENGER_CAR);
    let s = scene.to_str().unwrap();
    let warns = |sets: &[&str]| {
        let mut args = vec!["modes", s];
        for x in sets {
            args.push("--set");
            args.push(x);
        }
        stderr(&ok(dir.path(), &args))
    };
    let e = warns(&["hardpoints.tire_radius_m=0.421"]);
    assert!(e.contains("hardpoints.wheel_center_m, hardpoints.tire_radius_m: the contact patch is 105.0 mm below the frame's origin"), "{e}");
    let e = warns(&["vehicle.track_m=1.7"]);
    assert!(e.contains("vehicle.track_m, hardpoints.wheel_center_m: the track is 1.700 m but twice the contact patch's y is 1.560 m (8.235 % narrower)"), "{e}");
    let e = warns(&["hardpoints.uca_front_m=[-0.15, 0.46, 0.485]"]);
    assert!(e.contains("hardpoints.uca_front_m, hardpoints.uca_rear_m: the front pivot is 10.00 mm behind the rear one: x may point rearward"), "{e}");
    // a scene that means it says so
    let e = warns(&[
        "vehicle.track_m=1.7",
        "warnings.allow=[\"track_vs_contact_patch\"]",
    ]);
    assert!(!e.contains("vehicle.track_m"), "{e}");
    let o = run_in(
        dir.path(),
        &["modes", s, "--set", "warnings.allow=[\"track_vs_contact\"]"],
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("did you mean `track_vs_contact_patch`?"),
        "{}",
        stderr(&o)
    );
    // no shipped scene warns about its frame
    for name in [
        "thesis.toml",
        "passenger_car.toml",
        "starter/passenger_car.toml",
    ] {
        let e = stderr(&ok(
            dir.path(),
            &["modes", scene_path(name).to_str().unwrap()],
        ));
        for w in [
            "x may point rearward",
            "contact patch is",
            "twice the contact patch",
        ] {
            assert!(!e.contains(w), "{name}: {e}");
        }
    }
}

#[test]
fn an_unknown_key_suggests_the_nearest() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(scene_path(PASSENGER_CAR))
        .unwrap()
        .replace("wheel_center_m =", "wheel_centre_m =");
    std::fs::write(dir.path().join("typo.toml"), text).unwrap();
    let e = refused(dir.path(), &["modes", "typo.toml"]);
    assert!(
        e.contains("typo.toml: hardpoints.wheel_centre_m: unknown field `wheel_centre_m`"),
        "{e}"
    );
    assert!(e.contains("did you mean `wheel_center_m`?"), "{e}");
    let e = refused(dir.path(), &["modes", "--set", "quarter_car.body_mass=400"]);
    assert!(e.contains("did you mean `body_mass_kg`?"), "{e}");
    let text = std::fs::read_to_string(scene_path(PASSENGER_CAR))
        .unwrap()
        .replace(
            "template = \"double_wishbone\"",
            "template = \"double_wishbon\"",
        );
    std::fs::write(dir.path().join("template.toml"), text).unwrap();
    let e = refused(dir.path(), &["modes", "template.toml"]);
    assert!(e.contains("unknown template `double_wishbon`: expected `double_wishbone` or `frame`; did you mean `double_wishbone`?"), "{e}");
}

#[test]
fn every_command_in_docs_hardpoints_md_runs() {
    let text = std::fs::read_to_string(repo_root().join("docs/hardpoints.md")).unwrap();
    let root = repo_root();
    let dir = tempfile::tempdir().unwrap();
    let mut in_sh = false;
    let mut ran = 0;
    for line in text.lines() {
        if line.starts_with("```") {
            in_sh = line == "```sh";
            continue;
        }
        let Some(rest) = line.strip_prefix("wishbone ").filter(|_| in_sh) else {
            continue;
        };
        let (cmd, want) = match rest.split_once('#') {
            Some((c, note)) if note.trim() == "exit 2" => (c, 2),
            Some((c, _)) => (c, 0),
            None => (rest, 0),
        };
        let args: Vec<String> = cmd
            .split_whitespace()
            .map(|w| {
                ["tests/hardpoints/", "tests/chrono/", "scenes/"]
                    .iter()
                    .find(|p| w.starts_with(*p))
                    .map_or(w.to_string(), |_| root.join(w).display().to_string())
            })
            .collect();
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = run_in(dir.path(), &args);
        assert_eq!(
            o.status.code(),
            Some(want),
            "docs/hardpoints.md: `wishbone {cmd}`: {}",
            stderr(&o)
        );
        ran += 1;
    }
    assert!(ran >= 10, "ran only {ran} commands");
}
