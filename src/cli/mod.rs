//! The command line: one subcommand per job, each in its own file. Every
//! command reads a scene (the embedded thesis scene by default) with
//! `--set dotted.key=value` overrides, and prints a table or, with `--json`,
//! the JSON documented in README.md.

mod analysis_args;
mod animate;
mod comfort;
mod export;
mod figures;
mod frf;
mod import;
mod import_chrono;
mod init;
mod interrupted;
mod json;
mod json_multibody;
mod json_roll;
mod kinematics;
mod kinematics_actuation;
mod load_sweep;
mod loads;
mod merge;
mod modes;
mod optimize;
mod output;
mod partial;
#[cfg(feature = "viz")]
mod run;
mod scene_args;
mod simulate;
mod simulate_multibody;
mod simulate_ride;
#[cfg(feature = "viz")]
mod sinks;
#[cfg(feature = "viz")]
mod snapshot;
mod speed_map;
mod steady;
mod sweep;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

pub use interrupted::Interrupted;
pub use scene_args::SceneArgs;

/// Quarter-car double wishbone suspension: loads, modes, road response, live 3-D view.
#[derive(Debug, Parser)]
#[command(name = "wishbone", version, about, long_about = None, after_help = EXAMPLES)]
pub struct Cli {
    /// The job; `run` when left out (with the `viz` feature).
    #[command(subcommand)]
    command: Option<Command>,
}

const EXAMPLES: &str = "Examples:\n  wishbone modes                      # natural frequencies of the thesis scene\n  wishbone loads --json               # vehicle loads and link forces as JSON\n  wishbone modes scenes/reference/cantilever.toml --set elements.0.divisions=8\n  wishbone frf --json                 # frequency response and damping curve\n  wishbone load-sweep                 # load factors to buckling per load case\n  wishbone init my_car.toml           # a commented starter scene to edit\n  wishbone import adams front.sub --out front.toml  # a scene from Adams/Car hardpoints\n\nScene keys: scenes/README.md (every key, unit, default and constraint).";

#[derive(Debug, Subcommand)]
enum Command {
    /// Vehicle loads, joint forces and link axial forces (thesis Ch. 2, §4.1).
    #[command(
        after_help = "Example:\n  wishbone loads --json\n  wishbone loads --set vehicle.speeds_kmh=[60,90,120]"
    )]
    Loads(loads::LoadsArgs),
    /// Natural frequencies and mode shapes of every model (thesis §3.5.1, Ch. 4).
    #[command(
        after_help = "Example:\n  wishbone modes\n  wishbone modes --json --set links.elements_per_arm=8"
    )]
    Modes(modes::ModesArgs),
    /// Time response to the scene's road: body, wheel, suspension, tire (thesis §3.5.2, §4.2.2).
    #[command(
        after_help = "Example:\n  wishbone simulate --json\n  wishbone simulate --model rigid --speed-kmh 80 --csv rigid80.csv\n  wishbone simulate --integrator rk45 --model rigid --duration-s 2"
    )]
    Simulate(simulate::SimulateArgs),
    /// The main job: simulate every model and stream 3-D, modes and plots to Rerun.
    #[cfg(feature = "viz")]
    #[command(
        after_help = "Example:\n  wishbone run --save wishbone.rrd && rerun wishbone.rrd\n  wishbone run --connect rerun+http://127.0.0.1:9876/proxy --realtime"
    )]
    Run(run::RunArgs),
    /// One PNG per tab of the recording, taken by the real Rerun viewer (headless under xvfb-run).
    #[cfg(feature = "viz")]
    #[command(
        after_help = "Example:\n  wishbone snapshot --out shots\n  wishbone snapshot scenes/passenger_car.toml --tab modes --tab kinematics --out shots --size 1280x720"
    )]
    Snapshot(snapshot::SnapshotArgs),
    /// Frequency response per unit road amplitude, natural frequencies marked, and the Rayleigh ξ(ω) curve (eqs 3.37, 3.40).
    #[command(
        after_help = "Example:\n  wishbone frf --json --model rigid\n  wishbone frf --f-min-hz 0.5 --f-max-hz 50 --points 800 --csv frf.csv"
    )]
    Frf(frf::FrfArgs),
    /// Steady-state amplitudes versus speed on the sine road, with the speed that excites each mode (eq 3.34).
    #[command(
        name = "speed-map",
        after_help = "Example:\n  wishbone speed-map --json\n  wishbone speed-map --min-kmh 20 --max-kmh 160 --points 141 --csv map.csv\n  wishbone speed-map --speed-kmh 80 --speed-kmh 120 --model fe_loaded"
    )]
    SpeedMap(speed_map::SpeedMapArgs),
    /// Natural frequencies of the FE model as each load case grows to linear buckling; λ_cr and each link's P/P_cr.
    #[command(
        name = "load-sweep",
        after_help = "Example:\n  wishbone load-sweep\n  wishbone load-sweep --json --case combined --points 100\n  wishbone load-sweep scenes/reference/column.toml --json"
    )]
    LoadSweep(load_sweep::LoadSweepArgs),
    /// Ride comfort on an ISO 8608 road: W_k-weighted RMS body acceleration a_w and its ISO 2631-1 comfort band.
    #[command(
        after_help = "Example:\n  wishbone comfort --class C --speed-kmh 80\n  wishbone comfort --json --class D --speed-kmh 120 --model fe_loaded"
    )]
    Comfort(comfort::ComfortArgs),
    /// Design study: a grid or Latin hypercube over scene keys, metrics per variant, sharded, Pareto front.
    #[command(
        after_help = "Example:\n  wishbone sweep --vary quarter_car.spring_rate_n_per_m=2e5:5e5:4 --vary damping.ratio=0.1:0.4:4 --out sweep.csv\n  wishbone sweep --vary quarter_car.spring_rate_n_per_m=2e5:5e5 --lhs 1000 --seed 1 --shard 0/4 --out part0.parquet"
    )]
    Sweep(sweep::SweepArgs),
    /// Join the shard files of one sweep, every variant exactly once.
    #[command(after_help = "Example:\n  wishbone merge sweep.parquet part0.parquet part1.parquet")]
    Merge(merge::MergeArgs),
    /// Exact 3-D kinematics of the corner against bump, roll and rack travel: camber, toe, caster, KPI, scrub, trail, roll centre, anti-dive, motion ratios, wheel rate.
    #[command(
        after_help = "Example:\n  wishbone kinematics\n  wishbone kinematics scenes/passenger_car.toml --json --bump-mm -60:60 --points 25\n  wishbone kinematics --csv kinematics.csv\n\nSigns (SAE J670 / ISO 8855, left wheel): bump +up; camber − top inboard; toe + toe-in; caster + top rearward; KPI + top inboard; scrub + axis inboard of the contact patch at the ground; trail + ahead; roll + left side up; rack + toward the left; steer + left turn. Full list: --help."
    )]
    Kinematics(kinematics::KinematicsArgs),
    /// Move scene keys within bounds until the exact kinematics meet targets: camber gain, bump steer, toe over a travel range, roll centre, motion ratio, anti-dive, Ackermann …; writes the optimised scene.
    #[command(
        after_help = "Example:\n  wishbone optimize scenes/passenger_car.toml --target bump_steer_deg_per_m=0 --free hardpoints.tierod_inner_m.2=0.17:0.21\n  wishbone optimize scenes/passenger_car.toml --target camber_gain_deg_per_m=-25 --target toe_deg@-25:25mm=0 --free hardpoints.uca_front_m.2=0.46:0.52 --link hardpoints.uca_rear_m.2=hardpoints.uca_front_m.2 --free hardpoints.tierod_inner_m.2=0.17:0.21 --out tuned.toml\n\nThe metrics, where they are read and their default tolerances: --help. docs/optimize.md."
    )]
    Optimize(optimize::OptimizeArgs),
    /// Publication figures (SVG/PNG) without the viewer: Figs 4.1–4.4, Bode, mode shapes, load sweep, speed map, damping, comfort.
    #[command(
        after_help = "Example:\n  wishbone figures --out figures\n  wishbone figures --format both --only bode --only mode_sheet\n  wishbone figures --style slide --format png --out slides\n  wishbone figures --only list"
    )]
    Figures(figures::FiguresArgs),
    /// A looping GIF or MP4 of a mode or a time response, rendered on the CPU.
    #[command(
        after_help = "Example:\n  wishbone animate --mode fe:1 --out fe1.gif\n  wishbone animate --response rigid:80 --out rigid80.mp4 --view iso"
    )]
    Animate(animate::AnimateArgs),
    /// Write a commented starter scene (units, meaning and typical range of every key).
    #[command(
        after_help = "Example:\n  wishbone init my_car.toml\n  wishbone init --template thesis thesis_copy.toml\n\nEvery key is documented in scenes/README.md."
    )]
    Init(init::InitArgs),
    /// A scene from another tool's hardpoints: an Adams/Car subsystem (.sub) or a name,x,y,z table, converted to ISO 8855 metres.
    #[command(
        after_help = "Example:\n  wishbone import adams front.sub --out front.toml\n  wishbone import csv points.csv --frame x-rearward,y-right,z-up --units mm --ground-z -105 --out car.toml\n\nThe frame, units, ground and missing points: docs/hardpoints.md."
    )]
    Import(import::ImportArgs),
    /// The scene's hardpoints for another tool: an Adams/Car subsystem (.sub, x rearward, y right, mm) or a name,x,y,z table.
    #[command(
        after_help = "Example:\n  wishbone export adams scenes/passenger_car.toml --out front.sub\n  wishbone export csv scenes/passenger_car.toml --frame x-rearward,y-right,z-up --units mm --out points.csv"
    )]
    Export(export::ExportArgs),
}

/// Parses the command line and runs the command.
pub fn main() -> anyhow::Result<ExitCode> {
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    let cli = match Cli::try_parse_from(&args) {
        Ok(cli) => cli,
        Err(e) => {
            // `--set key -20000`: clap sees `-20000` as an unknown flag
            if let Some(hint) = scene_args::spaced_set_hint(&e, &args) {
                let _ = e.print();
                eprintln!("\n  hint: {hint}");
                return Ok(ExitCode::from(2));
            }
            e.exit()
        }
    };
    let code = dispatch(cli).map_err(|mut e| {
        // a scene problem found after loading (e.g. by the modal solve) is
        // attributed to the `--set` that changed its key, like one found
        // while loading
        if let Some(se) = e.downcast_mut::<crate::scene::SceneError>() {
            scene_args::attribute(se, &scene_args::command_line_sets(), &[]);
        }
        e
    })?;
    scene_args::print_warnings();
    Ok(code)
}

fn dispatch(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Some(Command::Loads(args)) => loads::run(&args),
        Some(Command::Modes(args)) => modes::run(&args),
        Some(Command::Simulate(args)) => simulate::run(&args),
        Some(Command::Frf(args)) => frf::run(&args),
        Some(Command::SpeedMap(args)) => speed_map::run(&args),
        Some(Command::LoadSweep(args)) => load_sweep::run(&args),
        Some(Command::Comfort(args)) => comfort::run(&args),
        Some(Command::Sweep(args)) => sweep::run(&args),
        Some(Command::Merge(args)) => merge::run(&args),
        Some(Command::Kinematics(args)) => kinematics::run(&args),
        Some(Command::Optimize(args)) => optimize::run(&args),
        Some(Command::Figures(args)) => figures::run(&args),
        Some(Command::Animate(args)) => animate::run(&args),
        Some(Command::Init(args)) => init::run(&args),
        Some(Command::Import(args)) => import::run(&args),
        Some(Command::Export(args)) => export::run(&args),
        #[cfg(feature = "viz")]
        Some(Command::Run(args)) => run::run(&args),
        #[cfg(feature = "viz")]
        Some(Command::Snapshot(args)) => snapshot::run(&args),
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
