//! The nonlinear path on the stiff FE models: Newmark's average
//! acceleration (γ = ½, β = ¼; Chopra, Dynamics of Structures, Section 5.7,
//! "nonlinear systems: Newton–Raphson iteration"), one step per output step
//! like the linear [`crate::dynamics::newmark`], with Newton iterations on the
//! residual M q̈ + C q̇ + (K + S) q − r·y_g − g(q, q̇) = 0 and the tangent
//! K + γ/(βh)·C + M/(βh²) − ∂g/∂q − γ/(βh)·∂g/∂q̇. Implicit and
//! unconditionally stable for the linear part, so the FE models' axial
//! modes (ω up to ~10⁵ rad/s) do not limit the step. Switching instants are
//! placed by linear interpolation of the event values between steps (to
//! within one step); the energy ledger uses the trapezoidal rule.

use super::elements::ELEMENT_NAMES;
use super::{EnergyLedger, NonlinearReport, Plant, SwitchEvent, road_rate};
use crate::dynamics::observer::{Observer, Sample};
use crate::dynamics::road::RoadInput;
use crate::dynamics::simulate::{RunStats, SimulationError, SimulationSpec};
use nalgebra::DVector;

const GAMMA: f64 = 0.5;
const BETA: f64 = 0.25;
/// Newton iterations allowed per step.
pub const MAX_NEWTON_ITERATIONS: usize = 50;

/// Runs `plant` over `road` for `steps` output intervals.
pub fn run(
    plant: &Plant,
    road: &RoadInput,
    spec: &SimulationSpec,
    steps: u64,
    observer: &mut dyn Observer,
    emit: &mut super::Emit,
    stats: &mut RunStats,
) -> Result<NonlinearReport, SimulationError> {
    let (n, el, sys) = (plant.n, plant.elements, plant.sys);
    let h = 1.0 / spec.output_hz;
    let (mut q, mut qd) = spec
        .initial
        .clone()
        .unwrap_or_else(|| (DVector::zeros(n), DVector::zeros(n)));
    let mut u = road.height_at(0.0);
    let mut mode = el.mode_of(&q, u);
    let mut qdd = DVector::zeros(n);
    plant.acceleration(&q, &qd, u, mode, &mut qdd);
    let mut ledger = EnergyLedger {
        stored_start_j: plant.stored_energy(&q, &qd, u),
        ..EnergyLedger::default()
    };
    let mut events = Vec::new();
    let k_hat =
        &sys.stiffness + &sys.damping * (GAMMA / (BETA * h)) + &sys.mass * (1.0 / (BETA * h * h));
    let mut e_w = DVector::zeros(n);
    e_w[plant.wheel_dof] = 1.0;
    for k in 0..=steps {
        let t_k = k as f64 * h;
        if k > 0 {
            let u1 = road.height_at(t_k);
            let q_tilde = &q + &qd * h + &qdd * ((0.5 - BETA) * h * h);
            let mut q1 = q_tilde.clone();
            let mut converged = false;
            for _ in 0..MAX_NEWTON_ITERATIONS {
                let qdd1 = (&q1 - &q_tilde) / (BETA * h * h);
                let qd1 = &qd + (&qdd * (1.0 - GAMMA) + &qdd1 * GAMMA) * h;
                let m1 = el.mode_of(&q1, u1);
                let (a, b) = el.correction(&q1, &qd1, u1, m1);
                let mut r = &sys.mass * &qdd1 + &sys.damping * &qd1 + &sys.stiffness * &q1
                    - &sys.road_input * u1;
                r.axpy(-a, &e_w, 1.0);
                r.axpy(-b, &el.line, 1.0);
                let (gq, gv) = el.jacobians(&q1, &qd1, u1);
                let tangent = &k_hat - gq - gv * (GAMMA / (BETA * h));
                let dq = tangent
                    .lu()
                    .solve(&r)
                    .ok_or_else(|| SimulationError::InvalidModel {
                        model: plant.model_name.clone(),
                        reason: format!("singular Newton tangent at t = {t_k} s"),
                    })?;
                q1 -= &dq;
                let scale = q1.amax().max(1e-9);
                if dq.amax() <= 1e-12 * scale {
                    converged = true;
                    break;
                }
            }
            if !converged {
                return Err(SimulationError::InvalidModel {
                    model: plant.model_name.clone(),
                    reason: format!(
                        "Newton's method did not converge in {MAX_NEWTON_ITERATIONS} iterations at t = {t_k} s (raise simulation.output_hz)"
                    ),
                });
            }
            let qdd1 = (&q1 - &q_tilde) / (BETA * h * h);
            let qd1 = &qd + (&qdd * (1.0 - GAMMA) + &qdd1 * GAMMA) * h;
            let m1 = el.mode_of(&q1, u1);
            let (v0, v1) = (el.event_values(&q, u), el.event_values(&q1, u1));
            for i in 0..3 {
                if m1[i] != mode[i] {
                    let frac = (v0[i] / (v0[i] - v1[i])).clamp(0.0, 1.0);
                    events.push(SwitchEvent {
                        t_s: t_k - h + frac * h,
                        element: ELEMENT_NAMES[i],
                        engaged: m1[i],
                    });
                }
            }
            let t0 = t_k - h;
            ledger.work_in_j += 0.5
                * h
                * (plant.tyre_force(&q, u, mode) * road_rate(road, t0)
                    + plant.tyre_force(&q1, u1, m1) * road_rate(road, t_k));
            ledger.dissipated_j += 0.5 * h * (plant.dissipation(&qd) + plant.dissipation(&qd1));
            (q, qd, qdd, u, mode) = (q1, qd1, qdd1, u1, m1);
            stats.integrator_steps += 1;
        }
        let s = Sample {
            t_s: t_k,
            road_m: u,
            q: &q,
            qd: &qd,
            qdd: &qdd,
        };
        if emit(&s, observer, stats)? && k < steps {
            stats.stopped_early = true;
            break;
        }
    }
    ledger.stored_end_j = plant.stored_energy(&q, &qd, u);
    Ok(NonlinearReport {
        events,
        energy: ledger,
    })
}
