//! Tests of the multibody corner against closed forms and second methods
//! (docs/multibody.md §10): the test corners and parameter sets shared by
//! the test files.

mod dynamics;
mod errors;
mod kinematic;
mod linear;
mod linear_model;
mod params;
mod statics;

use super::params::{MultibodyParams, Part, Spring, TireContact, combine};
use super::spring::SpringLaw;
use crate::dynamics::damper::{DamperBranch, DamperLaw};
use crate::kinematics::corner::{Corner, Point, SpringArm};
use nalgebra::Matrix3;

pub(super) fn p(x: f64, y: f64, z: f64) -> Point {
    Point::new(x, y, z)
}

/// The thesis-like parallelogram of the kinematics tests: equal, parallel,
/// level arms of length 0.4 m, the upright translates; spring at fraction `f`
/// along the lower arm (motion ratio f).
pub(super) use crate::kinematics::tests::parallelogram;

/// The thesis corner (scenes/thesis.toml's hardpoints): level, equal,
/// parallel 0.4 m arms, the upright's ball joints 58 mm apart laterally
/// (an inclined kingpin), the spring vertical at the middle of the lower arm
/// (motion ratio 0.5, eq 3.26); the damper on the spring's line.
pub(super) fn thesis() -> Corner {
    Corner {
        lca_front: p(0.180, 0.300, 0.26567),
        lca_rear: p(-0.180, 0.300, 0.26567),
        lca_outer: p(0.0, 0.700, 0.26567),
        uca_front: p(0.180, 0.242, 0.51384),
        uca_rear: p(-0.180, 0.242, 0.51384),
        uca_outer: p(0.0, 0.642, 0.51384),
        tierod_inner: p(-0.150, 0.300, 0.390),
        tierod_outer: p(-0.150, 0.700, 0.390),
        spring_lower: p(0.0, 0.500, 0.26567),
        spring_upper: p(0.0, 0.500, 0.760),
        damper_lower: p(0.0, 0.500, 0.26567),
        damper_upper: p(0.0, 0.500, 0.760),
        spring_arm: SpringArm::Lower,
        rocker: None,
        wheel_center: p(0.0, 0.79668, 0.330),
        spindle_inner: p(0.0, 0.700, 0.330),
        tire_radius_m: 0.330,
        tire_width_m: 0.2,
    }
}

/// A 3-D corner: inclined, swept pivot axes, caster, KPI, a tie rod ahead
/// of the axle, spring and damper on the lower arm (as in the kinematics tests).
pub(super) fn car() -> Corner {
    Corner {
        lca_front: p(0.20, 0.36, 0.17),
        lca_rear: p(-0.18, 0.38, 0.19),
        lca_outer: p(0.005, 0.73, 0.13),
        uca_front: p(0.10, 0.45, 0.52),
        uca_rear: p(-0.14, 0.47, 0.54),
        uca_outer: p(-0.02, 0.67, 0.50),
        tierod_inner: p(0.13, 0.38, 0.20),
        tierod_outer: p(0.14, 0.70, 0.17),
        spring_lower: p(0.0, 0.56, 0.15),
        spring_upper: p(0.0, 0.53, 0.62),
        damper_lower: p(0.0, 0.58, 0.15),
        damper_upper: p(-0.01, 0.55, 0.64),
        spring_arm: SpringArm::Lower,
        rocker: None,
        wheel_center: p(0.0, 0.78, 0.31),
        spindle_inner: p(0.0, 0.70, 0.312),
        tire_radius_m: 0.31,
        tire_width_m: 0.215,
    }
}

/// A progressive spring table (rising rate), free length from equilibrium.
pub(super) fn progressive() -> SpringLaw {
    SpringLaw::Table {
        deflection_m: vec![0.0, 0.03, 0.06, 0.09, 0.12],
        force_n: vec![0.0, 1200.0, 2700.0, 4500.0, 7200.0],
    }
}

/// The 3-D corner with masses: slender-rod arms of 1.4 kg/m per leg, an
/// upright of a 30 kg wheel disc plus a 6 kg knuckle offset inboard and up
/// (so its inertia has products and its centre is off the wheel centre),
/// 400 kg body, the progressive spring, 250 kN/m tyre, gravity.
pub(super) fn car_params() -> MultibodyParams {
    let c = car();
    let mut params =
        MultibodyParams::with_defaults(&c, 400.0, 30.0, 1.4, 30_000.0, 250_000.0, 9.81);
    let disc = Part::wheel_disc(&c, 30.0);
    let knuckle = p(0.0, 0.70, 0.36);
    let brick = Matrix3::from_diagonal(&nalgebra::Vector3::new(0.04, 0.03, 0.02));
    params.upright = combine(&[
        (disc.mass_kg, disc.com_m, disc.inertia_kg_m2.tensor()),
        (6.0, knuckle, brick),
    ]);
    params.spring = Spring {
        law: progressive(),
        free_length_m: None,
    };
    // a digressive damper: bump softer than rebound, flattening with speed
    params.damper = DamperLaw::Table {
        bump: DamperBranch {
            velocity_m_s: vec![0.1, 0.5],
            force_n: vec![250.0, 600.0],
        },
        rebound: DamperBranch {
            velocity_m_s: vec![0.1, 0.5],
            force_n: vec![450.0, 1200.0],
        },
    };
    params.tire_damping_n_s_per_m = 150.0;
    params.tire_contact = TireContact::Unilateral;
    params
}

/// The same without any damping and with linear contact (conservative).
pub(super) fn conservative_params() -> MultibodyParams {
    let mut params = car_params();
    params.damper = DamperLaw::Linear(0.0);
    params.tire_damping_n_s_per_m = 0.0;
    params.tire_contact = TireContact::Linear;
    params.spring.law = SpringLaw::Linear {
        rate_n_per_m: 45_000.0,
    };
    params
}
