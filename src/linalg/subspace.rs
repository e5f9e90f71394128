//! The lowest p eigenpairs of K φ = ω² M φ (K, M symmetric positive
//! definite, in [`Skyline`] storage) by subspace iteration, Bathe, *Finite
//! Element Procedures* (1996), §11.6.3, Table 11.5: with q = min(2p, p + 8)
//! vectors X (M-orthonormal),
//!
//! ```text
//! K Ȳ = M X                        (solve with the Cholesky factor of K)
//! K̂ = Ȳᵀ (M X),  M̂ = Ȳᵀ M Ȳ        (K̂ = Ȳᵀ K Ȳ without a product with K)
//! M̂ Q = K̂ Q Ω⁻²                    (the q × q problem, inverse form)
//! X ← Ȳ Q, scaled to Xᵀ M X = I
//! ```
//!
//! until every wanted ω² changes by less than [`TOLERANCE`] (relative). Mode
//! i converges like (ωᵢ/ω_{q+1})² per iteration; a start from the previous
//! load factor's vectors converges in a few. Neither K̂ nor the reduced
//! problem multiplies by the stiff K (whose largest eigenvalues of a fine
//! mesh are 10¹⁴ times the lowest): the inverse form keeps the lowest modes'
//! digits as [`crate::modal`] does.
//!
//! The result is checked with the Sturm sequence property (Bathe §11.4.3):
//! K − σM with σ between the p-th and the next Ritz value must have exactly
//! p negative pivots, else an eigenvalue was missed and an error is returned
//! (the callers then use the dense solver).

use super::skyline::Skyline;
use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// Relative change of every wanted ω² between two iterations at convergence.
pub const TOLERANCE: f64 = 1e-10;
/// Iterations before giving up.
pub const MAX_ITERATIONS: usize = 200;

/// The lowest eigenpairs.
#[derive(Debug, Clone)]
pub struct LowestModes {
    /// ω², ascending, the p wanted ones.
    pub omega_squared: Vec<f64>,
    /// All q iteration vectors, M-orthonormal, in ascending order of their
    /// Ritz values (the first p are the wanted modes): a start for a nearby problem.
    pub vectors: DMatrix<f64>,
    /// Iterations used.
    pub iterations: usize,
}

/// Why the iteration gave no answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SubspaceError {
    /// K is not positive definite.
    #[error("the stiffness is not positive definite")]
    NotPositiveDefinite,
    /// The reduced problem failed or the iteration did not settle.
    #[error("subspace iteration did not converge")]
    NoConvergence,
    /// The Sturm sequence check counted another number of eigenvalues.
    #[error("Sturm check: {found} eigenvalues below the shift, expected {expected}")]
    Sturm {
        /// p.
        expected: usize,
        /// Negative pivots of K − σM.
        found: usize,
    },
}

/// Deterministic start vectors in [−1, 1] (a linear congruential sequence):
/// a generic start, with a component along every eigenvector.
pub fn start_vectors(n: usize, q: usize) -> DMatrix<f64> {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    DMatrix::from_fn(n, q, |_, _| {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    })
}

fn mul_columns(a: &Skyline, x: &DMatrix<f64>) -> DMatrix<f64> {
    let mut y = DMatrix::zeros(x.nrows(), x.ncols());
    let mut out = vec![0.0; x.nrows()];
    for j in 0..x.ncols() {
        a.mul(x.column(j).as_slice(), &mut out);
        y.column_mut(j).copy_from_slice(&out);
    }
    y
}

/// Eigenpairs of M̂ q = μ K̂ q (K̂ positive definite) through K̂ = L Lᵀ:
/// μ ascending, q K̂-orthonormal.
fn reduced_inverse(mr: &DMatrix<f64>, kr: &DMatrix<f64>) -> Option<Reduced> {
    let l = kr.clone().cholesky()?.l();
    let a = l.solve_lower_triangular(mr)?;
    let a = l.solve_lower_triangular(&a.transpose())?;
    let eig = SymmetricEigen::new((&a + a.transpose()) * 0.5);
    let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let vectors = l.transpose().solve_upper_triangular(&eig.eigenvectors)?;
    Some(Reduced {
        eigenvalues: DVector::from_iterator(order.len(), order.iter().map(|&i| eig.eigenvalues[i])),
        eigenvectors: DMatrix::from_columns(
            &order
                .iter()
                .map(|&i| vectors.column(i).into_owned())
                .collect::<Vec<_>>(),
        ),
    })
}

/// The reduced problem's eigenpairs.
struct Reduced {
    eigenvalues: DVector<f64>,
    eigenvectors: DMatrix<f64>,
}

/// Gram–Schmidt in the M inner product on the columns of `y`, twice, with
/// the same operations on `z`; returns M Ȳ, or `None` when a column vanishes.
fn m_orthonormalise(
    m: &Skyline,
    y: &mut DMatrix<f64>,
    z: &mut DMatrix<f64>,
) -> Option<DMatrix<f64>> {
    let (n, q) = y.shape();
    let mut my = DMatrix::zeros(n, q);
    let mut col = vec![0.0; n];
    for j in 0..q {
        for _ in 0..2 {
            for i in 0..j {
                let c = my.column(i).dot(&y.column(j));
                let (ys, zs) = (y.as_mut_slice(), z.as_mut_slice());
                for r in 0..n {
                    ys[j * n + r] -= c * ys[i * n + r];
                    zs[j * n + r] -= c * zs[i * n + r];
                }
            }
        }
        m.mul(y.column(j).as_slice(), &mut col);
        let norm = y
            .column(j)
            .iter()
            .zip(&col)
            .map(|(a, b)| a * b)
            .sum::<f64>()
            .sqrt();
        if !(norm > 0.0 && norm.is_finite()) {
            return None;
        }
        y.column_mut(j).scale_mut(1.0 / norm);
        z.column_mut(j).scale_mut(1.0 / norm);
        my.column_mut(j)
            .iter_mut()
            .zip(&col)
            .for_each(|(d, v)| *d = v / norm);
    }
    Some(my)
}

/// The `p` lowest eigenpairs of `k` φ = ω² `m` φ, starting from `start`
/// (n × q, e.g. a nearby problem's [`LowestModes::vectors`]) or from
/// [`start_vectors`].
pub fn lowest_modes(
    k: &Skyline,
    m: &Skyline,
    p: usize,
    start: Option<&DMatrix<f64>>,
) -> Result<LowestModes, SubspaceError> {
    let n = k.size();
    let p = p.min(n);
    let q = n.min((2 * p).min(p + 8)).max(p.min(n));
    let factor = k.cholesky().ok_or(SubspaceError::NotPositiveDefinite)?;
    let mut x = match start {
        Some(s) if s.nrows() == n && s.ncols() == q => s.clone(),
        _ => start_vectors(n, q),
    };
    let mut previous: Option<Vec<f64>> = None;
    for iteration in 1..=MAX_ITERATIONS {
        let mut z = mul_columns(m, &x);
        let mut y = z.clone();
        for mut col in y.column_iter_mut() {
            factor.solve(col.as_mut_slice());
        }
        // K⁻¹ amplifies the lowest mode most: the columns of Ȳ are nearly
        // parallel. M-orthonormalise them (Gram–Schmidt, twice), applying the
        // same column operations to Z = M X so that K Ȳ = Z still holds.
        let my = m_orthonormalise(m, &mut y, &mut z).ok_or(SubspaceError::NoConvergence)?;
        let kr = y.transpose() * &z;
        let mr = y.transpose() * my;
        let sym = |a: DMatrix<f64>| (&a + a.transpose()) * 0.5;
        // μ = 1/ω², ascending; the largest μ are the lowest modes.
        let eig = reduced_inverse(&sym(mr), &sym(kr)).ok_or(SubspaceError::NoConvergence)?;
        let mut omega_squared = Vec::with_capacity(q);
        let mut next = DMatrix::zeros(n, q);
        for t in 0..q {
            let idx = q - 1 - t;
            let mu = eig.eigenvalues[idx];
            if !(mu > 0.0 && mu.is_finite()) {
                return Err(SubspaceError::NoConvergence);
            }
            omega_squared.push(1.0 / mu);
            let v: DVector<f64> = (&y * eig.eigenvectors.column(idx)) / mu.sqrt();
            next.set_column(t, &v);
        }
        x = next;
        let settled = previous.as_ref().is_some_and(|prev| {
            (0..p).all(|i| (omega_squared[i] - prev[i]).abs() <= TOLERANCE * omega_squared[i])
        });
        if settled {
            sturm_check(k, m, p, &omega_squared)?;
            omega_squared.truncate(p);
            return Ok(LowestModes {
                omega_squared,
                vectors: x,
                iterations: iteration,
            });
        }
        previous = Some(omega_squared);
    }
    Err(SubspaceError::NoConvergence)
}

/// Exactly `p` eigenvalues below σ, midway between the p-th Ritz value and
/// the next (or above the p-th when all n are wanted).
fn sturm_check(
    k: &Skyline,
    m: &Skyline,
    p: usize,
    omega_squared: &[f64],
) -> Result<(), SubspaceError> {
    if p == 0 {
        return Ok(());
    }
    let sigma = match omega_squared.get(p) {
        Some(next) => 0.5 * (omega_squared[p - 1] + next),
        None => omega_squared[p - 1] * 1.5,
    };
    let found = k
        .plus_scaled(-sigma, m)
        .negative_pivots()
        .ok_or(SubspaceError::NoConvergence)?;
    if found == p {
        Ok(())
    } else {
        Err(SubspaceError::Sturm { expected: p, found })
    }
}
