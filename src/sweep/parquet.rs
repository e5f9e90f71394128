//! Parquet sweep files (Apache Arrow schema): `id` UInt64, one Float64
//! column per varied key and metric (null where there is no value), `pareto`
//! Boolean, `error` Utf8. Each metric field carries its unit as field
//! metadata `unit`; the schema metadata carries `wishbone.sweep_hash`,
//! `wishbone.variants`, `wishbone.parameters` and `wishbone.pareto`. Rows go
//! out in row groups of [`ROWS_PER_GROUP`] variants counted from the start
//! of the file, so a merged file is byte-identical to an unsharded one.

use super::metrics::Column;
use super::table::{Header, Row};
use anyhow::Context;
use arrow_array::Array;
use arrow_array::cast::AsArray;
use arrow_array::types::{Float64Type, UInt64Type};
use arrow_array::{ArrayRef, BooleanArray, Float64Array, RecordBatch, StringArray, UInt64Array};
use arrow_schema::{DataType, Field, Schema, SchemaRef};
use parquet::arrow::ArrowWriter;
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::file::properties::WriterProperties;
use std::collections::HashMap;
use std::io::Write;
use std::sync::Arc;

/// Rows per row group (and per record batch).
pub const ROWS_PER_GROUP: usize = 8192;

fn schema(h: &Header) -> SchemaRef {
    let unit = |u: &str| HashMap::from([("unit".to_string(), u.to_string())]);
    let mut fields = vec![Field::new("id", DataType::UInt64, false)];
    for p in &h.parameters {
        fields.push(Field::new(p, DataType::Float64, true));
    }
    for c in &h.metrics {
        fields.push(Field::new(&c.name, DataType::Float64, true).with_metadata(unit(&c.unit)));
    }
    if !h.pareto.is_empty() {
        fields.push(Field::new("pareto", DataType::Boolean, true));
    }
    fields.push(Field::new("error", DataType::Utf8, true));
    let mut meta = HashMap::from([
        ("wishbone.sweep_hash".to_string(), h.sweep_hash.clone()),
        ("wishbone.variants".to_string(), h.variants.to_string()),
        (
            "wishbone.parameters".to_string(),
            serde_json::to_string(&h.parameters).expect("strings"),
        ),
        (
            "wishbone.pareto".to_string(),
            serde_json::to_string(&h.pareto).expect("strings"),
        ),
    ]);
    if let Some(p) = &h.provenance {
        meta.insert(
            "wishbone.provenance".to_string(),
            serde_json::to_string(p).expect("strings serialise"),
        );
    }
    Arc::new(Schema::new_with_metadata(fields, meta))
}

/// A Parquet writer of sweep rows.
pub struct ParquetRows<W: Write + Send> {
    header: Header,
    schema: SchemaRef,
    writer: ArrowWriter<W>,
    rows: Vec<Row>,
}

impl<W: Write + Send> ParquetRows<W> {
    /// Starts a file on `out`.
    pub fn new(out: W, header: &Header) -> anyhow::Result<Self> {
        let schema = schema(header);
        let props = WriterProperties::builder()
            .set_max_row_group_row_count(Some(ROWS_PER_GROUP))
            .build();
        Ok(ParquetRows {
            header: header.clone(),
            writer: ArrowWriter::try_new(out, schema.clone(), Some(props))?,
            schema,
            rows: Vec::with_capacity(ROWS_PER_GROUP),
        })
    }

    /// Adds one row.
    pub fn push(&mut self, row: Row) -> anyhow::Result<()> {
        self.rows.push(row);
        if self.rows.len() == ROWS_PER_GROUP {
            self.flush_batch()?;
        }
        Ok(())
    }

    fn flush_batch(&mut self) -> anyhow::Result<()> {
        if self.rows.is_empty() {
            return Ok(());
        }
        let rows = std::mem::take(&mut self.rows);
        let opt = |v: f64| (!v.is_nan()).then_some(v);
        let mut columns: Vec<ArrayRef> = vec![Arc::new(UInt64Array::from_iter_values(
            rows.iter().map(|r| r.id),
        ))];
        for i in 0..self.header.parameters.len() {
            columns.push(Arc::new(Float64Array::from_iter(
                rows.iter().map(|r| opt(r.parameters[i])),
            )));
        }
        for i in 0..self.header.metrics.len() {
            columns.push(Arc::new(Float64Array::from_iter(
                rows.iter().map(|r| opt(r.metrics[i])),
            )));
        }
        if !self.header.pareto.is_empty() {
            columns.push(Arc::new(BooleanArray::from_iter(
                rows.iter().map(|r| r.pareto),
            )));
        }
        columns.push(Arc::new(StringArray::from_iter(
            rows.iter().map(|r| r.error.as_deref()),
        )));
        let batch = RecordBatch::try_new(self.schema.clone(), columns)?;
        self.writer.write(&batch)?;
        self.writer.flush()?;
        self.rows = rows;
        self.rows.clear();
        Ok(())
    }

    /// Writes the last row group and the footer.
    pub fn finish(mut self) -> anyhow::Result<W> {
        self.flush_batch()?;
        Ok(self.writer.into_inner()?)
    }
}

/// Reads a Parquet sweep file: its header, then its rows through `row`.
pub fn read(
    path: &std::path::Path,
    mut header_fn: impl FnMut(&Header) -> anyhow::Result<()>,
    mut row: impl FnMut(Row) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let file_name = path.display().to_string();
    let file = std::fs::File::open(path).with_context(|| format!("cannot read {file_name}"))?;
    let builder = ParquetRecordBatchReaderBuilder::try_new(file)
        .with_context(|| format!("{file_name}: not a Parquet file"))?;
    let schema = builder.schema().clone();
    let meta = schema.metadata();
    let not_sweep = || {
        anyhow::anyhow!("{file_name}: not a wishbone sweep file (no wishbone.* schema metadata)")
    };
    let get = |k: &str| meta.get(k).ok_or_else(not_sweep);
    let list = |k: &str| -> anyhow::Result<Vec<String>> {
        serde_json::from_str(get(k)?).map_err(|_| not_sweep())
    };
    let parameters = list("wishbone.parameters")?;
    let pareto = list("wishbone.pareto")?;
    let fields = schema.fields();
    let tail = fields
        .len()
        .saturating_sub(1 + usize::from(!pareto.is_empty()));
    let metrics: Vec<Column> = fields
        .iter()
        .take(tail)
        .skip(1 + parameters.len())
        .map(|f| Column {
            name: f.name().clone(),
            unit: f.metadata().get("unit").cloned().unwrap_or_default(),
        })
        .collect();
    let header = Header {
        sweep_hash: get("wishbone.sweep_hash")?.clone(),
        variants: get("wishbone.variants")?.parse().map_err(|_| not_sweep())?,
        parameters,
        metrics,
        pareto,
        provenance: meta
            .get("wishbone.provenance")
            .and_then(|p| serde_json::from_str(p).ok()),
    };
    header_fn(&header)?;
    let (np, nm) = (header.parameters.len(), header.metrics.len());
    for batch in builder.build()? {
        let batch = batch.with_context(|| format!("cannot read {file_name}"))?;
        let ids = batch.column(0).as_primitive::<UInt64Type>();
        let f64s: Vec<&Float64Array> = (1..1 + np + nm)
            .map(|i| batch.column(i).as_primitive::<Float64Type>())
            .collect();
        let flags = (!header.pareto.is_empty()).then(|| batch.column(1 + np + nm).as_boolean());
        let errors = batch.column(batch.num_columns() - 1).as_string::<i32>();
        for k in 0..batch.num_rows() {
            let value = |a: &Float64Array| if a.is_null(k) { f64::NAN } else { a.value(k) };
            row(Row {
                id: ids.value(k),
                parameters: f64s[..np].iter().map(|a| value(a)).collect(),
                metrics: f64s[np..].iter().map(|a| value(a)).collect(),
                pareto: flags.map(|b| !b.is_null(k) && b.value(k)),
                error: (!errors.is_null(k)).then(|| errors.value(k).to_string()),
            })?;
        }
    }
    Ok(())
}
