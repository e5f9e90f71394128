//! The rigid-link 2-DOF quarter car, thesis Section 3.3.2, eqs 3.21–3.33.
//!
//! Coordinates: `v₁` body, `v₃` wheel. With the spring at the middle of the
//! rigid lower arm, its seat moves by `v₂ = (v₁ + v₃)/2` (eq 3.26), so the
//! spring acts with `k/4` between body and wheel (eq 3.32).

use crate::model::{Model, ModelKind, Probe, QuarterCarOutputs, Rayleigh};
use nalgebra::{DMatrix, DVector};

/// The quarter-car data of Table 4.4.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuarterCar {
    /// Sprung (body) mass m_c, kg.
    pub body_mass_kg: f64,
    /// Unsprung (wheel) mass m_t, kg.
    pub wheel_mass_kg: f64,
    /// Coil spring rate k, N/m.
    pub spring_rate_n_per_m: f64,
    /// Tire vertical rate k_t, N/m.
    pub tire_rate_n_per_m: f64,
    /// Where the spring seat sits along the lower arm, from the body pivot
    /// (0) to the outer joint (1); the thesis has 0.5.
    pub spring_seat_fraction: f64,
}

/// Builds the rigid model, eqs 3.31–3.33 (generalised to a seat fraction s:
/// the seat moves `(1 − s)·v₁ + s·v₃`, so the spring acts with `s²·k`).
pub fn rigid_model(qc: &QuarterCar, damping: Rayleigh) -> Model {
    let s = qc.spring_seat_fraction;
    let ke = s * s * qc.spring_rate_n_per_m;
    let kt = qc.tire_rate_n_per_m;
    let mass = DMatrix::from_row_slice(2, 2, &[qc.body_mass_kg, 0.0, 0.0, qc.wheel_mass_kg]);
    let stiffness = DMatrix::from_row_slice(2, 2, &[ke, -ke, -ke, ke + kt]);
    Model {
        name: "rigid".into(),
        kind: ModelKind::Rigid,
        dof_labels: vec!["body.v".into(), "wheel.v".into()],
        mass,
        elastic_stiffness: stiffness,
        geometric_stiffness: DMatrix::zeros(2, 2),
        road_input_n_per_m: DVector::from_vec(vec![0.0, kt]),
        damping,
        suspension: None,
        outputs: Some(QuarterCarOutputs {
            body_dof: 0,
            wheel_dof: 1,
            // seat displacement minus body displacement: s·(v₃ − v₁)
            suspension_deflection: Probe {
                name: "suspension".into(),
                weights: DVector::from_vec(vec![-s, s]),
            },
            tire_stiffness_n_per_m: kt,
            tire_static_load_n: None,
            link_axial_force_n: Vec::new(),
        }),
    }
}
