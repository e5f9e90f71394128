//! Every JSON document and CSV file records its inputs (issue 20 §5): the
//! program's version, the scene and the SHA-256 of its bytes — checked
//! against coreutils' `sha256sum`, an independent implementation — and the
//! overrides in command-line order.

use crate::util::{csv_table, repo_root, run_in, scene_path};
use std::path::Path;
use std::process::Command;

/// What `sha256sum FILE` prints for `path` (its first field).
fn sha256sum(path: &Path) -> String {
    let out = Command::new("sha256sum").arg(path).output().unwrap();
    assert!(out.status.success());
    String::from_utf8(out.stdout)
        .unwrap()
        .split_whitespace()
        .next()
        .unwrap()
        .to_string()
}

fn json_in(dir: &Path, args: &[&str]) -> serde_json::Value {
    let out = run_in(dir, args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// The `# key: value` lines a CSV file starts with.
fn comment_fields(text: &str) -> Vec<(String, String)> {
    text.lines()
        .take_while(|l| l.starts_with('#'))
        .filter_map(|l| l.strip_prefix("# ")?.split_once(": "))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

fn field<'a>(fields: &'a [(String, String)], key: &str) -> &'a str {
    fields
        .iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.as_str())
        .unwrap_or_else(|| panic!("no `# {key}:` line in {fields:?}"))
}

#[test]
fn every_json_document_names_its_program_scene_digest_and_overrides() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("car.toml");
    std::fs::copy(scene_path("passenger_car.toml"), &scene).unwrap();
    let digest = sha256sum(&scene);
    let sets = [
        "quarter_car.body_mass_kg=400",
        "vehicle.speeds_kmh=[60, 90]",
    ];
    for command in [
        "loads",
        "modes",
        "simulate",
        "kinematics",
        "frf",
        "speed-map",
        "load-sweep",
        "comfort",
    ] {
        let mut args = vec![command, "car.toml", "--json", "--quiet"];
        for s in sets {
            args.extend(["--set", s]);
        }
        if command == "simulate" {
            args.extend(["--model", "rigid", "--duration-s", "0.5"]);
        }
        if command == "speed-map" {
            // the scene's road is a bump: say which sine
            args.extend(["--wavelength-m", "5", "--amplitude-m", "0.01"]);
        }
        let doc = json_in(dir.path(), &args);
        let p = &doc["provenance"];
        assert_eq!(p["program"], "wishbone", "{command}");
        assert_eq!(p["version"], env!("CARGO_PKG_VERSION"), "{command}");
        assert_eq!(p["command"], command);
        assert_eq!(p["scene"], "car.toml", "{command}");
        assert_eq!(p["scene_sha256"], digest.as_str(), "{command}");
        assert_eq!(p["set"], serde_json::json!(sets), "{command}");
        let flags = p["overrides_from_flags"].as_array().unwrap();
        if command == "simulate" {
            // `--duration-s 0.5` is the override it stands for
            assert_eq!(flags, &[serde_json::json!("simulation.duration_s=0.5")]);
        } else {
            assert!(flags.is_empty(), "{command}: {flags:?}");
        }
    }
}

#[test]
fn the_embedded_scene_is_named_and_hashed_as_scenes_thesis_toml() {
    let dir = tempfile::tempdir().unwrap();
    let doc = json_in(dir.path(), &["modes", "--json"]);
    assert_eq!(doc["provenance"]["scene"], "<embedded scenes/thesis.toml>");
    assert_eq!(
        doc["provenance"]["scene_sha256"],
        sha256sum(&repo_root().join("scenes/thesis.toml")).as_str()
    );
    assert_eq!(doc["provenance"]["set"], serde_json::json!([]));
}

#[test]
fn csv_files_start_with_the_same_provenance_as_comment_lines() {
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_path("thesis.toml");
    let scene_arg = scene.to_str().unwrap();
    let digest = sha256sum(&scene);
    for (command, extra) in [
        ("simulate", vec!["--model", "rigid", "--speed-kmh", "80"]),
        ("frf", vec!["--model", "rigid"]),
        ("kinematics", vec!["--points", "3"]),
    ] {
        let mut args = vec![command, scene_arg, "--quiet", "--csv", "out.csv"];
        args.extend(["--set", "quarter_car.body_mass_kg=400"]);
        args.extend(&extra);
        let json_args: Vec<&str> = args.iter().copied().chain(["--json"]).collect();
        let doc = json_in(dir.path(), &json_args);
        let text = std::fs::read_to_string(dir.path().join("out.csv")).unwrap();
        let f = comment_fields(&text);
        assert_eq!(field(&f, "program"), "wishbone");
        assert_eq!(field(&f, "version"), env!("CARGO_PKG_VERSION"));
        assert_eq!(field(&f, "command"), command);
        assert_eq!(field(&f, "scene"), scene_arg);
        assert_eq!(field(&f, "scene_sha256"), digest);
        assert_eq!(field(&f, "set"), r#"["quarter_car.body_mass_kg=400"]"#);
        // the JSON of the same run says the same
        let p = &doc["provenance"];
        let flags: serde_json::Value =
            serde_json::from_str(field(&f, "overrides_from_flags")).unwrap();
        assert_eq!(flags, p["overrides_from_flags"], "{command}");
        // and the table after the `#` lines is a plain CSV table
        assert!(!csv_table(&text)[0].starts_with('#'));
    }
}

#[test]
fn sweep_files_carry_the_provenance_through_shards_and_merge() {
    let dir = tempfile::tempdir().unwrap();
    let sweep = |out: &str, shard: Option<&str>| {
        let mut args = vec![
            "sweep",
            "--vary",
            "quarter_car.body_mass_kg=300:500:3",
            "--metrics",
            "modes",
            "--set",
            "quarter_car.wheel_mass_kg=40",
            "--out",
            out,
        ];
        if let Some(s) = shard {
            args.extend(["--shard", s]);
        }
        let o = run_in(dir.path(), &args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    let thesis_digest = sha256sum(&repo_root().join("scenes/thesis.toml"));
    sweep("whole.csv", None);
    let f = comment_fields(&std::fs::read_to_string(dir.path().join("whole.csv")).unwrap());
    assert_eq!(field(&f, "command"), "sweep");
    assert_eq!(field(&f, "scene_sha256"), thesis_digest);
    assert_eq!(field(&f, "set"), r#"["quarter_car.wheel_mass_kg=40"]"#);

    sweep("whole.jsonl", None);
    let first = std::fs::read_to_string(dir.path().join("whole.jsonl")).unwrap();
    let head: serde_json::Value = serde_json::from_str(first.lines().next().unwrap()).unwrap();
    let p = &head["wishbone_sweep"]["provenance"];
    assert_eq!(p["scene_sha256"], thesis_digest.as_str());
    assert_eq!(
        p["set"],
        serde_json::json!(["quarter_car.wheel_mass_kg=40"])
    );

    // Parquet shards, merged into CSV: the provenance survives both.
    sweep("a.parquet", Some("0/2"));
    sweep("b.parquet", Some("1/2"));
    let o = run_in(
        dir.path(),
        &["merge", "merged.csv", "a.parquet", "b.parquet"],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let merged = std::fs::read_to_string(dir.path().join("merged.csv")).unwrap();
    assert_eq!(
        comment_fields(&merged),
        f,
        "the merged file records what the whole sweep does"
    );
}
