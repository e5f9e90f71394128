//! Reference models built by hand for the analysis tests.

use nalgebra::{DMatrix, DVector};

use crate::model::{Model, ModelKind, Probe, QuarterCarOutputs, Rayleigh};

/// Body mass m_c, kg (thesis Table 4.4).
pub const BODY_MASS_KG: f64 = 750.0;
/// Wheel mass m_t, kg (thesis Table 4.4).
pub const WHEEL_MASS_KG: f64 = 50.0;
/// Spring stiffness k, N/m (thesis Table 4.4, 340 N/mm).
pub const SPRING_N_PER_M: f64 = 340e3;
/// Tire stiffness k_t, N/m (thesis Table 4.4, 235 N/mm).
pub const TIRE_N_PER_M: f64 = 235e3;
/// The Rayleigh coefficients the thesis' time responses used (Section 4.2.2).
pub const THESIS_DAMPING: Rayleigh = Rayleigh { a1_per_s: 3.236, a2_s: 0.0045 };

/// The thesis' rigid 2-DOF quarter car, eqs 3.30–3.33: coordinates
/// (v1 body, v3 wheel), spring k/4 between them, tire k_t to the road.
pub fn quarter_car_2dof() -> Model {
    let k4 = SPRING_N_PER_M / 4.0;
    Model {
        name: "rigid".into(),
        kind: ModelKind::Rigid,
        dof_labels: vec!["v1 body".into(), "v3 wheel".into()],
        mass: DMatrix::from_row_slice(2, 2, &[BODY_MASS_KG, 0.0, 0.0, WHEEL_MASS_KG]),
        elastic_stiffness: DMatrix::from_row_slice(2, 2, &[k4, -k4, -k4, k4 + TIRE_N_PER_M]),
        geometric_stiffness: DMatrix::zeros(2, 2),
        road_input_n_per_m: DVector::from_row_slice(&[0.0, TIRE_N_PER_M]),
        damping: THESIS_DAMPING,
        outputs: Some(QuarterCarOutputs {
            body_dof: 0,
            wheel_dof: 1,
            // The spring sits at the lower arm's midpoint (eq 3.27): its seat
            // moves (v1 + v3)/2, so it compresses by (v3 − v1)/2.
            suspension_deflection: Probe {
                name: "suspension".into(),
                weights: DVector::from_row_slice(&[-0.5, 0.5]),
            },
            tire_stiffness_n_per_m: TIRE_N_PER_M,
            link_axial_force_n: vec![],
        }),
    }
}
