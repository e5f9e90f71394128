//! The command line: one subcommand per job, each in its own file. Every
//! command reads a scene (the embedded thesis scene by default) with
//! `--set dotted.key=value` overrides, and prints a table or, with `--json`,
//! the JSON documented in README.md.

mod json;
mod loads;
mod modes;
mod output;
#[cfg(feature = "viz")]
mod run;
mod scene_args;
mod simulate;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

pub use scene_args::SceneArgs;

/// Quarter-car double wishbone suspension: loads, modes, road response, live 3-D view.
#[derive(Debug, Parser)]
#[command(name = "wishbone", version, about, long_about = None, after_help = EXAMPLES)]
pub struct Cli {
    /// The job; `run` when left out (with the `viz` feature).
    #[command(subcommand)]
    command: Option<Command>,
}

const EXAMPLES: &str = "Examples:\n  wishbone modes                      # natural frequencies of the thesis scene\n  wishbone loads --json               # vehicle loads and link forces as JSON\n  wishbone modes scenes/reference/cantilever.toml --set elements.0.divisions=8";

#[derive(Debug, Subcommand)]
enum Command {
    /// Vehicle loads, joint forces and link axial forces (thesis Ch. 2, §4.1).
    #[command(after_help = "Example:\n  wishbone loads --json\n  wishbone loads --set vehicle.speeds_kmh=[60,90,120]")]
    Loads(loads::LoadsArgs),
    /// Natural frequencies and mode shapes of every model (thesis §3.5.1, Ch. 4).
    #[command(after_help = "Example:\n  wishbone modes\n  wishbone modes --json --set links.elements_per_arm=8")]
    Modes(modes::ModesArgs),
    /// Time response to the scene's road: body, wheel, suspension, tire (thesis §3.5.2, §4.2.2).
    #[command(after_help = "Example:\n  wishbone simulate --json\n  wishbone simulate --model rigid --speed-kmh 80 --csv rigid80.csv\n  wishbone simulate --integrator rk45 --model rigid --duration-s 2")]
    Simulate(simulate::SimulateArgs),
    /// The main job: simulate every model and stream 3-D, modes and plots to Rerun.
    #[cfg(feature = "viz")]
    #[command(after_help = "Example:\n  wishbone run --save wishbone.rrd && rerun wishbone.rrd\n  wishbone run --connect rerun+http://127.0.0.1:9876/proxy --realtime")]
    Run(run::RunArgs),
}

/// Parses the command line and runs the command.
pub fn main() -> anyhow::Result<ExitCode> {
    let cli = Cli::parse();
    match cli.command {
        Some(Command::Loads(args)) => loads::run(&args),
        Some(Command::Modes(args)) => modes::run(&args),
        Some(Command::Simulate(args)) => simulate::run(&args),
        #[cfg(feature = "viz")]
        Some(Command::Run(args)) => run::run(&args),
        #[cfg(feature = "viz")]
        None => run::run(&run::RunArgs::defaults()),
        #[cfg(not(feature = "viz"))]
        None => {
            use clap::CommandFactory;
            Cli::command().print_help()?;
            Ok(ExitCode::from(2))
        }
    }
}
