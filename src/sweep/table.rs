//! The rows of a sweep and the header every output file carries: the
//! sweep's hash (so that `wishbone merge` refuses to mix sweeps), the number
//! of variants of the whole sweep, and the columns with their units. Columns
//! in order: `id`, the varied keys, the metrics, `pareto` (with `--pareto`),
//! `error` (empty unless the variant failed; its metrics are then empty).

use super::metrics::Column;
use crate::provenance::Provenance;

/// What a sweep file is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Header {
    /// 16 hex digits identifying the sweep (scene, overrides, design, metrics).
    pub sweep_hash: String,
    /// Variants of the whole sweep (every shard says the same).
    pub variants: u64,
    /// The varied dotted keys.
    pub parameters: Vec<String>,
    /// The metric columns.
    pub metrics: Vec<Column>,
    /// The `--pareto` objectives (`name` minimised, `max:name` maximised), if any.
    pub pareto: Vec<String>,
    /// What the sweep ran from (program version, scene file and digest,
    /// `--set`), when the file records it; not part of a sweep's identity
    /// (the hash is), so shards run from different folders still merge.
    pub provenance: Option<Provenance>,
}

impl Header {
    /// Every column name in file order.
    pub fn column_names(&self) -> Vec<String> {
        let mut out = vec!["id".to_string()];
        out.extend(self.parameters.iter().cloned());
        out.extend(self.metrics.iter().map(|c| c.name.clone()));
        if !self.pareto.is_empty() {
            out.push("pareto".into());
        }
        out.push("error".into());
        out
    }

    /// The unit of each column in file order (`""` where none: the varied keys
    /// carry their unit in the key name, as the scene's keys do).
    pub fn column_units(&self) -> Vec<String> {
        let mut out = vec![String::new()];
        out.extend(self.parameters.iter().map(|_| String::new()));
        out.extend(self.metrics.iter().map(|c| c.unit.clone()));
        if !self.pareto.is_empty() {
            out.push(String::new());
        }
        out.push(String::new());
        out
    }

    /// The same sweep and columns as `other` (the provenance aside).
    pub fn same_columns(&self, other: &Header) -> bool {
        let bare = |h: &Header| Header {
            provenance: None,
            ..h.clone()
        };
        bare(self) == bare(other)
    }

    /// Index of metric `name`.
    pub fn metric_index(&self, name: &str) -> Option<usize> {
        self.metrics.iter().position(|c| c.name == name)
    }
}

/// One variant's row.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The variant id, from 0.
    pub id: u64,
    /// The value of each varied key.
    pub parameters: Vec<f64>,
    /// Each metric (NaN: none — a failed variant, a missing mode, no buckling).
    pub metrics: Vec<f64>,
    /// Non-dominated in the `--pareto` objectives (`None` without `--pareto`).
    pub pareto: Option<bool>,
    /// Why the variant failed.
    pub error: Option<String>,
}

/// FNV-1a, 64 bits: a stable hash of `text` (the same on every platform and build).
pub fn fnv1a(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}
