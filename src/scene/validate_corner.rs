//! Validation of `[hardpoints]`: the 3-D corner (ISO 8855) checked as a
//! linkage and solved at design, and what the rest of the program derives
//! from it — the front-view plane of the FE and rigid models (thesis Fig. 3.5),
//! the lever arms a, b, c, d and δ of eqs 2.24–2.26 (Fig. 2.10b), and the
//! motion ratios and rates (docs/kinematics.md §4, §7).

use super::error::{Checker, SceneError};
use super::raw::{RawHardpoints, RawQuarterCar};
use super::{DrawingGeometry, Hardpoints, QuarterCar};
use crate::kinematics::corner::{self, Corner, Point, RodMount, SpringArm, axis_point_at_x};
use crate::kinematics::{Design, Rates, design};
use crate::vehicle::joint_forces::JointGeometry;

/// The corner and what follows from it.
#[derive(Debug, Clone, Copy)]
pub struct CornerData {
    /// The 3-D hardpoints.
    pub corner: Corner,
    /// Kinematic design values.
    pub design: Design,
    /// The front-view points of the FE and rigid models.
    pub hardpoints: Hardpoints,
    /// Drawing geometry (front view, for the viewer).
    pub drawing: DrawingGeometry,
    /// The spring seat along its arm in the front view, 0 (pivot) … 1 (ball
    /// joint): with a rocker the rod's outer end's (1: on the upright).
    pub seat_fraction: f64,
}

/// The largest coordinate of a hardpoint accepted, m: a corner fits in ±10 m.
pub const MAX_COORDINATE_M: f64 = 10.0;

fn point(c: &Checker, name: &str, p: [f64; 3]) -> Result<Point, SceneError> {
    for (i, v) in p.iter().enumerate() {
        c.within(
            &format!("hardpoints.{name}[{i}]"),
            *v,
            -MAX_COORDINATE_M,
            MAX_COORDINATE_M,
        )?;
    }
    Ok(Point::new(p[0], p[1], p[2]))
}

/// Checks `[hardpoints]` and solves the corner at design.
pub fn corner(c: &Checker, h: &RawHardpoints) -> Result<CornerData, SceneError> {
    let p = |name: &str, v: [f64; 3]| point(c, name, v);
    let spring_lower = p("spring_lower_m", h.spring_lower_m)?;
    let spring_upper = p("spring_upper_m", h.spring_upper_m)?;
    let (spring_arm, rocker) = super::validate_actuation::actuation(c, h, &p)?;
    let corner = Corner {
        lca_front: p("lca_front_m", h.lca_front_m)?,
        lca_rear: p("lca_rear_m", h.lca_rear_m)?,
        lca_outer: p("lca_outer_m", h.lca_outer_m)?,
        uca_front: p("uca_front_m", h.uca_front_m)?,
        uca_rear: p("uca_rear_m", h.uca_rear_m)?,
        uca_outer: p("uca_outer_m", h.uca_outer_m)?,
        tierod_inner: p("tierod_inner_m", h.tierod_inner_m)?,
        tierod_outer: p("tierod_outer_m", h.tierod_outer_m)?,
        spring_lower,
        spring_upper,
        damper_lower: h
            .damper_lower_m
            .map(|v| p("damper_lower_m", v))
            .transpose()?
            .unwrap_or(spring_lower),
        damper_upper: h
            .damper_upper_m
            .map(|v| p("damper_upper_m", v))
            .transpose()?
            .unwrap_or(spring_upper),
        spring_arm,
        rocker,
        wheel_center: p("wheel_center_m", h.wheel_center_m)?,
        spindle_inner: p("spindle_inner_m", h.spindle_inner_m)?,
        tire_radius_m: c.within("hardpoints.tire_radius_m", h.tire_radius_m, 0.05, 2.0)?,
        tire_width_m: c.within("hardpoints.tire_width_m", h.tire_width_m, 0.01, 2.0)?,
    };
    let bad = |e: corner::GeometryError| c.error(&format!("hardpoints.{}_m", e.point), e.problem);
    corner::check(&corner).map_err(bad)?;
    if corner.wheel_center.y <= 0.0 {
        return Err(c.error(
            "hardpoints.wheel_center_m",
            format!(
                "the points are the left corner: y must be > 0 (left of the centreline), got {} m",
                corner.wheel_center.y
            ),
        ));
    }
    if let Some(r) = &corner.rocker {
        super::validate_actuation::check_design(c, r)?;
    }
    let design =
        design(&corner).map_err(|e| c.error("hardpoints.tierod_outer_m", e.to_string()))?;
    // the FE plane: each arm's pivot axis where it crosses its ball joint's transverse plane
    let yz = |p: Point| [p.y, p.z];
    let upper_inner = axis_point_at_x(&corner.uca_front, &corner.uca_rear, corner.uca_outer.x);
    let lower_inner = axis_point_at_x(&corner.lca_front, &corner.lca_rear, corner.lca_outer.x);
    let hardpoints = Hardpoints {
        upper_inner_m: yz(upper_inner),
        upper_outer_m: yz(corner.uca_outer),
        lower_inner_m: yz(lower_inner),
        lower_outer_m: yz(corner.lca_outer),
    };
    // the FE spring's seat: the spring's on its arm, or the rod's outer end
    let (seat_arm, seat_point, seat_key) = match corner.rocker.map(|r| (r.mount, r.rod_outer)) {
        None => (spring_arm, spring_lower, "spring_lower_m"),
        Some((RodMount::UpperArm, p)) => (SpringArm::Upper, p, "pushrod_outer_m"),
        Some((_, p)) => (SpringArm::Lower, p, "pushrod_outer_m"),
    };
    let (inner, outer, key) = match seat_arm {
        SpringArm::Lower => (
            hardpoints.lower_inner_m,
            hardpoints.lower_outer_m,
            "lca_outer_m",
        ),
        SpringArm::Upper => (
            hardpoints.upper_inner_m,
            hardpoints.upper_outer_m,
            "uca_outer_m",
        ),
    };
    for (name, a, b) in [
        (
            "uca_outer_m",
            hardpoints.upper_inner_m,
            hardpoints.upper_outer_m,
        ),
        (
            "lca_outer_m",
            hardpoints.lower_inner_m,
            hardpoints.lower_outer_m,
        ),
    ] {
        let length = (b[0] - a[0]).hypot(b[1] - a[1]);
        if length < 1e-3 {
            return Err(c.error(
                &format!("hardpoints.{name}"),
                format!("the arm's front view (the FE model's plane) must be at least 1 mm long, got {length} m"),
            ));
        }
    }
    let arm = [outer[0] - inner[0], outer[1] - inner[1]];
    let seat = yz(seat_point);
    let on_upright = corner.rocker.is_some_and(|r| r.mount == RodMount::Upright);
    let seat_fraction = if on_upright {
        // a rod on the upright moves with the wheel: the FE spring acts at the ball joint
        1.0
    } else {
        ((seat[0] - inner[0]) * arm[0] + (seat[1] - inner[1]) * arm[1])
            / (arm[0] * arm[0] + arm[1] * arm[1])
    };
    if !on_upright && !(0.05..=0.95).contains(&seat_fraction) {
        return Err(c.error(
            &format!("hardpoints.{seat_key}"),
            format!(
                "in the front view the {} must lie between 5 % and 95 % of the way along the {} arm (the FE model puts a node there), got {:.1} % (from the {key} side)",
                if corner.rocker.is_some() { "pushrod's outer end" } else { "spring seat" },
                seat_arm.as_str(),
                100.0 * seat_fraction
            ),
        ));
    }
    if design.spring_motion_ratio.is_nan() || design.spring_motion_ratio.abs() <= 1e-3 {
        return Err(c.error(
            if corner.rocker.is_some() {
                "hardpoints.spring_lower_m"
            } else {
                "hardpoints.spring_upper_m"
            },
            format!(
                "the spring's motion ratio at design is {:.2e}: the spring does not act on the wheel",
                design.spring_motion_ratio
            ),
        ));
    }
    let drawing = DrawingGeometry {
        wheel_center_m: yz(corner.wheel_center),
        wheel_radius_m: corner.tire_radius_m,
        tire_width_m: corner.tire_width_m,
        arm_spread_m: (corner.lca_front - corner.lca_rear).norm(),
        spring_top_m: yz(spring_upper),
    };
    Ok(CornerData {
        corner,
        design,
        hardpoints,
        drawing,
        seat_fraction,
    })
}

/// The lever arms of Fig. 2.10(b) in the front view of the design position:
/// a and b the lateral distances of A and B inboard of the contact patch, c
/// the height of A above B, d the height of B above the ground, δ the upper
/// arm's inclination (rising inboard positive).
pub fn joint_levers(corner: &Corner) -> JointGeometry {
    let cp = corner.contact_patch();
    let (a, b) = (corner.uca_outer, corner.lca_outer);
    let e = axis_point_at_x(&corner.uca_front, &corner.uca_rear, a.x);
    JointGeometry {
        a_m: cp.y - a.y,
        b_m: cp.y - b.y,
        c_m: a.z - b.z,
        d_m: b.z - cp.z,
        upper_link_angle_rad: (e.z - a.z).atan2(a.y - e.y),
    }
}

/// The lever arms used: those of the geometry, δ overridden when the scene
/// gives `joint_geometry.upper_link_angle_deg`.
pub fn joints(
    c: &Checker,
    geometry: &JointGeometry,
    override_deg: Option<f64>,
) -> Result<JointGeometry, SceneError> {
    if geometry.c_m <= 0.0 {
        return Err(c.error(
            "hardpoints.uca_outer_m",
            format!(
                "the upper ball joint must be above the lower one (c > 0 in eqs 2.24–2.26), got c = {} m",
                geometry.c_m
            ),
        ));
    }
    Ok(JointGeometry {
        upper_link_angle_rad: match override_deg {
            Some(d) => c.angle_deg("joint_geometry.upper_link_angle_deg", d, 80.0)?,
            None => geometry.upper_link_angle_rad,
        },
        ..*geometry
    })
}

/// The coil rate and the quarter car: exactly one of
/// `spring_rate_n_per_m` (the coil) and `wheel_rate_n_per_m` (k·MR²).
pub fn quarter_car(
    c: &Checker,
    q: &RawQuarterCar,
    data: &CornerData,
) -> Result<(QuarterCar, Rates), SceneError> {
    let mr = data.design.spring_motion_ratio;
    let k = match (q.spring_rate_n_per_m, q.wheel_rate_n_per_m) {
        (Some(k), None) => c.positive("quarter_car.spring_rate_n_per_m", k)?,
        (None, Some(w)) => c.positive("quarter_car.wheel_rate_n_per_m", w)? / (mr * mr),
        (Some(_), Some(_)) => {
            return Err(c.error(
                "quarter_car.wheel_rate_n_per_m",
                "give either spring_rate_n_per_m (the coil) or wheel_rate_n_per_m (at the wheel), not both",
            ));
        }
        (None, None) => {
            return Err(c.error(
                "quarter_car.spring_rate_n_per_m",
                "missing: give spring_rate_n_per_m (the coil) or wheel_rate_n_per_m (at the wheel)",
            ));
        }
    };
    let quarter_car = QuarterCar {
        body_mass_kg: c.positive("quarter_car.body_mass_kg", q.body_mass_kg)?,
        wheel_mass_kg: c.positive("quarter_car.wheel_mass_kg", q.wheel_mass_kg)?,
        spring_rate_n_per_m: k,
        tire_rate_n_per_m: c.positive("quarter_car.tire_rate_n_per_m", q.tire_rate_n_per_m)?,
        spring_seat_fraction: data.seat_fraction,
        spring_on_upper_arm: match data.corner.rocker {
            Some(r) => r.mount == RodMount::UpperArm,
            None => data.corner.spring_arm == SpringArm::Upper,
        },
        spring_motion_ratio: mr,
    };
    let rates = Rates::new(
        k,
        mr,
        data.design.damper_motion_ratio,
        quarter_car.tire_rate_n_per_m,
        quarter_car.body_mass_kg,
    );
    Ok((quarter_car, rates))
}
