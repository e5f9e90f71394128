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
}

impl SceneArgs {
    /// Loads and validates the scene.
    pub fn load(&self) -> Result<Scene, SceneError> {
        match &self.scene {
            Some(path) => scene::load(path, &self.set),
            None => scene::load_embedded_thesis(&self.set),
        }
    }
}
