//! Everything the load analysis gives for a scene: static loads, and per
//! speed the four load cases, G_dyn and S_dyn, the joint forces and the link
//! axial forces (thesis Section 4.1, Tables 4.2–4.3).

use super::joint_forces::{JointForces, JointGeometry, joint_forces};
use super::load_cases::{self, AxleLoads, DownhillBraking, SideLoads};
use super::static_loads::{StaticLoads, static_loads};
use super::wheel_load::{WheelLoad, dynamic_wheel_load};
use super::{Vehicle, kmh_to_m_s};

/// Loads at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedLoads {
    /// Vehicle speed, km/h.
    pub speed_kmh: f64,
    /// Case 1, braking on level ground.
    pub braking_level: AxleLoads,
    /// Case 2, cornering.
    pub cornering: SideLoads,
    /// Case 3, on the downhill grade.
    pub downhill: AxleLoads,
    /// Case 4, braking on the downhill grade.
    pub downhill_braking: DownhillBraking,
    /// G_dyn and S_dyn on the outer front wheel.
    pub wheel: WheelLoad,
    /// Forces at joints A and B.
    pub joints: JointForces,
}

/// The load analysis of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadReport {
    /// Static loads.
    pub static_loads: StaticLoads,
    /// One entry per speed.
    pub speeds: Vec<SpeedLoads>,
}

/// Loads at `speed_kmh`.
pub fn loads_at(vehicle: &Vehicle, joints: &JointGeometry, speed_kmh: f64) -> SpeedLoads {
    let v = kmh_to_m_s(speed_kmh);
    let wheel = dynamic_wheel_load(vehicle, v);
    SpeedLoads {
        speed_kmh,
        braking_level: load_cases::braking_level(vehicle, vehicle.braking_deceleration_m_s2),
        cornering: load_cases::cornering(vehicle, v),
        downhill: load_cases::downhill(vehicle),
        downhill_braking: load_cases::downhill_braking(vehicle, v),
        wheel,
        joints: joint_forces(&wheel, joints),
    }
}

/// The whole load analysis.
pub fn load_report(vehicle: &Vehicle, joints: &JointGeometry, speeds_kmh: &[f64]) -> LoadReport {
    LoadReport {
        static_loads: static_loads(vehicle),
        speeds: speeds_kmh
            .iter()
            .map(|&s| loads_at(vehicle, joints, s))
            .collect(),
    }
}
