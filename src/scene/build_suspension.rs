//! The suspension elements of a `double_wishbone` scene on each model:
//! the damper between body and wheel, the bump and rebound
//! stops and a unilateral tyre ([`crate::dynamics::nonlinear::elements`]).
//!
//! The damper and the stops act on the suspension line ℓ: for the rigid
//! model ℓ = MR_d·(wheel − body) with the motion ratio MR_d of
//! [`damper_motion_ratio`]; for the FE models the spring seat node's vertical
//! displacement minus the body's, scaled by MR_d/s (s the seat's fraction
//! along its arm, by which the seat moves with the wheel in the rigid-link
//! limit), so that in that limit both models' dampers and stops see the
//! same travel (issue 19: unscaled, an inclined damper came out on the FE
//! models about (s/MR_d)² times as strong). With `damping.ratio`
//! alone a linear damper is sized so that the rigid model's body mode has
//! that damping ratio (its complex eigenvalue λ gives ξ = −Re λ/|λ|).

use super::{DamperSpec, TireContact, WishboneScene};
use crate::dynamics::damper::DamperLaw;
use crate::dynamics::nonlinear::elements::{Contact, SuspensionElements};
use crate::model::{Model, ModelKind, Rayleigh};
use crate::rigid::{QuarterCar, rigid_model};
use nalgebra::{DMatrix, DVector};

/// The damper's motion ratio: damper travel per unit wheel travel relative
/// to the body, at design, from the exact 3-D kinematics of the corner
/// (`hardpoints.damper_lower_m`/`damper_upper_m`, by default the spring's;
/// [`crate::kinematics::scene::motion_ratios`]).
pub fn damper_motion_ratio(s: &WishboneScene) -> f64 {
    crate::kinematics::scene::motion_ratios(s).1
}

/// The damping ratio of the body mode (the slower complex pair) of the
/// rigid quarter car with a linear damper `c` at motion ratio `mr`, and the
/// eigenvalue itself.
pub fn body_mode_ratio(qc: &QuarterCar, mr: f64, c: f64) -> (f64, nalgebra::Complex<f64>) {
    let m = rigid_model(qc, Rayleigh::NONE);
    let line = DVector::from_vec(vec![-mr, mr]);
    let cm = &line * line.transpose() * c;
    let minv = DMatrix::from_diagonal(&DVector::from_vec(vec![
        1.0 / qc.body_mass_kg,
        1.0 / qc.wheel_mass_kg,
    ]));
    let mut a = DMatrix::zeros(4, 4);
    a.view_mut((0, 2), (2, 2))
        .copy_from(&DMatrix::identity(2, 2));
    a.view_mut((2, 0), (2, 2))
        .copy_from(&(-&minv * &m.elastic_stiffness));
    a.view_mut((2, 2), (2, 2)).copy_from(&(-&minv * cm));
    // the body mode: the slowest oscillating pair (an overdamped relative
    // motion gives real eigenvalues, which are not it)
    if a.iter().any(|x| !x.is_finite()) {
        return (f64::NAN, nalgebra::Complex::new(f64::NAN, f64::NAN));
    }
    let Some(schur) = a.try_schur(1e-14, 10_000) else {
        return (f64::NAN, nalgebra::Complex::new(f64::NAN, f64::NAN));
    };
    let eig = schur.complex_eigenvalues();
    let oscillating = eig
        .iter()
        .copied()
        .filter(|l| l.im.abs() > 1e-9 * l.norm())
        .min_by(|x, y| x.norm().total_cmp(&y.norm()));
    match oscillating {
        Some(lambda) => (-lambda.re / lambda.norm(), lambda),
        None => (1.0, eig[0]),
    }
}

/// Why the scene's damper, stops or tyre contact cannot be put on a model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SuspensionError {
    /// No linear damper reaches the body-mode damping ratio asked for.
    #[error(
        "no damper between body and wheel gives the body mode ξ = {ratio}: the most it reaches is {best_ratio:.4} (at {best_n_s_per_m:.4e} N·s/m), because a stiff damper locks body and wheel together on the tyre"
    )]
    BodyRatioUnreachable {
        /// The ratio asked for.
        ratio: f64,
        /// The largest ratio any damper gives.
        best_ratio: f64,
        /// The damper coefficient that gives it, N·s/m.
        best_n_s_per_m: f64,
    },
    /// The model has no quarter-car outputs to hang the elements on.
    #[error("the model has no body and wheel")]
    NoBodyAndWheel,
    /// K + S is singular, so the static wheel load is unknown.
    #[error("the stiffness matrix is singular")]
    SingularStiffness,
}

/// The linear damper coefficient (at the damper), N·s/m, that gives the
/// rigid model's body mode the ratio `xi`, or why none does.
pub fn damper_for_body_ratio(qc: &QuarterCar, mr: f64, xi: f64) -> Result<f64, SuspensionError> {
    if xi == 0.0 {
        return Ok(0.0);
    }
    let grid: Vec<f64> = (0..=160).map(|i| 10f64.powf(i as f64 / 20.0)).collect();
    let mut best = (0.0, 0.0);
    let mut prev = 0.0;
    for &c in &grid {
        let r = body_mode_ratio(qc, mr, c).0;
        if r > best.0 {
            best = (r, c);
        }
        if r >= xi {
            let (mut lo, mut hi) = (prev, c);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if body_mode_ratio(qc, mr, mid).0 >= xi {
                    hi = mid;
                } else {
                    lo = mid;
                }
                if hi - lo <= 1e-12 * hi {
                    break;
                }
            }
            return Ok(0.5 * (lo + hi));
        }
        prev = c;
    }
    Err(SuspensionError::BodyRatioUnreachable {
        ratio: xi,
        best_ratio: best.0,
        best_n_s_per_m: best.1,
    })
}

/// The static wheel load, N: the tyre carries everything that rises with
/// the road, so with u = (K + S)⁻¹ r (the response to a unit road rise, a
/// rigid lift) it is g·uᵀMu; (m_c + m_t)·g for the rigid model.
pub fn static_wheel_load_n(model: &Model, gravity_m_s2: f64) -> Option<f64> {
    let u = model
        .total_stiffness()
        .lu()
        .solve(&model.road_input_n_per_m)?;
    Some(gravity_m_s2 * u.dot(&(&model.mass * &u)))
}

/// Puts the scene's damper, stops and tyre contact on `model`; leaves a
/// thesis model (Rayleigh damping, linear tyre, no stops) as it is.
pub fn attach(model: &mut Model, s: &WishboneScene) -> Result<(), SuspensionError> {
    if s.damper.is_none() && s.stops.is_none() && s.tire_contact == TireContact::Linear {
        return Ok(());
    }
    let mr = damper_motion_ratio(s);
    let outputs = model
        .outputs
        .as_ref()
        .ok_or(SuspensionError::NoBodyAndWheel)?;
    let (body_dof, wheel_dof, kt) = (
        outputs.body_dof,
        outputs.wheel_dof,
        outputs.tire_stiffness_n_per_m,
    );
    let line = match model.kind {
        ModelKind::Rigid => {
            let mut l = DVector::zeros(model.mass.nrows());
            l[body_dof] = -mr;
            l[wheel_dof] = mr;
            l
        }
        // the probe is the seat's travel scaled by `build::spring_probe_scale`;
        // the damper's line is that travel scaled by MR_d/s
        ModelKind::Frame => {
            let seat_to_probe = super::build::spring_probe_scale(s);
            &outputs.suspension_deflection.weights
                * (mr / s.quarter_car.spring_seat_fraction / seat_to_probe)
        }
        // the multibody's linear model carries its own damper line
        ModelKind::Multibody => outputs.suspension_deflection.weights.clone(),
    };
    let damper = match &s.damper {
        None => None,
        Some(DamperSpec::Law(l)) => Some(l.clone()),
        Some(DamperSpec::BodyRatio(xi)) => Some(DamperLaw::Linear(damper_for_body_ratio(
            &s.quarter_car,
            mr,
            *xi,
        )?)),
    };
    let contact = match s.tire_contact {
        TireContact::Linear => None,
        TireContact::Unilateral => {
            let load = static_wheel_load_n(model, s.vehicle.gravity_m_s2)
                .ok_or(SuspensionError::SingularStiffness)?;
            if let Some(o) = model.outputs.as_mut() {
                o.tire_static_load_n = Some(load);
            }
            Some(Contact {
                wheel_dof,
                tire_rate_n_per_m: kt,
                static_load_n: load,
            })
        }
    };
    model.suspension = Some(Box::new(SuspensionElements {
        line,
        damper,
        stops: s.stops,
        contact,
    }));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Complex;

    fn car() -> QuarterCar {
        QuarterCar {
            body_mass_kg: 380.0,
            wheel_mass_kg: 40.0,
            spring_rate_n_per_m: 90e3,
            tire_rate_n_per_m: 250e3,
            spring_seat_fraction: 0.7,
            spring_on_upper_arm: false,
            spring_motion_ratio: 0.7,
        }
    }

    #[test]
    fn the_sized_damper_gives_the_body_mode_its_ratio() {
        let qc = car();
        let c = damper_for_body_ratio(&qc, 0.7, 0.3).unwrap();
        let (xi, lambda) = body_mode_ratio(&qc, 0.7, c);
        assert!((xi - 0.3).abs() < 1e-9, "{xi}");
        // λ is a root of det(λ²M + λC + K) = 0, written out by hand
        let (ke, ce) = (0.49 * qc.spring_rate_n_per_m, 0.49 * c);
        let (mb, mw, kt) = (qc.body_mass_kg, qc.wheel_mass_kg, qc.tire_rate_n_per_m);
        let spring = lambda * ce + ke;
        let det = (lambda * lambda * mb + spring) * (lambda * lambda * mw + spring + kt)
            - spring * spring;
        let scale = (lambda.norm().powi(2) * mb) * (lambda.norm().powi(2) * mw);
        assert!(det.norm() < 1e-9 * scale, "{det}");
        // and it is the body mode: near the undamped ride frequency √(k_ride/m_c)
        let ride = (ke * kt / (ke + kt) / mb).sqrt();
        assert!(
            (lambda.norm() - ride).abs() < 0.15 * ride,
            "{} vs {ride}",
            lambda.norm()
        );
        let _ = Complex::new(0.0, 0.0);
    }

    #[test]
    fn an_unreachable_ratio_says_how_far_it_goes() {
        let e = damper_for_body_ratio(&car(), 0.7, 0.95).unwrap_err();
        assert!(e.to_string().contains("the most it reaches is"), "{e}");
    }
}
