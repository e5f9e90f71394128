//! The static equilibrium under gravity (docs/multibody.md §6, eqs 22–24):
//! the tyre carries the whole weight, which fixes z_b + s (eq 22); the
//! wheel travel s solves the generalized force balance along s, r(s) = 0
//! (eq 23), by Newton's method with the analytic slope r′(s) (eq 24), each
//! step at most [`MAX_STEP_M`], each pose solved by continuation from the
//! last. Where the linkage cannot reach the root the error says how far the
//! search got and why. Then the joint forces at rest.

use super::error::ParamsError;
use super::joints::{JointForces, joint_forces};
use super::model::{ElementForces, Multibody, RoadPoint};
use super::motion::Motion;
use nalgebra::Vector2;

/// The largest Newton step in the wheel travel, m.
pub const MAX_STEP_M: f64 = 0.01;
const MAX_ITERATIONS: usize = 200;

/// The corner at rest under gravity.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticEquilibrium {
    /// The generalized coordinates (z_b, s) at rest, m.
    pub q: Vector2<f64>,
    /// The wheel's travel relative to the body from the design pose, m (bump +).
    pub wheel_travel_m: f64,
    /// The body's heave from its design height, m.
    pub body_z_m: f64,
    /// The spring's length, m.
    pub spring_length_m: f64,
    /// The spring's force, compression + , N.
    pub spring_force_n: f64,
    /// The spring's free length, m.
    pub free_length_m: f64,
    /// Whether the free length was derived from the design-pose equilibrium.
    pub free_length_from_equilibrium: bool,
    /// The tyre's load, N.
    pub tire_force_n: f64,
    /// The force at every joint.
    pub joint_forces: JointForces,
    /// The motion at rest.
    pub motion: Motion,
    /// The element forces at rest.
    pub forces: ElementForces,
    /// The unbalanced generalized force left, N.
    pub residual_n: f64,
}

/// The static generalized force along s with the tyre at its static load
/// (eq 23) and its slope (eq 24), at the motion `m`.
pub fn residual_and_slope(model: &Multibody, m: &Motion) -> (f64, f64) {
    let p = &model.params;
    let g = p.gravity_m_s2;
    let law = &p.spring.law;
    let delta = model.free_length_m - m.spring.length_m;
    let (force, rate) = (law.force_n(delta), law.rate_n_per_m(delta));
    let lifted: f64 = m.parts.iter().map(|p| p.mass_kg * p.com.v.z).sum();
    let curved: f64 = m.parts.iter().map(|p| p.mass_kg * p.com.a.z).sum();
    let sp = &m.spring;
    let r = g * (model.total_mass_kg() - lifted) + force * sp.rate;
    let slope = -g * curved - rate * sp.rate * sp.rate + force * sp.curvature_per_m;
    (r, slope)
}

/// The static equilibrium of `model` under gravity on a level road.
pub fn static_equilibrium(model: &Multibody) -> Result<StaticEquilibrium, ParamsError> {
    let p = &model.params;
    let weight = p.gravity_m_s2 * model.total_mass_kg();
    let tire_deflection = weight / p.tire_rate_n_per_m;
    let scale = weight.max(p.spring.law.force_n(1e-3).abs()).max(1.0);
    let mut tracker = model.tracker();
    let field = || {
        if model.free_length_from_equilibrium {
            "spring".to_string()
        } else {
            "spring.free_length_m".to_string()
        }
    };
    let mut s = 0.0;
    let mut m = tracker
        .motion(model, s)
        .map_err(|e| ParamsError::Geometry {
            field: "corner".into(),
            problem: e.reason,
        })?;
    let mut best = (f64::INFINITY, 0.0);
    for _ in 0..MAX_ITERATIONS {
        let (r, slope) = residual_and_slope(model, &m);
        if r.abs() < best.0 {
            best = (r.abs(), s);
        }
        // Newton where the corner has a restoring rate, else the way the
        // unbalanced force pushes (toward a stable root)
        let step = if slope < 0.0 {
            -r / slope
        } else {
            MAX_STEP_M * r.signum()
        };
        if r.abs() <= 1e-11 * scale || (step.abs() <= 1e-15 && r.abs() <= 1e-8 * scale) {
            let q = Vector2::new(-tire_deflection - s, s);
            let forces = model.forces(&m, &q, &Vector2::zeros(), &RoadPoint::default());
            let joint_forces = joint_forces(model, &m, &forces, &Vector2::zeros(), 0.0);
            return Ok(StaticEquilibrium {
                q,
                wheel_travel_m: s,
                body_z_m: q[0],
                spring_length_m: m.spring.length_m,
                spring_force_n: forces.spring_n,
                free_length_m: model.free_length_m,
                free_length_from_equilibrium: model.free_length_from_equilibrium,
                tire_force_n: forces.tire_n,
                joint_forces,
                motion: m,
                forces,
                residual_n: r,
            });
        }
        if !step.is_finite() {
            return Err(ParamsError::NoEquilibrium {
                field: field(),
                reached_travel_m: s,
                residual_n: r,
                reason: "the generalized force is not a number".into(),
            });
        }
        let target = s + step.clamp(-MAX_STEP_M, MAX_STEP_M);
        match tracker.motion(model, target) {
            Ok(next) => {
                s = target;
                m = next;
            }
            Err(e) => {
                let (r_at, _) = model
                    .geometry
                    .motion(e.reached_m, &e.reached_state)
                    .map(|mm| residual_and_slope(model, &mm))
                    .unwrap_or((r, slope));
                return Err(ParamsError::NoEquilibrium {
                    field: field(),
                    reached_travel_m: e.reached_m,
                    residual_n: r_at,
                    reason: format!(
                        "the spring would need wheel travel beyond {:.6} m: {}",
                        e.reached_m, e.reason
                    ),
                });
            }
        }
    }
    Err(ParamsError::NoEquilibrium {
        field: field(),
        reached_travel_m: s,
        residual_n: best.0,
        reason: format!("Newton's method did not converge in {MAX_ITERATIONS} iterations"),
    })
}

/// The sprung body's mass that puts the design pose in static equilibrium
/// with the model's spring and free length, kg (what an importer gives a
/// suspension file that names no sprung mass): the residual of eq 22 at
/// s = 0, g·(m_tot − Σ m c′_z) + F_s L_s′, is linear in the body's mass,
/// so m_b = m_b,given − r/g. `None` without gravity, or where no positive
/// mass balances the spring (it pulls, or carries less than the unsprung
/// parts' own weight).
pub fn body_mass_for_design(model: &Multibody) -> Option<f64> {
    let g = model.params.gravity_m_s2;
    if g <= 0.0 {
        return None;
    }
    let m = model.motion_at(0.0).ok()?;
    let (r, _) = residual_and_slope(model, &m);
    let mass = model.params.body_mass_kg - r / g;
    (mass.is_finite() && mass > 0.0).then_some(mass)
}
