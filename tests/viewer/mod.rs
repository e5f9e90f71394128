//! The 3-D simulator against the real Rerun viewer CLI: a saved
//! recording verifies and holds the expected entities, timelines and frame
//! counts; a live stream to a gRPC server holds the same; a screenshot of
//! the default layout shows geometry; the logging layer alone, into
//! memory; and the sinks under faults and interruptions. The viewer is found through `WISHBONE_RERUN` or `PATH`; without
//! it the viewer tests fail and say how to provision it (`bash .ci/run`).

mod analyses;
mod cli;
mod interruptions;
mod kinematics;
mod memory;
mod no_display;
mod presentation;
mod snapshot;

use std::path::{Path, PathBuf};
use std::process::Command;

/// The pinned viewer CLI; panics with how to install it when it is missing.
pub fn rerun_cli() -> PathBuf {
    let found = std::env::var_os("WISHBONE_RERUN")
        .map(PathBuf::from)
        .or_else(|| {
            let path = std::env::var_os("PATH")?;
            std::env::split_paths(&path)
                .map(|d| d.join("rerun"))
                .find(|p| p.is_file())
        });
    found.expect("the viewer tests need the Rerun CLI 0.36.3: run `bash .ci/run`, or `pip install rerun-sdk==0.36.3` and put `rerun` on PATH (or set WISHBONE_RERUN)")
}

/// Runs `rerun args…` and returns stdout (stderr appended on failure).
pub fn rerun_out(rerun: &Path, args: &[&str], dir: &Path) -> (bool, String) {
    let out = Command::new(rerun)
        .args(args)
        .current_dir(dir)
        .output()
        .expect("rerun runs");
    let mut text = String::from_utf8_lossy(&out.stdout).into_owned();
    if !out.status.success() {
        text.push_str(&String::from_utf8_lossy(&out.stderr));
    }
    (out.status.success(), text)
}

/// Rows logged to `entity` according to `rerun rrd print` of `rrd`.
pub fn rows_of(print: &str, entity: &str) -> usize {
    print
        .lines()
        .filter(|l| l.contains(&format!(" - {entity} - ")))
        .filter_map(|l| {
            l.split(" with ")
                .nth(1)?
                .split(' ')
                .next()?
                .parse::<usize>()
                .ok()
        })
        .sum()
}

/// Colour statistics of a region of a PNG screenshot, given as fractions of
/// its width and height: (distinct RGB colours, share of the commonest one).
pub fn colour_stats(png: &[u8], x: std::ops::Range<f64>, y: std::ops::Range<f64>) -> (usize, f64) {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(png));
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder.read_info().expect("a PNG header");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("a PNG frame");
    let channels = info.color_type.samples();
    let (w, h) = (info.width as usize, info.height as usize);
    let mut counts = std::collections::HashMap::new();
    let mut total = 0usize;
    for row in (y.start * h as f64) as usize..(y.end * h as f64) as usize {
        for col in (x.start * w as f64) as usize..(x.end * w as f64) as usize {
            let i = (row * w + col) * channels;
            *counts
                .entry([buf[i], buf[i + 1], buf[i + 2]])
                .or_insert(0usize) += 1;
            total += 1;
        }
    }
    let commonest = counts.values().copied().max().unwrap_or(0);
    (counts.len(), commonest as f64 / total.max(1) as f64)
}

/// Pixels of a region (fractions of width and height) whose RGB satisfies
/// `is`: e.g. the saturated orange of the A-arms, which no empty view has.
pub fn count_pixels(
    png: &[u8],
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    is: impl Fn([u8; 3]) -> bool,
) -> usize {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(png));
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder.read_info().expect("a PNG header");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("a PNG frame");
    let c = info.color_type.samples();
    let (w, h) = (info.width as usize, info.height as usize);
    let mut n = 0;
    for row in (y.start * h as f64) as usize..(y.end * h as f64) as usize {
        for col in (x.start * w as f64) as usize..(x.end * w as f64) as usize {
            let i = (row * w + col) * c;
            n += usize::from(is([buf[i], buf[i + 1], buf[i + 2]]));
        }
    }
    n
}

/// The A-arms' orange (lit or shaded).
pub fn arm_orange(p: [u8; 3]) -> bool {
    let [r, g, b] = p.map(i32::from);
    r > 150 && r - g > 40 && g - b > 20 && b < 90
}

/// The spring's green.
pub fn spring_green(p: [u8; 3]) -> bool {
    let [r, g, b] = p.map(i32::from);
    g > 140 && g - r > 60 && g - b > 40
}

/// Held while a test runs the viewer under `xvfb-run -a`, whose choice of a
/// free display races when two start at once.
pub static XVFB: std::sync::Mutex<()> = std::sync::Mutex::new(());
