//! The plane frame element, thesis Section 3.2.
//!
//! Local freedoms `{u₁, v₁, θ₁, u₂, v₂, θ₂}` (eq 3.1); element length
//! `ℓ = 2a`. Elastic stiffness eq 3.6, geometric stiffness eq 3.8 (axial force
//! `P`, tension positive), consistent mass eq 3.10, rotation to global axes
//! eqs 3.13–3.20.

use nalgebra::{Matrix6, SMatrix};

/// Cross-section and material of a frame member.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Young's modulus E, Pa.
    pub youngs_modulus_pa: f64,
    /// Cross-sectional area A, m².
    pub area_m2: f64,
    /// Second moment of area I_z about the bending axis, m⁴.
    pub second_moment_m4: f64,
    /// Density ρ, kg/m³.
    pub density_kg_m3: f64,
}

impl Section {
    /// Axial rigidity EA, N.
    pub fn axial_rigidity_n(&self) -> f64 {
        self.youngs_modulus_pa * self.area_m2
    }

    /// Bending rigidity EI, N·m².
    pub fn bending_rigidity_n_m2(&self) -> f64 {
        self.youngs_modulus_pa * self.second_moment_m4
    }

    /// Mass per unit length ρA, kg/m.
    pub fn mass_per_length_kg_m(&self) -> f64 {
        self.density_kg_m3 * self.area_m2
    }
}

/// Elastic stiffness in local axes, eq 3.6: `EI/(2a³)·[…]` with
/// `(a/r_z)² = a²A/I`.
pub fn local_elastic_stiffness(section: &Section, length_m: f64) -> Matrix6<f64> {
    let a = length_m / 2.0;
    let ar2 = a * a * section.area_m2 / section.second_moment_m4;
    let f = section.bending_rigidity_n_m2() / (2.0 * a.powi(3));
    #[rustfmt::skip]
    let k = Matrix6::new(
         ar2, 0.0,      0.0,         -ar2, 0.0,      0.0,
         0.0, 3.0,      3.0 * a,      0.0, -3.0,     3.0 * a,
         0.0, 3.0 * a,  4.0 * a * a,  0.0, -3.0 * a, 2.0 * a * a,
        -ar2, 0.0,      0.0,          ar2, 0.0,      0.0,
         0.0, -3.0,    -3.0 * a,      0.0, 3.0,     -3.0 * a,
         0.0, 3.0 * a,  2.0 * a * a,  0.0, -3.0 * a, 4.0 * a * a,
    );
    k * f
}

/// Geometric stiffness in local axes, eq 3.8: `P/(60a)·[…]`, tension positive.
pub fn local_geometric_stiffness(axial_force_n: f64, length_m: f64) -> Matrix6<f64> {
    let a = length_m / 2.0;
    #[rustfmt::skip]
    let s = Matrix6::new(
        0.0, 0.0,      0.0,          0.0, 0.0,      0.0,
        0.0, 36.0,     6.0 * a,      0.0, -36.0,    6.0 * a,
        0.0, 6.0 * a,  16.0 * a * a, 0.0, -6.0 * a, -4.0 * a * a,
        0.0, 0.0,      0.0,          0.0, 0.0,      0.0,
        0.0, -36.0,   -6.0 * a,      0.0, 36.0,     -6.0 * a,
        0.0, 6.0 * a, -4.0 * a * a,  0.0, -6.0 * a, 16.0 * a * a,
    );
    s * (axial_force_n / (60.0 * a))
}

/// Consistent mass in local axes, eq 3.10: `ρAa/105·[…]`.
pub fn local_consistent_mass(section: &Section, length_m: f64) -> Matrix6<f64> {
    let a = length_m / 2.0;
    #[rustfmt::skip]
    let m = Matrix6::new(
        70.0, 0.0,       0.0,         35.0, 0.0,        0.0,
        0.0,  78.0,      22.0 * a,    0.0,  27.0,      -13.0 * a,
        0.0,  22.0 * a,  8.0 * a * a, 0.0,  13.0 * a,  -6.0 * a * a,
        35.0, 0.0,       0.0,         70.0, 0.0,        0.0,
        0.0,  27.0,      13.0 * a,    0.0,  78.0,      -22.0 * a,
        0.0, -13.0 * a, -6.0 * a * a, 0.0, -22.0 * a,   8.0 * a * a,
    );
    m * (section.mass_per_length_kg_m() * a / 105.0)
}

/// The rotation R of eq 3.13 for a member inclined at `angle_rad` (β) to the
/// global first axis: local = R · global.
pub fn rotation(angle_rad: f64) -> Matrix6<f64> {
    let (s, c) = angle_rad.sin_cos();
    let mut r = Matrix6::zeros();
    for node in 0..2 {
        let o = 3 * node;
        r[(o, o)] = c;
        r[(o, o + 1)] = s;
        r[(o + 1, o)] = -s;
        r[(o + 1, o + 1)] = c;
        r[(o + 2, o + 2)] = 1.0;
    }
    r
}

/// A local matrix in global axes, eqs 3.18–3.20: `Rᵀ · local · R`.
pub fn to_global(local: &Matrix6<f64>, angle_rad: f64) -> Matrix6<f64> {
    let r = rotation(angle_rad);
    r.transpose() * local * r
}

/// Axial force in the element, N, tension positive, from its global end
/// displacements: `EA/ℓ · (u₂ − u₁)` in local axes.
pub fn axial_force_weights(section: &Section, length_m: f64, angle_rad: f64) -> SMatrix<f64, 1, 6> {
    let r = rotation(angle_rad);
    let ea_l = section.axial_rigidity_n() / length_m;
    (r.row(3) - r.row(0)) * ea_l
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SymmetricEigen;

    fn thesis_section() -> Section {
        // Table 4.5
        Section {
            youngs_modulus_pa: 2.1e11,
            area_m2: 6.0e-4,
            second_moment_m4: 1.2e-7,
            density_kg_m3: 7830.0,
        }
    }

    #[test]
    fn element_matrices_are_symmetric() {
        let s = thesis_section();
        for m in [
            local_elastic_stiffness(&s, 0.2),
            local_geometric_stiffness(1234.0, 0.2),
            local_consistent_mass(&s, 0.2),
            to_global(&local_elastic_stiffness(&s, 0.3), 0.7),
        ] {
            assert!((m - m.transpose()).abs().max() <= 1e-9 * m.abs().max());
        }
    }

    #[test]
    fn free_element_has_exactly_three_rigid_body_modes() {
        let s = thesis_section();
        for angle in [0.0, 0.4, 1.9] {
            let k = to_global(&local_elastic_stiffness(&s, 0.25), angle);
            let eig = SymmetricEigen::new(k);
            let max = eig.eigenvalues.abs().max();
            let zero = eig
                .eigenvalues
                .iter()
                .filter(|l| l.abs() < 1e-9 * max)
                .count();
            assert_eq!(zero, 3, "eigenvalues {:?}", eig.eigenvalues);
        }
    }

    #[test]
    fn consistent_mass_is_positive_definite_and_carries_the_member_mass() {
        let s = thesis_section();
        let m = local_consistent_mass(&s, 0.2);
        assert!(m.cholesky().is_some());
        // A unit rigid translation in v carries the whole member mass ρAℓ.
        let unit_v = nalgebra::Vector6::new(0.0, 1.0, 0.0, 0.0, 1.0, 0.0);
        let mass = (unit_v.transpose() * m * unit_v)[0];
        assert!((mass - 7830.0 * 6.0e-4 * 0.2).abs() < 1e-12);
    }

    #[test]
    fn axial_force_follows_hookes_law_in_any_orientation() {
        let s = thesis_section();
        let angle: f64 = 0.6;
        // Stretch by δ along the member axis.
        let delta = 1e-5;
        let d =
            nalgebra::Vector6::new(0.0, 0.0, 0.0, delta * angle.cos(), delta * angle.sin(), 0.0);
        let p = (axial_force_weights(&s, 0.5, angle) * d)[0];
        assert!((p - s.axial_rigidity_n() * delta / 0.5).abs() < 1e-6);
    }
}
