//! The time response of the multibody corner (docs/multibody.md §8,
//! eqs 17, 29): ẏ = (q̇, M⁻¹(Q − h)) with y = (z_b, s, ż_b, ṡ), integrated by
//! the error-controlled Dormand–Prince 5(4) of [`crate::dynamics::dopri`],
//! the linkage solved exactly at every evaluation by continuation from the
//! last pose (so the constraints hold to the solver's 1e-12 m at every
//! step: minimal coordinates have no drift). The run starts at the static
//! equilibrium (plus an optional offset) and reports, at each output time,
//! displacements from that equilibrium, the element forces, the wheel's
//! camber, toe and half-track change and the joint forces.
//!
//! Leaving the reach: an evaluation at a travel the linkage cannot reach
//! returns a huge, finite rate, so the integrator rejects the step and
//! shrinks it; a trial step that only overshot is retried inside the reach.
//! When the solution itself runs into the limit (a second failure within
//! 1 ns of the first, from another trial step), the run stops with [`SimulationError::LeftReach`],
//! which keeps every sample so far.
//!
//! Lift-off and landing of the unilateral tyre and the stops' contacts are
//! located in time (eq 30): which elements are engaged is frozen over each
//! stretch so the right-hand side is smooth; where an event value leaves
//! its side over an output interval, bisection on the integrated solution
//! finds the instant to 1e-12 s and the integration restarts there with the
//! element switched. A spring table's and a damper table's kinks are
//! taken by the error control (shorter steps).

use super::error::ParamsError;
use super::joints::{JointForces, joint_forces};
use super::model::{ELEMENT_NAMES, Mode, Multibody, RoadPoint};
use super::motion::bump;
use super::params::TireContact;
use super::statics::{StaticEquilibrium, static_equilibrium};
use super::stepping::{ReachWatch, advance, off_side};
use crate::dynamics::dopri::{DopriError, DormandPrince};
use crate::kinematics::metrics::metrics;
use nalgebra::{DVector, Vector2};

/// The road under the tyre as a function of time.
pub trait RoadProfile {
    /// Height above the design road plane and its rate at `t_s`.
    fn at(&self, t_s: f64) -> RoadPoint;
}

impl<F: Fn(f64) -> RoadPoint> RoadProfile for F {
    fn at(&self, t_s: f64) -> RoadPoint {
        self(t_s)
    }
}

/// A level road at the design height.
pub fn flat_road(_t_s: f64) -> RoadPoint {
    RoadPoint::default()
}

/// How to run.
#[derive(Debug, Clone, PartialEq)]
pub struct SimSettings {
    /// Simulated time, s.
    pub duration_s: f64,
    /// Output interval, s.
    pub output_dt_s: f64,
    /// Relative tolerance of the integrator.
    pub rtol: f64,
    /// Absolute tolerance (m, m/s).
    pub atol: f64,
    /// Most integrator steps (accepted + rejected) per output interval.
    pub max_steps_per_output: u64,
    /// Start offset from the static equilibrium: (Δq, q̇) in (z_b, s).
    pub initial: Option<(Vector2<f64>, Vector2<f64>)>,
}

impl Default for SimSettings {
    fn default() -> SimSettings {
        SimSettings {
            duration_s: 1.0,
            output_dt_s: 1e-3,
            rtol: 1e-9,
            atol: 1e-12,
            max_steps_per_output: 100_000,
            initial: None,
        }
    }
}

impl SimSettings {
    /// Checks the settings: a duration ≥ 0, an output interval, tolerances
    /// and a step budget > 0, all finite.
    pub fn validate(&self) -> Result<(), ParamsError> {
        for (field, v, strict) in [
            ("simulation.duration_s", self.duration_s, false),
            ("simulation.output_dt_s", self.output_dt_s, true),
            ("simulation.rtol", self.rtol, true),
            ("simulation.atol", self.atol, true),
        ] {
            if !(v.is_finite() && if strict { v > 0.0 } else { v >= 0.0 }) {
                return Err(ParamsError::OutOfRange {
                    field: field.into(),
                    value: v,
                    problem: if strict {
                        "must be a finite number > 0".into()
                    } else {
                        "must be a finite number ≥ 0".into()
                    },
                });
            }
        }
        if self.max_steps_per_output == 0 {
            return Err(ParamsError::OutOfRange {
                field: "simulation.max_steps_per_output".into(),
                value: 0.0,
                problem: "must be at least 1".into(),
            });
        }
        Ok(())
    }
}

/// One output instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t_s: f64,
    /// Road height, m.
    pub road_m: f64,
    /// Generalized coordinates (z_b, s), m.
    pub q: Vector2<f64>,
    /// Their rates, m/s.
    pub qd: Vector2<f64>,
    /// Their accelerations, m/s².
    pub qdd: Vector2<f64>,
    /// Body heave from the static equilibrium, m.
    pub body_displacement_m: f64,
    /// Wheel centre's vertical displacement from the static equilibrium, m.
    pub wheel_displacement_m: f64,
    /// Tyre force less its static load, compression + , N.
    pub tire_force_n: f64,
    /// Spring force along its line (total), compression + , N.
    pub spring_force_n: f64,
    /// Damper force along its line (total), compression + , N.
    pub damper_force_n: f64,
    /// Bump less rebound stop force along the damper's line, compression + , N.
    pub stop_force_n: f64,
    /// Camber angle, deg.
    pub camber_deg: f64,
    /// Toe angle, deg, toe-in +.
    pub toe_deg: f64,
    /// Contact patch's lateral move from design, m.
    pub half_track_change_m: f64,
    /// The joint forces (see [`JointForces`]).
    pub joints: JointForces,
    /// Total energy (eq 15), J.
    pub energy_j: f64,
}

/// Integrator counters.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RunStats {
    /// Accepted steps.
    pub accepted_steps: u64,
    /// Rejected steps.
    pub rejected_steps: u64,
    /// Right-hand side evaluations.
    pub rhs_evaluations: u64,
}

/// The most switches within one output interval.
pub const MAX_EVENTS_PER_OUTPUT: usize = 100;

/// A switch of the unilateral tyre (landing: engaged, lift-off: not) or
/// of a stop (contact: engaged).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SwitchEvent {
    /// When, s (to 1e-12 s).
    pub t_s: f64,
    /// `tyre`, `bump_stop` or `rebound_stop`.
    pub element: &'static str,
    /// Engaged from here on.
    pub engaged: bool,
}

/// A finished (or stopped) run.
#[derive(Debug, Clone, PartialEq)]
pub struct Response {
    /// The static equilibrium the run starts from and measures from.
    pub equilibrium: StaticEquilibrium,
    /// One sample per output time.
    pub samples: Vec<Sample>,
    /// The unilateral tyre's lift-offs and landings and the stops'
    /// contacts, located in time.
    pub events: Vec<SwitchEvent>,
    /// Counters.
    pub stats: RunStats,
}

/// Why a run stopped early; each keeps the samples so far.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimulationError {
    /// No static equilibrium to start from, or bad parameters.
    #[error(transparent)]
    Params(#[from] ParamsError),
    /// The motion runs out of the linkage's reach.
    #[error(
        "at t = {t_s:.6} s the wheel travel leaves the linkage's reach: it reached {reached_m:.6} m toward {target_m:.6} m ({reason}); the {} samples up to there are kept",
        partial.samples.len()
    )]
    LeftReach {
        /// When, s.
        t_s: f64,
        /// The travel asked for, m.
        target_m: f64,
        /// The furthest travel reached, m.
        reached_m: f64,
        /// Why the linkage stops there.
        reason: String,
        /// The run so far.
        partial: Box<Response>,
    },
    /// The integrator gave up (step budget, step size, non-finite state).
    #[error("the integration stopped at t = {t_s:.6} s: {reason}; the {} samples up to there are kept", partial.samples.len())]
    Integrator {
        /// When, s.
        t_s: f64,
        /// What happened.
        reason: String,
        /// The run so far.
        partial: Box<Response>,
    },
}

/// Runs `model` over `road` from its static equilibrium.
pub fn simulate(
    model: &Multibody,
    road: &dyn RoadProfile,
    settings: &SimSettings,
) -> Result<Response, SimulationError> {
    settings.validate()?;
    let eq = static_equilibrium(model)?;
    let mut response = Response {
        equilibrium: eq.clone(),
        samples: Vec::new(),
        events: Vec::new(),
        stats: RunStats::default(),
    };
    let (dq, qd0) = settings
        .initial
        .unwrap_or((Vector2::zeros(), Vector2::zeros()));
    let q0 = eq.q + dq;
    let mut y = DVector::from_vec(vec![q0[0], q0[1], qd0[0], qd0[1]]);
    let switching =
        model.params.tire_contact == TireContact::Unilateral || model.params.stops.is_some();
    let mut mode = match model.motion_at(q0[1]) {
        Ok(m) => model.mode_at(&m, &q0, &qd0, &road.at(0.0)),
        Err(_) => Mode([true, false, false]),
    };
    let new_dp = || {
        DormandPrince::new(
            4,
            settings.rtol,
            settings.atol,
            settings.max_steps_per_output,
        )
    };
    let mut dp = new_dp();
    let mut done = RunStats::default();
    let mut tracker = model.tracker();
    let design = metrics(
        &model.geometry.linkage,
        &crate::kinematics::solver::State::design(),
        &bump(0.0),
    );
    let steps = (settings.duration_s / settings.output_dt_s).round() as u64;
    let mut t = 0.0;
    for k in 0..=steps {
        let t_k = k as f64 * settings.output_dt_s;
        let mut watch = ReachWatch::default();
        let events_before = response.events.len();
        let mut r = Ok(());
        while t < t_k {
            let (t0, y0, dp0) = (t, y.clone(), dp.clone());
            dp.max_steps = dp.accepted_steps + dp.rejected_steps + settings.max_steps_per_output;
            r = advance(
                model,
                road,
                &mut tracker,
                mode,
                &mut dp,
                &mut t,
                &mut y,
                t_k,
                &mut watch,
            );
            if r.is_err()
                || !switching
                || !off_side(model, &mut tracker, road, t, &y, mode).contains(&true)
            {
                break;
            }
            // an element switched within (t0, t]: locate the first switch by
            // bisection on the integrated solution to 1e-12 s, restart there
            let (mut lo, mut hi) = (t0, t);
            let mut at_hi = (y.clone(), dp.clone());
            while hi - lo > 1e-12 * hi.max(1.0) {
                let mid = 0.5 * (lo + hi);
                let (mut tt, mut yy, mut d) = (t0, y0.clone(), dp0.clone());
                let rr = advance(
                    model,
                    road,
                    &mut tracker,
                    mode,
                    &mut d,
                    &mut tt,
                    &mut yy,
                    mid,
                    &mut watch,
                );
                if rr.is_err() {
                    break;
                }
                if off_side(model, &mut tracker, road, mid, &yy, mode).contains(&true) {
                    hi = mid;
                    at_hi = (yy, d);
                } else {
                    lo = mid;
                }
            }
            // the work up to the switch, and the overshoot past it
            let d = &at_hi.1;
            done.accepted_steps += d.accepted_steps + dp.accepted_steps - dp0.accepted_steps;
            done.rejected_steps += d.rejected_steps + dp.rejected_steps - dp0.rejected_steps;
            done.rhs_evaluations += d.rhs_evaluations + dp.rhs_evaluations - dp0.rhs_evaluations;
            let flips = off_side(model, &mut tracker, road, hi, &at_hi.0, mode);
            t = hi;
            y = at_hi.0;
            for (i, flip) in flips.iter().enumerate() {
                if *flip {
                    mode.0[i] = !mode.0[i];
                    response.events.push(SwitchEvent {
                        t_s: hi,
                        element: ELEMENT_NAMES[i],
                        engaged: mode.0[i],
                    });
                }
            }
            if response.events.len() - events_before > MAX_EVENTS_PER_OUTPUT {
                response.stats = done;
                return Err(SimulationError::Integrator {
                    t_s: hi,
                    reason: format!(
                        "the tyre or a stop switches more than {MAX_EVENTS_PER_OUTPUT} times in one output interval (chattering)"
                    ),
                    partial: Box::new(response),
                });
            }
            dp = new_dp();
        }
        response.stats = RunStats {
            accepted_steps: done.accepted_steps + dp.accepted_steps,
            rejected_steps: done.rejected_steps + dp.rejected_steps,
            rhs_evaluations: done.rhs_evaluations + dp.rhs_evaluations,
        };
        if let Err(e) = r {
            let partial = Box::new(response);
            return Err(match watch.failure {
                Some((t_f, why))
                    if watch.terminal || !matches!(e, DopriError::NonFinite { .. }) =>
                {
                    SimulationError::LeftReach {
                        t_s: t_f,
                        target_m: why.target_m,
                        reached_m: why.reached_m,
                        reason: why.reason,
                        partial,
                    }
                }
                _ => SimulationError::Integrator {
                    t_s: t,
                    reason: format!("{e:?}"),
                    partial,
                },
            });
        }
        let q = Vector2::new(y[0], y[1]);
        let qd = Vector2::new(y[2], y[3]);
        let road_k = road.at(t_k);
        let m = match tracker.motion(model, q[1]) {
            Ok(m) => m,
            Err(why) => {
                return Err(SimulationError::LeftReach {
                    t_s: t_k,
                    target_m: why.target_m,
                    reached_m: why.reached_m,
                    reason: why.reason,
                    partial: Box::new(response),
                });
            }
        };
        let f = model.forces_in_mode(&m, &q, &qd, &road_k, Some(mode));
        let qdd = model
            .acceleration(&m, &f, qd[1])
            .unwrap_or_else(|| Vector2::repeat(f64::NAN));
        let joints = joint_forces(model, &m, &f, &qdd, qd[1]);
        let km = metrics(&model.geometry.linkage, &m.state, &bump(q[1]));
        response.samples.push(Sample {
            t_s: t_k,
            road_m: road_k.height_m,
            q,
            qd,
            qdd,
            body_displacement_m: q[0] - eq.q[0],
            wheel_displacement_m: (q[0] + q[1]) - (eq.q[0] + eq.q[1]),
            tire_force_n: f.tire_n - eq.tire_force_n,
            spring_force_n: f.spring_n,
            damper_force_n: f.damper_n,
            stop_force_n: f.stop_n,
            camber_deg: km.camber_rad.to_degrees(),
            toe_deg: km.toe_rad.to_degrees(),
            half_track_change_m: km.contact_patch.y - design.contact_patch.y,
            joints,
            energy_j: model.energy_j(&m, &q, &qd, road_k.height_m),
        });
    }
    Ok(response)
}
