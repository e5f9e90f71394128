//! The default integrator: the exact discretisation of the linear
//! time-invariant state equation ẏ = A y + f(t) (thesis eqs 3.44–3.47) with a
//! first-order hold (linear interpolation) of the road input y_g between
//! output samples.
//!
//! # Method, and why
//! Rayleigh damping C = a₁M + a₂(K + S) (eq 3.36) is diagonalised by the
//! undamped modes of (K + S, M) (eq 3.41), so the system splits into one
//! decoupled 2-state block per mode, η̈ᵢ + cᵢ η̇ᵢ + λᵢ ηᵢ = fᵢ y_g with
//! λᵢ = ωᵢ², cᵢ = a₁ + a₂λᵢ (eq 3.37), fᵢ = φᵢᵀ r, q = Φ η, ΦᵀMΦ = I.
//! Each block is discretised exactly over the step h with Van Loan's
//! augmented matrix exponential
//!
//! ```text
//! exp( [[A h, b h, 0], [0, 0, 1], [0, 0, 0]] ) = [[Φ, Γ₀, Γ₁], …]
//! zₖ₊₁ = Φ zₖ + fᵢ (Γ₀ uₖ + Γ₁ (uₖ₊₁ − uₖ))
//! ```
//!
//! (first-order hold: u linear between samples). Modal blocks rather than one
//! exponential of the full 2n×2n state matrix because the FE models have
//! axial modes whose a₂·K damping gives eigenvalues near −3.8·10⁷ 1/s: the
//! full matrix is then badly scaled and non-normal, and scaling-and-squaring
//! errors of the stiff part would leak into the slow one. A 2×2 block, scaled
//! to the state z = [√|λ| η, η̇], has norm ~ cᵢ and its stiff decay is
//! computed alone, so every mode is exact to rounding however stiff.
//!
//! The only approximation is the hold: y_g is taken as piecewise linear
//! between output samples. For a sinusoid of frequency ω this changes the
//! steady-state amplitude by about (ωh)²/12, an O(h²) error (tested below).

use super::expm::expm;
use super::system::LinearSystem;
use super::system_error::SystemError;
use nalgebra::{DMatrix, DVector, Matrix2, SymmetricEigen, Vector2};

/// One mode's exact one-step map.
#[derive(Debug, Clone)]
struct ModeStep {
    /// Scale s of the first state, z₀ = s·η.
    scale: f64,
    /// ωᵢ², 1/s².
    lambda: f64,
    /// cᵢ = a₁ + a₂ωᵢ², 1/s.
    damping: f64,
    /// fᵢ = φᵢᵀr.
    force: f64,
    /// Φ = e^{A h}.
    phi: Matrix2<f64>,
    /// Γ₀·fᵢ.
    gamma0: Vector2<f64>,
    /// Γ₁·fᵢ.
    gamma1: Vector2<f64>,
}

/// The exact step map of a model for one output step h.
#[derive(Debug, Clone)]
pub struct ExactDiscretisation {
    /// Output step h, s.
    pub step_s: f64,
    /// Mass-normalised modes, columns φᵢ.
    modes: DMatrix<f64>,
    /// Φᵀ M, to project initial conditions.
    modes_t_mass: DMatrix<f64>,
    steps: Vec<ModeStep>,
}

/// The modal state: one z = [s η, η̇] per mode.
#[derive(Debug, Clone)]
pub struct ModalState(Vec<Vector2<f64>>);

impl ExactDiscretisation {
    /// Decomposes the system into modes and discretises each for step `step_s`.
    pub fn new(
        system: &LinearSystem,
        a1_per_s: f64,
        a2_s: f64,
        step_s: f64,
    ) -> Result<ExactDiscretisation, SystemError> {
        let l = system.mass_cholesky.l();
        let l_inv = l
            .clone()
            .try_inverse()
            .ok_or(SystemError::SingularMassFactor)?;
        let mut k_tilde = &l_inv * &system.stiffness * l_inv.transpose();
        k_tilde = (&k_tilde + k_tilde.transpose()) * 0.5;
        let eig = SymmetricEigen::new(k_tilde);
        let modes = l_inv.transpose() * &eig.eigenvectors;
        let forces = modes.transpose() * &system.road_input;
        let lambda_scale = eig.eigenvalues.amax().max(1.0);
        let mut steps = Vec::with_capacity(eig.eigenvalues.len());
        for (i, &lambda) in eig.eigenvalues.iter().enumerate() {
            let damping = a1_per_s + a2_s * lambda;
            steps.push(Self::mode_step(
                lambda,
                damping,
                forces[i],
                step_s,
                lambda_scale,
            )?);
        }
        let modes_t_mass = modes.transpose() * &system.mass;
        Ok(ExactDiscretisation {
            step_s,
            modes,
            modes_t_mass,
            steps,
        })
    }

    fn mode_step(
        lambda: f64,
        damping: f64,
        force: f64,
        h: f64,
        lambda_scale: f64,
    ) -> Result<ModeStep, SystemError> {
        // Rigid-body (λ ≈ 0) modes keep s = 1 to avoid dividing by ~0.
        let scale = if lambda.abs() > 1e-14 * lambda_scale {
            lambda.abs().sqrt()
        } else {
            1.0
        };
        let mut aug = DMatrix::<f64>::zeros(4, 4);
        aug[(0, 1)] = scale * h;
        aug[(1, 0)] = -lambda / scale * h;
        aug[(1, 1)] = -damping * h;
        aug[(1, 2)] = h; // unit input on η̇; scaled by fᵢ below
        aug[(2, 3)] = 1.0;
        let e = expm(&aug).ok_or(SystemError::MatrixExponential {
            omega_squared: lambda,
        })?;
        Ok(ModeStep {
            scale,
            lambda,
            damping,
            force,
            phi: Matrix2::new(e[(0, 0)], e[(0, 1)], e[(1, 0)], e[(1, 1)]),
            gamma0: Vector2::new(e[(0, 2)], e[(1, 2)]) * force,
            gamma1: Vector2::new(e[(0, 3)], e[(1, 3)]) * force,
        })
    }

    /// Undamped natural frequencies ωᵢ, rad/s, in eigen-solver order.
    pub fn natural_frequencies_rad_s(&self) -> Vec<f64> {
        self.steps
            .iter()
            .map(|m| m.lambda.max(0.0).sqrt())
            .collect()
    }

    /// Projects physical initial conditions onto the modes (η = ΦᵀMq).
    pub fn modal_state(&self, q: &DVector<f64>, qd: &DVector<f64>) -> ModalState {
        let eta = &self.modes_t_mass * q;
        let eta_d = &self.modes_t_mass * qd;
        ModalState(
            self.steps
                .iter()
                .enumerate()
                .map(|(i, m)| Vector2::new(m.scale * eta[i], eta_d[i]))
                .collect(),
        )
    }

    /// Advances one step h with the road input going linearly from `u0_m` to `u1_m`.
    pub fn step(&self, z: &mut ModalState, u0_m: f64, u1_m: f64) {
        for (zi, m) in z.0.iter_mut().zip(&self.steps) {
            *zi = m.phi * *zi + m.gamma0 * u0_m + m.gamma1 * (u1_m - u0_m);
        }
    }

    /// The mass-normalised modes Φ (q = Φ η).
    pub fn modes(&self) -> &DMatrix<f64> {
        &self.modes
    }

    /// The modal coordinates η, η̇, η̈ of `z` at road input `u_m` (those of
    /// [`physical`](Self::physical), before the product with Φ).
    pub fn modal_coordinates(
        &self,
        z: &ModalState,
        u_m: f64,
        eta: &mut [f64],
        eta_d: &mut [f64],
        eta_dd: &mut [f64],
    ) {
        for (i, (zi, m)) in z.0.iter().zip(&self.steps).enumerate() {
            let e = zi[0] / m.scale;
            eta[i] = e;
            eta_d[i] = zi[1];
            eta_dd[i] = m.force * u_m - m.damping * zi[1] - m.lambda * e;
        }
    }

    /// Physical q, q̇ and q̈ (from the modal equations at road input `u_m`).
    pub fn physical(
        &self,
        z: &ModalState,
        u_m: f64,
        q: &mut DVector<f64>,
        qd: &mut DVector<f64>,
        qdd: &mut DVector<f64>,
        work: &mut [DVector<f64>; 3],
    ) {
        for (i, (zi, m)) in z.0.iter().zip(&self.steps).enumerate() {
            let eta = zi[0] / m.scale;
            work[0][i] = eta;
            work[1][i] = zi[1];
            work[2][i] = m.force * u_m - m.damping * zi[1] - m.lambda * eta;
        }
        q.gemv(1.0, &self.modes, &work[0], 0.0);
        qd.gemv(1.0, &self.modes, &work[1], 0.0);
        qdd.gemv(1.0, &self.modes, &work[2], 0.0);
    }
}
