//! CSV sweep files: `#` comment lines (the sweep hash and variant count; the
//! provenance, `# key: value`; the unit of each column), the header, then one row per variant. Numbers in
//! shortest round-trip form, empty cells where there is no value, the error
//! quoted. Readers skip `#` lines (`pandas.read_csv(f, comment="#")`).

use super::metrics::Column;
use super::table::{Header, Row};
use std::io::{BufRead, Write};

/// Writes the header lines.
pub fn write_header(w: &mut dyn Write, h: &Header) -> std::io::Result<()> {
    writeln!(
        w,
        "# wishbone sweep sweep_hash={} variants={} parameters={} pareto={}",
        h.sweep_hash,
        h.variants,
        h.parameters.len(),
        h.pareto.join(",")
    )?;
    if let Some(p) = &h.provenance {
        p.write_csv_lines(w)?;
    }
    writeln!(w, "# units,{}", h.column_units()[1..].join(","))?;
    writeln!(w, "{}", h.column_names().join(","))
}

/// Plain decimal notation, the shortest that reads back as the same f64;
/// empty for a missing value.
fn number(v: f64) -> String {
    if v.is_nan() {
        String::new()
    } else {
        format!("{v}")
    }
}

fn quote(text: &str) -> String {
    format!("\"{}\"", text.replace('"', "\"\""))
}

/// Writes one row.
pub fn write_row(w: &mut dyn Write, r: &Row) -> std::io::Result<()> {
    let mut line = r.id.to_string();
    for v in r.parameters.iter().chain(&r.metrics) {
        line.push(',');
        line.push_str(&number(*v));
    }
    if let Some(p) = r.pareto {
        line.push(',');
        line.push_str(if p { "true" } else { "false" });
    }
    line.push(',');
    if let Some(e) = &r.error {
        line.push_str(&quote(e));
    }
    writeln!(w, "{line}")
}

/// Splits a CSV line with `"…"` fields (`""` inside for a quote).
fn split(line: &str) -> Vec<String> {
    let mut out = vec![String::new()];
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', false) => quoted = true,
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                out.last_mut().expect("one field").push('"');
            }
            ('"', true) => quoted = false,
            (',', false) => out.push(String::new()),
            (c, _) => out.last_mut().expect("one field").push(c),
        }
    }
    out
}

/// Reads a CSV sweep file: its header, then its rows through `row`.
pub fn read(
    reader: impl BufRead,
    file: &str,
    mut header_fn: impl FnMut(&Header) -> anyhow::Result<()>,
    mut row: impl FnMut(Row) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let mut lines = reader.lines();
    let mut next = |what: &str| -> anyhow::Result<String> {
        lines
            .next()
            .transpose()?
            .ok_or_else(|| anyhow::anyhow!("{file}: not a wishbone sweep file (no {what})"))
    };
    let first = next("header")?;
    let meta = first.strip_prefix("# wishbone sweep ").ok_or_else(|| {
        anyhow::anyhow!("{file}: not a wishbone sweep file (no `# wishbone sweep` line)")
    })?;
    let field = |k: &str| {
        meta.split(' ')
            .find_map(|p| p.strip_prefix(&format!("{k}=")))
            .map(str::to_string)
            .ok_or_else(|| anyhow::anyhow!("{file}: the sweep line has no `{k}=`"))
    };
    let sweep_hash = field("sweep_hash")?;
    let variants: u64 = field("variants")?
        .parse()
        .map_err(|_| anyhow::anyhow!("{file}: `variants=` is not a whole number"))?;
    let np: usize = field("parameters")?
        .parse()
        .map_err(|_| anyhow::anyhow!("{file}: `parameters=` is not a whole number"))?;
    let pareto_text = field("pareto")?;
    let pareto: Vec<String> = if pareto_text.is_empty() {
        Vec::new()
    } else {
        pareto_text.split(',').map(str::to_string).collect()
    };
    let mut units_line = next("units line")?;
    let mut provenance_lines = Vec::new();
    while !units_line.starts_with("# units,") && units_line.starts_with("# ") {
        provenance_lines.push(units_line);
        units_line = next("units line")?;
    }
    let units: Vec<String> = split(units_line.strip_prefix("# units,").ok_or_else(|| {
        anyhow::anyhow!("{file}: no `# units,…` line after the `#` lines of the header")
    })?);
    let names = split(&next("column names")?);
    let extra = 2 + usize::from(!pareto.is_empty());
    anyhow::ensure!(
        names.len() == units.len() + 1 && names.len() >= extra && names[0] == "id",
        "{file}: the column names do not match the units line"
    );
    let tail = names.len() - 1 - usize::from(!pareto.is_empty());
    anyhow::ensure!(
        np < tail,
        "{file}: `parameters={np}` does not fit the columns"
    );
    let first_metric = 1 + np;
    let header = Header {
        sweep_hash,
        variants,
        parameters: names[1..first_metric].to_vec(),
        metrics: (first_metric..tail)
            .map(|i| Column {
                name: names[i].clone(),
                unit: units[i - 1].clone(),
            })
            .collect(),
        pareto,
        provenance: crate::provenance::Provenance::from_csv_lines(
            provenance_lines.iter().map(String::as_str),
        ),
    };
    header_fn(&header)?;
    let nm = header.metrics.len();
    for (k, line) in lines.enumerate() {
        let line = line?;
        let at = || format!("{file}: data line {}", k + 1);
        let f = split(&line);
        anyhow::ensure!(
            f.len() == names.len(),
            "{}: expected {} fields, got {}",
            at(),
            names.len(),
            f.len()
        );
        let num = |s: &str| -> anyhow::Result<f64> {
            if s.is_empty() {
                Ok(f64::NAN)
            } else {
                s.parse()
                    .map_err(|_| anyhow::anyhow!("{}: `{s}` is not a number", at()))
            }
        };
        let id: u64 = f[0]
            .parse()
            .map_err(|_| anyhow::anyhow!("{}: id `{}` is not a whole number", at(), f[0]))?;
        let parameters = f[1..1 + np]
            .iter()
            .map(|s| num(s))
            .collect::<anyhow::Result<_>>()?;
        let metrics = f[1 + np..1 + np + nm]
            .iter()
            .map(|s| num(s))
            .collect::<anyhow::Result<_>>()?;
        let pareto = (!header.pareto.is_empty()).then(|| f[1 + np + nm] == "true");
        let e = &f[f.len() - 1];
        row(Row {
            id,
            parameters,
            metrics,
            pareto,
            error: (!e.is_empty()).then(|| e.clone()),
        })?;
    }
    Ok(())
}
