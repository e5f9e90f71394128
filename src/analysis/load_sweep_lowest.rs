//! The load sweep of [`super::load_sweep`] for large models, computing only
//! what is shown: the lowest few natural frequencies at each load factor and
//! the buckling load, on the variable-band matrices of [`crate::linalg`].
//!
//! - Buckling: the largest eigenvalue μ = 1/λ_cr of L⁻¹(−S₁)L⁻ᵀ (K = L Lᵀ,
//!   the same standard form as [`super::generalized_eigen`]) by Lanczos
//!   ([`crate::linalg::lanczos`]); the mode φ = L⁻ᵀ v.
//! - Frequencies: the lowest `modes` eigenpairs of (K + λS₁) φ = ω² M φ
//!   (thesis eq 3.41) by subspace iteration with a Sturm check
//!   ([`crate::linalg::subspace`]), each load factor started from the
//!   previous one's vectors.
//!
//! A load factor where the iteration fails (a missed eigenvalue) is solved by
//! the dense [`crate::modal::solve_matrices`]. [`sweep_case_shown`] picks
//! this path above [`crate::linalg::DENSE_MAX_DOFS`] coordinates and the
//! dense [`super::load_sweep::sweep_case`] (all frequencies) otherwise.

use nalgebra::DMatrix;

use super::AnalysisError;
use super::link_load_cases::{LoadCase, UnitLoadModel};
use super::load_sweep::{
    Buckling, CaseSweep, SweepSettings, ZERO_RELATIVE, case_unit_load, link_utilisation,
    load_factor_grid, sweep_case, sweep_end,
};
use crate::linalg::skyline::{Skyline, SkylineCholesky, envelope};
use crate::linalg::{DENSE_MAX_DOFS, lanczos, subspace};

/// The sweep `run` shows: the dense [`sweep_case`] for models of at most
/// [`DENSE_MAX_DOFS`] coordinates, else [`sweep_case_lowest`] with the lowest
/// `modes` frequencies per load factor.
pub fn sweep_case_shown(
    model: &UnitLoadModel,
    case: &LoadCase,
    settings: SweepSettings,
    modes: usize,
) -> Result<CaseSweep, AnalysisError> {
    if model.mass.nrows() <= DENSE_MAX_DOFS {
        sweep_case(model, case, settings)
    } else {
        sweep_case_lowest(model, case, settings, modes)
    }
}

/// The smallest positive λ with (K + λS₁)φ = 0 by Lanczos on L⁻¹(−S₁)L⁻ᵀ,
/// given K's factor; `None` if there is none. The same zero threshold as
/// [`super::load_sweep::linear_buckling`].
pub fn linear_buckling_lanczos(
    stiffness: &SkylineCholesky,
    geometric_stiffness_unit: &Skyline,
) -> Option<Buckling> {
    let n = geometric_stiffness_unit.size();
    let mut work = vec![0.0; n];
    let top = lanczos::largest_eigenpair(n, |x, y| {
        work.copy_from_slice(x.as_slice());
        stiffness.backward(&mut work);
        geometric_stiffness_unit.mul(&work, y.as_mut_slice());
        y.neg_mut();
        stiffness.forward(y.as_mut_slice());
    })?;
    if !(top.value > ZERO_RELATIVE * top.largest_abs) {
        return None;
    }
    let mut phi = top.vector.clone();
    stiffness.backward(phi.as_mut_slice());
    let k = phi.iamax();
    Some(Buckling {
        load_factor: 1.0 / top.value,
        mode_shape: &phi / phi[k],
    })
}

/// [`sweep_case`] with only the lowest `modes` frequencies per load factor,
/// by the structured solvers of this module.
pub fn sweep_case_lowest(
    model: &UnitLoadModel,
    case: &LoadCase,
    settings: SweepSettings,
    modes: usize,
) -> Result<CaseSweep, AnalysisError> {
    let (forces, s1) = case_unit_load(model, case, settings)?;
    let k = &model.elastic_stiffness;
    let first = envelope(&[k, &model.mass, &s1]);
    let (k_sky, m_sky, s_sky) = (
        Skyline::from_dense(k, &first),
        Skyline::from_dense(&model.mass, &first),
        Skyline::from_dense(&s1, &first),
    );
    let k_factor = k_sky.cholesky().ok_or(AnalysisError::NotPositiveDefinite {
        matrix: "elastic stiffness K",
    })?;
    let buckling = linear_buckling_lanczos(&k_factor, &s_sky);
    let end = sweep_end(buckling.as_ref(), settings)?;
    let (load_factors, unit_load_index) = load_factor_grid(end, settings.points);
    let not_pd = || AnalysisError::NotPositiveDefinite {
        matrix: "K + λS below λ_cr",
    };
    let mut start: Option<DMatrix<f64>> = None;
    let mut omega_squared: Vec<Vec<f64>> = Vec::with_capacity(load_factors.len());
    for &l in &load_factors {
        let a = k_sky.plus_scaled(l, &s_sky);
        match subspace::lowest_modes(&a, &m_sky, modes, start.as_ref()) {
            Ok(found) => {
                omega_squared.push(found.omega_squared);
                start = Some(found.vectors);
            }
            Err(subspace::SubspaceError::NotPositiveDefinite) => return Err(not_pd()),
            Err(_) => {
                let dense =
                    crate::modal::solve_matrices(&model.mass, &(k + &s1 * l), &model.dof_labels)
                        .map_err(|_| not_pd())?;
                omega_squared.push(
                    dense
                        .omega_rad_s
                        .iter()
                        .take(modes)
                        .map(|w| w * w)
                        .collect(),
                );
                start = None;
            }
        }
    }
    let natural_frequencies_rad_s = omega_squared
        .iter()
        .map(|row| row.iter().map(|w2| w2.max(0.0).sqrt()).collect())
        .collect();
    Ok(CaseSweep {
        case: case.clone(),
        load_factors,
        omega_squared_rad2_per_s2: omega_squared,
        natural_frequencies_rad_s,
        unit_load_index,
        links: link_utilisation(model, &forces, buckling.as_ref()),
        buckling,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::link_load_cases::{wishbone_load_cases, wishbone_unit_load_model};
    use crate::analysis::load_sweep::linear_buckling;
    use crate::scene::{SceneKind, WishboneScene, load_embedded_thesis};
    use nalgebra::DVector;

    /// A buckling mode at unit length with a positive first nonzero
    /// component (a symmetric mode's largest component is ambiguous).
    fn unit_shape(phi: &DVector<f64>) -> DVector<f64> {
        let lead = phi.iter().find(|v| v.abs() > 1e-6 * phi.amax()).unwrap();
        phi.normalize() * lead.signum()
    }

    fn scene(sets: &[&str]) -> WishboneScene {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        match load_embedded_thesis(&sets).unwrap().kind {
            SceneKind::DoubleWishbone(s) => *s,
            SceneKind::Frame(_) => unreachable!(),
        }
    }

    /// Against the dense method (all modes, [`sweep_case`]) on the thesis
    /// scene with 64 elements per arm (386 coordinates), every load case:
    /// λ_cr to 1e-8 (seen: 1.2e-9), the buckling mode to 1e-8 of its length
    /// (up to its sign), the lowest three ω at every load factor to 1e-7:
    /// rounding in the stiff matrices (element stiffness up to 10¹² N/m)
    /// limits either method there; the dense one itself moves ω₁² by
    /// 2.3·10⁻⁸ when the coordinates are merely numbered in reverse.
    #[test]
    fn matches_the_dense_sweep_at_64_elements_per_arm() {
        let s = scene(&["links.elements_per_arm=64"]);
        let unit = wishbone_unit_load_model(&s).unwrap();
        assert!(unit.mass.nrows() > DENSE_MAX_DOFS);
        let settings = SweepSettings {
            points: 6,
            stable_max_load_factor: 10.0,
        };
        let mut worst = (0.0f64, 0.0f64, 0.0f64);
        for case in wishbone_load_cases(&s) {
            let fast = sweep_case_lowest(&unit, &case, settings, 3).unwrap();
            let dense = sweep_case(&unit, &case, settings).unwrap();
            assert_eq!(fast.load_factors.len(), dense.load_factors.len());
            match (&fast.buckling, &dense.buckling) {
                (Some(f), Some(d)) => {
                    worst.0 = worst.0.max((f.load_factor / d.load_factor - 1.0).abs());
                    let diff = (unit_shape(&f.mode_shape) - unit_shape(&d.mode_shape)).amax();
                    worst.1 = worst.1.max(diff);
                }
                (None, None) => {}
                other => panic!("{}: buckling differs: {other:?}", case.name),
            }
            for (l, (f, d)) in fast.load_factors.iter().zip(
                fast.natural_frequencies_rad_s
                    .iter()
                    .zip(&dense.natural_frequencies_rad_s),
            ) {
                assert_eq!(f.len(), 3);
                for i in 0..3 {
                    let e = (f[i] / d[i] - 1.0).abs();
                    assert!(
                        e < 1e-7,
                        "{} λ = {l}: ω{} {} vs {}",
                        case.name,
                        i + 1,
                        f[i],
                        d[i]
                    );
                    worst.2 = worst.2.max(e);
                }
            }
            for (f, d) in fast.links.iter().zip(&dense.links) {
                assert_eq!(
                    (&f.name, f.axial_force_n, f.euler_load_n),
                    (&d.name, d.axial_force_n, d.euler_load_n)
                );
                assert!((f.load_ratio - d.load_ratio).abs() <= 1e-8 * d.load_ratio);
            }
            assert_eq!(fast.unit_load_index, dense.unit_load_index);
        }
        eprintln!(
            "worst: λ_cr {:.1e}, buckling mode {:.1e}, ω {:.1e}",
            worst.0, worst.1, worst.2
        );
        assert!(worst.0 < 1e-8 && worst.1 < 1e-8);
    }

    /// Lanczos buckling equals the dense generalized eigensolver on the
    /// thesis scene's own mesh too (14 coordinates: the Lanczos process
    /// exhausts the space), λ_cr to 1e-12.
    #[test]
    fn lanczos_buckling_matches_dense_on_the_thesis_mesh() {
        let s = scene(&[]);
        let unit = wishbone_unit_load_model(&s).unwrap();
        for case in wishbone_load_cases(&s) {
            let forces: Vec<f64> = case.link_forces_n.iter().map(|(_, p)| *p).collect();
            let s1 = unit.geometric_stiffness(&forces);
            let first = envelope(&[&unit.elastic_stiffness, &s1]);
            let k = Skyline::from_dense(&unit.elastic_stiffness, &first)
                .cholesky()
                .unwrap();
            let fast = linear_buckling_lanczos(&k, &Skyline::from_dense(&s1, &first));
            let dense = linear_buckling(&unit.elastic_stiffness, &s1).unwrap();
            match (fast, dense) {
                (Some(f), Some(d)) => {
                    let e = (f.load_factor / d.load_factor - 1.0).abs();
                    let diff = (unit_shape(&f.mode_shape) - unit_shape(&d.mode_shape)).amax();
                    eprintln!("{}: λ_cr {:.3e}, mode {diff:.1e}", case.name, e);
                    assert!(e < 1e-12 && diff < 1e-9, "{}", case.name);
                }
                (None, None) => {}
                other => panic!("{}: {other:?}", case.name),
            }
        }
    }
}
