//! Load sweep to linear buckling. The axial link loads of a load case grow
//! proportionally with a load factor λ; the geometric stiffness is then λ S₁,
//! with S₁ the geometric stiffness (thesis eq 3.8 assembled) of the load case
//! at λ = 1. Linear (Euler) buckling is the smallest positive λ with
//!
//! ```text
//! (K + λ S₁) φ = 0
//! ```
//!
//! solved as the generalized symmetric eigenproblem −S₁ φ = μ K φ with K
//! positive definite, λ = 1/μ for μ > 0 (Cholesky of K). Below λ_cr the natural
//! frequencies follow (K + λ S₁ − ω² M) φ = 0 (thesis eq 3.41). A load case
//! whose S₁ only stiffens (all links in tension) has no buckling load.
//!
//! Since every link's load scales with the same λ, each link's load at
//! instability is λ_cr P and its utilisation P/P_cr is 1/λ_cr.

use nalgebra::{DMatrix, DVector};

use super::AnalysisError;
use super::generalized_eigen::solve;

/// Eigenvalues μ = 1/λ at or below this fraction of the largest |μ| are taken
/// as zero (a load that never buckles that mode).
const ZERO_RELATIVE: f64 = 1e-12;

/// The linear buckling load factor and mode of a load case.
#[derive(Debug, Clone, PartialEq)]
pub struct Buckling {
    /// λ_cr: the factor on the load case's loads at which K + λS₁ turns
    /// singular.
    pub load_factor: f64,
    /// The buckling mode φ, scaled so that its largest |component| is 1.
    pub mode_shape: DVector<f64>,
}

/// Natural frequencies versus load factor.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadSweep {
    /// The load factors λ, from 0 towards λ_cr (exclusive).
    pub load_factors: Vec<f64>,
    /// ω² per load factor, ascending per row, rad²/s².
    pub omega_squared_rad2_per_s2: Vec<Vec<f64>>,
    /// ω per load factor, ascending per row, rad/s (NaN where ω² < 0).
    pub natural_frequencies_rad_s: Vec<Vec<f64>>,
    /// The buckling load, or `None` if the load case only stiffens.
    pub buckling: Option<Buckling>,
}

/// One link's axial force in a load case at λ = 1.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkLoad {
    /// The link's name, e.g. `"upper"`.
    pub name: String,
    /// Axial force at λ = 1, N, tension positive.
    pub axial_force_n: f64,
}

/// How close one link comes to instability in a load case.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkMargin {
    /// The link's name.
    pub name: String,
    /// Axial force at λ = 1, N, tension positive.
    pub axial_force_n: f64,
    /// The link's axial force at λ_cr, λ_cr P, N; `None` without buckling.
    pub critical_axial_force_n: Option<f64>,
    /// P/P_cr = 1/λ_cr; 0 without buckling.
    pub load_ratio: f64,
}

/// The smallest positive λ with (K + λ S₁) φ = 0, or `None` if there is none.
pub fn linear_buckling(
    elastic_stiffness: &DMatrix<f64>,
    geometric_stiffness_unit: &DMatrix<f64>,
) -> Result<Option<Buckling>, AnalysisError> {
    let eigen = solve(
        &(-geometric_stiffness_unit),
        elastic_stiffness,
        "elastic stiffness K",
    )?;
    let n = eigen.eigenvalues.len();
    if n == 0 {
        return Ok(None);
    }
    let largest_abs = eigen.eigenvalues.amax();
    let mu = eigen.eigenvalues[n - 1];
    if !(mu > ZERO_RELATIVE * largest_abs) {
        return Ok(None);
    }
    let phi = eigen.eigenvectors.column(n - 1).into_owned();
    let k = phi.iamax();
    Ok(Some(Buckling {
        load_factor: 1.0 / mu,
        mode_shape: &phi / phi[k],
    }))
}

/// ω², rad²/s², ascending, of (K + λ S₁ − ω² M) φ = 0.
pub fn omega_squared_at(
    elastic_stiffness: &DMatrix<f64>,
    mass: &DMatrix<f64>,
    geometric_stiffness_unit: &DMatrix<f64>,
    load_factor: f64,
) -> Result<Vec<f64>, AnalysisError> {
    let stiffness = elastic_stiffness + geometric_stiffness_unit * load_factor;
    Ok(solve(&stiffness, mass, "mass M")?
        .eigenvalues
        .iter()
        .copied()
        .collect())
}

/// Sweeps λ over `points` values λᵢ = λ_end · i / points, i = 0 … points − 1,
/// with λ_end = λ_cr, or `stable_max_load_factor` if the case never buckles.
pub fn load_sweep(
    elastic_stiffness: &DMatrix<f64>,
    mass: &DMatrix<f64>,
    geometric_stiffness_unit: &DMatrix<f64>,
    points: usize,
    stable_max_load_factor: f64,
) -> Result<LoadSweep, AnalysisError> {
    if points == 0 {
        return Err(AnalysisError::InvalidParameter {
            name: "points",
            constraint: "points ≥ 1",
            value: 0.0,
        });
    }
    let buckling = linear_buckling(elastic_stiffness, geometric_stiffness_unit)?;
    let end = match &buckling {
        Some(b) => b.load_factor,
        None if stable_max_load_factor > 0.0 => stable_max_load_factor,
        None => {
            return Err(AnalysisError::InvalidParameter {
                name: "stable_max_load_factor",
                constraint: "stable_max_load_factor > 0",
                value: stable_max_load_factor,
            });
        }
    };
    let load_factors: Vec<f64> = (0..points)
        .map(|i| end * i as f64 / points as f64)
        .collect();
    let omega_squared = load_factors
        .iter()
        .map(|&l| omega_squared_at(elastic_stiffness, mass, geometric_stiffness_unit, l))
        .collect::<Result<Vec<_>, _>>()?;
    let natural_frequencies_rad_s = omega_squared
        .iter()
        .map(|row| row.iter().map(|w2| w2.sqrt()).collect())
        .collect();
    Ok(LoadSweep {
        load_factors,
        omega_squared_rad2_per_s2: omega_squared,
        natural_frequencies_rad_s,
        buckling,
    })
}

/// Each link's P/P_cr = 1/λ_cr for the load case's `buckling`.
pub fn link_margins(links: &[LinkLoad], buckling: Option<&Buckling>) -> Vec<LinkMargin> {
    links
        .iter()
        .map(|link| LinkMargin {
            name: link.name.clone(),
            axial_force_n: link.axial_force_n,
            critical_axial_force_n: buckling.map(|b| b.load_factor * link.axial_force_n),
            load_ratio: buckling.map_or(0.0, |b| 1.0 / b.load_factor),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    use crate::analysis::test_models::column::*;

    /// Euler buckling of a pinned–pinned column, P_cr = π²EI/L²: with the
    /// load case P = 1 kN in compression, λ_cr = π²EI/(P L²) within 0.5 %.
    #[test]
    fn pinned_column_buckles_at_the_euler_load() {
        let p_n = 1000.0;
        let (k, _, s) = pinned_column(-p_n);
        let b = linear_buckling(&k, &s)
            .unwrap()
            .expect("a compressed column buckles");
        let euler = PI * PI * E_PA * I_M4 / (p_n * LENGTH_M * LENGTH_M);
        eprintln!(
            "λ_cr = {:.6}, Euler {:.6}, error {:.2e}",
            b.load_factor,
            euler,
            b.load_factor / euler - 1.0
        );
        assert!((b.load_factor / euler - 1.0).abs() < 5e-3);
        // The mode is a half sine: v at the middle node is the extreme, and
        // (K + λ_cr S) φ ≈ 0.
        let residual = (&k + &s * b.load_factor) * &b.mode_shape;
        assert!(residual.amax() < 1e-6 * k.amax());
    }

    /// Thesis eq 3.8 with P > 0 (tension) only stiffens: no buckling.
    #[test]
    fn tension_never_buckles() {
        let (k, m, s) = pinned_column(1000.0);
        assert_eq!(linear_buckling(&k, &s).unwrap(), None);
        let sweep = load_sweep(&k, &m, &s, 5, 10.0).unwrap();
        assert!(sweep.buckling.is_none());
        assert!((sweep.load_factors[4] - 8.0).abs() < 1e-12);
        // Tension raises the first frequency.
        assert!(sweep.omega_squared_rad2_per_s2[4][0] > sweep.omega_squared_rad2_per_s2[0][0]);
        let margins = link_margins(
            &[LinkLoad {
                name: "column".into(),
                axial_force_n: 1000.0,
            }],
            None,
        );
        assert_eq!(margins[0].load_ratio, 0.0);
        assert_eq!(margins[0].critical_axial_force_n, None);
    }

    /// For a pinned–pinned beam-column the first mode and the buckling mode
    /// are both the half sine, so ω₁²(P) = ω₁²(0)(1 − P/P_cr) (e.g. Bazant &
    /// Cedolin, Stability of Structures, §1.5): ω² falls linearly to zero at
    /// λ_cr. The FE shapes differ slightly, hence 0.5 % of ω₁²(0).
    #[test]
    fn first_frequency_squared_falls_linearly_to_zero_at_buckling() {
        let (k, m, s) = pinned_column(-1000.0);
        let sweep = load_sweep(&k, &m, &s, 20, 0.0).unwrap();
        let lambda_cr = sweep.buckling.as_ref().unwrap().load_factor;
        let w2_0 = sweep.omega_squared_rad2_per_s2[0][0];
        // Unloaded ω₁ = π² √(EI/ρA) / L² (Euler–Bernoulli, pinned–pinned).
        let w1_exact = PI * PI * (E_PA * I_M4 / RHO_A_KG_PER_M).sqrt() / LENGTH_M.powi(2);
        assert!((w2_0.sqrt() / w1_exact - 1.0).abs() < 5e-3);
        let mut worst = 0.0f64;
        for (l, row) in sweep
            .load_factors
            .iter()
            .zip(&sweep.omega_squared_rad2_per_s2)
        {
            let linear = w2_0 * (1.0 - l / lambda_cr);
            worst = worst.max((row[0] - linear).abs() / w2_0);
        }
        let at_cr = omega_squared_at(&k, &m, &s, lambda_cr).unwrap()[0];
        eprintln!(
            "worst deviation from linear {worst:.2e} of ω₁²(0); ω₁²(λ_cr)/ω₁²(0) = {:.2e}",
            at_cr / w2_0
        );
        assert!(worst < 5e-3);
        assert!(at_cr.abs() < 1e-6 * w2_0);
        // Sorted rows, all below λ_cr.
        assert!(sweep.load_factors.iter().all(|&l| l < lambda_cr));
        assert!(
            sweep
                .omega_squared_rad2_per_s2
                .iter()
                .all(|r| r.windows(2).all(|w| w[0] <= w[1]))
        );
    }

    #[test]
    fn each_link_ratio_is_the_inverse_load_factor() {
        let b = Buckling {
            load_factor: 4.0,
            mode_shape: DVector::zeros(1),
        };
        let links = [
            LinkLoad {
                name: "upper".into(),
                axial_force_n: 2927.0,
            },
            LinkLoad {
                name: "lower".into(),
                axial_force_n: -12009.0,
            },
        ];
        let m = link_margins(&links, Some(&b));
        assert_eq!(m[1].critical_axial_force_n, Some(-48036.0));
        assert!(m.iter().all(|l| l.load_ratio == 0.25));
    }
}
