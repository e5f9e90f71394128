//! The metrics a target can name, and where they are read: at the design
//! position, at one point of the bump, roll or steer sweep, or over a range
//! of it. Every value comes from the exact kinematics the `kinematics`
//! command prints ([`crate::kinematics::scene::design_metrics`],
//! [`crate::kinematics::curves`]), under the same name as its JSON key.

use crate::kinematics::curves::{self, BumpPoint, RollPoint, SteerPoint};
use crate::kinematics::scene::{context, design_metrics};
use crate::scene::WishboneScene;

/// A sweep a metric can be read along.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sweep {
    /// Wheel travel, m, bump positive (`@25mm`).
    Bump,
    /// Body roll, rad, left side up positive (`@2deg`).
    Roll,
    /// Rack travel, m, toward the left positive (`@30mm` of a steer metric).
    Steer,
}

impl Sweep {
    /// The word for messages.
    pub fn noun(self) -> &'static str {
        match self {
            Sweep::Bump => "bump travel",
            Sweep::Roll => "body roll",
            Sweep::Steer => "rack travel",
        }
    }

    /// The sweep parameter in its display unit (mm or degrees).
    pub fn display(self, v: f64) -> f64 {
        match self {
            Sweep::Roll => v.to_degrees(),
            _ => v * 1e3,
        }
    }

    /// The display unit.
    pub fn unit(self) -> &'static str {
        match self {
            Sweep::Roll => "deg",
            _ => "mm",
        }
    }
}

/// Points of a range target, evenly spaced, both ends included.
pub const RANGE_POINTS: usize = 11;

/// Where a metric is read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum At {
    /// The design position (no `@`).
    Design,
    /// One point of a sweep, in SI (m or rad).
    Point(Sweep, f64),
    /// [`RANGE_POINTS`] points over `[from, to]` of a sweep, SI.
    Range(Sweep, f64, f64),
}

impl At {
    /// The sweep parameter values this location reads.
    pub fn values(&self) -> Vec<f64> {
        match *self {
            At::Design => vec![],
            At::Point(_, v) => vec![v],
            At::Range(_, a, b) => (0..RANGE_POINTS)
                .map(|i| a + (b - a) * i as f64 / (RANGE_POINTS - 1) as f64)
                .collect(),
        }
    }

    /// The sweep, if any.
    pub fn sweep(&self) -> Option<Sweep> {
        match *self {
            At::Design => None,
            At::Point(s, _) | At::Range(s, _, _) => Some(s),
        }
    }
}

/// One metric of the catalogue.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MetricInfo {
    /// Its name (the `kinematics --json` key).
    pub name: &'static str,
    /// Its unit.
    pub unit: &'static str,
    /// The tolerance a target gets when it gives none.
    pub tolerance: f64,
    /// Readable at design.
    pub design: bool,
    /// Readable along the bump sweep.
    pub bump: bool,
    /// Readable along the roll sweep.
    pub roll: bool,
    /// Readable along the steer sweep.
    pub steer: bool,
}

const fn m(
    name: &'static str,
    unit: &'static str,
    tolerance: f64,
    [design, bump, roll, steer]: [bool; 4],
) -> MetricInfo {
    MetricInfo {
        name,
        unit,
        tolerance,
        design,
        bump,
        roll,
        steer,
    }
}

const D: [bool; 4] = [true, false, false, false];
const DB: [bool; 4] = [true, true, false, false];
const DBR: [bool; 4] = [true, true, true, false];
const B: [bool; 4] = [false, true, false, false];
const R: [bool; 4] = [false, false, true, false];
const S: [bool; 4] = [false, false, false, true];

/// Every metric a target can name (docs/optimize.md lists them).
pub const METRICS: [MetricInfo; 25] = [
    m("camber_gain_deg_per_m", "°/m", 0.1, D),
    m("bump_steer_deg_per_m", "°/m", 0.1, D),
    m("roll_camber_deg_per_deg", "°/°", 0.005, D),
    m("roll_centre_height_m", "m", 0.001, DBR),
    m("spring_motion_ratio", "m/m", 0.001, DB),
    m("damper_motion_ratio", "m/m", 0.001, DB),
    m("wheel_rate_n_per_m", "N/m", 100.0, DB),
    m("ride_rate_n_per_m", "N/m", 100.0, D),
    m("ride_frequency_hz", "Hz", 0.01, D),
    m("camber_deg", "°", 0.01, DBR),
    m("toe_deg", "°", 0.01, DBR),
    m("caster_deg", "°", 0.01, DB),
    m("kingpin_deg", "°", 0.01, DB),
    m("scrub_radius_m", "m", 0.0005, DB),
    m("mechanical_trail_m", "m", 0.0005, DB),
    m("anti_dive_percent", "%", 0.5, DB),
    m("fv_swing_arm_m", "m", 0.01, DB),
    m("half_track_change_m", "m", 0.0005, B),
    m("wheel_recession_m", "m", 0.0005, B),
    m("camber_right_deg", "°", 0.01, R),
    m("toe_right_deg", "°", 0.01, R),
    m("roll_centre_y_m", "m", 0.001, R),
    m("ackermann_percent", "%", 0.5, S),
    m("steer_left_deg", "°", 0.01, S),
    m("steer_right_deg", "°", 0.01, S),
];

/// The metric named `name`.
pub fn find(name: &str) -> Option<&'static MetricInfo> {
    METRICS.iter().find(|m| m.name == name)
}

impl MetricInfo {
    /// Whether the metric can be read along `sweep`.
    pub fn along(&self, sweep: Sweep) -> bool {
        match sweep {
            Sweep::Bump => self.bump,
            Sweep::Roll => self.roll,
            Sweep::Steer => self.steer,
        }
    }

    /// Where it can be read, for messages: `at design, @MM (bump)`.
    pub fn places(&self) -> String {
        let mut p = Vec::new();
        if self.design {
            p.push("at design (no @)");
        }
        if self.bump {
            p.push("@MMmm of bump travel");
        }
        if self.roll {
            p.push("@DEGdeg of body roll");
        }
        if self.steer {
            p.push("@MMmm of rack travel");
        }
        p.join(", ")
    }
}

/// Where a reading was asked: its metric and location.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ask {
    /// The metric.
    pub metric: &'static MetricInfo,
    /// Where.
    pub at: At,
}

/// The values of every `asks[i]` on scene `s`: one value for a point or the
/// design, [`RANGE_POINTS`] for a range. A pose the linkage cannot reach is
/// an error saying which and why.
pub fn read(s: &WishboneScene, asks: &[Ask]) -> Result<Vec<Vec<f64>>, String> {
    let ctx = context(s);
    let wanted = |sweep: Sweep| -> Vec<f64> {
        let mut v: Vec<f64> = asks
            .iter()
            .filter(|a| a.at.sweep() == Some(sweep))
            .flat_map(|a| a.at.values())
            .collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    };
    let reach = |sweep: Sweep, e: crate::kinematics::sweep::ReachError| {
        format!(
            "the linkage cannot reach {:+.1} {} of {} (solved up to {:+.2}): {}",
            sweep.display(e.target),
            sweep.unit(),
            sweep.noun(),
            sweep.display(e.reached),
            e.reason
        )
    };
    let (bump_at, roll_at, steer_at) = (
        wanted(Sweep::Bump),
        wanted(Sweep::Roll),
        wanted(Sweep::Steer),
    );
    let bump = if bump_at.is_empty() {
        vec![]
    } else {
        curves::bump(&s.corner, &ctx, &bump_at).map_err(|e| reach(Sweep::Bump, e))?
    };
    let roll = if roll_at.is_empty() {
        vec![]
    } else {
        curves::roll(&s.corner, &roll_at).map_err(|e| reach(Sweep::Roll, e))?
    };
    let steer = if steer_at.is_empty() {
        vec![]
    } else {
        curves::steer(&s.corner, &ctx, &steer_at).map_err(|e| reach(Sweep::Steer, e))?
    };
    let index = |grid: &[f64], v: f64| {
        grid.binary_search_by(|g| g.total_cmp(&v))
            .expect("every asked value is on its grid")
    };
    let needs_design = asks.iter().any(|a| a.at == At::Design);
    let design = needs_design.then(|| design_metrics(s));
    Ok(asks
        .iter()
        .map(|a| {
            let name = a.metric.name;
            match a.at {
                At::Design => vec![design_value(
                    name,
                    s,
                    design.as_ref().expect("computed when asked"),
                )],
                At::Point(sweep, _) | At::Range(sweep, _, _) => {
                    a.at.values()
                        .into_iter()
                        .map(|v| match sweep {
                            Sweep::Bump => bump_value(name, &bump[index(&bump_at, v)]),
                            Sweep::Roll => roll_value(name, &roll[index(&roll_at, v)]),
                            Sweep::Steer => steer_value(name, &steer[index(&steer_at, v)]),
                        })
                        .collect()
                }
            }
        })
        .collect())
}

fn none(v: Option<f64>) -> f64 {
    v.unwrap_or(f64::NAN)
}

fn design_value(name: &str, s: &WishboneScene, d: &crate::kinematics::scene::DesignMetrics) -> f64 {
    match name {
        "camber_gain_deg_per_m" => d.camber_gain_deg_per_m,
        "bump_steer_deg_per_m" => d.bump_steer_deg_per_m,
        "roll_camber_deg_per_deg" => d.roll_camber_deg_per_deg,
        "roll_centre_height_m" => d.roll_centre_height_m,
        "spring_motion_ratio" => d.spring_motion_ratio,
        "damper_motion_ratio" => d.damper_motion_ratio,
        "wheel_rate_n_per_m" => d.wheel_rate_n_per_m,
        "ride_rate_n_per_m" => d.ride_rate_n_per_m,
        "ride_frequency_hz" => d.ride_frequency_hz,
        "camber_deg" => d.camber_deg,
        "toe_deg" => d.toe_deg,
        "caster_deg" => d.caster_deg,
        "kingpin_deg" => d.kingpin_deg,
        "scrub_radius_m" => d.scrub_radius_m,
        "mechanical_trail_m" => d.mechanical_trail_m,
        "anti_dive_percent" => d.anti_dive_percent,
        "fv_swing_arm_m" => s.kinematics.metrics.swing_arm_m(),
        other => unreachable!("`{other}` is not a design metric"),
    }
}

fn bump_value(name: &str, p: &BumpPoint) -> f64 {
    let m = &p.metrics;
    match name {
        "roll_centre_height_m" => none(m.roll_centre_height_m()),
        "spring_motion_ratio" => p.spring_motion_ratio,
        "damper_motion_ratio" => p.damper_motion_ratio,
        "wheel_rate_n_per_m" => p.wheel_rate_n_per_m,
        "camber_deg" => m.camber_rad.to_degrees(),
        "toe_deg" => m.toe_rad.to_degrees(),
        "caster_deg" => m.caster_rad.to_degrees(),
        "kingpin_deg" => m.kingpin_rad.to_degrees(),
        "scrub_radius_m" => m.scrub_radius_m,
        "mechanical_trail_m" => m.mechanical_trail_m,
        "anti_dive_percent" => p.anti_dive_percent,
        "fv_swing_arm_m" => m.swing_arm_m(),
        "half_track_change_m" => p.half_track_change_m,
        "wheel_recession_m" => p.wheel_recession_m,
        other => unreachable!("`{other}` is not a bump metric"),
    }
}

fn roll_value(name: &str, p: &RollPoint) -> f64 {
    match name {
        "roll_centre_height_m" => none(p.roll_centre.map(|c| c[1])),
        "roll_centre_y_m" => none(p.roll_centre.map(|c| c[0])),
        "camber_deg" => p.left.camber_rad.to_degrees(),
        "toe_deg" => p.left.toe_rad.to_degrees(),
        "camber_right_deg" => p.right.camber_rad.to_degrees(),
        "toe_right_deg" => p.right.toe_rad.to_degrees(),
        other => unreachable!("`{other}` is not a roll metric"),
    }
}

fn steer_value(name: &str, p: &SteerPoint) -> f64 {
    match name {
        "ackermann_percent" => p.ackermann_percent,
        "steer_left_deg" => p.steer_left_rad.to_degrees(),
        "steer_right_deg" => p.steer_right_rad.to_degrees(),
        other => unreachable!("`{other}` is not a steer metric"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_metric_reads_where_the_catalogue_says() {
        // each name is known to the reader of every place it is listed at
        // (the reader panics on a name it does not know)
        let scene = crate::scene::load::parse(
            "passenger_car",
            include_str!("../../scenes/passenger_car.toml"),
            &[],
        )
        .unwrap();
        let crate::scene::SceneKind::DoubleWishbone(s) = &scene.kind else {
            panic!()
        };
        for metric in &METRICS {
            let mut asks = Vec::new();
            if metric.design {
                asks.push(At::Design);
            }
            if metric.bump {
                asks.push(At::Point(Sweep::Bump, 0.02));
            }
            if metric.roll {
                asks.push(At::Range(Sweep::Roll, -0.02, 0.02));
            }
            if metric.steer {
                asks.push(At::Point(Sweep::Steer, 0.02));
            }
            let asks: Vec<Ask> = asks.into_iter().map(|at| Ask { metric, at }).collect();
            let got = read(s, &asks).unwrap();
            for (a, v) in asks.iter().zip(&got) {
                assert_eq!(v.len(), a.at.values().len().max(1));
                assert!(
                    v.iter().all(|x| x.is_finite()),
                    "{} {:?}: {v:?}",
                    metric.name,
                    a.at
                );
            }
        }
    }
}
