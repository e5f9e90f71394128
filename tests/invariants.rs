//! Invariants of the assembled models and their modes (symmetry, positive
//! mass, eigen-residuals, mass-normalisation, ordering) and the cross-model
//! check: stiff, massless arms turn the FE model into the rigid one.

use crate::util::{rel, scene_path};
use wishbone::model_id::ModelId;
use wishbone::scene::build::{SolvedModel, find, solve_scene};
use wishbone::scene::{load, load_embedded_thesis};

fn all_models() -> Vec<SolvedModel> {
    let mut models = solve_scene(&load_embedded_thesis(&[]).unwrap()).unwrap();
    for n in [1, 3, 8] {
        models.extend(
            solve_scene(&load_embedded_thesis(&[format!("links.elements_per_arm={n}")]).unwrap())
                .unwrap(),
        );
    }
    for f in ["cantilever", "simply_supported", "column"] {
        models.extend(
            solve_scene(&load(&scene_path(&format!("reference/{f}.toml")), &[]).unwrap()).unwrap(),
        );
    }
    models
}

#[test]
fn matrices_are_symmetric_and_mass_is_positive_definite() {
    for m in all_models() {
        let model = &m.model;
        for (what, mat) in [
            ("M", &model.mass),
            ("K", &model.elastic_stiffness),
            ("S", &model.geometric_stiffness),
        ] {
            let asym = (mat - mat.transpose()).abs().max();
            assert!(
                asym <= 1e-12 * mat.abs().max().max(1.0),
                "{}: {what} asymmetric by {asym}",
                model.name
            );
        }
        assert!(
            model.mass.clone().cholesky().is_some(),
            "{}: M not positive definite",
            model.name
        );
    }
}

#[test]
fn modes_solve_the_eigenproblem_are_mass_normalised_and_sorted() {
    for m in all_models() {
        let (mass, k) = (&m.model.mass, m.model.total_stiffness());
        let w = &m.modes.omega_rad_s;
        assert!(
            w.windows(2).all(|p| p[0] <= p[1]),
            "{}: unsorted",
            m.model.name
        );
        let phi = &m.modes.shapes;
        let gram = phi.transpose() * mass * phi;
        let identity = nalgebra::DMatrix::<f64>::identity(w.len(), w.len());
        assert!(
            (gram - identity).abs().max() < 1e-8,
            "{}: φᵀMφ ≠ I",
            m.model.name
        );
        for (i, wi) in w.iter().enumerate() {
            let p = m.modes.shape(i);
            let residual = (&k * &p - mass * &p * (wi * wi)).norm();
            // backward-error bound of a symmetric eigensolver
            let scale = (k.norm() + wi * wi * mass.norm()) * p.norm();
            assert!(
                residual <= 1e-12 * scale,
                "{} mode {i}: residual {residual} vs {scale}",
                m.model.name
            );
        }
    }
}

#[test]
fn thesis_fe_model_has_the_fourteen_freedoms_of_table_3_1() {
    // 16 freedoms of eq 3.35, less u₁ (fixed) and θ₇ (no mass, no stiffness).
    let models = solve_scene(&load_embedded_thesis(&[]).unwrap()).unwrap();
    let dofs = |id| find(&models, id).unwrap().model.dof_count();
    assert_eq!(dofs(ModelId::Fe), 14);
    assert_eq!(dofs(ModelId::FeLoaded), 14);
    assert_eq!(dofs(ModelId::Rigid), 2);
}

#[test]
fn fe_with_stiff_massless_arms_recovers_the_rigid_model() {
    // Massless arms are condensed statically; E × 10⁴ makes them rigid.
    let set = [
        "links.section.density_kg_m3=0".to_string(),
        "links.section.youngs_modulus_pa=2.1e15".to_string(),
    ];
    let models = solve_scene(&load_embedded_thesis(&set).unwrap()).unwrap();
    let rigid = find(&models, ModelId::Rigid).unwrap();
    let fe = find(&models, ModelId::Fe).unwrap();
    assert_eq!(
        fe.model.dof_count(),
        2,
        "only the body and wheel carry mass"
    );
    for i in 0..2 {
        let (a, b) = (fe.modes.omega_rad_s[i], rigid.modes.omega_rad_s[i]);
        assert!(rel(a, b) <= 1e-4, "mode {}: FE {a} vs rigid {b}", i + 1);
    }
}

#[test]
fn lumped_arm_mass_is_not_needed_consistent_mass_changes_little() {
    // The arms' own mass (2 × 1.88 kg) lowers the thesis frequencies a little:
    // FE ω₁ < rigid ω₁ (Section 4.5: "do not depend on the link flexibilities strongly").
    let models = solve_scene(&load_embedded_thesis(&[]).unwrap()).unwrap();
    let rigid = &find(&models, ModelId::Rigid).unwrap().modes.omega_rad_s;
    let fe = &find(&models, ModelId::Fe).unwrap().modes.omega_rad_s;
    assert!(fe[0] < rigid[0] && rel(fe[0], rigid[0]) < 0.01);
    assert!(fe[1] < rigid[1] && rel(fe[1], rigid[1]) < 0.02);
}

#[test]
fn more_elements_per_arm_converge() {
    let w = |n: usize| {
        solve_scene(&load_embedded_thesis(&[format!("links.elements_per_arm={n}")]).unwrap())
            .unwrap()[2]
            .modes
            .omega_rad_s[1]
    };
    let (w2, w4, w8, w32) = (w(2), w(4), w(8), w(32));
    // Cubic elements: the link bending converges fast; successive differences shrink.
    assert!((w4 - w8).abs() < (w2 - w4).abs());
    assert!(rel(w8, w32) < 1e-7, "{w8} vs {w32}");
}
