//! The drawing geometry of a wishbone scene in the suspension plane
//! (lateral y, height z; thesis Fig. 3.5), read through [`front_rig`], the
//! one place that knows where the scene keeps its hardpoints.

use crate::scene::WishboneScene;

/// Fixed drawing data of one suspension, m, in the plane (lateral, height).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrontRig {
    /// Upper arm body pivot.
    pub upper_inner_m: [f64; 2],
    /// Upper ball joint A.
    pub upper_outer_m: [f64; 2],
    /// Lower arm body pivot.
    pub lower_inner_m: [f64; 2],
    /// Lower ball joint B.
    pub lower_outer_m: [f64; 2],
    /// Spring seat along the lower arm, 0 inner … 1 outer.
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

/// The adapter: the drawing geometry of scene `s` (its 2-D front-view
/// hardpoints, drawing-only data and coil, eq 3.12). Re-point this one
/// function when the scene's hardpoints change form.
pub fn front_rig(s: &WishboneScene) -> FrontRig {
    let h = &s.hardpoints;
    let d = &s.drawing;
    FrontRig {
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

impl FrontRig {
    /// The body's inboard face, lateral m (inboard of both pivots).
    pub fn body_face_m(&self) -> f64 {
        self.upper_inner_m[0].min(self.lower_inner_m[0]) - 0.05
    }

    /// The body's bottom and top, m.
    pub fn body_z_m(&self) -> [f64; 2] {
        [self.lower_inner_m[1] - 0.1, self.spring_top_m[1] + 0.04]
    }

    /// The lateral extent of everything drawn, m: body face − 0.45 … tire.
    pub fn lateral_extent_m(&self) -> [f64; 2] {
        [
            self.body_face_m() - 0.45,
            self.wheel_center_m[0] + self.tire_width_m,
        ]
    }
}
