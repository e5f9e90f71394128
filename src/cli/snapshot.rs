//! `wishbone snapshot`: one PNG per tab of the recording, taken by the real
//! Rerun viewer. Each tab's recording is the one `run --save FILE
//! --open-tab TAB` writes ([`super::run`], the one pipeline); the viewer
//! opens the file — all of it is loaded before the first frame is drawn —
//! and writes `--screenshot-to`, under `xvfb-run` when there is no display.
//! The virtual screen is twice the window in each direction, so the pointer,
//! which X puts at the screen's centre, rests outside the window: no hover
//! tooltip lands in a picture. The viewer's screenshot has its pixel density
//! (twice the window under Xvfb); it is averaged down to `--size`. A picture that is nearly one colour (a viewer
//! that drew before its data arrived) is taken again, up to three times.

use super::SceneArgs;
use crate::viz::tabs::Tab;
use anyhow::Context;
use clap::Args;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// Arguments of `wishbone snapshot`.
#[derive(Debug, Args)]
pub struct SnapshotArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// A tab to take (repeatable; default time, modes, analyses, kinematics,
    /// table): time, modes, analyses, frf, speed-map, load-sweep, comfort,
    /// kinematics, table.
    #[arg(long = "tab", value_name = "TAB", value_parser = Tab::parse)]
    tabs: Vec<Tab>,
    /// The folder the PNGs go to (`<tab>.png`), created if missing.
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Window size in pixels, WIDTHxHEIGHT.
    #[arg(long, value_name = "WxH", default_value = "1600x900", value_parser = parse_size)]
    size: (u32, u32),
    /// The Rerun viewer to run (default: `$WISHBONE_RERUN`, else `rerun` on PATH).
    #[arg(long, value_name = "PATH")]
    viewer: Option<PathBuf>,
}

/// `WIDTHxHEIGHT`, each 200–4096 px.
fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let (w, h) = text
        .split_once('x')
        .ok_or_else(|| format!("`{text}`: expected WIDTHxHEIGHT, e.g. 1600x900"))?;
    let px = |v: &str| {
        v.parse::<u32>()
            .ok()
            .filter(|p| (200..=4096).contains(p))
            .ok_or_else(|| format!("`{text}`: each side a whole number of pixels in 200–4096"))
    };
    Ok((px(w)?, px(h)?))
}

/// The tabs taken when none is named.
const DEFAULT_TABS: [Tab; 5] = [
    Tab::Time,
    Tab::Modes,
    Tab::Analyses,
    Tab::Kinematics,
    Tab::Table,
];

/// Runs the command.
pub fn run(args: &SnapshotArgs) -> anyhow::Result<ExitCode> {
    let viewer = viewer(args.viewer.as_deref())?;
    let headless = !super::sinks::has_display();
    anyhow::ensure!(
        !headless || Command::new("xvfb-run").arg("--help").output().is_ok(),
        "snapshot: there is no display (DISPLAY and WAYLAND_DISPLAY are unset) and no `xvfb-run` to make one: install Xvfb (Debian: `apt-get install xvfb xauth`)"
    );
    // The scene is checked before anything is written.
    args.scene.load()?;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("--out: cannot create {}", args.out.display()))?;
    let work = tempfile::tempdir_in(&args.out)
        .with_context(|| format!("--out: cannot write in {}", args.out.display()))?;
    let tabs: Vec<Tab> = if args.tabs.is_empty() {
        DEFAULT_TABS.to_vec()
    } else {
        args.tabs.clone()
    };
    for (i, &tab) in tabs.iter().enumerate() {
        let rrd = work.path().join(format!("{}.rrd", tab.name()));
        let mut scene = args.scene.clone();
        // the scene's warnings once, not once per tab
        scene.quiet |= i > 0;
        let code = super::run::run(&super::run::RunArgs::saving(scene, &rrd, tab))?;
        if code != ExitCode::SUCCESS {
            // interrupted (130) or a model failed: say so with run's status
            eprintln!(
                "snapshot: the recording of tab `{}` did not complete; no picture of it",
                tab.name()
            );
            return Ok(code);
        }
        let png = args.out.join(format!("{}.png", tab.name()));
        take(&viewer, headless, &rrd, &png, args.size, work.path())
            .with_context(|| format!("snapshot: tab `{}`", tab.name()))?;
        println!("{}", png.display());
    }
    Ok(ExitCode::SUCCESS)
}

/// The viewer binary: `--viewer`, `$WISHBONE_RERUN` or `rerun` on PATH, of
/// the crate's version.
fn viewer(given: Option<&Path>) -> anyhow::Result<PathBuf> {
    let path = given
        .map(Path::to_path_buf)
        .or_else(|| std::env::var_os("WISHBONE_RERUN").map(PathBuf::from))
        .unwrap_or_else(|| PathBuf::from("rerun"));
    let out = Command::new(&path).arg("--version").output().map_err(|e| {
        anyhow::anyhow!(
            "snapshot: cannot run the Rerun viewer `{}` ({e}): `pip install rerun-sdk=={}` puts it on PATH, or give --viewer PATH",
            path.display(),
            VIEWER_VERSION
        )
    })?;
    let version = String::from_utf8_lossy(&out.stdout);
    anyhow::ensure!(
        version.contains(VIEWER_VERSION),
        "snapshot: `{}` is {}; the recording needs the viewer {VIEWER_VERSION} (`pip install rerun-sdk=={VIEWER_VERSION}`)",
        path.display(),
        version.trim()
    );
    Ok(path)
}

/// The viewer version the recordings are written for (the `rerun` crate's).
const VIEWER_VERSION: &str = "0.36.3";

/// Screenshots `rrd` into `png` at `size`, again while the picture is
/// nearly one colour.
fn take(
    viewer: &Path,
    headless: bool,
    rrd: &Path,
    png: &Path,
    (w, h): (u32, u32),
    work: &Path,
) -> anyhow::Result<()> {
    let shot = work.join("shot.png");
    let mut last = String::new();
    for _ in 0..3 {
        let _ = std::fs::remove_file(&shot);
        let mut cmd = if headless {
            let mut c = Command::new("xvfb-run");
            c.args(["-a", "-s", &format!("-screen 0 {}x{}x24", 2 * w, 2 * h)])
                .arg(viewer);
            c
        } else {
            Command::new(viewer)
        };
        // The viewer exits non-zero once the screenshot is written: judge the file.
        let out = cmd
            .arg(rrd)
            // its own port: a viewer already on 9876 would take the data
            .args(["--port", "auto", "--screenshot-to"])
            .arg(&shot)
            .args(["--window-size", &format!("{w}x{h}")])
            .current_dir(work)
            .output()
            .with_context(|| format!("cannot run {}", viewer.display()))?;
        match judge(&shot) {
            Ok(picture) => {
                let mut file = super::output::AtomicFile::create(png)?;
                encode(&picture.at_size(w, h), file.writer())
                    .with_context(|| format!("cannot write {}", png.display()))?;
                file.commit()?;
                return Ok(());
            }
            Err(why) => {
                let stderr = String::from_utf8_lossy(&out.stderr);
                last = format!("{why}; the viewer said: {}", stderr.trim());
            }
        }
    }
    anyhow::bail!("no usable screenshot in three tries: {last}")
}

/// An RGB picture, row by row.
struct Picture {
    width: usize,
    height: usize,
    rgb: Vec<u8>,
}

impl Picture {
    /// The picture at `w`×`h` pixels: the viewer renders its screenshot at
    /// its pixel density (2× the window under Xvfb here), so an integer
    /// multiple of the window is averaged down block by block — the exact
    /// area filter for that factor, a few lines where a resampling crate
    /// would add a dependency for one call. Any other size is kept.
    fn at_size(&self, w: u32, h: u32) -> Picture {
        let (w, h) = (w as usize, h as usize);
        let k = self.width / w;
        if k <= 1 || self.width != k * w || self.height != k * h {
            return Picture {
                width: self.width,
                height: self.height,
                rgb: self.rgb.clone(),
            };
        }
        let mut rgb = Vec::with_capacity(w * h * 3);
        for row in 0..h {
            for col in 0..w {
                for c in 0..3 {
                    let mut sum = 0u32;
                    for dy in 0..k {
                        for dx in 0..k {
                            let i = ((row * k + dy) * self.width + col * k + dx) * 3 + c;
                            sum += u32::from(self.rgb[i]);
                        }
                    }
                    let n = (k * k) as u32;
                    rgb.push(((sum + n / 2) / n) as u8);
                }
            }
        }
        Picture {
            width: w,
            height: h,
            rgb,
        }
    }
}

/// Writes `p` as an 8-bit RGB PNG.
fn encode(p: &Picture, w: &mut dyn std::io::Write) -> anyhow::Result<()> {
    let mut e = png::Encoder::new(w, p.width as u32, p.height as u32);
    e.set_color(png::ColorType::Rgb);
    e.set_depth(png::BitDepth::Eight);
    e.set_compression(png::Compression::Best);
    e.write_header()?.write_image_data(&p.rgb)?;
    Ok(())
}

/// The written PNG, unless it is missing or nearly one colour.
fn judge(shot: &Path) -> Result<Picture, String> {
    let file = std::fs::File::open(shot).map_err(|_| "no screenshot was written".to_string())?;
    let mut decoder = png::Decoder::new(std::io::BufReader::new(file));
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder.read_info().map_err(|e| format!("not a PNG: {e}"))?;
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader
        .next_frame(&mut buf)
        .map_err(|e| format!("not a PNG: {e}"))?;
    let channels = info.color_type.samples();
    has_colour_channels(channels)?;
    let pixels = &buf[..info.buffer_size()];
    let rgb: Vec<u8> = pixels
        .chunks_exact(channels)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    let mut counts = std::collections::HashMap::new();
    for p in rgb.chunks_exact(3) {
        *counts.entry(p).or_insert(0usize) += 1;
    }
    let commonest = counts.values().max().copied().unwrap_or(0);
    let total = pixels.len() / channels;
    if counts.len() < 16 || commonest as f64 > 0.995 * total as f64 {
        return Err(format!(
            "the picture is nearly blank ({} colours)",
            counts.len()
        ));
    }
    Ok(Picture {
        width: info.width as usize,
        height: info.height as usize,
        rgb,
    })
}

/// A screenshot has colour channels (RGB or RGBA).
fn has_colour_channels(channels: usize) -> Result<(), String> {
    if channels >= 3 {
        Ok(())
    } else {
        Err(format!("a screenshot of {channels} channel(s), not RGB"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_double_density_picture_is_averaged_block_by_block() {
        // 4×2 pixels: two 2×2 blocks, the first of 0, 10, 20, 30 (mean 15),
        // the second all 255
        let row = |a: u8, b: u8| [a, a, a, b, b, b, 255, 255, 255, 255, 255, 255];
        let rgb = [row(0, 10), row(20, 30)].concat();
        let p = Picture {
            width: 4,
            height: 2,
            rgb,
        };
        let half = p.at_size(2, 1);
        assert_eq!((half.width, half.height), (2, 1));
        assert_eq!(half.rgb, [15, 15, 15, 255, 255, 255]);
        // a size that is no integer fraction is kept as taken
        let kept = p.at_size(3, 1);
        assert_eq!((kept.width, kept.height), (4, 2));
    }

    #[test]
    fn sizes_are_checked() {
        assert_eq!(parse_size("1600x900"), Ok((1600, 900)));
        for bad in ["1600", "10x10", "1600x", "axb", "5000x900"] {
            assert!(parse_size(bad).is_err(), "{bad}");
        }
    }
}
