//! Natural frequencies and mode shapes, thesis Section 3.5.1, eq 3.41:
//! `(K + S − ω² M) φ = 0`, solved through the Cholesky factor `M = L Lᵀ` as
//! the standard symmetric problem `L⁻¹ (K + S) L⁻ᵀ y = ω² y`, `φ = L⁻ᵀ y`.
//! Frequencies come out ascending and modes mass-normalised (`φᵀ M φ = I`).
//!
//! Short, stiff link elements spread ω² over many decades (the thesis FE
//! model: 81 to 10¹⁰ 1/s²), and a symmetric eigensolver is accurate to
//! ε·λ_max, which would cost the low modes digits. So the low modes come from
//! the same Cholesky factor applied to the inverse problem
//! `Lᵀ (K + S)⁻¹ L y = ω⁻² y`, and the high modes from the direct one.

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
        self.omega_rad_s
            .iter()
            .map(|w| w / (2.0 * std::f64::consts::PI))
            .collect()
    }

    /// Mode `i` as a vector.
    pub fn shape(&self, i: usize) -> DVector<f64> {
        self.shapes.column(i).into_owned()
    }
}

/// Why the eigenproblem has no physical answer.
#[derive(Debug, Clone, PartialEq)]
pub enum ModalError {
    /// The model has no coordinate that carries mass.
    NoMass,
    /// A matrix has a NaN or infinite entry (a scene value too large for f64).
    NonFinite {
        /// `mass` or `stiffness`.
        matrix: &'static str,
    },
    /// M is not positive definite.
    MassNotPositiveDefinite,
    /// A mode has (numerically) zero stiffness: a mechanism.
    Mechanism {
        /// The mode's largest-amplitude coordinate.
        coordinate: String,
    },
    /// A mode has negative stiffness: the axial loads exceed buckling.
    Buckled {
        /// The mode's largest-amplitude coordinate.
        coordinate: String,
    },
    /// K + S factors, yet a mode comes out with no positive stiffness: the
    /// stiffnesses span more decades than f64 resolves.
    IllConditioned {
        /// The mode's largest-amplitude coordinate.
        coordinate: String,
    },
}

impl std::fmt::Display for ModalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModalError::NoMass => write!(
                f,
                "no coordinate carries mass: give the sections a density or add point masses"
            ),
            ModalError::NonFinite { matrix } => {
                write!(
                    f,
                    "the {matrix} matrix has entries that are not finite numbers (a value too large to compute with)"
                )
            }
            ModalError::MassNotPositiveDefinite => {
                write!(
                    f,
                    "the mass matrix is not positive definite: every free coordinate needs positive mass"
                )
            }
            ModalError::Mechanism { coordinate } => write!(
                f,
                "the structure is a mechanism: a mode led by {coordinate} has no stiffness (add a support, tie or spring)"
            ),
            ModalError::Buckled { coordinate } => {
                write!(
                    f,
                    "the axial loads exceed buckling: K + S has negative stiffness in a mode led by {coordinate}"
                )
            }
            ModalError::IllConditioned { coordinate } => write!(
                f,
                "K + S is too ill-conditioned to resolve a mode led by {coordinate}: its stiffness is lost in rounding beside the largest (a stiffness or axial load far out of scale)"
            ),
        }
    }
}

impl std::error::Error for ModalError {}

/// Relative size (to the largest) below which an eigenvalue of K + S counts as zero.
const ZERO_EIGENVALUE: f64 = 1e-10;

/// Solves eq 3.41 for `model`.
pub fn solve(model: &Model) -> Result<Modes, ModalError> {
    solve_matrices(&model.mass, &model.total_stiffness(), &model.dof_labels)
}

/// Eigenpairs (ω², y) of `L⁻¹ K L⁻ᵀ y = ω² y`, ascending in ω².
fn direct_pairs(l: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> Vec<(f64, DVector<f64>)> {
    let x = l.solve_lower_triangular(stiffness).expect("L is regular");
    let a = l
        .solve_lower_triangular(&x.transpose())
        .expect("L is regular");
    sorted_pairs(&a, |mu| mu)
}

/// Eigenpairs (ω², y) of `Lᵀ K⁻¹ L y = (1/ω²) y`, ascending in ω².
fn inverse_pairs(
    l: &DMatrix<f64>,
    stiffness: &nalgebra::Cholesky<f64, nalgebra::Dyn>,
) -> Vec<(f64, DVector<f64>)> {
    let b = l.transpose() * stiffness.solve(l);
    sorted_pairs(&b, |mu| 1.0 / mu)
}

/// Symmetric eigenpairs of `a` mapped to ω² by `to_omega2`, ascending.
fn sorted_pairs(a: &DMatrix<f64>, to_omega2: impl Fn(f64) -> f64) -> Vec<(f64, DVector<f64>)> {
    let eig = SymmetricEigen::new((a + a.transpose()) * 0.5);
    let mut pairs: Vec<(f64, DVector<f64>)> = eig
        .eigenvalues
        .iter()
        .enumerate()
        .map(|(i, &mu)| (to_omega2(mu), eig.eigenvectors.column(i).into_owned()))
        .collect();
    pairs.sort_by(|p, q| p.0.total_cmp(&q.0));
    pairs
}

/// Why a stiffness that is not positive definite fails: negative stiffness
/// (buckled) or none (a mechanism), with the leading coordinate of the worst mode.
fn classify_singular_stiffness(stiffness: &DMatrix<f64>, labels: &[String]) -> ModalError {
    let eig = SymmetricEigen::new(stiffness.clone());
    let (i, lambda) = eig
        .eigenvalues
        .iter()
        .copied()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .expect("non-empty");
    let lead = eig.eigenvectors.column(i).iamax();
    let coordinate = labels
        .get(lead)
        .cloned()
        .unwrap_or_else(|| format!("coordinate {lead}"));
    if lambda < -ZERO_EIGENVALUE * eig.eigenvalues.abs().max() {
        ModalError::Buckled { coordinate }
    } else {
        ModalError::Mechanism { coordinate }
    }
}

/// Solves `(K − ω² M) φ = 0` for symmetric `stiffness` and positive definite
/// `mass`; `labels` name the coordinates in errors. K must be positive
/// definite: otherwise the structure is a mechanism or buckled.
pub fn solve_matrices(
    mass: &DMatrix<f64>,
    stiffness: &DMatrix<f64>,
    labels: &[String],
) -> Result<Modes, ModalError> {
    if mass.nrows() == 0 {
        return Err(ModalError::NoMass);
    }
    if mass.iter().any(|x| !x.is_finite()) {
        return Err(ModalError::NonFinite { matrix: "mass" });
    }
    if stiffness.iter().any(|x| !x.is_finite()) {
        return Err(ModalError::NonFinite {
            matrix: "stiffness",
        });
    }
    if stiffness.clone().cholesky().is_none() {
        return Err(classify_singular_stiffness(stiffness, labels));
    }
    let chol = mass
        .clone()
        .cholesky()
        .ok_or(ModalError::MassNotPositiveDefinite)?;
    let l = chol.l();
    let stiff_chol = stiffness
        .clone()
        .cholesky()
        .expect("checked positive definite above");
    let direct = direct_pairs(&l, stiffness);
    let inverse = inverse_pairs(&l, &stiff_chol);
    let n = mass.nrows();
    // Each form is accurate to ε·(its largest eigenvalue): the direct form for
    // the high modes, the inverse form (eigenvalues 1/ω²) for the low ones.
    // Take each mode from the form that resolves it better.
    let (lo, hi) = (direct[0].0.max(f64::MIN_POSITIVE), direct[n - 1].0);
    let split = (lo * hi).sqrt();
    let mut shapes = DMatrix::zeros(n, n);
    let mut omega = Vec::with_capacity(n);
    for i in 0..n {
        let (lambda, y) = if direct[i].0 < split {
            &inverse[i]
        } else {
            &direct[i]
        };
        let mut phi = l
            .transpose()
            .solve_upper_triangular(y)
            .expect("L is regular");
        phi /= (phi.dot(&(mass * &phi))).sqrt();
        // Sign convention: the largest component positive.
        let lead = phi.iamax();
        if phi[lead] < 0.0 {
            phi = -phi;
        }
        if !(lambda.is_finite() && *lambda > 0.0) {
            return Err(ModalError::IllConditioned {
                coordinate: labels
                    .get(lead)
                    .cloned()
                    .unwrap_or_else(|| format!("coordinate {lead}")),
            });
        }
        shapes.set_column(i, &phi);
        omega.push(lambda.sqrt());
    }
    Ok(Modes {
        omega_rad_s: omega,
        shapes,
    })
}

/// The factor λ_cr by which the axial loads behind `geometric_stiffness` S
/// can be scaled before K + λ·S turns singular (buckling, thesis eq 3.8
/// scaled), for positive definite `elastic_stiffness` K: the largest
/// eigenvalue μ of L⁻¹(−S)L⁻ᵀ (K = LLᵀ) gives λ_cr = 1/μ. `None` when K is
/// not positive definite or no load pattern compresses (μ ≤ 0: the loads
/// only stiffen). λ_cr < 1 means the given loads are past buckling.
pub fn buckling_load_factor(
    elastic_stiffness: &DMatrix<f64>,
    geometric_stiffness: &DMatrix<f64>,
) -> Option<f64> {
    let l = elastic_stiffness.clone().cholesky()?.l();
    let minus_s = -geometric_stiffness;
    let x = l.solve_lower_triangular(&minus_s)?;
    let a = l.solve_lower_triangular(&x.transpose())?;
    let a = (&a + a.transpose()) * 0.5;
    let mu = SymmetricEigen::new(a).eigenvalues.max();
    (mu > 0.0).then(|| 1.0 / mu)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{SceneKind, build::solve_each, load};

    /// A tension of 10³⁰ N on the steel cantilever (past what validation
    /// lets through, E·A = 1.26·10⁸ N) factors, but its bending stiffness is
    /// lost in rounding: an error naming `elements`, not a zero frequency.
    #[test]
    fn a_stiffness_lost_in_rounding_is_an_error_not_a_zero_frequency() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenes/reference/cantilever.toml");
        let mut scene = load::load(&path, &[]).unwrap();
        let SceneKind::Frame(f) = &mut scene.kind else {
            panic!("the cantilever is a frame scene")
        };
        let model = crate::fe::wishbone::frame_model("c", &f.frame, crate::model::Rayleigh::NONE)
            .unwrap()
            .0
            .model;
        assert!(solve(&model).is_ok());
        for m in &mut f.frame.members {
            m.axial_force_n = 1e30;
        }
        let model = crate::fe::wishbone::frame_model("c", &f.frame, crate::model::Rayleigh::NONE)
            .unwrap()
            .0
            .model;
        let e = solve(&model).unwrap_err();
        assert!(matches!(e, ModalError::IllConditioned { .. }), "{e}");
        let e = solve_each(&scene).unwrap_err();
        assert_eq!(e.key, "elements");
        assert!(e.problem.contains("too ill-conditioned"), "{e}");
    }
}
