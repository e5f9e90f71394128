//! `wishbone figures`: publication figures as SVG and/or PNG files, drawn
//! without the viewer ([`crate::figures`]).

use super::SceneArgs;
use super::loads::wishbone_scene;
use crate::analysis::suite::scene_analyses;
use crate::figures::output::{Format, render};
use crate::figures::{Inputs, names};
use crate::scene::build::solve_scene;
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `wishbone figures`.
#[derive(Debug, Args)]
pub struct FiguresArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Folder the figures go to (created if missing).
    #[arg(long, value_name = "DIR", default_value = "figures")]
    out: PathBuf,
    /// `svg`, `png` or `both`.
    #[arg(long, value_name = "FORMAT", default_value = "svg")]
    format: String,
    /// Picture size in pixels, WxH.
    #[arg(long, value_name = "WxH", default_value = "1600x900")]
    size: String,
    /// Only this figure (repeatable); `--only list` prints the names.
    #[arg(long, value_name = "NAME")]
    only: Vec<String>,
    /// The kinematics figure's bump travel, mm (bump +); default: the
    /// scene's stops (rebound to bump), else -80:80.
    #[arg(long, value_name = "MIN:MAX", allow_hyphen_values = true)]
    bump_mm: Option<String>,
}

/// Parses `WxH` with each side in [`lo`, `hi`] px; errors name `file` and `flag`.
pub fn parse_size(
    file: &str,
    flag: &str,
    text: &str,
    lo: u32,
    hi: u32,
) -> anyhow::Result<(u32, u32)> {
    let bad = || {
        anyhow::anyhow!(
            "{file}: {flag}: expected WxH with whole numbers in [{lo}, {hi}], got `{text}`"
        )
    };
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (u32, u32) = (
        w.trim().parse().map_err(|_| bad())?,
        h.trim().parse().map_err(|_| bad())?,
    );
    if !(lo..=hi).contains(&w) || !(lo..=hi).contains(&h) {
        return Err(bad());
    }
    Ok((w, h))
}

fn parse_format(file: &str, text: &str) -> anyhow::Result<Format> {
    Ok(match text {
        "svg" => Format::Svg,
        "png" => Format::Png,
        "both" => Format::Both,
        _ => anyhow::bail!("{file}: --format: must be `svg`, `png` or `both`, got `{text}`"),
    })
}

/// Runs the command.
pub fn run(args: &FiguresArgs) -> anyhow::Result<ExitCode> {
    let scene = args.scene.load()?;
    let file = &scene.file;
    let format = parse_format(file, &args.format)?;
    let size = parse_size(file, "--size", &args.size, 200, 8000)?;
    let bump_travel_m = args
        .bump_mm
        .as_deref()
        .map(|t| super::kinematics::range("--bump-mm", t, 500.0).map(|(a, b)| (a / 1e3, b / 1e3)))
        .transpose()
        .map_err(|e| anyhow::anyhow!("{file}: {e}"))?;
    let s = wishbone_scene(&scene, "figures")?;
    let models = solve_scene(&scene)?;
    let analyses = scene_analyses(&s, &models)
        .map_err(|e| anyhow::anyhow!("{}: analyses: {e}", scene.file))?;
    let inputs = Inputs {
        scene: &s,
        models: &models,
        analyses: &analyses,
        bump_travel_m,
    };
    let all = names(&inputs);
    if args.only.iter().any(|n| n == "list") {
        for n in &all {
            println!("{n}");
        }
        return Ok(ExitCode::SUCCESS);
    }
    if let Some(bad) = args.only.iter().find(|n| !all.contains(n)) {
        anyhow::ensure!(
            bad != "rayleigh",
            "{file}: --only: `rayleigh`: no model of this scene has Rayleigh damping \
             (a₁ = a₂ = 0; it is damped by its damper), so its ξ(ω) curve is zero: no figure"
        );
        anyhow::bail!(
            "{file}: --only: unknown figure `{bad}`; the figures are: {}",
            all.join(", ")
        );
    }
    let wanted: Vec<&String> = if args.only.is_empty() {
        all.iter().collect()
    } else {
        all.iter().filter(|n| args.only.contains(n)).collect()
    };
    std::fs::create_dir_all(&args.out).map_err(|e| {
        anyhow::anyhow!("{file}: --out: {}: cannot create: {e}", args.out.display())
    })?;
    for name in wanted {
        for path in render(name, &inputs, &args.out, format, size)? {
            println!("{}", path.display());
        }
    }
    Ok(ExitCode::SUCCESS)
}
