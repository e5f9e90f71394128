//! The matrix exponential e^A of a small dense matrix, by scaling and
//! squaring with the degree-13 Padé approximant (Higham 2005, "The scaling and
//! squaring method for the matrix exponential revisited", Algorithm 2.3).
//!
//! Used by the exact integrator ([`super::exact`]) to discretise each modal
//! block of the state equation, thesis eqs 3.44–3.47, and the first-order hold
//! of the road input (Van Loan's augmented matrix).

use nalgebra::DMatrix;

/// Padé-13 numerator coefficients b₀…b₁₃ (Higham 2005, Table 2.3 / eq 2.8).
const B13: [f64; 14] = [
    64764752532480000.0,
    32382376266240000.0,
    7771770303897600.0,
    1187353796428800.0,
    129060195264000.0,
    10559470521600.0,
    670442572800.0,
    33522128640.0,
    1323241920.0,
    40840800.0,
    960960.0,
    16380.0,
    182.0,
    1.0,
];

/// θ₁₃: the largest 1-norm for which Padé 13 is accurate to unit roundoff.
const THETA_13: f64 = 5.371920351148152;

/// The matrix 1-norm (largest absolute column sum).
pub fn norm_1(a: &DMatrix<f64>) -> f64 {
    a.column_iter()
        .map(|c| c.iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// e^A for a square matrix `a`. Returns `None` if `a` holds a non-finite
/// entry or the Padé denominator is singular (which cannot happen for a
/// finite `a` after scaling, barring overflow).
pub fn expm(a: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    assert!(a.is_square(), "expm needs a square matrix");
    if a.iter().any(|x| !x.is_finite()) {
        return None;
    }
    let n = a.nrows();
    let norm = norm_1(a);
    let squarings = if norm > THETA_13 {
        (norm / THETA_13).log2().ceil() as i32
    } else {
        0
    };
    let a = a * 2f64.powi(-squarings);
    let id = DMatrix::<f64>::identity(n, n);
    let a2 = &a * &a;
    let a4 = &a2 * &a2;
    let a6 = &a4 * &a2;
    let b = &B13;
    let u_inner = &a6 * (&a6 * b[13] + &a4 * b[11] + &a2 * b[9])
        + &a6 * b[7]
        + &a4 * b[5]
        + &a2 * b[3]
        + &id * b[1];
    let u = &a * u_inner;
    let v = &a6 * (&a6 * b[12] + &a4 * b[10] + &a2 * b[8])
        + &a6 * b[6]
        + &a4 * b[4]
        + &a2 * b[2]
        + &id * b[0];
    let mut r = (&v - &u).lu().solve(&(&v + &u))?;
    for _ in 0..squarings {
        r = &r * &r;
    }
    r.iter().all(|x| x.is_finite()).then_some(r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SymmetricEigen;

    fn max_abs_diff(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
        (a - b).amax()
    }

    #[test]
    fn rotation_generator_gives_rotation() {
        // e^{[[0, θ], [−θ, 0]]} = [[cos θ, sin θ], [−sin θ, cos θ]] (closed form).
        for theta in [0.1, 1.0, 7.5, 300.0] {
            let a = DMatrix::from_row_slice(2, 2, &[0.0, theta, -theta, 0.0]);
            let (s, c) = f64::sin_cos(theta);
            let expected = DMatrix::from_row_slice(2, 2, &[c, s, -s, c]);
            assert!(
                max_abs_diff(&expm(&a).unwrap(), &expected) < 1e-11 * theta.max(1.0),
                "θ = {theta}"
            );
        }
    }

    #[test]
    fn jordan_block_gives_polynomial_times_exponential() {
        // e^{t [[λ, 1], [0, λ]]} = e^{λt} [[1, t], [0, 1]].
        let (lambda, t) = (-3.0f64, 2.0f64);
        let a = DMatrix::from_row_slice(2, 2, &[lambda * t, t, 0.0, lambda * t]);
        let e = (lambda * t).exp();
        let expected = DMatrix::from_row_slice(2, 2, &[e, t * e, 0.0, e]);
        assert!(max_abs_diff(&expm(&a).unwrap(), &expected) < 1e-15);
    }

    #[test]
    fn symmetric_matrix_matches_eigen_decomposition() {
        // e^A = V e^Λ Vᵀ for symmetric A (an independent route).
        let n = 6;
        let a = DMatrix::from_fn(n, n, |i, j| {
            ((i * 7 + j * 3) % 5) as f64 - 2.0 + ((j * 7 + i * 3) % 5) as f64 - 2.0
        }) * 0.7;
        let eig = SymmetricEigen::new(a.clone());
        let expected = &eig.eigenvectors
            * DMatrix::from_diagonal(&eig.eigenvalues.map(f64::exp))
            * eig.eigenvectors.transpose();
        let got = expm(&a).unwrap();
        assert!(max_abs_diff(&got, &expected) < 1e-12 * expected.amax());
    }

    #[test]
    fn stiff_decay_is_zero_not_garbage() {
        // A very stiff, damped mode e^{λh} with λh = −4·10⁴ must be ~0 and the
        // slow one exact: diag(−4e4, −0.2) after a similarity with a
        // non-orthogonal basis.
        let t = DMatrix::from_row_slice(2, 2, &[1.0, 0.3, 0.0, 1.0]);
        let t_inv = t.clone().try_inverse().unwrap();
        let d = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![-4e4, -0.2]));
        let a = &t * d * &t_inv;
        let expected = &t
            * DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![0.0, (-0.2f64).exp()]))
            * &t_inv;
        assert!(max_abs_diff(&expm(&a).unwrap(), &expected) < 1e-10);
    }
}
