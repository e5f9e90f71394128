//! Sweeps: the linkage solved along bump travel, body roll or rack travel by
//! continuation from the design position (docs/kinematics.md §2.3). Each
//! point starts from its neighbour; a step Newton cannot take is halved (and
//! doubled again after a success), and
//! where even a tiny step fails the sweep stops with an error naming the
//! travel reached and why.

use super::solver::{Input, Linkage, SolveError, State};

/// A sweep that cannot be completed.
#[derive(Debug, Clone, PartialEq)]
pub struct ReachError {
    /// The value asked for (m or rad, as the sweep's parameter).
    pub target: f64,
    /// The last value solved.
    pub reached: f64,
    /// Why it stopped.
    pub reason: String,
}

/// Steps halved at most this often in a row.
const MAX_HALVINGS: usize = 40;
/// Newton solves at most between two requested points.
const MAX_ATTEMPTS: usize = 2000;

/// Solves the linkage at every `values[i]` of the parameter mapped to an
/// input by `input`, by continuation from the design position (parameter 0
/// must give the design input). The result is in the order of `values`.
pub fn sweep(
    linkage: &Linkage,
    values: &[f64],
    input: impl Fn(f64) -> Input,
) -> Result<Vec<State>, ReachError> {
    let (states, mut errors) = sweep_partial(linkage, values, input);
    if errors.is_empty() {
        Ok(states.into_iter().flatten().collect())
    } else {
        Err(errors.swap_remove(0))
    }
}

/// [`sweep`], keeping what can be reached: each side of the design
/// position (the positive values first) walks outward until it cannot go
/// on; the values beyond are `None`, and each side that stopped gives its
/// [`ReachError`] (at most two, the positive side's first).
pub fn sweep_partial(
    linkage: &Linkage,
    values: &[f64],
    input: impl Fn(f64) -> Input,
) -> (Vec<Option<State>>, Vec<ReachError>) {
    let mut out = vec![None; values.len()];
    let mut errors = Vec::new();
    let mut order: Vec<usize> = (0..values.len()).collect();
    order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
    let (neg, pos): (Vec<usize>, Vec<usize>) = order.into_iter().partition(|&i| values[i] < 0.0);
    for side in [pos, neg.into_iter().rev().collect::<Vec<_>>()] {
        let (mut at, mut state) = (0.0, State::design());
        for i in side {
            match walk(linkage, &input, at, &state, values[i]) {
                Ok(s) => state = s,
                Err(e) => {
                    errors.push(e);
                    break;
                }
            }
            at = values[i];
            out[i] = Some(state);
        }
    }
    (out, errors)
}

/// From `state` at parameter `from` to parameter `to`, halving steps as needed.
fn walk(
    linkage: &Linkage,
    input: &impl Fn(f64) -> Input,
    from: f64,
    state: &State,
    to: f64,
) -> Result<State, ReachError> {
    let (mut at, mut x) = (from, *state);
    let full = to - from;
    let mut step = full;
    let (mut halvings, mut attempts) = (0, 0);
    while at != to {
        attempts += 1;
        let next = if (to - at).abs() <= step.abs() {
            to
        } else {
            at + step
        };
        match linkage.solve(&input(next), &x) {
            Ok(solved) => {
                x = solved;
                at = next;
                halvings = 0;
                step = (2.0 * step).abs().min(full.abs()) * full.signum();
            }
            Err(e) => {
                halvings += 1;
                if halvings > MAX_HALVINGS || attempts > MAX_ATTEMPTS {
                    return Err(ReachError {
                        target: to,
                        reached: at,
                        reason: diagnose(linkage, &x, &input(at), e),
                    });
                }
                step /= 2.0;
            }
        }
    }
    Ok(x)
}

/// Says why the linkage cannot go on from `state`.
pub(crate) fn diagnose(linkage: &Linkage, state: &State, input: &Input, e: SolveError) -> String {
    if let (Some(r), SolveError::RockerOverCentre | SolveError::RockerUnreachable { .. }) =
        (linkage.rocker(), e)
    {
        let leverage = r.leverage(&linkage.rod_outer(state), state.theta_rocker);
        let rod = r.kind.as_str();
        return format!(
            "the {rod} and rocker: {e} (rocker at {:.1}° from design, the {rod} at {:.1}° to its inner end's path, 90° is over centre)",
            state.theta_rocker.to_degrees(),
            leverage.clamp(-1.0, 1.0).acos().to_degrees()
        );
    }
    let [lower, upper] = linkage.arm_inclinations(state, input);
    let worst = if lower.abs() > upper.abs() + 1e-9 {
        ("lower", lower)
    } else {
        ("upper", upper)
    };
    let leverage = linkage.steering_leverage(state, input);
    let reason = if worst.1.abs().to_degrees() > 60.0 {
        format!(
            "the {} arm passes over centre ({:.1}° from the road plane)",
            worst.0,
            worst.1.to_degrees()
        )
    } else if leverage < 0.25 {
        format!(
            "the tie rod lines up with the steering arm (steering over centre: the tie rod at {:.1}° to its outer end's path, 90° is over centre)",
            leverage.clamp(-1.0, 1.0).acos().to_degrees()
        )
    } else {
        format!(
            "the tie rod ({:.1} mm) cannot follow the upright (arms at {:.1}° and {:.1}°)",
            linkage.tie_rod_m() * 1e3,
            lower.to_degrees(),
            upper.to_degrees()
        )
    };
    format!("{reason}; {e}")
}
