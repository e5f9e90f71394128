//! Validation of the actuation keys of `[hardpoints]` (issue 19 §1):
//! `actuation = "direct" | "pushrod" | "pullrod"`, and for a rod the rod's
//! ends, the rocker's pivot axis and `pushrod_on` (docs/kinematics.md §8).
//! A rod key with direct actuation, a missing rod point, `spring_arm` with
//! a rocker, an unknown word, or a rod over centre on its rocker at design
//! is an error naming the key.

use super::error::{Checker, SceneError};
use super::raw::RawHardpoints;
use crate::kinematics::corner::{Point, Rocker, RodKind, RodMount, SpringArm};
use crate::kinematics::rocker::RockerLink;

/// Reads a point key (`name`, its value) into a checked point.
pub type PointReader<'a> = &'a dyn Fn(&str, [f64; 3]) -> Result<Point, SceneError>;

/// The spring's arm (direct actuation) and the rod and rocker (`None`:
/// direct actuation), from `[hardpoints]`; `point` reads a point key.
pub fn actuation(
    c: &Checker,
    h: &RawHardpoints,
    point: PointReader,
) -> Result<(SpringArm, Option<Rocker>), SceneError> {
    let rod_keys = [
        ("pushrod_on", h.pushrod_on.is_some()),
        ("pushrod_outer_m", h.pushrod_outer_m.is_some()),
        ("pushrod_inner_m", h.pushrod_inner_m.is_some()),
        ("rocker_pivot_m", h.rocker_pivot_m.is_some()),
        ("rocker_axis_m", h.rocker_axis_m.is_some()),
    ];
    let kind = match h.actuation.as_deref().unwrap_or("direct") {
        "direct" => None,
        "pushrod" => Some(RodKind::Pushrod),
        "pullrod" => Some(RodKind::Pullrod),
        other => {
            return Err(c.error(
                "hardpoints.actuation",
                format!("must be `direct`, `pushrod` or `pullrod`, got `{other}`"),
            ));
        }
    };
    let Some(kind) = kind else {
        if let Some((key, _)) = rod_keys.iter().find(|(_, given)| *given) {
            return Err(c.error(
                &format!("hardpoints.{key}"),
                "belongs to a pushrod or pullrod: set `actuation = \"pushrod\"` (or `\"pullrod\"`), or leave it out for direct actuation (the spring and damper on an arm)",
            ));
        }
        let arm = match h.spring_arm.as_deref().unwrap_or("lower") {
            "lower" => SpringArm::Lower,
            "upper" => SpringArm::Upper,
            other => {
                return Err(c.error(
                    "hardpoints.spring_arm",
                    format!("must be `lower` or `upper`, got `{other}`"),
                ));
            }
        };
        return Ok((arm, None));
    };
    let rod = kind.as_str();
    let mount = match h.pushrod_on.as_deref() {
        None => match kind {
            RodKind::Pushrod => RodMount::LowerArm,
            RodKind::Pullrod => RodMount::UpperArm,
        },
        Some("lower_arm") => RodMount::LowerArm,
        Some("upper_arm") => RodMount::UpperArm,
        Some("upright") => RodMount::Upright,
        Some(other) => {
            return Err(c.error(
                "hardpoints.pushrod_on",
                format!("must be `lower_arm`, `upper_arm` or `upright`, got `{other}`"),
            ));
        }
    };
    let need = |key: &str, v: Option<[f64; 3]>| {
        match v {
        Some(v) => point(key, v),
        None => Err(c.error(
            &format!("hardpoints.{key}"),
            format!(
                "missing: `actuation = \"{rod}\"` needs pushrod_outer_m (on the {}), pushrod_inner_m (on the rocker), rocker_pivot_m and rocker_axis_m (two points on the rocker's pivot axis)",
                mount.as_str().replace('_', " ")
            ),
        )),
    }
    };
    let rocker = Rocker {
        kind,
        mount,
        rod_outer: need("pushrod_outer_m", h.pushrod_outer_m)?,
        rod_inner: need("pushrod_inner_m", h.pushrod_inner_m)?,
        pivot: need("rocker_pivot_m", h.rocker_pivot_m)?,
        axis_point: need("rocker_axis_m", h.rocker_axis_m)?,
    };
    if h.spring_arm.is_some() {
        return Err(c.error(
            "hardpoints.spring_arm",
            format!(
                "with `actuation = \"{rod}\"` the spring's and damper's lower ends lie on the rocker, not on an arm: leave spring_arm out"
            ),
        ));
    }
    Ok((SpringArm::Lower, Some(rocker)))
}

/// The rod's leverage on the rocker at design: an error naming
/// `pushrod_inner_m` when the rod is square to its inner end's path (over
/// centre: the wheel cannot turn the rocker). Call after the geometry check.
pub fn check_design(c: &Checker, rocker: &Rocker) -> Result<(), SceneError> {
    let link = RockerLink::new(rocker);
    let leverage = link.leverage(&rocker.rod_outer, 0.0);
    if leverage < 0.02 {
        return Err(c.error(
            "hardpoints.pushrod_inner_m",
            format!(
                "the {} is over centre on the rocker at design: it is at {:.1}° to its inner end's path about the rocker axis (90° is over centre), so the wheel cannot turn the rocker; move pushrod_inner_m or the rocker axis",
                rocker.kind.as_str(),
                leverage.clamp(-1.0, 1.0).acos().to_degrees()
            ),
        ));
    }
    Ok(())
}
