//! The K&C curves: the outputs of [`super::metrics`] along a bump sweep,
//! a roll sweep and a steer sweep (docs/kinematics.md §3, §5). The right
//! wheel is the left one's mirror: at body roll φ it is the left wheel at
//! −φ, at rack travel r the left wheel at −r.

use super::corner::Corner;
use super::metrics::{Metrics, metrics};
use super::solver::{Input, Linkage};
use super::sweep::{ReachError, sweep_partial};

/// What the curves need besides the hardpoints.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Context {
    /// Coil spring rate, N/m (for the wheel rate).
    pub spring_rate_n_per_m: f64,
    /// Wheelbase, m (anti-dive, Ackermann).
    pub wheelbase_m: f64,
    /// Centre of gravity height, m (anti-dive).
    pub cg_height_m: f64,
    /// Share of the braking force on the front axle (anti-dive).
    pub front_brake_fraction: f64,
}

/// One bump point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BumpPoint {
    /// Wheel-centre travel, m, bump positive.
    pub travel_m: f64,
    /// The pose's outputs.
    pub metrics: Metrics,
    /// Half-track change at the contact patch, m, outward positive.
    pub half_track_change_m: f64,
    /// Wheel-centre recession, m, rearward positive.
    pub wheel_recession_m: f64,
    /// Anti-dive, % (braking, outboard brakes).
    pub anti_dive_percent: f64,
    /// Spring motion ratio −dL/dz.
    pub spring_motion_ratio: f64,
    /// Damper motion ratio −dL/dz.
    pub damper_motion_ratio: f64,
    /// Wheel rate k·MR², N/m.
    pub wheel_rate_n_per_m: f64,
}

/// Bump travel sweep.
pub fn bump(
    corner: &Corner,
    context: &Context,
    travel_m: &[f64],
) -> Result<Vec<BumpPoint>, ReachError> {
    complete(bump_partial(corner, context, travel_m))
}

/// All the points or the first error.
fn complete<T>(
    (points, mut errors): (Vec<Option<T>>, Vec<ReachError>),
) -> Result<Vec<T>, ReachError> {
    if errors.is_empty() {
        Ok(points.into_iter().flatten().collect())
    } else {
        Err(errors.swap_remove(0))
    }
}

/// [`bump`], keeping the points that can be reached (`None` beyond reach)
/// and the reason each side stopped ([`sweep_partial`]).
pub fn bump_partial(
    corner: &Corner,
    context: &Context,
    travel_m: &[f64],
) -> (Vec<Option<BumpPoint>>, Vec<ReachError>) {
    let linkage = Linkage::new(corner);
    let input = |z| Input {
        travel_m: z,
        ..Input::default()
    };
    let (states, errors) = sweep_partial(&linkage, travel_m, input);
    let design = metrics(&linkage, &super::solver::State::design(), &Input::default());
    let anti_dive =
        100.0 * context.wheelbase_m / context.cg_height_m * context.front_brake_fraction;
    let points = travel_m
        .iter()
        .zip(&states)
        .map(|(&z, st)| {
            let st = st.as_ref()?;
            let m = metrics(&linkage, st, &input(z));
            let (spring, damper) = linkage
                .motion_ratios(st, &input(z))
                .unwrap_or((f64::NAN, f64::NAN));
            Some(BumpPoint {
                travel_m: z,
                metrics: m,
                half_track_change_m: m.contact_patch.y - design.contact_patch.y,
                wheel_recession_m: -(m.wheel_center.x - design.wheel_center.x),
                anti_dive_percent: anti_dive * m.sv_tan_angle,
                spring_motion_ratio: spring,
                damper_motion_ratio: damper,
                wheel_rate_n_per_m: context.spring_rate_n_per_m * spring * spring,
            })
        })
        .collect();
    (points, errors)
}

/// The left corner at `values` and at their mirror (the right wheel), each
/// point `Some` where both sides reached; the right side's errors in the
/// left's terms.
fn both_sides(
    linkage: &Linkage,
    values: &[f64],
    input: impl Fn(f64) -> Input + Copy,
) -> (
    Vec<Option<(super::solver::State, super::solver::State)>>,
    Vec<ReachError>,
) {
    let mirrored: Vec<f64> = values.iter().map(|r| -r).collect();
    let (left, mut errors) = sweep_partial(linkage, values, input);
    let (right, right_errors) = sweep_partial(linkage, &mirrored, input);
    errors.extend(right_errors.into_iter().map(|e| ReachError {
        target: -e.target,
        reached: -e.reached,
        reason: format!("the right wheel: {}", e.reason),
    }));
    let both = left
        .into_iter()
        .zip(right)
        .map(|(l, r)| Some((l?, r?)))
        .collect();
    (both, errors)
}

/// One roll point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollPoint {
    /// Body roll, rad, left side up positive.
    pub roll_rad: f64,
    /// Left wheel outputs (road frame).
    pub left: Metrics,
    /// Right wheel outputs, in its own (mirrored) frame: camber and toe in
    /// the same conventions as the left.
    pub right: Metrics,
    /// Kinematic roll centre (y, height above the road) in the road frame:
    /// where the two wheels' force lines meet; `None` when they are parallel.
    pub roll_centre: Option<[f64; 2]>,
}

/// Body roll sweep; the left wheel at φ and the mirror of the left at −φ.
pub fn roll(corner: &Corner, roll_rad: &[f64]) -> Result<Vec<RollPoint>, ReachError> {
    complete(roll_partial(corner, roll_rad))
}

/// [`roll`], keeping the points both wheels reach (`None` beyond) and the
/// reason each side stopped.
pub fn roll_partial(
    corner: &Corner,
    roll_rad: &[f64],
) -> (Vec<Option<RollPoint>>, Vec<ReachError>) {
    let linkage = Linkage::new(corner);
    let input = |phi| Input {
        roll_rad: phi,
        ..Input::default()
    };
    let (states, errors) = both_sides(&linkage, roll_rad, input);
    let points = roll_rad
        .iter()
        .zip(&states)
        .map(|(&phi, lr)| {
            let (l, r) = lr.as_ref()?;
            let left = metrics(&linkage, l, &input(phi));
            let right = metrics(&linkage, r, &input(-phi));
            // the right wheel's line, mirrored into the common frame
            let (pl, dl) = (
                [left.contact_patch.y, left.contact_patch.z],
                left.fv_force_line,
            );
            let (pr, dr) = (
                [-right.contact_patch.y, right.contact_patch.z],
                [-right.fv_force_line[0], right.fv_force_line[1]],
            );
            Some(RollPoint {
                roll_rad: phi,
                left,
                right,
                roll_centre: meet(pl, dl, pr, dr).map(|[y, z]| [y, z - linkage.ground_z()]),
            })
        })
        .collect();
    (points, errors)
}

/// Where the lines `p + s·d` and `q + t·e` meet (`None`: parallel).
fn meet(p: [f64; 2], d: [f64; 2], q: [f64; 2], e: [f64; 2]) -> Option<[f64; 2]> {
    let det = d[0] * -e[1] + e[0] * d[1];
    if det.abs() < 1e-12 {
        return None;
    }
    let (rx, ry) = (q[0] - p[0], q[1] - p[1]);
    let s = (rx * -e[1] + e[0] * ry) / det;
    Some([p[0] + s * d[0], p[1] + s * d[1]])
}

/// One steer point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteerPoint {
    /// Rack travel, m, toward the left positive.
    pub rack_m: f64,
    /// Left wheel toe, rad, toe-in positive.
    pub toe_left_rad: f64,
    /// Right wheel toe, rad, toe-in positive.
    pub toe_right_rad: f64,
    /// Left wheel steer angle from design, rad, left turn positive.
    pub steer_left_rad: f64,
    /// Right wheel steer angle from design, rad, left turn positive.
    pub steer_right_rad: f64,
    /// Ackermann %: the inner wheel's extra angle over the outer's, as a
    /// share of the ideal (Ackermann) extra; NaN at zero steer.
    pub ackermann_percent: f64,
}

/// Rack travel sweep.
pub fn steer(
    corner: &Corner,
    context: &Context,
    rack_m: &[f64],
) -> Result<Vec<SteerPoint>, ReachError> {
    complete(steer_partial(corner, context, rack_m))
}

/// [`steer`], keeping the points both wheels reach (`None` beyond) and the
/// reason each side stopped.
pub fn steer_partial(
    corner: &Corner,
    context: &Context,
    rack_m: &[f64],
) -> (Vec<Option<SteerPoint>>, Vec<ReachError>) {
    let linkage = Linkage::new(corner);
    let input = |r| Input {
        rack_m: r,
        ..Input::default()
    };
    let (states, errors) = both_sides(&linkage, rack_m, input);
    let design = metrics(&linkage, &super::solver::State::design(), &Input::default());
    let track = 2.0 * design.contact_patch.y;
    let points = rack_m
        .iter()
        .zip(&states)
        .map(|(&r, lr)| {
            let (l, rt) = lr.as_ref()?;
            let toe_left = metrics(&linkage, l, &input(r)).toe_rad;
            let toe_right = metrics(&linkage, rt, &input(-r)).toe_rad;
            let steer_left = -(toe_left - design.toe_rad);
            let steer_right = toe_right - design.toe_rad;
            Some(SteerPoint {
                rack_m: r,
                toe_left_rad: toe_left,
                toe_right_rad: toe_right,
                steer_left_rad: steer_left,
                steer_right_rad: steer_right,
                ackermann_percent: ackermann_percent(
                    steer_left,
                    steer_right,
                    track,
                    context.wheelbase_m,
                ),
            })
        })
        .collect();
    (points, errors)
}

/// Ackermann % of a pair of steer angles (left turn positive): the inner
/// wheel's extra angle over the outer's as a share of the ideal one, from
/// cot δ_o − cot δ_i = track / wheelbase. NaN when the wheels point straight.
pub fn ackermann_percent(left_rad: f64, right_rad: f64, track_m: f64, wheelbase_m: f64) -> f64 {
    let turn = left_rad + right_rad;
    if turn.abs() < 1e-9 {
        return f64::NAN;
    }
    // on a left turn the left wheel is the inner one
    let sign = turn.signum();
    let (inner, outer) = if sign > 0.0 {
        (left_rad, right_rad)
    } else {
        (-right_rad, -left_rad)
    };
    if outer <= 0.0 {
        return f64::NAN;
    }
    let ideal = (1.0 / (1.0 / outer.tan() - track_m / wheelbase_m)).atan();
    let ideal = if ideal < 0.0 {
        ideal + std::f64::consts::PI
    } else {
        ideal
    };
    100.0 * (inner - outer) / (ideal - outer)
}
