//! The drawn state of one suspension: where the body and wheel are and how
//! each arm is displaced, read off a model's coordinates `q` (no viewer
//! types). Rigid models move their arms straight between body and wheel
//! (thesis eq 3.26); FE models bend them through the element shape functions.

use super::geometry::{Profile, fe_profile, lerp2, profile_at, rigid_profile};
use crate::model::ModelKind;
use crate::scene::build::SolvedModel;
use nalgebra::DVector;

/// Shape-function samples drawn per element.
pub const SAMPLES_PER_ELEMENT: usize = 9;

/// Fixed drawing data of a wishbone scene, in the suspension plane (m):
/// the drawing layer's [`crate::drawing::FrontRig`], built once by
/// [`crate::drawing::front_rig`] for both the viewer and the figures.
pub use crate::drawing::FrontRig as Rig;

/// The lower spring seat of `rig` at rest.
pub fn seat_m(rig: &Rig) -> [f64; 2] {
    lerp2(rig.lower_inner_m, rig.lower_outer_m, rig.seat_fraction)
}

/// One drawn state.
#[derive(Debug, Clone)]
pub struct Pose {
    /// Drawn body displacement, m, up positive.
    pub body_dz_m: f64,
    /// Drawn wheel displacement, m, up positive.
    pub wheel_dz_m: f64,
    /// Upper arm displacement profile.
    pub upper: Profile,
    /// Lower arm displacement profile.
    pub lower: Profile,
    /// Drawn displacement of the lower spring seat (lateral, vertical), m.
    pub seat_d_m: [f64; 2],
}

/// The pose of `m` at coordinates `q`: rigid-body motion scaled by
/// `rigid_scale`, link bending and stretching by `bend_scale`.
pub fn pose(
    m: &SolvedModel,
    rig: &Rig,
    q: &DVector<f64>,
    rigid_scale: f64,
    bend_scale: f64,
) -> Pose {
    let out = m
        .model
        .outputs
        .as_ref()
        .expect("a quarter-car model has outputs");
    let (body, wheel) = (
        rigid_scale * q[out.body_dof],
        rigid_scale * q[out.wheel_dof],
    );
    match (&m.layout, m.model.kind) {
        (Some(layout), ModelKind::Frame) => {
            let q_all = layout.expand(q);
            let upper = fe_profile(
                layout,
                "upper",
                &q_all,
                SAMPLES_PER_ELEMENT,
                rigid_scale,
                bend_scale,
            );
            let lower = fe_profile(
                layout,
                "lower",
                &q_all,
                SAMPLES_PER_ELEMENT,
                rigid_scale,
                bend_scale,
            );
            let seat_d_m = profile_at(&lower, rig.seat_fraction);
            Pose {
                body_dz_m: body,
                wheel_dz_m: wheel,
                upper,
                lower,
                seat_d_m,
            }
        }
        _ => {
            let arm = rigid_profile([0.0, body], [0.0, wheel]);
            let seat_d_m = profile_at(&arm, rig.seat_fraction);
            Pose {
                body_dz_m: body,
                wheel_dz_m: wheel,
                upper: arm.clone(),
                lower: arm,
                seat_d_m,
            }
        }
    }
}
