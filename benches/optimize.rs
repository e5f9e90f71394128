//! `wishbone optimize` on a 6-variable problem: the passenger-car corner
//! with six pivot coordinates moved off their design values, optimised back
//! toward six of its own design metrics (camber gain, bump steer,
//! roll-centre height, anti-dive, caster, kingpin inclination). Reports the
//! time to converge, the evaluations and the time per evaluation (one
//! validated variant scene and its exact kinematics).

use std::time::Instant;
use wishbone::optimize::objective::Request;
use wishbone::optimize::{Problem, Settings, optimize};

/// The problem: the perturbed scene, its own metrics as targets.
pub fn problem() -> Problem {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenes/passenger_car.toml"
    ))
    .unwrap();
    let scene = wishbone::scene::load::parse("passenger_car.toml", &text, &[]).unwrap();
    let wishbone::scene::SceneKind::DoubleWishbone(s) = &scene.kind else {
        panic!("a double wishbone scene")
    };
    let d = wishbone::kinematics::scene::design_metrics(s);
    let targets = [
        format!("camber_gain_deg_per_m={}", d.camber_gain_deg_per_m),
        format!("bump_steer_deg_per_m={}", d.bump_steer_deg_per_m),
        format!("roll_centre_height_m={}", d.roll_centre_height_m),
        format!("anti_dive_percent={}", d.anti_dive_percent),
        format!("caster_deg={}", d.caster_deg),
        format!("kingpin_deg={}", d.kingpin_deg),
    ];
    let sets: Vec<String> = [
        "hardpoints.uca_front_m.2=0.495",
        "hardpoints.uca_rear_m.2=0.492",
        "hardpoints.lca_front_m.2=0.150",
        "hardpoints.lca_rear_m.2=0.172",
        "hardpoints.tierod_inner_m.2=0.184",
        "hardpoints.uca_outer_m.0=-0.012",
    ]
    .map(String::from)
    .to_vec();
    let free: Vec<String> = [
        "hardpoints.uca_front_m.2=0.46:0.52",
        "hardpoints.uca_rear_m.2=0.47:0.53",
        "hardpoints.lca_front_m.2=0.13:0.18",
        "hardpoints.lca_rear_m.2=0.14:0.19",
        "hardpoints.tierod_inner_m.2=0.17:0.21",
        "hardpoints.uca_outer_m.0=-0.04:0.0",
    ]
    .map(String::from)
    .to_vec();
    Problem::new(&Request {
        file: "passenger_car.toml",
        text: &text,
        sets: &sets,
        targets: &targets,
        weights: &[],
        free: &free,
        links: &[],
    })
    .unwrap()
}

/// Times the optimisation (best of three runs).
pub fn run() {
    let p = problem();
    let mut best = f64::INFINITY;
    let mut outcome = None;
    for _ in 0..3 {
        let start = Instant::now();
        let o = optimize(
            &p,
            Settings {
                max_evaluations: 20_000,
            },
            &|_| {},
        )
        .unwrap();
        best = best.min(start.elapsed().as_secs_f64());
        outcome = Some(o);
    }
    let o = outcome.unwrap();
    let met = o.best.readings.iter().filter(|r| r.met).count();
    println!(
        "optimize: 6 free keys, 6 targets: {:.3} s to converge ({} evaluations, {:.0} µs each, {} rounds, {met}/6 met, cost {:.3e} → {:.3e})",
        best,
        o.evaluations,
        best * 1e6 / o.evaluations as f64,
        o.rounds,
        o.start.cost,
        o.best.cost
    );
}
