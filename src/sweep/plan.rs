//! A sweep ready to run: the scene parsed once into its value tree, the
//! design, the metric groups and the header. A variant is the tree with the
//! variant's values set (as `--set` would), validated and solved; the rows
//! of an id range are computed in parallel on a rayon pool in chunks and
//! handed on in id order, so the output is the same whatever the thread
//! count and memory stays flat however many variants there are.

use super::design::Design;
use super::metrics::{MetricGroup, MetricOptions, Solved, build_group, group_names};
use super::table::{Header, Row, fnv1a};
use crate::analysis::ride_comfort::RoadClass;
use crate::dynamics::road::RoadProfile;
use crate::scene::build::solve_scene_and_multibody;
use crate::scene::load::{from_table, parse_table};
use crate::scene::{Scene, SceneKind, overrides};
use rayon::prelude::*;
use std::ops::Range;

/// Variants computed per parallel chunk.
pub const CHUNK: u64 = 512;

/// What a sweep is asked to do.
#[derive(Debug, Clone)]
pub struct SweepRequest {
    /// The scene's name in messages.
    pub file: String,
    /// The scene text.
    pub text: String,
    /// `--set` overrides applied before the sweep's values.
    pub sets: Vec<String>,
    /// The design.
    pub design: Design,
    /// The metric groups (`None`: all).
    pub metrics: Option<Vec<String>>,
    /// The comfort group's ISO 8608 class (`None`: the scene's random road, else C).
    pub class: Option<RoadClass>,
    /// `--pareto` objectives.
    pub pareto: Vec<String>,
    /// Points of the comfort grid.
    pub comfort_points: usize,
    /// What the output files record of the sweep's inputs.
    pub provenance: Option<crate::provenance::Provenance>,
}

/// A planned sweep.
pub struct Plan {
    file: String,
    table: toml::Table,
    design: Design,
    groups: Vec<Box<dyn MetricGroup>>,
    /// The header of its output.
    pub header: Header,
    /// The comfort road class.
    pub class: RoadClass,
}

impl Plan {
    /// Parses the scene once, checks every axis and builds the groups on the
    /// base scene. Every error here is a usage error (exit 2).
    pub fn new(req: &SweepRequest) -> Result<Plan, String> {
        let table = parse_table(&req.file, &req.text, &req.sets).map_err(|e| e.to_string())?;
        let mut design = req.design.clone();
        let axes = match &mut design {
            Design::Grid { axes } | Design::Lhs { axes, .. } => axes,
        };
        if axes.is_empty() {
            return Err("give at least one --vary KEY=START:STOP:N".into());
        }
        for (i, a) in axes.iter().enumerate() {
            if axes[..i].iter().any(|b| b.key == a.key) {
                return Err(format!("--vary {}: the key is varied twice", a.key));
            }
        }
        for a in axes.iter_mut() {
            super::spec::check_axis(&req.file, &table, a)?;
        }
        let base = from_table(&req.file, table.clone()).map_err(|e| e.to_string())?;
        let SceneKind::DoubleWishbone(s) = &base.kind else {
            return Err(format!(
                "{}: `sweep` needs a `double_wishbone` scene",
                req.file
            ));
        };
        let class = match (req.class, &s.road) {
            (Some(c), _) => c,
            (None, RoadProfile::Random(r)) => r.class,
            (None, _) => RoadClass::C,
        };
        let (models, multibody) =
            solve_scene_and_multibody(&base).map_err(|e| format!("the base scene: {e}"))?;
        let solved = Solved {
            scene: s,
            models: &models,
            multibody: multibody.as_ref(),
        };
        let names: Vec<String> = match &req.metrics {
            Some(list) => list.clone(),
            None => group_names().iter().map(|s| s.to_string()).collect(),
        };
        let mut groups: Vec<Box<dyn MetricGroup>> = Vec::new();
        for n in &names {
            if groups.iter().any(|g| g.name() == n) {
                return Err(format!("--metrics: `{n}` is listed twice"));
            }
            groups.push(build_group(
                n,
                &solved,
                MetricOptions {
                    class,
                    comfort_points: req.comfort_points,
                },
            )?);
        }
        let metrics: Vec<_> = groups.iter().flat_map(|g| g.columns().to_vec()).collect();
        let mut header = Header {
            sweep_hash: String::new(),
            variants: design.variants(),
            parameters: design.axes().iter().map(|a| a.key.clone()).collect(),
            metrics,
            pareto: req.pareto.clone(),
            provenance: req.provenance.clone(),
        };
        super::pareto::objectives(&header.pareto, &header)?;
        let identity = format!(
            "wishbone {}\nscene {}\nset {:?}\ndesign {}\nmetrics {:?}\nclass {:?}\ncomfort points {}\npareto {:?}\ncolumns {:?}",
            env!("CARGO_PKG_VERSION"),
            req.text,
            req.sets,
            design.canonical(),
            names,
            class,
            req.comfort_points,
            req.pareto,
            header.column_names()
        );
        header.sweep_hash = fnv1a(&identity);
        Ok(Plan {
            file: req.file.clone(),
            table,
            design,
            groups,
            header,
            class,
        })
    }

    /// The design.
    pub fn design(&self) -> &Design {
        &self.design
    }

    /// The validated scene of variant `id`.
    pub fn scene(&self, id: u64) -> Result<Scene, String> {
        let mut table = self.table.clone();
        for (a, v) in self.design.axes().iter().zip(self.design.values(id)) {
            overrides::apply(&mut table, &a.assignment(v))
                .map_err(|e| format!("{}: {e}", a.key))?;
        }
        from_table(&self.file, table).map_err(|e| e.to_string())
    }

    /// The `--set` overrides that give variant `id` from the base scene.
    pub fn assignments(&self, id: u64) -> Vec<String> {
        self.design
            .axes()
            .iter()
            .zip(self.design.values(id))
            .map(|(a, v)| a.assignment(v))
            .collect()
    }

    fn metrics(&self, id: u64) -> Result<Vec<f64>, String> {
        let scene = self.scene(id)?;
        let SceneKind::DoubleWishbone(s) = &scene.kind else {
            return Err("not a double_wishbone scene".into());
        };
        let (models, multibody) = solve_scene_and_multibody(&scene).map_err(|e| e.to_string())?;
        let solved = Solved {
            scene: s,
            models: &models,
            multibody: multibody.as_ref(),
        };
        let mut out = Vec::with_capacity(self.header.metrics.len());
        for g in &self.groups {
            g.evaluate(&solved, &mut out)?;
        }
        Ok(out)
    }

    /// The row of variant `id`; a failure is a row with its error.
    pub fn row(&self, id: u64) -> Row {
        let parameters = self.design.values(id);
        let (metrics, error) = match self.metrics(id) {
            Ok(m) => (m, None),
            Err(e) => (
                vec![f64::NAN; self.header.metrics.len()],
                Some(e.replace(['\n', '\r'], " ")),
            ),
        };
        Row {
            id,
            parameters,
            metrics,
            pareto: (!self.header.pareto.is_empty()).then_some(false),
            error,
        }
    }

    /// Computes `ids` on `pool` and passes each row, in id order, to `sink`;
    /// `progress` gets the number of rows done after each chunk.
    pub fn run(
        &self,
        ids: Range<u64>,
        pool: &rayon::ThreadPool,
        mut sink: impl FnMut(Row) -> anyhow::Result<()>,
        mut progress: impl FnMut(u64),
    ) -> anyhow::Result<()> {
        let mut start = ids.start;
        while start < ids.end {
            let end = (start + CHUNK).min(ids.end);
            let rows: Vec<Row> = pool.install(|| {
                (start as usize..end as usize)
                    .into_par_iter()
                    .map(|id| self.row(id as u64))
                    .collect()
            });
            for r in rows {
                sink(r)?;
            }
            progress(end - start);
            start = end;
        }
        Ok(())
    }
}
