//! The design-point values of a corner: motion ratios, camber gain, bump
//! steer, roll-centre height and the static geometry, from the exact
//! solution at zero travel; and the rates they give (docs/kinematics.md §4):
//! wheel rate k·MR², ride rate with the tyre in series, ride frequency.

use super::corner::Corner;
use super::metrics::{Metrics, metrics};
use super::solver::{Input, Linkage, State};

/// Where a design value cannot be found.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignError(pub String);

impl std::fmt::Display for DesignError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// Kinematic values at the design position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Design {
    /// Spring compression per unit wheel travel, −dL/dz.
    pub spring_motion_ratio: f64,
    /// Damper compression per unit wheel travel, −dL/dz.
    pub damper_motion_ratio: f64,
    /// dγ/dz, rad per m of bump (the exact derivative).
    pub camber_gain_rad_per_m: f64,
    /// d(toe)/dz, rad per m of bump, toe-in positive (the exact derivative).
    pub bump_steer_rad_per_m: f64,
    /// The static outputs.
    pub metrics: Metrics,
}

impl Design {
    /// Roll-centre height of the symmetric axle, m (`None`: undefined).
    pub fn roll_centre_height_m(&self) -> Option<f64> {
        self.metrics.roll_centre_height_m()
    }
}

/// The design values of `corner` (checked by [`super::corner::check`]).
/// Fails where the linkage is a mechanism at design (singular Jacobian).
pub fn design(corner: &Corner) -> Result<Design, DesignError> {
    let linkage = Linkage::new(corner);
    let (state, input) = (State::design(), Input::default());
    let cond = linkage.conditioning(&state, &input);
    if cond.is_nan() || cond <= 1e-10 {
        return Err(DesignError(format!(
            "the linkage is singular at design (Jacobian conditioning {cond:.1e}): the upright is a mechanism or an arm is over centre"
        )));
    }
    let t = linkage
        .tangent(&state, &input)
        .ok_or_else(|| DesignError("the constraint Jacobian is singular at design".into()))?;
    let (spring, damper) = linkage
        .motion_ratios(&state, &input)
        .ok_or_else(|| DesignError("the constraint Jacobian is singular at design".into()))?;
    let s = corner.spin_axis();
    let omega = nalgebra::Vector3::new(t[2], t[3], t[4]);
    let ds = omega.cross(&s);
    let camber_gain = -ds.z / (1.0 - s.z * s.z).sqrt();
    let bump_steer = (s.y * ds.x - s.x * ds.y) / (s.x * s.x + s.y * s.y);
    Ok(Design {
        spring_motion_ratio: spring,
        damper_motion_ratio: damper,
        camber_gain_rad_per_m: camber_gain,
        bump_steer_rad_per_m: bump_steer,
        metrics: metrics(&linkage, &state, &input),
    })
}

/// The rates of a quarter car with this geometry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rates {
    /// Coil spring rate k, N/m.
    pub spring_rate_n_per_m: f64,
    /// Spring motion ratio at design.
    pub spring_motion_ratio: f64,
    /// Damper motion ratio at design.
    pub damper_motion_ratio: f64,
    /// Wheel rate k·MR², N/m.
    pub wheel_rate_n_per_m: f64,
    /// Tyre vertical rate, N/m.
    pub tire_rate_n_per_m: f64,
    /// Ride rate: the wheel rate in series with the tyre, N/m.
    pub ride_rate_n_per_m: f64,
    /// Ride frequency √(ride rate / sprung mass)/2π, Hz.
    pub ride_frequency_hz: f64,
}

impl Rates {
    /// The rates from the coil rate `k`, the motion ratios, the tyre rate
    /// and the corner's sprung mass.
    pub fn new(k: f64, spring_mr: f64, damper_mr: f64, tyre: f64, sprung_mass_kg: f64) -> Rates {
        let wheel = k * spring_mr * spring_mr;
        let ride = wheel * tyre / (wheel + tyre);
        Rates {
            spring_rate_n_per_m: k,
            spring_motion_ratio: spring_mr,
            damper_motion_ratio: damper_mr,
            wheel_rate_n_per_m: wheel,
            tire_rate_n_per_m: tyre,
            ride_rate_n_per_m: ride,
            ride_frequency_hz: (ride / sprung_mass_kg).sqrt() / (2.0 * std::f64::consts::PI),
        }
    }
}
