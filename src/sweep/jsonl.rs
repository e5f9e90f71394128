//! JSON lines sweep files: a first line `{"wishbone_sweep": {…}}` with the
//! sweep hash, the variant count and each column with its unit, then one
//! object per variant with the columns in file order (`null` where there is
//! no value).

use super::metrics::Column;
use super::table::{Header, Row};
use serde_json::{Value, json};
use std::io::{BufRead, Write};

/// Writes the header line.
pub fn write_header(w: &mut dyn Write, h: &Header) -> std::io::Result<()> {
    let columns: Vec<Value> = h
        .column_names()
        .iter()
        .zip(h.column_units())
        .map(|(n, u)| json!({ "name": n, "unit": u }))
        .collect();
    let v = json!({ "wishbone_sweep": {
        "sweep_hash": h.sweep_hash,
        "variants": h.variants,
        "parameters": h.parameters,
        "pareto": h.pareto,
        "columns": columns,
    }});
    writeln!(w, "{v}")
}

fn number(v: f64) -> String {
    if v.is_finite() {
        Value::from(v).to_string()
    } else {
        "null".into()
    }
}

/// Writes one row, keys in column order.
pub fn write_row(w: &mut dyn Write, h: &Header, r: &Row) -> std::io::Result<()> {
    let key = |k: &str| Value::from(k).to_string();
    let mut line = format!("{{\"id\":{}", r.id);
    for (k, v) in h.parameters.iter().zip(&r.parameters) {
        line.push_str(&format!(",{}:{}", key(k), number(*v)));
    }
    for (c, v) in h.metrics.iter().zip(&r.metrics) {
        line.push_str(&format!(",{}:{}", key(&c.name), number(*v)));
    }
    if let Some(p) = r.pareto {
        line.push_str(&format!(",\"pareto\":{p}"));
    }
    let e = r
        .error
        .as_deref()
        .map_or("null".into(), |e| Value::from(e).to_string());
    line.push_str(&format!(",\"error\":{e}}}"));
    writeln!(w, "{line}")
}

/// Reads a JSON lines sweep file: its header, then its rows through `row`.
pub fn read(
    reader: impl BufRead,
    file: &str,
    mut header_fn: impl FnMut(&Header) -> anyhow::Result<()>,
    mut row: impl FnMut(Row) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let mut lines = reader.lines();
    let first = lines
        .next()
        .transpose()?
        .ok_or_else(|| anyhow::anyhow!("{file}: empty file"))?;
    let not_sweep =
        || anyhow::anyhow!("{file}: not a wishbone sweep file (no `wishbone_sweep` first line)");
    let v: Value = serde_json::from_str(&first).map_err(|_| not_sweep())?;
    let s = v.get("wishbone_sweep").ok_or_else(not_sweep)?;
    let strings = |k: &str| -> Vec<String> {
        s[k].as_array()
            .map(|a| {
                a.iter()
                    .filter_map(|x| x.as_str().map(str::to_string))
                    .collect()
            })
            .unwrap_or_default()
    };
    let parameters = strings("parameters");
    let pareto = strings("pareto");
    let columns = s["columns"].as_array().ok_or_else(not_sweep)?;
    let skip = 1 + parameters.len();
    let keep = columns
        .len()
        .saturating_sub(1 + usize::from(!pareto.is_empty()));
    let metrics: Vec<Column> = columns
        .iter()
        .take(keep)
        .skip(skip)
        .map(|c| Column {
            name: c["name"].as_str().unwrap_or_default().to_string(),
            unit: c["unit"].as_str().unwrap_or_default().to_string(),
        })
        .collect();
    let header = Header {
        sweep_hash: s["sweep_hash"].as_str().ok_or_else(not_sweep)?.to_string(),
        variants: s["variants"].as_u64().ok_or_else(not_sweep)?,
        parameters,
        metrics,
        pareto,
    };
    header_fn(&header)?;
    for (k, line) in lines.enumerate() {
        let line = line?;
        let at = || format!("{file}: line {}", k + 2);
        let v: Value = serde_json::from_str(&line).map_err(|e| anyhow::anyhow!("{}: {e}", at()))?;
        let num = |key: &str| -> anyhow::Result<f64> {
            match &v[key] {
                Value::Null => Ok(f64::NAN),
                x => x
                    .as_f64()
                    .ok_or_else(|| anyhow::anyhow!("{}: `{key}` is not a number", at())),
            }
        };
        row(Row {
            id: v["id"]
                .as_u64()
                .ok_or_else(|| anyhow::anyhow!("{}: no `id`", at()))?,
            parameters: header
                .parameters
                .iter()
                .map(|p| num(p))
                .collect::<anyhow::Result<_>>()?,
            metrics: header
                .metrics
                .iter()
                .map(|c| num(&c.name))
                .collect::<anyhow::Result<_>>()?,
            pareto: (!header.pareto.is_empty()).then(|| v["pareto"].as_bool() == Some(true)),
            error: v["error"].as_str().map(str::to_string),
        })?;
    }
    Ok(())
}
