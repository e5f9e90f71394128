//! Non-dominated variants (the Pareto front) of chosen metrics, minimised
//! (`name`) or maximised (`max:name`): a variant is on the front when no
//! other variant is at least as good in every objective and better in one.
//! Variants that failed or lack an objective value are never on it.
//!
//! Sorting the points lexicographically means no point is dominated by a
//! later one, so one pass comparing each point with the front so far finds
//! the front in O(n·|front|) (Kung, Luccio & Preparata 1975, the simple form).

use super::table::Header;
use std::collections::HashSet;

/// One objective: a metric column, minimised unless `maximise`.
#[derive(Debug, Clone, PartialEq)]
pub struct Objective {
    /// Index among the header's metrics.
    pub metric: usize,
    /// Maximise instead of minimise.
    pub maximise: bool,
}

/// Parses `--pareto` entries against the metric columns.
pub fn objectives(list: &[String], header: &Header) -> Result<Vec<Objective>, String> {
    if list.len() == 1 {
        return Err("--pareto: give at least two metrics, e.g. --pareto a,b".into());
    }
    list.iter()
        .map(|item| {
            let (name, maximise) = match item.strip_prefix("max:") {
                Some(n) => (n, true),
                None => (item.strip_prefix("min:").unwrap_or(item), false),
            };
            header
                .metric_index(name)
                .map(|metric| Objective { metric, maximise })
                .ok_or_else(|| {
                    format!("--pareto: `{name}` is not a metric column of this sweep (see the header of its output)")
                })
        })
        .collect()
}

/// The objective vector of a row's `metrics` (to minimise), or `None` if
/// a value is missing.
pub fn point(objectives: &[Objective], metrics: &[f64]) -> Option<Vec<f64>> {
    let p: Vec<f64> = objectives
        .iter()
        .map(|o| {
            let v = metrics[o.metric];
            if o.maximise { -v } else { v }
        })
        .collect();
    p.iter().all(|v| v.is_finite()).then_some(p)
}

fn dominates(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
}

/// The ids on the front of `points` (id, objective vector to minimise).
pub fn front(mut points: Vec<(u64, Vec<f64>)>) -> HashSet<u64> {
    points.sort_by(|a, b| {
        a.1.iter()
            .zip(&b.1)
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(a.0.cmp(&b.0))
    });
    let mut kept: Vec<(u64, Vec<f64>)> = Vec::new();
    for p in points {
        if !kept.iter().any(|k| dominates(&k.1, &p.1)) {
            kept.push(p);
        }
    }
    kept.into_iter().map(|k| k.0).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the definition checked pair by pair.
    #[test]
    fn front_matches_brute_force() {
        let mut state = 12345u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 33) % 50) as f64
        };
        for dims in [2, 3] {
            let points: Vec<(u64, Vec<f64>)> = (0..300)
                .map(|i| (i, (0..dims).map(|_| next()).collect()))
                .collect();
            let brute: HashSet<u64> = points
                .iter()
                .filter(|p| !points.iter().any(|q| dominates(&q.1, &p.1)))
                .map(|p| p.0)
                .collect();
            assert_eq!(front(points), brute);
        }
        // Equal points are both non-dominated.
        assert_eq!(
            front(vec![
                (0, vec![1.0, 1.0]),
                (1, vec![1.0, 1.0]),
                (2, vec![2.0, 2.0])
            ]),
            HashSet::from([0, 1])
        );
    }
}
