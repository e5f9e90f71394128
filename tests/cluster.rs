//! The scale-out templates run where they say: `deploy/slurm/*.sbatch` on a
//! real Slurm (a single-node cluster on localhost that `.ci/slurm-cluster`
//! starts; `SLURM_CONF` names it) and the Kubernetes Indexed Job's own
//! command line (`deploy/k8s/sweep-job.yaml`), run here once per completion
//! index. Each is compared with the same study computed in one process,
//! byte for byte.
//!
//! Without a Slurm to talk to, the Slurm tests say so and pass, unless
//! `WISHBONE_REQUIRE_SLURM` is set (as `.ci/run` sets it): then they fail.

use crate::util::{repo_root, wishbone_bin};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};
use wishbone::sweep::shard::Shard;

/// Variants of the small study the tests run (the templates default to 100 000).
const SMALL_LHS: u64 = 60;

/// A fresh submit folder: `scenes/` and `deploy/` as in the repository.
fn submit_folder() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    for sub in ["scenes", "deploy"] {
        std::os::unix::fs::symlink(repo_root().join(sub), dir.path().join(sub)).unwrap();
    }
    dir
}

/// PATH with the tested `wishbone` first.
fn path_with_wishbone() -> String {
    let bin = wishbone_bin();
    let dir = bin.parent().expect("the binary's folder");
    format!(
        "{}:{}",
        dir.display(),
        std::env::var("PATH").unwrap_or_default()
    )
}

/// `sh -c LINE` in `dir` with the tested `wishbone` on the PATH, the Slurm
/// and Kubernetes shard variables cleared and `env` set.
fn shell(dir: &Path, line: &str, env: &[(&str, String)]) -> Output {
    let mut cmd = Command::new("/bin/sh");
    cmd.arg("-c").arg(line).current_dir(dir);
    for k in [
        "SLURM_ARRAY_TASK_ID",
        "SLURM_ARRAY_TASK_MIN",
        "SLURM_ARRAY_TASK_COUNT",
        "SLURM_CPUS_PER_TASK",
        "JOB_COMPLETION_INDEX",
    ] {
        cmd.env_remove(k);
    }
    cmd.env("PATH", path_with_wishbone());
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().unwrap()
}

fn ok(out: &Output, what: &str) -> String {
    assert!(
        out.status.success(),
        "{what} failed ({:?}): {}{}",
        out.status.code(),
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Whether a Slurm controller answers; panics instead of skipping when
/// `WISHBONE_REQUIRE_SLURM` is set.
fn slurm_answers() -> bool {
    let up = Command::new("sinfo")
        .args(["-h", "-o", "%a"])
        .output()
        .map(|o| o.status.success() && String::from_utf8_lossy(&o.stdout).contains("up"))
        .unwrap_or(false);
    if !up {
        assert!(
            std::env::var_os("WISHBONE_REQUIRE_SLURM").is_none(),
            "WISHBONE_REQUIRE_SLURM is set but no Slurm controller answers (SLURM_CONF={:?})",
            std::env::var_os("SLURM_CONF")
        );
        eprintln!("skipped: no Slurm controller answers (start one with .ci/slurm-cluster)");
    }
    up
}

/// The submit line of a template's header (`#   jobid=$(sbatch …`).
fn header_submit_line(template: &str) -> String {
    let text = std::fs::read_to_string(repo_root().join(template)).unwrap();
    let lines: Vec<&str> = text
        .lines()
        .filter_map(|l| l.strip_prefix("#   jobid="))
        .collect();
    assert_eq!(lines.len(), 1, "{template}: one submit line in the header");
    format!("jobid={}", lines[0].trim())
}

/// The header's submit line, made small by sbatch options on the command
/// line (which override the `#SBATCH` lines, as the header says): `tasks`
/// tasks of one CPU. Prints the array's and the merge's job ids.
fn small_submit(tasks: u64) -> String {
    let line = header_submit_line("deploy/slurm/sweep.sbatch");
    let array = "sbatch --parsable deploy/slurm/sweep.sbatch";
    assert!(line.contains(array), "{line}");
    assert!(
        line.contains("sbatch --dependency=afterok:$jobid deploy/slurm/merge.sbatch"),
        "{line}"
    );
    assert_eq!(
        line,
        header_submit_line("deploy/slurm/merge.sbatch"),
        "both templates show the same submit line"
    );
    let small = format!(
        "sbatch --parsable --array=0-{} --cpus-per-task=1 --mem=256M deploy/slurm/sweep.sbatch",
        tasks - 1
    );
    let merge = "sbatch --dependency=afterok:$jobid deploy/slurm/merge.sbatch";
    format!(
        "{} && echo \"array $jobid\"",
        line.replacen(array, &small, 1).replacen(
            merge,
            &format!(
                "{} | sed 's/^/merge /'",
                merge.replacen("sbatch ", "sbatch --parsable ", 1)
            ),
            1
        )
    )
}

/// The job ids printed by [`small_submit`].
fn job_ids(printed: &str) -> (String, String) {
    let id = |tag: &str| {
        printed
            .lines()
            .find_map(|l| l.strip_prefix(tag))
            .unwrap_or_else(|| panic!("no `{tag}` in {printed}"))
            .trim()
            .to_string()
    };
    (id("array "), id("merge "))
}

/// `scontrol -o show job ID`: one line per job (per array task).
fn job_lines(id: &str) -> Vec<String> {
    let out = Command::new("scontrol")
        .args(["-o", "show", "job", id])
        .output()
        .unwrap();
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(str::to_string)
        .collect()
}

fn field<'a>(line: &'a str, key: &str) -> &'a str {
    line.split_whitespace()
        .find_map(|w| w.strip_prefix(key).and_then(|w| w.strip_prefix('=')))
        .unwrap_or_else(|| panic!("no {key} in {line}"))
}

/// Waits until `done` holds for every line of job `id`.
fn wait_for(id: &str, what: &str, done: impl Fn(&str) -> bool) -> Vec<String> {
    let start = Instant::now();
    loop {
        let lines = job_lines(id);
        if !lines.is_empty() && lines.iter().all(|l| done(l)) {
            return lines;
        }
        assert!(
            start.elapsed() < Duration::from_secs(600),
            "{what}: job {id} still not done after 10 min: {lines:#?}"
        );
        std::thread::sleep(Duration::from_millis(500));
    }
}

fn finished(line: &str) -> bool {
    !matches!(
        field(line, "JobState"),
        "PENDING" | "RUNNING" | "CONFIGURING" | "COMPLETING"
    )
}

fn small_env() -> Vec<(&'static str, String)> {
    vec![("WISHBONE_LHS", SMALL_LHS.to_string())]
}

/// The same study in one process: the template run without Slurm.
fn one_process_sweep() -> Vec<u8> {
    let dir = submit_folder();
    let out = shell(dir.path(), "bash deploy/slurm/sweep.sbatch", &small_env());
    ok(&out, "the template without Slurm");
    std::fs::read(dir.path().join("sweep.parquet")).unwrap()
}

/// The shipped array, submitted as its header says (small), and the
/// dependent merge: every task and the merge complete, the logs are where
/// the header says, and the merged study is byte for byte the one-process one.
#[test]
fn the_slurm_array_and_its_merge_reproduce_the_one_process_sweep() {
    if !slurm_answers() {
        return;
    }
    let tasks = 4;
    let dir = submit_folder();
    let printed = ok(
        &shell(dir.path(), &small_submit(tasks), &small_env()),
        "the submit line",
    );
    let (array, merge) = job_ids(&printed);
    let merged = wait_for(&merge, "the merge", finished);
    let tasks_done = job_lines(&array);
    assert_eq!(tasks_done.len() as u64, tasks, "{tasks_done:#?}");
    for t in tasks_done.iter().chain(&merged) {
        assert_eq!(field(t, "JobState"), "COMPLETED", "{t}");
        assert_eq!(field(t, "ExitCode"), "0:0", "{t}");
    }
    for task in 0..tasks {
        let log = dir
            .path()
            .join(format!("wishbone-sweep-{array}_{task}.log"));
        assert!(log.is_file(), "no log {}", log.display());
        let part = dir.path().join(format!("sweep-parts/part-{task}.parquet"));
        assert!(part.is_file(), "no shard {}", part.display());
    }
    assert!(
        dir.path()
            .join(format!("wishbone-merge-{merge}.log"))
            .is_file()
    );
    let from_slurm = std::fs::read(dir.path().join("sweep.parquet")).unwrap();
    assert!(
        from_slurm == one_process_sweep(),
        "the merged shards differ from the one-process sweep"
    );
}

/// A task that fails (here: its shard's path is taken by a folder) leaves
/// the `afterok` merge unrun, and `wishbone merge` of the shards that exist
/// names the ids of the missing shard and writes nothing.
#[test]
fn a_failed_task_leaves_the_merge_unrun_and_merge_names_the_missing_ids() {
    if !slurm_answers() {
        return;
    }
    let (tasks, broken) = (4, 2);
    let dir = submit_folder();
    std::fs::create_dir_all(
        dir.path()
            .join(format!("sweep-parts/part-{broken}.parquet/taken")),
    )
    .unwrap();
    let printed = ok(
        &shell(dir.path(), &small_submit(tasks), &small_env()),
        "the submit line",
    );
    let (array, merge) = job_ids(&printed);
    let states = wait_for(&array, "the array", finished);
    for t in &states {
        let task: u64 = field(t, "ArrayTaskId").parse().unwrap();
        let want = if task == broken {
            "FAILED"
        } else {
            "COMPLETED"
        };
        assert_eq!(field(t, "JobState"), want, "{t}");
    }
    // The merge never starts: its dependency can no longer be satisfied.
    let start = Instant::now();
    let merge_line = loop {
        let line = job_lines(&merge).pop().expect("the merge job is known");
        if field(&line, "Reason") == "DependencyNeverSatisfied"
            || start.elapsed() > Duration::from_secs(120)
        {
            break line;
        }
        std::thread::sleep(Duration::from_millis(500));
    };
    assert_eq!(field(&merge_line, "JobState"), "PENDING", "{merge_line}");
    assert_eq!(
        field(&merge_line, "Reason"),
        "DependencyNeverSatisfied",
        "{merge_line}"
    );
    ok(
        &Command::new("scancel").arg(&merge).output().unwrap(),
        "scancel",
    );
    assert!(!dir.path().join("sweep.parquet").exists());

    let parts: Vec<PathBuf> = (0..tasks)
        .filter(|&t| t != broken)
        .map(|t| dir.path().join(format!("sweep-parts/part-{t}.parquet")))
        .collect();
    let mut args = vec!["merge".to_string(), "sweep.parquet".to_string()];
    args.extend(parts.iter().map(|p| p.display().to_string()));
    let out = crate::util::run_in(
        dir.path(),
        &args.iter().map(String::as_str).collect::<Vec<_>>(),
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    let missing = Shard::new(broken, tasks, "test").unwrap().ids(SMALL_LHS);
    let named = format!("ids {}–{} are missing", missing.start, missing.end - 1);
    assert!(err.contains(&named), "`{named}` not in: {err}");
    assert!(
        !dir.path().join("sweep.parquet").exists(),
        "nothing written"
    );
}

/// The Indexed Job as its YAML says: parsed, its `--shard-count` is its
/// `completions`, and its container's own command line run here for every
/// `JOB_COMPLETION_INDEX` (the volume's mount path mapped to a folder),
/// merged with the header's merge line, is byte for byte the same command
/// line run in one process (without `--shard-count`).
#[test]
fn the_indexed_jobs_command_line_reproduces_the_one_process_sweep() {
    use yaml_rust2::YamlLoader;
    let text = std::fs::read_to_string(repo_root().join("deploy/k8s/sweep-job.yaml")).unwrap();
    let docs = YamlLoader::load_from_str(&text).expect("the Job's YAML parses");
    assert_eq!(docs.len(), 1);
    let job = &docs[0];
    assert_eq!(job["kind"].as_str(), Some("Job"));
    let spec = &job["spec"];
    assert_eq!(spec["completionMode"].as_str(), Some("Indexed"));
    let completions = spec["completions"].as_i64().expect("completions") as u64;
    let pod = &spec["template"]["spec"];
    let container = &pod["containers"][0];
    let command: Vec<&str> = container["command"]
        .as_vec()
        .expect("command")
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect();
    assert_eq!(command, ["/bin/sh", "-c"]);
    let line = container["args"][0].as_str().expect("args[0]");
    let words: Vec<&str> = line.split_whitespace().collect();
    let shard_count = words
        .windows(2)
        .find(|w| w[0] == "--shard-count")
        .map(|w| w[1].parse::<u64>().unwrap())
        .expect("--shard-count");
    assert_eq!(shard_count, completions, "--shard-count is completions");
    let mount = container["volumeMounts"][0]["mountPath"]
        .as_str()
        .expect("mountPath");
    assert_eq!(
        container["volumeMounts"][0]["name"].as_str(),
        pod["volumes"][0]["name"].as_str()
    );
    // The image's user can write the volume: the pod's fsGroup is its uid.
    let containerfile =
        std::fs::read_to_string(repo_root().join("deploy/container/Containerfile")).unwrap();
    let uid = pod["securityContext"]["runAsUser"]
        .as_i64()
        .expect("runAsUser");
    assert_eq!(pod["securityContext"]["fsGroup"].as_i64(), Some(uid));
    assert!(
        containerfile.contains(&format!("USER {uid}:")),
        "{containerfile}"
    );
    assert!(
        containerfile.contains("WORKDIR /opt/wishbone")
            && containerfile.contains("scenes /opt/wishbone/scenes"),
        "the image runs where its scenes are"
    );
    assert_eq!(
        container["image"].as_str(),
        Some("wishbone:latest"),
        "the tag the Containerfile's build line gives"
    );
    assert!(
        containerfile
            .contains("podman build -t wishbone:latest -f deploy/container/Containerfile .")
    );

    let env: Vec<(String, String)> = container["env"]
        .as_vec()
        .map(|v| {
            v.iter()
                .map(|e| {
                    (
                        e["name"].as_str().unwrap().to_string(),
                        e["value"].as_str().unwrap().to_string(),
                    )
                })
                .collect()
        })
        .unwrap_or_default();
    assert!(env.iter().any(|(k, _)| k == "WISHBONE_LHS"), "{env:?}");
    let small: Vec<(&str, String)> = env
        .iter()
        .map(|(k, v)| match k.as_str() {
            "WISHBONE_LHS" => (k.as_str(), SMALL_LHS.to_string()),
            _ => (k.as_str(), v.clone()),
        })
        .collect();

    let dir = submit_folder();
    let volume = dir.path().join("volume");
    std::fs::create_dir(&volume).unwrap();
    let mapped = line.replace(mount, &volume.display().to_string());
    for index in 0..completions {
        let mut env = small.clone();
        env.push(("JOB_COMPLETION_INDEX", index.to_string()));
        ok(&shell(dir.path(), &mapped, &env), &format!("index {index}"));
    }
    let merge_line = text
        .lines()
        .find_map(|l| {
            l.trim_start_matches('#')
                .trim()
                .strip_prefix("wishbone merge ")
        })
        .expect("the header's merge line");
    let merge_line =
        format!("wishbone merge {merge_line}").replace(mount, &volume.display().to_string());
    ok(&shell(dir.path(), &merge_line, &[]), "the merge");
    let merged = std::fs::read(volume.join("sweep.parquet")).unwrap();

    let whole_line = line
        .replace(&format!("--shard-count {shard_count}"), "")
        .replace(
            &format!("{mount}/part-${{JOB_COMPLETION_INDEX}}.parquet"),
            "whole.parquet",
        );
    assert!(whole_line.contains("--out whole.parquet"), "{whole_line}");
    ok(
        &shell(dir.path(), &whole_line, &small),
        "the one-process sweep",
    );
    let whole = std::fs::read(dir.path().join("whole.parquet")).unwrap();
    assert!(
        merged == whole,
        "the merged shards differ from the one-process sweep"
    );
}

/// The templates' defaults agree: the Slurm array has as many tasks as the
/// Indexed Job has completions, and both run the same study.
#[test]
fn the_slurm_and_kubernetes_templates_run_the_same_study() {
    let sbatch = std::fs::read_to_string(repo_root().join("deploy/slurm/sweep.sbatch")).unwrap();
    let job = std::fs::read_to_string(repo_root().join("deploy/k8s/sweep-job.yaml")).unwrap();
    assert!(sbatch.contains("#SBATCH --array=0-7"), "{sbatch}");
    assert!(!sbatch.contains("--shard "), "the array index is the shard");
    assert!(job.contains("completions: 8") && job.contains("--shard-count 8"));
    let varied = |text: &str| -> Vec<String> {
        let words: Vec<&str> = text.split_whitespace().collect();
        words
            .windows(2)
            .filter(|w| w[0] == "--vary" || w[0] == "--pareto")
            .map(|w| w[1].to_string())
            .collect()
    };
    assert_eq!(varied(&sbatch), varied(&job));
    assert!(varied(&job).len() >= 4);
}

/// The README and docs/design-studies.md show the templates' own submit and
/// build lines, the ones the tests above run (a doc that drifts fails here).
#[test]
fn the_docs_show_the_lines_the_templates_run() {
    let submit = header_submit_line("deploy/slurm/sweep.sbatch");
    let containerfile =
        std::fs::read_to_string(repo_root().join("deploy/container/Containerfile")).unwrap();
    let build = containerfile
        .lines()
        .find_map(|l| l.strip_prefix("#   podman build "))
        .map(|rest| format!("podman build {}", rest.trim()))
        .expect("the Containerfile's build line");
    for doc in ["README.md", "docs/design-studies.md"] {
        let text = std::fs::read_to_string(repo_root().join(doc)).unwrap();
        let lines: Vec<&str> = text.lines().map(str::trim).collect();
        assert!(lines.contains(&submit.as_str()), "{doc}: no `{submit}`");
        assert!(lines.contains(&build.as_str()), "{doc}: no `{build}`");
    }
}
