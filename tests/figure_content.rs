//! What the figures say, read back from the SVG (roxmltree) and its axis
//! calibration: no noise drawn as signal (the thesis' parallelogram keeps
//! its camber and toe at zero, closed form, so its ±10⁻¹⁵° round-off is
//! drawn flat and labelled), tick labels and text in plain numbers, titles
//! naming the model and the road, every legend entry in its own colour,
//! the load sweep with every case visible and its softened mode falling
//! towards zero (against `load-sweep --json`), and the Rayleigh curve
//! reaching the highest displayed mode at that mode's ξ (`modes --json`).

use crate::util::{run_in, run_json};
use std::collections::HashMap;
use std::path::Path;

fn ok(dir: &Path, args: &[&str]) {
    let out = run_in(dir, args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn figure(dir: &Path, extra: &[&str], name: &str) -> String {
    let out = format!("f{}", extra.len());
    let mut args = vec!["figures", "--only", name, "--out", &out];
    args.extend_from_slice(extra);
    ok(dir, &args);
    std::fs::read_to_string(dir.join(&out).join(format!("{name}.svg"))).unwrap()
}

/// Every `<text>`'s content.
fn texts(svg: &str) -> Vec<String> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.descendants().filter_map(|t| t.text()).collect())
        .collect()
}

fn calibration(svg: &str) -> serde_json::Value {
    let doc = roxmltree::Document::parse(svg).unwrap();
    let meta = doc
        .descendants()
        .find(|n| n.attribute("id") == Some("wishbone-axes"))
        .expect("axis calibration metadata");
    serde_json::from_str(meta.text().unwrap()).unwrap()
}

/// Pixel → value on one calibrated axis.
fn value(axis: &serde_json::Value, px: f64) -> f64 {
    let g = |k: &str| axis[k].as_f64().unwrap();
    let t = (px - g("px0")) / (g("px1") - g("px0"));
    if axis["log"].as_bool().unwrap() {
        10f64.powf(g("v0").log10() + t * (g("v1").log10() - g("v0").log10()))
    } else {
        g("v0") + t * (g("v1") - g("v0"))
    }
}

/// The polylines stroked `hex`, as (x, y) px.
fn polylines(svg: &str, hex: &str) -> Vec<Vec<(f64, f64)>> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(hex))
        .map(|n| {
            n.attribute("points")
                .unwrap()
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect()
}

/// Why `text` reads as float noise or machine notation, if it does:
/// e-notation ("-1e-17", "2.0756e0"), or a decimal run of six 0s or 9s
/// ("0.5000000000000001", "0.30000000000000004", "2.9999999").
fn noisy(text: &str) -> Option<&'static str> {
    let c: Vec<char> = text.chars().collect();
    for i in 1..c.len() {
        if (c[i] == 'e' || c[i] == 'E')
            && c[i - 1].is_ascii_digit()
            && c.get(i + 1)
                .is_some_and(|n| n.is_ascii_digit() || *n == '-' || *n == '+')
        {
            return Some("e-notation");
        }
    }
    for w in text.split(|ch: char| !(ch.is_ascii_digit() || ch == '.')) {
        if let Some((_, frac)) = w.split_once('.')
            && (frac.contains("000000") || frac.contains("999999"))
        {
            return Some("a float's round-off");
        }
    }
    None
}

#[test]
fn the_noise_finder_finds_noise() {
    for bad in ["-1e-17", "−2e-28 x", "0.5000000000000001", "ω = 2.9999999"] {
        assert!(noisy(bad).is_some(), "{bad}");
    }
    for good in [
        "−2·10⁻⁵",
        "0.5",
        "1000000",
        "fe mode 1",
        "λ_cr = 403.7",
        "10⁻¹²",
    ] {
        assert!(noisy(good).is_none(), "{good}");
    }
}

/// No figure text of the thesis scene reads as noise, with a speed typed
/// as a float's round-off (80.00000000000001 km/h) too.
#[test]
fn no_figure_text_reads_as_noise() {
    let dir = tempfile::tempdir().unwrap();
    ok(
        dir.path(),
        &[
            "figures",
            "--out",
            "all",
            "--set",
            "vehicle.speeds_kmh=[80.00000000000001, 120.0]",
        ],
    );
    let mut count = 0;
    for e in std::fs::read_dir(dir.path().join("all")).unwrap() {
        let path = e.unwrap().path();
        for t in texts(&std::fs::read_to_string(&path).unwrap()) {
            if let Some(why) = noisy(&t) {
                panic!("{}: `{t}` reads as {why}", path.display());
            }
            count += 1;
        }
    }
    assert!(count > 300, "only {count} texts");
}

/// The thesis' corner is a parallelogram (equal parallel arms): camber and
/// toe stay 0 over the whole travel (closed form); `kinematics --json`
/// gives round-off of at most 10⁻⁹°. The figure draws both flat at 0 and
/// says "— constant 0", on a ±1° axis, where the half-track change (a
/// real curve, mm) keeps its shape.
#[test]
fn a_parallelogram_draws_its_camber_flat_at_zero() {
    let dir = tempfile::tempdir().unwrap();
    let json = run_json(&["kinematics", "--json", "--bump-mm", "-80:80"]);
    for key in ["camber_deg", "toe_deg"] {
        let v = json["bump"][key].as_array().unwrap();
        assert!(
            v.iter().all(|x| x.as_f64().unwrap().abs() < 1e-9),
            "{key}: the thesis corner is not a parallelogram"
        );
    }
    let svg = figure(dir.path(), &[], "kinematics");
    let cal = calibration(&svg);
    for (panel, what) in [(0usize, "camber"), (1, "toe")] {
        let p = &cal[panel];
        let (name, hex) = (
            p["series"][0][0].as_str().unwrap(),
            p["series"][0][1].as_str().unwrap(),
        );
        assert!(name.ends_with("— constant 0"), "{what}: legend `{name}`");
        assert_eq!(
            (
                p["y"]["v0"].as_f64().unwrap(),
                p["y"]["v1"].as_f64().unwrap()
            ),
            (-1.0, 1.0),
            "{what}: the axis"
        );
        let lines = polylines(&svg, hex);
        let curve = lines.iter().find(|l| l.len() > 100).expect("drawn");
        assert!(
            curve.iter().all(|q| value(&p["y"], q.1).abs() < 0.01),
            "{what} not drawn at 0"
        );
    }
    let half = &cal[2];
    assert!(!half["series"][0][0].as_str().unwrap().contains("constant"));
    assert!(texts(&svg).iter().any(|t| t.contains("— constant 0")));
}

/// Time-response titles name the model and the road: the thesis' sine
/// road and the starter car's bump.
#[test]
fn titles_name_the_model_and_the_road() {
    let dir = tempfile::tempdir().unwrap();
    let svg = figure(dir.path(), &[], "displacements_rigid_80kmh");
    let title = &texts(&svg)[0];
    assert!(
        title.contains("rigid model")
            && title.contains("sine road (Y = 20 mm, L_r = 6 m)")
            && title.contains("80 km/h"),
        "{title}"
    );
    let starter = crate::util::scene_path("starter/passenger_car.toml");
    let list = run_in(
        dir.path(),
        &["figures", starter.to_str().unwrap(), "--only", "list"],
    );
    let list = String::from_utf8(list.stdout).unwrap();
    let name = list
        .lines()
        .find(|n| n.starts_with("body_motion_rigid_"))
        .unwrap();
    let svg = figure(dir.path(), &[starter.to_str().unwrap()], name);
    let title = &texts(&svg)[0];
    assert!(
        title.contains("rigid model") && title.contains("50 mm bump, 0.5 m long"),
        "{title}"
    );
}

/// Every legend entry of every figure has its own colour (one colour per
/// series name, the same in every panel).
#[test]
fn every_legend_entry_has_its_own_colour() {
    let dir = tempfile::tempdir().unwrap();
    ok(dir.path(), &["figures", "--out", "all"]);
    let mut checked = 0;
    for e in std::fs::read_dir(dir.path().join("all")).unwrap() {
        let path = e.unwrap().path();
        let svg = std::fs::read_to_string(&path).unwrap();
        if !svg.contains("wishbone-axes") {
            continue; // mode drawings: no legend
        }
        let mut colour: HashMap<String, String> = HashMap::new();
        for p in calibration(&svg).as_array().unwrap() {
            for s in p["series"].as_array().unwrap() {
                let (n, c) = (s[0].as_str().unwrap(), s[1].as_str().unwrap());
                let had = colour.insert(n.to_string(), c.to_string());
                assert!(had.is_none_or(|h| h == c), "{}: `{n}`", path.display());
            }
        }
        let mut by_colour: HashMap<&String, Vec<&String>> = HashMap::new();
        for (n, c) in &colour {
            by_colour.entry(c).or_default().push(n);
        }
        for (c, names) in by_colour {
            assert_eq!(names.len(), 1, "{}: {c} for {names:?}", path.display());
        }
        checked += 1;
    }
    assert!(checked >= 18, "{checked}");
}

/// The load sweep against λ: every case of `load-sweep --json` is a legend
/// entry of its own colour; the first case's curves are its ω₁…ω₄ (within
/// a pixel and a half, like the Bode test), up to the link modes (over
/// 1000 rad/s); in every buckling case one mode falls below a fifth of
/// its unloaded value by the sweep's end (ω² → 0 at λ_cr).
#[test]
fn the_load_sweep_shows_every_case_and_the_mode_that_buckles() {
    let dir = tempfile::tempdir().unwrap();
    let json = run_json(&["load-sweep", "--json"]);
    let cases = json["cases"].as_array().unwrap();
    let svg = figure(dir.path(), &[], "load_sweep");
    let cal = calibration(&svg);
    let p = &cal[0];
    let series = p["series"].as_array().unwrap();
    let mut legend: Vec<(&str, &str)> = vec![];
    for s in series {
        let e = (s[0].as_str().unwrap(), s[1].as_str().unwrap());
        if !legend.contains(&e) {
            legend.push(e);
        }
    }
    assert_eq!(legend.len(), cases.len(), "{legend:?}");
    let colours: std::collections::HashSet<&str> = legend.iter().map(|e| e.1).collect();
    assert_eq!(colours.len(), cases.len());
    let first = &cases[0];
    let lf: Vec<f64> = first["load_factors"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let w = first["natural_frequencies_rad_s"].as_array().unwrap();
    let lines = polylines(&svg, legend[0].1);
    let drawn: Vec<_> = lines.iter().filter(|l| l.len() + 1 == lf.len()).collect();
    assert_eq!(drawn.len(), 4, "ω₁…ω₄ of `{}`", legend[0].0);
    let decade_px = |a: &serde_json::Value| {
        (a["v1"].as_f64().unwrap() / a["v0"].as_f64().unwrap()).log10()
            / (a["px1"].as_f64().unwrap() - a["px0"].as_f64().unwrap()).abs()
    };
    for (k, curve) in drawn.iter().enumerate() {
        for (i, q) in curve.iter().enumerate() {
            // λ = 0 is left out of the log axis.
            let (l, om) = (lf[i + 1], w[i + 1][k].as_f64().unwrap());
            assert!((value(&p["x"], q.0) / l).log10().abs() <= 1.5 * decade_px(&p["x"]));
            assert!(
                (value(&p["y"], q.1) / om).log10().abs() <= 1.5 * decade_px(&p["y"]),
                "mode {} at λ = {l}",
                k + 1
            );
        }
    }
    assert!(w[0][3].as_f64().unwrap() > 1000.0, "a link mode is drawn");
    for c in cases {
        if c["buckling_load_factor"].is_null() {
            continue;
        }
        let rows = c["natural_frequencies_rad_s"].as_array().unwrap();
        let (a, b) = (&rows[0], rows.last().unwrap());
        let fell = (0..4)
            .map(|k| b[k].as_f64().unwrap() / a[k].as_f64().unwrap())
            .fold(f64::INFINITY, f64::min);
        assert!(fell < 0.2, "{}: the lowest ratio is {fell}", c["name"]);
    }
}

/// The Rayleigh curve runs past the highest displayed mode (fe's mode 4,
/// 732 Hz, far above the 30 Hz of the frequency response), and there it
/// reads that mode's ξ of `modes --json` (ξ ≈ 10, overdamped).
#[test]
fn the_rayleigh_curve_reaches_the_highest_mode_it_explains() {
    let dir = tempfile::tempdir().unwrap();
    let modes = run_json(&["modes", "--json"]);
    let fe = modes["models"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "fe")
        .unwrap();
    let f4 = fe["natural_frequencies_hz"][3].as_f64().unwrap();
    let xi4 = fe["damping_ratios"][3].as_f64().unwrap();
    assert!(f4 > 500.0 && xi4 > 5.0);
    let svg = figure(dir.path(), &[], "rayleigh");
    let cal = calibration(&svg);
    let p = &cal[0];
    let hex = p["series"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s[0] == "fe ξ(ω)")
        .unwrap()[1]
        .as_str()
        .unwrap()
        .to_string();
    let lines = polylines(&svg, &hex);
    let curve = lines.iter().max_by_key(|l| l.len()).unwrap();
    let pts: Vec<(f64, f64)> = curve
        .iter()
        .map(|q| (value(&p["x"], q.0), value(&p["y"], q.1)))
        .collect();
    assert!(pts.last().unwrap().0 > f4, "the curve ends before {f4} Hz");
    let near = pts
        .iter()
        .min_by(|a, b| (a.0 / f4).ln().abs().total_cmp(&(b.0 / f4).ln().abs()))
        .unwrap();
    assert!(
        (near.1 / xi4 - 1.0).abs() < 0.05,
        "ξ at {} Hz: {} vs {xi4}",
        near.0,
        near.1
    );
}
