//! Validation of `[anti_roll_bar]` (issue 19 §2): the bar's points, the part
//! that carries the drop link, and its torsional rate, given as a rate or
//! as a solid round bar (k = G·J/L, J = π·d⁴/32); then the bar solved with
//! the corner at design and at ±1° of roll ([`crate::kinematics::axle_roll`]).
//! Every key is documented in scenes/README.md.

use super::error::{Checker, SceneError};
use super::raw::RawAntiRollBar;
use super::validate_corner::MAX_COORDINATE_M;
use super::{AntiRollBarScene, WishboneScene};
use crate::kinematics::Part;
use crate::kinematics::anti_roll_bar::{AntiRollBar, BarLinkage};
use crate::kinematics::axle_roll::{RollInputs, axle_roll, solid_bar_rate_n_m_per_rad};
use crate::kinematics::corner::Point;

/// The shear modulus of steel when `shear_modulus_pa` is left out, Pa
/// (79.3 GPa: e.g. Shigley's Mechanical Engineering Design, table A-5).
pub const STEEL_SHEAR_MODULUS_PA: f64 = 79.3e9;

const KEY: &str = "anti_roll_bar";

fn key(name: &str) -> String {
    format!("{KEY}.{name}")
}

fn point(c: &Checker, name: &str, p: [f64; 3]) -> Result<Point, SceneError> {
    for (i, v) in p.iter().enumerate() {
        c.within(
            &format!("{KEY}.{name}[{i}]"),
            *v,
            -MAX_COORDINATE_M,
            MAX_COORDINATE_M,
        )?;
    }
    Ok(Point::new(p[0], p[1], p[2]))
}

/// The part named by `drop_link_on`.
fn part(c: &Checker, word: &str) -> Result<Part, SceneError> {
    match word {
        "lower_arm" => Ok(Part::LowerArm),
        "upper_arm" => Ok(Part::UpperArm),
        "upright" => Ok(Part::Upright),
        "rocker" => Err(c.error(
            &key("drop_link_on"),
            "`rocker`: rocker actuation is not yet available (there is no rocker in the corner): put the drop link on `lower_arm`, `upper_arm` or `upright`",
        )),
        other => Err(c.error(
            &key("drop_link_on"),
            format!("must be `lower_arm`, `upper_arm` or `upright`, got `{other}`"),
        )),
    }
}

/// The torsional rate, N·m/rad: exactly one of `torsional_rate_n_m_per_deg`
/// and the solid bar (`diameter_m`, `active_length_m`, optional `shear_modulus_pa`).
fn rate(c: &Checker, b: &RawAntiRollBar) -> Result<f64, SceneError> {
    let solid: Vec<&str> = [
        ("diameter_m", b.diameter_m),
        ("shear_modulus_pa", b.shear_modulus_pa),
        ("active_length_m", b.active_length_m),
    ]
    .iter()
    .filter(|(_, v)| v.is_some())
    .map(|(n, _)| *n)
    .collect();
    match (b.torsional_rate_n_m_per_deg, solid.is_empty()) {
        (Some(_), false) => Err(c.error(
            &key(solid[0]),
            format!(
                "given together with torsional_rate_n_m_per_deg: pick one: delete `torsional_rate_n_m_per_deg` to use the solid bar's G·J/L, or delete {} to use the rate",
                solid
                    .iter()
                    .map(|n| format!("`{n}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )),
        (Some(k), true) => Ok(c
            .positive(&key("torsional_rate_n_m_per_deg"), k)?
            .to_degrees()),
        (None, true) => Err(c.error(
            &key("torsional_rate_n_m_per_deg"),
            "missing: give the bar's torsional_rate_n_m_per_deg, or a solid bar's diameter_m and active_length_m (shear_modulus_pa defaults to steel's)",
        )),
        (None, false) => {
            let d = b
                .diameter_m
                .ok_or_else(|| c.error(&key("diameter_m"), "missing: the solid bar needs diameter_m and active_length_m (or give torsional_rate_n_m_per_deg instead)"))?;
            let l = b
                .active_length_m
                .ok_or_else(|| c.error(&key("active_length_m"), "missing: the solid bar needs diameter_m and active_length_m (or give torsional_rate_n_m_per_deg instead)"))?;
            let d = c.within(&key("diameter_m"), d, 1e-3, 0.2)?;
            let l = c.within(&key("active_length_m"), l, 1e-2, 5.0)?;
            let g = c.positive(
                &key("shear_modulus_pa"),
                b.shear_modulus_pa.unwrap_or(STEEL_SHEAR_MODULUS_PA),
            )?;
            Ok(solid_bar_rate_n_m_per_rad(d, g, l))
        }
    }
}

/// Checks `[anti_roll_bar]` against the validated `scene` (its corner,
/// rates and vehicle) and solves the axle in roll.
pub fn anti_roll_bar(
    c: &Checker,
    raw: Option<&RawAntiRollBar>,
    scene: &WishboneScene,
) -> Result<Option<AntiRollBarScene>, SceneError> {
    let Some(b) = raw else {
        return Ok(None);
    };
    let bar = AntiRollBar {
        pivot: point(c, "bar_pivot_m", b.bar_pivot_m)?,
        arm_end: point(c, "bar_arm_end_m", b.bar_arm_end_m)?,
        link_lower: point(c, "drop_link_lower_m", b.drop_link_lower_m)?,
        link_on: part(c, &b.drop_link_on)?,
        rate_n_m_per_rad: rate(c, b)?,
    };
    BarLinkage::new(&bar).map_err(|e| c.error(&key(&format!("{}_m", e.point)), e.problem))?;
    let inputs = RollInputs {
        wheel_rate_n_per_m: scene.rates.wheel_rate_n_per_m,
        tire_rate_n_per_m: scene.quarter_car.tire_rate_n_per_m,
        mass_kg: scene.vehicle.mass_kg,
        gravity_m_s2: scene.vehicle.gravity_m_s2,
        cg_height_m: scene.vehicle.cg_height_m,
    };
    let roll = axle_roll(
        &scene.corner,
        &bar,
        &inputs,
        scene.kinematics.roll_centre_height_m(),
    )
    .map_err(|e| c.error(&key("drop_link_lower_m"), e))?;
    if roll.drop_link_motion_ratio.abs() < 1e-3 {
        return Err(c.error(
            &key("drop_link_lower_m"),
            format!(
                "the drop link's lower end does not move along the link with the wheel (drop-link motion ratio {:.2e}): the bar does not act; put it farther from the {}'s pivot axis or turn the link along its path",
                roll.drop_link_motion_ratio,
                bar.link_on.as_str().replace('_', " ")
            ),
        ));
    }
    Ok(Some(AntiRollBarScene { bar, roll }))
}
