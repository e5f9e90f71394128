//! Running a model over a road: the spec of a run, the choice of integrator,
//! and the loop that hands each output step to an [`Observer`] (thesis
//! Section 3.5.2, eqs 3.42–3.47: from rest unless initial conditions are
//! given).

use super::dopri::{DopriError, DormandPrince};
use super::exact::ExactDiscretisation;
use super::newmark::{Newmark, NewmarkState};
use super::nonlinear::{NonlinearReport, Plant, event_dopri, newmark_newton};
use super::observer::{Observer, Sample};
use super::road::{RoadError, RoadInput};
use super::system::LinearSystem;
use crate::model::Model;
use nalgebra::DVector;
use std::fmt;

/// The most output steps one run may have (10⁸).
pub const MAX_OUTPUT_STEPS: f64 = 1e8;
/// The highest output rate accepted, Hz.
pub const MAX_OUTPUT_HZ: f64 = 1e7;

/// Which integrator runs the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IntegratorKind {
    /// Exact modal discretisation with a first-order hold of the road input
    /// ([`super::exact`]); the default.
    Exact,
    /// Adaptive Dormand–Prince 5(4), ode45's method ([`super::dopri`]).
    Rk45,
    /// Newmark average acceleration, one step per output step ([`super::newmark`]).
    Newmark,
    /// `exact` for a Rayleigh-damped linear model; otherwise `rk45` (with
    /// event location when nonlinear) for the rigid model and `newmark`
    /// (with Newton iterations when nonlinear) for the FE models.
    Auto,
}

impl IntegratorKind {
    /// The name used on the command line and in JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            IntegratorKind::Exact => "exact",
            IntegratorKind::Rk45 => "rk45",
            IntegratorKind::Newmark => "newmark",
            IntegratorKind::Auto => "auto",
        }
    }

    /// The integrator `model` runs with: `Auto` resolved as documented there.
    pub fn resolve(self, model: &Model) -> IntegratorKind {
        match self {
            IntegratorKind::Auto if model.is_rayleigh_only() => IntegratorKind::Exact,
            IntegratorKind::Auto if model.kind == crate::model::ModelKind::Rigid => {
                IntegratorKind::Rk45
            }
            IntegratorKind::Auto => IntegratorKind::Newmark,
            k => k,
        }
    }

    /// Parses `exact`, `rk45`, `newmark` or `auto`.
    pub fn parse(name: &str) -> Option<IntegratorKind> {
        [
            IntegratorKind::Exact,
            IntegratorKind::Rk45,
            IntegratorKind::Newmark,
            IntegratorKind::Auto,
        ]
        .into_iter()
        .find(|k| k.as_str() == name)
    }
}

/// What to simulate and how.
#[derive(Debug, Clone)]
pub struct SimulationSpec {
    /// Simulated time, s.
    pub duration_s: f64,
    /// Output samples per second, Hz; outputs are at t = k/output_hz, k = 0…⌊T·f⌋.
    pub output_hz: f64,
    /// The integrator.
    pub integrator: IntegratorKind,
    /// Relative tolerance (Rk45 only).
    pub rtol: f64,
    /// Absolute tolerance, m and m/s (Rk45 only).
    pub atol: f64,
    /// Step budget of Rk45 (accepted + rejected steps).
    pub max_steps: u64,
    /// Initial (q, q̇); `None` starts from rest.
    pub initial: Option<(DVector<f64>, DVector<f64>)>,
}

impl Default for SimulationSpec {
    /// 5 s at 1 kHz, exact, rtol 1e-6, atol 1e-9, 10⁷ steps, from rest.
    fn default() -> Self {
        SimulationSpec {
            duration_s: 5.0,
            output_hz: 1000.0,
            integrator: IntegratorKind::Exact,
            rtol: 1e-6,
            atol: 1e-9,
            max_steps: 10_000_000,
            initial: None,
        }
    }
}

/// What a run cost.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RunStats {
    /// Samples handed to the observer (including t = 0).
    pub output_steps: u64,
    /// Integrator steps taken: accepted steps for Rk45, output intervals for
    /// the fixed-step methods.
    pub integrator_steps: u64,
    /// Rejected Rk45 steps (0 for the others).
    pub rejected_steps: u64,
    /// Evaluations of the right-hand side (Rk45 only; 0 for the others).
    pub rhs_evaluations: u64,
    /// Whether the observer stopped the run before its end.
    pub stopped_early: bool,
}

/// Why a run failed. Every message names what and where.
#[derive(Debug, Clone, PartialEq)]
pub enum SimulationError {
    /// The spec asks for something unreasonable.
    InvalidSpec(String),
    /// The model's matrices cannot be simulated.
    InvalidModel {
        /// Model name.
        model: String,
        /// What is wrong.
        reason: String,
    },
    /// The road input is invalid.
    InvalidRoad(RoadError),
    /// A value became NaN or infinite.
    NonFinite {
        /// Model name.
        model: String,
        /// Time, s.
        t_s: f64,
        /// Which quantity, e.g. `velocity of dof 3 (v2)`.
        channel: String,
    },
    /// Rk45 needed more steps than allowed.
    StepBudgetExceeded {
        /// Model name.
        model: String,
        /// Where it stopped, s.
        t_s: f64,
        /// The budget.
        max_steps: u64,
    },
    /// Rk45's step fell below the time resolution.
    StepSizeTooSmall {
        /// Model name.
        model: String,
        /// Where, s.
        t_s: f64,
        /// The step, s.
        h_s: f64,
    },
}

impl fmt::Display for SimulationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimulationError::InvalidSpec(s) => write!(f, "invalid simulation spec: {s}"),
            SimulationError::InvalidModel { model, reason } => {
                write!(f, "model `{model}` cannot be simulated: {reason}")
            }
            SimulationError::InvalidRoad(s) => write!(f, "invalid road input: {s}"),
            SimulationError::NonFinite {
                model,
                t_s,
                channel,
            } => write!(f, "model `{model}`: {channel} is not finite at t = {t_s} s"),
            SimulationError::StepBudgetExceeded {
                model,
                t_s,
                max_steps,
            } => write!(
                f,
                "model `{model}`: rk45 exceeded its budget of {max_steps} steps at t = {t_s} s (the system is probably stiff; use the exact integrator or raise simulation.max_steps)"
            ),
            SimulationError::StepSizeTooSmall { model, t_s, h_s } => write!(
                f,
                "model `{model}`: rk45 step size {h_s:e} s too small at t = {t_s} s"
            ),
        }
    }
}

impl std::error::Error for SimulationError {}

/// Validates the spec against the model; returns the number of output intervals.
fn check_spec(model: &Model, spec: &SimulationSpec) -> Result<u64, SimulationError> {
    let bad = |s: String| Err(SimulationError::InvalidSpec(s));
    if !(spec.duration_s.is_finite() && spec.duration_s > 0.0) {
        return bad(format!(
            "duration_s = {} must be finite and > 0",
            spec.duration_s
        ));
    }
    if !(spec.output_hz.is_finite() && spec.output_hz > 0.0 && spec.output_hz <= MAX_OUTPUT_HZ) {
        return bad(format!(
            "output_hz = {} must satisfy 0 < output_hz ≤ {MAX_OUTPUT_HZ:e}",
            spec.output_hz
        ));
    }
    let steps = (spec.duration_s * spec.output_hz + 1e-9).floor();
    if steps < 1.0 {
        return bad(format!(
            "duration_s · output_hz = {} gives no output step; need ≥ 1",
            spec.duration_s * spec.output_hz
        ));
    }
    if steps > MAX_OUTPUT_STEPS {
        return bad(format!(
            "duration_s · output_hz = {steps:e} output steps exceeds the limit {MAX_OUTPUT_STEPS:e}"
        ));
    }
    if spec.integrator.resolve(model) == IntegratorKind::Rk45 {
        if !(spec.rtol.is_finite()
            && spec.rtol > 0.0
            && spec.rtol < 1.0
            && spec.atol.is_finite()
            && spec.atol > 0.0)
        {
            return bad(format!(
                "rk45 needs 0 < rtol < 1 and atol > 0 (got rtol = {}, atol = {})",
                spec.rtol, spec.atol
            ));
        }
        if spec.max_steps == 0 {
            return bad("rk45 needs max_steps ≥ 1".into());
        }
    }
    if let Some((q0, qd0)) = &spec.initial {
        let n = model.dof_count();
        if q0.len() != n || qd0.len() != n {
            return bad(format!(
                "initial conditions have {} and {} entries; model `{}` has {n} dofs",
                q0.len(),
                qd0.len(),
                model.name
            ));
        }
    }
    Ok(steps as u64)
}

/// `"{what} of dof {i} ({label})"`: a coordinate named for a message.
fn dof_channel(dof_labels: &[String], what: &str, i: usize) -> String {
    let label = dof_labels
        .get(i)
        .map(|l| format!(" ({l})"))
        .unwrap_or_default();
    format!("{what} of dof {i}{label}")
}

/// A Dormand–Prince error as the run's error, for the model `model_name`
/// with coordinates `dof_labels` (the state is displacements, then
/// velocities).
pub(crate) fn dopri_error(
    model_name: &str,
    dof_labels: &[String],
    e: DopriError,
) -> SimulationError {
    let model = model_name.to_string();
    match e {
        DopriError::StepBudgetExceeded { t_s, max_steps } => SimulationError::StepBudgetExceeded {
            model,
            t_s,
            max_steps,
        },
        DopriError::StepSizeTooSmall { t_s, h_s } => {
            SimulationError::StepSizeTooSmall { model, t_s, h_s }
        }
        DopriError::NonFinite { t_s, index } => {
            let n = dof_labels.len();
            let channel = if index < n {
                dof_channel(dof_labels, "displacement", index)
            } else {
                dof_channel(dof_labels, "velocity", index - n)
            };
            SimulationError::NonFinite {
                model,
                t_s,
                channel,
            }
        }
    }
}

/// Finds the first non-finite entry of the sample, naming it.
fn check_finite(model: &Model, s: &Sample) -> Result<(), SimulationError> {
    if !s.road_m.is_finite() {
        return Err(SimulationError::NonFinite {
            model: model.name.clone(),
            t_s: s.t_s,
            channel: "road_m".into(),
        });
    }
    for (what, v) in [
        ("displacement", s.q),
        ("velocity", s.qd),
        ("acceleration", s.qdd),
    ] {
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(SimulationError::NonFinite {
                model: model.name.clone(),
                t_s: s.t_s,
                channel: dof_channel(&model.dof_labels, what, i),
            });
        }
    }
    Ok(())
}

/// Hands a sample to the observer after the finite check; `true` to stop.
fn emit(
    model: &Model,
    observer: &mut dyn Observer,
    s: &Sample,
    stats: &mut RunStats,
) -> Result<bool, SimulationError> {
    check_finite(model, s)?;
    stats.output_steps += 1;
    Ok(observer.observe(s).is_break())
}

/// Simulates `model` driven by `road` as `spec` says, handing every output
/// step to `observer`.
pub fn simulate(
    model: &Model,
    road: &RoadInput,
    spec: &SimulationSpec,
    observer: &mut dyn Observer,
) -> Result<RunStats, SimulationError> {
    simulate_reporting(model, road, spec, observer).map(|(stats, _)| stats)
}

/// [`simulate`], also returning what the nonlinear path found (switching
/// instants, energy balance) when the model is nonlinear.
pub fn simulate_reporting(
    model: &Model,
    road: &RoadInput,
    spec: &SimulationSpec,
    observer: &mut dyn Observer,
) -> Result<(RunStats, Option<NonlinearReport>), SimulationError> {
    let steps = check_spec(model, spec)?;
    road.validate().map_err(SimulationError::InvalidRoad)?;
    let system = LinearSystem::new(model).map_err(|e| SimulationError::InvalidModel {
        model: model.name.clone(),
        reason: e.to_string(),
    })?;
    let kind = spec.integrator.resolve(model);
    if kind == IntegratorKind::Exact && !model.is_rayleigh_only() {
        return Err(SimulationError::InvalidModel {
            model: model.name.clone(),
            reason: "the exact integrator needs Rayleigh damping and linear elements; this model has a damper, stops or a unilateral tyre (use `auto`, `rk45` or `newmark`)".into(),
        });
    }
    if model.is_nonlinear() {
        let plant = Plant::new(model, &system)?;
        let mut stats = RunStats::default();
        let mut emit_fn =
            |s: &Sample, obs: &mut dyn Observer, st: &mut RunStats| emit(model, obs, s, st);
        let report = if kind == IntegratorKind::Rk45 {
            event_dopri::run(
                &plant,
                road,
                spec,
                steps,
                observer,
                &mut emit_fn,
                &mut stats,
            )?
        } else {
            newmark_newton::run(
                &plant,
                road,
                spec,
                steps,
                observer,
                &mut emit_fn,
                &mut stats,
            )?
        };
        return Ok((stats, Some(report)));
    }
    let n = system.dof_count();
    let (q0, qd0) = spec
        .initial
        .clone()
        .unwrap_or_else(|| (DVector::zeros(n), DVector::zeros(n)));
    let h = 1.0 / spec.output_hz;
    let time = |k: u64| k as f64 * h;
    let mut stats = RunStats::default();
    let (mut q, mut qd, mut qdd) = (q0.clone(), qd0.clone(), DVector::zeros(n));
    match kind {
        IntegratorKind::Exact | IntegratorKind::Auto => {
            let exact =
                ExactDiscretisation::new(&system, model.damping.a1_per_s, model.damping.a2_s, h)
                    .map_err(|e| SimulationError::InvalidModel {
                        model: model.name.clone(),
                        reason: e.to_string(),
                    })?;
            let mut z = exact.modal_state(&q0, &qd0);
            if n > crate::linalg::DENSE_MAX_DOFS {
                let mut emit_fn =
                    |s: &Sample, obs: &mut dyn Observer, st: &mut RunStats| emit(model, obs, s, st);
                super::exact_batch::run(
                    &exact,
                    road,
                    h,
                    steps,
                    z,
                    observer,
                    &mut stats,
                    &mut emit_fn,
                )?;
                return Ok((stats, None));
            }
            let mut work = [DVector::zeros(n), DVector::zeros(n), DVector::zeros(n)];
            let mut u = road.height_at(0.0);
            for k in 0..=steps {
                if k > 0 {
                    let u1 = road.height_at(time(k));
                    exact.step(&mut z, u, u1);
                    u = u1;
                    stats.integrator_steps += 1;
                }
                exact.physical(&z, u, &mut q, &mut qd, &mut qdd, &mut work);
                let s = Sample {
                    t_s: time(k),
                    road_m: u,
                    q: &q,
                    qd: &qd,
                    qdd: &qdd,
                };
                if emit(model, observer, &s, &mut stats)? && k < steps {
                    stats.stopped_early = true;
                    break;
                }
            }
        }
        IntegratorKind::Newmark => {
            let newmark = Newmark::new(&system, h).map_err(|e| SimulationError::InvalidModel {
                model: model.name.clone(),
                reason: e.to_string(),
            })?;
            system.acceleration(&q0, &qd0, road.height_at(0.0), &mut qdd);
            let mut st = NewmarkState {
                q: q0,
                qd: qd0,
                qdd,
            };
            for k in 0..=steps {
                let u = road.height_at(time(k));
                if k > 0 {
                    newmark.step(&system, &mut st, u);
                    stats.integrator_steps += 1;
                }
                let s = Sample {
                    t_s: time(k),
                    road_m: u,
                    q: &st.q,
                    qd: &st.qd,
                    qdd: &st.qdd,
                };
                if emit(model, observer, &s, &mut stats)? && k < steps {
                    stats.stopped_early = true;
                    break;
                }
            }
        }
        IntegratorKind::Rk45 => run_rk45(model, &system, road, spec, steps, observer, &mut stats)?,
    }
    Ok((stats, None))
}

/// The Rk45 loop on the first-order form y = [q; q̇] (eqs 3.43–3.46).
fn run_rk45(
    model: &Model,
    sys: &LinearSystem,
    road: &RoadInput,
    spec: &SimulationSpec,
    steps: u64,
    observer: &mut dyn Observer,
    stats: &mut RunStats,
) -> Result<(), SimulationError> {
    let n = sys.dof_count();
    let h = 1.0 / spec.output_hz;
    let mut rhs = |t: f64, y: &DVector<f64>, dy: &mut DVector<f64>| {
        let (q, qd) = (y.rows(0, n), y.rows(n, n));
        dy.rows_mut(0, n).copy_from(&qd);
        let mut acc = dy.rows_mut(n, n);
        acc.copy_from(&sys.minv_r);
        acc *= road.height_at(t);
        acc.gemv(-1.0, &sys.minv_k, &q, 1.0);
        acc.gemv(-1.0, &sys.minv_c, &qd, 1.0);
    };
    let (q0, qd0) = spec
        .initial
        .clone()
        .unwrap_or_else(|| (DVector::zeros(n), DVector::zeros(n)));
    let mut y = DVector::zeros(2 * n);
    y.rows_mut(0, n).copy_from(&q0);
    y.rows_mut(n, n).copy_from(&qd0);
    let mut dp = DormandPrince::new(2 * n, spec.rtol, spec.atol, spec.max_steps);
    let (mut q, mut qd, mut qdd) = (DVector::zeros(n), DVector::zeros(n), DVector::zeros(n));
    let mut t = 0.0;
    let map_err = |e: DopriError| dopri_error(&model.name, &model.dof_labels, e);
    for k in 0..=steps {
        let t_k = k as f64 * h;
        let result = if k > 0 {
            dp.integrate_to(&mut rhs, &mut t, &mut y, t_k)
        } else {
            Ok(())
        };
        stats.integrator_steps = dp.accepted_steps;
        stats.rejected_steps = dp.rejected_steps;
        stats.rhs_evaluations = dp.rhs_evaluations;
        result.map_err(map_err)?;
        q.copy_from(&y.rows(0, n));
        qd.copy_from(&y.rows(n, n));
        let u = road.height_at(t_k);
        sys.acceleration(&q, &qd, u, &mut qdd);
        let s = Sample {
            t_s: t_k,
            road_m: u,
            q: &q,
            qd: &qd,
            qdd: &qdd,
        };
        if emit(model, observer, &s, stats)? && k < steps {
            stats.stopped_early = true;
            break;
        }
    }
    Ok(())
}
