//! The comfort–road-holding carpet of a sweep as plain data: one point per
//! variant with its a_w, dynamic tire load RMS over static load and travel
//! RMS (one model, one speed), the parameter it is coloured by, and whether
//! it is on the Pareto front. The viewer (`src/viz/sweep.rs`) and figures
//! draw it; nothing here names a drawing library.

use super::table::{Header, Row};

/// One variant on the carpet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CarpetPoint {
    /// The variant id.
    pub id: u64,
    /// a_w, m/s².
    pub a_w_m_s2: f64,
    /// Dynamic tire load RMS over the static load.
    pub tire_load_ratio: f64,
    /// Suspension travel RMS, m.
    pub travel_m: f64,
    /// The value of the colouring parameter.
    pub colour: f64,
    /// On the Pareto front.
    pub pareto: bool,
}

/// The carpet of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Carpet {
    /// The three metric columns: a_w, tire load ratio, travel.
    pub columns: [String; 3],
    /// The colouring parameter (a varied key).
    pub colour_by: String,
    /// The variants that did not fail, in id order.
    pub points: Vec<CarpetPoint>,
}

/// Which columns a carpet reads.
#[derive(Debug, Clone, PartialEq)]
pub struct CarpetSpec {
    metrics: [usize; 3],
    colour: usize,
    carpet: Carpet,
}

impl CarpetSpec {
    /// The carpet of `model` at the sweep's first speed, coloured by varied
    /// key `colour_by` (the first when `None`).
    pub fn new(
        header: &Header,
        model: &str,
        colour_by: Option<&str>,
    ) -> Result<CarpetSpec, String> {
        let prefix = format!("comfort.{model}.");
        let a_w = header
            .metrics
            .iter()
            .find(|c| c.name.starts_with(&prefix) && c.name.ends_with(".a_w_m_s2"))
            .ok_or_else(|| format!("the carpet needs the `comfort` metrics of model `{model}`"))?
            .name
            .clone();
        let stem = a_w.trim_end_matches("a_w_m_s2").to_string();
        let names = [
            a_w,
            format!("{stem}tire_load_rms_ratio"),
            format!("{stem}travel_rms_m"),
        ];
        let metrics = names.clone().map(|n| {
            header
                .metric_index(&n)
                .expect("comfort columns come in threes")
        });
        let colour_by = colour_by.unwrap_or(&header.parameters[0]).to_string();
        let colour = header
            .parameters
            .iter()
            .position(|p| *p == colour_by)
            .ok_or_else(|| format!("--colour-by `{colour_by}` is not a varied key"))?;
        Ok(CarpetSpec {
            metrics,
            colour,
            carpet: Carpet {
                columns: names,
                colour_by,
                points: Vec::new(),
            },
        })
    }

    /// Adds a row (failed variants are left out).
    pub fn push(&mut self, r: &Row) {
        if r.error.is_some() {
            return;
        }
        let [a, t, s] = self.metrics;
        self.carpet.points.push(CarpetPoint {
            id: r.id,
            a_w_m_s2: r.metrics[a],
            tire_load_ratio: r.metrics[t],
            travel_m: r.metrics[s],
            colour: r.parameters[self.colour],
            pareto: r.pareto == Some(true),
        });
    }

    /// The carpet.
    pub fn finish(self) -> Carpet {
        self.carpet
    }
}
