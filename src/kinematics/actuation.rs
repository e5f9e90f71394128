//! The actuation chain of one pose — wheel → pushrod → rocker → spring and
//! damper — as ratios and, by virtual work, as forces (docs/kinematics.md
//! §8, OptimumK's "motion ratio" and "installation ratio" outputs).
//!
//! Ratios are rates per unit wheel-centre travel z (bump +):
//! - pushrod ratio: the rod's motion along its own axis, toward the rocker,
//!   per unit z, signed by the rod's working sense (+ when a pushrod pushes
//!   or a pullrod pulls in bump);
//! - rocker ratio: the spring's compression per unit pushrod motion;
//! - spring (damper) motion ratio, the installation ratio: compression per
//!   unit z, the product of the two.
//!
//! Forces at a wheel load W (N, the load the suspension carries at the
//! wheel centre) by virtual work, W·δz = F·δ(member): the spring force
//! W/MR_s, the rod force W/(pushrod ratio) (compression for a pushrod,
//! tension for a pullrod), and the rocker pivot's reaction from the
//! rocker's force balance with the rod and the spring (the damper carries no
//! static force).

use super::solver::{Input, Linkage, State};
use super::sweep::sweep_partial;

/// The actuation of one pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuationPoint {
    /// Spring compression per unit wheel travel (installation ratio).
    pub spring_motion_ratio: f64,
    /// Damper compression per unit wheel travel.
    pub damper_motion_ratio: f64,
    /// The rod's motion toward the rocker per unit wheel travel, in its
    /// working sense (NaN with direct actuation).
    pub pushrod_ratio: f64,
    /// The spring's compression per unit rod motion (NaN with direct actuation).
    pub rocker_ratio: f64,
    /// The rocker's angle from design about its pivot axis, rad (NaN with
    /// direct actuation).
    pub rocker_angle_rad: f64,
    /// The spring's force at the wheel load, N, compression positive.
    pub spring_force_n: f64,
    /// The rod's force at the wheel load, N, in its working sense
    /// (compression of a pushrod, tension of a pullrod); NaN with direct actuation.
    pub pushrod_force_n: f64,
    /// The magnitude of the rocker pivot's reaction at the wheel load, N
    /// (NaN with direct actuation).
    pub rocker_pivot_force_n: f64,
}

/// The actuation of `state` under `input` at the wheel load
/// `wheel_load_n`; `None` where the linkage is singular.
pub fn actuation(
    linkage: &Linkage,
    state: &State,
    input: &Input,
    wheel_load_n: f64,
) -> Option<ActuationPoint> {
    let (spring, damper) = linkage.motion_ratios(state, input)?;
    let spring_force_n = wheel_load_n / spring;
    let Some(r) = linkage.rocker() else {
        return Some(ActuationPoint {
            spring_motion_ratio: spring,
            damper_motion_ratio: damper,
            pushrod_ratio: f64::NAN,
            rocker_ratio: f64::NAN,
            rocker_angle_rad: f64::NAN,
            spring_force_n,
            pushrod_force_n: f64::NAN,
            rocker_pivot_force_n: f64::NAN,
        });
    };
    let t = linkage.tangent(state, input)?;
    let outer = linkage.rod_outer(state);
    let inner = r.rotate(&r.rod_inner, state.theta_rocker);
    let toward_rocker = (inner - outer) / r.length_m;
    let sense = r.kind.sense();
    let pushrod_ratio = sense * toward_rocker.dot(&linkage.rod_outer_velocity(state, &t));
    let pushrod_force_n = wheel_load_n / pushrod_ratio;
    // the rocker's balance: the rod's force on it at its inner end, the
    // compressed spring's on its seat (away from the body end) and the pivot's
    let seat = linkage.pose(state, input).spring_lower;
    let spring_axis = (linkage.corner.spring_upper - seat).normalize();
    let on_rocker = toward_rocker * (sense * pushrod_force_n) - spring_axis * spring_force_n;
    Some(ActuationPoint {
        spring_motion_ratio: spring,
        damper_motion_ratio: damper,
        pushrod_ratio,
        rocker_ratio: spring / pushrod_ratio,
        rocker_angle_rad: state.theta_rocker,
        spring_force_n,
        pushrod_force_n,
        rocker_pivot_force_n: on_rocker.norm(),
    })
}

/// The actuation along a sweep of the parameter mapped to an input by
/// `input` (as [`super::sweep::sweep_partial`]): a point beyond reach, or a
/// singular pose, gives NaNs (the sweep's own outputs say why).
pub fn along(
    linkage: &Linkage,
    values: &[f64],
    input: impl Fn(f64) -> Input,
    wheel_load_n: f64,
) -> Vec<ActuationPoint> {
    let (states, _) = sweep_partial(linkage, values, &input);
    values
        .iter()
        .zip(&states)
        .map(|(&v, st)| {
            st.and_then(|st| actuation(linkage, &st, &input(v), wheel_load_n))
                .unwrap_or(NAN_POINT)
        })
        .collect()
}

/// Every value NaN: a point beyond reach.
pub const NAN_POINT: ActuationPoint = ActuationPoint {
    spring_motion_ratio: f64::NAN,
    damper_motion_ratio: f64::NAN,
    pushrod_ratio: f64::NAN,
    rocker_ratio: f64::NAN,
    rocker_angle_rad: f64::NAN,
    spring_force_n: f64::NAN,
    pushrod_force_n: f64::NAN,
    rocker_pivot_force_n: f64::NAN,
};

/// The progression of a ratio over a sweep, %: its change from the first
/// point to the last relative to its value at design (`at_design`), e.g.
/// +10 % for a rising rate. NaN with fewer than two points.
pub fn progression_percent(values: &[f64], at_design: f64) -> f64 {
    match (values.first(), values.last()) {
        (Some(a), Some(b)) if values.len() >= 2 => 100.0 * (b - a) / at_design,
        _ => f64::NAN,
    }
}
