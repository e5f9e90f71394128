//! The multibody corner's linearisation ([`super::linear`], docs/multibody.md
//! §7, eqs 25–28) as a [`crate::model::Model`], so that the frequency-domain
//! analyses every other model goes through (`frf`, `speed-map`, `comfort`,
//! the sweep's metric groups; thesis eq 3.40) take it as they are
//! (docs/multibody.md §10).
//!
//! The linearisation's coordinates are q = (z_b, s), the body's heave and
//! the wheel centre's travel relative to it. The quarter-car outputs want
//! the wheel centre's own vertical displacement z_w = z_b + s, so the model
//! is written in x = (z_b, z_w), q = T x with T = [[1, 0], [−1, 1]]:
//!
//! ```text
//! M_x = Tᵀ M T,   C_x = Tᵀ C T,   K_x = Tᵀ K T,   r_x = Tᵀ k_u = (0, k_t),
//! ```
//!
//! a congruence, so the frequencies and the response are those of the
//! linearisation itself. C_x splits into its two physical parts: the
//! damper's c·ℓℓᵀ on its line ℓ = L_d′·(1, −1) (ℓ·x = −L_d′·s, the damper's
//! compression) and the tyre's c_t on z_w; the suspension deflection is the
//! spring's compression −L_s′·s, as in the rigid model (MR·(v₃ − v₁)).
//! [`check_congruence`] confirms that this split rebuilds Tᵀ C T.

use super::linear::Linearised;
use super::statics::StaticEquilibrium;
use crate::dynamics::damper::DamperLaw;
use crate::dynamics::nonlinear::elements::SuspensionElements;
use crate::model::{Model, ModelKind, Probe, QuarterCarOutputs, Rayleigh};
use nalgebra::{DMatrix, DVector, Matrix2};

/// The model's name, as the other models' `rigid`, `fe`, `fe_loaded`.
pub const NAME: &str = "multibody";

/// The coordinates' labels: the body's heave, the wheel centre's vertical displacement.
pub const LABELS: [&str; 2] = ["body.z", "wheel.z"];

/// x = (z_b, z_w) → q = (z_b, s).
fn transform() -> Matrix2<f64> {
    Matrix2::new(1.0, 0.0, -1.0, 1.0)
}

fn dense(a: &Matrix2<f64>) -> DMatrix<f64> {
    DMatrix::from_fn(2, 2, |i, j| a[(i, j)])
}

/// The linear model of `lin`, the linearisation of `model` at `eq`.
pub fn quarter_car_model(
    model: &super::Multibody,
    eq: &StaticEquilibrium,
    lin: &Linearised,
) -> Model {
    let t = transform();
    let congruent = |a: &Matrix2<f64>| dense(&(t.transpose() * a * t));
    let k_t = lin.road_stiffness_n_per_m[1];
    let c_t = lin.road_damping_n_s_per_m[1];
    let c_d = model.params.damper.linear_coefficient();
    let (spring_rate, damper_rate) = (eq.motion.spring.rate, eq.motion.damper.rate);
    let line = DVector::from_vec(vec![damper_rate, -damper_rate]);
    let suspension = (c_d != 0.0).then(|| {
        Box::new(SuspensionElements {
            line,
            damper: Some(DamperLaw::Linear(c_d)),
            stops: None,
            contact: None,
        })
    });
    Model {
        name: NAME.into(),
        kind: ModelKind::Multibody,
        dof_labels: LABELS.map(String::from).to_vec(),
        mass: congruent(&lin.mass),
        elastic_stiffness: congruent(&lin.stiffness),
        geometric_stiffness: DMatrix::zeros(2, 2),
        // Tᵀ k_u: (k_t − k_t, k_t)
        road_input_n_per_m: DVector::from_vec(vec![lin.road_stiffness_n_per_m[0] - k_t, k_t]),
        damping: Rayleigh::NONE,
        outputs: Some(QuarterCarOutputs {
            body_dof: 0,
            wheel_dof: 1,
            suspension_deflection: Probe {
                name: "spring".into(),
                weights: DVector::from_vec(vec![spring_rate, -spring_rate]),
            },
            tire_stiffness_n_per_m: k_t,
            tire_static_load_n: None,
            tire_damping_n_s_per_m: c_t,
            link_axial_force_n: Vec::new(),
        }),
        suspension,
    }
}

/// The largest entry of |C_x − Tᵀ C T| relative to the largest of Tᵀ C T
/// (0 when both vanish): how well the damper-plus-tyre split of
/// [`quarter_car_model`] rebuilds the linearisation's damping.
pub fn check_congruence(m: &Model, lin: &Linearised) -> f64 {
    let t = transform();
    let want = dense(&(t.transpose() * lin.damping * t));
    let scale = want.amax();
    let diff = (m.damping_matrix() - &want).amax();
    if scale == 0.0 { diff } else { diff / scale }
}
