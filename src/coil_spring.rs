//! The helical coil spring of the suspension, thesis Section 3.2.4, eq 3.12:
//! its rate from the wire and coil dimensions.

/// The coil data of eq 3.12.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoilSpring {
    /// Wire diameter d, m.
    pub wire_diameter_m: f64,
    /// Shear modulus G_s, Pa.
    pub shear_modulus_pa: f64,
    /// Active coils n.
    pub active_coils: f64,
    /// Coil radius R_s, m.
    pub coil_radius_m: f64,
}

impl CoilSpring {
    /// Eq 3.12: k = G_s d⁴ / (64 n R_s³), N/m.
    pub fn rate_n_per_m(&self) -> f64 {
        self.shear_modulus_pa * self.wire_diameter_m.powi(4)
            / (64.0 * self.active_coils * self.coil_radius_m.powi(3))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Eq 3.12 by hand for d = 10 mm, G_s = 80 GPa, n = 8, R_s = 50 mm:
    /// 8·10¹⁰ · 10⁻⁸ / (64 · 8 · 1.25·10⁻⁴) = 800/0.064 = 12 500 N/m.
    #[test]
    fn rate_is_eq_3_12() {
        let c = CoilSpring {
            wire_diameter_m: 0.01,
            shear_modulus_pa: 80e9,
            active_coils: 8.0,
            coil_radius_m: 0.05,
        };
        assert!((c.rate_n_per_m() / 12_500.0 - 1.0).abs() < 1e-12);
    }
}
