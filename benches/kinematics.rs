//! Cost of the exact kinematics: microseconds per solved
//! travel point of a bump sweep by continuation (Newton with the analytic
//! 5×5 Jacobian from the neighbouring point), per point with the K&C outputs
//! and motion ratios, and per isolated solve from the design position (what
//! one animation frame costs when it starts from the design pose). Goal:
//! ≤ 5 µs per travel point (a Python `fsolve` solver takes about 2 400 µs).
//! The pushrod corner (`scenes/pushrod.toml`) solves its rocker too, and
//! its time is printed against the direct-acting passenger car's.
//! [`animation`]: what each frame of the exact-kinematic 3-D animation costs.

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
    let mut solved = Vec::new();
    for file in [
        "scenes/thesis.toml",
        "scenes/passenger_car.toml",
        "scenes/pushrod.toml",
    ] {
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
        let load = s.quarter_car.body_mass_kg * s.vehicle.gravity_m_s2;
        let chain = per_point_us(reps, n, || {
            black_box(wishbone::kinematics::actuation::along(
                &link,
                black_box(&travel),
                bump,
                load,
            ));
        });
        println!(
            "  {file:<28} bump sweep, {n} points of 1 mm: {solve:.2} µs per point solved, {outputs:.2} µs with outputs and motion ratios, {chain:.2} µs with the actuation chain ({}); one 50 mm solve from design {far:.2} µs",
            s.corner.actuation_name()
        );
        solved.push(solve);
    }
    println!(
        "  pushrod and rocker against direct actuation (passenger car): {:.2}× per solved pose",
        solved[2] / solved[1]
    );
}

/// The per-frame cost the exact-kinematic 3-D animation adds: for each
/// thesis model's 80 km/h response at the viewer's 50 frames/s, the linkage
/// followed from the previous frame plus the moving geometry the viewer
/// logs (arms about their pivot axes, FE bending, upright motion, tie rod,
/// spring ends), against the planar drawn state it replaced; and the CPU
/// renderer's full part list of one frame.
pub fn animation() {
    use wishbone::drawing::exact_rig::exact_lines;
    use wishbone::drawing::{ExactAnimation, drawn_state, exact_parts, exact_rig};
    use wishbone::dynamics::{Observer, Sample, simulate};
    use wishbone::scene::build::{road_input, solve_scene};

    struct Frames(Vec<nalgebra::DVector<f64>>, f64);
    impl Observer for Frames {
        fn observe(&mut self, s: &Sample) -> std::ops::ControlFlow<()> {
            if s.t_s >= self.1 - 1e-9 {
                self.0.push(s.q.clone());
                self.1 += 0.02;
            }
            std::ops::ControlFlow::Continue(())
        }
    }
    let scene = wishbone::scene::load::load_embedded_thesis(&[]).unwrap();
    let models = solve_scene(&scene).unwrap();
    let SceneKind::DoubleWishbone(s) = &scene.kind else {
        unreachable!()
    };
    let rig = exact_rig(s);
    let spec = s.simulation.spec();
    println!("3-D animation per frame (thesis, 80 km/h response at 50 frames/s):");
    for m in &models {
        let mut f = Frames(Vec::new(), 0.0);
        simulate(&m.model, &road_input(&s.road, 80.0), &spec, &mut f).unwrap();
        let n = f.0.len();
        let reps = 40;
        let mag = s.view.magnification;
        let exact = per_point_us(reps, n, || {
            let mut anim = ExactAnimation::new(&rig, m, "bench");
            for q in &f.0 {
                let st = anim.state(black_box(q), 1.0, mag, String::new);
                black_box(exact_lines(&rig, &st));
            }
        });
        let solve_only = per_point_us(reps, n, || {
            let mut follower = rig.follower();
            let out = m.model.outputs.as_ref().unwrap();
            for q in &f.0 {
                black_box(follower.follow(black_box(q[out.wheel_dof] - q[out.body_dof])));
            }
        });
        let planar = per_point_us(reps, n, || {
            for q in &f.0 {
                black_box(drawn_state(m, black_box(q), 1.0, mag));
            }
        });
        let cpu = per_point_us(reps, n, || {
            let mut anim = ExactAnimation::new(&rig, m, "bench");
            for q in &f.0 {
                let st = anim.state(black_box(q), 1.0, mag, String::new);
                black_box(exact_parts(&rig, &st, Some(0.0)));
            }
        });
        println!(
            "  {:>9}: {n} frames; linkage followed {solve_only:.2} µs, + drawn state and moving geometry {exact:.2} µs per frame (the planar drawn state it replaced {planar:.2} µs); animate's full part list {cpu:.2} µs",
            m.model.name
        );
    }
}
