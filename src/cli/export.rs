//! `wishbone export adams|csv [SCENE] --out FILE`: the scene's hardpoints
//! for another tool (docs/hardpoints.md). Adams: a subsystem file with
//! `[UNITS]` and a `[HARDPOINT]` table in Adams' frame (x rearward, y right,
//! z up), mm unless `--units`; CSV: a `name,x,y,z` table in `--frame` and
//! `--units` (ISO 8855 metres by default), with `tire_radius` and
//! `tire_width` rows. `wishbone import` reads either back to the same points.

use super::SceneArgs;
use super::output::AtomicFile;
use crate::hardpoints::frame::{Frame, Units};
use crate::hardpoints::{self, fmt_trim};
use crate::scene::SceneKind;
use anyhow::bail;
use clap::{Args, ValueEnum};
use std::path::PathBuf;
use std::process::ExitCode;

/// The file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// An Adams/Car subsystem file (.sub).
    Adams,
    /// A `name,x,y,z` table.
    Csv,
}

/// Arguments of `wishbone export`.
#[derive(Debug, Args)]
pub struct ExportArgs {
    /// The file format.
    #[arg(value_enum)]
    format: Format,
    #[command(flatten)]
    scene: SceneArgs,
    /// The file to write (replaced if it exists).
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
    /// CSV only: the table's axes, e.g. x-rearward,y-right,z-up (default ISO 8855, x-forward,y-left,z-up). Adams' frame is fixed.
    #[arg(long, value_name = "AXES")]
    frame: Option<String>,
    /// The length unit: m, mm, cm, in, ft (default: mm for Adams, m for CSV).
    #[arg(long, value_name = "UNIT")]
    units: Option<String>,
}

/// Runs the command.
pub fn run(args: &ExportArgs) -> anyhow::Result<ExitCode> {
    let units = match (&args.units, args.format) {
        (Some(u), _) => Units::parse(u).map_err(|p| anyhow::anyhow!("--units: {p}"))?,
        (None, Format::Adams) => Units::Mm,
        (None, Format::Csv) => Units::M,
    };
    let frame = match (&args.frame, args.format) {
        (Some(_), Format::Adams) => {
            bail!(
                "--frame: an Adams file is always in Adams' frame (x rearward, y right, z up); leave --frame out"
            )
        }
        (Some(f), Format::Csv) => Frame::parse(f).map_err(|p| anyhow::anyhow!("--frame: {p}"))?,
        (None, Format::Adams) => Frame::ADAMS,
        (None, Format::Csv) => Frame::ISO,
    };
    let scene = args.scene.load()?;
    let SceneKind::DoubleWishbone(s) = &scene.kind else {
        bail!(
            "{}: a `frame` scene has no hardpoints to export: export takes a `double_wishbone` scene",
            scene.file
        );
    };
    let c = &s.corner;
    let points = hardpoints::export_points(c);
    let text = match args.format {
        Format::Adams => hardpoints::adams::write(
            &points,
            units,
            Some({
                // the design camber and toe as `wishbone kinematics` reports them
                let a = c.spin_axis();
                [
                    -a.z.clamp(-1.0, 1.0).asin().to_degrees(),
                    a.x.atan2(a.y).to_degrees(),
                ]
            }),
            &scene.file,
            &[
                format!(
                    "wishbone: tire_radius_m = {}, tire_width_m = {} (Adams keeps the tyre in its property file; `wishbone import adams --tire-radius-m` takes it back)",
                    fmt_trim(c.tire_radius_m, 10),
                    fmt_trim(c.tire_width_m, 10)
                ),
                match &c.rocker {
                    None => format!("wishbone: spring_arm = \"{}\"", c.spring_arm.as_str()),
                    Some(r) => format!(
                        "wishbone: actuation = \"{}\", pushrod_on = \"{}\" (spring_lower and damper_lower on the rocker)",
                        r.kind.as_str(),
                        r.mount.as_str()
                    ),
                },
            ],
        ),
        Format::Csv => hardpoints::csv::write(
            &points,
            frame,
            units,
            Some((c.tire_radius_m, c.tire_width_m)),
        ),
    };
    let mut f = AtomicFile::create(&args.out)?;
    f.writer().write_all(text.as_bytes())?;
    f.commit()?;
    eprintln!(
        "wrote {}: {} hardpoints of {} (frame {}, {})",
        args.out.display(),
        points.len(),
        scene.file,
        frame.name(),
        units.name()
    );
    Ok(ExitCode::SUCCESS)
}
