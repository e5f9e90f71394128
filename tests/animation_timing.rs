//! `animate`'s time and scale, read back from the files: GIF frame delays
//! (whole centiseconds) alternate so 30 fps averages 33⅓ ms (decoded with
//! the `gif` crate), a GIF above 50 fps is refused, `--slow-motion F`
//! shows F times as many frames of the same simulated time, `--magnify F`
//! moves the drawing, and `--out` into a missing folder creates it.

use crate::util::run_in;
use std::path::Path;

fn ok(dir: &Path, args: &[&str]) {
    let out = run_in(dir, args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// (delays in cs, RGBA frames) of a GIF.
fn decode(path: &Path) -> (Vec<u16>, Vec<Vec<u8>>) {
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut d = opts.read_info(std::fs::File::open(path).unwrap()).unwrap();
    let (mut delays, mut frames) = (vec![], vec![]);
    while let Some(f) = d.read_next_frame().unwrap() {
        delays.push(f.delay);
        frames.push(f.buffer.to_vec());
    }
    (delays, frames)
}

#[test]
fn gif_delays_at_30_fps_average_33_ms_into_a_new_folder() {
    let dir = tempfile::tempdir().unwrap();
    ok(
        dir.path(),
        &[
            "animate",
            "--mode",
            "rigid:1",
            "--out",
            "new/deeper/m.gif",
            "--fps",
            "30",
            "--size",
            "160x90",
        ],
    );
    let (delays, _) = decode(&dir.path().join("new/deeper/m.gif"));
    // view.mode_period_s = 1 s at 30 fps: 30 frames in 100 cs.
    assert_eq!(delays.len(), 30);
    assert!(delays.iter().all(|&d| d == 3 || d == 4), "{delays:?}");
    assert_eq!(delays.iter().map(|&d| d as u32).sum::<u32>(), 100);
    for n in 1..=30 {
        let sum: u32 = delays[..n].iter().map(|&d| d as u32).sum();
        assert!(
            (sum as f64 - 100.0 * n as f64 / 30.0).abs() <= 0.5,
            "after {n} frames: {sum} cs"
        );
    }
}

#[test]
fn a_gif_above_50_fps_is_refused_naming_why() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(
        dir.path(),
        &[
            "animate", "--mode", "rigid:1", "--out", "m.gif", "--fps", "60",
        ],
    );
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--fps") && err.contains("GIF cannot play 60 fps") && err.contains(".mp4"),
        "{err}"
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

/// 1 s of the rigid model at 80 km/h at 10 fps is 11 frames (both ends);
/// slowed ×2, the same second is 21 frames; magnified ×5, the tyre moves
/// further in the picture than at true scale.
#[test]
fn slow_motion_shows_more_frames_and_magnify_moves_the_drawing() {
    let dir = tempfile::tempdir().unwrap();
    let base = [
        "animate",
        "--response",
        "rigid:80",
        "--fps",
        "10",
        "--size",
        "240x136",
        "--set",
        "simulation.duration_s=1",
    ];
    let run = |out: &str, extra: &[&str]| {
        let mut a: Vec<&str> = base.to_vec();
        a.extend_from_slice(&["--out", out]);
        a.extend_from_slice(extra);
        ok(dir.path(), &a);
        decode(&dir.path().join(out))
    };
    let (d1, f1) = run("a.gif", &[]);
    let (d2, _) = run("b.gif", &["--slow-motion", "2"]);
    let (_, f3) = run("c.gif", &["--magnify", "5"]);
    assert_eq!((d1.len(), d2.len()), (11, 21));
    assert!(d1.iter().all(|&d| d == 10));
    assert_eq!(f3.len(), 11);
    // How far the tyre's lowest pixel row (the tyre's colour, 55 55 60)
    // travels over the second: magnified ×5 (and the picture zoomed out
    // to hold it) it moves at least twice as far as at true scale.
    let travel = |frames: &[Vec<u8>]| {
        let rows: Vec<usize> = frames
            .iter()
            .map(|f| {
                f.chunks(4)
                    .enumerate()
                    .filter(|(_, p)| {
                        (p[0] as i32 - 55).abs()
                            + (p[1] as i32 - 55).abs()
                            + (p[2] as i32 - 60).abs()
                            < 40
                    })
                    .map(|(i, _)| i / 240)
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        rows.iter().max().unwrap() - rows.iter().min().unwrap()
    };
    let (true_scale, magnified) = (travel(&f1), travel(&f3));
    assert!(true_scale >= 1, "the tyre does not move");
    assert!(
        magnified >= 2 * true_scale,
        "the tyre moves {magnified} px magnified, {true_scale} px at true scale"
    );
}
