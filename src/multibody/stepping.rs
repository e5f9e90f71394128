//! The integration steps of a run (docs/multibody.md §8, eqs 29–30): one
//! stretch of the frozen-mode equations ẏ = (q̇, M⁻¹(Q − h)) by
//! Dormand–Prince with the linkage solved at every evaluation, the watch
//! for poses beyond the linkage's reach (a huge finite rate rejects an
//! overshooting trial step; two failures within 1 ns, each from a sane
//! state, mean the solution is at the limit), and which switching
//! elements left their side (the event test the bisection uses).

use super::model::{Mode, Multibody, OutOfReach, Tracker};
use super::simulate::RoadProfile;
use crate::dynamics::dopri::{DopriError, DormandPrince};
use nalgebra::{DVector, Vector2};

/// Beyond this (m, m/s) a state is taken as made of a failed stage's rates.
pub(super) const SANE_STATE: f64 = 1e6;

/// Watches the evaluations for poses out of the linkage's reach.
#[derive(Debug, Default)]
pub(super) struct ReachWatch {
    /// The last failing evaluation: when, and why.
    pub(super) failure: Option<(f64, OutOfReach)>,
    /// A second failure within 1 ns of the first, each from a sane state (so
    /// from two trial steps, the step shrunk to nanoseconds): the solution is
    /// at the limit.
    pub(super) terminal: bool,
}

/// One integration of the frozen-mode equations from `*t` to `t_end`.
#[allow(clippy::too_many_arguments)]
pub(super) fn advance(
    model: &Multibody,
    road: &dyn RoadProfile,
    tracker: &mut Tracker,
    mode: Mode,
    dp: &mut DormandPrince,
    t: &mut f64,
    y: &mut DVector<f64>,
    t_end: f64,
    watch: &mut ReachWatch,
) -> Result<(), DopriError> {
    if *t >= t_end {
        return Ok(());
    }
    let mut rhs = |tt: f64, yy: &DVector<f64>, dy: &mut DVector<f64>| {
        let q = Vector2::new(yy[0], yy[1]);
        let qd = Vector2::new(yy[2], yy[3]);
        let solved = tracker.motion(model, q[1]);
        let qdd = match &solved {
            Ok(m) => {
                let f = model.forces_in_mode(m, &q, &qd, &road.at(tt), Some(mode));
                model.acceleration(m, &f, qd[1])
            }
            Err(_) => None,
        };
        match qdd {
            Some(a) => {
                dy[0] = qd[0];
                dy[1] = qd[1];
                dy[2] = a[0];
                dy[3] = a[1];
            }
            None => {
                let why = solved.err().unwrap_or(OutOfReach {
                    target_m: q[1],
                    reached_m: q[1],
                    reached_state: crate::kinematics::solver::State::design(),
                    reason: "the mass matrix is singular".into(),
                });
                // a stage after a failed one sees the huge rates in its
                // state: only a failure from a sane state counts
                let sane = yy.iter().all(|v| v.abs() < SANE_STATE);
                let again = sane
                    && watch
                        .failure
                        .as_ref()
                        .is_some_and(|(tf, _)| (tt - tf).abs() <= 1e-9);
                watch.terminal |= again;
                if sane {
                    watch.failure = Some((tt, why));
                }
                // huge but finite: the step is rejected and shrunk; NaN: stop
                dy.fill(if again { f64::NAN } else { 1e20 });
            }
        }
    };
    dp.integrate_to(&mut rhs, t, y, t_end)
}

/// Which elements of the frozen `mode` are off their side at a state
/// vector (eq 30: an engaged element's value ≥ 0, a disengaged one's ≤ 0);
/// none where the pose cannot be solved (the integration reports that).
pub(super) fn off_side(
    model: &Multibody,
    tracker: &mut Tracker,
    road: &dyn RoadProfile,
    t: f64,
    y: &DVector<f64>,
    mode: Mode,
) -> [bool; 3] {
    let q = Vector2::new(y[0], y[1]);
    let qd = Vector2::new(y[2], y[3]);
    match tracker.motion(model, q[1]) {
        Ok(m) => {
            let v = model.event_values(&m, &q, &qd, &road.at(t));
            std::array::from_fn(|i| if mode.0[i] { v[i] < 0.0 } else { v[i] > 0.0 })
        }
        Err(_) => [false; 3],
    }
}
