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
    /// body pivot (0) to the outer joint (1); the thesis has 0.5 (FE model,
    /// drawing). With a pushrod (pullrod) the rod's outer end's; exactly 1
    /// for a rod on the upright: the FE spring then acts at the ball joint.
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
            tire_damping_n_s_per_m: 0.0,
            link_axial_force_n: Vec::new(),
        }),
    }
}

/// The quarter car's static sag under gravity from its unloaded length
/// (the springs' free lengths), m: the closed forms of K·u = M·g for the
/// rigid model (eq 3.30 at rest).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct StaticSag {
    /// Wheel travel into bump relative to the body, m: m_c·g / (s²·k).
    pub suspension_m: f64,
    /// The spring's own compression, m: s times the suspension sag, m_c·g / (s·k).
    pub spring_m: f64,
    /// The tire's compression, m: (m_c + m_t)·g / k_t.
    pub tire_m: f64,
}

/// The static sag of `qc` under `gravity_m_s2`.
pub fn static_sag(qc: &QuarterCar, gravity_m_s2: f64) -> StaticSag {
    let s = qc.spring_motion_ratio;
    let body_n = qc.body_mass_kg * gravity_m_s2;
    let suspension_m = body_n / (s * s * qc.spring_rate_n_per_m);
    StaticSag {
        suspension_m,
        spring_m: s * suspension_m,
        tire_m: (body_n + qc.wheel_mass_kg * gravity_m_s2) / qc.tire_rate_n_per_m,
    }
}

#[cfg(test)]
mod sag_tests {
    use super::*;

    /// The closed forms against the rigid model's own statics: the
    /// displacements u = K⁻¹·(−M·g) (up positive) give the tire's
    /// compression −u_wheel and the suspension's u_wheel − u_body (the body
    /// sinks further than the wheel).
    #[test]
    fn static_sag_solves_the_rigid_models_statics() {
        let qc = QuarterCar {
            body_mass_kg: 750.0,
            wheel_mass_kg: 50.0,
            spring_rate_n_per_m: 3.2e5,
            tire_rate_n_per_m: 3.5e5,
            spring_seat_fraction: 0.5,
            spring_on_upper_arm: false,
            spring_motion_ratio: 0.6,
        };
        let g = 9.81;
        let m = rigid_model(&qc, Rayleigh::NONE);
        let weight = -(&m.mass * DVector::from_element(2, g));
        let u = m.elastic_stiffness.clone().lu().solve(&weight).unwrap();
        let sag = static_sag(&qc, g);
        let rel = |a: f64, b: f64| ((a - b) / b).abs();
        assert!(rel(sag.tire_m, -u[1]) < 1e-12, "{sag:?} {u}");
        assert!(rel(sag.suspension_m, u[1] - u[0]) < 1e-12, "{sag:?} {u}");
        // the spring's compression is the model's own suspension probe
        let probe = m
            .outputs
            .as_ref()
            .unwrap()
            .suspension_deflection
            .weights
            .dot(&u);
        assert!(rel(sag.spring_m, probe) < 1e-12, "{sag:?} {probe}");
    }
}
