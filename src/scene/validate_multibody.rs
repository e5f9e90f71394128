//! Validation of `[multibody]` (issue 18): the parts, the spring and the
//! sprung mass of the multibody corner, with the defaults of the rest of the
//! scene (docs/multibody.md §1, §11), gathered into
//! [`crate::multibody::MultibodyParams`]. The core's own checks
//! ([`crate::multibody::Multibody::new`] and the static solve) run here, so
//! a bad value or a free length with no equilibrium in reach is a
//! [`SceneError`] naming the scene key (exit 2), not a failure later.

use super::error::{Checker, SceneError};
use super::raw::{RawMultibody, RawPart};
use super::{DamperSpec, TireContact, WishboneScene};
use crate::dynamics::damper::DamperLaw;
use crate::kinematics::corner::Point;
use crate::multibody::{
    Inertia, Multibody, MultibodyParams, ParamsError, Part, Spring, SpringLaw, TireContact as Mb,
};

/// The scene key of a core parameter name ([`ParamsError::field`]).
pub fn scene_key(field: &str) -> String {
    let head = field.split('.').next().unwrap_or(field);
    match head {
        "lower_arm" | "upper_arm" | "upright" | "body_mass_kg" => format!("multibody.{field}"),
        "spring" if field == "spring.rate_n_per_m" => "quarter_car.spring_rate_n_per_m".into(),
        "spring" => format!("multibody.{field}"),
        "damper" => format!("damping.{}", &field["damper.".len()..]),
        "stops" => "stops".into(),
        "tire_rate_n_per_m" | "tire_damping_n_s_per_m" => format!("quarter_car.{field}"),
        "gravity_m_s2" => "vehicle.gravity_m_s2".into(),
        "corner" => "hardpoints".into(),
        _ => format!("hardpoints.{field}"),
    }
}

/// A core error as a scene error.
pub fn scene_error(c: &Checker, e: &ParamsError) -> SceneError {
    let message = e.to_string();
    let problem = message
        .strip_prefix(&format!("{}: ", e.field()))
        .unwrap_or(&message);
    c.error(&scene_key(e.field()), problem)
}

fn part(c: &Checker, name: &str, p: &RawPart) -> Result<Part, SceneError> {
    let key = format!("multibody.{name}");
    for (i, v) in p.com_m.iter().enumerate() {
        c.within(
            &format!("{key}.com_m[{i}]"),
            *v,
            -super::validate_corner::MAX_COORDINATE_M,
            super::validate_corner::MAX_COORDINATE_M,
        )?;
    }
    Ok(Part {
        mass_kg: c.non_negative(&format!("{key}.mass_kg"), p.mass_kg)?,
        com_m: Point::new(p.com_m[0], p.com_m[1], p.com_m[2]),
        inertia_kg_m2: Inertia::from_components(p.inertia_kg_m2),
    })
}

/// The damper the multibody corner carries: the `[damping]` damper law;
/// with `damping.ratio` alone (the damper model or Rayleigh damping) a
/// linear damper along the damper's line sized so that the rigid model's
/// body mode has that ratio (`damper_for_body_ratio`); none otherwise
/// (explicit Rayleigh coefficients included).
pub fn damper(c: &Checker, s: &WishboneScene) -> Result<DamperLaw, SceneError> {
    let mr = s.kinematics.damper_motion_ratio;
    let ratio = match &s.damper {
        Some(DamperSpec::Law(l)) => return Ok(l.clone()),
        Some(DamperSpec::BodyRatio(xi)) => Some(*xi),
        // explicit Rayleigh coefficients: no damper (their ratio is only reported)
        None if s.damping.explicit.is_none() => s.damping.ratio,
        None => None,
    };
    match ratio {
        None => Ok(DamperLaw::Linear(0.0)),
        Some(xi) => super::build_suspension::damper_for_body_ratio(&s.quarter_car, mr, xi)
            .map(DamperLaw::Linear)
            .map_err(|e| c.error("damping.ratio", format!("{e} (the multibody damper)"))),
    }
}

/// Checks `[multibody]` (absent: `None`) and `quarter_car.tire_damping_n_s_per_m`
/// against the validated rest of the scene `s`.
pub fn multibody(
    c: &Checker,
    raw: Option<&RawMultibody>,
    tire_damping_n_s_per_m: Option<f64>,
    s: &WishboneScene,
) -> Result<Option<Box<MultibodyParams>>, SceneError> {
    let tire_damping = match tire_damping_n_s_per_m {
        Some(v) => c.non_negative("quarter_car.tire_damping_n_s_per_m", v)?,
        None => 0.0,
    };
    let Some(raw) = raw else {
        if tire_damping != 0.0 {
            return Err(c.error(
                "quarter_car.tire_damping_n_s_per_m",
                "is used by the multibody model only: add a `[multibody]` table or delete the key",
            ));
        }
        return Ok(None);
    };
    if let Some(r) = &s.corner.rocker {
        return Err(c.error(
            "multibody",
            format!(
                "the multibody model carries direct actuation only (the spring and damper on an arm), but `hardpoints.actuation = \"{}\"`: leave `[multibody]` out of a scene with a rocker (docs/kinematics.md §8)",
                r.kind.as_str()
            ),
        ));
    }
    let q = &s.quarter_car;
    let body_mass_kg = match raw.body_mass_kg {
        Some(m) => c.positive("multibody.body_mass_kg", m)?,
        None => q.body_mass_kg,
    };
    let mut p = MultibodyParams::with_defaults(
        &s.corner,
        body_mass_kg,
        q.wheel_mass_kg,
        s.section.density_kg_m3 * s.section.area_m2,
        q.spring_rate_n_per_m,
        q.tire_rate_n_per_m,
        s.vehicle.gravity_m_s2,
    );
    if let Some(a) = &raw.lower_arm {
        p.lower_arm = part(c, "lower_arm", a)?;
    }
    if let Some(a) = &raw.upper_arm {
        p.upper_arm = part(c, "upper_arm", a)?;
    }
    if let Some(a) = &raw.upright {
        p.upright = part(c, "upright", a)?;
    }
    if let Some(sp) = &raw.spring {
        let law = match (&sp.deflection_m, &sp.force_n) {
            (Some(d), Some(f)) => SpringLaw::Table {
                deflection_m: d.clone(),
                force_n: f.clone(),
            },
            (None, None) => p.spring.law.clone(),
            (Some(_), None) => {
                return Err(c.error(
                    "multibody.spring.force_n",
                    "missing: a spring table needs both deflection_m and force_n",
                ));
            }
            (None, Some(_)) => {
                return Err(c.error(
                    "multibody.spring.deflection_m",
                    "missing: a spring table needs both deflection_m and force_n",
                ));
            }
        };
        let free_length_m = sp
            .free_length_m
            .map(|l| c.positive("multibody.spring.free_length_m", l))
            .transpose()?;
        p.spring = Spring { law, free_length_m };
    }
    p.damper = damper(c, s)?;
    p.stops = s.stops;
    p.tire_damping_n_s_per_m = tire_damping;
    p.tire_contact = match s.tire_contact {
        TireContact::Linear => Mb::Linear,
        TireContact::Unilateral => Mb::Unilateral,
    };
    let model = Multibody::new(&p).map_err(|e| scene_error(c, &e))?;
    crate::multibody::static_equilibrium(&model).map_err(|e| scene_error(c, &e))?;
    Ok(Some(Box::new(p)))
}

#[cfg(test)]
mod tests {
    use super::scene_key;

    #[test]
    fn core_fields_map_onto_scene_keys() {
        for (field, key) in [
            ("lower_arm.mass_kg", "multibody.lower_arm.mass_kg"),
            ("upright.inertia_kg_m2", "multibody.upright.inertia_kg_m2"),
            ("spring.free_length_m", "multibody.spring.free_length_m"),
            ("spring.deflection_m", "multibody.spring.deflection_m"),
            ("spring.rate_n_per_m", "quarter_car.spring_rate_n_per_m"),
            ("body_mass_kg", "multibody.body_mass_kg"),
            ("damper.bump.force_n", "damping.bump.force_n"),
            ("stops.bump.travel_m", "stops"),
            (
                "tire_damping_n_s_per_m",
                "quarter_car.tire_damping_n_s_per_m",
            ),
            ("gravity_m_s2", "vehicle.gravity_m_s2"),
            ("uca_outer_m", "hardpoints.uca_outer_m"),
            ("corner", "hardpoints"),
        ] {
            assert_eq!(scene_key(field), key, "{field}");
        }
    }
}
