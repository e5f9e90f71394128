//! Where `wishbone run` sends its recording, and how a run ends early.
//!
//! The flags mirror `rerun::clap::RerunArgs` (`--spawn`, `--save`,
//! `--connect`, `--stdout`), whose fields are private, so that the sinks can
//! be checked before any simulation work and combined: `--save` goes with
//! `--connect`/`--spawn`/`--stdout` through one [`rerun::sink::MultiSink`].
//!
//! - `--save FILE` writes a hidden temporary file next to FILE and renames it
//!   into place only once the recording is finalised (footer written); a run
//!   that fails removes it. A missing or unwritable directory is an error at
//!   once.
//! - `--connect URL` and `--spawn` wait (at most `--connect-timeout-s`) for
//!   the viewer to answer before anything is simulated; nothing answering is
//!   an error, not a hang.
//! - A viewer that goes away mid-run raises [`Sinks::viewer_lost`]; Ctrl-C
//!   raises [`interrupted`]. [`StopCheck`] turns either into
//!   `ControlFlow::Break`, and the caller finalises whatever was recorded.

use anyhow::Context;
use clap::Args;
use rerun::external::re_uri;
use rerun::log::{ChunkBatcherConfig, LogMsg};
use rerun::sink::{FileSink, GrpcSink, GrpcSinkConnectionState, LogSink, SinkFlushError};
use std::ops::ControlFlow;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Once};
use std::time::{Duration, Instant};

use super::Interrupted;
use crate::dynamics::{Observer, Sample};

/// The recording written when no sink is given and no viewer is on PATH.
pub const FALLBACK_RRD: &str = "wishbone.rrd";

/// Where the recording goes (the flags of `rerun::clap::RerunArgs`, combinable).
#[derive(Debug, Clone, Args)]
pub struct SinkArgs {
    /// Start a Rerun Viewer process and feed it live (the default when `rerun` is on PATH).
    #[arg(long, conflicts_with = "connect")]
    spawn: bool,
    /// Save the recording to this .rrd file; it appears only when complete. Combines with the other sinks.
    #[arg(long, value_name = "FILE")]
    save: Option<PathBuf>,
    /// Log to standard output, to be piped into a viewer (`wishbone run --stdout | rerun -`).
    #[arg(long, short = 'o')]
    stdout: bool,
    /// Stream to a running viewer or gRPC server (default rerun+http://127.0.0.1:9876/proxy).
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = rerun::DEFAULT_CONNECT_URL)]
    connect: Option<String>,
    /// Seconds to wait for the viewer of --connect or --spawn to answer before giving up.
    #[arg(long, value_name = "S", default_value_t = 3.0)]
    connect_timeout_s: f64,
}

static INTERRUPTED: AtomicBool = AtomicBool::new(false);
static HANDLER: Once = Once::new();

/// Installs the Ctrl-C handler (once): the first SIGINT asks the run to
/// stop and finalise its recording, a second one exits at once (130).
pub fn install_ctrlc() {
    HANDLER.call_once(|| {
        let installed = ctrlc::set_handler(|| {
            if INTERRUPTED.swap(true, Ordering::SeqCst) {
                eprintln!("interrupted again: exiting without finalising the recording");
                std::process::exit(130);
            }
            eprintln!("interrupted: finishing the recording (Ctrl-C again to quit at once)");
        });
        if let Err(e) = installed {
            eprintln!("warning: Ctrl-C will not finalise the recording: {e}");
        }
    });
}

/// Whether Ctrl-C was pressed.
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::SeqCst)
}

/// Why a run ended before its end time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// Ctrl-C (SIGINT).
    Interrupted,
    /// The viewer or gRPC server of `--connect`/`--spawn` went away.
    ViewerLost,
}

/// An observer that stops the run on Ctrl-C or when the viewer went away.
pub struct StopCheck {
    viewer_lost: Arc<AtomicBool>,
}

impl StopCheck {
    /// Why the run should stop now, if it should.
    pub fn reason(&self) -> Option<StopReason> {
        if interrupted() {
            Some(StopReason::Interrupted)
        } else if self.viewer_lost.load(Ordering::SeqCst) {
            Some(StopReason::ViewerLost)
        } else {
            None
        }
    }
}

impl Observer for StopCheck {
    fn observe(&mut self, _: &Sample) -> ControlFlow<()> {
        if self.reason().is_some() {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    }
}

/// A gRPC sink that notices when its server is gone: it then drops messages
/// at once (instead of queueing them) and raises the shared flag.
struct LiveSink {
    grpc: GrpcSink,
    lost: Arc<AtomicBool>,
}

impl LiveSink {
    fn is_lost(&self) -> bool {
        if matches!(self.grpc.status(), GrpcSinkConnectionState::Disconnected(_)) {
            self.lost.store(true, Ordering::SeqCst);
        }
        self.lost.load(Ordering::SeqCst)
    }
}

impl LogSink for LiveSink {
    fn send(&self, msg: LogMsg) {
        if !self.is_lost() {
            self.grpc.send(msg);
        }
    }

    fn flush_blocking(&self, timeout: Duration) -> Result<(), SinkFlushError> {
        if self.is_lost() {
            return Err(SinkFlushError::failed("the viewer went away"));
        }
        self.grpc.flush_blocking(timeout)
    }

    fn default_batcher_config(&self) -> ChunkBatcherConfig {
        self.grpc.default_batcher_config()
    }
}

/// A `--save` file being written: a temporary sibling until [`commit`](Self::commit).
pub struct PendingFile {
    path: PathBuf,
    temp: tempfile::TempPath,
}

impl PendingFile {
    /// Reserves a temporary file next to `path`; fails naming `path` if its
    /// directory is missing or not writable.
    fn create(path: &Path) -> anyhow::Result<Self> {
        let dir = crate::atomic_file::folder_of(path);
        let name = path
            .file_name()
            .with_context(|| format!("cannot save {}: not a file name", path.display()))?;
        if path.is_dir() {
            anyhow::bail!("cannot save {}: it is a directory", path.display());
        }
        let prefix = format!(".{}.", name.to_string_lossy());
        let temp = crate::atomic_file::temp_beside(path, &prefix, ".part")
            .map_err(|e| {
                anyhow::anyhow!(
                    "cannot save {}: directory {} does not exist or is not writable ({})",
                    path.display(),
                    dir.display(),
                    std::io::Error::from(e.kind())
                )
            })?
            .into_temp_path();
        Ok(PendingFile {
            path: path.to_path_buf(),
            temp,
        })
    }

    /// Renames the finished file into place (call after the stream is dropped).
    pub fn commit(self) -> anyhow::Result<PathBuf> {
        let path = self.path;
        self.temp
            .persist(&path)
            .map_err(|e| anyhow::anyhow!("cannot save {}: {}", path.display(), e.error))?;
        Ok(path)
    }
}

/// The opened sinks, checked and (for a viewer) connected, before any
/// simulation work.
pub struct Sinks {
    sinks: Vec<Box<dyn LogSink>>,
    /// The `--save` file, if any.
    pub save: Option<PendingFile>,
    /// The live viewer's URL, if any.
    pub live: Option<String>,
    viewer_lost: Arc<AtomicBool>,
}

/// A file sink writing the pending file's temporary path.
fn file_sink(f: &PendingFile) -> anyhow::Result<Box<dyn LogSink>> {
    let sink = FileSink::new(f.temp.to_path_buf())
        .map_err(|e| anyhow::anyhow!("cannot save {}: {e}", f.path.display()))?;
    Ok(Box::new(sink))
}

/// Spawns a viewer and connects to it.
fn spawn_viewer(timeout: Duration) -> anyhow::Result<(String, GrpcSink)> {
    let info =
        rerun::spawn(&rerun::SpawnOptions::default()).context("cannot spawn the Rerun viewer")?;
    let url = format!("rerun+http://127.0.0.1:{}/proxy", info.port);
    let grpc = reach(&url, timeout)?;
    Ok((url, grpc))
}

/// Whether a window can open: on Linux and the BSDs a `DISPLAY` or
/// `WAYLAND_DISPLAY`; elsewhere assumed.
pub fn has_display() -> bool {
    if cfg!(any(
        target_os = "linux",
        target_os = "freebsd",
        target_os = "openbsd"
    )) {
        ["DISPLAY", "WAYLAND_DISPLAY"]
            .iter()
            .any(|v| std::env::var_os(v).is_some_and(|x| !x.is_empty()))
    } else {
        true
    }
}

fn viewer_on_path() -> bool {
    let exe = if cfg!(windows) { "rerun.exe" } else { "rerun" };
    std::env::var_os("PATH")
        .is_some_and(|p| std::env::split_paths(&p).any(|d| d.join(exe).is_file()))
}

/// Connects to the gRPC server at `url`, waiting at most `timeout` for it to answer.
fn reach(url: &str, timeout: Duration) -> anyhow::Result<GrpcSink> {
    let re_uri::RedapUri::Proxy(uri) = url
        .parse::<re_uri::RedapUri>()
        .with_context(|| format!("bad --connect URL {url}"))?
    else {
        anyhow::bail!("bad --connect URL {url}: expected rerun+http://HOST:PORT/proxy");
    };
    let sink = GrpcSink::new(uri);
    let start = Instant::now();
    let give_up = |sink: GrpcSink, e: anyhow::Error| {
        // Dropping a sink that never connected blocks until rerun's own 5 s
        // flush timeout; the program is about to exit, so just let it go.
        std::mem::forget(sink);
        Err(e)
    };
    loop {
        match sink.status() {
            GrpcSinkConnectionState::Connected => return Ok(sink),
            GrpcSinkConnectionState::Disconnected(e) => {
                return give_up(
                    sink,
                    anyhow::anyhow!("cannot stream to {url}: the connection closed ({e:?})"),
                );
            }
            GrpcSinkConnectionState::Connecting { .. } if interrupted() => {
                return give_up(sink, Interrupted.into());
            }
            GrpcSinkConnectionState::Connecting { .. } if start.elapsed() >= timeout => {
                let e = anyhow::anyhow!(
                    "cannot stream to {url}: no Rerun viewer or server answered within {} s (start one with `rerun` or `rerun --serve-grpc`, or use --save FILE)",
                    timeout.as_secs_f64()
                );
                return give_up(sink, e);
            }
            GrpcSinkConnectionState::Connecting { .. } => {
                std::thread::sleep(Duration::from_millis(20))
            }
        }
    }
}

impl SinkArgs {
    /// Only `--save FILE`.
    pub fn save_only(file: &Path) -> SinkArgs {
        SinkArgs {
            spawn: false,
            save: Some(file.to_path_buf()),
            stdout: false,
            connect: None,
            connect_timeout_s: 3.0,
        }
    }

    /// Checks and opens every sink asked for (or the default: spawn a viewer
    /// if one is on PATH, else save [`FALLBACK_RRD`]).
    pub fn open(&self) -> anyhow::Result<Sinks> {
        anyhow::ensure!(
            self.connect_timeout_s.is_finite() && self.connect_timeout_s > 0.0,
            "--connect-timeout-s must be > 0 (got {})",
            self.connect_timeout_s
        );
        let timeout = Duration::from_secs_f64(self.connect_timeout_s.min(3600.0));
        let none_given =
            !self.spawn && self.save.is_none() && !self.stdout && self.connect.is_none();
        let on_path = none_given && viewer_on_path();
        let implicit_spawn = on_path && has_display();
        let spawn = self.spawn || implicit_spawn;
        let save = match (&self.save, none_given && !spawn) {
            (Some(p), _) => Some(p.clone()),
            (None, true) => {
                if on_path {
                    eprintln!(
                        "no display for the Rerun viewer: saving {FALLBACK_RRD}; view it where there is one with `rerun {FALLBACK_RRD}`"
                    );
                } else {
                    eprintln!(
                        "no `rerun` viewer on PATH: saving {FALLBACK_RRD}; view it with `pip install rerun-sdk==0.36.3` and `rerun {FALLBACK_RRD}`"
                    );
                }
                Some(PathBuf::from(FALLBACK_RRD))
            }
            (None, false) => None,
        };
        // Files first: they fail at once, a viewer may take seconds.
        let mut save = save.as_deref().map(PendingFile::create).transpose()?;
        let viewer_lost = Arc::new(AtomicBool::new(false));
        let mut sinks: Vec<Box<dyn LogSink>> = Vec::new();
        if let Some(f) = &save {
            sinks.push(file_sink(f)?);
        }
        if self.stdout {
            use std::io::IsTerminal;
            anyhow::ensure!(
                !std::io::stdout().is_terminal(),
                "--stdout writes a binary stream: pipe it into a viewer (`wishbone run --stdout | rerun -`)"
            );
            sinks.push(Box::new(
                FileSink::stdout().context("cannot log to standard output")?,
            ));
        }
        anyhow::ensure!(
            !self.spawn || has_display(),
            "--spawn: there is no display for the Rerun viewer (DISPLAY and WAYLAND_DISPLAY are unset); use --save FILE, or --connect to a viewer elsewhere"
        );
        let mut live = None;
        let started = if spawn {
            spawn_viewer(timeout).map(|(url, grpc)| (Some(url), Some(grpc)))
        } else if let Some(url) = &self.connect {
            reach(url, timeout).map(|grpc| (Some(url.clone()), Some(grpc)))
        } else {
            Ok((None, None))
        };
        match started {
            Ok((url, grpc)) => {
                live = url;
                if let Some(grpc) = grpc {
                    sinks.push(Box::new(LiveSink {
                        grpc,
                        lost: viewer_lost.clone(),
                    }));
                }
            }
            // Only the viewer we chose to start may give way to a file;
            // an explicit --spawn or --connect fails as asked.
            Err(e) if implicit_spawn => {
                eprintln!(
                    "the Rerun viewer could not start ({}): saving {FALLBACK_RRD} instead",
                    e.root_cause()
                );
                let f = PendingFile::create(Path::new(FALLBACK_RRD))?;
                sinks.push(file_sink(&f)?);
                save = Some(f);
            }
            Err(e) => return Err(e),
        }
        Ok(Sinks {
            sinks,
            save,
            live,
            viewer_lost,
        })
    }
}

impl Sinks {
    /// The recording stream over every sink (a single sink keeps its own
    /// batching, e.g. low latency for a viewer).
    pub fn stream(
        &mut self,
        app: &'static str,
        layout: &crate::viz::blueprint_tree::Layout,
    ) -> anyhow::Result<rerun::RecordingStream> {
        let builder = rerun::RecordingStreamBuilder::new(app);
        let sinks = std::mem::take(&mut self.sinks);
        let rec = if sinks.len() == 1 {
            let config = sinks[0].default_batcher_config();
            builder.batcher_config(config).set_sinks(sinks)?
        } else {
            builder.set_sinks(sinks)?
        };
        crate::viz::blueprint_tree::send_layout(&rec, app, layout)?;
        Ok(rec)
    }

    /// An observer that stops the run on Ctrl-C or a lost viewer.
    pub fn stop_check(&self) -> StopCheck {
        StopCheck {
            viewer_lost: self.viewer_lost.clone(),
        }
    }
}
