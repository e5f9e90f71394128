//! Files that appear whole or not at all: every writer (result CSV and JSON
//! files, sweep tables, figures, animations, recordings) fills a temporary
//! file beside its target and renames it into place, so a failure or an
//! interrupt leaves nothing half-written.

use std::path::Path;
use tempfile::NamedTempFile;

/// The folder a file at `path` is written in (`.` for a bare file name).
pub fn folder_of(path: &Path) -> &Path {
    path.parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
}

/// A temporary file `{prefix}…{suffix}` in the folder of `path`, with the
/// permissions a plain `File::create` gives (0666 less the umask) rather
/// than the temporary file's 0600, so the renamed result is readable as any
/// other file the user writes.
pub fn temp_beside(path: &Path, prefix: &str, suffix: &str) -> std::io::Result<NamedTempFile> {
    let mut builder = tempfile::Builder::new();
    builder.prefix(prefix).suffix(suffix);
    #[cfg(unix)]
    builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o666));
    builder.tempfile_in(folder_of(path))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_temporary_file_is_beside_the_target_and_renames_onto_it() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("out.csv");
        let tmp = temp_beside(&target, ".wishbone-", ".part").unwrap();
        assert_eq!(tmp.path().parent(), Some(dir.path()));
        let name = tmp
            .path()
            .file_name()
            .unwrap()
            .to_string_lossy()
            .into_owned();
        assert!(
            name.starts_with(".wishbone-") && name.ends_with(".part"),
            "{name}"
        );
        tmp.persist(&target).unwrap();
        assert!(target.exists());
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode();
            let plain = dir.path().join("plain.csv");
            std::fs::File::create(&plain).unwrap();
            assert_eq!(mode(&target), mode(&plain));
        }
        assert_eq!(folder_of(Path::new("x.csv")), Path::new("."));
        assert_eq!(folder_of(Path::new("a/x.csv")), Path::new("a"));
    }
}
