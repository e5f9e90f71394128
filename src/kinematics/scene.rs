//! The kinematics of a validated `double_wishbone` scene: the context the
//! curves need from the vehicle (anti-dive, Ackermann) and the design-point
//! metrics other analyses read (docs/kinematics.md §4–§5): a sweep's
//! `kinematics` columns, the optimiser's design-point targets.

use super::curves::Context;
use crate::scene::WishboneScene;

/// The curves' context of a scene: the coil rate, wheelbase, CG height and
/// the front axle's share of the braking force, taken as its share of the
/// dynamic axle loads in the braking case 1 (an ideal brake balance):
/// β = (L_R + H·a/g)/L.
pub fn context(s: &WishboneScene) -> Context {
    let v = &s.vehicle;
    let a_over_g = v.braking_deceleration_m_s2 / v.gravity_m_s2;
    Context {
        spring_rate_n_per_m: s.quarter_car.spring_rate_n_per_m,
        wheelbase_m: v.wheelbase_m,
        cg_height_m: v.cg_height_m,
        front_brake_fraction: ((v.cg_to_rear_axle_m + v.cg_height_m * a_over_g) / v.wheelbase_m)
            .clamp(0.0, 1.0),
    }
}

/// The design-point values a parameter study compares: one number each.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DesignMetrics {
    /// Spring motion ratio −dL/dz.
    pub spring_motion_ratio: f64,
    /// Damper motion ratio −dL/dz.
    pub damper_motion_ratio: f64,
    /// Camber gain dγ/dz, degrees per metre of bump.
    pub camber_gain_deg_per_m: f64,
    /// Bump steer d(toe)/dz, degrees per metre of bump, toe-in positive.
    pub bump_steer_deg_per_m: f64,
    /// Roll-centre height (symmetric axle), m; NaN where undefined.
    pub roll_centre_height_m: f64,
    /// Wheel rate k·MR², N/m.
    pub wheel_rate_n_per_m: f64,
    /// Ride rate (wheel rate in series with the tire), N/m.
    pub ride_rate_n_per_m: f64,
    /// Ride frequency, Hz.
    pub ride_frequency_hz: f64,
    /// Static camber, degrees.
    pub camber_deg: f64,
    /// Static toe, degrees, toe-in positive.
    pub toe_deg: f64,
    /// Caster, degrees.
    pub caster_deg: f64,
    /// Kingpin inclination, degrees.
    pub kingpin_deg: f64,
    /// Scrub radius, m.
    pub scrub_radius_m: f64,
    /// Mechanical trail, m.
    pub mechanical_trail_m: f64,
    /// Anti-dive, % (NaN when the side-view arms are parallel and level).
    pub anti_dive_percent: f64,
    /// Roll camber dγ/dφ, degrees of camber per degree of body roll
    /// ([`super::curves::roll_camber`]); NaN where the roll cannot be solved.
    pub roll_camber_deg_per_deg: f64,
}

/// The design-point metrics of a scene (computed when it was validated).
pub fn design_metrics(s: &WishboneScene) -> DesignMetrics {
    let d = &s.kinematics;
    let r = &s.rates;
    let m = &d.metrics;
    let finite = |v: f64| if v.is_finite() { v } else { f64::NAN };
    DesignMetrics {
        spring_motion_ratio: d.spring_motion_ratio,
        damper_motion_ratio: d.damper_motion_ratio,
        camber_gain_deg_per_m: d.camber_gain_rad_per_m.to_degrees(),
        bump_steer_deg_per_m: d.bump_steer_rad_per_m.to_degrees(),
        roll_centre_height_m: d.roll_centre_height_m().unwrap_or(f64::NAN),
        wheel_rate_n_per_m: r.wheel_rate_n_per_m,
        ride_rate_n_per_m: r.ride_rate_n_per_m,
        ride_frequency_hz: r.ride_frequency_hz,
        camber_deg: m.camber_rad.to_degrees(),
        toe_deg: m.toe_rad.to_degrees(),
        caster_deg: m.caster_rad.to_degrees(),
        kingpin_deg: m.kingpin_rad.to_degrees(),
        scrub_radius_m: m.scrub_radius_m,
        mechanical_trail_m: m.mechanical_trail_m,
        anti_dive_percent: finite(context(s).anti_dive_percent(m.sv_tan_angle)),
        roll_camber_deg_per_deg: super::curves::roll_camber(&s.corner).unwrap_or(f64::NAN),
    }
}

/// The spring and damper motion ratios at design (−dL/dz of each), for a
/// damper model acting through the linkage: force at the wheel = MR·force
/// along the damper, damping at the wheel = c·MR².
pub fn motion_ratios(s: &WishboneScene) -> (f64, f64) {
    (
        s.kinematics.spring_motion_ratio,
        s.kinematics.damper_motion_ratio,
    )
}
