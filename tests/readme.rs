//! The README stays true: every `cargo run --release -- …` command it shows
//! runs as shown (in a scratch directory, with `scenes/` and `tests/` paths
//! pointing at the repository's), except those that need a live viewer.

use crate::util::{repo_root, run_in};

fn readme_commands() -> Vec<Vec<String>> {
    let text = std::fs::read_to_string(repo_root().join("README.md")).unwrap();
    let root = repo_root().join("scenes");
    text.lines()
        .filter_map(|l| l.trim().strip_prefix("cargo run --release -- "))
        .map(|rest| rest.split('#').next().unwrap().trim())
        // a live stream needs a server started by hand first
        .filter(|rest| !rest.contains("--connect"))
        // without the viewer layer there is no `run` command
        .filter(|rest| {
            cfg!(feature = "viz") || !(rest.starts_with("run") || rest.starts_with("snapshot"))
        })
        // nor recordings of a sweep
        .filter(|rest| cfg!(feature = "viz") || !rest.contains("--save"))
        .map(|rest| {
            rest.split_whitespace()
                .map(|w| match w.strip_prefix("tests/") {
                    Some(rest) => repo_root().join("tests").join(rest).display().to_string(),
                    None => w.replacen("scenes/", &format!("{}/", root.display()), 1),
                })
                .collect()
        })
        .collect()
}

#[test]
fn every_wishbone_command_in_the_readme_runs() {
    let commands = readme_commands();
    assert!(
        commands.len() >= 6,
        "found only {} commands",
        commands.len()
    );
    let dir = tempfile::tempdir().unwrap();
    for args in commands {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = run_in(dir.path(), &args);
        assert!(
            out.status.success(),
            "README command `wishbone {}` failed: {}",
            args.join(" "),
            String::from_utf8_lossy(&out.stderr)
        );
    }
}
