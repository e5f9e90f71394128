//! The scene arguments every command shares.

use crate::scene::{self, Scene, SceneError};
use clap::Args;
use std::path::PathBuf;

/// Which scene, and what to change in it.
#[derive(Debug, Clone, Args)]
pub struct SceneArgs {
    /// Scene file (TOML); the embedded thesis scene when left out.
    pub scene: Option<PathBuf>,
    /// Override a scene value, e.g. `--set quarter_car.body_mass_kg=800` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Do not print sanity warnings (ride frequency, unit slips, …) on stderr.
    #[arg(long)]
    pub quiet: bool,
}

impl SceneArgs {
    /// Loads and validates the scene.
    pub fn load(&self) -> Result<Scene, SceneError> {
        let scene = match &self.scene {
            Some(path) => scene::load(path, &self.set),
            None => scene::load_embedded_thesis(&self.set),
        }?;
        if !self.quiet {
            let mut pending = WARNINGS.lock().unwrap_or_else(|e| e.into_inner());
            for w in scene::sanity::warnings(&scene) {
                pending.push(format!("warning: {}: {w}", scene.file));
            }
        }
        Ok(scene)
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
