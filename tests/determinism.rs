//! Determinism: the same scene and flags give byte-identical `--json` output
//! (and CSV) across runs of the real binary.

use crate::util::{run, scene_path};

fn stdout_of(args: &[&str]) -> Vec<u8> {
    let (out, _dir) = run(args);
    assert!(
        out.status.success(),
        "wishbone {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(!out.stdout.is_empty());
    out.stdout
}

fn assert_same_twice(args: &[&str]) {
    let (a, b) = (stdout_of(args), stdout_of(args));
    assert!(
        a == b,
        "wishbone {args:?} printed different bytes on two runs"
    );
}

#[test]
fn modes_json_is_byte_identical_across_runs() {
    assert_same_twice(&["modes", "--json"]);
    let column = scene_path("reference/column.toml");
    assert_same_twice(&["modes", column.to_str().unwrap(), "--json"]);
}

#[test]
fn loads_json_is_byte_identical_across_runs() {
    assert_same_twice(&[
        "loads",
        "--json",
        "--set",
        "vehicle.speeds_kmh=[40, 80, 120]",
    ]);
}

#[test]
fn simulate_json_and_csv_are_byte_identical_across_runs() {
    assert_same_twice(&["simulate", "--json", "--duration-s", "1"]);
    assert_same_twice(&[
        "simulate",
        "--json",
        "--duration-s",
        "0.5",
        "--integrator",
        "rk45",
        "--model",
        "rigid",
    ]);
    // the random road: the seed fixes it
    let iso = [
        "simulate",
        "--json",
        "--duration-s",
        "1",
        "--model",
        "rigid",
        "--set",
        "road={ profile = \"iso8608\", class = \"C\", seed = 7 }",
        "--csv",
        "out.csv",
    ];
    let (a, da) = run(&iso);
    let (b, db) = run(&iso);
    assert!(
        a.status.success() && b.status.success(),
        "{}",
        String::from_utf8_lossy(&a.stderr)
    );
    assert!(
        a.stdout == b.stdout,
        "the ISO 8608 run printed different JSON"
    );
    let (ca, cb) = (
        std::fs::read(da.path().join("out.csv")).unwrap(),
        std::fs::read(db.path().join("out.csv")).unwrap(),
    );
    assert!(
        ca.len() > 1000 && ca == cb,
        "the ISO 8608 run wrote different CSV"
    );
}
