//! Cost of the exact kinematics (issue 10, "Speed"): microseconds per solved
//! travel point of a bump sweep by continuation (Newton with the analytic
//! 5×5 Jacobian from the neighbouring point), per point with the K&C outputs
//! and motion ratios, and per isolated solve from the design position (what
//! one animation frame costs when it starts from the design pose). Goal:
//! ≤ 5 µs per travel point (a Python `fsolve` solver takes about 2 400 µs).

use std::hint::black_box;
use std::time::Instant;
use wishbone::kinematics::curves;
use wishbone::kinematics::scene::context;
use wishbone::kinematics::solver::{Input, Linkage, State};
use wishbone::kinematics::sweep::sweep;
use wishbone::scene::{SceneKind, load};

fn per_point_us(reps: usize, points: usize, mut f: impl FnMut()) -> f64 {
    let start = Instant::now();
    for _ in 0..reps {
        f();
    }
    start.elapsed().as_secs_f64() * 1e6 / (reps * points) as f64
}

/// Prints the kinematics timings for the shipped wishbone scenes.
pub fn run() {
    println!("kinematics (exact 3-D linkage, Newton to 1e-12 m):");
    for file in ["scenes/thesis.toml", "scenes/passenger_car.toml"] {
        let scene = load(std::path::Path::new(file), &[]).unwrap();
        let SceneKind::DoubleWishbone(s) = &scene.kind else {
            unreachable!()
        };
        let link = Linkage::new(&s.corner);
        let travel: Vec<f64> = (-80..=80).map(|i| i as f64 * 1e-3).collect();
        let n = travel.len();
        let bump = |z| Input {
            travel_m: z,
            ..Input::default()
        };
        let reps = 400;
        let solve = per_point_us(reps, n, || {
            black_box(sweep(&link, black_box(&travel), bump).unwrap());
        });
        let ctx = context(s);
        let outputs = per_point_us(reps, n, || {
            black_box(curves::bump(&s.corner, &ctx, black_box(&travel)).unwrap());
        });
        let far = per_point_us(reps * 20, 1, || {
            black_box(
                link.solve(&bump(black_box(0.05)), &State::design())
                    .unwrap(),
            );
        });
        println!(
            "  {file:<28} bump sweep, {n} points of 1 mm: {solve:.2} µs per point solved, {outputs:.2} µs with outputs and motion ratios; one 50 mm solve from design {far:.2} µs"
        );
    }
}
