//! The one entry to the viewer: [`log_setup`] logs what is known before the
//! simulation (fixed shapes, series styles, the table, every mode
//! animation), and a [`RerunObserver`] per model and speed plugs into
//! [`crate::dynamics::simulate()`] and logs the moving suspension step by step
//! on `sim_time`. The viewer only reads results; nothing here feeds back.

use super::paths::{self, SIM_TIME};
use super::scene3d::{Lifetime, log_pose, log_rig, log_road};
use super::{modes, series, table};
use crate::drawing::{ExactAnimation, exact_rig};
use crate::dynamics::{ChannelSample, Channels, Observer, RoadInput, Sample};
use crate::model_id::ModelId;
use crate::scene::WishboneScene;
use crate::scene::build::SolvedModel;
use crate::vehicle::report::LoadReport;
use rerun::{RecordingStream, RecordingStreamError, RecordingStreamResult};
use std::ops::ControlFlow;

/// Lateral offset of model `index` of `count`: side by side across, centred,
/// `spacing_m` apart, so a front view (looking rearward, +y to the right)
/// shows them left to right in the scene's order, none hiding another.
pub fn model_offset_m(index: usize, count: usize, spacing_m: f64) -> f64 {
    (index as f64 - (count as f64 - 1.0) / 2.0) * spacing_m
}

/// The label drawn over a model.
pub fn model_label(m: &SolvedModel) -> String {
    let name = &m.model.name;
    match (m.id, m.link_forces) {
        (Some(ModelId::Rigid), _) => format!("{name} · 2 DOF"),
        (_, Some(f)) if f.upper_n != 0.0 || f.lower_n != 0.0 => {
            format!("{name} · axial {:+.0} / {:+.0} N", f.upper_n, f.lower_n)
        }
        _ => format!("{name} · flexible, {} DOF", m.model.dof_count()),
    }
}

/// Logs everything that does not depend on the simulation.
pub fn log_setup(
    rec: &RecordingStream,
    title: &str,
    s: &WishboneScene,
    models: &[SolvedModel],
    loads: &LoadReport,
) -> RecordingStreamResult<()> {
    let rig = exact_rig(s);
    for &v in &s.speeds_kmh {
        rec.log_static(paths::sim_speed(v), &rerun::ViewCoordinates::FLU())?;
        for (i, m) in models.iter().enumerate() {
            let x = model_offset_m(i, models.len(), s.view.model_spacing_m);
            log_rig(
                rec,
                &paths::sim_model(v, &m.model.name),
                &rig,
                x,
                &model_label(m),
                i + 1 == models.len(),
                Lifetime::Static,
            )?;
            series::log_styles(rec, v, &m.model.name, i)?;
        }
    }
    table::log_table(rec, title, s, models, loads)?;
    for m in models {
        modes::log_modes(
            rec,
            m,
            &rig,
            &s.view,
            s.simulation.duration_s,
            s.reference.natural_frequencies_rad_s.get(&m.model.name),
        )?;
    }
    Ok(())
}

/// Lets through the first sample at or after each multiple of a period.
#[derive(Debug, Clone, Copy)]
struct RateGate {
    period_s: f64,
    next_s: f64,
}

impl RateGate {
    fn new(rate_hz: f64) -> Self {
        RateGate {
            period_s: 1.0 / rate_hz,
            next_s: 0.0,
        }
    }

    fn due(&mut self, t_s: f64) -> bool {
        let due = t_s >= self.next_s - 1e-9 * self.period_s;
        if due {
            self.next_s += self.period_s
                * ((t_s - self.next_s) / self.period_s + 1e-9)
                    .floor()
                    .max(0.0)
                + self.period_s;
        }
        due
    }
}

/// 3-D frames between two waits for the sink to write what it has queued.
pub const FLUSH_EVERY_FRAMES: usize = 250;

/// Output steps buffered before a plot chunk is sent with `send_columns`.
pub const SERIES_CHUNK: usize = 65_536;

/// Logs one model's run over one road as it is simulated.
pub struct RerunObserver<'a> {
    rec: &'a RecordingStream,
    model: &'a SolvedModel,
    road: &'a RoadInput,
    anim: ExactAnimation<'a>,
    root: String,
    speed_kmh: f64,
    magnification: f64,
    with_road_series: bool,
    live: bool,
    channels: Channels,
    frame_gate: RateGate,
    plot_gate: RateGate,
    frames: usize,
    error: Option<RecordingStreamError>,
}

impl<'a> RerunObserver<'a> {
    /// An observer for model `index` of the scene at `speed_kmh` over `road`;
    /// `live` logs the plots step by step, otherwise they are sent whole by
    /// [`finish`](Self::finish).
    pub fn new(
        rec: &'a RecordingStream,
        s: &WishboneScene,
        model: &'a SolvedModel,
        index: usize,
        speed_kmh: f64,
        road: &'a RoadInput,
        live: bool,
    ) -> Self {
        let outputs = model
            .model
            .outputs
            .as_ref()
            .expect("a quarter-car model has outputs");
        RerunObserver {
            rec,
            model,
            road,
            anim: ExactAnimation::new(
                &exact_rig(s),
                model,
                format!("model `{}` at {speed_kmh} km/h", model.model.name),
            ),
            root: paths::sim_model(speed_kmh, &model.model.name),
            speed_kmh,
            magnification: s.view.magnification,
            with_road_series: index == 0,
            live,
            channels: Channels::new(outputs),
            frame_gate: RateGate::new(s.view.frame_hz),
            plot_gate: RateGate::new(s.view.plot_hz),
            frames: 0,
            error: None,
        }
    }

    fn log(&mut self, s: &Sample) -> RecordingStreamResult<()> {
        self.rec.set_duration_secs(SIM_TIME, s.t_s);
        // The 3-D view at `view.frame_hz`, the plots at `view.plot_hz`.
        if self.frame_gate.due(s.t_s) {
            let t = s.t_s;
            let st = self
                .anim
                .state(s.q, 1.0, self.magnification, || format!("t = {t:.3} s"));
            if let Some(w) = self.anim.take_warning() {
                eprintln!("warning: {w}");
            }
            log_pose(self.rec, &self.root, &self.anim.rig, &st)?;
            log_road(
                self.rec,
                &self.root,
                &self.anim.rig,
                self.road.speed_m_s * s.t_s,
                |x| self.road.profile.height_m(x),
            )?;
            self.frames += 1;
            // Bounded memory on long runs: let the sink catch up now and then
            // instead of queueing the whole run.
            // A failed flush (viewer gone) is reported by the sinks' stop
            // check and by the final flush.
            if self.frames.is_multiple_of(FLUSH_EVERY_FRAMES) {
                let _ = self.rec.flush_blocking();
            }
        }
        if !self.plot_gate.due(s.t_s) {
            return Ok(());
        }
        let outputs = self.model.model.outputs.as_ref().expect("outputs");
        let c = ChannelSample::new(outputs, s);
        if self.live {
            series::log_step(
                self.rec,
                self.speed_kmh,
                &self.model.model.name,
                self.with_road_series,
                &c,
            )?;
        } else {
            self.channels.push(c);
            // Bounded memory on long runs: send the series in chunks.
            if self.channels.len() >= SERIES_CHUNK {
                let full = std::mem::replace(&mut self.channels, Channels::new(outputs));
                series::send_run(
                    self.rec,
                    self.speed_kmh,
                    &self.model.model.name,
                    self.with_road_series,
                    &full,
                )?;
            }
        }
        Ok(())
    }

    /// Sends what was buffered and returns the number of frames logged.
    pub fn finish(self) -> RecordingStreamResult<usize> {
        if let Some(e) = self.error {
            return Err(e);
        }
        if !self.live {
            series::send_run(
                self.rec,
                self.speed_kmh,
                &self.model.model.name,
                self.with_road_series,
                &self.channels,
            )?;
        }
        self.rec.reset_time();
        Ok(self.frames)
    }
}

impl Observer for RerunObserver<'_> {
    fn observe(&mut self, sample: &Sample) -> ControlFlow<()> {
        match self.log(sample) {
            Ok(()) => ControlFlow::Continue(()),
            Err(e) => {
                self.error = Some(e);
                ControlFlow::Break(())
            }
        }
    }
}
