//! Removal and static condensation of freedoms that carry no mass.
//!
//! A freedom with neither mass nor stiffness (the thesis' θ₇ of Table 3.1,
//! the spring element's unused rotation) is dropped. A freedom with stiffness
//! but no mass (a massless link) cannot appear in the eigenproblem of eq 3.41
//! through a Cholesky factor of M; it is condensed statically (Guyan), which
//! is exact when the freedom has no inertia:
//!
//! ```text
//! q₀ = −(K₀₀ + S₀₀)⁻¹ (K₀ₘ + S₀ₘ) qₘ,   q = T qₘ,   K̂ = Tᵀ K T, Ŝ = Tᵀ S T, M̂ = Tᵀ M T
//! ```

use super::assembly::AssembledFrame;
use nalgebra::{DMatrix, DVector};

/// The frame reduced to the freedoms that carry mass.
#[derive(Debug, Clone)]
pub struct Reduced {
    /// Labels of the kept freedoms.
    pub labels: Vec<String>,
    /// Reduced mass matrix.
    pub mass: DMatrix<f64>,
    /// Reduced elastic stiffness.
    pub elastic: DMatrix<f64>,
    /// Reduced geometric stiffness.
    pub geometric: DMatrix<f64>,
    /// Reduced road-input vector, N/m.
    pub road_input: DVector<f64>,
    /// `q_all = expand · q_kept`, over the assembled frame's freedoms.
    pub expand: DMatrix<f64>,
}

/// Why a frame cannot be reduced.
#[derive(Debug, Clone, PartialEq)]
pub enum CondenseError {
    /// The massless part of the frame can move without strain.
    MasslessMechanism {
        /// Labels of the massless freedoms.
        labels: Vec<String>,
    },
}

impl std::fmt::Display for CondenseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CondenseError::MasslessMechanism { labels } => write!(
                f,
                "the massless freedoms {} can move without any stiffness (a mechanism): add a support, a tie or a spring",
                labels.join(", ")
            ),
        }
    }
}

impl std::error::Error for CondenseError {}

fn select(m: &DMatrix<f64>, rows: &[usize], cols: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), cols.len(), |i, j| m[(rows[i], cols[j])])
}

fn row_is_zero(m: &DMatrix<f64>, i: usize) -> bool {
    m.row(i).iter().all(|&x| x == 0.0)
}

/// Drops empty freedoms and condenses massless ones.
pub fn reduce(frame: &AssembledFrame) -> Result<Reduced, CondenseError> {
    let n = frame.labels.len();
    let total = &frame.elastic + &frame.geometric;
    let empty = |i: usize| {
        row_is_zero(&frame.mass, i)
            && row_is_zero(&frame.elastic, i)
            && row_is_zero(&frame.geometric, i)
    };
    let kept: Vec<usize> = (0..n).filter(|&i| !row_is_zero(&frame.mass, i)).collect();
    let massless: Vec<usize> = (0..n)
        .filter(|&i| row_is_zero(&frame.mass, i) && !empty(i))
        .collect();

    let mut expand = DMatrix::zeros(n, kept.len());
    for (j, &i) in kept.iter().enumerate() {
        expand[(i, j)] = 1.0;
    }
    if !massless.is_empty() {
        let k00 = select(&total, &massless, &massless);
        let k0m = select(&total, &massless, &kept);
        let chol = k00
            .cholesky()
            .ok_or_else(|| CondenseError::MasslessMechanism {
                labels: massless.iter().map(|&i| frame.labels[i].clone()).collect(),
            })?;
        let recover = -chol.solve(&k0m);
        for (r, &i) in massless.iter().enumerate() {
            for j in 0..kept.len() {
                expand[(i, j)] = recover[(r, j)];
            }
        }
    }
    let project = |m: &DMatrix<f64>| {
        let p = expand.transpose() * m * &expand;
        (&p + p.transpose()) * 0.5
    };
    Ok(Reduced {
        labels: kept.iter().map(|&i| frame.labels[i].clone()).collect(),
        mass: project(&frame.mass),
        elastic: project(&frame.elastic),
        geometric: project(&frame.geometric),
        road_input: expand.transpose() * &frame.road_input,
        expand,
    })
}
