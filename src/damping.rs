//! Rayleigh (proportional) damping, thesis Section 3.3.4, eqs 3.36–3.39.

use crate::model::Rayleigh;

/// a₁ and a₂ that give modes `omega_i` and `omega_j` (rad/s) the damping
/// ratios `xi_i` and `xi_j`: the solution of eq 3.38.
pub fn rayleigh_for_two_modes(omega_i: f64, xi_i: f64, omega_j: f64, xi_j: f64) -> Rayleigh {
    // Eq 3.38 times two: a₁/ω + a₂ω = 2ξ at both modes; Cramer's rule.
    let det = omega_j / omega_i - omega_i / omega_j;
    let a1 = 2.0 * (xi_i * omega_j - xi_j * omega_i) / det;
    let a2 = 2.0 * (xi_j / omega_i - xi_i / omega_j) / det;
    Rayleigh {
        a1_per_s: a1,
        a2_s: a2,
    }
}

/// Eq 3.39: the same ratio ξ on both modes,
/// `a₁ = 2ξ ωi ωj/(ωi + ωj)`, `a₂ = 2ξ/(ωi + ωj)`.
pub fn rayleigh_equal_ratio(omega_i: f64, omega_j: f64, xi: f64) -> Rayleigh {
    let sum = omega_i + omega_j;
    Rayleigh {
        a1_per_s: xi * 2.0 * omega_i * omega_j / sum,
        a2_s: xi * 2.0 / sum,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq_3_39_is_the_equal_ratio_solution_of_eq_3_38() {
        let (wi, wj, xi) = (9.1, 80.2, 0.2);
        let general = rayleigh_for_two_modes(wi, xi, wj, xi);
        let equal = rayleigh_equal_ratio(wi, wj, xi);
        assert!((general.a1_per_s - equal.a1_per_s).abs() < 1e-12);
        assert!((general.a2_s - equal.a2_s).abs() < 1e-15);
        // and both modes get ξ back through eq 3.37
        assert!((equal.ratio_at(wi) - xi).abs() < 1e-12 && (equal.ratio_at(wj) - xi).abs() < 1e-12);
    }

    #[test]
    fn thesis_coefficients_follow_from_rounded_frequencies() {
        // Section 4.2 prints a₁ = 3.236, a₂ = 0.0045 for ξ = 0.2; eq 3.39 with
        // ω = 9 and 80 rad/s gives exactly those (docs/derivations.md, "Rayleigh coefficients").
        let r = rayleigh_equal_ratio(9.0, 80.0, 0.2);
        assert!((r.a1_per_s - 3.236).abs() < 5e-4, "{}", r.a1_per_s);
        assert!((r.a2_s - 0.0045).abs() < 5e-5, "{}", r.a2_s);
    }
}
