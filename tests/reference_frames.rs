//! The FE core against closed forms on the `scenes/reference/` frames:
//! Euler–Bernoulli bending frequencies and Euler buckling.

use crate::util::{rel, scene_path};
use std::f64::consts::PI;
use wishbone::scene::build::solve_scene;
use wishbone::scene::load;

const E: f64 = 2.1e11;
const I: f64 = 1.2e-7;
const RHO_A: f64 = 7830.0 * 6.0e-4;
const L: f64 = 2.0;

fn omega(beta_l: f64) -> f64 {
    beta_l * beta_l * (E * I / (RHO_A * L.powi(4))).sqrt()
}

/// The bending frequencies of a frame scene with `divisions` elements:
/// modes whose kinetic energy is mostly transverse (v).
fn bending_frequencies(scene: &str, divisions: usize, extra: &[String]) -> Vec<f64> {
    let mut set = vec![format!("elements.0.divisions={divisions}")];
    set.extend_from_slice(extra);
    let models = solve_scene(&load(&scene_path(scene), &set).unwrap()).unwrap();
    let m = &models[0];
    let axis = if scene.contains("column") { ".u" } else { ".v" };
    (0..m.modes.omega_rad_s.len())
        .filter(|&i| {
            let phi = m.modes.shape(i);
            let transverse: f64 = m
                .model
                .dof_labels
                .iter()
                .zip(phi.iter())
                .filter(|(l, _)| l.ends_with(axis))
                .map(|(_, v)| v * v)
                .sum();
            let axial: f64 = m
                .model
                .dof_labels
                .iter()
                .zip(phi.iter())
                .filter(|(l, _)| !l.ends_with(axis) && !l.contains(".rot"))
                .map(|(_, v)| v * v)
                .sum();
            transverse > axial
        })
        .map(|i| m.modes.omega_rad_s[i])
        .collect()
}

/// Errors at 4 and 8 elements; checks the h⁴ convergence of the cubic
/// Hermite element with consistent mass and returns the 8-element errors.
fn converges(scene: &str, beta_l: [f64; 3]) -> [f64; 3] {
    let error = |n| {
        let w = bending_frequencies(scene, n, &[]);
        [0, 1, 2].map(|k| rel(w[k], omega(beta_l[k])))
    };
    let (coarse, fine) = (error(4), error(8));
    for k in 0..3 {
        // Frequencies converge from above at order h⁴: halving h divides the error by ~16.
        let ratio = coarse[k] / fine[k];
        assert!(
            (10.0..=24.0).contains(&ratio),
            "{scene}: mode {} error ratio {ratio} (errors {} → {})",
            k + 1,
            coarse[k],
            fine[k]
        );
    }
    fine
}

#[test]
fn cantilever_converges_to_euler_bernoulli() {
    // β_nL for a clamped–free beam (e.g. Rao, Mechanical Vibrations, Table 8.4).
    let errors = converges(
        "reference/cantilever.toml",
        [1.875_104_07, 4.694_091_13, 7.854_757_44],
    );
    assert!(
        errors.iter().all(|e| *e <= 1e-3),
        "8-element errors {errors:?}"
    );
}

#[test]
fn simply_supported_beam_converges_to_euler_bernoulli() {
    let errors = converges("reference/simply_supported.toml", [PI, 2.0 * PI, 3.0 * PI]);
    // Modes 1–2 are within 0.1 % at 8 elements; mode 3 (2.7 elements per
    // half-wave) is 0.13 % — the element's own h⁴ error, checked above — and
    // within 0.1 % from 10 elements on.
    assert!(
        errors[0] <= 1e-3 && errors[1] <= 1e-3 && errors[2] <= 1.5e-3,
        "8-element errors {errors:?}"
    );
    let w10 = bending_frequencies("reference/simply_supported.toml", 10, &[]);
    assert!(rel(w10[2], omega(3.0 * PI)) <= 1e-3);
}

fn column_first_frequency(force_n: f64) -> Result<f64, wishbone::scene::SceneError> {
    let set = [format!("elements.0.axial_force_n={force_n}")];
    let models = solve_scene(&load(&scene_path("reference/column.toml"), &set)?)?;
    Ok(models[0].modes.omega_rad_s[0])
}

#[test]
fn pinned_column_frequency_falls_as_the_root_of_one_minus_p_over_p_cr() {
    let p_cr = PI * PI * E * I / (L * L);
    let w0 = column_first_frequency(0.0).unwrap();
    assert!(rel(w0, omega(PI)) < 1e-3);
    for fraction in [0.25, 0.5, 0.9] {
        let w = column_first_frequency(-fraction * p_cr).unwrap();
        assert!(
            rel(w, w0 * (1.0 - fraction).sqrt()) < 5e-3,
            "P = {fraction} P_cr: {w} vs {}",
            w0 * (1.0 - fraction).sqrt()
        );
    }
    // tension stiffens: ω = ω₀ √(1 + P/P_cr)
    assert!(
        rel(
            column_first_frequency(0.5 * p_cr).unwrap(),
            w0 * 1.5_f64.sqrt()
        ) < 5e-3
    );
}

#[test]
fn pinned_column_buckles_at_euler_load() {
    let p_cr = PI * PI * E * I / (L * L);
    // Find the FE buckling load by bisection on "is there a positive ω₁".
    let (mut stable, mut buckled) = (0.0, 2.0 * p_cr);
    for _ in 0..50 {
        let mid = 0.5 * (stable + buckled);
        match column_first_frequency(-mid) {
            Ok(_) => stable = mid,
            Err(_) => buckled = mid,
        }
    }
    assert!(
        rel(stable, p_cr) < 5e-3,
        "FE buckling load {stable} vs Euler {p_cr}"
    );
    let beyond = column_first_frequency(-1.1 * p_cr).unwrap_err();
    assert_eq!(beyond.key, "elements");
    assert!(beyond.problem.contains("axial_force_n"), "{beyond}");
    assert!(beyond.problem.contains("exceed buckling"), "{beyond}");
    assert!(beyond.file.ends_with("column.toml"));
}
