//! `wishbone animate`: a looping GIF or an MP4 of one mode or one time
//! response, rendered on the CPU without the viewer ([`crate::animate`]).

use super::SceneArgs;
use super::figures::parse_size;
use super::loads::wishbone_scene;
use crate::animate::encode::{Gif, Mp4};
use crate::animate::{Settings, Subject, render};
use crate::drawing::View;
use crate::scene::build::{SolvedModel, solve_scene};
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `wishbone animate`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("subject").required(true).args(["mode", "response"])))]
pub struct AnimateArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Mode N (from 1) of MODEL, e.g. `fe:1`.
    #[arg(long, value_name = "MODEL:N")]
    mode: Option<String>,
    /// The time response of MODEL at SPEED_KMH, e.g. `rigid:80`.
    #[arg(long, value_name = "MODEL:SPEED_KMH")]
    response: Option<String>,
    /// Output file, `.gif` or `.mp4`.
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
    /// Frames per second, in [1, 120] (a GIF at most 50).
    #[arg(long, default_value_t = 30.0)]
    fps: f64,
    /// Displacements drawn this many times larger, in [1, 100].
    #[arg(long, value_name = "F", default_value_t = 1.0)]
    magnify: f64,
    /// Time shown this many times slower, in [0.1, 100].
    #[arg(long, value_name = "F", default_value_t = 1.0)]
    slow_motion: f64,
    /// Frame size in pixels, WxH.
    #[arg(long, value_name = "WxH", default_value = "800x450")]
    size: String,
    /// Mode periods (of `view.mode_period_s`) shown; the file loops.
    #[arg(long, value_name = "N", default_value_t = 1.0)]
    cycles: f64,
    /// Camera: `front` (the suspension plane) or `iso`.
    #[arg(long, default_value = "front")]
    view: String,
}

fn split<'a>(
    file: &str,
    flag: &str,
    text: &'a str,
    what: &str,
) -> anyhow::Result<(&'a str, &'a str)> {
    text.split_once(':')
        .filter(|(a, b)| !a.is_empty() && !b.is_empty())
        .ok_or_else(|| anyhow::anyhow!("{file}: {flag}: expected {what}, got `{text}`"))
}

/// The subject, checked against the scene's models.
fn subject(file: &str, args: &AnimateArgs, models: &[SolvedModel]) -> anyhow::Result<Subject> {
    let (flag, text, what) = match (&args.mode, &args.response) {
        (Some(m), _) => ("--mode", m.as_str(), "MODEL:N"),
        (None, Some(r)) => ("--response", r.as_str(), "MODEL:SPEED_KMH"),
        (None, None) => unreachable!("clap requires --mode or --response"),
    };
    let (model, value) = split(file, flag, text, what)?;
    let Some(m) = models.iter().find(|m| m.model.name == model) else {
        let known: Vec<&str> = models.iter().map(|m| m.model.name.as_str()).collect();
        anyhow::bail!(
            "{file}: {flag}: unknown model `{model}`: expected one of {}",
            known.join(", ")
        );
    };
    if flag == "--mode" {
        let count = m.modes.omega_rad_s.len();
        let number = value
            .parse::<usize>()
            .ok()
            .filter(|n| (1..=count).contains(n))
            .ok_or_else(|| {
                anyhow::anyhow!(
                    "{file}: --mode: model `{model}` has modes 1–{count}, got `{value}`"
                )
            })?;
        return Ok(Subject::Mode {
            model: model.into(),
            number,
        });
    }
    let speed_kmh: f64 = value
        .parse()
        .ok()
        .filter(|v: &f64| v.is_finite() && *v > 0.0 && *v <= 500.0)
        .ok_or_else(|| {
            anyhow::anyhow!("{file}: --response: the speed must be in (0, 500] km/h, got `{value}`")
        })?;
    Ok(Subject::Response {
        model: model.into(),
        speed_kmh,
    })
}

/// Runs the command.
pub fn run(args: &AnimateArgs) -> anyhow::Result<ExitCode> {
    let scene = args.scene.load()?;
    let file = &scene.file;
    let ext = args
        .out
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    if ext != "gif" && ext != "mp4" {
        anyhow::bail!(
            "{file}: --out: {}: must end in .gif or .mp4",
            args.out.display()
        );
    }
    if !(1.0..=120.0).contains(&args.fps) {
        anyhow::bail!("{file}: --fps: must be in [1, 120], got {}", args.fps);
    }
    if ext == "gif" && args.fps > crate::animate::encode::GIF_MAX_FPS {
        anyhow::bail!(
            "{file}: --fps: a GIF cannot play {} fps (its frame delays are whole centiseconds, and \
             browsers slow delays under 2 cs to 10 cs): use --fps 50 or less, or write an .mp4",
            args.fps
        );
    }
    if !(args.magnify.is_finite() && (1.0..=100.0).contains(&args.magnify)) {
        anyhow::bail!(
            "{file}: --magnify: must be in [1, 100], got {}",
            args.magnify
        );
    }
    if !(args.slow_motion.is_finite() && (0.1..=100.0).contains(&args.slow_motion)) {
        anyhow::bail!(
            "{file}: --slow-motion: must be in [0.1, 100], got {}",
            args.slow_motion
        );
    }
    if !(args.cycles.is_finite() && (0.25..=100.0).contains(&args.cycles)) {
        anyhow::bail!(
            "{file}: --cycles: must be in [0.25, 100], got {}",
            args.cycles
        );
    }
    let view = View::parse(&args.view).ok_or_else(|| {
        anyhow::anyhow!(
            "{file}: --view: must be `front` or `iso`, got `{}`",
            args.view
        )
    })?;
    let size = parse_size(file, "--size", &args.size, 64, 4096)?;
    let s = wishbone_scene(&scene, "animate")?;
    let models = solve_scene(&scene)?;
    let subject = subject(file, args, &models)?;
    let set = Settings {
        fps: args.fps,
        size,
        cycles: args.cycles,
        view,
        magnify: args.magnify,
        slow_motion: args.slow_motion,
    };
    // Into a missing folder, as `figures` does.
    let dir = crate::atomic_file::folder_of(&args.out);
    std::fs::create_dir_all(dir)
        .map_err(|e| anyhow::anyhow!("{file}: --out: {}: cannot create: {e}", dir.display()))?;
    let (frames, path) = if ext == "gif" {
        let mut gif = Gif::create(&args.out, size, args.fps)
            .map_err(|e| anyhow::anyhow!("{file}: --out: {e}"))?;
        let n = render(&s, &models, &subject, &set, &mut |f| gif.push(f))?;
        (n, gif.finish()?)
    } else {
        let mut mp4 = Mp4::create(&args.out, size, args.fps)
            .map_err(|e| anyhow::anyhow!("{file}: --out: {e}"))?;
        let n = render(&s, &models, &subject, &set, &mut |f| mp4.push(f))?;
        (n, mp4.finish()?)
    };
    eprintln!(
        "wrote {} ({frames} frames, {}x{}, {} fps)",
        path.display(),
        size.0,
        size.1,
        args.fps
    );
    Ok(ExitCode::SUCCESS)
}
