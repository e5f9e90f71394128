//! Writing results: JSON to stdout, and files that appear whole or not at all
//! (written to a temporary file in the same directory, then renamed).

use anyhow::Context;
use std::io::Write;
use std::path::Path;

/// Prints `value` as pretty JSON with a trailing newline.
pub fn print_json(value: &serde_json::Value) -> anyhow::Result<()> {
    let mut out = std::io::stdout().lock();
    serde_json::to_writer_pretty(&mut out, value)?;
    writeln!(out)?;
    Ok(())
}

/// Checks that `path` can be created: its directory exists and is writable.
pub fn check_writable(path: &Path) -> anyhow::Result<()> {
    let dir = parent_dir(path);
    let probe = tempfile::NamedTempFile::new_in(dir).with_context(|| format!("cannot write {}: directory {} is not writable or does not exist", path.display(), dir.display()))?;
    drop(probe);
    Ok(())
}

fn parent_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Writes a file through `write`, atomically: a temporary file in the same
/// directory, renamed over `path` once `write` succeeded.
pub fn write_atomically(path: &Path, write: impl FnOnce(&mut dyn Write) -> anyhow::Result<()>) -> anyhow::Result<()> {
    let dir = parent_dir(path);
    let mut tmp = tempfile::NamedTempFile::new_in(dir).with_context(|| format!("cannot write {}: directory {} is not writable or does not exist", path.display(), dir.display()))?;
    {
        let mut buffered = std::io::BufWriter::new(tmp.as_file_mut());
        write(&mut buffered)?;
        buffered.flush()?;
    }
    tmp.persist(path).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}
