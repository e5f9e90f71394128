//! `wishbone init [--template passenger-car|thesis] FILE`: writes a
//! commented starter scene. `passenger-car` is
//! `scenes/starter/passenger_car.toml` (one front corner of a 1500 kg car,
//! every key with its unit, meaning and typical range); `thesis` is the
//! embedded `scenes/thesis.toml` (every key cited to the thesis). An
//! existing file is left alone unless `--force`.

use super::output::AtomicFile;
use crate::scene::THESIS_SCENE;
use clap::{Args, ValueEnum};
use std::path::PathBuf;
use std::process::ExitCode;

/// The passenger-car starter scene.
pub const PASSENGER_CAR_SCENE: &str = crate::scene::load::PASSENGER_CAR_STARTER;

/// Which starter scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Template {
    /// One front corner of a 1500 kg passenger car: ride ≈ 1.2 Hz, wheel hop ≈ 12 Hz.
    PassengerCar,
    /// The thesis' quarter car (the embedded default scene).
    Thesis,
}

/// Arguments of `wishbone init`.
#[derive(Debug, Args)]
pub struct InitArgs {
    /// The scene to write.
    #[arg(value_name = "FILE")]
    file: PathBuf,
    /// Which starter scene.
    #[arg(long, value_enum, default_value_t = Template::PassengerCar)]
    template: Template,
    /// Overwrite FILE if it exists.
    #[arg(long)]
    force: bool,
}

/// Runs the command.
pub fn run(args: &InitArgs) -> anyhow::Result<ExitCode> {
    let path = &args.file;
    anyhow::ensure!(
        args.force || !path.exists(),
        "{}: exists already; choose another name or pass --force to overwrite it",
        path.display()
    );
    let text = match args.template {
        Template::PassengerCar => PASSENGER_CAR_SCENE,
        Template::Thesis => THESIS_SCENE,
    };
    let mut file = AtomicFile::create(path)?;
    file.writer().write_all(text.as_bytes())?;
    file.commit()?;
    eprintln!(
        "wrote {} ({} scene; keys are explained in it and in scenes/README.md): try `wishbone modes {}`",
        path.display(),
        match args.template {
            Template::PassengerCar => "passenger-car starter",
            Template::Thesis => "thesis",
        },
        path.display()
    );
    Ok(ExitCode::SUCCESS)
}
