//! The streaming interface between an integrator and whoever wants its
//! results: each output step is handed to an [`Observer`] as it is computed,
//! so a caller can log, plot live or stop mid-run, and no integrator keeps
//! the whole history.

use nalgebra::DVector;
use std::ops::ControlFlow;

/// One output step of M q̈ + C q̇ + (K + S) q = r·y_g(t) (thesis eq 3.40).
#[derive(Debug, Clone, Copy)]
pub struct Sample<'a> {
    /// Time t, s.
    pub t_s: f64,
    /// Road input y_g(t) under the tire, m.
    pub road_m: f64,
    /// Generalized displacements q(t) (m, rad).
    pub q: &'a DVector<f64>,
    /// Generalized velocities q̇(t) (m/s, rad/s).
    pub qd: &'a DVector<f64>,
    /// Generalized accelerations q̈(t) from the equation of motion (m/s², rad/s²).
    pub qdd: &'a DVector<f64>,
}

/// Receives the output steps of a run in time order.
pub trait Observer {
    /// Called once per output step, the first at t = 0. Return
    /// `ControlFlow::Break(())` to stop the run after this sample.
    fn observe(&mut self, sample: &Sample) -> ControlFlow<()>;
}

/// Any `FnMut(&Sample) -> ControlFlow<()>` closure is an observer.
impl<F: FnMut(&Sample) -> ControlFlow<()>> Observer for F {
    fn observe(&mut self, sample: &Sample) -> ControlFlow<()> {
        self(sample)
    }
}

/// An observer that ignores everything (for timing runs).
#[derive(Debug, Default, Clone, Copy)]
pub struct Discard;

impl Observer for Discard {
    fn observe(&mut self, _sample: &Sample) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }
}

/// Hands each sample to several observers in turn; stops when any one asks to.
pub struct Fanout<'o>(pub Vec<&'o mut dyn Observer>);

impl Observer for Fanout<'_> {
    fn observe(&mut self, sample: &Sample) -> ControlFlow<()> {
        let mut flow = ControlFlow::Continue(());
        for observer in self.0.iter_mut() {
            if observer.observe(sample).is_break() {
                flow = ControlFlow::Break(());
            }
        }
        flow
    }
}
