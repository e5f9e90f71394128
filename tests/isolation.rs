//! Through the real binary: a model that fails is reported in plain
//! words while the others print (exit 4); the passenger-car starter scene
//! from `wishbone init` gives a 1.2 Hz ride and an 11–12 Hz wheel hop; a
//! bump road runs until settled and reports lift-off; sanity warnings name
//! their key and `--quiet` silences them.

use crate::util::{run, run_in};

#[test]
fn a_buckled_fe_loaded_is_reported_while_the_others_print() {
    let (out, _dir) = run(&[
        "simulate",
        "--json",
        "--quiet",
        "--set",
        "link_loads.lower_n=-12.009e6",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(4), "{stderr}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let models: Vec<&str> = v["runs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["model"].as_str().unwrap())
        .collect();
    assert_eq!(models, ["rigid", "rigid", "fe", "fe"]);
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{stderr}");
    assert!(
        lines[0].contains("link_loads: fe_loaded: the lower link's compression of 12010 kN (it buckles at ")
            && lines[0].contains(") is past buckling for this car; lower `link_loads.lower_n` or set `link_loads.source = \"vehicle\"`"),
        "{stderr}"
    );
    // The critical value it names brackets buckling: both links' forces
    // scaled to 0.5 % below it solve, 0.5 % above they buckle (the modal
    // solve's positive definiteness against the direct eigenproblem).
    let critical_kn: f64 = lines[0]
        .split("it buckles at ")
        .nth(1)
        .and_then(|r| r.split(" kN").next())
        .and_then(|v| v.parse().ok())
        .expect("the critical value in kN");
    let factor = critical_kn * 1e3 / -12.009e6;
    assert!(factor > 0.0 && factor < 1.0, "{factor}");
    for (scale, code) in [(0.995, 0), (1.005, 4)] {
        let lower = format!("link_loads.lower_n={}", scale * factor * -12.009e6);
        let upper = format!("link_loads.upper_n={}", scale * factor * 2927.0);
        let (out, _dir) = run(&["modes", "--quiet", "--set", &lower, "--set", &upper]);
        assert_eq!(
            out.status.code(),
            Some(code),
            "{scale}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    // modes too: rigid and fe print
    let (out, _dir) = run(&["modes", "--quiet", "--set", "link_loads.lower_n=-12.009e6"]);
    assert_eq!(out.status.code(), Some(4));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("model `rigid`") && stdout.contains("model `fe`"));
    assert!(!stdout.contains("model `fe_loaded`"));
}

#[test]
fn init_writes_a_passenger_car_with_a_1_2_hz_ride_and_an_11_hz_wheel_hop() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(dir.path(), &["init", "car.toml"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // a second init does not overwrite it
    let again = run_in(dir.path(), &["init", "car.toml"]);
    assert_eq!(again.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&again.stderr).contains("exists already"));
    let out = run_in(dir.path(), &["modes", "car.toml", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rigid = &v["models"][0];
    assert_eq!(rigid["name"], "rigid");
    let f = rigid["natural_frequencies_hz"].as_array().unwrap();
    let (ride, hop) = (f[0].as_f64().unwrap(), f[1].as_f64().unwrap());
    assert!((ride - 1.2).abs() < 0.05, "ride {ride} Hz");
    assert!((10.0..=12.0).contains(&hop), "wheel hop {hop} Hz");
    // the damper sized for ξ = 0.3 of the body mode: the diagonal estimate is close
    let xi = rigid["damping_ratios"][0].as_f64().unwrap();
    assert!((xi - 0.3).abs() < 0.02, "{xi}");
    // no published values beside a car they were not published for
    assert!(rigid.get("reference_rad_s").is_none());
    // and its starter text is commented: every key line says something
    let text = std::fs::read_to_string(dir.path().join("car.toml")).unwrap();
    for line in text
        .lines()
        .filter(|l| l.contains(" = ") && !l.starts_with('#'))
    {
        assert!(
            line.contains('#') || line.starts_with("template") || line.starts_with("title"),
            "uncommented: {line}"
        );
    }
}

#[test]
fn a_bump_runs_until_settled_and_reports_lift_off() {
    let dir = tempfile::tempdir().unwrap();
    assert!(run_in(dir.path(), &["init", "car.toml"]).status.success());
    let out = run_in(
        dir.path(),
        &[
            "simulate",
            "car.toml",
            "--json",
            "--model",
            "rigid",
            "--set",
            "road.height_m=0.1",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for r in v["runs"].as_array().unwrap() {
        let speed = r["speed_kmh"].as_f64().unwrap();
        let d = r["duration_s"].as_f64().unwrap();
        // the bump ends at 2.5 m; the body mode settles in 5/(ξω) ≈ 2.2 s
        let end = 2.5 / (speed / 3.6);
        assert!(d > end + 1.0 && d < end + 4.0, "{speed} km/h: {d} s");
        assert_eq!(r["integrator"], "rk45");
        let ride = &r["ride"];
        let lift = ride["lift_off_s"]
            .as_f64()
            .expect("a 100 mm bump lifts the wheel");
        assert!(lift > 2.0 / (speed / 3.6) && lift < end + 0.5, "{lift}");
        assert!(ride["airborne_s"].as_f64().unwrap() > 0.0);
        // the tyre never pulls: its dynamic force stays above −F₀
        let f0 = ride["static_wheel_load_n"].as_f64().unwrap();
        assert!((f0 - 420.0 * 9.81).abs() < 1e-9, "{f0}");
        let peak = r["peak"]["tire_force_n"].as_f64().unwrap();
        assert!(peak > 0.0);
    }
}

#[test]
fn sanity_warnings_name_the_key_and_quiet_silences_them() {
    let (out, _dir) = run(&["loads", "--set", "quarter_car.spring_rate_n_per_m=340"]);
    assert!(out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("warning: <embedded scenes/thesis.toml>: quarter_car.spring_rate_n_per_m: 340.0 N/m looks like N/mm entered as N/m"), "{stderr}");
    assert!(stderr.contains("the ride frequency is"), "{stderr}");
    assert!(stderr.contains("vehicle.speeds_kmh, vehicle.curve_radius_m: at 120 km/h the cornering, inner wheels load is -8.579 kN"), "{stderr}");
    let (out, _dir) = run(&[
        "loads",
        "--quiet",
        "--set",
        "quarter_car.spring_rate_n_per_m=340",
    ]);
    assert!(out.stderr.is_empty());
}

/// `--allow NAME` silences that one warning and no other; `[warnings] allow`
/// in the scene does the same; an unknown name is bad input (bad_input.rs).
#[test]
fn allow_silences_one_named_warning_not_all() {
    let slip = ["--set", "quarter_car.spring_rate_n_per_m=340"];
    let warn = |extra: &[&str]| {
        let mut args = vec!["loads"];
        args.extend_from_slice(&slip);
        args.extend_from_slice(extra);
        let (out, _dir) = run(&args);
        assert!(out.status.success());
        String::from_utf8_lossy(&out.stderr).into_owned()
    };
    let all = warn(&[]);
    for w in [
        "looks like N/mm",
        "the ride frequency is",
        "cornering, inner wheels load",
    ] {
        assert!(all.contains(w), "{all}");
    }
    assert!(
        all.contains("(if this is meant: --allow spring_rate_units)"),
        "{all}"
    );
    let some = warn(&["--allow", "spring_rate_units"]);
    assert!(!some.contains("looks like N/mm"), "{some}");
    assert!(
        some.contains("the ride frequency is") && some.contains("cornering, inner wheels load"),
        "{some}"
    );
    let fewer = warn(&[
        "--allow",
        "spring_rate_units",
        "--allow",
        "negative_wheel_load",
    ]);
    assert!(
        !fewer.contains("cornering, inner wheels load") && fewer.contains("the ride frequency is"),
        "{fewer}"
    );
    let scene = warn(&["--set", "warnings.allow=[\"ride_frequency\"]"]);
    assert!(
        !scene.contains("the ride frequency is") && scene.contains("looks like N/mm"),
        "{scene}"
    );
}

/// `vehicle.class` sets the ride band (race 2–5 Hz): the thesis car's 1.45 Hz
/// ride passes as a passenger car and warns as a race car, naming the key
/// the scene set: the wheel rate where it gives `wheel_rate_n_per_m`.
#[test]
fn the_vehicle_class_sets_the_ride_band_and_the_warning_names_the_key_set() {
    let (out, _dir) = run(&["modes", "--set", "vehicle.class=\"race\""]);
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains("warning: <embedded scenes/thesis.toml>: quarter_car.spring_rate_n_per_m, quarter_car.body_mass_kg: the ride frequency is 1.452 Hz, outside the usual 2–5 Hz of vehicle.class = \"race\" (if this is meant: --allow ride_frequency)"), "{e}");
    let (out, _dir) = run(&["modes", "--set", "vehicle.class=\"passenger\""]);
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let car = crate::util::scene_path("passenger_car.toml");
    let car = car.to_str().unwrap();
    let (out, _dir) = run(&[
        "modes",
        car,
        "--set",
        "quarter_car.wheel_rate_n_per_m=30",
        "--set",
        "vehicle.class=\"off_road\"",
    ]);
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains("quarter_car.wheel_rate_n_per_m: 30.00 N/m looks like N/mm entered as N/m (did you mean 30000 N/m?)"), "{e}");
    assert!(
        e.contains(
            "quarter_car.wheel_rate_n_per_m, quarter_car.body_mass_kg: the ride frequency is"
        ),
        "{e}"
    );
    assert!(!e.contains("spring_rate_n_per_m"), "{e}");
}

/// The thesis car's negative inner-wheel load (its own cornering case at
/// 120 km/h) is said where loads are shown (`loads`), once, as the thesis'
/// data; commands that show no loads (`modes`) do not repeat it.
#[test]
fn the_negative_wheel_load_warning_comes_once_where_loads_are_shown() {
    let (out, _dir) = run(&["loads"]);
    assert!(out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        stderr.matches("inner wheels load is").count(),
        1,
        "{stderr}"
    );
    assert!(stderr.contains("the thesis' own load case"), "{stderr}");
    for command in ["modes", "frf"] {
        let (out, _dir) = run(&[command]);
        assert!(out.status.success());
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("wheels load"), "{command}: {stderr}");
    }
}

/// Piping into `head` ends quietly: a reader that closes the pipe early
/// leaves the program with exit 0, nothing on stderr and no panic, for the
/// JSON writer (serde_json) and the table printers alike.
#[test]
fn a_closed_stdout_ends_the_program_quietly() {
    use std::io::Read;
    use std::process::{Command, Stdio};
    // outputs larger than a pipe's buffer, so the writer sees the closed pipe
    let car = crate::util::scene_path("passenger_car.toml")
        .display()
        .to_string();
    let table = [
        "kinematics",
        &car,
        "--bump-mm",
        "-60:60",
        "--points",
        "2001",
    ];
    for args in [&["frf", "--json"][..], &["speed-map", "--json"], &table] {
        let mut child = Command::new(crate::util::wishbone_bin())
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut stdout = child.stdout.take().unwrap();
        let mut first = [0u8; 16];
        stdout.read_exact(&mut first).unwrap();
        drop(stdout);
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {stderr}");
        assert!(
            !stderr.contains("error") && !stderr.contains("panicked"),
            "{args:?}: {stderr}"
        );
    }
}

/// CSV numbers are plain decimals (`2.0756`, not `2.0756e0`) that read back
/// as the JSON's numbers of the same run.
#[test]
fn csv_numbers_are_plain_decimals() {
    let dir = tempfile::tempdir().unwrap();
    let out = crate::util::run_in(
        dir.path(),
        &[
            "simulate",
            "--model",
            "rigid",
            "--speed-kmh",
            "80",
            "--csv",
            "r.csv",
            "--json",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let csv = std::fs::read_to_string(dir.path().join("r.csv")).unwrap();
    let mut lines = csv.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = header
        .iter()
        .position(|h| *h == "tire_force_n")
        .expect("tire_force_n");
    let mut peak = 0.0_f64;
    for line in lines {
        // model, speed, then numbers (empty where a model has no such column)
        for cell in line.split(',').skip(2).filter(|c| !c.is_empty()) {
            assert!(
                !cell.contains(['e', 'E']),
                "not plain decimal: {cell} in {line}"
            );
            // the shortest form that reads back as the same number
            let v: f64 = cell.parse().unwrap();
            assert_eq!(format!("{v}"), cell);
        }
        let v: f64 = line.split(',').nth(col).unwrap().parse().unwrap();
        peak = peak.max(v.abs());
    }
    let want = json["runs"][0]["peak"]["tire_force_n"].as_f64().unwrap();
    // the JSON's peak is computed beside the CSV's samples (1 ulp apart)
    assert!(
        ((peak - want) / want).abs() < 1e-12,
        "the CSV's peak |tire force| {peak} is the JSON's {want}"
    );
}
