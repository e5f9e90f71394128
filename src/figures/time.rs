//! The time responses the figures plot (thesis Figs 4.1–4.4): one model at
//! one speed simulated with the scene's settings, every channel kept at up
//! to [`MAX_POINTS`] evenly spaced output steps.

use crate::dynamics::{ChannelSample, Observer, Sample, simulate};
use crate::scene::WishboneScene;
use crate::scene::build::{SolvedModel, road_input};
use std::ops::ControlFlow;

/// Most points kept per run (every k-th output step).
pub const MAX_POINTS: usize = 2500;

struct Keep<'a> {
    m: &'a SolvedModel,
    every: usize,
    seen: usize,
    out: Vec<ChannelSample>,
}

impl Observer for Keep<'_> {
    fn observe(&mut self, s: &Sample) -> ControlFlow<()> {
        if self.seen.is_multiple_of(self.every) {
            let outputs = self.m.model.outputs.as_ref().expect("outputs");
            self.out.push(ChannelSample::new(outputs, s));
        }
        self.seen += 1;
        ControlFlow::Continue(())
    }
}

/// The response of `m` at `speed_kmh` on the scene's road.
pub fn response(
    s: &WishboneScene,
    models: &[SolvedModel],
    m: &SolvedModel,
    speed_kmh: f64,
) -> anyhow::Result<Vec<ChannelSample>> {
    let spec = crate::scene::durations::run_spec(s, models, speed_kmh);
    let steps = (spec.duration_s * spec.output_hz).round() as usize + 1;
    let mut keep = Keep {
        m,
        every: steps.div_ceil(MAX_POINTS).max(1),
        seen: 0,
        out: Vec::new(),
    };
    simulate(&m.model, &road_input(&s.road, speed_kmh), &spec, &mut keep)
        .map_err(|e| anyhow::anyhow!("model `{}` at {speed_kmh} km/h: {e}", m.model.name))?;
    Ok(keep.out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::build::solve_scene;
    use crate::scene::{SceneKind, durations};

    /// On a bump road with no `simulation.duration_s` the figures cover the
    /// same time as `run` and `simulate`: the bump's end plus five body-mode
    /// time constants (durations::run_duration_s), not the 5 s default.
    #[test]
    fn a_bump_response_runs_until_it_has_settled_as_run_does() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenes/starter/passenger_car.toml");
        let scene = crate::scene::load(&path, &[]).unwrap();
        let models = solve_scene(&scene).unwrap();
        let SceneKind::DoubleWishbone(s) = &scene.kind else {
            panic!("a double wishbone scene")
        };
        let v = s.speeds_kmh[0];
        let want = durations::run_duration_s(s, &models, v);
        assert!(s.simulation.duration_auto && (want - s.simulation.duration_s).abs() > 0.5);
        let rigid = crate::scene::build::find(&models, crate::model_id::ModelId::Rigid).unwrap();
        let run = response(s, &models, rigid, v).unwrap();
        let last = run.last().unwrap().time_s;
        assert!(
            (last - want).abs() <= 1.0 / s.simulation.output_hz * 50.0,
            "{last} vs {want}"
        );
    }
}
