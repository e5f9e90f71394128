//! Hand-built reference systems for tests and benchmarks, independent of the
//! crate's model builders: the thesis' rigid 2-DOF quarter car (eqs 3.31–3.33,
//! Table 4.4 data, the a₁, a₂ of the Section 4.2.2 time responses), a stiff
//! 14-DOF variant, and the closed-form steady-state frequency response.
//!
//! The data come from the embedded thesis scene (`scenes/thesis.toml`), the
//! one place they are written; only the matrices are built here by hand.

use crate::model::{Model, ModelKind, Probe, QuarterCarOutputs, Rayleigh};
use crate::rigid::QuarterCar;
use crate::scene::{SceneKind, load_embedded_thesis};
use nalgebra::{DMatrix, DVector};

/// The thesis' quarter-car data (Table 4.4) and the Rayleigh coefficients of
/// its time responses (Section 4.2), as the embedded thesis scene gives them.
pub fn thesis_data() -> (QuarterCar, Rayleigh) {
    let scene = load_embedded_thesis(&[]).expect("the embedded thesis scene loads");
    let SceneKind::DoubleWishbone(s) = scene.kind else {
        unreachable!("the thesis scene is a double wishbone")
    };
    let damping = s
        .damping
        .explicit
        .expect("the thesis scene gives a₁ and a₂ explicitly");
    (s.quarter_car, damping)
}

/// The thesis rigid model: M = diag(m_c, m_t), K = [[k/4, −k/4], [−k/4,
/// k/4 + k_t]] (spring at the lower arm's middle), r = [0, k_t]; body dof 0,
/// wheel dof 1.
pub fn thesis_rigid_2dof() -> Model {
    let (qc, damping) = thesis_data();
    let k4 = qc.spring_rate_n_per_m / 4.0;
    let kt = qc.tire_rate_n_per_m;
    Model {
        name: "rigid".into(),
        kind: ModelKind::Rigid,
        dof_labels: vec!["body".into(), "wheel".into()],
        mass: DMatrix::from_diagonal(&DVector::from_vec(vec![qc.body_mass_kg, qc.wheel_mass_kg])),
        elastic_stiffness: DMatrix::from_row_slice(2, 2, &[k4, -k4, -k4, k4 + kt]),
        geometric_stiffness: DMatrix::zeros(2, 2),
        road_input_n_per_m: DVector::from_vec(vec![0.0, kt]),
        damping,
        suspension: None,
        outputs: Some(QuarterCarOutputs {
            body_dof: 0,
            wheel_dof: 1,
            suspension_deflection: Probe {
                name: "spring".into(),
                weights: DVector::from_vec(vec![-0.5, 0.5]),
            },
            tire_stiffness_n_per_m: kt,
            tire_static_load_n: None,
            tire_damping_n_s_per_m: 0.0,
            link_axial_force_n: vec![],
        }),
    }
}

/// Mass of each stub mass of [`stiff_chain`], kg.
pub const STUB_MASS_KG: f64 = 0.5;
/// Stiffness of each stub spring of [`stiff_chain`], N/m.
pub const STUB_SPRING_N_PER_M: f64 = 1e9;

/// The 2-DOF model with a chain of `stub_count` masses of 0.5 kg joined by
/// 10⁹ N/m springs hanging off the wheel: a stand-in for the FE model's stiff
/// axial link modes (ω² up to ≈ 8·10⁹ 1/s², so a₂ω² ≈ −3.6·10⁷ 1/s state
/// eigenvalues). `stub_count = 12` gives 14 DOFs.
pub fn stiff_chain(stub_count: usize) -> Model {
    let base = thesis_rigid_2dof();
    let n = 2 + stub_count;
    let mut m = DMatrix::zeros(n, n);
    let mut k = DMatrix::zeros(n, n);
    m.view_mut((0, 0), (2, 2)).copy_from(&base.mass);
    k.view_mut((0, 0), (2, 2))
        .copy_from(&base.elastic_stiffness);
    for i in 2..n {
        m[(i, i)] = STUB_MASS_KG;
        let j = if i == 2 { 1 } else { i - 1 };
        let ka = STUB_SPRING_N_PER_M;
        k[(i, i)] += ka;
        k[(j, j)] += ka;
        k[(i, j)] -= ka;
        k[(j, i)] -= ka;
    }
    let mut r = DVector::zeros(n);
    r[1] = base.road_input_n_per_m[1];
    let mut outputs = base.outputs.clone().unwrap();
    outputs.suspension_deflection.weights =
        DVector::from_fn(n, |i, _| [-0.5, 0.5].get(i).copied().unwrap_or(0.0));
    if stub_count > 0 {
        let mut w = DVector::zeros(n);
        w[2] = -STUB_SPRING_N_PER_M;
        w[1] = STUB_SPRING_N_PER_M;
        outputs.link_axial_force_n = vec![Probe {
            name: "stub".into(),
            weights: w,
        }];
    }
    Model {
        name: format!("stiff_chain_{n}dof"),
        kind: ModelKind::Frame,
        dof_labels: (0..n)
            .map(|i| {
                ["body".to_string(), "wheel".to_string()]
                    .get(i)
                    .cloned()
                    .unwrap_or_else(|| format!("stub{}", i - 1))
            })
            .collect(),
        mass: m,
        geometric_stiffness: DMatrix::zeros(n, n),
        elastic_stiffness: k,
        road_input_n_per_m: r,
        damping: base.damping,
        suspension: None,
        outputs: Some(outputs),
    }
}

/// Closed-form steady state under y_g = Y·sin ωt: q(t) = Im(X e^{iωt})·Y,
/// with X solving (K + S − ω²M + iωC) X = r. Returns (Re X, Im X) per unit Y.
pub fn frequency_response(model: &Model, omega_rad_s: f64) -> (DVector<f64>, DVector<f64>) {
    let n = model.dof_count();
    let d = model.total_stiffness() - &model.mass * omega_rad_s.powi(2);
    let wc = model.damping_matrix() * omega_rad_s;
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, 0), (n, n)).copy_from(&d);
    a.view_mut((0, n), (n, n)).copy_from(&(-&wc));
    a.view_mut((n, 0), (n, n)).copy_from(&wc);
    a.view_mut((n, n), (n, n)).copy_from(&d);
    let mut b = DVector::zeros(2 * n);
    b.rows_mut(0, n).copy_from(&model.road_input_n_per_m);
    let x = a.lu().solve(&b).expect("dynamic stiffness is singular");
    (x.rows(0, n).into_owned(), x.rows(n, n).into_owned())
}
