//! One exact-kinematic animation of one model (a time response, a mode):
//! its frames' states solved in order, each continued from the one before
//! ([`mod@super::exact_rig`]), and the first frame whose travel lies beyond the
//! linkage's reach turned into one warning naming the subject, the time,
//! the travel asked and the travel drawn instead. The caller prints it.

use super::exact_rig::{ExactRig, ExactState, exact_state};
use crate::kinematics::follow::Follower;
use crate::scene::build::SolvedModel;
use nalgebra::DVector;

/// The frames of one animation, drawn exactly.
#[derive(Debug, Clone)]
pub struct ExactAnimation<'a> {
    /// The rig drawn.
    pub rig: ExactRig,
    model: &'a SolvedModel,
    follower: Follower,
    subject: String,
    clamped: bool,
    pending: Option<String>,
}

impl<'a> ExactAnimation<'a> {
    /// An animation of `model` on `rig`; `subject` names it in the warning
    /// (e.g. "model `fe` at 80 km/h").
    pub fn new(rig: &ExactRig, model: &'a SolvedModel, subject: impl Into<String>) -> Self {
        ExactAnimation {
            rig: *rig,
            model,
            follower: rig.follower(),
            subject: subject.into(),
            clamped: false,
            pending: None,
        }
    }

    /// The next frame's state at coordinates `q` (scales as
    /// [`exact_state`]); `when` says when it is (e.g. "t = 1.20 s"), for the warning.
    pub fn state(
        &mut self,
        q: &DVector<f64>,
        rigid_scale: f64,
        bend_scale: f64,
        when: impl FnOnce() -> String,
    ) -> ExactState {
        let st = exact_state(
            &self.rig,
            self.model,
            &mut self.follower,
            q,
            rigid_scale,
            bend_scale,
        );
        if let (Some(c), false) = (&st.clamp, self.clamped) {
            self.clamped = true;
            self.pending = Some(format!(
                "{}: the wheel's travel relative to the body reaches {:+.1} mm at {}, beyond the linkage's reach — {}. The 3-D animation draws the linkage at {:+.1} mm while the travel is out of reach; the computed results are not affected",
                self.subject,
                1e3 * c.target_m,
                when(),
                c.reason,
                1e3 * c.reached_m
            ));
        }
        st
    }

    /// The warning of the first clamped frame, once.
    pub fn take_warning(&mut self) -> Option<String> {
        self.pending.take()
    }

    /// Whether any frame so far was beyond reach.
    pub fn clamped(&self) -> bool {
        self.clamped
    }
}
