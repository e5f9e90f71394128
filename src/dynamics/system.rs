//! The validated linear system M q̈ + C q̇ + (K + S) q = r·y_g(t) (thesis
//! eqs 3.40–3.42) that all integrators share, with the first-order form
//! ẏ = A y + f(t) of eqs 3.43–3.46 available as M⁻¹(K + S), M⁻¹C, M⁻¹r.

use super::system_error::SystemError;
use crate::model::Model;
use nalgebra::{Cholesky, DMatrix, DVector, Dyn};

/// The matrices of one model, checked once.
#[derive(Debug, Clone)]
pub struct LinearSystem {
    /// Mass matrix M.
    pub mass: DMatrix<f64>,
    /// Total stiffness K + S.
    pub stiffness: DMatrix<f64>,
    /// Rayleigh damping C = a₁M + a₂(K + S).
    pub damping: DMatrix<f64>,
    /// Road-input vector r, N/m.
    pub road_input: DVector<f64>,
    /// Cholesky factor of M.
    pub mass_cholesky: Cholesky<f64, Dyn>,
    /// M⁻¹(K + S).
    pub minv_k: DMatrix<f64>,
    /// M⁻¹C.
    pub minv_c: DMatrix<f64>,
    /// M⁻¹r.
    pub minv_r: DVector<f64>,
}

/// Largest |A − Aᵀ| relative to the largest |A|.
fn asymmetry(a: &DMatrix<f64>) -> f64 {
    let scale = a.amax().max(f64::MIN_POSITIVE);
    (a - a.transpose()).amax() / scale
}

impl LinearSystem {
    /// Checks shapes, finiteness, symmetry and that M is positive definite.
    /// The error names the offending matrix.
    pub fn new(model: &Model) -> Result<LinearSystem, SystemError> {
        let n = model.dof_count();
        if n == 0 {
            return Err(SystemError::NoDegreesOfFreedom);
        }
        let named = [
            ("mass", &model.mass),
            ("elastic_stiffness", &model.elastic_stiffness),
            ("geometric_stiffness", &model.geometric_stiffness),
        ];
        for (matrix, m) in named {
            if m.nrows() != n || m.ncols() != n {
                return Err(SystemError::Shape {
                    matrix,
                    rows: m.nrows(),
                    cols: m.ncols(),
                    expected: n,
                });
            }
            if m.iter().any(|x| !x.is_finite()) {
                return Err(SystemError::NonFinite { matrix });
            }
            if asymmetry(m) > 1e-9 {
                return Err(SystemError::Asymmetric {
                    matrix,
                    asymmetry: asymmetry(m),
                });
            }
        }
        if model.road_input_n_per_m.len() != n
            || model.road_input_n_per_m.iter().any(|x| !x.is_finite())
        {
            return Err(SystemError::RoadInput { expected: n });
        }
        if model.tire_damping_n_s_per_m() != 0.0 {
            return Err(SystemError::TireDamping);
        }
        let d = model.damping;
        if !d.a1_per_s.is_finite() || !d.a2_s.is_finite() {
            return Err(SystemError::RayleighNotFinite);
        }
        let mass_cholesky =
            Cholesky::new(model.mass.clone()).ok_or(SystemError::MassNotPositiveDefinite)?;
        let stiffness = model.total_stiffness();
        let damping = model.damping_matrix();
        let minv_k = mass_cholesky.solve(&stiffness);
        let minv_c = mass_cholesky.solve(&damping);
        let minv_r = mass_cholesky.solve(&model.road_input_n_per_m);
        Ok(LinearSystem {
            mass: model.mass.clone(),
            stiffness,
            damping,
            road_input: model.road_input_n_per_m.clone(),
            mass_cholesky,
            minv_k,
            minv_c,
            minv_r,
        })
    }

    /// Number of generalized coordinates.
    pub fn dof_count(&self) -> usize {
        self.mass.nrows()
    }

    /// q̈ = M⁻¹(r·y_g − C q̇ − (K + S) q), eq 3.43, written into `qdd`.
    pub fn acceleration(
        &self,
        q: &DVector<f64>,
        qd: &DVector<f64>,
        road_m: f64,
        qdd: &mut DVector<f64>,
    ) {
        qdd.copy_from(&self.minv_r);
        *qdd *= road_m;
        qdd.gemv(-1.0, &self.minv_k, q, 1.0);
        qdd.gemv(-1.0, &self.minv_c, qd, 1.0);
    }
}
