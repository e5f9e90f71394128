//! The nonlinear path on the rigid model: Dormand–Prince 5(4)
//! ([`crate::dynamics::dopri`]) with event location. Which elements are
//! active (tyre lifted, bump stop, rebound stop) is frozen between
//! switching instants, so each stretch is smooth and integrated to full
//! order; when an event value changes sign over an output interval, the
//! instant is found by the Illinois method on the integrated solution to
//! 10⁻¹² s, the integrator restarts there with the element switched. Two
//! quadratures ride along in the state: the work the road does on the tyre
//! and the energy the dampers dissipate, for the energy balance.

use super::elements::{ELEMENT_NAMES, Mode, SuspensionElements};
use super::{EnergyLedger, NonlinearReport, Plant, SwitchEvent};
use crate::dynamics::dopri::{DopriError, DormandPrince};
use crate::dynamics::observer::{Observer, Sample};
use crate::dynamics::road::RoadInput;
use crate::dynamics::simulate::{RunStats, SimulationError, SimulationSpec, dopri_error};
use nalgebra::DVector;

/// The most switching events one run may have.
pub const MAX_EVENTS: usize = 10_000;
/// The most switching events within one output interval.
pub const MAX_EVENTS_PER_STEP: usize = 100;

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
    let n = plant.n;
    let el = plant.elements;
    let h = 1.0 / spec.output_hz;
    let (q0, qd0) = spec
        .initial
        .clone()
        .unwrap_or_else(|| (DVector::zeros(n), DVector::zeros(n)));
    let mut y = DVector::zeros(2 * n + 2);
    y.rows_mut(0, n).copy_from(&q0);
    y.rows_mut(n, n).copy_from(&qd0);
    let mut mode = el.mode_of(&q0, road.height_at(0.0));
    let stored_start = plant.stored_energy(&q0, &qd0, road.height_at(0.0));
    let mut events = Vec::new();
    let mut t = 0.0;
    let new_dp = || DormandPrince::new(2 * n + 2, spec.rtol, spec.atol, spec.max_steps);
    let mut dp = new_dp();
    let mut done = (0u64, 0u64, 0u64);
    let (mut q, mut qd, mut qdd) = (DVector::zeros(n), DVector::zeros(n), DVector::zeros(n));
    for k in 0..=steps {
        let t_k = k as f64 * h;
        let events_before = events.len();
        while t < t_k {
            let (t0, y0, dp0) = (t, y.clone(), dp.clone());
            let mut rhs = |tt: f64, yy: &DVector<f64>, dy: &mut DVector<f64>| {
                plant.rhs(road, mode, tt, yy, dy)
            };
            let r = dp.integrate_to(&mut rhs, &mut t, &mut y, t_k);
            tally(done, &dp, stats);
            r.map_err(|e| plant.map_err(e))?;
            let flagged = flagged(el, mode, &y, n, road.height_at(t));
            if flagged.is_empty() {
                break;
            }
            // Locate the earliest switching instant in (t0, t].
            let at = |tau: f64| -> Result<(DVector<f64>, DormandPrince), SimulationError> {
                let (mut tt, mut yy, mut d) = (t0, y0.clone(), dp0.clone());
                let mut rhs = |tt: f64, yy: &DVector<f64>, dy: &mut DVector<f64>| {
                    plant.rhs(road, mode, tt, yy, dy)
                };
                if tau > t0 {
                    d.integrate_to(&mut rhs, &mut tt, &mut yy, tau)
                        .map_err(|e| plant.map_err(e))?;
                }
                Ok((yy, d))
            };
            let mut best: Option<(f64, usize)> = None;
            for &i in &flagged {
                let g = |tau: f64| -> Result<f64, SimulationError> {
                    let (yy, _) = at(tau)?;
                    let qq = DVector::from_iterator(n, yy.rows(0, n).iter().copied());
                    let v = el.event_values(&qq, road.height_at(tau))[i];
                    // > 0 once the element has switched
                    Ok(if mode[i] { -v } else { v })
                };
                let t_hi = illinois(&g, t0, t, best.map(|b| b.0))?;
                if best.is_none_or(|b| t_hi < b.0) {
                    best = Some((t_hi, i));
                }
            }
            let (t_e, i) = best.expect("at least one flagged element");
            let (y_e, d_used) = at(t_e)?;
            done.0 += d_used.accepted_steps;
            done.1 += d_used.rejected_steps;
            done.2 += d_used.rhs_evaluations;
            t = t_e;
            y = y_e;
            mode[i] = !mode[i];
            events.push(SwitchEvent {
                t_s: t_e,
                element: ELEMENT_NAMES[i],
                engaged: mode[i],
            });
            if events.len() > MAX_EVENTS || events.len() - events_before > MAX_EVENTS_PER_STEP {
                return Err(SimulationError::InvalidModel {
                    model: plant.model_name.clone(),
                    reason: format!(
                        "the tyre or a stop switches on and off without end near t = {t_e} s ({} switchings; chattering): check the stop rates and the tyre load",
                        events.len()
                    ),
                });
            }
            dp = new_dp();
            tally(done, &dp, stats);
        }
        q.copy_from(&y.rows(0, n));
        qd.copy_from(&y.rows(n, n));
        let u = road.height_at(t_k);
        plant.acceleration(&q, &qd, u, mode, &mut qdd);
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
    let u = road.height_at(t);
    Ok(NonlinearReport {
        events,
        energy: EnergyLedger {
            work_in_j: y[2 * n],
            dissipated_j: y[2 * n + 1],
            stored_start_j: stored_start,
            stored_end_j: plant.stored_energy(&q, &qd, u),
        },
    })
}

/// Steps of the finished integrators (`done`) plus the running one's.
fn tally(done: (u64, u64, u64), dp: &DormandPrince, stats: &mut RunStats) {
    stats.integrator_steps = done.0 + dp.accepted_steps;
    stats.rejected_steps = done.1 + dp.rejected_steps;
    stats.rhs_evaluations = done.2 + dp.rhs_evaluations;
}

/// The elements whose event value disagrees with the frozen mode at `y`.
fn flagged(
    el: &SuspensionElements,
    mode: Mode,
    y: &DVector<f64>,
    n: usize,
    road_m: f64,
) -> Vec<usize> {
    let q = DVector::from_iterator(n, y.rows(0, n).iter().copied());
    el.event_values(&q, road_m)
        .iter()
        .enumerate()
        .filter(|(i, v)| (**v > 0.0) != mode[*i])
        .map(|(i, _)| i)
        .collect()
}

/// The smallest τ in (a, b] with g(τ) > 0, to 10⁻¹² s, given g(a) ≤ 0 <
/// g(b) (Illinois regula falsi on the bracket; bisection steps keep it
/// shrinking). `cap`: an earlier switching already found; τ past it is not
/// needed exactly.
fn illinois(
    g: &dyn Fn(f64) -> Result<f64, SimulationError>,
    a: f64,
    b: f64,
    cap: Option<f64>,
) -> Result<f64, SimulationError> {
    let tol = 1e-12 * b.abs().max(1.0);
    let (mut lo, mut hi) = (a, b);
    let (mut g_lo, mut g_hi) = (g(lo)?.min(0.0), g(hi)?);
    // a root later than one already found need not be located exactly
    if let Some(c) = cap.filter(|c| *c < hi)
        && g(c)? <= 0.0
    {
        return Ok(c + tol);
    }
    let mut side = 0;
    for it in 0..120 {
        if hi - lo <= tol {
            break;
        }
        let mut m = if it % 3 == 2 || g_hi == g_lo {
            0.5 * (lo + hi)
        } else {
            hi - g_hi * (hi - lo) / (g_hi - g_lo)
        };
        if !(m > lo && m < hi) {
            m = 0.5 * (lo + hi);
        }
        let gm = g(m)?;
        if gm > 0.0 {
            hi = m;
            g_hi = gm;
            if side == 1 {
                g_lo *= 0.5;
            }
            side = 1;
        } else {
            lo = m;
            g_lo = gm;
            if side == -1 {
                g_hi *= 0.5;
            }
            side = -1;
        }
    }
    Ok(hi)
}

impl Plant<'_> {
    /// Maps a Dormand–Prince error to the run's error.
    pub fn map_err(&self, e: DopriError) -> SimulationError {
        dopri_error(&self.model_name, self.dof_labels, e)
    }
}
