//! Joint forces on the double wishbone, thesis eqs 2.24–2.26 and Table 4.3.
//!
//! Two corrections make Table 4.3 come out of its own G_dyn and S_dyn: the
//! moment balance about B must read `A_x·c + A_y·(a − b) = S_dyn·d − G_dyn·b`
//! (the printed `+ G_dyn·b` gives forces five times too large), and the upper
//! link leans at δ = 9° (the caption prints δ = 0, yet A_y/A_x = 463/2927 =
//! tan 9°). Then `F_A = (S·d − G·b)/(c·cos δ + (a − b)·sin δ)`.

use super::wheel_load::WheelLoad;

/// The link parameters of Figure 2.10(b) and the Table 4.3 caption.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointGeometry {
    /// a, m.
    pub a_m: f64,
    /// b, m: lever of G_dyn about B.
    pub b_m: f64,
    /// c, m: lever of A_x about B.
    pub c_m: f64,
    /// d, m: lever of S_dyn about B.
    pub d_m: f64,
    /// Inclination δ of the upper link AE, rad.
    pub upper_link_angle_rad: f64,
}

/// Forces at the ball joints A (upper) and B (lower), N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointForces {
    /// A_x, N.
    pub a_x: f64,
    /// A_y, N.
    pub a_y: f64,
    /// B_x, N.
    pub b_x: f64,
    /// B_y, N.
    pub b_y: f64,
}

impl JointForces {
    /// Axial force in the upper link, N, tension positive: +A_x.
    pub fn upper_link_n(&self) -> f64 {
        self.a_x
    }

    /// Axial force in the lower link, N, tension positive: −B_x.
    pub fn lower_link_n(&self) -> f64 {
        -self.b_x
    }
}

/// Eqs 2.24 (corrected) – 2.26.
pub fn joint_forces(load: &WheelLoad, geo: &JointGeometry) -> JointForces {
    let (s, c) = geo.upper_link_angle_rad.sin_cos();
    let f_a = (load.lateral_n * geo.d_m - load.vertical_n * geo.b_m)
        / (geo.c_m * c + (geo.a_m - geo.b_m) * s);
    let (a_x, a_y) = (f_a * c, f_a * s);
    JointForces {
        a_x,
        a_y,
        b_x: load.lateral_n + a_x,
        b_y: load.vertical_n - a_y,
    }
}
