//! The scene arguments every command shares.

use crate::provenance::Provenance;
use crate::scene::error::dotted_key;
use crate::scene::{self, Scene, SceneError};
use clap::Args;
use std::path::PathBuf;

/// Which scene, and what to change in it.
#[derive(Debug, Clone, Args)]
pub struct SceneArgs {
    /// Scene file (TOML); the embedded thesis scene when left out.
    // a negative number here is a `--set key -20000` slip, explained in `load`
    #[arg(allow_negative_numbers = true)]
    pub scene: Option<PathBuf>,
    /// Override a scene value, e.g. `--set quarter_car.body_mass_kg=800` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Overrides that a command's own flags stand for (applied after `set`).
    #[arg(skip)]
    pub flags: Vec<String>,
    /// Do not print sanity warnings (ride frequency, unit slips, …) on stderr.
    #[arg(long)]
    pub quiet: bool,
    /// Do not print the sanity warning NAME (repeatable; e.g. `ride_frequency`;
    /// the names are in scenes/README.md, `[warnings]`).
    #[arg(long = "allow", value_name = "NAME")]
    pub allow: Vec<String>,
}

impl SceneArgs {
    /// Loads and validates the scene. A problem at a key that a `--set`
    /// changed is attributed to that `--set` (`FILE: --set k=v: KEY: …`).
    pub fn load(&self) -> Result<Scene, SceneError> {
        self.load_warning(false)
    }

    /// [`Self::load`], with the load cases' warnings too (a negative wheel
    /// load): for the commands that show the loads (`loads`, `run`).
    pub fn load_showing_loads(&self) -> Result<Scene, SceneError> {
        self.load_warning(true)
    }

    fn load_warning(&self, load_cases: bool) -> Result<Scene, SceneError> {
        self.value_after_a_space()?;
        self.allow_names()?;
        let all: Vec<String> = self.set.iter().chain(&self.flags).cloned().collect();
        let scene = match &self.scene {
            Some(path) => scene::load(path, &all),
            None => scene::load_embedded_thesis(&all),
        }
        .map_err(|e| self.attribute(e))?;
        if !self.quiet {
            let mut pending = WARNINGS.lock().unwrap_or_else(|e| e.into_inner());
            let mut all = scene::sanity::named_warnings(&scene);
            if load_cases {
                all.extend(scene::sanity::named_load_case_warnings(&scene));
            }
            for (name, w) in all {
                if !self.allow.iter().any(|a| a == name) {
                    pending.push(format!("warning: {}: {w}", scene.file));
                }
            }
        }
        Ok(scene)
    }

    /// Every `--allow NAME` must name a warning ([`scene::sanity::ALLOWABLE`]).
    fn allow_names(&self) -> Result<(), SceneError> {
        scene::sanity::check_allowed(&self.allow).map_err(|problem| SceneError {
            file: match &self.scene {
                Some(p) => p.display().to_string(),
                None => crate::scene::load::EMBEDDED_NAME.to_string(),
            },
            key: "--allow".into(),
            problem,
        })
    }

    /// `--set key value` (a space for the `=`): the value lands where the
    /// scene file goes. Said as such, before the file is looked for.
    fn value_after_a_space(&self) -> Result<(), SceneError> {
        let Some(bare) = self.set.iter().find(|o| !o.contains('=')) else {
            return Ok(());
        };
        let value = self
            .scene
            .as_ref()
            .filter(|p| !p.exists())
            .map(|p| p.display().to_string());
        let file = match (&self.scene, &value) {
            (Some(p), None) => p.display().to_string(),
            _ => crate::scene::load::EMBEDDED_NAME.to_string(),
        };
        let hint = match value {
            Some(v) => format!(
                "did you mean --set {}={v}? (`=` between key and value, no space)",
                bare.trim()
            ),
            None => format!(
                "write it as --set {}=VALUE (`=` between key and value, no space)",
                bare.trim()
            ),
        };
        Err(SceneError {
            file,
            key: "--set".into(),
            problem: format!("{}: expected `dotted.key=value`; {hint}", bare.trim()),
        })
    }

    /// What an output of `command` on this scene records of its inputs. The
    /// scene is read again for its digest (it loaded, so it is readable).
    pub fn provenance(&self, command: &str) -> anyhow::Result<Provenance> {
        let (name, bytes) = match &self.scene {
            Some(path) => (
                path.display().to_string(),
                std::fs::read(path).map_err(|e| {
                    anyhow::anyhow!("{}: cannot read the scene file: {e}", path.display())
                })?,
            ),
            None => (
                crate::scene::load::EMBEDDED_NAME.to_string(),
                crate::scene::load::THESIS_SCENE.as_bytes().to_vec(),
            ),
        };
        Ok(Provenance::new(
            command,
            &name,
            &bytes,
            &self.set,
            &self.flags,
        ))
    }

    fn attribute(&self, mut e: SceneError) -> SceneError {
        attribute(&mut e, &self.set, &self.flags);
        e
    }
}

/// Attributes `e` to the last of the `--set` overrides `set` that changed
/// its key (`KEY` becomes `--set k=v: KEY`), unless one of a command's
/// `flags` changed it too. A `road.profile` override says that the other
/// road keys stay.
pub fn attribute(e: &mut SceneError, set: &[String], flags: &[String]) {
    if e.key.is_empty() || e.key.starts_with("--set") {
        return;
    }
    let key = dotted_key(&e.key);
    let touches = |o: &String| {
        let path = o.split_once('=').map_or(o.as_str(), |(p, _)| p).trim();
        path == key || path.starts_with(&format!("{key}.")) || key.starts_with(&format!("{path}."))
    };
    // The last override that touched the key decides; a flag's is the flag's.
    if let (Some(i), false) = (set.iter().rposition(touches), flags.iter().any(touches)) {
        let o = &set[i];
        e.key = format!("--set {o}: {key}");
        let path = o.split_once('=').map_or(o.as_str(), |(p, _)| p).trim();
        if path == "road.profile" {
            e.problem.push_str(ROAD_PROFILE_HINT);
        }
    }
}

/// Sanity warnings of the loaded scene, printed once the command has
/// succeeded (an error stays the one line it is).
static WARNINGS: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());

/// Prints the pending sanity warnings on stderr.
pub fn print_warnings() {
    let mut pending = WARNINGS.lock().unwrap_or_else(|e| e.into_inner());
    for w in pending.drain(..) {
        eprintln!("{w}");
    }
}

/// The hint for a clap error caused by `--set key VALUE` with a space where
/// the `=` goes (the value then reads as an unknown flag, `-20000`, or an
/// extra argument): "did you mean --set key=VALUE?".
pub fn spaced_set_hint(e: &clap::Error, args: &[std::ffi::OsString]) -> Option<String> {
    use clap::error::{ContextKind, ContextValue};
    let ContextValue::String(invalid) = e.get(ContextKind::InvalidArg)? else {
        return None;
    };
    let args: Vec<String> = args
        .iter()
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    args.windows(3).find_map(|w| {
        (w[0] == "--set" && !w[1].contains('=') && w[2].starts_with(invalid.as_str())).then(|| {
            format!(
                "did you mean --set {}={}? (`=` between key and value, no space)",
                w[1], w[2]
            )
        })
    })
}

/// Why `--set road.profile=…` alone fails, and what to do instead.
const ROAD_PROFILE_HINT: &str = "; a new road.profile keeps the other road keys of the scene: set the new profile's keys too, or replace the road table as a whole, e.g. --set 'road={profile=\"bump\", length_m=2, height_m=0.05, start_m=5}' (scenes/README.md lists each profile's keys)";

/// The values of every `--set` on the command line (`--set k=v`, `--set=k=v`).
pub fn command_line_sets() -> Vec<String> {
    let args: Vec<String> = std::env::args().collect();
    let mut out = Vec::new();
    let mut i = 1;
    while i < args.len() {
        if args[i] == "--set" {
            if let Some(v) = args.get(i + 1) {
                out.push(v.clone());
            }
            i += 1;
        } else if let Some(v) = args[i].strip_prefix("--set=") {
            out.push(v.to_string());
        } else if args[i] == "--" {
            break;
        }
        i += 1;
    }
    out
}
