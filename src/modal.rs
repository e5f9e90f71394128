//! Natural frequencies and mode shapes, thesis Section 3.5.1, eq 3.41:
//! `(K + S − ω² M) φ = 0`, solved through the Cholesky factor `M = L Lᵀ` as
//! the standard symmetric problem `L⁻¹ (K + S) L⁻ᵀ y = ω² y`, `φ = L⁻ᵀ y`.
//! Frequencies come out ascending and modes mass-normalised (`φᵀ M φ = I`).

use crate::model::Model;
use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// The modes of a model.
#[derive(Debug, Clone)]
pub struct Modes {
    /// Natural frequencies ω, rad/s, ascending.
    pub omega_rad_s: Vec<f64>,
    /// Mode shapes as columns, mass-normalised, in the model's coordinates.
    pub shapes: DMatrix<f64>,
}

impl Modes {
    /// Natural frequencies in Hz.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.omega_rad_s.iter().map(|w| w / (2.0 * std::f64::consts::PI)).collect()
    }

    /// Mode `i` as a vector.
    pub fn shape(&self, i: usize) -> DVector<f64> {
        self.shapes.column(i).into_owned()
    }
}

/// Why the eigenproblem has no physical answer.
#[derive(Debug, Clone, PartialEq)]
pub enum ModalError {
    /// M is not positive definite.
    MassNotPositiveDefinite,
    /// A mode has (numerically) zero stiffness: a mechanism.
    Mechanism {
        /// The mode's largest-amplitude coordinate.
        coordinate: String,
    },
    /// A mode has negative stiffness: the axial loads exceed buckling.
    Buckled {
        /// ω² of the unstable mode, 1/s².
        omega_squared: f64,
        /// The mode's largest-amplitude coordinate.
        coordinate: String,
    },
}

impl std::fmt::Display for ModalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModalError::MassNotPositiveDefinite => {
                write!(f, "the mass matrix is not positive definite: every free coordinate needs positive mass")
            }
            ModalError::Mechanism { coordinate } => write!(
                f,
                "the structure is a mechanism: a mode led by {coordinate} has no stiffness (add a support, tie or spring)"
            ),
            ModalError::Buckled { omega_squared, coordinate } => write!(
                f,
                "the axial loads exceed buckling: a mode led by {coordinate} has ω² = {omega_squared:.4e} 1/s² < 0"
            ),
        }
    }
}

impl std::error::Error for ModalError {}

/// Relative size below which an eigenvalue counts as zero.
const ZERO_EIGENVALUE: f64 = 1e-10;

/// Solves eq 3.41 for `model`.
pub fn solve(model: &Model) -> Result<Modes, ModalError> {
    solve_matrices(&model.mass, &model.total_stiffness(), &model.dof_labels)
}

/// Solves `(K − ω² M) φ = 0` for symmetric `stiffness` and positive definite
/// `mass`; `labels` name the coordinates in errors.
pub fn solve_matrices(mass: &DMatrix<f64>, stiffness: &DMatrix<f64>, labels: &[String]) -> Result<Modes, ModalError> {
    if mass.iter().any(|x| !x.is_finite()) || stiffness.iter().any(|x| !x.is_finite()) {
        return Err(ModalError::MassNotPositiveDefinite);
    }
    let chol = mass.clone().cholesky().ok_or(ModalError::MassNotPositiveDefinite)?;
    let l = chol.l();
    let l_inv = l.clone().try_inverse().ok_or(ModalError::MassNotPositiveDefinite)?;
    let a = &l_inv * stiffness * l_inv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let eig = SymmetricEigen::new(a);
    let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let scale = eig.eigenvalues.abs().max().max(f64::MIN_POSITIVE);
    let back = l_inv.transpose();
    let mut shapes = DMatrix::zeros(mass.nrows(), order.len());
    let mut omega = Vec::with_capacity(order.len());
    for (col, &i) in order.iter().enumerate() {
        let mut phi = &back * eig.eigenvectors.column(i);
        // Sign convention: the largest component positive.
        let lead = phi.iamax();
        if phi[lead] < 0.0 {
            phi = -phi;
        }
        let lambda = eig.eigenvalues[i];
        let coordinate = labels.get(lead).cloned().unwrap_or_else(|| format!("coordinate {lead}"));
        if lambda < -ZERO_EIGENVALUE * scale {
            return Err(ModalError::Buckled { omega_squared: lambda, coordinate });
        }
        if lambda <= ZERO_EIGENVALUE * scale {
            return Err(ModalError::Mechanism { coordinate });
        }
        shapes.set_column(col, &phi);
        omega.push(lambda.sqrt());
    }
    Ok(Modes { omega_rad_s: omega, shapes })
}
