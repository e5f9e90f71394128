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
    m: &SolvedModel,
    speed_kmh: f64,
) -> anyhow::Result<Vec<ChannelSample>> {
    let spec = s.simulation.spec();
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
