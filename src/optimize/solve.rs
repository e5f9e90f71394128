//! The search: Nelder–Mead (argmin's [`NelderMead`]; Nelder & Mead 1965,
//! the standard coefficients 1, 2, ½, ½) on the free keys mapped to
//! unbounded coordinates by x = MIN + (MAX − MIN)·(1 + sin u)/2 (the
//! bounds transform of MINUIT, James & Roos 1975), so every trial point
//! lies within the bounds and a bound can be reached exactly. The simplex
//! starts at the scene's values with a step of 0.2 in u (about a tenth of
//! each range); after it collapses the search restarts from the best point
//! with a fresh simplex until a restart no longer improves the cost (a
//! collapsed simplex is Nelder–Mead's known way to stall, Lagarias et al.
//! 1998). Nothing is random: the same problem gives the same result.
//!
//! The optimum is then rounded to six significant digits of each key's
//! range ([`super::free::Free::tidy`]), evaluated there (what is reported
//! and written), and each unmet target is checked against the keys at a
//! bound: a key limits a target when moving it past its bound (by 1 % of
//! its range) would shrink that target's residual.

use super::objective::{Evaluation, PENALTY, Problem};
use argmin::core::{CostFunction, Error, Executor, State};
use argmin::solver::neldermead::NelderMead;
use std::sync::atomic::{AtomicUsize, Ordering};

/// How long the search may go on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// The most objective evaluations (a soft limit: the round in flight ends).
    pub max_evaluations: usize,
}

/// Which bound a key sits on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bound {
    /// MIN.
    Lower,
    /// MAX.
    Upper,
}

impl Bound {
    /// `lower` or `upper`.
    pub fn as_str(self) -> &'static str {
        match self {
            Bound::Lower => "lower",
            Bound::Upper => "upper",
        }
    }
}

/// The result.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// The objective at the scene's own values.
    pub start: Evaluation,
    /// The objective at the (rounded) optimum.
    pub best: Evaluation,
    /// Objective evaluations made.
    pub evaluations: usize,
    /// Nelder–Mead rounds run (1 + restarts).
    pub rounds: usize,
    /// Whether the last round converged (the simplex collapsed) and brought
    /// no further improvement, within the evaluation budget.
    pub converged: bool,
    /// Per free key, the bound it ends on, if any.
    pub at_bound: Vec<Option<Bound>>,
    /// Per target, the free keys (indexes) whose bound keeps it from its
    /// value (empty for a target that is met).
    pub limited_by: Vec<Vec<usize>>,
    /// Per target: unmet, and no free key moves it (a step of 1 % of each
    /// key's range, inward, leaves its residual within 1e-9 of TOL).
    pub unmoved: Vec<bool>,
}

/// Where a key within this share of its range of a bound counts as on it.
const AT_BOUND: f64 = 1e-6;
/// Step of the starting simplex in the transformed coordinates.
const SIMPLEX_STEP: f64 = 0.2;
/// A restart that improves the cost by less than this (relative) ends the search.
const IMPROVEMENT: f64 = 1e-9;
/// Nelder–Mead rounds at most.
const MAX_ROUNDS: usize = 8;

fn to_x(p: &Problem, u: &[f64]) -> Vec<f64> {
    p.free
        .iter()
        .zip(u)
        .map(|(f, &u)| {
            let x = f.min + (f.max - f.min) * (1.0 + u.sin()) / 2.0;
            x.clamp(f.min, f.max)
        })
        .collect()
}

fn to_u(p: &Problem, x: &[f64]) -> Vec<f64> {
    p.free
        .iter()
        .zip(x)
        .map(|(f, &x)| {
            (2.0 * (x - f.min) / (f.max - f.min) - 1.0)
                .clamp(-1.0, 1.0)
                .asin()
        })
        .collect()
}

struct Cost<'a> {
    problem: &'a Problem,
    evaluations: &'a AtomicUsize,
    progress: &'a dyn Fn(usize),
}

impl CostFunction for Cost<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, u: &Vec<f64>) -> Result<f64, Error> {
        let n = self.evaluations.fetch_add(1, Ordering::Relaxed) + 1;
        (self.progress)(n);
        Ok(self.problem.cost(&to_x(self.problem, u)))
    }
}

/// One Nelder–Mead round from `u0`: the best point, its cost and whether
/// the simplex collapsed (rather than running out of iterations).
fn round(
    cost: Cost,
    u0: &[f64],
    max_iters: u64,
    sd_tolerance: f64,
) -> Result<(Vec<f64>, f64, bool), String> {
    let mut simplex = vec![u0.to_vec()];
    for i in 0..u0.len() {
        let mut v = u0.to_vec();
        // step toward the middle of the range (u = 0), so a start on a bound moves off it
        v[i] += if u0[i] > 0.0 {
            -SIMPLEX_STEP
        } else {
            SIMPLEX_STEP
        };
        simplex.push(v);
    }
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(sd_tolerance)
        .map_err(|e| e.to_string())?;
    let res = Executor::new(cost, solver)
        .configure(|s| s.max_iters(max_iters))
        .run()
        .map_err(|e| format!("Nelder–Mead: {e}"))?;
    let state = res.state();
    let best = state
        .get_best_param()
        .cloned()
        .unwrap_or_else(|| u0.to_vec());
    let collapsed = state.get_iter() < max_iters;
    Ok((best, state.get_best_cost(), collapsed))
}

/// Optimises `problem`; `progress` hears the running count of evaluations.
/// Fails when the scene's own values have no objective (a target the
/// start geometry cannot reach).
pub fn optimize(
    problem: &Problem,
    settings: Settings,
    progress: &dyn Fn(usize),
) -> Result<Outcome, String> {
    let x0 = problem.start();
    let start = problem
        .evaluate(&x0)
        .map_err(|e| no_start(problem, &x0, e))?;
    let evaluations = AtomicUsize::new(1);
    let n = x0.len() as u64;
    let mut u = to_u(problem, &x0);
    let mut best_cost = start.cost;
    let (mut rounds, mut converged) = (0, false);
    while rounds < MAX_ROUNDS && evaluations.load(Ordering::Relaxed) < settings.max_evaluations {
        rounds += 1;
        let left = settings
            .max_evaluations
            .saturating_sub(evaluations.load(Ordering::Relaxed)) as u64;
        // an iteration costs one or two evaluations (n + 1 when it shrinks)
        let max_iters = (left / 2).max(n + 1);
        let cost = Cost {
            problem,
            evaluations: &evaluations,
            progress,
        };
        let sd = 1e-12 * best_cost.max(1e-6);
        let (u_new, c, collapsed) = round(cost, &u, max_iters, sd)?;
        let improved = c < best_cost - IMPROVEMENT * best_cost.abs().max(1e-12);
        if c < best_cost {
            u = u_new;
            best_cost = c;
        }
        if !collapsed {
            break;
        }
        if !improved && rounds > 1 {
            converged = true;
            break;
        }
        if best_cost == 0.0 {
            converged = true;
            break;
        }
    }
    let x: Vec<f64> = problem
        .free
        .iter()
        .zip(to_x(problem, &u))
        .map(|(f, x)| f.tidy(x))
        .collect();
    let best = match problem.evaluate(&x) {
        Ok(e) if e.cost <= start.cost => e,
        // the rounding (or an optimum that is no better) keeps the start
        _ => start.clone(),
    };
    let at_bound: Vec<Option<Bound>> = problem
        .free
        .iter()
        .zip(&best.x)
        .map(|(f, &x)| {
            let tol = AT_BOUND * (f.max - f.min);
            if x <= f.min + tol {
                Some(Bound::Lower)
            } else if x >= f.max - tol {
                Some(Bound::Upper)
            } else {
                None
            }
        })
        .collect();
    let limited_by = limits(problem, &best, &at_bound);
    let unmoved = unmoved(problem, &best);
    debug_assert!(best.cost < PENALTY);
    Ok(Outcome {
        start,
        best,
        evaluations: evaluations.load(Ordering::Relaxed),
        rounds,
        converged,
        at_bound,
        limited_by,
        unmoved,
    })
}

/// Per target, whether it is unmet and no free key moves it.
fn unmoved(problem: &Problem, best: &Evaluation) -> Vec<bool> {
    let mut out: Vec<bool> = best.readings.iter().map(|r| !r.met).collect();
    if !out.iter().any(|&u| u) {
        return out;
    }
    for (i, f) in problem.free.iter().enumerate() {
        let step = 0.01 * (f.max - f.min);
        let mut x = best.x.clone();
        let mid = 0.5 * (f.min + f.max);
        x[i] += if x[i] > mid { -step } else { step };
        let Ok(moved) = problem.evaluate(&x) else {
            continue;
        };
        for ((u, now), (then, t)) in out
            .iter_mut()
            .zip(&best.readings)
            .zip(moved.readings.iter().zip(&problem.targets))
        {
            if (then.residual - now.residual).abs() > 1e-9 * t.tolerance {
                *u = false;
            }
        }
    }
    out
}

/// Why the scene as given has no objective: the targets that cannot be
/// read on it, each by name, or the scene's own problem.
fn no_start(problem: &Problem, x0: &[f64], e: String) -> String {
    let mut failing = Vec::new();
    for t in &problem.targets {
        let alone = Problem {
            targets: vec![t.clone()],
            ..problem.clone()
        };
        if let Err(why) = alone.evaluate(x0) {
            failing.push(format!(
                "--target {}: cannot be read on the scene as given, where the optimiser starts: {why}",
                t.text
            ));
        }
    }
    if failing.is_empty() {
        format!("the scene as given has no objective value: {e}")
    } else {
        failing.join("; ")
    }
}

/// Per target, the keys at a bound that keep it from its value.
fn limits(problem: &Problem, best: &Evaluation, at_bound: &[Option<Bound>]) -> Vec<Vec<usize>> {
    let mut out = vec![Vec::new(); problem.targets.len()];
    if best.readings.iter().all(|r| r.met) {
        return out;
    }
    for (i, (f, bound)) in problem.free.iter().zip(at_bound).enumerate() {
        let Some(bound) = bound else { continue };
        let step = 0.01 * (f.max - f.min);
        let mut x = best.x.clone();
        x[i] += match bound {
            Bound::Lower => -step,
            Bound::Upper => step,
        };
        let Ok(past) = problem.evaluate(&x) else {
            continue;
        };
        for (j, (now, then)) in best.readings.iter().zip(&past.readings).enumerate() {
            if !now.met && then.residual.abs() < now.residual.abs() {
                out[j].push(i);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::free::Free;
    use super::*;

    #[test]
    fn the_bounds_transform_maps_onto_the_range_and_back() {
        let p = Problem {
            file: String::new(),
            table: toml::Table::new(),
            free: vec![Free {
                key: "k".into(),
                min: -2.0,
                max: 6.0,
                start: 1.0,
            }],
            links: vec![],
            targets: vec![],
        };
        for x in [-2.0, -1.5, 0.0, 2.0, 5.9, 6.0] {
            let back = to_x(&p, &to_u(&p, &[x]))[0];
            assert!((back - x).abs() < 1e-12, "{x} → {back}");
        }
        for u in [-10.0, -1.0, 0.3, 7.0, 100.0] {
            let x = to_x(&p, &[u])[0];
            assert!((-2.0..=6.0).contains(&x));
        }
        assert_eq!(to_x(&p, &[std::f64::consts::FRAC_PI_2])[0], 6.0);
    }
}
