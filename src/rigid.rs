//! The rigid-link 2-DOF quarter car, thesis Section 3.3.2, eqs 3.21–3.33.
//!
//! Coordinates: `v₁` body, `v₃` wheel. With the spring at the middle of the
//! rigid lower arm, its seat moves by `v₂ = (v₁ + v₃)/2` (eq 3.26), so the
//! spring acts with `k/4` between body and wheel (eq 3.32). In general the
//! spring compresses by MR·(v₃ − v₁), MR the motion ratio of the 3-D
//! kinematics at design, and acts with the wheel rate k·MR² (docs/kinematics.md §4).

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
    /// Where the spring seat sits along its arm in the front view, from the
    /// body pivot (0) to the outer joint (1); the thesis has 0.5 (FE model, drawing).
    pub spring_seat_fraction: f64,
    /// The seat is on the upper arm (else the lower), FE model and drawing.
    pub spring_on_upper_arm: bool,
    /// Spring compression per unit wheel travel at design, from the 3-D
    /// kinematics (`crate::kinematics::design`); the thesis geometry gives 0.5.
    pub spring_motion_ratio: f64,
}

/// Builds the rigid model, eqs 3.31–3.33 (generalised to a motion ratio s:
/// the spring compresses by `s·(v₃ − v₁)`, so it acts with `s²·k`).
pub fn rigid_model(qc: &QuarterCar, damping: Rayleigh) -> Model {
    let s = qc.spring_motion_ratio;
    let ke = s * s * qc.spring_rate_n_per_m;
    let kt = qc.tire_rate_n_per_m;
    let mass = DMatrix::from_row_slice(2, 2, &[qc.body_mass_kg, 0.0, 0.0, qc.wheel_mass_kg]);
    let stiffness = DMatrix::from_row_slice(2, 2, &[ke, -ke, -ke, ke + kt]);
    Model {
        name: crate::model_id::ModelId::Rigid.name().into(),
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
            // spring compression: MR·(v₃ − v₁)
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
