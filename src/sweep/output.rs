//! Where sweep rows go and come from: a CSV, JSON lines or Parquet file by
//! its extension (or CSV on stdout). Files appear whole or not at all: rows
//! stream into a temporary file beside the target, renamed into place by
//! [`SweepWriter::commit`]; a failure or interrupt leaves nothing behind.

use super::table::{Header, Row};
use super::{csv, jsonl, parquet};
use anyhow::Context;
use std::fs::File;
use std::io::{BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};

/// An output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// `.csv`
    Csv,
    /// `.jsonl`
    Jsonl,
    /// `.parquet`
    Parquet,
}

impl Format {
    /// The format of `path` by its extension.
    pub fn of(path: &Path) -> Result<Format, String> {
        match path.extension().and_then(|e| e.to_str()) {
            Some("csv") => Ok(Format::Csv),
            Some("jsonl") => Ok(Format::Jsonl),
            Some("parquet") => Ok(Format::Parquet),
            _ => Err(format!(
                "{}: the file name must end in .csv, .jsonl or .parquet",
                path.display()
            )),
        }
    }
}

enum Inner {
    Csv(Box<dyn Write + Send>),
    Jsonl(Box<dyn Write + Send>),
    Parquet(Box<parquet::ParquetRows<Box<dyn Write + Send>>>),
}

/// A stream of rows into one output.
pub struct SweepWriter {
    header: Header,
    inner: Inner,
    file: Option<(tempfile::NamedTempFile, PathBuf)>,
}

impl SweepWriter {
    /// Starts `path` (stdout as CSV when `None`) with `header`.
    pub fn create(path: Option<&Path>, header: &Header) -> anyhow::Result<SweepWriter> {
        let (format, out, file): (Format, Box<dyn Write + Send>, _) = match path {
            None => (
                Format::Csv,
                Box::new(BufWriter::new(std::io::stdout())),
                None,
            ),
            Some(p) => {
                let format = Format::of(p).map_err(anyhow::Error::msg)?;
                let dir = crate::atomic_file::folder_of(p);
                let tmp = crate::atomic_file::temp_beside(p, ".wishbone-", ".part").with_context(
                    || {
                        format!(
                            "cannot write {}: directory {} does not exist or is not writable",
                            p.display(),
                            dir.display()
                        )
                    },
                )?;
                let handle = tmp.as_file().try_clone()?;
                (
                    format,
                    Box::new(BufWriter::with_capacity(1 << 16, handle)),
                    Some((tmp, p.to_path_buf())),
                )
            }
        };
        let inner = match format {
            Format::Csv => {
                let mut out = out;
                csv::write_header(&mut out, header)?;
                Inner::Csv(out)
            }
            Format::Jsonl => {
                let mut out = out;
                jsonl::write_header(&mut out, header)?;
                Inner::Jsonl(out)
            }
            Format::Parquet => Inner::Parquet(Box::new(parquet::ParquetRows::new(out, header)?)),
        };
        Ok(SweepWriter {
            header: header.clone(),
            inner,
            file,
        })
    }

    /// Writes one row.
    pub fn push(&mut self, row: Row) -> anyhow::Result<()> {
        match &mut self.inner {
            Inner::Csv(w) => csv::write_row(w, &row)?,
            Inner::Jsonl(w) => jsonl::write_row(w, &self.header, &row)?,
            Inner::Parquet(p) => p.push(row)?,
        }
        Ok(())
    }

    /// Finishes the output and renames the file into place.
    pub fn commit(self) -> anyhow::Result<()> {
        let mut out = match self.inner {
            Inner::Csv(w) | Inner::Jsonl(w) => w,
            Inner::Parquet(p) => p.finish()?,
        };
        out.flush()?;
        drop(out);
        if let Some((tmp, path)) = self.file {
            tmp.persist(&path)
                .with_context(|| format!("cannot write {}", path.display()))?;
        }
        Ok(())
    }
}

/// Reads the sweep file at `path`: `header` first, then each row in file order.
pub fn read(
    path: &Path,
    header: impl FnMut(&Header) -> anyhow::Result<()>,
    row: impl FnMut(Row) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let name = path.display().to_string();
    let format = Format::of(path).map_err(anyhow::Error::msg)?;
    let open = || -> anyhow::Result<BufReader<File>> {
        Ok(BufReader::with_capacity(
            1 << 16,
            File::open(path).with_context(|| format!("cannot read {name}"))?,
        ))
    };
    match format {
        Format::Csv => csv::read(open()?, &name, header, row),
        Format::Jsonl => jsonl::read(open()?, &name, header, row),
        Format::Parquet => parquet::read(path, header, row),
    }
}
