//! The largest eigenvalue of a symmetric operator A (given as a product
//! x ↦ A x) and its eigenvector, by the Lanczos process with full
//! reorthogonalisation (Golub & Van Loan, *Matrix Computations*, 4th ed.,
//! §10.1 and §10.3.1): after j steps the tridiagonal Tⱼ = Vⱼᵀ A Vⱼ has Ritz
//! values whose extremes converge first; the Ritz pair (θ, Vⱼ s) has the
//! residual ‖A x − θ x‖ = βⱼ |sⱼ|, and the process stops when that is below
//! [`TOLERANCE`] times the largest |θ| (or when βⱼ vanishes: an invariant
//! subspace, the Ritz values are then exact).
//!
//! Used for linear buckling, A = L⁻¹(−S₁)L⁻ᵀ with K = L Lᵀ
//! ([`crate::analysis::load_sweep_lowest`]): its largest eigenvalue is
//! μ = 1/λ_cr.

use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// Residual of the top Ritz pair, relative to the largest |Ritz value|.
pub const TOLERANCE: f64 = 1e-13;

/// The largest eigenpair found.
#[derive(Debug, Clone)]
pub struct Largest {
    /// The largest eigenvalue.
    pub value: f64,
    /// Its unit eigenvector.
    pub vector: DVector<f64>,
    /// The largest |Ritz value|: the spectral radius from below.
    pub largest_abs: f64,
    /// Lanczos steps taken.
    pub steps: usize,
}

/// The largest eigenpair of the symmetric n × n operator `apply` (y = A x).
/// `None` when n = 0 or the operator gives non-finite values.
pub fn largest_eigenpair(
    n: usize,
    mut apply: impl FnMut(&DVector<f64>, &mut DVector<f64>),
) -> Option<Largest> {
    if n == 0 {
        return None;
    }
    let start = super::subspace::start_vectors(n, 1).column(0).into_owned();
    let mut basis: Vec<DVector<f64>> = vec![start.normalize()];
    let (mut alpha, mut beta) = (Vec::<f64>::new(), Vec::<f64>::new());
    let mut w = DVector::zeros(n);
    loop {
        let j = basis.len() - 1;
        apply(&basis[j], &mut w);
        if w.iter().any(|v| !v.is_finite()) {
            return None;
        }
        alpha.push(basis[j].dot(&w));
        // Full reorthogonalisation, twice ("twice is enough").
        for _ in 0..2 {
            for v in &basis {
                let c = v.dot(&w);
                w.axpy(-c, v, 1.0);
            }
        }
        let b = w.norm();
        let steps = alpha.len();
        let t = DMatrix::from_fn(steps, steps, |r, c| match r.abs_diff(c) {
            0 => alpha[r],
            1 => beta[r.min(c)],
            _ => 0.0,
        });
        let eig = SymmetricEigen::new(t);
        let (top, &value) = eig
            .eigenvalues
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))?;
        let largest_abs = eig.eigenvalues.amax();
        let residual = b * eig.eigenvectors[(steps - 1, top)].abs();
        let exhausted = steps == n || b <= TOLERANCE * largest_abs;
        if exhausted || residual <= TOLERANCE * largest_abs {
            let s = eig.eigenvectors.column(top);
            let mut vector = DVector::zeros(n);
            for (v, c) in basis.iter().zip(s.iter()) {
                vector.axpy(*c, v, 1.0);
            }
            return Some(Largest {
                value,
                vector: vector.normalize(),
                largest_abs,
                steps,
            });
        }
        beta.push(b);
        basis.push(&w / b);
    }
}
