//! Newmark's average-acceleration method (γ = ½, β = ¼; Newmark 1959, see
//! Chopra, Dynamics of Structures, Section 5.4) for M q̈ + C q̇ + (K + S) q =
//! r·y_g(t), thesis eq 3.40: implicit, unconditionally stable, second order,
//! no numerical damping. The effective stiffness is factorised once; each
//! step is one solve.

use super::system::LinearSystem;
use super::system_error::SystemError;
use nalgebra::{Cholesky, DVector, Dyn};

const GAMMA: f64 = 0.5;
const BETA: f64 = 0.25;

/// The factorised Newmark step of one system for a fixed step h.
#[derive(Debug, Clone)]
pub struct Newmark {
    /// Step h, s.
    pub step_s: f64,
    k_hat: Cholesky<f64, Dyn>,
}

/// Newmark's state: q, q̇, q̈ at the current time.
#[derive(Debug, Clone)]
pub struct NewmarkState {
    /// Displacements.
    pub q: DVector<f64>,
    /// Velocities.
    pub qd: DVector<f64>,
    /// Accelerations.
    pub qdd: DVector<f64>,
}

impl Newmark {
    /// Factorises K̂ = K + γ/(βh)·C + 1/(βh²)·M.
    pub fn new(system: &LinearSystem, step_s: f64) -> Result<Newmark, SystemError> {
        let h = step_s;
        let k_hat = &system.stiffness
            + &system.damping * (GAMMA / (BETA * h))
            + &system.mass * (1.0 / (BETA * h * h));
        let k_hat = Cholesky::new(k_hat).ok_or(SystemError::NewmarkNotPositiveDefinite)?;
        Ok(Newmark { step_s, k_hat })
    }

    /// One step to a time where the road input is `u1_m`.
    pub fn step(&self, system: &LinearSystem, s: &mut NewmarkState, u1_m: f64) {
        let h = self.step_s;
        let (a0, a1, a2) = (
            1.0 / (BETA * h * h),
            1.0 / (BETA * h),
            1.0 / (2.0 * BETA) - 1.0,
        );
        let (b0, b1, b2) = (
            GAMMA / (BETA * h),
            GAMMA / BETA - 1.0,
            h * (GAMMA / (2.0 * BETA) - 1.0),
        );
        let m_part = &s.q * a0 + &s.qd * a1 + &s.qdd * a2;
        let c_part = &s.q * b0 + &s.qd * b1 + &s.qdd * b2;
        let mut p = &system.road_input * u1_m;
        p.gemv(1.0, &system.mass, &m_part, 1.0);
        p.gemv(1.0, &system.damping, &c_part, 1.0);
        let q1 = self.k_hat.solve(&p);
        let qdd1 = (&q1 - &s.q) * a0 - &s.qd * a1 - &s.qdd * a2;
        s.qd += (&s.qdd * (1.0 - GAMMA) + &qdd1 * GAMMA) * h;
        s.q = q1;
        s.qdd = qdd1;
    }
}
