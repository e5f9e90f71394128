//! The comfort–road-holding carpet of a sweep as plain data: one point per
//! variant with its a_w, dynamic tire load RMS over static load and suspension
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
    /// Suspension deflection RMS, m.
    pub deflection_rms_m: f64,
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
            format!("{stem}suspension_deflection_rms_m"),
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
            deflection_rms_m: r.metrics[s],
            colour: r.parameters[self.colour],
            pareto: r.pareto == Some(true),
        });
    }

    /// The carpet.
    pub fn finish(self) -> Carpet {
        self.carpet
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::metrics::Column;

    #[test]
    fn reads_the_first_speed_of_the_model_and_skips_failures() {
        let col = |n: &str, u: &str| Column {
            name: n.into(),
            unit: u.into(),
        };
        let header = Header {
            sweep_hash: "0".into(),
            variants: 3,
            parameters: vec!["a".into(), "b".into()],
            metrics: ["rigid", "fe"]
                .iter()
                .flat_map(|m| {
                    ["80kmh", "120kmh"].iter().flat_map(move |v| {
                        [
                            col(&format!("comfort.{m}.{v}.a_w_m_s2"), "m/s²"),
                            col(&format!("comfort.{m}.{v}.tire_load_rms_ratio"), "1"),
                            col(&format!("comfort.{m}.{v}.suspension_deflection_rms_m"), "m"),
                        ]
                    })
                })
                .collect(),
            pareto: vec![],
            provenance: None,
        };
        let mut spec = CarpetSpec::new(&header, "fe", Some("b")).unwrap();
        let row = |id: u64, error: Option<&str>| Row {
            id,
            parameters: vec![10.0 + id as f64, 20.0 + id as f64],
            metrics: (0..12).map(|k| (id * 100 + k) as f64).collect(),
            pareto: Some(id == 2),
            error: error.map(str::to_string),
        };
        for r in [row(0, None), row(1, Some("buckled")), row(2, None)] {
            spec.push(&r);
        }
        let c = spec.finish();
        assert_eq!(c.columns[0], "comfort.fe.80kmh.a_w_m_s2");
        assert_eq!(c.points.len(), 2);
        let p = c.points[1];
        assert_eq!(
            (p.id, p.a_w_m_s2, p.tire_load_ratio, p.deflection_rms_m),
            (2, 206.0, 207.0, 208.0)
        );
        assert_eq!((p.colour, p.pareto), (22.0, true));
        assert!(CarpetSpec::new(&header, "fe_loaded", None).is_err());
        assert!(CarpetSpec::new(&header, "fe", Some("c")).is_err());
    }
}
