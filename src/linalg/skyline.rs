//! Symmetric matrices in skyline (variable-band, envelope) storage: row i
//! keeps its entries from its first nonzero column fᵢ to the diagonal. The
//! Cholesky factor L (A = L Lᵀ) and the LDLᵀ factor of a symmetric matrix
//! have no fill outside that envelope (George & Liu 1981, Theorem 4.1.1), so
//! factoring costs Σᵢ (i − fᵢ)² instead of n³/3 and a solve 2 Σᵢ (i − fᵢ)
//! instead of 2n². The FE models number their primary nodes first and each
//! link's interior nodes along the link, so the envelope is a few per cent of
//! the dense triangle.
//!
//! The factorisation is the row-oriented form of the dense algorithm (the
//! same operations on the entries inside the envelope): Bathe, *Finite
//! Element Procedures*, §8.2.3.

// Index loops mirror the textbook algorithms (row i, column j, envelope k).
#![allow(clippy::needless_range_loop)]

use nalgebra::DMatrix;
#[cfg(test)]
use nalgebra::DVector;

/// A symmetric matrix stored by its lower envelope.
#[derive(Debug, Clone, PartialEq)]
pub struct Skyline {
    /// First stored column of each row, fᵢ ≤ i.
    first: Vec<usize>,
    /// Offset of row i's entry (i, fᵢ) in `data`; `start[n]` is the length.
    start: Vec<usize>,
    /// Rows fᵢ..=i, one after another.
    data: Vec<f64>,
}

/// The envelope that holds every nonzero of each of `matrices` (square, of
/// one size): the first column of each row with a nonzero in any of them.
pub fn envelope(matrices: &[&DMatrix<f64>]) -> Vec<usize> {
    let n = matrices.first().map_or(0, |m| m.nrows());
    (0..n)
        .map(|i| {
            (0..i)
                .find(|&j| {
                    matrices
                        .iter()
                        .any(|m| m[(i, j)] != 0.0 || m[(j, i)] != 0.0)
                })
                .unwrap_or(i)
        })
        .collect()
}

impl Skyline {
    /// The lower envelope `first` of the symmetric `a` (its entries there;
    /// entries outside are taken as zero).
    pub fn from_dense(a: &DMatrix<f64>, first: &[usize]) -> Skyline {
        let mut start = Vec::with_capacity(first.len() + 1);
        let mut data = Vec::new();
        for (i, &f) in first.iter().enumerate() {
            start.push(data.len());
            data.extend((f..=i).map(|j| a[(i, j)]));
        }
        start.push(data.len());
        Skyline {
            first: first.to_vec(),
            start,
            data,
        }
    }

    /// The size n.
    pub fn size(&self) -> usize {
        self.first.len()
    }

    /// Entries stored.
    pub fn stored(&self) -> usize {
        self.data.len()
    }

    /// `self + factor · other`, both on the same envelope.
    pub fn plus_scaled(&self, factor: f64, other: &Skyline) -> Skyline {
        assert_eq!(self.first, other.first, "same envelope");
        Skyline {
            first: self.first.clone(),
            start: self.start.clone(),
            data: self
                .data
                .iter()
                .zip(&other.data)
                .map(|(a, b)| a + factor * b)
                .collect(),
        }
    }

    fn row(&self, i: usize) -> &[f64] {
        &self.data[self.start[i]..self.start[i + 1]]
    }

    /// y = A x for the symmetric A.
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        for i in 0..self.size() {
            let (f, row) = (self.first[i], self.row(i));
            let (off, diag) = row.split_at(row.len() - 1);
            let mut s = diag[0] * x[i];
            for (k, a) in off.iter().enumerate() {
                s += a * x[f + k];
                y[f + k] += a * x[i];
            }
            y[i] += s;
        }
    }

    /// The Cholesky factor A = L Lᵀ, or `None` when A is not positive definite.
    pub fn cholesky(&self) -> Option<SkylineCholesky> {
        let mut l = self.clone();
        for i in 0..l.size() {
            let fi = l.first[i];
            for j in fi..=i {
                let fj = l.first[j];
                let k0 = fi.max(fj);
                let (ri, rj) = (l.start[i], l.start[j]);
                let dot: f64 = (k0..j)
                    .map(|k| l.data[ri + k - fi] * l.data[rj + k - fj])
                    .sum();
                let v = l.data[ri + j - fi] - dot;
                if j < i {
                    l.data[ri + j - fi] = v / l.data[rj + j - fj];
                } else if v > 0.0 && v.is_finite() {
                    l.data[ri + j - fi] = v.sqrt();
                } else {
                    return None;
                }
            }
        }
        Some(SkylineCholesky(l))
    }

    /// The number of negative pivots of A = L D Lᵀ (unit lower L, no
    /// pivoting): by Sylvester's law of inertia the number of negative
    /// eigenvalues of A. For A = K − σM with K, M positive definite it is the
    /// number of eigenvalues of K φ = ω² M φ below σ (the Sturm sequence
    /// property, Bathe §11.4.3). `None` on a zero or non-finite pivot.
    pub fn negative_pivots(&self) -> Option<usize> {
        let mut g = self.clone();
        let mut d = vec![0.0; g.size()];
        let mut negative = 0;
        for i in 0..g.size() {
            let fi = g.first[i];
            let ri = g.start[i];
            // Row i holds u_ij = l_ij d_j while it is computed (rows above
            // hold l), then d_i = a_ii − Σ u_ik l_ik and l_ij = u_ij / d_j.
            for j in fi..i {
                let fj = g.first[j];
                let rj = g.start[j];
                let k0 = fi.max(fj);
                let dot: f64 = (k0..j)
                    .map(|k| g.data[ri + k - fi] * g.data[rj + k - fj])
                    .sum();
                g.data[ri + j - fi] -= dot;
            }
            let mut dii = g.data[ri + i - fi];
            for j in fi..i {
                let u = g.data[ri + j - fi];
                let l = u / d[j];
                dii -= u * l;
                g.data[ri + j - fi] = l;
            }
            if !(dii.is_finite() && dii != 0.0) {
                return None;
            }
            d[i] = dii;
            negative += usize::from(dii < 0.0);
        }
        Some(negative)
    }
}

/// The Cholesky factor L of a [`Skyline`] matrix (A = L Lᵀ), same envelope.
#[derive(Debug, Clone)]
pub struct SkylineCholesky(Skyline);

impl SkylineCholesky {
    /// Solves L y = b in place.
    pub fn forward(&self, b: &mut [f64]) {
        let l = &self.0;
        for i in 0..l.size() {
            let (f, row) = (l.first[i], l.row(i));
            let (off, diag) = row.split_at(row.len() - 1);
            let s: f64 = off.iter().enumerate().map(|(k, v)| v * b[f + k]).sum();
            b[i] = (b[i] - s) / diag[0];
        }
    }

    /// Solves Lᵀ x = y in place.
    pub fn backward(&self, y: &mut [f64]) {
        let l = &self.0;
        for i in (0..l.size()).rev() {
            let (f, row) = (l.first[i], l.row(i));
            let (off, diag) = row.split_at(row.len() - 1);
            y[i] /= diag[0];
            let xi = y[i];
            for (k, v) in off.iter().enumerate() {
                y[f + k] -= v * xi;
            }
        }
    }

    /// Solves A x = b in place.
    pub fn solve(&self, b: &mut [f64]) {
        self.forward(b);
        self.backward(b);
    }

    /// y = L x.
    pub fn l_mul(&self, x: &[f64], y: &mut [f64]) {
        let l = &self.0;
        for i in 0..l.size() {
            let (f, row) = (l.first[i], l.row(i));
            y[i] = row.iter().enumerate().map(|(k, v)| v * x[f + k]).sum();
        }
    }

    /// y = Lᵀ x.
    pub fn lt_mul(&self, x: &[f64], y: &mut [f64]) {
        let l = &self.0;
        y.iter_mut().for_each(|v| *v = 0.0);
        for i in 0..l.size() {
            let (f, row) = (l.first[i], l.row(i));
            for (k, v) in row.iter().enumerate() {
                y[f + k] += v * x[i];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::subspace::start_vectors;

    /// A symmetric positive definite band-and-arrow matrix (a chain plus a
    /// coordinate coupled to every other one, like the body of a frame
    /// model) with an uneven envelope.
    fn arrow(n: usize) -> DMatrix<f64> {
        let mut a = DMatrix::zeros(n, n);
        for i in 0..n {
            a[(i, i)] = 4.0 + i as f64;
            if i > 0 {
                a[(i, i - 1)] = -1.0;
                a[(i - 1, i)] = -1.0;
            }
            if i > 2 && i % 3 == 0 {
                a[(i, 0)] = 0.5;
                a[(0, i)] = 0.5;
            }
        }
        a
    }

    /// Cholesky, solves and products against nalgebra's dense ones (1e-13).
    #[test]
    fn factor_solve_and_products_match_the_dense_ones() {
        let a = arrow(23);
        let first = envelope(&[&a]);
        let sky = Skyline::from_dense(&a, &first);
        assert!(sky.stored() < 23 * 24 / 2);
        let x = start_vectors(23, 1).column(0).into_owned();
        let mut y = vec![0.0; 23];
        sky.mul(x.as_slice(), &mut y);
        assert!((DVector::from_vec(y) - &a * &x).amax() < 1e-13);
        let l = sky.cholesky().unwrap();
        let dense_l = a.clone().cholesky().unwrap().l();
        let mut b = x.as_slice().to_vec();
        l.solve(&mut b);
        assert!((&a * DVector::from_vec(b) - &x).amax() < 1e-13);
        let (mut lx, mut ltx) = (vec![0.0; 23], vec![0.0; 23]);
        l.l_mul(x.as_slice(), &mut lx);
        l.lt_mul(x.as_slice(), &mut ltx);
        assert!((DVector::from_vec(lx) - &dense_l * &x).amax() < 1e-13);
        assert!((DVector::from_vec(ltx) - dense_l.transpose() * &x).amax() < 1e-13);
    }

    /// Sylvester's law of inertia: the negative pivots of A − σI are the
    /// eigenvalues of A below σ (nalgebra's symmetric eigenvalues).
    #[test]
    fn negative_pivots_count_the_eigenvalues_below_the_shift() {
        let a = arrow(23);
        let first = envelope(&[&a]);
        let eye = Skyline::from_dense(&DMatrix::identity(23, 23), &first);
        let sky = Skyline::from_dense(&a, &first);
        let eigenvalues = a.clone().symmetric_eigenvalues();
        for sigma in [0.0, 5.3, 9.5, 17.2, 40.0] {
            let below = eigenvalues.iter().filter(|&&e| e < sigma).count();
            assert_eq!(
                sky.plus_scaled(-sigma, &eye).negative_pivots(),
                Some(below),
                "σ = {sigma}"
            );
        }
        assert!(sky.plus_scaled(-40.0, &eye).cholesky().is_none());
    }
}
