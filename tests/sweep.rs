//! `wishbone sweep` and `wishbone merge`: grid counts, Latin hypercube
//! strata, rows equal to the single-run commands' JSON, shards (flag, Slurm,
//! Kubernetes) merged byte-identical to the whole sweep in every format,
//! failure rows, the Pareto front against its definition, and bad input.
//!
//! `WISHBONE_BIN`, when set, names the binary to run instead of the one
//! cargo built (a target directory shared by several checkouts holds only
//! the last one built).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use wishbone::sweep::output::read;
use wishbone::sweep::table::{Header, Row};

fn bin() -> PathBuf {
    std::env::var_os("WISHBONE_BIN")
        .map(PathBuf::from)
        .unwrap_or_else(crate::util::wishbone_bin)
}

fn run_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(bin())
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the wishbone binary runs")
}

fn run_json(args: &[&str]) -> serde_json::Value {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(dir.path(), args);
    assert!(
        out.status.success(),
        "wishbone {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

const K: &str = "quarter_car.spring_rate_n_per_m";
const D: &str = "damping.a1_per_s";

fn sweep(dir: &Path, args: &[&str]) -> Output {
    let mut all = vec!["sweep"];
    all.extend_from_slice(args);
    let out = run_in(dir, &all);
    assert!(
        out.status.success(),
        "wishbone {all:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn rows(path: &Path) -> (Header, Vec<Row>) {
    let mut header = None;
    let mut rows = Vec::new();
    read(
        path,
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
    (header.unwrap(), rows)
}

/// `a` and `b` equal up to serde_json's float parsing (without its
/// `float_roundtrip` feature it may miss the nearest double by an ulp).
fn same(a: f64, b: f64, what: &str) {
    assert!(
        a == b || ((a - b) / b).abs() <= 4.0 * f64::EPSILON,
        "{what}: sweep {a:e}, single run {b:e}"
    );
}

fn metric(h: &Header, r: &Row, name: &str) -> f64 {
    r.metrics[h
        .metric_index(name)
        .unwrap_or_else(|| panic!("no column {name}"))]
}

#[test]
fn a_grid_has_the_product_of_its_axes_in_id_order() {
    let dir = tempfile::tempdir().unwrap();
    let out = sweep(
        dir.path(),
        &[
            "--vary",
            &format!("{K}=2e5:5e5:4"),
            "--vary",
            &format!("{D}=1:4:3"),
            "--metrics",
            "ride",
            "--out",
            "g.csv",
        ],
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("12 of 12 variants"));
    let (h, rows) = rows(&dir.path().join("g.csv"));
    assert_eq!(h.variants, 12);
    assert_eq!(rows.len(), 12);
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.id, i as u64);
        let (ki, di) = (i / 3, i % 3);
        assert_eq!(
            r.parameters,
            vec![2e5 + 1e5 * ki as f64, 1.0 + 1.5 * di as f64]
        );
    }
}

#[test]
fn a_latin_hypercube_uses_each_stratum_of_each_axis_once() {
    let dir = tempfile::tempdir().unwrap();
    let n = 40;
    sweep(
        dir.path(),
        &[
            "--vary",
            &format!("{K}=2e5:5e5"),
            "--vary",
            &format!("{D}=1:4"),
            "--lhs",
            &n.to_string(),
            "--seed",
            "7",
            "--metrics",
            "ride",
            "--out",
            "l.jsonl",
        ],
    );
    let (_, rows) = rows(&dir.path().join("l.jsonl"));
    assert_eq!(rows.len(), n);
    for (axis, (lo, hi)) in [(2e5, 5e5), (1.0, 4.0)].into_iter().enumerate() {
        let mut hits = vec![0; n];
        for r in &rows {
            hits[((r.parameters[axis] - lo) / (hi - lo) * n as f64).floor() as usize] += 1;
        }
        assert!(hits.iter().all(|&h| h == 1), "axis {axis}: {hits:?}");
    }
}

/// Each metric of a row is what `modes`, `frf`, `comfort` and `load-sweep`
/// print for the same `--set` (tire load and travel have no single-run
/// command; they are checked against a Lyapunov solution in the unit tests).
#[test]
fn a_row_equals_the_single_run_commands_json() {
    let dir = tempfile::tempdir().unwrap();
    sweep(
        dir.path(),
        &[
            "--vary",
            &format!("{K}=2.5e5:4.5e5:2"),
            "--vary",
            "quarter_car.body_mass_kg=600:700:2",
            "--class",
            "D",
            "--out",
            "r.jsonl",
        ],
    );
    let (h, rows) = rows(&dir.path().join("r.jsonl"));
    for r in &rows[1..3] {
        assert!(r.error.is_none(), "{:?}", r.error);
        let set = [
            "--set".to_string(),
            format!("{K}={:?}", r.parameters[0]),
            "--set".to_string(),
            format!("quarter_car.body_mass_kg={:?}", r.parameters[1]),
        ];
        let with = |cmd: &[&str]| {
            let mut a: Vec<&str> = cmd.to_vec();
            a.extend(set.iter().map(String::as_str));
            run_json(&a)
        };
        let modes = with(&["modes", "--json"]);
        for m in modes["models"].as_array().unwrap() {
            let name = m["name"].as_str().unwrap();
            for (i, w) in m["natural_frequencies_rad_s"]
                .as_array()
                .unwrap()
                .iter()
                .enumerate()
            {
                let col = format!("modes.{name}.{}.omega_rad_s", i + 1);
                same(metric(&h, r, &col), w.as_f64().unwrap(), &col);
                let col = format!("modes.{name}.{}.damping_ratio", i + 1);
                same(
                    metric(&h, r, &col),
                    m["damping_ratios"][i].as_f64().unwrap(),
                    &col,
                );
            }
            let f1 = m["natural_frequencies_hz"][0].as_f64().unwrap();
            same(
                metric(&h, r, &format!("ride.{name}.frequency_hz")),
                f1,
                "ride frequency",
            );
        }
        let frf = with(&["frf", "--json"]);
        for m in frf["models"].as_array().unwrap() {
            let name = m["name"].as_str().unwrap();
            let first = &m["resonances"][0];
            assert_eq!(first["mode"], 1);
            same(
                metric(&h, r, &format!("ride.{name}.body_transmissibility")),
                first["body_displacement"]["magnitude"].as_f64().unwrap(),
                "transmissibility",
            );
        }
        for speed in ["80", "120"] {
            let comfort = with(&["comfort", "--json", "--class", "D", "--speed-kmh", speed]);
            for m in comfort["models"].as_array().unwrap() {
                let name = m["name"].as_str().unwrap();
                let col = format!("comfort.{name}.{speed}kmh.a_w_m_s2");
                same(
                    metric(&h, r, &col),
                    m["weighted_rms_m_s2"].as_f64().unwrap(),
                    &col,
                );
            }
        }
        let sweep = with(&["load-sweep", "--json"]);
        let mut least = f64::INFINITY;
        for c in sweep["cases"].as_array().unwrap() {
            let label = match c["speed_kmh"].as_f64() {
                Some(v) => format!("{}_{v}kmh", c["name"].as_str().unwrap()),
                None => c["name"].as_str().unwrap().to_string(),
            };
            let col = format!("buckling.{label}.lambda_cr");
            match c["buckling_load_factor"].as_f64() {
                Some(l) => {
                    same(metric(&h, r, &col), l, &col);
                    least = least.min(l);
                }
                None => assert!(metric(&h, r, &col).is_nan(), "{col}"),
            }
            for link in c["links"].as_array().unwrap() {
                assert!(
                    link["load_ratio"].as_f64().unwrap()
                        <= metric(&h, r, "buckling.max_load_ratio")
                );
            }
        }
        same(metric(&h, r, "buckling.lambda_cr_min"), least, "least λ_cr");
        let kinematics = with(&["kinematics", "--json", "--points", "3"]);
        for name in [
            "spring_motion_ratio",
            "damper_motion_ratio",
            "wheel_rate_n_per_m",
            "ride_rate_n_per_m",
            "ride_frequency_hz",
            "camber_gain_deg_per_m",
            "bump_steer_deg_per_m",
            "roll_centre_height_m",
        ] {
            let col = format!("kinematics.{name}");
            same(
                metric(&h, r, &col),
                kinematics["design"][name].as_f64().unwrap(),
                &col,
            );
        }
        same(
            metric(&h, r, "buckling.max_load_ratio"),
            1.0 / least,
            "P/P_cr",
        );
    }
}

fn bytes(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap()
}

/// Shards from `--shard`, from Slurm's and from Kubernetes' variables,
/// each a separate process, merged: byte for byte the unsharded sweep, in
/// every format, and the thread count changes nothing.
#[test]
fn shards_merge_byte_identical_to_the_whole_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let vary = [
        "--vary".to_string(),
        format!("{K}=2e5:5e5:5"),
        "--vary".to_string(),
        format!("{D}=1:4:4"),
        "--metrics".to_string(),
        "modes,ride".to_string(),
    ];
    let base: Vec<&str> = vary.iter().map(String::as_str).collect();
    for ext in ["csv", "jsonl", "parquet"] {
        let whole = format!("whole.{ext}");
        let mut a = base.clone();
        a.extend(["--threads", "1", "--out", &whole]);
        sweep(dir.path(), &a);
        let mut a = base.clone();
        let two = format!("two.{ext}");
        a.extend(["--threads", "2", "--out", &two]);
        sweep(dir.path(), &a);
        assert!(
            bytes(&dir.path().join(&whole)) == bytes(&dir.path().join(&two)),
            "{ext}: 1 and 2 threads differ"
        );
        for (how, n) in [("flag", 3u64), ("slurm", 4), ("k8s", 6)] {
            let mut parts = Vec::new();
            for i in 0..n {
                let part = format!("{how}-{i}.{ext}");
                let mut cmd = Command::new(bin());
                cmd.current_dir(dir.path())
                    .arg("sweep")
                    .args(&base)
                    .args(["--out", &part]);
                match how {
                    "flag" => {
                        cmd.args(["--shard", &format!("{i}/{n}")]);
                    }
                    "slurm" => {
                        cmd.env("SLURM_ARRAY_TASK_ID", (i + 1).to_string())
                            .env("SLURM_ARRAY_TASK_MIN", "1")
                            .env("SLURM_ARRAY_TASK_COUNT", n.to_string());
                    }
                    _ => {
                        cmd.env("JOB_COMPLETION_INDEX", i.to_string())
                            .args(["--shard-count", &n.to_string()]);
                    }
                }
                let out = cmd.output().unwrap();
                assert!(
                    out.status.success(),
                    "{}",
                    String::from_utf8_lossy(&out.stderr)
                );
                parts.push(part);
            }
            // Shards hold disjoint id ranges that together are all ids.
            let mut ids: Vec<u64> = parts
                .iter()
                .flat_map(|p| rows(&dir.path().join(p)).1.into_iter().map(|r| r.id))
                .collect();
            ids.sort();
            assert_eq!(ids, (0..20).collect::<Vec<_>>(), "{how}");
            let merged = format!("merged-{how}.{ext}");
            let mut args = vec!["merge", merged.as_str()];
            parts.reverse(); // any order of the inputs
            args.extend(parts.iter().map(String::as_str));
            let out = run_in(dir.path(), &args);
            assert!(
                out.status.success(),
                "{}",
                String::from_utf8_lossy(&out.stderr)
            );
            assert!(
                bytes(&dir.path().join(&merged)) == bytes(&dir.path().join(&whole)),
                "{how} shards merged differ from the whole sweep ({ext})"
            );
        }
    }
}

#[test]
fn merge_refuses_other_sweeps_missing_and_doubled_ids() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for (name, shard, range) in [
        ("a0.csv", "0/2", "1:4:4"),
        ("a1.csv", "1/2", "1:4:4"),
        ("b1.csv", "1/2", "1:5:4"),
    ] {
        sweep(
            d,
            &[
                "--vary",
                &format!("{D}={range}"),
                "--metrics",
                "ride",
                "--shard",
                shard,
                "--out",
                name,
            ],
        );
    }
    let fails = |args: &[&str], needle: &str| {
        let out = run_in(d, args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!d.join(args[1]).exists(), "nothing half-written");
    };
    fails(&["merge", "m.csv", "a0.csv", "b1.csv"], "different sweeps");
    fails(&["merge", "m.csv", "a0.csv"], "missing");
    fails(
        &["merge", "m.csv", "a0.csv", "a0.csv", "a1.csv"],
        "more than once",
    );
    let out = run_in(d, &["merge", "m.parquet", "a0.csv", "a1.csv"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// A variant that fails validation and one whose loaded links buckle are
/// rows with their error; the sweep goes on and counts them.
#[test]
fn failing_variants_are_rows_with_their_error() {
    let dir = tempfile::tempdir().unwrap();
    let out = sweep(
        dir.path(),
        &[
            "--vary",
            "quarter_car.body_mass_kg=-100:800:3",
            "--vary",
            "link_loads.lower_n=-5e6:-12009:2",
            "--out",
            "f.csv",
        ],
    );
    let (h, rows) = rows(&dir.path().join("f.csv"));
    let text = String::from_utf8_lossy(&out.stdout);
    let failed = rows.iter().filter(|r| r.error.is_some()).count();
    assert!(text.contains(&format!("; {failed} failed")), "{text}");
    // mass −100 kg: ids 0, 1; lower link at −5 MN: ids 2, 4.
    let errors: Vec<Option<&str>> = rows.iter().map(|r| r.error.as_deref()).collect();
    assert!(
        errors[0]
            .unwrap()
            .contains("quarter_car.body_mass_kg: must be > 0"),
        "{errors:?}"
    );
    assert!(errors[1].unwrap().contains("body_mass_kg"));
    for i in [2, 4] {
        assert!(
            errors[i].unwrap().contains("exceed buckling"),
            "{i}: {errors:?}"
        );
    }
    for i in [3, 5] {
        assert!(errors[i].is_none(), "{i}: {errors:?}");
        assert!(metric(&h, &rows[i], "modes.rigid.1.omega_rad_s") > 0.0);
    }
    assert!(rows[0].metrics.iter().all(|v| v.is_nan()));
    assert_eq!(failed, 4);
}

/// The `pareto` column marks exactly the rows no other row dominates.
#[test]
fn the_pareto_column_marks_the_non_dominated_variants() {
    let dir = tempfile::tempdir().unwrap();
    let a = "comfort.rigid.80kmh.a_w_m_s2";
    let t = "comfort.rigid.80kmh.tire_load_rms_ratio";
    let out = sweep(
        dir.path(),
        &[
            "--vary",
            &format!("{K}=1.5e5:6e5"),
            "--vary",
            &format!("{D}=0.5:8"),
            "--lhs",
            "60",
            "--metrics",
            "comfort",
            "--pareto",
            &format!("{a},{t}"),
            "--out",
            "p.parquet",
        ],
    );
    let (h, rows) = rows(&dir.path().join("p.parquet"));
    let p: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| (metric(&h, r, a), metric(&h, r, t)))
        .collect();
    let dominated = |i: usize| {
        p.iter()
            .any(|q| q.0 <= p[i].0 && q.1 <= p[i].1 && (q.0 < p[i].0 || q.1 < p[i].1))
    };
    let mut on = 0;
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.pareto, Some(!dominated(i)), "variant {i}");
        on += usize::from(!dominated(i));
    }
    assert!(on >= 2, "a trade-off has more than one best variant: {on}");
    assert!(String::from_utf8_lossy(&out.stdout).contains(&format!("{on} on the Pareto front")));
}

#[test]
fn parquet_columns_carry_their_units() {
    use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
    let dir = tempfile::tempdir().unwrap();
    sweep(
        dir.path(),
        &[
            "--vary",
            &format!("{D}=1:4:2"),
            "--metrics",
            "comfort,modes",
            "--out",
            "u.parquet",
        ],
    );
    let f = std::fs::File::open(dir.path().join("u.parquet")).unwrap();
    let schema = ParquetRecordBatchReaderBuilder::try_new(f)
        .unwrap()
        .schema()
        .clone();
    let unit = |name: &str| {
        schema
            .field_with_name(name)
            .unwrap()
            .metadata()
            .get("unit")
            .cloned()
    };
    assert_eq!(unit("comfort.fe.120kmh.a_w_m_s2").as_deref(), Some("m/s²"));
    assert_eq!(
        unit("comfort.fe.120kmh.suspension_deflection_rms_m").as_deref(),
        Some("m")
    );
    assert_eq!(unit("modes.rigid.2.omega_rad_s").as_deref(), Some("rad/s"));
    assert_eq!(schema.metadata()["wishbone.variants"], "2");
}

#[test]
fn bad_vary_exits_2_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    for (vary, needle) in [
        (
            "quarter_car.no_such_key_kg=1:2:3",
            "quarter_car.no_such_key_kg",
        ),
        ("simulation.integrator=1:2:3", "not a number"),
        ("title=1:2:3", "not a number"),
        (&format!("{K}=2e5:5e5:0") as &str, "N = 0"),
        (&format!("{K}=2e5:2e5:3"), "empty range"),
        (&format!("{K}=5e5:2e5:3"), "empty range"),
        (&format!("{K}=abc:2e5:3"), "not a finite number"),
    ] {
        let out = run_in(dir.path(), &["sweep", "--vary", vary, "--out", "x.csv"]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{vary}: {err}");
        assert!(err.contains(needle), "{vary}: {err}");
        let key = vary.split('=').next().unwrap();
        assert!(
            err.contains(key),
            "{vary}: the message names the key: {err}"
        );
        assert!(!dir.path().join("x.csv").exists());
    }
    for (args, needle) in [
        (
            vec!["--vary", "damping.ratio=0.1:0.3:2", "--metrics", "nope"],
            "unknown group `nope`",
        ),
        (
            vec!["--vary", "damping.ratio=0.1:0.3:2", "--shard", "2/2"],
            "less than",
        ),
        (
            vec![
                "--vary",
                "damping.ratio=0.1:0.3:2",
                "--pareto",
                "ride.rigid.frequency_hz,nope",
            ],
            "`nope` is not a metric",
        ),
        (
            vec!["--vary", "damping.ratio=0.1:0.3:2", "--out", "x.txt"],
            ".csv, .jsonl or .parquet",
        ),
        (
            vec!["--vary", "damping.ratio=0.1:0.3", "--lhs", "0"],
            "--lhs",
        ),
    ] {
        let mut a = vec!["sweep"];
        a.extend(args.iter().copied());
        let out = run_in(dir.path(), &a);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

/// `--save` writes a recording the real viewer reads: both carpet panels
/// with their variants and front, and the shown variant's time response
/// (the thesis scene's 5 s at 1 kHz: 5001 samples per channel).
#[cfg(feature = "viz")]
#[test]
fn save_writes_the_carpet_recording() {
    let dir = tempfile::tempdir().unwrap();
    let a = "comfort.rigid.80kmh.a_w_m_s2";
    let t = "comfort.rigid.80kmh.tire_load_rms_ratio";
    let out = sweep(
        dir.path(),
        &[
            "--vary",
            &format!("{K}=1.5e5:6e5"),
            "--vary",
            "damping.a2_s=0.001:0.03",
            "--lhs",
            "30",
            "--metrics",
            "comfort",
            "--pareto",
            &format!("{a},{t}"),
            "--out",
            "c.csv",
            "--save",
            "c.rrd",
            "--show-variant",
            "4",
        ],
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("variant 4 saved to c.rrd"));
    let rerun = crate::viewer::rerun_cli();
    let (ok, print) = crate::viewer::rerun_out(&rerun, &["rrd", "print", "c.rrd"], dir.path());
    assert!(ok, "rrd print failed: {print}");
    for panel in ["tire_load", "travel"] {
        for part in [
            "variants",
            "pareto_front",
            "axes",
            "ticks",
            "colour_bar",
            "shown_variant",
        ] {
            let e = format!("/carpet/{panel}/{part}");
            assert_eq!(crate::viewer::rows_of(&print, &e), 1, "{e}");
        }
    }
    for c in [
        "body_acceleration_m_s2",
        "tire_force_kn",
        "displacement_mm/road",
        "displacement_mm/suspension_deflection",
    ] {
        assert_eq!(
            crate::viewer::rows_of(&print, &format!("/variant/{c}")),
            5001,
            "{c}"
        );
    }
}

/// `--comfort-points N` is the `comfort` command's `--points N`.
#[test]
fn a_coarser_comfort_grid_is_the_comfort_commands_points() {
    let dir = tempfile::tempdir().unwrap();
    sweep(
        dir.path(),
        &[
            "--vary",
            "damping.a2_s=0.003:0.006:2",
            "--metrics",
            "comfort",
            "--comfort-points",
            "120",
            "--out",
            "c.csv",
        ],
    );
    let (h, rows) = rows(&dir.path().join("c.csv"));
    let single = run_json(&[
        "comfort",
        "--json",
        "--points",
        "120",
        "--speed-kmh",
        "120",
        "--set",
        &format!("damping.a2_s={:?}", rows[1].parameters[0]),
    ]);
    for m in single["models"].as_array().unwrap() {
        let col = format!("comfort.{}.120kmh.a_w_m_s2", m["name"].as_str().unwrap());
        same(
            metric(&h, &rows[1], &col),
            m["weighted_rms_m_s2"].as_f64().unwrap(),
            &col,
        );
    }
}

/// Ctrl-C stops a sweep after the chunk in flight and leaves no file, not
/// even a temporary one.
#[test]
fn an_interrupted_sweep_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let child = Command::new(bin())
        .args([
            "sweep",
            "--vary",
            &format!("{K}=1.5e5:6e5"),
            "--lhs",
            "100000",
            "--metrics",
            "comfort",
            "--threads",
            "1",
            "--out",
            "big.parquet",
        ])
        .current_dir(dir.path())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let kill = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    // 130, with or without the viewer layer
    assert_eq!(out.status.code(), Some(130), "{err}");
    assert!(err.contains("no output written"), "{err}");
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert!(left.is_empty(), "left behind: {left:?}");
}

/// With `--pareto` each shard marks its own front; `merge` marks the front
/// of all rows again, so the merged file is still the unsharded one.
#[test]
fn merged_shards_carry_the_front_of_the_whole_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let pareto = "comfort.rigid.80kmh.a_w_m_s2,comfort.rigid.80kmh.tire_load_rms_ratio";
    let vary = format!("{K}=1.5e5:6e5:6");
    let base = [
        "--vary",
        vary.as_str(),
        "--vary",
        "damping.a2_s=0.001:0.03:5",
        "--metrics",
        "comfort",
        "--comfort-points",
        "60",
        "--pareto",
        pareto,
    ];
    let mut a = base.to_vec();
    a.extend(["--out", "whole.csv"]);
    sweep(d, &a);
    for i in 0..3 {
        let shard = format!("{i}/3");
        let out = format!("p{i}.csv");
        let mut a = base.to_vec();
        a.extend(["--shard", &shard, "--out", &out]);
        sweep(d, &a);
    }
    let out = run_in(d, &["merge", "merged.csv", "p0.csv", "p1.csv", "p2.csv"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(bytes(&d.join("merged.csv")) == bytes(&d.join("whole.csv")));
    let (_, rows) = rows(&d.join("whole.csv"));
    assert!(rows.iter().filter(|r| r.pareto == Some(true)).count() >= 2);
}
