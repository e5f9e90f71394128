//! The dynamic load on one front wheel, thesis Table 4.2 ("Case 2 + Case 4").
//!
//! The thesis does not print how it combined the cases. This program takes
//! the front axle load of Case 4 (friction-limited braking on the downhill
//! grade, eqs 2.16–2.23) and gives the outer wheel its Case 2 share
//! `G_RSdyn/G` (eq 2.10): `G_dyn = G_FAdyn,case4 · G_RSdyn/G`. That lands
//! within 0.25 % of Table 4.2 at both speeds. The lateral load is eq 2.9 on
//! that wheel, `S_dyn = f_s·G_dyn`; the thesis' S_dyn is 0.529·G_dyn at both
//! speeds, which no printed formula gives — the difference is reported, not
//! tuned away.

use super::{Vehicle, load_cases};

/// Vertical and lateral load on the outer front wheel, N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelLoad {
    /// Vertical load G_dyn, N.
    pub vertical_n: f64,
    /// Lateral load S_dyn, N.
    pub lateral_n: f64,
}

/// G_dyn and S_dyn at `speed_m_s`.
pub fn dynamic_wheel_load(v: &Vehicle, speed_m_s: f64) -> WheelLoad {
    let front_axle = load_cases::downhill_braking(v, speed_m_s).axles.front_n;
    let outer_share = load_cases::cornering(v, speed_m_s).outer_n / v.weight_n();
    let vertical = front_axle * outer_share;
    WheelLoad {
        vertical_n: vertical,
        lateral_n: v.friction * vertical,
    }
}
