//! The spring and damper's actuation (issue 19 §1): the FE models' damper
//! and stops carry the motion-ratio correction the spring gets, so in the
//! rigid-link limit (stiff, massless arms) the FE models' frequency response
//! is the rigid model's, for an inclined spring and damper.

use crate::util::scene_path;
use wishbone::analysis::frequency_response::{frequency_response, log_grid};
use wishbone::model_id::ModelId;
use wishbone::scene::build::{find, solve_scene};
use wishbone::scene::load;

/// Stiff, massless arms: the arms condense away (no mass) and their
/// bending and axial rates (EI/L³ ~ 1e10 N/m, EA/L ~ 4e11 N/m) are 1e5
/// times the spring's and more, so the FE models are the rigid one to
/// about 4e-7 (measured). Softer arms bend (E / 6: 1.7e-6, the error
/// falling as 1/E); stiffer ones lose digits in the static condensation,
/// K_bb − K_ba·K_aa⁻¹·K_ab of terms 1e7 times the result (E × 5: 1.2e-6).
pub(crate) const RIGID_ARMS: [&str; 4] = [
    "links.section.density_kg_m3=0",
    "links.section.youngs_modulus_pa=1.2e13",
    "links.section.second_moment_m4=5e-5",
    "links.section.area_m2=1e-2",
];

/// The largest relative difference, over the frequency grid and every
/// channel, of each FE model's response from the rigid model's (each point
/// relative to the channel's peak, so that an antiresonance does not count
/// a rounding error as a large relative one).
pub(crate) fn fe_rigid_frf_difference(scene: &str, set: &[String]) -> f64 {
    let models = rigid_arm_models(scene, set);
    let grid = log_grid(0.3, 40.0, 120).unwrap();
    let rigid = frequency_response(&find(&models, ModelId::Rigid).unwrap().model, &grid).unwrap();
    let mut worst: f64 = 0.0;
    for id in [ModelId::Fe, ModelId::FeLoaded] {
        let model = &find(&models, id).unwrap().model;
        assert_eq!(
            model.dof_count(),
            2,
            "{id:?}: only body and wheel carry mass"
        );
        let fe = frequency_response(model, &grid).unwrap();
        for (a, b) in fe.channels.iter().zip(&rigid.channels) {
            assert_eq!(a.name, b.name);
            let peak = b.values.iter().map(|v| v.norm()).fold(0.0, f64::max);
            for (x, y) in a.values.iter().zip(&b.values) {
                worst = worst.max((x - y).norm() / peak);
            }
        }
    }
    worst
}

/// The models of `scene` with `set` and [`RIGID_ARMS`], the link loads zero.
fn rigid_arm_models(scene: &str, set: &[String]) -> Vec<wishbone::scene::build::SolvedModel> {
    let mut all: Vec<String> = RIGID_ARMS.iter().map(|s| s.to_string()).collect();
    all.extend_from_slice(set);
    // `fe_loaded` without link loads: an axial load is a pendulum stiffness
    // P/L even on a rigid link, which the rigid model does not have
    let text = std::fs::read_to_string(scene_path(scene)).unwrap();
    let at = text.find("[link_loads]").unwrap();
    let end = text[at..].find("\n\n").map_or(text.len(), |e| at + e);
    let text = format!(
        "{}[link_loads]\nsource = \"explicit\"\nupper_n = 0.0\nlower_n = 0.0{}",
        &text[..at],
        &text[end..]
    );
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join(scene);
    std::fs::write(&file, text).unwrap();
    solve_scene(&load(&file, &all).unwrap()).unwrap()
}

/// The stops act on the damper's line, as the damper does: with rigid arms
/// each FE model's line (over body and wheel) is the rigid model's
/// MR_d·(wheel − body), and its suspension probe the spring's MR_s·(wheel − body).
fn assert_fe_lines_are_the_rigid_ones(scene: &str, set: &[String]) {
    let mut set = set.to_vec();
    set.extend([
        "stops.bump_travel_m=0.02".to_string(),
        "stops.rebound_travel_m=0.02".to_string(),
        "stops.bump_rate_n_per_m=1e5".to_string(),
        "stops.rebound_rate_n_per_m=1e5".to_string(),
    ]);
    let models = rigid_arm_models(scene, &set);
    let rigid = &find(&models, ModelId::Rigid).unwrap().model;
    let line = |m: &wishbone::model::Model| {
        let o = m.outputs.as_ref().unwrap();
        let l = &m.suspension.as_ref().unwrap().line;
        let p = &o.suspension_deflection.weights;
        (
            [l[o.body_dof], l[o.wheel_dof]],
            [p[o.body_dof], p[o.wheel_dof]],
        )
    };
    let (lr, pr) = line(rigid);
    for id in [ModelId::Fe, ModelId::FeLoaded] {
        let (lf, pf) = line(&find(&models, id).unwrap().model);
        for k in 0..2 {
            assert!(
                (lf[k] - lr[k]).abs() < 1e-6 * lr[k].abs(),
                "{scene} {id:?}: damper line {lf:?} vs {lr:?}"
            );
            assert!(
                (pf[k] - pr[k]).abs() < 1e-6 * pr[k].abs(),
                "{scene} {id:?}: probe {pf:?} vs {pr:?}"
            );
        }
    }
}

#[test]
fn the_fe_models_stops_and_damper_see_the_rigid_models_travel() {
    assert_fe_lines_are_the_rigid_ones("passenger_car.toml", &inclined_direct());
    assert_fe_lines_are_the_rigid_ones("pushrod.toml", &pushrod_with_own_damper());
}

/// An inclined spring and a damper inclined another way, on the lower arm,
/// with a linear damper sized for ξ = 0.3 (the scene's `damping.ratio`): the motion ratios differ from the seat's front-view
/// fraction, so an uncorrected FE damper line would be far off.
fn inclined_direct() -> Vec<String> {
    [
        "hardpoints.spring_upper_m=[0.0, 0.45, 0.62]",
        "hardpoints.damper_lower_m=[-0.03, 0.66, 0.15]",
        "hardpoints.damper_upper_m=[-0.05, 0.50, 0.66]",
        "damping.model=\"damper\"",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

#[test]
fn fe_with_rigid_arms_has_the_rigid_frf_for_an_inclined_spring_and_damper() {
    let d = fe_rigid_frf_difference("passenger_car.toml", &inclined_direct());
    assert!(d <= 1e-6, "FE vs rigid FRF differ by {d:e}");
}

/// The shipped pushrod corner with the damper on its own line: its rocker
/// end 10 mm off the spring's on the rocker, its body end lower, so that
/// the damper's motion ratio is not the spring's.
fn pushrod_with_own_damper() -> Vec<String> {
    [
        "hardpoints.damper_lower_m=[0.0, 0.250, 0.560]",
        "hardpoints.damper_upper_m=[0.0, 0.060, 0.540]",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

#[test]
fn fe_with_rigid_arms_has_the_rigid_frf_for_a_pushrod_and_rocker() {
    let d = fe_rigid_frf_difference("pushrod.toml", &pushrod_with_own_damper());
    assert!(d <= 1e-6, "FE vs rigid FRF differ by {d:e}");
}

/// The rod on the upright (the FE spring at the ball joint) and a pullrod
/// to the upper arm.
#[test]
fn fe_with_rigid_arms_has_the_rigid_frf_for_a_rod_on_the_upright_and_a_pullrod() {
    let mut upright = pushrod_with_own_damper();
    upright.extend([
        "hardpoints.pushrod_on=\"upright\"".to_string(),
        "hardpoints.pushrod_outer_m=[0.010, 0.555, 0.150]".to_string(),
    ]);
    let d = fe_rigid_frf_difference("pushrod.toml", &upright);
    assert!(
        d <= 1e-6,
        "rod on the upright: FE vs rigid FRF differ by {d:e}"
    );
    // a pullrod from the upper arm down to a rocker low on the bulkhead
    let pullrod: Vec<String> = [
        "hardpoints.actuation=\"pullrod\"",
        "hardpoints.pushrod_on=\"upper_arm\"",
        "hardpoints.pushrod_outer_m=[-0.005, 0.510, 0.375]",
        "hardpoints.pushrod_inner_m=[0.0, 0.300, 0.080]",
        "hardpoints.rocker_pivot_m=[0.0, 0.260, 0.100]",
        "hardpoints.rocker_axis_m=[0.05, 0.260, 0.100]",
        "hardpoints.spring_lower_m=[0.0, 0.260, 0.035]",
        "hardpoints.spring_upper_m=[0.0, 0.460, 0.030]",
        "hardpoints.damper_lower_m=[0.0, 0.250, 0.040]",
        "hardpoints.damper_upper_m=[0.0, 0.460, 0.055]",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let d = fe_rigid_frf_difference("pushrod.toml", &pullrod);
    assert!(d <= 1e-6, "pullrod: FE vs rigid FRF differ by {d:e}");
}

/// `kinematics --json` on the shipped pushrod corner: the actuation block's
/// progression is the change of the printed bump arrays over the design
/// value, the design block's rates follow the installation ratio (k·MR²),
/// and the direct corners' block has no rod or rocker.
#[test]
fn kinematics_json_reports_the_actuation_chain() {
    let path = scene_path("pushrod.toml");
    let j = crate::util::run_json(&[
        "kinematics",
        path.to_str().unwrap(),
        "--bump-mm",
        "-30:30",
        "--points",
        "7",
        "--json",
    ]);
    let a = &j["actuation"];
    assert_eq!(a["actuation"], "pushrod");
    assert_eq!(a["pushrod_on"], "lower_arm");
    let bump = &a["bump"];
    let col = |k: &str| -> Vec<f64> {
        bump[k]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    let mr = col("spring_motion_ratio");
    let design_mr = a["design"]["spring_motion_ratio"].as_f64().unwrap();
    assert_eq!(mr[3], design_mr, "the middle point is the design");
    let progression = a["spring_motion_ratio_progression_percent"]
        .as_f64()
        .unwrap();
    assert!((progression - 100.0 * (mr[6] - mr[0]) / design_mr).abs() < 1e-9);
    // the same MR as the quarter car's (the design block, from the scene's validation)
    let d = &j["design"];
    assert_eq!(d["spring_motion_ratio"].as_f64().unwrap(), design_mr);
    let k = d["spring_rate_n_per_m"].as_f64().unwrap();
    let wheel = d["wheel_rate_n_per_m"].as_f64().unwrap();
    assert!((wheel - k * design_mr * design_mr).abs() < 1e-9 * wheel);
    for key in [
        "pushrod_ratio",
        "rocker_ratio",
        "rocker_angle_deg",
        "pushrod_force_n",
        "rocker_pivot_force_n",
    ] {
        let v = col(key);
        assert!(v.iter().all(|x| x.is_finite()), "{key}: {v:?}");
    }
    // a plausible FS rocker: installation ratio near 1, the rod's below
    assert!((0.7..1.3).contains(&design_mr), "{design_mr}");
    let direct = crate::util::run_json(&[
        "kinematics",
        scene_path("passenger_car.toml").to_str().unwrap(),
        "--points",
        "5",
        "--json",
    ]);
    assert_eq!(direct["actuation"]["actuation"], "direct");
    assert!(direct["actuation"]["design"]["pushrod_ratio"].is_null());
    assert!(direct["actuation"]["bump"]["rocker_ratio"][0].is_null());
}

/// Every analysis command runs on the shipped pushrod scene.
#[test]
fn every_command_runs_on_the_pushrod_scene() {
    let path = scene_path("pushrod.toml");
    let p = path.to_str().unwrap();
    for args in [
        vec!["modes", p, "--json"],
        vec!["loads", p, "--json"],
        vec!["frf", p, "--json"],
        vec!["simulate", p, "--json"],
        vec!["kinematics", p],
        vec!["kinematics", p, "--csv", "k.csv"],
        vec![
            "speed-map",
            p,
            "--wavelength-m",
            "5",
            "--amplitude-m",
            "0.01",
            "--json",
        ],
        vec!["load-sweep", p, "--json"],
        vec!["comfort", p, "--json"],
    ] {
        let (out, _dir) = crate::util::run(&args);
        assert!(
            out.status.success(),
            "wishbone {args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

/// The multibody model carries direct actuation only: asked for by name on
/// a rocker scene it is refused naming `hardpoints.actuation`; a rocker
/// scene with a `[multibody]` table is refused at `multibody`.
#[test]
fn the_multibody_model_refuses_a_rocker() {
    let path = scene_path("pushrod.toml");
    let (out, _dir) = crate::util::run(&["modes", path.to_str().unwrap(), "--model", "multibody"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("hardpoints.actuation") && err.contains("direct actuation only"),
        "{err}"
    );
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("pushrod_mb.toml");
    let text = std::fs::read_to_string(&path).unwrap() + "\n[multibody]\nbody_mass_kg = 57.0\n";
    std::fs::write(&scene, text).unwrap();
    let e = load(&scene, &[]).unwrap_err();
    assert_eq!(e.key, "multibody", "{e}");
    assert!(e.problem.contains("direct actuation only"), "{e}");
}

/// A rocker with a 12 mm arm to the rod goes over centre within 20 mm of
/// wheel travel: `kinematics` keeps what it reached, names the rod and
/// rocker as the reason and exits 3 (partial results).
#[test]
fn a_rocker_over_centre_stops_the_kinematics_sweep_naming_it() {
    let path = scene_path("pushrod.toml");
    let (out, _dir) = crate::util::run(&[
        "kinematics",
        path.to_str().unwrap(),
        "--set",
        "hardpoints.pushrod_inner_m=[0.0, 0.2698, 0.5069]",
        "--bump-mm",
        "-20:60",
        "--json",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{err}");
    assert!(
        err.contains("--bump-mm") && err.contains("the pushrod and rocker: the"),
        "{err}"
    );
}
