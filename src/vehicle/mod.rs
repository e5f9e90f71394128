//! Vehicle kinetics, thesis Chapter 2 and Section 4.1: static axle loads,
//! the four load cases, the dynamic load on one front wheel, and the joint
//! forces on the double wishbone (eqs 2.24–2.26).

pub mod joint_forces;
pub mod load_cases;
pub mod report;
pub mod static_loads;
pub mod wheel_load;

/// The vehicle data of Table 4.1 and Section 4.1, in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    /// Total mass m, kg.
    pub mass_kg: f64,
    /// Gravitational acceleration g, m/s².
    pub gravity_m_s2: f64,
    /// Overall width b, m.
    pub width_m: f64,
    /// Front track B, m.
    pub track_m: f64,
    /// Overall height h, m.
    pub height_m: f64,
    /// Height of the centre of gravity H, m.
    pub cg_height_m: f64,
    /// Wheelbase L, m.
    pub wheelbase_m: f64,
    /// Distance from the front axle to the centre of gravity L_F, m.
    pub cg_to_front_axle_m: f64,
    /// Distance from the rear axle to the centre of gravity L_R, m.
    pub cg_to_rear_axle_m: f64,
    /// Tire–road friction coefficient f_s.
    pub friction: f64,
    /// Radius of the bend R, m.
    pub curve_radius_m: f64,
    /// Downhill grade α, rad.
    pub grade_rad: f64,
    /// Bank angle β, rad.
    pub bank_rad: f64,
    /// Rolling resistance coefficient f_R.
    pub rolling_resistance: f64,
    /// Aerodynamic drag coefficient c_D.
    pub drag_coefficient: f64,
    /// Air density ρ_a, kg/m³.
    pub air_density_kg_m3: f64,
    /// Frontal area as a fraction of b·h (eq 2.20 uses 0.80).
    pub frontal_area_fraction: f64,
    /// Braking deceleration for Case 1, m/s² (the thesis names ECE R13's
    /// minimum without printing it).
    pub braking_deceleration_m_s2: f64,
}

impl Vehicle {
    /// Weight G = m·g, N (eq 2.1).
    pub fn weight_n(&self) -> f64 {
        self.mass_kg * self.gravity_m_s2
    }
}

/// Converts km/h to m/s.
pub fn kmh_to_m_s(speed_kmh: f64) -> f64 {
    speed_kmh / 3.6
}
