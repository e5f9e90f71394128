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
pub const THESIS_DAMPING: Rayleigh = Rayleigh {
    a1_per_s: 3.236,
    a2_s: 0.0045,
};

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

/// A pinned–pinned Euler–Bernoulli beam-column, bending freedoms only,
/// assembled by hand from the thesis' element matrices (a test stand-in for
/// the project's fe module).
pub mod column {
    use nalgebra::DMatrix;

    /// Steel column data: E, Pa.
    pub const E_PA: f64 = 210e9;
    /// Second moment of area, m⁴.
    pub const I_M4: f64 = 8.0e-9;
    /// Mass per length, kg/m.
    pub const RHO_A_KG_PER_M: f64 = 2.0;
    /// Column length, m.
    pub const LENGTH_M: f64 = 0.4;
    /// Number of elements.
    pub const ELEMENTS: usize = 8;

    /// Bending part of the Euler–Bernoulli plane-frame element, thesis eqs
    /// 3.6 (K), 3.8 (S, per unit axial force, tension positive) and 3.10 (M)
    /// with ℓ = 2a, in the freedoms (v₁, θ₁, v₂, θ₂).
    fn element(l: f64) -> ([f64; 16], [f64; 16], [f64; 16]) {
        let k = E_PA * I_M4 / l.powi(3);
        let stiffness = [
            12.0,
            6.0 * l,
            -12.0,
            6.0 * l,
            6.0 * l,
            4.0 * l * l,
            -6.0 * l,
            2.0 * l * l,
            -12.0,
            -6.0 * l,
            12.0,
            -6.0 * l,
            6.0 * l,
            2.0 * l * l,
            -6.0 * l,
            4.0 * l * l,
        ]
        .map(|v| v * k);
        let geometric = [
            36.0,
            3.0 * l,
            -36.0,
            3.0 * l,
            3.0 * l,
            4.0 * l * l,
            -3.0 * l,
            -l * l,
            -36.0,
            -3.0 * l,
            36.0,
            -3.0 * l,
            3.0 * l,
            -l * l,
            -3.0 * l,
            4.0 * l * l,
        ]
        .map(|v| v / (30.0 * l));
        let mass = [
            156.0,
            22.0 * l,
            54.0,
            -13.0 * l,
            22.0 * l,
            4.0 * l * l,
            13.0 * l,
            -3.0 * l * l,
            54.0,
            13.0 * l,
            156.0,
            -22.0 * l,
            -13.0 * l,
            -3.0 * l * l,
            -22.0 * l,
            4.0 * l * l,
        ]
        .map(|v| v * RHO_A_KG_PER_M * l / 420.0);
        (stiffness, geometric, mass)
    }

    /// A pinned–pinned column of `ELEMENTS` elements, axial force
    /// `axial_force_n` (tension positive) in S. Freedoms (v, θ) per node with
    /// v = 0 removed at both ends: θ₀, (v₁, θ₁), …, θ_n.
    pub fn pinned_column(axial_force_n: f64) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        let full = 2 * (ELEMENTS + 1);
        let (mut k, mut s, mut m) = (
            DMatrix::zeros(full, full),
            DMatrix::zeros(full, full),
            DMatrix::zeros(full, full),
        );
        let (ke, se, me) = element(LENGTH_M / ELEMENTS as f64);
        for e in 0..ELEMENTS {
            for a in 0..4 {
                for b in 0..4 {
                    let (i, j) = (2 * e + a, 2 * e + b);
                    k[(i, j)] += ke[4 * a + b];
                    s[(i, j)] += se[4 * a + b] * axial_force_n;
                    m[(i, j)] += me[4 * a + b];
                }
            }
        }
        let kept: Vec<usize> = (0..full).filter(|&i| i != 0 && i != full - 2).collect();
        let reduce = |x: &DMatrix<f64>| {
            DMatrix::from_fn(kept.len(), kept.len(), |i, j| x[(kept[i], kept[j])])
        };
        (reduce(&k), reduce(&m), reduce(&s))
    }
}
