//! The Rayleigh damping curve: the modal damping ratio that proportional
//! damping C = a₁M + a₂K (thesis eq 3.36) gives a mode of frequency ω,
//!
//! ```text
//! ξ(ω) = a₁ / (2ω) + a₂ ω / 2        (thesis eq 3.37)
//! ```
//!
//! on a frequency grid, with each mode's (ω_n, ξ_n) marked. The curve has
//! its minimum ξ = √(a₁a₂) at ω = √(a₁/a₂).

use crate::model::Rayleigh;

/// One mode marked on the curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeDamping {
    /// Mode number, 0-based.
    pub mode_index: usize,
    /// Natural frequency ω_n, rad/s.
    pub natural_frequency_rad_s: f64,
    /// Damping ratio ξ_n (eq 3.37), dimensionless.
    pub damping_ratio: f64,
}

/// ξ(ω) on a grid with the modes marked.
#[derive(Debug, Clone, PartialEq)]
pub struct RayleighCurve {
    /// The coefficients.
    pub damping: Rayleigh,
    /// The grid ω, rad/s.
    pub frequencies_rad_s: Vec<f64>,
    /// ξ(ω) at each grid point, dimensionless.
    pub damping_ratios: Vec<f64>,
    /// The modes' damping.
    pub modes: Vec<ModeDamping>,
    /// Where ξ is smallest, ω = √(a₁/a₂), rad/s (`None` unless a₁, a₂ > 0).
    pub minimum_frequency_rad_s: Option<f64>,
}

/// The curve of `damping` at `frequencies_rad_s`, marking
/// `natural_frequencies_rad_s`.
pub fn rayleigh_curve(
    damping: Rayleigh,
    frequencies_rad_s: &[f64],
    natural_frequencies_rad_s: &[f64],
) -> RayleighCurve {
    let (a1, a2) = (damping.a1_per_s, damping.a2_s);
    RayleighCurve {
        damping,
        frequencies_rad_s: frequencies_rad_s.to_vec(),
        damping_ratios: frequencies_rad_s
            .iter()
            .map(|&w| damping.ratio_at(w))
            .collect(),
        modes: natural_frequencies_rad_s
            .iter()
            .enumerate()
            .map(|(mode_index, &w)| ModeDamping {
                mode_index,
                natural_frequency_rad_s: w,
                damping_ratio: damping.ratio_at(w),
            })
            .collect(),
        minimum_frequency_rad_s: (a1 > 0.0 && a2 > 0.0).then(|| (a1 / a2).sqrt()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::frequency_response::log_grid;

    /// Thesis eq 3.39 with ξ = 0.2 for modes at ω = 9 and 80 rad/s gives
    /// a₁ = 2ξω_iω_j/(ω_i+ω_j), a₂ = 2ξ/(ω_i+ω_j); the curve must pass
    /// through ξ = 0.2 at both modes (eq 3.38), and a₁ rounds to the thesis'
    /// printed 3.236.
    #[test]
    fn curve_through_two_modes_of_equal_damping() {
        let (wi, wj, xi) = (9.0, 80.0, 0.2);
        let damping = Rayleigh {
            a1_per_s: xi * 2.0 * wi * wj / (wi + wj),
            a2_s: xi * 2.0 / (wi + wj),
        };
        assert!((damping.a1_per_s - 3.236).abs() < 5e-4);
        let grid: Vec<f64> = log_grid(1.0, 500.0, 200).unwrap();
        let curve = rayleigh_curve(damping, &grid, &[wi, wj]);
        for m in &curve.modes {
            assert!((m.damping_ratio - xi).abs() < 1e-12, "{m:?}");
        }
        // Between the two modes ξ < 0.2, outside it is above.
        for (w, x) in curve.frequencies_rad_s.iter().zip(&curve.damping_ratios) {
            if *w > wi * 1.01 && *w < wj * 0.99 {
                assert!(*x < xi);
            } else if *w < wi * 0.99 || *w > wj * 1.01 {
                assert!(*x > xi);
            }
        }
    }

    /// dξ/dω = −a₁/(2ω²) + a₂/2 = 0 at ω = √(a₁/a₂): no grid point lies below
    /// the analytic minimum √(a₁a₂).
    #[test]
    fn minimum_is_at_the_analytic_point() {
        let damping = Rayleigh {
            a1_per_s: 3.236,
            a2_s: 0.0045,
        };
        let grid = log_grid(1.0, 500.0, 2000).unwrap();
        let curve = rayleigh_curve(damping, &grid, &[]);
        let w_min = curve.minimum_frequency_rad_s.unwrap();
        let xi_min = (damping.a1_per_s * damping.a2_s).sqrt();
        assert!((damping.ratio_at(w_min) - xi_min).abs() < 1e-14);
        assert!(curve.damping_ratios.iter().all(|&x| x >= xi_min - 1e-15));
        assert_eq!(
            rayleigh_curve(Rayleigh::NONE, &grid, &[]).minimum_frequency_rad_s,
            None
        );
    }
}
