//! The symmetric generalized eigenproblem A φ = μ B φ with B positive
//! definite, reduced to a standard one by the Cholesky factor B = L Lᵀ:
//! (L⁻¹ A L⁻ᵀ) ψ = μ ψ, φ = L⁻ᵀ ψ.
//!
//! Here it serves linear buckling, A = −S, B = K with μ = 1/λ
//! ([`super::load_sweep`]); natural frequencies (eq 3.41) come from
//! [`crate::modal`].
//! nalgebra's `SymmetricEigen` returns its eigenpairs unsorted; the pairs here
//! are sorted by ascending eigenvalue and B-orthonormal (φᵢᵀ B φⱼ = δᵢⱼ).

use nalgebra::{Cholesky, DMatrix, DVector, SymmetricEigen};

use super::AnalysisError;

/// Eigenpairs of A φ = μ B φ, sorted by ascending μ.
#[derive(Debug, Clone)]
pub struct GeneralizedEigen {
    /// Eigenvalues μ, ascending.
    pub eigenvalues: DVector<f64>,
    /// Eigenvectors φ as columns, in the order of `eigenvalues`, B-orthonormal.
    pub eigenvectors: DMatrix<f64>,
}

/// Solves A φ = μ B φ for symmetric A and symmetric positive definite B.
/// `b_name` names B in the error if it is not positive definite.
pub fn solve(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    b_name: &'static str,
) -> Result<GeneralizedEigen, AnalysisError> {
    check_square(a, b.nrows(), "A of A φ = μ B φ")?;
    check_square(b, b.nrows(), "B of A φ = μ B φ")?;
    let l = Cholesky::new(b.clone())
        .ok_or(AnalysisError::NotPositiveDefinite { matrix: b_name })?
        .l();
    // L⁻¹ A, then L⁻¹ (L⁻¹ A)ᵀ = L⁻¹ A L⁻ᵀ for symmetric A.
    let l_inv_a = l
        .solve_lower_triangular(a)
        .expect("Cholesky factor is nonsingular");
    let reduced = l
        .solve_lower_triangular(&l_inv_a.transpose())
        .expect("Cholesky factor is nonsingular");
    let symmetric = (&reduced + reduced.transpose()) * 0.5;
    let eigen = SymmetricEigen::new(symmetric);
    let phi = l
        .transpose()
        .solve_upper_triangular(&eigen.eigenvectors)
        .expect("Cholesky factor is nonsingular");
    Ok(sorted(eigen.eigenvalues, phi))
}

fn sorted(values: DVector<f64>, vectors: DMatrix<f64>) -> GeneralizedEigen {
    let mut order: Vec<usize> = (0..values.len()).collect();
    order.sort_by(|&i, &j| values[i].total_cmp(&values[j]));
    let eigenvalues = DVector::from_iterator(order.len(), order.iter().map(|&i| values[i]));
    let eigenvectors = DMatrix::from_columns(
        &order
            .iter()
            .map(|&i| vectors.column(i).into_owned())
            .collect::<Vec<_>>(),
    );
    GeneralizedEigen {
        eigenvalues,
        eigenvectors,
    }
}

fn check_square(m: &DMatrix<f64>, n: usize, what: &'static str) -> Result<(), AnalysisError> {
    for found in [m.nrows(), m.ncols()] {
        if found != n {
            return Err(AnalysisError::DimensionMismatch {
                what,
                expected: n,
                found,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::test_models::quarter_car_2dof;

    /// Invariants (nalgebra's own checks, style note 9): sorted, B-orthonormal,
    /// ‖Aφ − μBφ‖ small.
    #[test]
    fn eigenpairs_are_sorted_orthonormal_and_satisfy_the_equation() {
        let model = quarter_car_2dof();
        let e = solve(&model.elastic_stiffness, &model.mass, "mass M").unwrap();
        assert!(e.eigenvalues[0] < e.eigenvalues[1]);
        let gram = e.eigenvectors.transpose() * &model.mass * &e.eigenvectors;
        assert!((gram - DMatrix::identity(2, 2)).amax() < 1e-12);
        for i in 0..2 {
            let phi = e.eigenvectors.column(i);
            let residual = &model.elastic_stiffness * phi - &model.mass * phi * e.eigenvalues[i];
            assert!(residual.amax() < 1e-9 * model.elastic_stiffness.amax());
        }
    }

    #[test]
    fn indefinite_b_is_reported() {
        let b = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, -1.0]);
        let err = solve(&b, &b, "mass M").unwrap_err();
        assert_eq!(
            err.to_string(),
            "mass M must be symmetric positive definite"
        );
    }
}
