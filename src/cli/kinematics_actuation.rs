//! The actuation part of `wishbone kinematics` (issue 19 §1): the spring
//! and damper motion ratios along every sweep, their progression over the
//! bump travel, and for a pushrod or pullrod the rod and rocker ratios, the
//! rocker angle and the forces at the static wheel load
//! ([`crate::kinematics::actuation`], docs/kinematics.md §8).

use crate::kinematics::actuation::{ActuationPoint, along, progression_percent};
use crate::kinematics::solver::{Input, Linkage};
use crate::scene::WishboneScene;
use serde_json::{Value, json};
use std::io::Write;

/// The actuation along the three sweeps.
pub struct ActuationSweeps {
    /// `"direct"`, `"pushrod"` or `"pullrod"`.
    pub actuation: &'static str,
    /// What carries the rod's outer end (`None`: direct actuation).
    pub pushrod_on: Option<&'static str>,
    /// The wheel load the forces are for, N.
    pub wheel_load_n: f64,
    /// At design.
    pub design: ActuationPoint,
    /// Along the bump sweep.
    pub bump: Vec<ActuationPoint>,
    /// Along the roll sweep (the left wheel).
    pub roll: Vec<ActuationPoint>,
    /// Along the steer sweep (the left wheel).
    pub steer: Vec<ActuationPoint>,
}

/// The wheel load the actuation's forces are given for: the sprung mass's
/// weight, m_c·g, the load the suspension carries at the wheel at rest.
pub fn wheel_load_n(s: &WishboneScene) -> f64 {
    s.quarter_car.body_mass_kg * s.vehicle.gravity_m_s2
}

/// The actuation of `s` along the sweeps (travel m, roll rad, rack m);
/// NaN beyond reach.
pub fn sweeps(
    s: &WishboneScene,
    travel_m: &[f64],
    roll_rad: &[f64],
    rack_m: &[f64],
) -> ActuationSweeps {
    let linkage = Linkage::new(&s.corner);
    let load = wheel_load_n(s);
    let bump = along(
        &linkage,
        travel_m,
        |z| Input {
            travel_m: z,
            ..Input::default()
        },
        load,
    );
    let roll = along(
        &linkage,
        roll_rad,
        |r| Input {
            roll_rad: r,
            ..Input::default()
        },
        load,
    );
    let steer = along(
        &linkage,
        rack_m,
        |r| Input {
            rack_m: r,
            ..Input::default()
        },
        load,
    );
    let design = along(&linkage, &[0.0], |_| Input::default(), load)[0];
    ActuationSweeps {
        actuation: s.corner.actuation_name(),
        pushrod_on: s.corner.rocker.map(|r| r.mount.as_str()),
        wheel_load_n: load,
        design,
        bump,
        roll,
        steer,
    }
}

fn num(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

/// The spring's and damper's progression over the bump sweep, %.
pub fn progressions(a: &ActuationSweeps) -> (f64, f64) {
    let col = |f: fn(&ActuationPoint) -> f64| a.bump.iter().map(f).collect::<Vec<_>>();
    (
        progression_percent(
            &col(|p| p.spring_motion_ratio),
            a.design.spring_motion_ratio,
        ),
        progression_percent(
            &col(|p| p.damper_motion_ratio),
            a.design.damper_motion_ratio,
        ),
    )
}

fn point_json(p: &ActuationPoint) -> Value {
    json!({
        "spring_motion_ratio": num(p.spring_motion_ratio),
        "damper_motion_ratio": num(p.damper_motion_ratio),
        "pushrod_ratio": num(p.pushrod_ratio),
        "rocker_ratio": num(p.rocker_ratio),
        "rocker_angle_deg": num(p.rocker_angle_rad.to_degrees()),
        "spring_force_n": num(p.spring_force_n),
        "pushrod_force_n": num(p.pushrod_force_n),
        "rocker_pivot_force_n": num(p.rocker_pivot_force_n),
    })
}

fn columns(points: &[ActuationPoint]) -> Value {
    let col = |f: &dyn Fn(&ActuationPoint) -> f64| {
        Value::Array(points.iter().map(|p| num(f(p))).collect())
    };
    json!({
        "spring_motion_ratio": col(&|p| p.spring_motion_ratio),
        "damper_motion_ratio": col(&|p| p.damper_motion_ratio),
        "pushrod_ratio": col(&|p| p.pushrod_ratio),
        "rocker_ratio": col(&|p| p.rocker_ratio),
        "rocker_angle_deg": col(&|p| p.rocker_angle_rad.to_degrees()),
        "spring_force_n": col(&|p| p.spring_force_n),
        "pushrod_force_n": col(&|p| p.pushrod_force_n),
        "rocker_pivot_force_n": col(&|p| p.rocker_pivot_force_n),
    })
}

/// The `actuation` block of `kinematics --json`.
pub fn to_json(a: &ActuationSweeps) -> Value {
    let (spring, damper) = progressions(a);
    json!({
        "actuation": a.actuation,
        "pushrod_on": a.pushrod_on,
        "wheel_load_n": a.wheel_load_n,
        "design": point_json(&a.design),
        "spring_motion_ratio_progression_percent": num(spring),
        "damper_motion_ratio_progression_percent": num(damper),
        "bump": columns(&a.bump),
        "roll": columns(&a.roll),
        "steer": columns(&a.steer),
    })
}

/// The actuation's CSV cells of one point: the motion ratios, the rod and rocker.
pub fn csv_values(p: &ActuationPoint) -> [(&'static str, Option<f64>); 8] {
    [
        ("spring_motion_ratio", Some(p.spring_motion_ratio)),
        ("damper_motion_ratio", Some(p.damper_motion_ratio)),
        ("pushrod_ratio", Some(p.pushrod_ratio)),
        ("rocker_ratio", Some(p.rocker_ratio)),
        ("rocker_angle_deg", Some(p.rocker_angle_rad.to_degrees())),
        ("spring_force_n", Some(p.spring_force_n)),
        ("pushrod_force_n", Some(p.pushrod_force_n)),
        ("rocker_pivot_force_n", Some(p.rocker_pivot_force_n)),
    ]
}

/// The table's actuation section: progression for every corner; the rod
/// and rocker along the bump sweep for a pushrod or pullrod.
pub fn print(w: &mut dyn Write, a: &ActuationSweeps, travel_m: &[f64]) -> std::io::Result<()> {
    let (spring, damper) = progressions(a);
    writeln!(w, "\nActuation: {}", a.actuation)?;
    writeln!(
        w,
        "  motion ratio progression over the bump travel: spring {spring:+.2} %, damper {damper:+.2} %"
    )?;
    let Some(on) = a.pushrod_on else {
        return Ok(());
    };
    let d = &a.design;
    writeln!(
        w,
        "  {} on the {}: {} ratio {:.4}, rocker ratio {:.4}, installation ratio {:.4}",
        a.actuation,
        on.replace('_', " "),
        a.actuation,
        d.pushrod_ratio,
        d.rocker_ratio,
        d.spring_motion_ratio
    )?;
    writeln!(
        w,
        "  at the wheel load {:.1} N: spring {:.1} N, {} {:.1} N, rocker pivot {:.1} N",
        a.wheel_load_n, d.spring_force_n, a.actuation, d.pushrod_force_n, d.rocker_pivot_force_n
    )?;
    writeln!(
        w,
        "  {:>8} {:>9} {:>9} {:>9} {:>9} {:>9} {:>10} {:>10}",
        "z mm", "rod", "rocker", "MR spr", "MR dmp", "rocker°", "F rod N", "F pivot N"
    )?;
    for (z, p) in travel_m.iter().zip(&a.bump) {
        writeln!(
            w,
            "  {:>8.1} {:>9.4} {:>9.4} {:>9.4} {:>9.4} {:>9.3} {:>10.1} {:>10.1}",
            z * 1e3,
            p.pushrod_ratio,
            p.rocker_ratio,
            p.spring_motion_ratio,
            p.damper_motion_ratio,
            p.rocker_angle_rad.to_degrees(),
            p.pushrod_force_n,
            p.rocker_pivot_force_n
        )?;
    }
    Ok(())
}
