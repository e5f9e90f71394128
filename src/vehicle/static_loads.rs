//! Static axle and wheel loads, thesis eqs 2.1–2.4.

use super::Vehicle;

/// Static loads on the axles and on one front wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticLoads {
    /// Front axle G_FA = G·L_R/L, N (eq 2.2).
    pub front_axle_n: f64,
    /// Rear axle G_RA = G·L_F/L, N (eq 2.3).
    pub rear_axle_n: f64,
    /// One front wheel G_FAw = G_FA/2, N (eq 2.4).
    pub front_wheel_n: f64,
}

/// Eqs 2.1–2.4.
pub fn static_loads(v: &Vehicle) -> StaticLoads {
    let g = v.weight_n();
    let front = g * v.cg_to_rear_axle_m / v.wheelbase_m;
    StaticLoads {
        front_axle_n: front,
        rear_axle_n: g * v.cg_to_front_axle_m / v.wheelbase_m,
        front_wheel_n: front / 2.0,
    }
}
