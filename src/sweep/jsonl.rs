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
    let mut v = json!({ "wishbone_sweep": {
        "sweep_hash": h.sweep_hash,
        "variants": h.variants,
        "parameters": h.parameters,
        "pareto": h.pareto,
        "columns": columns,
    }});
    if let Some(p) = &h.provenance {
        v["wishbone_sweep"]["provenance"] = serde_json::to_value(p).expect("strings serialise");
    }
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
        provenance: serde_json::from_value(s["provenance"].clone()).ok(),
    };
    header_fn(&header)?;
    for (k, line) in lines.enumerate() {
        let line = line?;
        let at = || format!("{file}: line {}", k + 2);
        let fields =
            raw_fields(&line).ok_or_else(|| anyhow::anyhow!("{}: not a sweep row", at()))?;
        let get = |key: &str| {
            fields
                .iter()
                .find(|(k, _)| k == key)
                .map(|(_, v)| v.as_str())
        };
        // Numbers are parsed from their text (correctly rounded), so a file
        // read and written again is the same file.
        let num = |key: &str| -> anyhow::Result<f64> {
            match get(key) {
                None | Some("null") => Ok(f64::NAN),
                Some(t) => t
                    .parse()
                    .map_err(|_| anyhow::anyhow!("{}: `{key}` is not a number", at())),
            }
        };
        let error = match get("error") {
            None | Some("null") => None,
            Some(t) => Some(
                serde_json::from_str::<String>(t)
                    .map_err(|e| anyhow::anyhow!("{}: `error`: {e}", at()))?,
            ),
        };
        row(Row {
            id: get("id")
                .and_then(|t| t.parse().ok())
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
            pareto: (!header.pareto.is_empty()).then(|| get("pareto") == Some("true")),
            error,
        })?;
    }
    Ok(())
}

/// The end (exclusive) of the JSON string starting at `start` (a `"`).
fn string_end(b: &[u8], start: usize) -> Option<usize> {
    let mut i = start + 1;
    while i < b.len() {
        match b[i] {
            b'\\' => i += 2,
            b'"' => return Some(i + 1),
            _ => i += 1,
        }
    }
    None
}

/// The (key, value text) pairs of a flat JSON object, values unparsed.
fn raw_fields(line: &str) -> Option<Vec<(String, String)>> {
    let b = line.trim().as_bytes();
    let text = line.trim();
    if b.first() != Some(&b'{') {
        return None;
    }
    let mut out = Vec::new();
    let mut i = 1;
    loop {
        while b.get(i)?.is_ascii_whitespace() {
            i += 1;
        }
        if b[i] == b'}' {
            return Some(out);
        }
        let key_end = string_end(b, i)?;
        let key: String = serde_json::from_str(&text[i..key_end]).ok()?;
        i = key_end;
        while b.get(i)?.is_ascii_whitespace() {
            i += 1;
        }
        if b[i] != b':' {
            return None;
        }
        i += 1;
        while b.get(i)?.is_ascii_whitespace() {
            i += 1;
        }
        let value_end = if b[i] == b'"' {
            string_end(b, i)?
        } else {
            i + b[i..].iter().position(|&c| c == b',' || c == b'}')?
        };
        out.push((key, text[i..value_end].trim().to_string()));
        i = value_end;
        while b.get(i)?.is_ascii_whitespace() {
            i += 1;
        }
        match b[i] {
            b',' => i += 1,
            b'}' => return Some(out),
            _ => return None,
        }
    }
}
