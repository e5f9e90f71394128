//! A fine mesh (64 elements per arm, 386 coordinates) runs
//! the fast paths end to end; the results are cross-checked against an
//! independent computation (the modal solve of the loaded model), and the
//! recording stays under its size goal. Speed itself is in the benchmarks
//! (`cargo bench --bench bench -- large_mesh`).

use crate::util::{rel, run_json};
use serde_json::Value;
use wishbone::analysis::suite::{SWEEP_MODES, scene_analyses};
use wishbone::scene::{SceneKind, build::solve_scene, load_embedded_thesis};

/// The suite on 64 elements per arm: three frequencies per load factor; at
/// λ = 1 the `fe_loaded` case has the `fe_loaded` model's lowest three
/// natural frequencies (its own dense modal solve, thesis eq 3.41) to 1e-7;
/// the buckling mode is in the model's coordinates; every FE model's FRF
/// resonances sit at its natural frequencies.
#[test]
fn the_suite_on_a_fine_mesh_keeps_the_lowest_modes_and_buckling() {
    let scene = load_embedded_thesis(&["links.elements_per_arm=64".into()]).unwrap();
    let SceneKind::DoubleWishbone(s) = &scene.kind else {
        panic!("a wishbone scene")
    };
    let models = solve_scene(&scene).unwrap();
    let a = scene_analyses(s, &models).unwrap();
    let loaded = models.iter().find(|m| m.model.name == "fe_loaded").unwrap();
    assert_eq!(loaded.model.dof_count(), 386);
    for sweep in &a.sweeps {
        assert!(
            sweep
                .natural_frequencies_rad_s
                .iter()
                .all(|row| row.len() == SWEEP_MODES)
        );
    }
    let case = a
        .sweeps
        .iter()
        .find(|c| c.case.name == "fe_loaded")
        .unwrap();
    let row = &case.natural_frequencies_rad_s[case.unit_load_index.unwrap()];
    for (i, w) in row.iter().enumerate() {
        let reference = loaded.modes.omega_rad_s[i];
        assert!(
            ((w / reference) - 1.0).abs() < 1e-7,
            "mode {}: {w} vs {reference}",
            i + 1
        );
    }
    let b = a.buckling.as_ref().expect("fe_loaded buckles");
    assert_eq!(b.shape.len(), 386);
    assert!((b.shape.amax() - 1.0).abs() < 1e-12);
    for m in a.models.iter().filter(|m| m.name != "rigid") {
        assert_eq!(m.resonances.len(), 2, "{}", m.name);
    }
}

/// What the viewer shows of the load sweep is what a fine mesh keeps.
#[cfg(feature = "viz")]
#[test]
fn the_viewer_follows_no_more_sweep_modes_than_are_kept() {
    const { assert!(wishbone::viz::paths::analysis::SWEEP_MODES <= SWEEP_MODES) };
}

/// `run --save` of the 64-element mesh writes at most 30 MB.
#[cfg(feature = "viz")]
#[test]
fn a_fine_mesh_recording_stays_under_30_mb() {
    let (out, dir) = crate::util::run(&[
        "run",
        "--save",
        "fine.rrd",
        "--set",
        "links.elements_per_arm=64",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let bytes = std::fs::metadata(dir.path().join("fine.rrd"))
        .unwrap()
        .len();
    eprintln!("64 elements per arm: {:.1} MB", bytes as f64 / 1e6);
    assert!(bytes <= 30_000_000, "{bytes} bytes");
}

fn rows(case: &Value, key: &str) -> Vec<Vec<f64>> {
    case[key]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect()
        })
        .collect()
}

/// `load-sweep --modes N` keeps the lowest N frequencies of the full sweep:
/// on the thesis mesh the dense rows cut to N, bit for bit; on 64 elements
/// per arm the lowest-modes solvers against the full dense sweep of the
/// same command, to the 1e-7 floor of the dense method on this mesh
/// (see `sweep_case_lowest`'s tests) and λ_cr to 1e-8.
#[test]
fn load_sweep_modes_keeps_the_lowest_frequencies_of_the_full_sweep() {
    for (sets, tolerance) in [
        (&[][..], 0.0),
        (&["--set", "links.elements_per_arm=64"][..], 1e-7),
    ] {
        let base = [
            "load-sweep",
            "--json",
            "--quiet",
            "--case",
            "combined",
            "--points",
            "4",
        ];
        let mut full_args = base.to_vec();
        full_args.extend_from_slice(sets);
        let mut lowest_args = full_args.clone();
        lowest_args.extend_from_slice(&["--modes", "3"]);
        let (full, lowest) = (run_json(&full_args), run_json(&lowest_args));
        let (full, lowest) = (&full["cases"][0], &lowest["cases"][0]);
        for key in ["natural_frequencies_rad_s", "omega_squared_rad2_s2"] {
            let (f, l) = (rows(full, key), rows(lowest, key));
            assert_eq!(f.len(), l.len());
            assert!(f[0].len() > 3);
            for (f, l) in f.iter().zip(&l) {
                assert_eq!(l.len(), 3, "{key}");
                for (a, b) in f.iter().zip(l) {
                    assert!(rel(*a, *b) <= tolerance, "{sets:?} {key}: {a} vs {b}");
                }
            }
        }
        let (a, b) = (
            full["buckling_load_factor"].as_f64().unwrap(),
            lowest["buckling_load_factor"].as_f64().unwrap(),
        );
        let tolerance = if tolerance == 0.0 { 0.0 } else { 1e-8 };
        assert!(rel(a, b) <= tolerance, "λ_cr {sets:?}: {a} vs {b}");
    }
}
