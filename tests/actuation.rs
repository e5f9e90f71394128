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
        assert_eq!(model.dof_count(), 2, "{id:?}: only body and wheel carry mass");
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
        ([l[o.body_dof], l[o.wheel_dof]], [p[o.body_dof], p[o.wheel_dof]])
    };
    let (lr, pr) = line(rigid);
    for id in [ModelId::Fe, ModelId::FeLoaded] {
        let (lf, pf) = line(&find(&models, id).unwrap().model);
        for k in 0..2 {
            assert!((lf[k] - lr[k]).abs() < 1e-6 * lr[k].abs(), "{scene} {id:?}: damper line {lf:?} vs {lr:?}");
            assert!((pf[k] - pr[k]).abs() < 1e-6 * pr[k].abs(), "{scene} {id:?}: probe {pf:?} vs {pr:?}");
        }
    }
}

#[test]
fn the_fe_models_stops_and_damper_see_the_rigid_models_travel() {
    assert_fe_lines_are_the_rigid_ones("passenger_car.toml", &inclined_direct());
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
