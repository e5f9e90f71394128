//! Writing results: JSON to stdout, and files that appear whole or not at all
//! (written to a temporary file in the same directory, then renamed).

use anyhow::Context;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Prints `value` as pretty JSON with a trailing newline.
pub fn print_json(value: &serde_json::Value) -> anyhow::Result<()> {
    let mut out = std::io::stdout().lock();
    serde_json::to_writer_pretty(&mut out, value)?;
    writeln!(out)?;
    Ok(())
}

/// A file that appears at its path only when [`AtomicFile::commit`] is
/// called: until then it is a temporary file in the same directory, removed
/// if the program fails or is interrupted before.
pub struct AtomicFile {
    path: PathBuf,
    writer: std::io::BufWriter<tempfile::NamedTempFile>,
}

impl AtomicFile {
    /// Starts writing `path`; fails at once if its directory is not writable.
    pub fn create(path: &Path) -> anyhow::Result<Self> {
        let dir = crate::atomic_file::folder_of(path);
        let tmp =
            crate::atomic_file::temp_beside(path, ".wishbone-", ".part").with_context(|| {
                format!(
                    "cannot write {}: directory {} does not exist or is not writable",
                    path.display(),
                    dir.display()
                )
            })?;
        Ok(AtomicFile {
            path: path.to_path_buf(),
            writer: std::io::BufWriter::new(tmp),
        })
    }

    /// Where the bytes go.
    pub fn writer(&mut self) -> &mut dyn Write {
        &mut self.writer
    }

    /// Flushes and renames the file into place.
    pub fn commit(self) -> anyhow::Result<()> {
        let path = self.path;
        let tmp = self
            .writer
            .into_inner()
            .map_err(|e| e.into_error())
            .with_context(|| format!("cannot write {}", path.display()))?;
        tmp.persist(&path)
            .with_context(|| format!("cannot write {}", path.display()))?;
        Ok(())
    }
}

/// A progress bar of `len` steps drawn with `template` on stderr when it is
/// a terminal, hidden otherwise (a pipe or a CI log gets no bar).
pub fn progress_bar(len: u64, template: &str) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(len);
    bar.set_style(indicatif::ProgressStyle::with_template(template).expect("valid template"));
    bar
}
