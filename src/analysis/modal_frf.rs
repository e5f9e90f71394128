//! The frequency response of [`super::frequency_response`] by modal
//! superposition, for large models. With the undamped modes of eq 3.41
//! (Φᵀ M Φ = I, Φᵀ (K + S) Φ = Λ) and Rayleigh damping C = a₁M + a₂(K + S)
//! (eq 3.36), Φᵀ C Φ is the diagonal a₁I + a₂Λ, so eq 3.40 splits into one
//! equation per mode and the sum over **all** modes is the exact solution
//! (to rounding; e.g. Clough & Penzien, *Dynamics of Structures*, §12-5):
//!
//! ```text
//! X(ω) = Σᵢ φᵢ fᵢ / dᵢ(ω),   fᵢ = φᵢᵀ r,   dᵢ = ωᵢ² − ω² + iω(a₁ + a₂ωᵢ²)
//! ```
//!
//! A linear damper adds the rank-one c ℓℓᵀ (ℓ its line of action); in modal
//! coordinates D(ω) + iωc uuᵀ with u = Φᵀℓ, solved by the Sherman–Morrison
//! formula (Golub & Van Loan, *Matrix Computations*, §2.1.5):
//!
//! ```text
//! η = D⁻¹f − D⁻¹u · iωc (uᵀD⁻¹f) / (1 + iωc uᵀD⁻¹u)
//! ```
//!
//! One decomposition (the model's modes, already computed) serves every
//! frequency at O(n) per frequency and output instead of a complex LU
//! (O(n³)). Before it is used, Φᵀ M Φ = I and the diagonality of Φᵀ (K + S) Φ
//! and of Φᵀ C_Rayleigh Φ are checked to [`DIAGONAL_TOLERANCE`]; a model
//! that fails (or of at most [`crate::linalg::DENSE_MAX_DOFS`] coordinates,
//! which keeps the dense results bit for bit) is solved by the dense LU, and
//! so is one with a damped tyre (its road input r + iωc_t·e_w is complex).

use nalgebra::{Complex, DMatrix, DVector};

use super::AnalysisError;
use super::frequency_response::{
    FrequencyResponse, QuarterCarResponse, outputs_from, outputs_of, response_on_grid,
    solve_dynamic,
};
use crate::linalg::DENSE_MAX_DOFS;
use crate::modal::Modes;
use crate::model::Model;

/// Largest off-diagonal of Φᵀ M Φ − I, and of Φᵀ (K + S) Φ and Φᵀ C Φ
/// relative to the geometric mean of their diagonals, for the modal sum.
pub const DIAGONAL_TOLERANCE: f64 = 1e-6;

/// Solves eq 3.40 at any frequency for one model: the dense LU, or modal
/// superposition with one decomposition reused.
#[derive(Debug, Clone)]
pub enum ResponseSolver<'a> {
    /// Complex LU of K + S − ω²M + iωC at each frequency.
    Dense {
        /// The model.
        model: &'a Model,
        /// K + S.
        stiffness: DMatrix<f64>,
        /// C.
        damping: DMatrix<f64>,
    },
    /// The modal sum.
    Modal {
        /// The model.
        model: &'a Model,
        /// The decomposition.
        modal: Box<ModalResponse>,
    },
}

/// The modal quantities of [`ResponseSolver::Modal`].
#[derive(Debug, Clone)]
pub struct ModalResponse {
    /// ωᵢ², 1/s².
    lambda: Vec<f64>,
    /// a₁ + a₂ωᵢ², 1/s.
    damping: Vec<f64>,
    /// fᵢ = φᵢᵀ r, N/m.
    force: Vec<f64>,
    /// Body, wheel and suspension-deflection components of each φᵢ.
    outputs: Option<[Vec<f64>; 3]>,
    /// The damper's c and u = Φᵀℓ, when it has one.
    damper: Option<(f64, Vec<f64>)>,
    /// Φ.
    shapes: DMatrix<f64>,
}

impl ModalResponse {
    /// The modal form of `model` with its `modes` (mass-normalised, of
    /// K + S), or `None` when they do not diagonalise M, K + S and the
    /// Rayleigh damping to [`DIAGONAL_TOLERANCE`].
    pub fn new(model: &Model, modes: &Modes) -> Option<ModalResponse> {
        let phi = &modes.shapes;
        let n = model.dof_count();
        // a damped tyre makes the road input complex: the dense LU carries it
        if phi.shape() != (n, n)
            || modes.omega_rad_s.len() != n
            || model.tire_damping_n_s_per_m() != 0.0
        {
            return None;
        }
        let mass = phi.transpose() * (&model.mass * phi);
        let stiffness = phi.transpose() * (model.total_stiffness() * phi);
        let r = &model.damping;
        let rayleigh = &mass * r.a1_per_s + &stiffness * r.a2_s;
        let off = |a: &DMatrix<f64>, i: usize, j: usize| {
            let scale = (a[(i, i)] * a[(j, j)]).abs().sqrt();
            a[(i, j)].abs() <= DIAGONAL_TOLERANCE * scale
        };
        for i in 0..n {
            if (mass[(i, i)] - 1.0).abs() > DIAGONAL_TOLERANCE {
                return None;
            }
            for j in 0..i {
                if mass[(i, j)].abs() > DIAGONAL_TOLERANCE
                    || !off(&stiffness, i, j)
                    || !off(&rayleigh, i, j)
                {
                    return None;
                }
            }
        }
        let lambda: Vec<f64> = modes.omega_rad_s.iter().map(|w| w * w).collect();
        let project = |v: &DVector<f64>| (phi.transpose() * v).as_slice().to_vec();
        let outputs = model.outputs.as_ref().map(|o| {
            [
                phi.row(o.body_dof).iter().copied().collect(),
                phi.row(o.wheel_dof).iter().copied().collect(),
                project(&o.suspension_deflection.weights),
            ]
        });
        let damper = model.suspension.as_ref().and_then(|s| {
            let c = s.linear_damper_n_s_per_m();
            (c != 0.0).then(|| (c, project(&s.line)))
        });
        Some(ModalResponse {
            damping: lambda.iter().map(|l| r.a1_per_s + r.a2_s * l).collect(),
            lambda,
            force: project(&model.road_input_n_per_m),
            outputs,
            damper,
            shapes: phi.clone(),
        })
    }

    /// Modal coordinates η at `omega_rad_s` (X = Φη), or `None` when the
    /// dynamic stiffness is singular there.
    fn modal_coordinates(&self, omega_rad_s: f64) -> Option<Vec<Complex<f64>>> {
        let w = omega_rad_s;
        let inv_d: Vec<Complex<f64>> = self
            .lambda
            .iter()
            .zip(&self.damping)
            .map(|(l, c)| Complex::new(l - w * w, w * c).inv())
            .collect();
        let mut eta: Vec<Complex<f64>> =
            inv_d.iter().zip(&self.force).map(|(g, f)| g * *f).collect();
        if let Some((c, u)) = &self.damper {
            let alpha = Complex::new(0.0, w * c);
            let a: Complex<f64> = u.iter().zip(&eta).map(|(ui, e)| e * *ui).sum();
            let b: Complex<f64> = u.iter().zip(&inv_d).map(|(ui, g)| g * (ui * ui)).sum();
            let t = alpha * a / (Complex::new(1.0, 0.0) + alpha * b);
            for ((e, g), ui) in eta.iter_mut().zip(&inv_d).zip(u) {
                *e -= g * t * *ui;
            }
        }
        eta.iter()
            .all(|e| e.re.is_finite() && e.im.is_finite())
            .then_some(eta)
    }
}

fn singular(omega_rad_s: f64) -> AnalysisError {
    AnalysisError::SingularDynamicStiffness {
        frequency_hz: omega_rad_s / std::f64::consts::TAU,
    }
}

impl<'a> ResponseSolver<'a> {
    /// The dense solver.
    pub fn dense(model: &'a Model) -> ResponseSolver<'a> {
        ResponseSolver::Dense {
            model,
            stiffness: model.total_stiffness(),
            damping: model.damping_matrix(),
        }
    }

    /// The modal solver with `modes`, or `None` when they fail the check.
    pub fn modal(model: &'a Model, modes: &Modes) -> Option<ResponseSolver<'a>> {
        ModalResponse::new(model, modes).map(|m| ResponseSolver::Modal {
            model,
            modal: Box::new(m),
        })
    }

    /// Dense up to [`DENSE_MAX_DOFS`] coordinates, else modal with the
    /// model's `modes` (dense when they fail the check).
    pub fn with_modes(model: &'a Model, modes: &Modes) -> ResponseSolver<'a> {
        if model.dof_count() <= DENSE_MAX_DOFS {
            return Self::dense(model);
        }
        Self::modal(model, modes).unwrap_or_else(|| Self::dense(model))
    }

    /// [`with_modes`](Self::with_modes), computing the modes of a large
    /// model ([`crate::modal::solve`]); dense when they cannot be computed.
    pub fn new(model: &'a Model) -> ResponseSolver<'a> {
        if model.dof_count() <= DENSE_MAX_DOFS {
            return Self::dense(model);
        }
        match crate::modal::solve(model) {
            Ok(modes) => Self::with_modes(model, &modes),
            Err(_) => Self::dense(model),
        }
    }

    /// Whether this is the modal sum.
    pub fn is_modal(&self) -> bool {
        matches!(self, ResponseSolver::Modal { .. })
    }

    fn model(&self) -> &'a Model {
        match self {
            ResponseSolver::Dense { model, .. } | ResponseSolver::Modal { model, .. } => model,
        }
    }

    /// The complex coordinate amplitudes X per unit road amplitude.
    pub fn coordinate_response(
        &self,
        omega_rad_s: f64,
    ) -> Result<DVector<Complex<f64>>, AnalysisError> {
        match self {
            ResponseSolver::Dense {
                model,
                stiffness,
                damping,
            } => solve_dynamic(stiffness, damping, model, omega_rad_s),
            ResponseSolver::Modal { modal, .. } => {
                let eta = modal
                    .modal_coordinates(omega_rad_s)
                    .ok_or_else(|| singular(omega_rad_s))?;
                let eta = DVector::from_vec(eta);
                Ok(modal.shapes.map(|v| Complex::new(v, 0.0)) * eta)
            }
        }
    }

    /// The quarter-car outputs per unit road amplitude at `omega_rad_s`.
    pub fn quarter_car_response(
        &self,
        omega_rad_s: f64,
    ) -> Result<QuarterCarResponse, AnalysisError> {
        let outputs = outputs_of(self.model())?;
        match self {
            ResponseSolver::Dense { .. } => Ok(outputs_from(
                outputs,
                &self.coordinate_response(omega_rad_s)?,
                omega_rad_s,
            )),
            ResponseSolver::Modal { modal, .. } => {
                let eta = modal
                    .modal_coordinates(omega_rad_s)
                    .ok_or_else(|| singular(omega_rad_s))?;
                let [body, wheel, deflection] = modal
                    .outputs
                    .as_ref()
                    .expect("a model with outputs has their projections");
                let sum =
                    |o: &[f64]| -> Complex<f64> { o.iter().zip(&eta).map(|(oi, e)| e * *oi).sum() };
                let (body, wheel) = (sum(body), sum(wheel));
                Ok(QuarterCarResponse {
                    body_displacement: body,
                    wheel_displacement: wheel,
                    body_acceleration: body * (-omega_rad_s * omega_rad_s),
                    suspension_deflection: sum(deflection),
                    tire_force: (Complex::new(1.0, 0.0) - wheel) * outputs.tire_stiffness_n_per_m,
                })
            }
        }
    }

    /// The frequency response on `frequencies_hz`.
    pub fn frequency_response(
        &self,
        frequencies_hz: &[f64],
    ) -> Result<FrequencyResponse, AnalysisError> {
        response_on_grid(self.model(), frequencies_hz, |omega| {
            self.quarter_car_response(omega)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::frequency_response::log_grid;
    use crate::model_id::ModelId;
    use crate::scene::build::{SolvedModel, find, solve_scene};

    fn models(scene: &str, sets: &[&str]) -> Vec<SolvedModel> {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        let scene = match scene {
            "thesis" => crate::scene::load_embedded_thesis(&sets).unwrap(),
            path => crate::scene::load(
                &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path),
                &sets,
            )
            .unwrap(),
        };
        solve_scene(&scene).unwrap()
    }

    /// Largest |modal − dense| over the grid, relative to the largest |dense|
    /// of the channel, for every channel of every FE model of the scene.
    fn worst_relative_difference(models: &[SolvedModel]) -> f64 {
        let grid = log_grid(0.1, 80.0, 120).unwrap();
        let mut worst = 0.0f64;
        for m in models.iter().filter(|m| m.model.dof_count() > 2) {
            let modal = ResponseSolver::modal(&m.model, &m.modes).expect("modes diagonalise");
            let fast = modal.frequency_response(&grid).unwrap();
            let dense = ResponseSolver::dense(&m.model)
                .frequency_response(&grid)
                .unwrap();
            for (f, d) in fast.channels.iter().zip(&dense.channels) {
                let scale = d.values.iter().map(|v| v.norm()).fold(0.0, f64::max);
                for (a, b) in f.values.iter().zip(&d.values) {
                    worst = worst.max((a - b).norm() / scale);
                }
            }
            let w = 2.0 * std::f64::consts::PI * 7.3;
            let x = modal.coordinate_response(w).unwrap();
            let y = ResponseSolver::dense(&m.model)
                .coordinate_response(w)
                .unwrap();
            worst = worst.max((x - &y).camax() / y.camax());
        }
        worst
    }

    /// The modal sum equals the dense complex LU on the thesis scene with 64
    /// elements per arm (386 coordinates, Rayleigh damping), every channel on
    /// 0.1–80 Hz, to 1e-5 of the channel's peak (seen: 7e-7, near the body
    /// resonance). That is the rounding floor of so fine a mesh (element
    /// stiffness up to 10¹² N/m), not of the method: the dense LU itself
    /// moves |X_body| at 1.3 Hz by 3.5e-7 when the coordinates are merely
    /// numbered in reverse. On 12 elements per arm (74 coordinates) 1e-8
    /// (seen 1.4e-9).
    #[test]
    fn modal_sum_equals_the_dense_solve_at_64_elements_per_arm() {
        let models = models("thesis", &["links.elements_per_arm=64"]);
        let worst = worst_relative_difference(&models);
        eprintln!("thesis, 64 elements per arm: worst {worst:.2e}");
        assert!(worst < 1e-5);
        let worst =
            worst_relative_difference(&self::models("thesis", &["links.elements_per_arm=12"]));
        eprintln!("thesis, 12 elements per arm: worst {worst:.2e}");
        assert!(worst < 1e-8);
        let fe = find(&models, ModelId::Fe).unwrap();
        assert!(ResponseSolver::with_modes(&fe.model, &fe.modes).is_modal());
    }

    /// With the starter scene's damper (C = C_Rayleigh + c ℓℓᵀ, not
    /// diagonalised by the modes) the Sherman–Morrison form equals the dense
    /// solve to 1e-9 of the peak on its own mesh (seen 1e-11) and to 1e-5 at
    /// 64 elements per arm (seen 3.5e-6; the floor of the test above).
    #[test]
    fn sherman_morrison_damper_equals_the_dense_solve() {
        for (sets, tolerance) in [(&[][..], 1e-9), (&["links.elements_per_arm=64"][..], 1e-5)] {
            let models = models("scenes/starter/passenger_car.toml", sets);
            assert!(models.iter().any(|m| {
                m.model
                    .suspension
                    .as_ref()
                    .is_some_and(|s| s.linear_damper_n_s_per_m() > 0.0)
            }));
            let worst = worst_relative_difference(&models);
            eprintln!("starter {sets:?}: worst {worst:.2e}");
            assert!(worst < tolerance);
        }
    }

    /// Shapes that are not the model's modes fail the diagonality check, and
    /// small models keep the dense solver (the thesis scene's numbers).
    #[test]
    fn wrong_modes_are_refused_and_small_models_stay_dense() {
        let models = models("thesis", &["links.elements_per_arm=12"]);
        let (fe, loaded) = (
            find(&models, ModelId::Fe).unwrap(),
            find(&models, ModelId::FeLoaded).unwrap(),
        );
        assert!(fe.model.dof_count() > DENSE_MAX_DOFS);
        assert!(ResponseSolver::modal(&fe.model, &fe.modes).is_some());
        assert!(ResponseSolver::modal(&fe.model, &loaded.modes).is_none());
        let thesis = self::models("thesis", &[]);
        assert!(
            thesis
                .iter()
                .all(|m| !ResponseSolver::with_modes(&m.model, &m.modes).is_modal())
        );
    }
}
