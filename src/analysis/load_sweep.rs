//! Load sweep to linear buckling. The axial link loads of a load case
//! ([`super::link_load_cases`]) grow proportionally with a load factor λ; the
//! geometric stiffness is then λ S₁, with S₁ the geometric stiffness (thesis
//! eq 3.8 assembled) of the load case at λ = 1. Linear (Euler) buckling is the
//! smallest positive λ with
//!
//! ```text
//! (K + λ S₁) φ = 0
//! ```
//!
//! solved as the generalized symmetric eigenproblem −S₁ φ = μ K φ with K
//! positive definite, λ = 1/μ for μ > 0 (Cholesky of K). Below λ_cr the natural
//! frequencies follow (K + λ S₁ − ω² M) φ = 0 (thesis eq 3.41), solved by
//! [`crate::modal`]. A load case whose S₁ only stiffens (all links in tension)
//! has no buckling load.
//!
//! Since every link's load scales with the same λ, each link's load at
//! instability is λ_cr P and its utilisation P/P_cr is 1/λ_cr. Per link the
//! utilisation is also reported against the link's own pinned–pinned Euler
//! load P_E = π²EI/L² (the links are hinged at both ends).

use nalgebra::{DMatrix, DVector};

use super::AnalysisError;
use super::generalized_eigen::solve;
use super::link_load_cases::{LoadCase, UnitLoadModel};

/// Eigenvalues μ = 1/λ at or below this fraction of the largest |μ| are taken
/// as zero (a load that never buckles that mode).
pub(crate) const ZERO_RELATIVE: f64 = 1e-12;

/// The linear buckling load factor and mode of a load case.
#[derive(Debug, Clone, PartialEq)]
pub struct Buckling {
    /// λ_cr: the factor on the load case's loads at which K + λS₁ turns
    /// singular.
    pub load_factor: f64,
    /// The buckling mode φ, scaled so that its largest |component| is 1.
    pub mode_shape: DVector<f64>,
}

/// How one link stands in a load case.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkUtilisation {
    /// The link's (member's) name.
    pub name: String,
    /// Axial force at λ = 1, N, tension positive.
    pub axial_force_n: f64,
    /// The link's force at the system's instability, λ_cr P, N.
    pub critical_axial_force_n: Option<f64>,
    /// P/P_cr = 1/λ_cr; 0 when the case never buckles.
    pub load_ratio: f64,
    /// The link's length L, m.
    pub length_m: f64,
    /// Its pinned–pinned Euler load P_E = π²EI/L², N (compression).
    pub euler_load_n: f64,
    /// max(0, −P)/P_E: the link's own compression utilisation.
    pub euler_ratio: f64,
}

/// A load case swept from λ = 0 towards λ_cr.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseSweep {
    /// The load case.
    pub case: LoadCase,
    /// Load factors λ, ascending, from 0 to below λ_cr; λ = 1 is included
    /// whenever it lies below the end.
    pub load_factors: Vec<f64>,
    /// ω², rad²/s², ascending per row, one row per load factor.
    pub omega_squared_rad2_per_s2: Vec<Vec<f64>>,
    /// ω, rad/s, one row per load factor.
    pub natural_frequencies_rad_s: Vec<Vec<f64>>,
    /// Index of λ = 1 in `load_factors`, if it is there.
    pub unit_load_index: Option<usize>,
    /// The buckling load factor and mode, `None` if the case only stiffens.
    pub buckling: Option<Buckling>,
    /// Each link's utilisation.
    pub links: Vec<LinkUtilisation>,
}

/// Grid settings of a sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepSettings {
    /// Number of evenly spaced load factors in [0, λ_end).
    pub points: usize,
    /// λ_end of a case that never buckles.
    pub stable_max_load_factor: f64,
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

/// The load factors of a sweep: λᵢ = λ_end·i/points, i = 0 … points − 1,
/// with λ = 1 added when 0 < 1 < λ_end. Returns the grid and the index of 1.
pub fn load_factor_grid(end: f64, points: usize) -> (Vec<f64>, Option<usize>) {
    let mut grid: Vec<f64> = (0..points)
        .map(|i| end * i as f64 / points as f64)
        .collect();
    if end > 1.0 && !grid.contains(&1.0) {
        grid.push(1.0);
        grid.sort_by(f64::total_cmp);
    }
    let unit = grid.iter().position(|&l| l == 1.0);
    (grid, unit)
}

/// The link forces of `case` and its geometric stiffness S₁ at λ = 1, once
/// the settings are checked (at least one point).
pub(crate) fn case_unit_load(
    model: &UnitLoadModel,
    case: &LoadCase,
    settings: SweepSettings,
) -> Result<(Vec<f64>, DMatrix<f64>), AnalysisError> {
    if settings.points == 0 {
        return Err(AnalysisError::InvalidParameter {
            name: "points",
            constraint: "points ≥ 1",
            value: 0.0,
        });
    }
    let forces: Vec<f64> = case.link_forces_n.iter().map(|(_, p)| *p).collect();
    let s1 = model.geometric_stiffness(&forces);
    Ok((forces, s1))
}

/// Where a sweep ends: at λ_cr, or at the stable maximum for a case that
/// never buckles.
pub(crate) fn sweep_end(
    buckling: Option<&Buckling>,
    settings: SweepSettings,
) -> Result<f64, AnalysisError> {
    match buckling {
        Some(b) => Ok(b.load_factor),
        None if settings.stable_max_load_factor > 0.0 => Ok(settings.stable_max_load_factor),
        None => Err(AnalysisError::InvalidParameter {
            name: "stable_max_load_factor",
            constraint: "stable_max_load_factor > 0",
            value: settings.stable_max_load_factor,
        }),
    }
}

/// Sweeps `case` on `model`: natural frequencies versus load factor up to
/// λ_cr of (K + λS₁)φ = 0, with the buckling mode and each link's margin.
pub fn sweep_case(
    model: &UnitLoadModel,
    case: &LoadCase,
    settings: SweepSettings,
) -> Result<CaseSweep, AnalysisError> {
    let (forces, s1) = case_unit_load(model, case, settings)?;
    let k = &model.elastic_stiffness;
    let buckling = linear_buckling(k, &s1)?;
    let end = sweep_end(buckling.as_ref(), settings)?;
    let (load_factors, unit_load_index) = load_factor_grid(end, settings.points);
    // The modal solver resolves the low modes of a stiff FE model through the
    // inverse form (crate::modal); the plain Cholesky reduction loses digits there.
    let natural_frequencies_rad_s: Vec<Vec<f64>> = load_factors
        .iter()
        .map(|&l| {
            crate::modal::solve_matrices(&model.mass, &(k + &s1 * l), &model.dof_labels)
                .map(|m| m.omega_rad_s)
                .map_err(|_| AnalysisError::NotPositiveDefinite {
                    matrix: "K + λS below λ_cr",
                })
        })
        .collect::<Result<_, _>>()?;
    let omega_squared = natural_frequencies_rad_s
        .iter()
        .map(|row| row.iter().map(|w| w * w).collect())
        .collect();
    let links = link_utilisation(model, &forces, buckling.as_ref());
    Ok(CaseSweep {
        case: case.clone(),
        load_factors,
        omega_squared_rad2_per_s2: omega_squared,
        natural_frequencies_rad_s,
        unit_load_index,
        buckling,
        links,
    })
}

/// Each link's utilisation in a case with link `forces` (N at λ = 1) and
/// `buckling`.
pub(crate) fn link_utilisation(
    model: &UnitLoadModel,
    forces: &[f64],
    buckling: Option<&Buckling>,
) -> Vec<LinkUtilisation> {
    model
        .links
        .iter()
        .zip(forces)
        .map(|(l, &p)| {
            let euler =
                std::f64::consts::PI.powi(2) * l.bending_stiffness_n_m2 / (l.length_m * l.length_m);
            LinkUtilisation {
                name: l.name.clone(),
                axial_force_n: p,
                critical_axial_force_n: buckling.map(|b| b.load_factor * p),
                load_ratio: buckling.map_or(0.0, |b| 1.0 / b.load_factor),
                length_m: l.length_m,
                euler_load_n: euler,
                euler_ratio: (-p).max(0.0) / euler,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    use crate::analysis::link_load_cases::{
        UnitLink, wishbone_load_cases, wishbone_unit_load_model,
    };
    use crate::analysis::test_models::column::*;
    use crate::scene::build::solve_scene;
    use crate::scene::{SceneKind, WishboneScene, load_embedded_thesis};

    fn thesis() -> WishboneScene {
        match load_embedded_thesis(&[]).unwrap().kind {
            SceneKind::DoubleWishbone(s) => *s,
            SceneKind::Frame(_) => unreachable!(),
        }
    }

    /// The pinned–pinned column as a unit-load model: each named link carries
    /// the column's whole geometric stiffness for 1 N of tension.
    fn column_model(links: &[&str]) -> UnitLoadModel {
        let (k, m, s) = pinned_column(1.0);
        UnitLoadModel {
            dof_labels: (0..k.nrows()).map(|i| format!("q{i}")).collect(),
            mass: m,
            elastic_stiffness: k,
            links: links
                .iter()
                .map(|name| UnitLink {
                    name: (*name).into(),
                    geometric_stiffness_per_n: s.clone(),
                    length_m: LENGTH_M,
                    bending_stiffness_n_m2: E_PA * I_M4,
                })
                .collect(),
        }
    }

    fn case(forces_n: &[(&str, f64)]) -> LoadCase {
        LoadCase {
            name: "column".into(),
            speed_kmh: None,
            wheel_load: None,
            link_forces_n: forces_n.iter().map(|(n, p)| ((*n).into(), *p)).collect(),
        }
    }

    fn settings(points: usize, stable_max_load_factor: f64) -> SweepSettings {
        SweepSettings {
            points,
            stable_max_load_factor,
        }
    }

    /// Euler buckling of a pinned–pinned column, P_cr = π²EI/L²: with the
    /// load case P = 1 kN in compression, λ_cr = π²EI/(P L²) within 0.5 %.
    #[test]
    fn pinned_column_buckles_at_the_euler_load() {
        let p_n = 1000.0;
        let model = column_model(&["column"]);
        let sweep = sweep_case(&model, &case(&[("column", -p_n)]), settings(10, 0.0)).unwrap();
        let b = sweep.buckling.expect("a compressed column buckles");
        let euler = PI * PI * E_PA * I_M4 / (p_n * LENGTH_M * LENGTH_M);
        eprintln!(
            "λ_cr = {:.6}, Euler {:.6}, error {:.2e}",
            b.load_factor,
            euler,
            b.load_factor / euler - 1.0
        );
        assert!((b.load_factor / euler - 1.0).abs() < 5e-3);
        // The direct eigenproblem of the scene's buckling advice
        // (modal::buckling_load_factor) finds the sweep's λ_cr.
        let (k, _, s) = pinned_column(-p_n);
        let direct = crate::modal::buckling_load_factor(&k, &s).unwrap();
        assert!(
            (direct / b.load_factor - 1.0).abs() < 1e-6,
            "{direct} {}",
            b.load_factor
        );
        let (k, _, s) = pinned_column(p_n);
        assert_eq!(
            crate::modal::buckling_load_factor(&k, &s),
            None,
            "tension never buckles"
        );
        // The link's own Euler load is the closed form, and the system's
        // critical force of its single link is that load within the FE error.
        let link = &sweep.links[0];
        assert!((link.euler_load_n / (euler * p_n) - 1.0).abs() < 1e-12);
        assert!((link.euler_ratio - p_n / link.euler_load_n).abs() < 1e-15);
        assert!((link.critical_axial_force_n.unwrap() / -link.euler_load_n - 1.0).abs() < 5e-3);
        // The mode is a half sine: v at the middle node is the extreme, and
        // (K + λ_cr S) φ ≈ 0.
        let (k, _, s) = pinned_column(-p_n);
        let residual = (&k + &s * b.load_factor) * &b.mode_shape;
        assert!(residual.amax() < 1e-6 * k.amax());
    }

    /// Thesis eq 3.8 with P > 0 (tension) only stiffens: no buckling.
    #[test]
    fn tension_never_buckles() {
        let model = column_model(&["column"]);
        let sweep = sweep_case(&model, &case(&[("column", 1000.0)]), settings(5, 10.0)).unwrap();
        assert!(sweep.buckling.is_none());
        // λ = 0, 2, 4, 6, 8 and the unit load.
        assert_eq!(sweep.load_factors, vec![0.0, 1.0, 2.0, 4.0, 6.0, 8.0]);
        assert_eq!(sweep.unit_load_index, Some(1));
        // Tension raises the first frequency.
        let w2 = &sweep.omega_squared_rad2_per_s2;
        assert!(w2[5][0] > w2[0][0]);
        assert_eq!(sweep.links[0].load_ratio, 0.0);
        assert_eq!(sweep.links[0].critical_axial_force_n, None);
        assert_eq!(sweep.links[0].euler_ratio, 0.0);
    }

    /// For a pinned–pinned beam-column the first mode and the buckling mode
    /// are both the half sine, so ω₁²(P) = ω₁²(0)(1 − P/P_cr) (e.g. Bazant &
    /// Cedolin, Stability of Structures, §1.5): ω² falls linearly to zero at
    /// λ_cr. The FE shapes differ slightly, hence 0.5 % of ω₁²(0).
    #[test]
    fn first_frequency_squared_falls_linearly_to_zero_at_buckling() {
        let model = column_model(&["column"]);
        let sweep = sweep_case(&model, &case(&[("column", -1000.0)]), settings(20, 0.0)).unwrap();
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
        // At λ_cr itself (outside the sweep) K + λS is singular: ω₁² = 0.
        let (k, m, s) = pinned_column(-1000.0);
        let at_cr = solve(&(&k + &s * lambda_cr), &m, "mass M")
            .unwrap()
            .eigenvalues[0];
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

    /// Two links sharing one λ: each link's force at instability is λ_cr P
    /// and its ratio P/P_cr is 1/λ_cr, whatever its own sign.
    #[test]
    fn each_link_ratio_is_the_inverse_load_factor() {
        let model = column_model(&["upper", "lower"]);
        let sweep = sweep_case(
            &model,
            &case(&[("upper", 2927.0), ("lower", -12009.0)]),
            settings(4, 0.0),
        )
        .unwrap();
        let lambda_cr = sweep.buckling.as_ref().unwrap().load_factor;
        // Net compression 9082 N: λ_cr is the column's Euler load over it.
        let euler = PI * PI * E_PA * I_M4 / (LENGTH_M * LENGTH_M);
        assert!((lambda_cr / (euler / 9082.0) - 1.0).abs() < 5e-3);
        let m = &sweep.links;
        assert_eq!(m[0].critical_axial_force_n, Some(lambda_cr * 2927.0));
        assert_eq!(m[1].critical_axial_force_n, Some(lambda_cr * -12009.0));
        assert!(m.iter().all(|l| l.load_ratio == 1.0 / lambda_cr));
    }

    /// At λ = 1 the `fe_loaded` case has the `fe_loaded` model's frequencies
    /// (thesis §4.4.1: 8.005, 76.099 rad/s).
    #[test]
    fn scene_case_at_unit_load_is_the_loaded_model() {
        let s = thesis();
        let unit = wishbone_unit_load_model(&s).unwrap();
        let cases = wishbone_load_cases(&s);
        let case = cases
            .iter()
            .find(|c| c.name == crate::analysis::suite::BUCKLING_CASE)
            .unwrap();
        let sweep = sweep_case(
            &unit,
            case,
            SweepSettings {
                points: 10,
                stable_max_load_factor: 10.0,
            },
        )
        .unwrap();
        let row = &sweep.natural_frequencies_rad_s[sweep.unit_load_index.unwrap()];
        let models = solve_scene(&load_embedded_thesis(&[]).unwrap()).unwrap();
        let loaded = &crate::scene::build::find(&models, crate::model_id::ModelId::FeLoaded)
            .unwrap()
            .modes
            .omega_rad_s;
        for i in 0..2 {
            assert!(
                (row[i] / loaded[i] - 1.0).abs() < 1e-9,
                "{} vs {}",
                row[i],
                loaded[i]
            );
        }
    }

    #[test]
    fn grid_includes_unit_load_below_the_end() {
        let (g, i) = load_factor_grid(3.0, 4);
        assert_eq!(g, vec![0.0, 0.75, 1.0, 1.5, 2.25]);
        assert_eq!(i, Some(2));
        let (g, i) = load_factor_grid(0.8, 4);
        assert_eq!(g.len(), 4);
        assert_eq!(i, None);
    }
}
