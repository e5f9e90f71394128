//! Why a model's matrices cannot be integrated: the checks of
//! [`super::system::LinearSystem::new`] (shapes, finiteness, symmetry, a
//! positive definite M, thesis eq 3.40) and the set-up failures of the exact
//! ([`super::exact`]) and Newmark ([`super::newmark`]) integrators. Each
//! message names the offending matrix or mode.

/// A model that cannot be integrated, and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SystemError {
    /// The model has no coordinates.
    #[error("the model has no degrees of freedom")]
    NoDegreesOfFreedom,
    /// A matrix has the wrong shape.
    #[error("{matrix} matrix is {rows}×{cols}, expected {expected}×{expected}")]
    Shape {
        /// `mass`, `elastic_stiffness` or `geometric_stiffness`.
        matrix: &'static str,
        /// Its rows.
        rows: usize,
        /// Its columns.
        cols: usize,
        /// The number of coordinates.
        expected: usize,
    },
    /// A matrix has a NaN or infinite entry.
    #[error("{matrix} matrix has a non-finite entry")]
    NonFinite {
        /// Which matrix.
        matrix: &'static str,
    },
    /// A matrix is not symmetric.
    #[error("{matrix} matrix is not symmetric (relative asymmetry {asymmetry:.1e})")]
    Asymmetric {
        /// Which matrix.
        matrix: &'static str,
        /// Largest |A − Aᵀ| over the largest |A|.
        asymmetry: f64,
    },
    /// The road-input vector has the wrong length or a non-finite entry.
    #[error("road input vector must have {expected} finite entries")]
    RoadInput {
        /// The number of coordinates.
        expected: usize,
    },
    /// The model has a damped tyre, whose road-velocity input the linear
    /// integrators do not take (the multibody model integrates its own).
    #[error(
        "the tyre is damped (c_t ≠ 0): the linear integrators take no road velocity; simulate the model `multibody` itself"
    )]
    TireDamping,
    /// a₁ or a₂ is NaN or infinite.
    #[error("Rayleigh coefficients must be finite")]
    RayleighNotFinite,
    /// M has no Cholesky factor.
    #[error("mass matrix is not positive definite")]
    MassNotPositiveDefinite,
    /// The Cholesky factor of M cannot be inverted (exact integrator).
    #[error("mass Cholesky factor is singular")]
    SingularMassFactor,
    /// The 4×4 matrix exponential of one mode failed (exact integrator).
    #[error("matrix exponential failed for the mode with ω² = {omega_squared:e} 1/s²")]
    MatrixExponential {
        /// The mode's eigenvalue ω², 1/s².
        omega_squared: f64,
    },
    /// K̂ = K + γ/(βh)·C + 1/(βh²)·M has no Cholesky factor (Newmark).
    #[error("Newmark effective stiffness is not positive definite")]
    NewmarkNotPositiveDefinite,
}
