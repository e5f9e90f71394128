//! Optimisation toward kinematic targets (`wishbone optimize`,
//! docs/optimize.md): scene keys set free within bounds, others linked to
//! them, moved by Nelder–Mead until the corner's exact kinematics meet
//! targets such as a camber gain, zero bump steer over a travel range or a
//! roll-centre height, or come as close as the bounds allow. The solution
//! is the exact one of [`crate::kinematics`]; nothing here computes geometry.
//!
//! | module | concept |
//! |---|---|
//! | [`metric`] | the metrics a target can name, where they are read, read off the exact solution |
//! | [`target`] | `--target METRIC[@AT]=VALUE[±TOL]`, `--weight` |
//! | [`free`] | `--free KEY=MIN:MAX` checked against the scene |
//! | [`objective`] | the problem: variant scene, readings, weighted cost, penalty |
//! | [`solve`] | bounded Nelder–Mead with restarts (argmin), active bounds |
//! | [`write`](mod@write) | the optimised scene: the original text with the changed values |
//!
//! `--link` is [`crate::sweep::link`], shared with `wishbone sweep`.

pub mod free;
pub mod metric;
pub mod objective;
pub mod solve;
pub mod target;
pub mod write;

pub use objective::Problem;
pub use solve::{Outcome, Settings, optimize};

/// The metric catalogue as `--help` shows it: name, unit, where it is
/// read and its default tolerance.
pub fn metrics_help() -> String {
    let mut s = String::from(
        "Metrics (METRIC[@AT]; no @ reads the design position; @25mm a bump travel, or the rack travel of a steer metric; @2deg a body roll; @-25:25mm a range, its RMS residual over 11 points):\n",
    );
    for m in &metric::METRICS {
        let mut places = Vec::new();
        if m.design {
            places.push("design");
        }
        if m.bump {
            places.push("@mm bump");
        }
        if m.roll {
            places.push("@deg roll");
        }
        if m.steer {
            places.push("@mm rack");
        }
        s.push_str(&format!(
            "  {:<26} {:<4} {:<28} default TOL {}\n",
            m.name,
            m.unit,
            places.join(", "),
            m.tolerance
        ));
    }
    s.push_str("\nSigns as `wishbone kinematics --help`. Reference: docs/optimize.md.");
    s
}
