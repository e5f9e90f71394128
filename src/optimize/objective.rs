//! The optimisation problem and its objective: the scene's value tree with
//! the free keys set (as `--set` would) and the linked keys following,
//! validated as any scene, its targets read by [`super::metric::read`];
//! the cost is Σ W·(residual/TOL)² over the targets. A variant that does not
//! validate or whose poses the linkage cannot reach has no cost: the
//! optimiser sees [`PENALTY`] there and turns back.

use super::free::Free;
use super::metric::{At, read};
use super::target::Target;
use crate::scene::load::from_table;
use crate::scene::{Scene, SceneKind, overrides};
use crate::sweep::link::{Link, apply_links};

/// The cost the optimiser sees where the objective has no value.
pub const PENALTY: f64 = 1e30;

/// What to optimise.
#[derive(Debug, Clone)]
pub struct Problem {
    /// The scene's name in messages.
    pub file: String,
    /// The scene's value tree, `--set` applied.
    pub table: toml::Table,
    /// The free keys, resolved (their starts set).
    pub free: Vec<Free>,
    /// The linked keys, resolved (their offsets set).
    pub links: Vec<Link>,
    /// The targets.
    pub targets: Vec<Target>,
}

/// One target's reading at a variant.
#[derive(Debug, Clone, PartialEq)]
pub struct Reading {
    /// The value: at a point or the design, the metric; over a range, its mean.
    pub value: f64,
    /// The values over a range (empty for a point).
    pub values: Vec<f64>,
    /// Value less target; over a range the RMS of that (≥ 0).
    pub residual: f64,
    /// |residual| ≤ tolerance.
    pub met: bool,
    /// W·(residual/TOL)².
    pub cost: f64,
}

/// The objective at one variant.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// The free keys' values.
    pub x: Vec<f64>,
    /// The linked keys' values.
    pub linked: Vec<f64>,
    /// Per target.
    pub readings: Vec<Reading>,
    /// The total cost.
    pub cost: f64,
}

/// A problem as the command line gives it.
#[derive(Debug, Clone, Copy)]
pub struct Request<'a> {
    /// The scene's name in messages.
    pub file: &'a str,
    /// The scene text.
    pub text: &'a str,
    /// `--set` overrides.
    pub sets: &'a [String],
    /// `--target` texts.
    pub targets: &'a [String],
    /// `--weight` texts.
    pub weights: &'a [String],
    /// `--free` texts.
    pub free: &'a [String],
    /// `--link` texts.
    pub links: &'a [String],
}

impl Problem {
    /// Parses and checks a request against its scene; every error names
    /// the argument and what is wrong with it.
    pub fn new(req: &Request) -> Result<Problem, String> {
        let mut targets = req
            .targets
            .iter()
            .map(|t| super::target::parse_target(t))
            .collect::<Result<Vec<_>, _>>()?;
        for w in req.weights {
            super::target::apply_weight(&mut targets, w)?;
        }
        let mut free = req
            .free
            .iter()
            .map(|f| super::free::parse_free(f))
            .collect::<Result<Vec<_>, _>>()?;
        let mut links = req
            .links
            .iter()
            .map(|l| crate::sweep::link::parse_link(l))
            .collect::<Result<Vec<_>, _>>()?;
        if targets.is_empty() {
            return Err("give at least one --target METRIC[@AT]=VALUE[±TOL]".into());
        }
        if free.is_empty() {
            return Err("give at least one --free KEY=MIN:MAX".into());
        }
        let table = crate::scene::load::parse_table(req.file, req.text, req.sets)
            .map_err(|e| e.to_string())?;
        super::free::resolve(req.file, &table, &mut free)?;
        let keys: Vec<String> = free.iter().map(|f| f.key.clone()).collect();
        crate::sweep::link::resolve(req.file, &table, &keys, "--free", &mut links)?;
        Ok(Problem {
            file: req.file.to_string(),
            table,
            free,
            links,
            targets,
        })
    }

    /// The free keys' start values.
    pub fn start(&self) -> Vec<f64> {
        self.free.iter().map(|f| f.start).collect()
    }

    /// The `--set` overrides (free, then linked keys) that give the variant
    /// `x` from the problem's table, and the linked keys' values.
    pub fn assignments(&self, x: &[f64]) -> Result<(Vec<String>, Vec<f64>), String> {
        let mut table = self.table.clone();
        let mut sets = Vec::with_capacity(x.len() + self.links.len());
        for (f, v) in self.free.iter().zip(x) {
            let set = format!("{}={v:?}", f.key);
            overrides::apply(&mut table, &set).map_err(|e| format!("--free {}: {e}", f.key))?;
            sets.push(set);
        }
        let linked = apply_links(&mut table, &self.links)?;
        for (l, v) in self.links.iter().zip(&linked) {
            sets.push(format!("{}={v:?}", l.key));
        }
        Ok((sets, linked))
    }

    /// The validated scene of variant `x` and the linked keys' values.
    pub fn scene(&self, x: &[f64]) -> Result<(Scene, Vec<f64>), String> {
        let mut table = self.table.clone();
        for (f, v) in self.free.iter().zip(x) {
            overrides::apply(&mut table, &format!("{}={v:?}", f.key))
                .map_err(|e| format!("--free {}: {e}", f.key))?;
        }
        let linked = apply_links(&mut table, &self.links)?;
        let scene = from_table(&self.file, table).map_err(|e| e.to_string())?;
        Ok((scene, linked))
    }

    /// The objective at `x`; an error says why the variant has none.
    pub fn evaluate(&self, x: &[f64]) -> Result<Evaluation, String> {
        let (scene, linked) = self.scene(x)?;
        self.evaluate_scene(&scene, x.to_vec(), linked)
    }

    /// The targets read on a validated `scene` (variant `x`, `linked`).
    pub fn evaluate_scene(
        &self,
        scene: &Scene,
        x: Vec<f64>,
        linked: Vec<f64>,
    ) -> Result<Evaluation, String> {
        let SceneKind::DoubleWishbone(s) = &scene.kind else {
            return Err(format!(
                "{}: `optimize` needs a `double_wishbone` scene",
                self.file
            ));
        };
        let asks: Vec<_> = self.targets.iter().map(|t| t.ask).collect();
        let values = read(s, &asks)?;
        let mut readings = Vec::with_capacity(values.len());
        for (t, v) in self.targets.iter().zip(values) {
            let r = reading(t, v);
            if !r.cost.is_finite() {
                return Err(format!("--target {}: the metric is undefined here", t.text));
            }
            readings.push(r);
        }
        let cost = readings.iter().map(|r| r.cost).sum();
        Ok(Evaluation {
            x,
            linked,
            readings,
            cost,
        })
    }

    /// The cost the optimiser minimises: the objective, or [`PENALTY`].
    pub fn cost(&self, x: &[f64]) -> f64 {
        self.evaluate(x).map_or(PENALTY, |e| e.cost)
    }
}

/// Target `t` read as `values` (one, or a range's).
fn reading(t: &Target, values: Vec<f64>) -> Reading {
    let n = values.len() as f64;
    let (value, residual, values) = match t.ask.at {
        At::Range(..) => {
            let mean = values.iter().sum::<f64>() / n;
            let ms = values.iter().map(|v| (v - t.value).powi(2)).sum::<f64>() / n;
            (mean, ms.sqrt(), values)
        }
        _ => (values[0], values[0] - t.value, vec![]),
    };
    let scaled = residual / t.tolerance;
    Reading {
        value,
        values,
        residual,
        met: residual.abs() <= t.tolerance,
        cost: t.weight * scaled * scaled,
    }
}

#[cfg(test)]
mod tests {
    use super::super::metric::{Ask, Sweep, find};
    use super::*;

    fn target(metric: &str, at: At, value: f64, tolerance: f64) -> Target {
        Target {
            text: metric.into(),
            ask: Ask {
                metric: find(metric).unwrap(),
                at,
            },
            value,
            tolerance,
            weight: 2.0,
        }
    }

    #[test]
    fn a_range_reads_the_rms_of_its_residual_a_point_its_signed_residual() {
        let t = target("toe_deg", At::Range(Sweep::Bump, -0.01, 0.01), 1.0, 0.5);
        let r = reading(&t, vec![1.0, 2.0, 3.0, 0.0]);
        // residuals 0, 1, 2, −1: RMS √(6/4)
        assert_eq!(r.value, 1.5);
        assert!((r.residual - 1.5f64.sqrt()).abs() < 1e-15);
        assert!((r.cost - 2.0 * 1.5 / 0.25).abs() < 1e-12);
        assert!(!r.met);
        let p = target("camber_deg", At::Design, 1.0, 0.5);
        let r = reading(&p, vec![0.6]);
        assert!((r.residual + 0.4).abs() < 1e-15 && r.met);
    }
}
