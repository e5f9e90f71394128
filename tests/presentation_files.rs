//! Figures and animations that leave the viewer, read back with
//! real decoders: an SVG parses (roxmltree) and its Bode curve's points are
//! the numbers of `frf --json`; a PNG decodes at the requested size with
//! non-trivial content; a GIF decodes with the expected frame count, size
//! and an infinite loop; an MP4 is probed by `ffprobe`; without `ffmpeg` the
//! MP4 request fails naming the fix and writes nothing.

use crate::util::run_in;
use std::path::Path;
use std::process::Command;

fn ok(dir: &Path, args: &[&str]) -> Vec<u8> {
    let out = run_in(dir, args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

/// Pixel → value on one calibrated axis of the SVG's metadata.
fn value(axis: &serde_json::Value, px: f64) -> f64 {
    let g = |k: &str| axis[k].as_f64().unwrap();
    let t = (px - g("px0")) / (g("px1") - g("px0"));
    if axis["log"].as_bool().unwrap() {
        10f64.powf(g("v0").log10() + t * (g("v1").log10() - g("v0").log10()))
    } else {
        g("v0") + t * (g("v1") - g("v0"))
    }
}

/// The polylines of `svg` stroked `hex` with more than `min` points, as (x, y) px.
fn curves(svg: &str, hex: &str, min: usize) -> Vec<Vec<(f64, f64)>> {
    let doc = roxmltree::Document::parse(svg).expect("the SVG parses");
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
                .collect::<Vec<_>>()
        })
        .filter(|c| c.len() > min)
        .collect()
}

#[test]
fn the_bode_svg_curve_is_the_frf_json() {
    let dir = tempfile::tempdir().unwrap();
    ok(
        dir.path(),
        &["figures", "--only", "bode", "--format", "svg", "--out", "f"],
    );
    let svg = std::fs::read_to_string(dir.path().join("f/bode.svg")).unwrap();
    let frf: serde_json::Value =
        serde_json::from_slice(&ok(dir.path(), &["frf", "--json"])).unwrap();
    let doc = roxmltree::Document::parse(&svg).expect("the SVG parses");
    let meta = doc
        .descendants()
        .find(|n| n.attribute("id") == Some("wishbone-axes"))
        .expect("axis calibration metadata");
    let panels: serde_json::Value = serde_json::from_str(meta.text().unwrap()).unwrap();
    // Text is SVG text (no font needed), with units on the axes.
    assert!(svg.contains("frequency f (Hz)") && svg.contains("|X / Y| (m/m)"));
    for (model, want) in [("rigid", 0usize), ("fe", 1), ("fe_loaded", 2)] {
        let m = &frf["models"][want];
        assert_eq!(m["name"], model);
        let f: Vec<f64> = m["frequencies_hz"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let mag: Vec<f64> = m["channels"]["body_displacement"]["magnitude"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let series = panels[0]["series"].as_array().unwrap();
        let entry = series
            .iter()
            .find(|s| s[0] == format!("{model} body"))
            .expect("the body series");
        let hex = entry[1].as_str().unwrap();
        let drawn = curves(&svg, hex, 100);
        let curve = drawn.first().expect("the magnitude curve is drawn");
        assert_eq!(
            curve.len(),
            f.len(),
            "{model}: one point per frf grid frequency"
        );
        let (x, y) = (&panels[0]["x"], &panels[0]["y"]);
        // One pixel of the plot in decades: the drawing's resolution.
        let px_decades = |a: &serde_json::Value| {
            (a["v1"].as_f64().unwrap() / a["v0"].as_f64().unwrap()).log10()
                / (a["px1"].as_f64().unwrap() - a["px0"].as_f64().unwrap()).abs()
        };
        for (k, &(px, py)) in curve.iter().enumerate() {
            let (fx, my) = (value(x, px), value(y, py));
            assert!(
                (fx / f[k]).log10().abs() <= 1.5 * px_decades(x),
                "{model} point {k}: f {fx} vs {}",
                f[k]
            );
            assert!(
                (my / mag[k]).log10().abs() <= 1.5 * px_decades(y),
                "{model} point {k}: |X/Y| {my} vs {}",
                mag[k]
            );
        }
    }
}

fn decode_png(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    let mut d = png::Decoder::new(std::io::Cursor::new(bytes));
    d.set_transformations(png::Transformations::EXPAND);
    let mut r = d.read_info().unwrap();
    let mut buf = vec![0; r.output_buffer_size()];
    let info = r.next_frame(&mut buf).unwrap();
    (info.width, info.height, buf)
}

#[test]
fn png_figures_decode_at_the_requested_size_with_content() {
    let dir = tempfile::tempdir().unwrap();
    let printed = ok(
        dir.path(),
        &[
            "figures",
            "--only",
            "mode_sheet",
            "--only",
            "comfort",
            "--format",
            "png",
            "--size",
            "960x540",
            "--out",
            "f",
        ],
    );
    assert_eq!(String::from_utf8(printed).unwrap().lines().count(), 2);
    for name in ["mode_sheet", "comfort"] {
        let (w, h, rgb) =
            decode_png(&std::fs::read(dir.path().join(format!("f/{name}.png"))).unwrap());
        assert_eq!((w, h), (960, 540), "{name}");
        let px: std::collections::HashSet<&[u8]> = rgb.chunks(3).collect();
        let white = rgb.chunks(3).filter(|p| p == &[255, 255, 255]).count() as f64 / (w * h) as f64;
        assert!(px.len() > 50, "{name}: only {} colours", px.len());
        assert!(
            white < 0.97 && white > 0.3,
            "{name}: {:.0} % white",
            white * 100.0
        );
    }
}

#[test]
fn every_figure_renders_as_svg() {
    let dir = tempfile::tempdir().unwrap();
    let list = String::from_utf8(ok(dir.path(), &["figures", "--only", "list"])).unwrap();
    let names: Vec<&str> = list.lines().collect();
    // 3 models × 2 speeds × 2 time figures, Bode, 3 mode rows, sheet, sweep,
    // speed map, Rayleigh, comfort, kinematics.
    assert_eq!(names.len(), 12 + 1 + 3 + 6, "{names:?}");
    ok(dir.path(), &["figures", "--out", "all"]);
    for n in names {
        let svg = std::fs::read_to_string(dir.path().join(format!("all/{n}.svg"))).unwrap();
        roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{n}.svg: {e}"));
    }
}

/// A scene damped by its damper alone (the starter car: a₁ = a₂ = 0) has no
/// Rayleigh ξ(ω) curve to draw: the figure is left out of the list, and
/// asked for, it is refused with the reason.
#[test]
fn a_damper_scene_has_no_rayleigh_figure() {
    let dir = tempfile::tempdir().unwrap();
    let starter = crate::util::scene_path("starter/passenger_car.toml");
    let starter = starter.to_str().unwrap();
    let list = String::from_utf8(ok(dir.path(), &["figures", starter, "--only", "list"])).unwrap();
    assert!(!list.lines().any(|n| n == "rayleigh"), "{list}");
    assert!(list.lines().any(|n| n == "bode"), "{list}");
    let out = run_in(
        dir.path(),
        &["figures", starter, "--only", "rayleigh", "--out", "r"],
    );
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("no model of this scene has Rayleigh damping"),
        "{err}"
    );
    assert!(!dir.path().join("r").exists());
}

#[test]
fn a_mode_gif_loops_forever_with_one_frame_per_step() {
    let dir = tempfile::tempdir().unwrap();
    ok(
        dir.path(),
        &[
            "animate", "--mode", "fe:1", "--out", "m.gif", "--fps", "12", "--cycles", "2",
            "--size", "320x180",
        ],
    );
    let file = std::fs::File::open(dir.path().join("m.gif")).unwrap();
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut d = opts.read_info(file).unwrap();
    assert_eq!((d.width(), d.height()), (320, 180));
    let mut frames = 0;
    let mut first: Option<Vec<u8>> = None;
    let mut moved = false;
    while let Some(f) = d.read_next_frame().unwrap() {
        frames += 1;
        match &first {
            None => first = Some(f.buffer.to_vec()),
            Some(a) => moved |= a.as_slice() != &*f.buffer,
        }
    }
    assert_eq!(d.repeat(), gif::Repeat::Infinite);
    // view.mode_period_s = 1 s × 2 cycles × 12 fps.
    assert_eq!(frames, 24);
    assert!(moved, "the mode does not move");
}

#[test]
fn a_response_mp4_is_probed_by_ffprobe() {
    let dir = tempfile::tempdir().unwrap();
    ok(
        dir.path(),
        &[
            "animate",
            "--response",
            "rigid:80",
            "--out",
            "r.mp4",
            "--fps",
            "10",
            "--size",
            "320x180",
            "--set",
            "simulation.duration_s=2",
        ],
    );
    let probe = Command::new("ffprobe")
        .args(["-v", "error", "-count_frames", "-select_streams", "v:0"])
        .args([
            "-show_entries",
            "stream=width,height,nb_read_frames",
            "-of",
            "csv=p=0",
            "r.mp4",
        ])
        .current_dir(dir.path())
        .output()
        .expect("ffprobe runs (Debian: apt-get install ffmpeg)");
    let text = String::from_utf8_lossy(&probe.stdout);
    // 2 s at 10 fps, both ends: 21 frames.
    assert_eq!(text.trim(), "320,180,21", "ffprobe: {text}");
}

#[test]
fn without_ffmpeg_an_mp4_fails_naming_the_fix_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(crate::util::wishbone_bin())
        .args(["animate", "--mode", "rigid:1", "--out", "m.mp4"])
        .env("PATH", dir.path())
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("needs `ffmpeg` on PATH") && err.contains("apt-get install ffmpeg"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "left files behind"
    );
}

/// The kinematics figure's camber curve is `kinematics --json`'s bump
/// sweep over the same travel (−80…80 mm, one point per mm).
#[test]
fn the_kinematics_svg_camber_curve_is_the_kinematics_json() {
    let dir = tempfile::tempdir().unwrap();
    let scene = crate::util::scene_path("passenger_car.toml");
    let scene = scene.to_str().unwrap();
    ok(
        dir.path(),
        &[
            "figures",
            scene,
            "--only",
            "kinematics",
            "--format",
            "svg",
            "--out",
            "f",
        ],
    );
    let svg = std::fs::read_to_string(dir.path().join("f/kinematics.svg")).unwrap();
    let json: serde_json::Value = serde_json::from_slice(&ok(
        dir.path(),
        &[
            "kinematics",
            scene,
            "--json",
            "--bump-mm",
            "-80:80",
            "--points",
            "161",
        ],
    ))
    .unwrap();
    let doc = roxmltree::Document::parse(&svg).expect("the SVG parses");
    let meta = doc
        .descendants()
        .find(|n| n.attribute("id") == Some("wishbone-axes"))
        .expect("axis calibration metadata");
    let panels: serde_json::Value = serde_json::from_str(meta.text().unwrap()).unwrap();
    let hex = panels[0]["series"][0][1].as_str().unwrap();
    let travel = json["bump"]["travel_m"].as_array().unwrap();
    let camber = json["bump"]["camber_deg"].as_array().unwrap();
    let drawn = curves(&svg, hex, 100);
    let curve = drawn.first().expect("the camber curve is drawn");
    assert_eq!(curve.len(), travel.len(), "one point per travel point");
    let (x, y) = (&panels[0]["x"], &panels[0]["y"]);
    let px = |a: &serde_json::Value| {
        (a["v1"].as_f64().unwrap() - a["v0"].as_f64().unwrap()).abs()
            / (a["px1"].as_f64().unwrap() - a["px0"].as_f64().unwrap()).abs()
    };
    for (k, &(cx, cy)) in curve.iter().enumerate() {
        let (mm, deg) = (value(x, cx), value(y, cy));
        let want_mm = travel[k].as_f64().unwrap() * 1000.0;
        let want_deg = camber[k].as_f64().unwrap();
        assert!(
            (mm - want_mm).abs() <= 1.5 * px(x),
            "point {k}: {mm} vs {want_mm} mm"
        );
        assert!(
            (deg - want_deg).abs() <= 1.5 * px(y),
            "point {k}: {deg} vs {want_deg}°"
        );
    }
}
