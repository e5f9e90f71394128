//! `wishbone import adams|csv|chrono FILE [--out scene.toml]`: a scene from another
//! tool's hardpoints (docs/hardpoints.md). The file is read
//! (`hardpoints::adams`, `hardpoints::csv`, `hardpoints::chrono`; a Chrono
//! file's masses, spring and shock also go into a `[multibody]` table,
//! [`super::import_chrono`]), converted to ISO 8855 metres
//! with the ground at z = 0 (`hardpoints::convert`), checked for the points
//! the scene needs, written as a commented scene on the starter template
//! (`hardpoints::scene_writer`), loaded back as every command would load
//! it, and only then written — whole (to `--out` or stdout) or not at all.

use super::output::AtomicFile;
use crate::hardpoints::frame::{Frame, Units, parse_length};
use crate::hardpoints::scene_writer::{self, Provenance};
use crate::hardpoints::{self, Conversion, Ground, ImportError, Missing, SourceTable};
use crate::scene::{self, load::PASSENGER_CAR_STARTER};
use anyhow::{Context, bail};
use clap::{Args, Subcommand};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `wishbone import`.
#[derive(Debug, Args)]
pub struct ImportArgs {
    #[command(subcommand)]
    format: Format,
}

#[derive(Debug, Subcommand)]
enum Format {
    /// An Adams/Car subsystem (.sub): [UNITS] LENGTH and the [HARDPOINT] table, Adams' frame (x rearward, y right, z up).
    #[command(
        after_help = "Example:\n  wishbone import adams front.sub --out front.toml\n  wishbone import adams front.sub --ground-z -105mm --tire-radius-m 0.26 --out front.toml\n  wishbone import adams front.sub --fill-missing --out front.toml"
    )]
    Adams(AdamsArgs),
    /// A `name,x,y,z` table (OptimumK-, Lotus-style exports; scene key names accepted): say its frame and unit.
    #[command(
        after_help = "Example:\n  wishbone import csv points.csv --frame x-rearward,y-right,z-up --units mm --out car.toml\n  wishbone import csv points.csv --frame x-forward,y-left,z-up --units m --ground-z 0"
    )]
    Csv(CsvArgs),
    /// A Project Chrono DoubleWishbone suspension (.json): hardpoints, masses, inertias, spring and shock, Chrono's suspension frame (ISO 8855 axes, m); the scene gets a [multibody] table.
    #[command(
        after_help = "Example:\n  wishbone import chrono HMMWV_DoubleWishboneFront.json --tire-radius-m 0.4699 --out hmmwv.toml\n  wishbone import chrono DoubleWishbone.json --ground-z -0.47 --body-mass-kg 520 --wheel-mass-kg 60 --out car.toml"
    )]
    Chrono(ChronoArgs),
}

#[derive(Debug, Args)]
struct ChronoArgs {
    #[command(flatten)]
    common: Common,
    /// The sprung mass on this corner, kg (Chrono's suspension file has none). Default: the mass that holds the design pose in static equilibrium on the file's spring.
    #[arg(long, value_name = "KG")]
    body_mass_kg: Option<f64>,
    /// Wheel and tyre mass, kg, added to the upright and spindle at the wheel centre (Chrono keeps them in its wheel and tyre files). Default: none.
    #[arg(long, value_name = "KG")]
    wheel_mass_kg: Option<f64>,
}

/// What both importers take.
#[derive(Debug, Args)]
struct Common {
    /// The file to read.
    #[arg(value_name = "FILE")]
    file: PathBuf,
    /// The scene to write; stdout when left out.
    #[arg(long, value_name = "SCENE.toml")]
    out: Option<PathBuf>,
    /// Overwrite --out if it exists.
    #[arg(long)]
    force: bool,
    /// The ground's height in the file's frame (its z axis), in the file's unit or with one: `-105`, `-105mm`, `-0.105m`. Default: under the tyre's contact patch when the file and --tire-radius-m give a wheel centre and a radius, else z = 0 of the file (with a warning).
    #[arg(long, value_name = "Z", allow_hyphen_values = true)]
    ground_z: Option<String>,
    /// The unloaded tyre radius, m (the file's when left out; Adams keeps it in the tyre's property file).
    #[arg(long, value_name = "M")]
    tire_radius_m: Option<f64>,
    /// The tyre width, m.
    #[arg(long, value_name = "M")]
    tire_width_m: Option<f64>,
    /// Write the suggested value of each point the file lacks, marked `# SUGGESTED`, instead of refusing.
    #[arg(long)]
    fill_missing: bool,
}

#[derive(Debug, Args)]
struct AdamsArgs {
    #[command(flatten)]
    common: Common,
    /// The length unit when the file has no [UNITS] LENGTH: m, mm, cm, in, ft (it must agree with the file's if both say).
    #[arg(long, value_name = "UNIT")]
    units: Option<String>,
}

#[derive(Debug, Args)]
struct CsvArgs {
    #[command(flatten)]
    common: Common,
    /// The table's axes, each of x-forward|x-rearward, y-left|y-right, z-up|z-down, e.g. x-rearward,y-right,z-up (ISO 8855 is x-forward,y-left,z-up).
    #[arg(long, value_name = "AXES")]
    frame: String,
    /// The table's length unit: m, mm, in (also cm, ft).
    #[arg(long, value_name = "UNIT")]
    units: String,
}

/// Runs the command.
pub fn run(args: &ImportArgs) -> anyhow::Result<ExitCode> {
    let (common, kind) = match &args.format {
        Format::Adams(a) => (&a.common, "adams"),
        Format::Csv(c) => (&c.common, "csv"),
        Format::Chrono(c) => (&c.common, "chrono"),
    };
    let file = common.file.display().to_string();
    let option_error = |field: &str, problem: String| ImportError::new(&file, None, field, problem);
    if let Some(out) = &common.out
        && out.exists()
        && !common.force
    {
        bail!(
            "{}: exists already; choose another name or pass --force to overwrite it",
            out.display()
        );
    }
    let text = std::fs::read_to_string(&common.file)
        .map_err(|e| option_error("", format!("cannot read the file: {e}")))?;
    let mut chrono = None;
    let (table, frame, units, description): (SourceTable, Frame, Units, String) = match &args.format
    {
        Format::Adams(a) => {
            let table = hardpoints::adams::read(&file, &text)?;
            let given = a
                .units
                .as_deref()
                .map(Units::parse)
                .transpose()
                .map_err(|p| option_error("--units", p))?;
            let units = match (table.units, given) {
                (Some(f), Some(g)) if f != g => {
                    return Err(option_error(
                        "--units",
                        format!(
                            "says {} but the file's [UNITS] LENGTH is {}: leave --units out",
                            g.name(),
                            f.name()
                        ),
                    )
                    .into());
                }
                (Some(u), _) | (None, Some(u)) => u,
                (None, None) => {
                    return Err(option_error(
                        "[UNITS]",
                        "no [UNITS] block with LENGTH: the unit of the hardpoints is unknown (mm or m?); add `[UNITS]` with ` LENGTH = 'mm'` or pass --units".to_string(),
                    )
                    .into());
                }
            };
            let d = format!(
                "an Adams/Car subsystem; frame {}; lengths in {}",
                Frame::ADAMS.name(),
                units.name()
            );
            (table, Frame::ADAMS, units, d)
        }
        Format::Csv(c) => {
            let frame = Frame::parse(&c.frame).map_err(|p| option_error("--frame", p))?;
            let units = Units::parse(&c.units).map_err(|p| option_error("--units", p))?;
            let table = hardpoints::csv::read(&file, &text)?;
            let d = format!(
                "a name,x,y,z table; frame {}; lengths in {}",
                frame.name(),
                units.name()
            );
            (table, frame, units, d)
        }
        Format::Chrono(c) => {
            for (flag, v) in [
                ("--body-mass-kg", c.body_mass_kg),
                ("--wheel-mass-kg", c.wheel_mass_kg),
            ] {
                if let Some(v) = v
                    && !(v.is_finite() && v > 0.0)
                {
                    return Err(option_error(flag, format!("must be > 0, got {v}")).into());
                }
            }
            if common.ground_z.is_none() && common.tire_radius_m.is_none() {
                return Err(option_error(
                    "--tire-radius-m",
                    "a Chrono suspension file has no tyre and its origin is the suspension's reference, not the ground: give the tyre's unloaded radius (--tire-radius-m, from Chrono's tire file) or the ground's height in the file's frame (--ground-z)".into(),
                )
                .into());
            }
            let sus = hardpoints::chrono::read(&file, &text)?;
            let d = format!(
                "a Project Chrono DoubleWishbone suspension{}; Chrono's suspension frame x-forward,y-left,z-up (ISO 8855), its origin the suspension's reference; lengths in m",
                if sus.name.is_empty() {
                    String::new()
                } else {
                    format!(" \"{}\"", sus.name.replace(['"', '\\'], ""))
                }
            );
            let table = sus.table.clone();
            chrono = Some((
                sus,
                super::import_chrono::ChronoOptions {
                    body_mass_kg: c.body_mass_kg,
                    wheel_mass_kg: c.wheel_mass_kg,
                },
            ));
            (table, Frame::ISO, Units::M, d)
        }
    };
    let ground = match &common.ground_z {
        Some(z) => {
            Ground::AtSourceZ(parse_length(z, units).map_err(|p| option_error("--ground-z", p))?)
        }
        None => Ground::FromTire,
    };
    for (flag, v) in [
        ("--tire-radius-m", common.tire_radius_m),
        ("--tire-width-m", common.tire_width_m),
    ] {
        if let Some(v) = v
            && !(v.is_finite() && v > 0.0)
        {
            return Err(option_error(flag, format!("must be > 0, got {v}")).into());
        }
    }
    let mut imported = hardpoints::convert(
        &table,
        &Conversion {
            frame,
            units,
            ground,
            tire_radius_m: common.tire_radius_m,
            tire_width_m: common.tire_width_m,
        },
    )?;
    let centres = chrono
        .as_ref()
        .map(|_| super::import_chrono::take_centres(&mut imported));
    let missing = hardpoints::missing(&imported);
    if !missing.is_empty()
        && (!common.fill_missing || missing.iter().any(|m| m.suggestion.is_none()))
    {
        bail!("{}", missing_message(&file, &missing, common.fill_missing));
    }
    let command = std::iter::once("wishbone".to_string())
        .chain(
            std::env::args()
                .skip(1)
                .map(|a| if a.contains(' ') { format!("'{a}'") } else { a }),
        )
        .collect::<Vec<_>>()
        .join(" ");
    let text = scene_writer::write(
        &imported,
        &missing,
        &Provenance {
            command,
            description,
        },
        PASSENGER_CAR_STARTER,
    );
    let name = common
        .out
        .as_ref()
        .map_or("<stdout>".to_string(), |p| p.display().to_string());
    let text = match (&chrono, centres) {
        (Some((sus, options)), Some(centres)) => {
            for n in &sus.notes {
                eprintln!("note: {file}: {n}");
            }
            for w in &sus.warnings {
                eprintln!("warning: {file}: {w}");
            }
            super::import_chrono::finish(&text, &file, sus, &imported, centres, *options, |t| {
                scene::load::parse(&name, t, &[]).map_err(|e| {
                    anyhow::anyhow!(
                        "{file}: the imported scene does not load, so nothing was written: {e}"
                    )
                })
            })?
        }
        _ => text,
    };
    // the scene must load as every command loads it
    let loaded = scene::load::parse(&name, &text, &[]).map_err(|e| {
        anyhow::anyhow!(
            "{file}: the imported scene does not load, so nothing was written: {e}\n(the points are read as {}, lengths in {}; check the frame, the unit and the point names)",
            match kind {
                "adams" => "Adams' frame x-rearward,y-right,z-up".to_string(),
                "chrono" => "Chrono's suspension frame x-forward,y-left,z-up".to_string(),
                _ => format!("--frame {}", frame.name()),
            },
            units.name()
        )
    })?;
    for w in &imported.warnings {
        eprintln!("warning: {w}");
    }
    for n in &imported.notes {
        eprintln!("note: {file}: {n}");
    }
    for m in &missing {
        eprintln!(
            "note: {file}: {}_m is SUGGESTED (not in the file): {}",
            m.stem, m.why
        );
    }
    for w in scene::sanity::warnings(&loaded) {
        eprintln!("warning: {name}: {w}");
    }
    match &common.out {
        Some(path) => {
            let mut f = AtomicFile::create(path)?;
            f.writer().write_all(text.as_bytes())?;
            f.commit()?;
            eprintln!(
                "wrote {}: {} points from {file}; the other sections are the starter scene's. Try `wishbone kinematics {}`",
                path.display(),
                imported.points.len() + missing.len(),
                path.display()
            );
        }
        None => {
            let mut out = std::io::stdout().lock();
            out.write_all(text.as_bytes())
                .context("cannot write the scene to stdout")?;
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// The refusal: each missing key with its suggestion.
fn missing_message(file: &str, missing: &[Missing], fill: bool) -> String {
    let mut s = format!(
        "{file}: the scene needs {} point{} the file lacks; nothing was written:",
        missing.len(),
        if missing.len() == 1 { "" } else { "s" }
    );
    for m in missing {
        s.push_str(&format!(
            "\n  hardpoints.{}_m: missing; {}{}",
            m.stem,
            if m.suggestion.is_some() {
                "suggested: "
            } else {
                "no suggestion: "
            },
            m.why
        ));
    }
    if fill {
        s.push_str(
            "\n--fill-missing cannot fill the points without a suggestion: add them to the file",
        );
    } else {
        s.push_str("\nadd them to the file, or pass --fill-missing to write the suggestions, each marked `# SUGGESTED`");
    }
    s
}
