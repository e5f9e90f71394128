//! Sinks and interruptions against the real binary and the real
//! viewer CLI: a bad `--save` path, a `--connect` where nothing listens, a
//! server killed mid-run, Ctrl-C during a long `--save`, and failing runs
//! that must leave no output file behind. Every wait is bounded.

use super::{rerun_cli, rerun_out};
use crate::util::{run_in, wishbone_bin};
use std::net::{TcpListener, TcpStream};
use std::os::unix::process::CommandExt;
use std::path::Path;
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// Starts `wishbone args…` in `dir`, stderr captured.
fn start(dir: &Path, args: &[&str]) -> Child {
    Command::new(wishbone_bin())
        .args(args)
        .current_dir(dir)
        .env_remove("RUST_LOG")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("wishbone starts")
}

/// Waits at most `limit` for `child`; kills it and panics past that.
fn wait_for(child: &mut Child, limit: Duration, what: &str) -> (ExitStatus, String) {
    let deadline = Instant::now() + limit;
    while child.try_wait().unwrap().is_none() {
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{what}: still running after {limit:?} (a hang)");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let mut err = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().expect("stderr piped"), &mut err)
        .unwrap();
    (child.wait().unwrap(), err)
}

/// A local port where nothing listens (just released by the OS).
fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// Sends `signal` to `pid` (a negative pid: the whole process group).
fn kill(signal: &str, pid: i64) {
    let status = Command::new("kill")
        .arg(format!("-{signal}"))
        .arg("--")
        .arg(pid.to_string())
        .status()
        .expect("kill runs");
    assert!(status.success(), "kill -{signal} {pid}");
}

/// Names in `dir` (hidden ones too).
fn entries(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// A `rerun --serve-grpc` server in its own process group (the pip `rerun`
/// is a Python wrapper around the real binary: killing the group kills both).
struct Server(Child);

impl Server {
    fn start(port: u16, dir: &Path) -> Server {
        let child = Command::new(rerun_cli())
            .args(["--serve-grpc", "--port", &port.to_string()])
            .current_dir(dir)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .process_group(0)
            .spawn()
            .expect("rerun starts");
        let deadline = Instant::now() + Duration::from_secs(30);
        while TcpStream::connect(("127.0.0.1", port)).is_err() {
            assert!(
                Instant::now() < deadline,
                "the rerun server did not listen on {port}"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        Server(child)
    }

    fn kill(&mut self) {
        kill("KILL", -i64::from(self.0.id()));
        let _ = self.0.wait();
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        if self.0.try_wait().ok().flatten().is_none() {
            self.kill();
        }
    }
}

#[test]
fn save_to_a_missing_or_unwritable_directory_fails_at_once_naming_the_path() {
    let dir = tempfile::tempdir().unwrap();
    // Root may write anywhere a directory exists: use paths that fail for root too.
    std::fs::write(dir.path().join("a_file"), "").unwrap();
    std::fs::create_dir(dir.path().join("a_dir")).unwrap();
    let cases = [
        ("missing/x.rrd", "does not exist or is not writable"),
        ("a_file/x.rrd", "does not exist or is not writable"),
        ("/proc/x.rrd", "does not exist or is not writable"),
        ("a_dir", "is a directory"),
    ];
    for (path, why) in cases {
        let t = Instant::now();
        // 600 s of simulation: only an early check answers within seconds.
        let out = run_in(
            dir.path(),
            &["run", "--save", path, "--set", "simulation.duration_s=600"],
        );
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "--save {path}: {err}");
        assert!(
            t.elapsed() < Duration::from_secs(10),
            "--save {path} took {:?}",
            t.elapsed()
        );
        let expected = format!("error: cannot save {path}: ");
        assert!(
            err.starts_with(&expected) && err.contains(why),
            "--save {path}: want `{expected}…{why}…`, got: {err}"
        );
        assert_eq!(err.lines().count(), 1, "one message: {err}");
        assert_eq!(err.matches(path).count(), 1, "the path once: {err}");
    }
    assert_eq!(entries(dir.path()), ["a_dir", "a_file"], "nothing written");
    assert!(entries(&dir.path().join("a_dir")).is_empty());
}

#[test]
fn connect_where_nothing_listens_is_an_error_within_seconds() {
    let dir = tempfile::tempdir().unwrap();
    let url = format!("rerun+http://127.0.0.1:{}/proxy", free_port());
    let t = Instant::now();
    let mut child = start(dir.path(), &["run", "--connect", &url]);
    let (status, err) = wait_for(
        &mut child,
        Duration::from_secs(30),
        "--connect to a dead port",
    );
    assert!(
        t.elapsed() < Duration::from_secs(10),
        "took {:?}",
        t.elapsed()
    );
    assert_eq!(status.code(), Some(2), "{err}");
    assert!(
        err.contains(&format!(
            "cannot stream to {url}: no Rerun viewer or server answered within 3 s"
        )),
        "{err}"
    );
    assert!(
        entries(dir.path()).is_empty(),
        "nothing written: {:?}",
        entries(dir.path())
    );
}

#[test]
fn a_server_killed_mid_run_ends_the_run_with_exit_3_and_a_complete_save() {
    let rerun = rerun_cli();
    let dir = tempfile::tempdir().unwrap();
    let port = free_port();
    let mut server = Server::start(port, dir.path());
    let url = format!("rerun+http://127.0.0.1:{port}/proxy");
    // 3 models × 2 speeds × 30 s paced to wall-clock: 3 minutes if it ran on.
    let mut child = start(
        dir.path(),
        &[
            "run",
            "--connect",
            &url,
            "--save",
            "both.rrd",
            "--realtime",
            "--set",
            "simulation.duration_s=30",
        ],
    );
    std::thread::sleep(Duration::from_secs(3));
    assert!(
        child.try_wait().unwrap().is_none(),
        "the run ended before the server was killed"
    );
    server.kill();
    let t = Instant::now();
    let (status, err) = wait_for(
        &mut child,
        Duration::from_secs(30),
        "the run after its server died",
    );
    assert!(
        t.elapsed() < Duration::from_secs(10),
        "took {:?} to notice",
        t.elapsed()
    );
    assert_eq!(status.code(), Some(3), "{err}");
    assert!(
        err.contains(&format!("the viewer at {url} went away")),
        "{err}"
    );
    assert_eq!(entries(dir.path()), ["both.rrd"], "no temporary file left");
    let (ok, text) = rerun_out(&rerun, &["rrd", "verify", "both.rrd"], dir.path());
    assert!(ok, "rrd verify: {text}");
    let (ok, stats) = rerun_out(&rerun, &["rrd", "stats", "both.rrd"], dir.path());
    assert!(
        ok && stats.contains("/sim/80_kmh/rigid/body/box:") && stats.contains("sim_time:"),
        "{stats}"
    );
}

#[test]
fn sigint_during_a_long_save_finalises_the_recording_and_exits_130() {
    let rerun = rerun_cli();
    let dir = tempfile::tempdir().unwrap();
    let mut child = start(
        dir.path(),
        &[
            "run",
            "--save",
            "long.rrd",
            "--realtime",
            "--set",
            "simulation.duration_s=600",
        ],
    );
    std::thread::sleep(Duration::from_secs(3));
    assert!(
        child.try_wait().unwrap().is_none(),
        "the run ended before the signal"
    );
    let early = dir.path().join("long.rrd").exists();
    kill("INT", i64::from(child.id()));
    let (status, err) = wait_for(&mut child, Duration::from_secs(30), "the run after SIGINT");
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(!early, "long.rrd appears only when complete");
    assert!(err.contains("interrupted: stopped after"), "{err}");
    assert_eq!(entries(dir.path()), ["long.rrd"], "no temporary file left");
    let (ok, text) = rerun_out(&rerun, &["rrd", "verify", "long.rrd"], dir.path());
    assert!(ok, "rrd verify: {text}");
    let (ok, stats) = rerun_out(&rerun, &["rrd", "stats", "long.rrd"], dir.path());
    assert!(
        ok && stats.contains("/sim/80_kmh/rigid/body/box:") && stats.contains("/table:"),
        "{stats}"
    );
}

#[test]
fn a_failing_run_leaves_no_recording() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(
        dir.path(),
        &[
            "run",
            "--save",
            "x.rrd",
            "--set",
            "simulation.integrator=\"rk45\"",
            "--set",
            "simulation.max_steps=10",
        ],
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("rk45 exceeded its budget of 10 steps"),
        "{err}"
    );
    assert!(
        entries(dir.path()).is_empty(),
        "left behind: {:?}",
        entries(dir.path())
    );
}

#[test]
fn a_failing_simulate_leaves_no_csv_and_no_temporary_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(
        dir.path(),
        &[
            "simulate",
            "--model",
            "fe",
            "--integrator",
            "rk45",
            "--set",
            "simulation.max_steps=10",
            "--csv",
            "fe.csv",
        ],
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("rk45 exceeded its budget of 10 steps"),
        "{err}"
    );
    assert!(
        entries(dir.path()).is_empty(),
        "left behind: {:?}",
        entries(dir.path())
    );
}
