//! The four load cases of thesis Section 2.3.2, each as axle loads, N.

use super::Vehicle;

/// Normal loads on the front and rear axles, N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxleLoads {
    /// Front axle, N.
    pub front_n: f64,
    /// Rear axle, N.
    pub rear_n: f64,
}

/// Normal loads on the left and right sides in a turn, N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SideLoads {
    /// Outer (right, eq 2.10) side, N.
    pub outer_n: f64,
    /// Inner (left, eq 2.11) side, N.
    pub inner_n: f64,
    /// Total cornering force S = f_s·G, N (eq 2.9).
    pub cornering_force_n: f64,
}

/// Case 1, braking on level ground at deceleration `a`, eqs 2.5–2.6.
pub fn braking_level(v: &Vehicle, deceleration_m_s2: f64) -> AxleLoads {
    let (g, l) = (v.weight_n(), v.wheelbase_m);
    let transfer = v.mass_kg * deceleration_m_s2 * v.cg_height_m;
    AxleLoads {
        front_n: (g * v.cg_to_rear_axle_m + transfer) / l,
        rear_n: (g * v.cg_to_front_axle_m - transfer) / l,
    }
}

/// Case 2, steady cornering at `speed_m_s` on a bank β, eqs 2.8–2.11.
pub fn cornering(v: &Vehicle, speed_m_s: f64) -> SideLoads {
    let (g, b, h) = (v.weight_n(), v.track_m, v.cg_height_m);
    let (sb, cb) = v.bank_rad.sin_cos();
    let lateral = speed_m_s * speed_m_s / (v.gravity_m_s2 * v.curve_radius_m);
    let outer = g / b * (lateral * (h * cb + b / 2.0 * sb) + b / 2.0 * cb - h * sb);
    let inner = g / b * (lateral * (b / 2.0 * sb - h * cb) + b / 2.0 * cb + h * sb);
    SideLoads {
        outer_n: outer,
        inner_n: inner,
        cornering_force_n: v.friction * g,
    }
}

/// Case 3, standing on a downhill grade α, eqs 2.13–2.14.
pub fn downhill(v: &Vehicle) -> AxleLoads {
    let (g, l, h) = (v.weight_n(), v.wheelbase_m, v.cg_height_m);
    let (sa, ca) = v.grade_rad.sin_cos();
    AxleLoads {
        front_n: g / l * (h * sa + v.cg_to_rear_axle_m * ca),
        rear_n: g / l * (v.cg_to_front_axle_m * ca - h * sa),
    }
}

/// Aerodynamic drag F_D = c_D·A·ρ_a/2·V², A = fraction·b·h, N (eqs 2.19–2.20).
pub fn drag_n(v: &Vehicle, speed_m_s: f64) -> f64 {
    let area_m2 = v.frontal_area_fraction * v.width_m * v.height_m;
    v.drag_coefficient * area_m2 * v.air_density_kg_m3 / 2.0 * speed_m_s * speed_m_s
}

/// Case 4 in detail: the friction-limited braking on a downhill grade.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DownhillBraking {
    /// Axle loads, eqs 2.16–2.17.
    pub axles: AxleLoads,
    /// Braking inertia force F_A = m·a, N (eq 2.18).
    pub inertia_force_n: f64,
    /// Deceleration a, m/s², from the braking balance eq 2.23.
    pub deceleration_m_s2: f64,
    /// Drag F_D, N (eq 2.19).
    pub drag_n: f64,
    /// Rolling resistance F_R = G·f_R·cos α, N (eq 2.22).
    pub rolling_resistance_n: f64,
}

/// Case 4, braking at the friction limit on a downhill grade at `speed_m_s`,
/// eqs 2.16–2.23. The deceleration follows from eq 2.23 with the braking force
/// at the friction limit, `f_s·(G_FAdyn + G_RAdyn) = m·a − F_R − F_D + G sin α`,
/// where `G_FAdyn + G_RAdyn = G cos α` (the sum of eqs 2.16 and 2.17).
pub fn downhill_braking(v: &Vehicle, speed_m_s: f64) -> DownhillBraking {
    let (g, l, h) = (v.weight_n(), v.wheelbase_m, v.cg_height_m);
    let (sa, ca) = v.grade_rad.sin_cos();
    let drag = drag_n(v, speed_m_s);
    let rolling = g * v.rolling_resistance * ca;
    let inertia = v.friction * g * ca + rolling + drag - g * sa;
    let drag_height_m = v.height_m / 2.0; // eq 2.21
    let front = (g * (h * sa + v.cg_to_rear_axle_m * ca) + inertia * h - drag * drag_height_m) / l;
    let rear = (g * (v.cg_to_front_axle_m * ca - h * sa) + drag * drag_height_m - inertia * h) / l;
    DownhillBraking {
        axles: AxleLoads {
            front_n: front,
            rear_n: rear,
        },
        inertia_force_n: inertia,
        deceleration_m_s2: inertia / v.mass_kg,
        drag_n: drag,
        rolling_resistance_n: rolling,
    }
}
