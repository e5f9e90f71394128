//! The standard kinematic outputs of one solved pose (docs/kinematics.md §3),
//! with the sign conventions of SAE J670 / ISO 8855 for the left wheel:
//! camber negative when the wheel top leans inboard; toe positive toe-in;
//! caster positive when the steering axis top leans rearward; kingpin
//! inclination positive when it leans inboard; scrub radius positive when
//! the steering axis meets the ground inboard of the contact patch;
//! mechanical trail positive when it meets the ground ahead of it.
//!
//! Everything is measured in the road frame: the body frame turned by the
//! body roll about the x axis through the ground point on the centreline.

use super::corner::{Point, contact_patch};
use super::solver::{Input, Linkage, Pose, State};
use nalgebra::{Rotation3, Vector2, Vector3};

/// The outputs of one pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metrics {
    /// Camber angle, rad.
    pub camber_rad: f64,
    /// Toe angle, rad, toe-in positive.
    pub toe_rad: f64,
    /// Caster angle, rad.
    pub caster_rad: f64,
    /// Kingpin inclination, rad.
    pub kingpin_rad: f64,
    /// Scrub radius (kingpin offset at the ground), m.
    pub scrub_radius_m: f64,
    /// Mechanical trail, m.
    pub mechanical_trail_m: f64,
    /// Contact patch centre (road frame), m.
    pub contact_patch: Point,
    /// Wheel centre (road frame), m.
    pub wheel_center: Point,
    /// Front-view instant centre (y, z), m; `None` when the arms' front-view
    /// lines are parallel (the centre is at infinity).
    pub fv_instant_centre: Option<[f64; 2]>,
    /// Unit direction (y, z) of the front-view line from the contact patch
    /// toward the instant centre (along the arms when they are parallel).
    pub fv_force_line: [f64; 2],
    /// Side-view instant centre (x, z), m; `None` when parallel.
    pub sv_instant_centre: Option<[f64; 2]>,
    /// tan of the side-view angle from the contact patch to the instant
    /// centre, rising toward the rear positive (the anti-dive angle).
    pub sv_tan_angle: f64,
    /// Spring length, m.
    pub spring_length_m: f64,
    /// Damper length, m.
    pub damper_length_m: f64,
}

impl Metrics {
    /// Front-view swing-arm length: lateral distance from the contact patch
    /// to the instant centre, m, positive when the centre is inboard; infinite
    /// when the arms are parallel.
    pub fn swing_arm_m(&self) -> f64 {
        match self.fv_instant_centre {
            Some(ic) => self.contact_patch.y - ic[0],
            None => f64::INFINITY,
        }
    }

    /// Roll-centre height of a symmetric axle above the road under the
    /// contact patch: where the line from the contact patch through the
    /// front-view instant centre meets the centreline y = 0, m; `None` when
    /// that line is vertical (it never meets it).
    pub fn roll_centre_height_m(&self) -> Option<f64> {
        let [dy, dz] = self.fv_force_line;
        if dy.is_nan() || dy.abs() < 1e-12 {
            return None;
        }
        Some(-self.contact_patch.y * dz / dy)
    }
}

/// The outputs of `state` under `input`.
pub fn metrics(linkage: &Linkage, state: &State, input: &Input) -> Metrics {
    let body = linkage.pose(state, input);
    let c = &linkage.corner;
    let spring_length_m = (c.spring_upper - body.spring_lower).norm();
    let damper_length_m = (c.damper_upper - body.damper_lower).norm();
    let g = Point::new(0.0, 0.0, linkage.ground_z());
    let turn = Rotation3::from_axis_angle(&Vector3::x_axis(), input.roll_rad);
    let to_road = |p: &Point| g + turn * (p - g);
    let p = Pose {
        lca_outer: to_road(&body.lca_outer),
        uca_outer: to_road(&body.uca_outer),
        tierod_outer: to_road(&body.tierod_outer),
        tierod_inner: to_road(&body.tierod_inner),
        wheel_center: to_road(&body.wheel_center),
        spindle_inner: to_road(&body.spindle_inner),
        spring_lower: to_road(&body.spring_lower),
        damper_lower: to_road(&body.damper_lower),
    };
    let pivots = |a: &Point, b: &Point| (to_road(a), to_road(b));
    let lower = pivots(&c.lca_front, &c.lca_rear);
    let upper = pivots(&c.uca_front, &c.uca_rear);
    let s = (p.wheel_center - p.spindle_inner).normalize();
    let cp = contact_patch(&p.wheel_center, &s, c.tire_radius_m);
    let camber_rad = -s.z.clamp(-1.0, 1.0).asin();
    let toe_rad = s.x.atan2(s.y);
    let k = (p.uca_outer - p.lca_outer).normalize();
    let caster_rad = (-k.x).atan2(k.z);
    let kingpin_rad = (-k.y).atan2(k.z);
    let ground = p.lca_outer + k * ((cp.z - p.lca_outer.z) / k.z);
    let lateral = Vector3::new(s.x, s.y, 0.0).normalize();
    let heading = lateral.cross(&Vector3::z());
    let scrub_radius_m = (cp - ground).dot(&lateral);
    let mechanical_trail_m = (ground - cp).dot(&heading);
    // front view: the arms' planes cut by the transverse plane through the contact patch
    let fv = |arm: (Point, Point), joint: &Point| plane_line(arm, joint, 0, cp.x);
    let (fv_ic, fv_dir) = intersect(
        fv(lower, &p.lca_outer),
        fv(upper, &p.uca_outer),
        Vector2::new(cp.y, cp.z),
    );
    let sv = |arm: (Point, Point), joint: &Point| plane_line(arm, joint, 1, cp.y);
    let (sv_ic, sv_dir) = intersect(
        sv(lower, &p.lca_outer),
        sv(upper, &p.uca_outer),
        Vector2::new(cp.x, cp.z),
    );
    // rising toward the rear: dz per unit −dx
    let sv_tan_angle = if sv_dir.x.abs() < 1e-15 {
        f64::INFINITY
    } else {
        sv_dir.y / -sv_dir.x
    };
    Metrics {
        camber_rad,
        toe_rad,
        caster_rad,
        kingpin_rad,
        scrub_radius_m,
        mechanical_trail_m,
        contact_patch: cp,
        wheel_center: p.wheel_center,
        fv_instant_centre: fv_ic.map(|v| [v.x, v.y]),
        fv_force_line: [fv_dir.x, fv_dir.y],
        sv_instant_centre: sv_ic.map(|v| [v.x, v.y]),
        sv_tan_angle,
        spring_length_m,
        damper_length_m,
    }
}

/// A line `n·q = d` in a view plane: normal `n` and offset `d`.
type Line = (Vector2<f64>, f64);

/// The line where the plane through an arm's pivot axis and its ball joint
/// cuts the plane `coordinate[drop] = at` (drop 0: front view, drop 1: side
/// view), in the two remaining coordinates.
fn plane_line(arm: (Point, Point), joint: &Point, drop: usize, at: f64) -> Line {
    let (front, rear) = arm;
    let normal = (rear - front).cross(&(joint - front));
    let offset = normal.dot(&front) - normal[drop] * at;
    let keep = if drop == 0 { [1, 2] } else { [0, 2] };
    (Vector2::new(normal[keep[0]], normal[keep[1]]), offset)
}

/// The intersection of two view lines (`None` when parallel) and the unit
/// direction from `from` toward it (along the lines when parallel, pointing
/// inboard or rearward: toward decreasing first coordinate).
fn intersect(a: Line, b: Line, from: Vector2<f64>) -> (Option<Vector2<f64>>, Vector2<f64>) {
    let (na, da) = a;
    let (nb, db) = b;
    let det = na.x * nb.y - na.y * nb.x;
    let scale = na.norm() * nb.norm();
    if det.abs() > 1e-12 * scale {
        let p = Vector2::new((da * nb.y - db * na.y) / det, (na.x * db - nb.x * da) / det);
        let d = p - from;
        let d = if d.x > 0.0 { -d } else { d };
        if d.norm() > 0.0 {
            (Some(p), d.normalize())
        } else {
            // the centre on the contact patch: the force line is undefined
            (Some(p), Vector2::new(0.0, 1.0))
        }
    } else {
        let d = Vector2::new(na.y, -na.x).normalize();
        (None, if d.x > 0.0 { -d } else { d })
    }
}
