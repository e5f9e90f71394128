//! Validation of `[damping]`, `[stops]` and `quarter_car.tire_contact`:
//! the thesis' Rayleigh damping (Section 3.3.4, eqs 3.36–3.39)
//! or a damper between body and wheel, the stops and the tyre contact.
//!
//! `[damping]` rules: `model = "rayleigh"` (default) takes either `ratio`
//! (a₁, a₂ from eq 3.39) or both `a1_per_s` and `a2_s`, never both ways
//! (a ratio beside explicit coefficients used to be silently ignored); with
//! explicit coefficients `reference_ratio` is the ξ whose eq 3.39 values are
//! reported beside them. `model = "damper"` takes exactly one of `ratio`
//! (a linear damper sized for that ratio of the body mode),
//! `coefficient_n_s_per_m`, or the `bump` and `rebound` tables.

use super::error::{Checker, SceneError};
use super::raw::{RawDamperBranch, RawDamping, RawStops};
use super::{DamperSpec, DampingSpec, TireContact};
use crate::dynamics::damper::{DamperBranch, DamperLaw};
use crate::dynamics::nonlinear::elements::{Stop, Stops};
use crate::dynamics::simulate::IntegratorKind;
use crate::model::Rayleigh;

const RAYLEIGH_KEYS: &str = "`ratio`, or both `a1_per_s` and `a2_s`";

/// Rayleigh damping: a ratio in [0, 1) or both explicit coefficients.
pub fn rayleigh(c: &Checker, key: &str, d: &RawDamping) -> Result<DampingSpec, SceneError> {
    let k = |name: &str| format!("{key}.{name}");
    if let Some(model) = d.model.as_deref().filter(|m| *m != "rayleigh") {
        return Err(c.error(
            &k("model"),
            format!("a frame scene takes only `rayleigh` damping (it has no body and wheel for a damper), got `{model}`"),
        ));
    }
    for (name, given) in [
        ("coefficient_n_s_per_m", d.coefficient_n_s_per_m.is_some()),
        ("bump", d.bump.is_some()),
        ("rebound", d.rebound.is_some()),
    ] {
        if given {
            return Err(c.error(
                &k(name),
                "belongs to `model = \"damper\"`; Rayleigh damping takes a ratio or a₁/a₂",
            ));
        }
    }
    let explicit = match (d.a1_per_s, d.a2_s) {
        (None, None) => None,
        (Some(a1), Some(a2)) => Some(Rayleigh {
            a1_per_s: c.non_negative(&k("a1_per_s"), a1)?,
            a2_s: c.non_negative(&k("a2_s"), a2)?,
        }),
        (Some(_), None) => {
            return Err(c.error(
                &k("a2_s"),
                "missing: give both a1_per_s and a2_s, or neither",
            ));
        }
        (None, Some(_)) => {
            return Err(c.error(
                &k("a1_per_s"),
                "missing: give both a1_per_s and a2_s, or neither",
            ));
        }
    };
    let ratio = d
        .ratio
        .map(|r| c.within(&k("ratio"), r, 0.0, 0.999))
        .transpose()?;
    let reference = d
        .reference_ratio
        .map(|r| c.within(&k("reference_ratio"), r, 0.0, 0.999))
        .transpose()?;
    match (ratio, explicit, reference) {
        (Some(_), Some(_), _) => Err(c.error(
            &k("ratio"),
            format!(
                "given together with a1_per_s and a2_s, which would override it: pick one by deleting the other. Delete `{ratio}` to keep the coefficients, or delete `{a1}` and `{a2}` to derive them from the ratio (eq 3.39); to report eq 3.39 beside the coefficients, rename `{ratio}` to `{reference}`",
                ratio = k("ratio"),
                a1 = k("a1_per_s"),
                a2 = k("a2_s"),
                reference = k("reference_ratio"),
            ),
        )),
        (Some(_), None, Some(_)) => Err(c.error(
            &k("reference_ratio"),
            "only goes with explicit a1_per_s and a2_s; with `ratio` the coefficients already follow from it",
        )),
        (Some(r), None, None) => Ok(DampingSpec {
            ratio: Some(r),
            explicit: None,
        }),
        (None, Some(e), reference) => Ok(DampingSpec {
            ratio: reference,
            explicit: Some(e),
        }),
        (None, None, _) => Err(c.error(key, format!("missing: give {RAYLEIGH_KEYS}"))),
    }
}

/// `[damping]` of the `double_wishbone` template: Rayleigh, or a damper
/// (then Rayleigh is zero).
pub fn wishbone(
    c: &Checker,
    d: &RawDamping,
) -> Result<(DampingSpec, Option<DamperSpec>), SceneError> {
    match d.model.as_deref().unwrap_or("rayleigh") {
        "rayleigh" => Ok((rayleigh(c, "damping", d)?, None)),
        "damper" => Ok((
            DampingSpec {
                ratio: None,
                explicit: Some(Rayleigh::NONE),
            },
            Some(damper(c, d)?),
        )),
        other => Err(c.error(
            "damping.model",
            format!("must be `rayleigh` or `damper`, got `{other}`"),
        )),
    }
}

fn damper(c: &Checker, d: &RawDamping) -> Result<DamperSpec, SceneError> {
    for (name, given) in [
        ("a1_per_s", d.a1_per_s.is_some()),
        ("a2_s", d.a2_s.is_some()),
        ("reference_ratio", d.reference_ratio.is_some()),
    ] {
        if given {
            return Err(c.error(
                &format!("damping.{name}"),
                "belongs to `model = \"rayleigh\"`; a damper takes `ratio`, `coefficient_n_s_per_m` or `bump`/`rebound` tables",
            ));
        }
    }
    let given = [
        d.ratio.is_some(),
        d.coefficient_n_s_per_m.is_some(),
        d.bump.is_some() || d.rebound.is_some(),
    ];
    if given.iter().filter(|g| **g).count() != 1 {
        return Err(c.error(
            "damping",
            "a damper takes exactly one of `ratio` (sized for the body mode), `coefficient_n_s_per_m`, or the `bump` and `rebound` tables",
        ));
    }
    if let Some(r) = d.ratio {
        return Ok(DamperSpec::BodyRatio(c.within(
            "damping.ratio",
            r,
            0.0,
            0.999,
        )?));
    }
    if let Some(v) = d.coefficient_n_s_per_m {
        return Ok(DamperSpec::Law(DamperLaw::Linear(
            c.non_negative("damping.coefficient_n_s_per_m", v)?,
        )));
    }
    let branch = |name: &str, b: Option<&RawDamperBranch>| -> Result<DamperBranch, SceneError> {
        let key = format!("damping.{name}");
        let b = b.ok_or_else(|| {
            c.error(
                &key,
                "missing: a damper table needs both `bump` and `rebound`",
            )
        })?;
        if b.velocity_m_s.is_empty() || b.velocity_m_s.len() != b.force_n.len() {
            return Err(c.error(
                &key,
                format!(
                    "needs as many forces as speeds, at least one (got {} speeds, {} forces)",
                    b.velocity_m_s.len(),
                    b.force_n.len()
                ),
            ));
        }
        let mut last = 0.0;
        for (i, &v) in b.velocity_m_s.iter().enumerate() {
            let vk = format!("{key}.velocity_m_s[{i}]");
            c.within(&vk, v, 0.0, 100.0)?;
            if v <= last {
                return Err(c.error(
                    &vk,
                    format!(
                        "speeds must rise from 0 (the origin is implied): {v} m/s after {last} m/s"
                    ),
                ));
            }
            last = v;
        }
        for (i, &f) in b.force_n.iter().enumerate() {
            c.within(&format!("{key}.force_n[{i}]"), f, 0.0, 1e7)?;
        }
        if b.force_n[0] <= 0.0 {
            return Err(c.error(
                &format!("{key}.force_n[0]"),
                "must be > 0: a damper with no force at its first speed does not damp small motions",
            ));
        }
        Ok(DamperBranch {
            velocity_m_s: b.velocity_m_s.clone(),
            force_n: b.force_n.clone(),
        })
    };
    Ok(DamperSpec::Law(DamperLaw::Table {
        bump: branch("bump", d.bump.as_ref())?,
        rebound: branch("rebound", d.rebound.as_ref())?,
    }))
}

/// `[stops]`.
pub fn stops(c: &Checker, s: &RawStops) -> Result<Stops, SceneError> {
    let stop = |side: &str, travel: f64, rate: f64, cubic: f64| -> Result<Stop, SceneError> {
        Ok(Stop {
            travel_m: c.within(&format!("stops.{side}_travel_m"), travel, 1e-4, 1.0)?,
            rate_n_per_m: c.within(&format!("stops.{side}_rate_n_per_m"), rate, 1.0, 1e9)?,
            cubic_n_per_m3: c.within(&format!("stops.{side}_cubic_n_per_m3"), cubic, 0.0, 1e15)?,
        })
    };
    Ok(Stops {
        bump: stop(
            "bump",
            s.bump_travel_m,
            s.bump_rate_n_per_m,
            s.bump_cubic_n_per_m3,
        )?,
        rebound: stop(
            "rebound",
            s.rebound_travel_m,
            s.rebound_rate_n_per_m,
            s.rebound_cubic_n_per_m3,
        )?,
    })
}

/// `quarter_car.tire_contact`: `linear` (default) or `unilateral`.
pub fn tire_contact(c: &Checker, v: Option<&str>) -> Result<TireContact, SceneError> {
    match v.unwrap_or("linear") {
        "linear" => Ok(TireContact::Linear),
        "unilateral" => Ok(TireContact::Unilateral),
        other => Err(c.error(
            "quarter_car.tire_contact",
            format!("must be `linear` (the thesis' tyre, which can pull) or `unilateral` (it lifts off), got `{other}`"),
        )),
    }
}

/// The exact integrator takes only Rayleigh-damped linear scenes.
pub fn integrator_fits(
    c: &Checker,
    kind: IntegratorKind,
    beyond_rayleigh: bool,
) -> Result<(), SceneError> {
    if kind == IntegratorKind::Exact && beyond_rayleigh {
        return Err(c.error(
            "simulation.integrator",
            "`exact` needs Rayleigh damping and a linear tyre without stops; this scene has a damper, stops or a unilateral tyre: use `auto` (or `rk45`, `newmark`)",
        ));
    }
    Ok(())
}
