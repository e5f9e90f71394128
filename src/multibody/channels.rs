//! The time response's columns under issue 18's names, in one order, and
//! their peaks and RMS (for `simulate --json`): body and wheel-centre
//! displacements from the static equilibrium, the tyre force less its
//! static load, the spring, damper and stop forces along their lines,
//! camber, toe, half-track change, the joint forces
//! `joint_force_<joint>_<x|y|z>_n` (ball joints: the arm on the upright;
//! pivots: the body on the arm, vehicle frame; docs/multibody.md §5) and
//! `tierod_force_n` (tension +).

use super::simulate::Sample;

/// The joints, in column order.
pub const JOINTS: [&str; 6] = [
    "lca_outer",
    "uca_outer",
    "lca_front",
    "lca_rear",
    "uca_front",
    "uca_rear",
];

const SCALARS: [&str; 9] = [
    "body_displacement_m",
    "wheel_displacement_m",
    "tire_force_n",
    "spring_force_n",
    "damper_force_n",
    "stop_force_n",
    "camber_deg",
    "toe_deg",
    "half_track_change_m",
];

/// The column names, in the order of [`values`].
pub fn names() -> Vec<String> {
    let mut n: Vec<String> = SCALARS.iter().map(|s| s.to_string()).collect();
    for j in JOINTS {
        for axis in ["x", "y", "z"] {
            n.push(format!("joint_force_{j}_{axis}_n"));
        }
    }
    n.push("tierod_force_n".into());
    n
}

/// One sample's values, in the order of [`names`].
pub fn values(s: &Sample) -> Vec<f64> {
    let mut v = vec![
        s.body_displacement_m,
        s.wheel_displacement_m,
        s.tire_force_n,
        s.spring_force_n,
        s.damper_force_n,
        s.stop_force_n,
        s.camber_deg,
        s.toe_deg,
        s.half_track_change_m,
    ];
    let j = &s.joints;
    for f in [
        j.lca_outer_n,
        j.uca_outer_n,
        j.lca_front_n,
        j.lca_rear_n,
        j.uca_front_n,
        j.uca_rear_n,
    ] {
        v.extend(f.iter());
    }
    v.push(j.tierod_n);
    v
}

/// One column's extremes and RMS over a run.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelSummary {
    /// The column name.
    pub name: String,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// Largest magnitude.
    pub peak: f64,
    /// Root mean square over the samples.
    pub rms: f64,
}

/// Peaks and RMS of every column over `samples` (empty input: no rows).
pub fn summarize(samples: &[Sample]) -> Vec<ChannelSummary> {
    if samples.is_empty() {
        return Vec::new();
    }
    let rows: Vec<Vec<f64>> = samples.iter().map(values).collect();
    names()
        .into_iter()
        .enumerate()
        .map(|(i, name)| {
            let col = rows.iter().map(|r| r[i]);
            let (min, max) = col
                .clone()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v), b.max(v))
                });
            let rms = (col.map(|v| v * v).sum::<f64>() / rows.len() as f64).sqrt();
            ChannelSummary {
                name,
                min,
                max,
                peak: min.abs().max(max.abs()),
                rms,
            }
        })
        .collect()
}
