//! The drawn state of one suspension: where the body and wheel are and how
//! each arm is displaced, read off a model's coordinates `q` (no viewer
//! types). Rigid models move their arms straight between body and wheel
//! (thesis eq 3.26); FE models bend them through the element shape functions.

use super::geometry::{Profile, fe_profile, lerp2, profile_at, rigid_profile};
use crate::model::ModelKind;
use crate::scene::WishboneScene;
use crate::scene::build::SolvedModel;
use nalgebra::DVector;

/// Shape-function samples drawn per element.
pub const SAMPLES_PER_ELEMENT: usize = 9;

/// Fixed drawing data of a wishbone scene, in the suspension plane (m).
#[derive(Debug, Clone, Copy)]
pub struct Rig {
    /// Upper arm pivot line.
    pub upper_inner_m: [f64; 2],
    /// Upper ball joint A.
    pub upper_outer_m: [f64; 2],
    /// Lower arm pivot line.
    pub lower_inner_m: [f64; 2],
    /// Lower ball joint B.
    pub lower_outer_m: [f64; 2],
    /// Spring seat position along the lower arm, 0 inner … 1 outer.
    pub seat_fraction: f64,
    /// Upper spring seat on the body.
    pub spring_top_m: [f64; 2],
    /// Wheel centre.
    pub wheel_center_m: [f64; 2],
    /// Tire radius.
    pub wheel_radius_m: f64,
    /// Tire width.
    pub tire_width_m: f64,
    /// Fore–aft spread of each A-arm's inner pivots.
    pub arm_spread_m: f64,
    /// Coil radius of the drawn spring.
    pub coil_radius_m: f64,
    /// Coils drawn.
    pub coil_turns: f64,
}

impl Rig {
    /// The rig of a wishbone scene (coil data from eq 3.12 when given).
    pub fn new(s: &WishboneScene) -> Rig {
        let h = &s.hardpoints;
        let d = &s.drawing;
        Rig {
            upper_inner_m: h.upper_inner_m,
            upper_outer_m: h.upper_outer_m,
            lower_inner_m: h.lower_inner_m,
            lower_outer_m: h.lower_outer_m,
            seat_fraction: s.quarter_car.spring_seat_fraction,
            spring_top_m: d.spring_top_m,
            wheel_center_m: d.wheel_center_m,
            wheel_radius_m: d.wheel_radius_m,
            tire_width_m: d.tire_width_m,
            arm_spread_m: d.arm_spread_m,
            coil_radius_m: s.coil.map_or(0.05, |c| c.coil_radius_m),
            coil_turns: s.coil.map_or(6.0, |c| c.active_coils),
        }
    }

    /// The lower spring seat at rest.
    pub fn seat_m(&self) -> [f64; 2] {
        lerp2(self.lower_inner_m, self.lower_outer_m, self.seat_fraction)
    }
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
