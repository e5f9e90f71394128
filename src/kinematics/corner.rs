//! The 3-D hardpoints of one suspension corner (the left front) in the
//! ISO 8855 vehicle frame: x forward, y left, z up, metres, origin on the
//! ground under the axle centreline. The right corner is the mirror in y.
//! Names follow the field (Lotus, OptimumK, Chrono's `ChDoubleWishbone`); see
//! docs/kinematics.md §1.

use nalgebra::Vector3;

/// A point, m.
pub type Point = Vector3<f64>;

/// Which arm carries the lower spring (and damper) seat.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpringArm {
    /// The lower control arm.
    Lower,
    /// The upper control arm.
    Upper,
}

impl SpringArm {
    /// `"lower"` or `"upper"`.
    pub fn as_str(self) -> &'static str {
        match self {
            SpringArm::Lower => "lower",
            SpringArm::Upper => "upper",
        }
    }
}

/// How the wheel's travel reaches the spring and damper (OptimumK's
/// "suspension type"; docs/kinematics.md §8).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RodKind {
    /// A pushrod: compressed by the wheel's load, usually from the lower arm
    /// (or the upright) up to a rocker high on the body.
    Pushrod,
    /// A pullrod: in tension, usually from the upper arm down to a rocker
    /// low on the body.
    Pullrod,
}

impl RodKind {
    /// `"pushrod"` or `"pullrod"`.
    pub fn as_str(self) -> &'static str {
        match self {
            RodKind::Pushrod => "pushrod",
            RodKind::Pullrod => "pullrod",
        }
    }

    /// +1 for a pushrod, −1 for a pullrod: the sign that makes the rod's
    /// ratio and force positive in its working sense (a pushrod pushes, a
    /// pullrod pulls, in bump).
    pub fn sense(self) -> f64 {
        match self {
            RodKind::Pushrod => 1.0,
            RodKind::Pullrod => -1.0,
        }
    }
}

/// The part that carries the pushrod's (pullrod's) outer end: the lower
/// arm (a pushrod's usual place), the upper arm (a pullrod's) or the upright.
pub type RodMount = Part;

/// A moving part of the corner that can carry a point (a drop link's end).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// The lower control arm (turns about its pivot axis).
    LowerArm,
    /// The upper control arm.
    UpperArm,
    /// The upright (knuckle), a rigid body on the two ball joints.
    Upright,
}

impl Part {
    /// The scene word: `"lower_arm"`, `"upper_arm"`, `"upright"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Part::LowerArm => "lower_arm",
            Part::UpperArm => "upper_arm",
            Part::Upright => "upright",
        }
    }
}

/// A pushrod (or pullrod) and the rocker (bellcrank) it turns: the rod is a
/// link of fixed length between its outer end on an arm or the upright and
/// its inner end on the rocker; the rocker turns on the body about the axis
/// through `pivot` and `axis_point`, and carries the spring's and damper's
/// lower ends (`Corner::spring_lower`, `Corner::damper_lower`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rocker {
    /// Pushrod or pullrod.
    pub kind: RodKind,
    /// What carries the rod's outer end.
    pub mount: RodMount,
    /// The rod's outer end (OptimumK "pushrod outboard", Lotus "push rod
    /// to wishbone/upright").
    pub rod_outer: Point,
    /// The rod's inner end, on the rocker ("pushrod inboard", "push rod to rocker").
    pub rod_inner: Point,
    /// A point on the rocker's pivot axis ("rocker pivot").
    pub pivot: Point,
    /// A second point on the pivot axis ("rocker axis").
    pub axis_point: Point,
}

/// The hardpoints of one corner and its tyre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corner {
    /// Lower arm front chassis pivot.
    pub lca_front: Point,
    /// Lower arm rear chassis pivot.
    pub lca_rear: Point,
    /// Lower ball joint (the thesis' B).
    pub lca_outer: Point,
    /// Upper arm front chassis pivot.
    pub uca_front: Point,
    /// Upper arm rear chassis pivot.
    pub uca_rear: Point,
    /// Upper ball joint (the thesis' A).
    pub uca_outer: Point,
    /// Tie rod inner end (on the rack).
    pub tierod_inner: Point,
    /// Tie rod outer end (on the upright's steering arm).
    pub tierod_outer: Point,
    /// Spring seat on the arm named by `spring_arm`, or on the rocker.
    pub spring_lower: Point,
    /// Spring seat on the body.
    pub spring_upper: Point,
    /// Damper end on the arm named by `spring_arm`, or on the rocker.
    pub damper_lower: Point,
    /// Damper end on the body.
    pub damper_upper: Point,
    /// Which arm carries `spring_lower` and `damper_lower` (direct actuation).
    pub spring_arm: SpringArm,
    /// The pushrod (pullrod) and rocker; `None`: direct actuation, the
    /// spring and damper on the arm `spring_arm`. With a rocker,
    /// `spring_lower` and `damper_lower` lie on the rocker.
    pub rocker: Option<Rocker>,
    /// Wheel centre.
    pub wheel_center: Point,
    /// A second point on the wheel's spin axis, inboard of the wheel centre.
    pub spindle_inner: Point,
    /// Unloaded tyre radius, m.
    pub tire_radius_m: f64,
    /// Tyre width, m.
    pub tire_width_m: f64,
}

/// The rocker's point names (pushrod or pullrod actuation), as scene keys
/// without the `_m` suffix.
pub const ROCKER_POINT_NAMES: [&str; 4] = [
    "pushrod_outer",
    "pushrod_inner",
    "rocker_pivot",
    "rocker_axis",
];

/// The point names, as scene keys without the `_m` suffix.
pub const POINT_NAMES: [&str; 14] = [
    "lca_front",
    "lca_rear",
    "lca_outer",
    "uca_front",
    "uca_rear",
    "uca_outer",
    "tierod_inner",
    "tierod_outer",
    "spring_lower",
    "spring_upper",
    "damper_lower",
    "damper_upper",
    "wheel_center",
    "spindle_inner",
];

/// A point mirrored in the vehicle's x–z plane (left ↔ right).
pub fn mirror(p: &Point) -> Point {
    Point::new(p.x, -p.y, p.z)
}

impl Corner {
    /// The design contact patch: the lowest point of the wheel's mid-plane
    /// circle of radius `tire_radius_m` (docs/kinematics.md §3).
    pub fn contact_patch(&self) -> Point {
        contact_patch(&self.wheel_center, &self.spin_axis(), self.tire_radius_m)
    }

    /// `"direct"`, `"pushrod"` or `"pullrod"`, the scene's words.
    pub fn actuation_name(&self) -> &'static str {
        self.rocker.map_or("direct", |r| r.kind.as_str())
    }

    /// The unit spin axis, pointing outboard (from `spindle_inner` to `wheel_center`).
    pub fn spin_axis(&self) -> Vector3<f64> {
        (self.wheel_center - self.spindle_inner).normalize()
    }
}

/// The lowest point of the circle of radius `r` about `center` in the plane
/// normal to `axis`.
pub fn contact_patch(center: &Point, axis: &Vector3<f64>, r: f64) -> Point {
    let down = -Vector3::z();
    let in_plane = down - axis * axis.dot(&down);
    let n = in_plane.norm();
    if n < 1e-12 {
        return *center + down * r;
    }
    center + in_plane * (r / n)
}

/// A check of the hardpoints that failed: the key (point name without `_m`)
/// and the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct GeometryError {
    /// The point (scene key stem) at fault.
    pub point: &'static str,
    /// What is wrong.
    pub problem: String,
}

/// Checks that the corner is a well-formed linkage at design: pivot axes
/// defined, arms of non-zero length, ball joints apart, tie rod of non-zero
/// length, spin axis defined, spring and damper of non-zero length.
pub fn check(c: &Corner) -> Result<(), GeometryError> {
    let err = |point, problem: String| Err(GeometryError { point, problem });
    for (front, rear, outer, fname, oname) in [
        (
            c.lca_front,
            c.lca_rear,
            c.lca_outer,
            "lca_rear",
            "lca_outer",
        ),
        (
            c.uca_front,
            c.uca_rear,
            c.uca_outer,
            "uca_rear",
            "uca_outer",
        ),
    ] {
        let axis = rear - front;
        if axis.norm() < 1e-3 {
            return err(
                fname,
                format!(
                    "the arm's two chassis pivots must be at least 1 mm apart to define its pivot axis, got {} m",
                    axis.norm()
                ),
            );
        }
        let radius = distance_to_axis(&outer, &front, &axis);
        if radius < 1e-3 {
            return err(
                oname,
                format!(
                    "the ball joint lies on (or within 1 mm of) its arm's pivot axis: the arm has zero length ({radius} m)"
                ),
            );
        }
    }
    let kingpin = (c.uca_outer - c.lca_outer).norm();
    if kingpin < 1e-3 {
        return err(
            "uca_outer",
            format!("the two ball joints must be at least 1 mm apart, got {kingpin} m"),
        );
    }
    let tie = (c.tierod_outer - c.tierod_inner).norm();
    if tie < 1e-3 {
        return err(
            "tierod_outer",
            format!("the tie rod must be at least 1 mm long, got {tie} m"),
        );
    }
    let steer_arm = distance_to_axis(&c.tierod_outer, &c.lca_outer, &(c.uca_outer - c.lca_outer));
    if steer_arm < 1e-3 {
        return err(
            "tierod_outer",
            format!(
                "the tie rod's outer end lies on the steering axis (within 1 mm: {steer_arm} m): the upright would spin freely (a mechanism)"
            ),
        );
    }
    let spin = (c.wheel_center - c.spindle_inner).norm();
    if spin < 1e-3 {
        return err(
            "spindle_inner",
            format!(
                "must be at least 1 mm from wheel_center to define the spin axis, got {spin} m"
            ),
        );
    }
    if let Some(r) = &c.rocker {
        check_rocker(c, r)?;
    }
    for (a, b, name) in [
        (c.spring_lower, c.spring_upper, "spring_upper"),
        (c.damper_lower, c.damper_upper, "damper_upper"),
    ] {
        let l = (b - a).norm();
        if l < 1e-3 {
            return err(
                name,
                format!("the element must be at least 1 mm long, got {l} m"),
            );
        }
    }
    Ok(())
}

/// The rocker's checks: a pivot axis, a rod of non-zero length, the rod's
/// inner end and the spring's and damper's lower ends off the pivot axis
/// (else the rocker cannot turn them).
fn check_rocker(c: &Corner, r: &Rocker) -> Result<(), GeometryError> {
    let err = |point, problem: String| Err(GeometryError { point, problem });
    let axis = r.axis_point - r.pivot;
    if axis.norm() < 1e-3 {
        return err(
            "rocker_axis",
            format!(
                "must be at least 1 mm from rocker_pivot_m to define the rocker's pivot axis, got {} m",
                axis.norm()
            ),
        );
    }
    let rod = (r.rod_inner - r.rod_outer).norm();
    if rod < 1e-3 {
        return err(
            "pushrod_inner",
            format!("the pushrod must be at least 1 mm long, got {rod} m"),
        );
    }
    for (p, name) in [
        (r.rod_inner, "pushrod_inner"),
        (c.spring_lower, "spring_lower"),
        (c.damper_lower, "damper_lower"),
    ] {
        let arm = distance_to_axis(&p, &r.pivot, &axis);
        if arm < 1e-3 {
            return err(
                name,
                format!(
                    "lies on (or within 1 mm of) the rocker's pivot axis ({arm} m): the rocker cannot move it"
                ),
            );
        }
    }
    Ok(())
}

/// Distance of `p` from the line through `on` along `dir`.
pub fn distance_to_axis(p: &Point, on: &Point, dir: &Vector3<f64>) -> f64 {
    let u = dir.normalize();
    let r = p - on;
    (r - u * u.dot(&r)).norm()
}

/// The point of the line through `a` and `b` at `x = x0` (the front-view
/// projection of a pivot axis in the plane of a ball joint); `a` when the
/// axis is transverse (it then has no single point at `x0`).
pub fn axis_point_at_x(a: &Point, b: &Point, x0: f64) -> Point {
    let dx = b.x - a.x;
    if dx.abs() < 1e-9 {
        return (a + b) / 2.0;
    }
    let t = (x0 - a.x) / dx;
    a + (b - a) * t
}
