//! Cost of the time-response integrators: microseconds
//! per output step of each integrator on the thesis rigid 2-DOF model and on
//! a stiff 14-DOF chain (state eigenvalues near −3.6·10⁷ 1/s, like the FE
//! model's axial link modes) and on the thesis FE model `fe` (14 DOFs), and the one-time setup (modal decomposition and
//! matrix exponentials of the exact method, factorisation of Newmark).
//!
//! The second part times the full analysis set (what `wishbone run` shows) on the thesis
//! scene (frequency response, Rayleigh curve, speed map, load sweeps of every
//! load case, ride comfort), which should take milliseconds.
//!
//! The third part times the exact 3-D kinematics (`kinematics.rs`)
//! and the per-frame cost of the exact-kinematic 3-D animation,
//! then `wishbone figures` (SVG and PNG of a few figures, then all of them)
//! and `wishbone animate` (frames rendered, and with GIF encoding).
//! The nonlinear part times the nonlinear path on the passenger-car
//! starter scene (damper, stops, unilateral tyre) over a 100 mm bump with
//! lift-off: event-locating rk45 on the rigid model, Newmark–Newton on `fe`.
//!
//! The first part times what `wishbone run` computes for
//! the thesis scene with 64 elements per arm (386 coordinates), each fast
//! path against the dense method it replaces, measured in the same run:
//! modal superposition against the complex LU per frequency, the lowest
//! modes by subspace iteration against the dense eigenproblem per load
//! factor, the batched exact integrator against the step-by-step loop.
//!
//! The multibody part (`multibody.rs`) times the multibody corner's static
//! solve, linearisation and a simulated second over a bump.
//!
//! Run with `cargo bench --no-default-features --bench bench`
//! (`-- large_mesh` for the first part alone, `-- sweeps` for the design
//! studies alone, `-- multibody` for the multibody part).

mod kinematics;
mod multibody;

use nalgebra::DVector;
use std::hint::black_box;
use std::time::Instant;
use wishbone::dynamics::exact::ExactDiscretisation;
use wishbone::dynamics::newmark::Newmark;
use wishbone::dynamics::observer::Discard;
use wishbone::dynamics::reference_models::{stiff_chain, thesis_rigid_2dof};
use wishbone::dynamics::system::LinearSystem;
use wishbone::dynamics::{IntegratorKind, RoadInput, RoadProfile, SimulationSpec, simulate};
use wishbone::model::Model;
use wishbone::model_id::ModelId;

fn setup_us(model: &Model, h_s: f64) -> (f64, f64) {
    let reps = 200;
    let start = Instant::now();
    for _ in 0..reps {
        let sys = LinearSystem::new(model).unwrap();
        black_box(
            ExactDiscretisation::new(&sys, model.damping.a1_per_s, model.damping.a2_s, h_s)
                .unwrap(),
        );
    }
    let exact = start.elapsed().as_secs_f64() * 1e6 / reps as f64;
    let start = Instant::now();
    for _ in 0..reps {
        let sys = LinearSystem::new(model).unwrap();
        black_box(Newmark::new(&sys, h_s).unwrap());
    }
    (exact, start.elapsed().as_secs_f64() * 1e6 / reps as f64)
}

fn per_step_us(
    model: &Model,
    road: &RoadInput,
    integrator: IntegratorKind,
    duration_s: f64,
    output_hz: f64,
) -> String {
    let spec = SimulationSpec {
        duration_s,
        output_hz,
        integrator,
        rtol: 1e-6,
        atol: 1e-9,
        max_steps: 100_000_000,
        initial: None,
    };
    let start = Instant::now();
    let stats = simulate(model, road, &spec, &mut Discard).unwrap();
    let us = start.elapsed().as_secs_f64() * 1e6 / stats.output_steps as f64;
    format!(
        "{:>8} {:>18} {:>9.3} µs/output step  ({} outputs over {duration_s} s at {output_hz} Hz, {} steps, {} rhs evaluations)",
        integrator.as_str(),
        model.name,
        us,
        stats.output_steps,
        stats.integrator_steps,
        stats.rhs_evaluations
    )
}

/// Mean wall time of `f` over `reps` runs, ms.
fn mean_ms<T>(reps: usize, mut f: impl FnMut() -> T) -> f64 {
    let start = Instant::now();
    for _ in 0..reps {
        black_box(f());
    }
    start.elapsed().as_secs_f64() * 1e3 / reps as f64
}

fn analyses() {
    use wishbone::analysis::frequency_response::{frequency_response, log_grid};
    use wishbone::analysis::link_load_cases::{wishbone_load_cases, wishbone_unit_load_model};
    use wishbone::analysis::load_sweep::{SweepSettings, sweep_case};
    use wishbone::analysis::rayleigh_curve::rayleigh_curve;
    use wishbone::analysis::ride_comfort::{RoadClass, ride_comfort_of_model};
    use wishbone::analysis::speed_map::{SinusoidalRoad, speed_grid_km_h, speed_map};
    use wishbone::scene::{SceneKind, build::solve_scene, load::load_embedded_thesis};
    let scene = load_embedded_thesis(&[]).unwrap();
    let SceneKind::DoubleWishbone(s) = &scene.kind else {
        unreachable!("the thesis scene is a double wishbone")
    };
    let reps = 20;
    let solve = mean_ms(reps, || solve_scene(&scene).unwrap());
    let models = solve_scene(&scene).unwrap();
    let grid = log_grid(0.1, 100.0, 400).unwrap();
    let omega: Vec<f64> = grid
        .iter()
        .map(|f| 2.0 * std::f64::consts::PI * f)
        .collect();
    let speeds = speed_grid_km_h(5.0, 200.0, 196).unwrap();
    let road = SinusoidalRoad {
        wavelength_m: 6.0,
        amplitude_m: 0.02,
    };
    let comfort_grid = log_grid(0.5, 80.0, 800).unwrap();
    println!("analyses of the thesis scene (3 models; mean of {reps} runs):");
    println!("  {:<58} {solve:>8.3} ms", "solve_scene (3 models, modes)");
    let mut total = solve;
    for m in &models {
        let n = &m.model.name;
        let frf = mean_ms(reps, || frequency_response(&m.model, &grid).unwrap());
        let curve = mean_ms(reps, || {
            rayleigh_curve(m.model.damping, &omega, &m.modes.omega_rad_s)
        });
        let map = mean_ms(reps, || {
            speed_map(&m.model, road, &speeds, &m.modes.omega_rad_s).unwrap()
        });
        let comfort = mean_ms(reps, || {
            ride_comfort_of_model(&m.model, RoadClass::C, 80.0 / 3.6, &comfort_grid).unwrap()
        });
        println!(
            "  {:<58} {frf:>8.3} ms",
            format!("{n}: frequency response, 400 points")
        );
        println!(
            "  {:<58} {curve:>8.3} ms",
            format!("{n}: Rayleigh curve, 400 points")
        );
        println!(
            "  {:<58} {map:>8.3} ms",
            format!("{n}: speed map, 196 speeds")
        );
        println!(
            "  {:<58} {comfort:>8.3} ms",
            format!("{n}: ride comfort, 800 points")
        );
        total += frf + curve + map + comfort;
    }
    let cases = wishbone_load_cases(s);
    let settings = SweepSettings {
        points: 50,
        stable_max_load_factor: 10.0,
    };
    let sweep = mean_ms(reps, || {
        let unit = wishbone_unit_load_model(s).unwrap();
        cases
            .iter()
            .map(|c| sweep_case(&unit, c, settings).unwrap())
            .collect::<Vec<_>>()
    });
    println!(
        "  {:<58} {sweep:>8.3} ms",
        format!(
            "fe: load sweeps, {} cases × 51 load factors + buckling",
            cases.len()
        )
    );
    total += sweep;
    println!("  {:<58} {total:>8.3} ms", "all of the above");
}

/// Peak resident memory of this process so far, MiB (Linux `VmHWM`).
fn peak_rss_mib() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
        })
        .map_or(f64::NAN, |kib| kib / 1024.0)
}

/// CPU time of this process so far (user + system), s, from `/proc/self/stat`
/// (clock ticks of 1/100 s).
fn cpu_s() -> f64 {
    std::fs::read_to_string("/proc/self/stat")
        .ok()
        .and_then(|s| {
            let after = s.rsplit_once(')')?.1;
            let f: Vec<&str> = after.split_whitespace().collect();
            Some((f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?) / 100.0)
        })
        .unwrap_or(f64::NAN)
}

/// Design-study throughput: variants per second of
/// `wishbone::sweep` on 1 and 2 threads for the modes + frequency-response
/// metrics (`modes,ride`) and for every group, rows streamed to a CSV file;
/// then a ten times longer sweep, whose peak memory must stay where it was.
fn sweeps() {
    use wishbone::sweep::design::Design;
    use wishbone::sweep::output::SweepWriter;
    use wishbone::sweep::plan::{Plan, SweepRequest};
    use wishbone::sweep::spec::parse_axis;
    let dir = tempfile::tempdir().unwrap();
    let plan = |metrics: Option<&str>, samples: usize, comfort_points: usize| {
        let axes = [
            "quarter_car.spring_rate_n_per_m=1.5e5:6e5",
            "damping.a1_per_s=0.5:8",
            "quarter_car.body_mass_kg=600:900",
        ]
        .iter()
        .map(|a| parse_axis(a, true).unwrap())
        .collect();
        Plan::new(&SweepRequest {
            file: "<thesis>".into(),
            text: wishbone::scene::THESIS_SCENE.into(),
            sets: vec![],
            design: Design::lhs(axes, samples, 1).unwrap(),
            metrics: metrics.map(|m| m.split(',').map(str::to_string).collect()),
            class: None,
            pareto: vec![],
            comfort_points,
            provenance: None,
        })
        .unwrap()
    };
    let time = |p: &Plan, threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let out = dir.path().join("bench.csv");
        let mut w = SweepWriter::create(Some(&out), &p.header).unwrap();
        let (start, cpu) = (Instant::now(), cpu_s());
        p.run(0..p.header.variants, &pool, |r| w.push(r), |_| {})
            .unwrap();
        w.commit().unwrap();
        let n = p.header.variants as f64;
        (n / start.elapsed().as_secs_f64(), n / (cpu_s() - cpu))
    };
    // On a machine shared with other jobs the wall-clock speed-up says little;
    // variants per CPU-second show what the threads cost (equal: no overhead).
    let line = |label: &str, p: &Plan| {
        let ((one, one_cpu), (two, two_cpu)) = (time(p, 1), time(p, 2));
        println!(
            "  {label:<44} 1 thread {one:>7.0}/s, 2 threads {two:>7.0}/s (speed-up {:.2}); per CPU-second {one_cpu:.0} and {two_cpu:.0}",
            two / one
        );
    };
    println!("design study (wishbone sweep), variants/s, Latin hypercube over 3 keys:");
    for (label, metrics, n) in [
        (
            "modes of all models + FRF (modes,ride)",
            Some("modes,ride"),
            4000,
        ),
        ("every group (modes,ride,comfort,buckling)", None, 400),
    ] {
        line(
            label,
            &plan(metrics, n, wishbone::analysis::suite::COMFORT_POINTS),
        );
    }
    line(
        "every group, comfort grid of 100 points",
        &plan(None, 1000, 100),
    );
    let before = peak_rss_mib();
    let p = plan(
        Some("modes,ride"),
        40_000,
        wishbone::analysis::suite::COMFORT_POINTS,
    );
    let (rate, _) = time(&p, 2);
    println!(
        "  40 000 variants (modes,ride) at {rate:.0}/s: peak memory {before:.1} MiB before, {:.1} MiB after",
        peak_rss_mib()
    );
}

/// Milliseconds per call of `f`, best of `reps`.
fn best_ms(reps: usize, mut f: impl FnMut()) -> f64 {
    (0..reps)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64() * 1e3
        })
        .fold(f64::INFINITY, f64::min)
}

/// The static figures (plotters) and animation frames (tiny-skia)
/// of the thesis scene, without the viewer.
fn presentation() {
    use wishbone::animate::{Settings, Subject, render};
    use wishbone::figures::output::{png, svg};
    use wishbone::figures::{DEFAULT_SIZE, Inputs, content, names};
    let scene = wishbone::scene::load::load_embedded_thesis(&[]).unwrap();
    let wishbone::scene::SceneKind::DoubleWishbone(s) = &scene.kind else {
        panic!("the thesis scene is a double wishbone")
    };
    let models = wishbone::scene::build::solve_scene(&scene).unwrap();
    let a = wishbone::analysis::suite::scene_analyses(s, &models).unwrap();
    let inputs = Inputs {
        scene: s,
        models: &models,
        analyses: &a,
        bump_travel_m: None,
    };
    println!("figures, 1600×900 (best of 5):");
    for name in ["bode", "mode_sheet", "comfort", "displacements_fe_80kmh"] {
        let c = content(name, &inputs).unwrap();
        let t_svg = best_ms(5, || {
            black_box(svg(&c, &inputs, DEFAULT_SIZE).unwrap());
        });
        let t_png = best_ms(5, || {
            black_box(png(&c, &inputs, DEFAULT_SIZE).unwrap());
        });
        println!("  {name:>24}: SVG {t_svg:.1} ms, PNG {t_png:.1} ms");
    }
    let all = names(&inputs);
    let t_all = best_ms(2, || {
        for n in &all {
            let c = content(n, &inputs).unwrap();
            black_box(svg(&c, &inputs, DEFAULT_SIZE).unwrap());
        }
    });
    println!(
        "  all {} figures as SVG (time responses simulated): {t_all:.0} ms",
        all.len()
    );
    println!("animate, 800×450, 30 frames (best of 3):");
    for (label, subject) in [
        (
            "mode fe:1",
            Subject::Mode {
                model: "fe".into(),
                number: 1,
            },
        ),
        (
            "response rigid:80 (1 s)",
            Subject::Response {
                model: "rigid".into(),
                speed_kmh: 80.0,
            },
        ),
    ] {
        for view in [wishbone::drawing::View::Front, wishbone::drawing::View::Iso] {
            let set = Settings {
                fps: 30.0,
                size: (800, 450),
                cycles: 1.0,
                view,
            };
            let mut short = s.as_ref().clone();
            short.simulation.duration_s = 29.0 / 30.0;
            let mut frames = 0;
            let t = best_ms(3, || {
                frames = render(&short, &models, &subject, &set, &mut |f| {
                    black_box(f);
                    Ok(())
                })
                .unwrap();
            });
            let mut gif_bytes = 0;
            let t_gif = best_ms(1, || {
                let mut gif = gif::Encoder::new(Vec::new(), 800, 450, &[]).unwrap();
                render(&short, &models, &subject, &set, &mut |f| {
                    gif.write_frame(&gif::Frame::from_rgb_speed(800, 450, f, 10))?;
                    Ok(())
                })
                .unwrap();
                gif_bytes = gif.into_inner().unwrap().len();
            });
            println!(
                "  {label:>24} {view:?}: {:.2} ms/frame rendered ({frames} frames), {:.1} ms/frame with GIF encoding ({} kB)",
                t / frames as f64,
                t_gif / frames as f64,
                gif_bytes / 1000
            );
        }
    }
}

fn main() {
    // `cargo bench --bench bench -- sweeps`: the design-study throughput alone
    // (the figures docs/design-studies.md sizes cluster studies with).
    if std::env::args().any(|a| a == "sweeps") {
        sweeps();
        return;
    }
    // `cargo bench --bench bench -- multibody` runs the multibody part only.
    if std::env::args().any(|a| a == "multibody") {
        multibody::run();
        return;
    }
    large_mesh();
    // `cargo bench --bench bench -- large_mesh` runs the part above only.
    if std::env::args().any(|a| a == "large_mesh") {
        return;
    }
    kinematics::run();
    kinematics::animation();
    multibody::run();
    presentation();
    sweeps();
    analyses();
    let road = RoadInput::from_kmh(
        RoadProfile::Sine {
            wavelength_m: 6.0,
            amplitude_m: 0.02,
        },
        80.0,
    );
    let rigid = thesis_rigid_2dof();
    let stiff = stiff_chain(12);
    let scene = wishbone::scene::load::load_embedded_thesis(&[]).unwrap();
    let models = wishbone::scene::build::solve_scene(&scene).unwrap();
    let fe = wishbone::scene::build::find(&models, ModelId::Fe)
        .unwrap()
        .model
        .clone();
    println!("one-time setup (step 1 ms):");
    for m in [&rigid, &stiff, &fe] {
        let (exact, newmark) = setup_us(m, 1e-3);
        println!(
            "  {:>18}: exact (modal decomposition + expm per mode) {exact:.1} µs, newmark (factorisation) {newmark:.1} µs",
            m.name
        );
    }
    println!("per output step (1 kHz output, V = 80 km/h sine, rk45 rtol 1e-6 atol 1e-9):");
    for kind in [
        IntegratorKind::Exact,
        IntegratorKind::Newmark,
        IntegratorKind::Rk45,
    ] {
        println!("  {}", per_step_us(&rigid, &road, kind, 10.0, 1000.0));
    }
    for m in [&stiff, &fe] {
        for kind in [IntegratorKind::Exact, IntegratorKind::Newmark] {
            println!("  {}", per_step_us(m, &road, kind, 10.0, 1000.0));
        }
        // rk45 is stability-limited here (h ≈ 1e-7 s): a short window.
        println!(
            "  {}",
            per_step_us(m, &road, IntegratorKind::Rk45, 0.02, 1000.0)
        );
    }
    nonlinear();
}

/// The nonlinear path on the starter scene over a 100 mm bump at 40 km/h.
fn nonlinear() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/starter/passenger_car.toml");
    let scene = wishbone::scene::load(&path, &["road.height_m=0.1".into()]).unwrap();
    let wishbone::scene::SceneKind::DoubleWishbone(s) = &scene.kind else {
        unreachable!()
    };
    let road = RoadInput::from_kmh(s.road.clone(), 40.0);
    println!(
        "nonlinear path (starter scene, 100 mm bump at 40 km/h, lift-off and stops, 1 kHz output):"
    );
    for m in wishbone::scene::build::solve_scene(&scene).unwrap() {
        if m.id == Some(ModelId::FeLoaded) {
            continue;
        }
        let kind = if m.id == Some(ModelId::Rigid) {
            IntegratorKind::Rk45
        } else {
            IntegratorKind::Newmark
        };
        println!("  {}", per_step_us(&m.model, &road, kind, 3.0, 1000.0));
    }
}

/// The analyses and simulations of `wishbone run` on the
/// thesis scene with 64 elements per arm, old (dense) and new per unit of
/// work, and the whole pipeline without the viewer.
fn large_mesh() {
    use wishbone::analysis::frequency_response::log_grid;
    use wishbone::analysis::link_load_cases::{wishbone_load_cases, wishbone_unit_load_model};
    use wishbone::analysis::load_sweep::{SweepSettings, sweep_case};
    use wishbone::analysis::load_sweep_lowest::sweep_case_lowest;
    use wishbone::analysis::modal_frf::ResponseSolver;
    use wishbone::analysis::suite::{SWEEP, SWEEP_MODES, scene_analyses};
    use wishbone::dynamics::exact::ExactDiscretisation;
    use wishbone::scene::{SceneKind, build::solve_scene, load::load_embedded_thesis};
    let scene = load_embedded_thesis(&["links.elements_per_arm=64".into()]).unwrap();
    let SceneKind::DoubleWishbone(s) = &scene.kind else {
        unreachable!("the thesis scene is a double wishbone")
    };
    let solve = best_ms(3, || drop(solve_scene(&scene).unwrap()));
    let models = solve_scene(&scene).unwrap();
    let fe = &models[2];
    println!(
        "thesis scene, 64 elements per arm ({} coordinates), old (dense) against new, one run:",
        fe.model.dof_count()
    );
    println!(
        "  {:<58} {solve:>9.1} ms",
        "solve_scene (3 models, all modes)"
    );
    let line = |what: &str, old: f64, new: f64| {
        println!(
            "  {what:<58} {old:>9.3} ms old {new:>9.3} ms new  ×{:.0}",
            old / new
        );
    };
    // Per frequency point: the dense LU on 20 points, the modal sum on 800
    // (its one-time check of the decomposition timed apart).
    let grid = log_grid(0.5, 80.0, 800).unwrap();
    let dense = ResponseSolver::dense(&fe.model);
    let old = best_ms(2, || drop(dense.frequency_response(&grid[..20]).unwrap())) / 20.0;
    let setup = best_ms(3, || drop(ResponseSolver::with_modes(&fe.model, &fe.modes)));
    let modal = ResponseSolver::with_modes(&fe.model, &fe.modes);
    assert!(modal.is_modal());
    let new = best_ms(3, || drop(modal.frequency_response(&grid).unwrap())) / 800.0;
    line("fe_loaded: frequency response, per frequency", old, new);
    println!(
        "  {:<58} {setup:>9.1} ms",
        "fe_loaded: modal check of the decomposition (once per model)"
    );
    // Per load factor of the fe_loaded case.
    let unit = wishbone_unit_load_model(s).unwrap();
    let case = wishbone_load_cases(s)
        .into_iter()
        .find(|c| c.name == "fe_loaded")
        .unwrap();
    let few = SweepSettings { points: 4, ..SWEEP };
    let old = best_ms(1, || drop(sweep_case(&unit, &case, few).unwrap())) / 5.0;
    let new = best_ms(3, || {
        drop(sweep_case_lowest(&unit, &case, SWEEP, SWEEP_MODES).unwrap())
    }) / (SWEEP.points + 1) as f64;
    line(
        "fe_loaded case: load sweep, per load factor (+ buckling)",
        old,
        new,
    );
    // One second of the exact integrator's output at 1 kHz.
    let road = RoadInput::from_kmh(
        RoadProfile::Sine {
            wavelength_m: 6.0,
            amplitude_m: 0.02,
        },
        80.0,
    );
    let sys = LinearSystem::new(&fe.model).unwrap();
    let exact =
        ExactDiscretisation::new(&sys, fe.model.damping.a1_per_s, fe.model.damping.a2_s, 1e-3)
            .unwrap();
    let n = fe.model.dof_count();
    let old = best_ms(3, || {
        let mut z = exact.modal_state(&DVector::zeros(n), &DVector::zeros(n));
        let mut work = [DVector::zeros(n), DVector::zeros(n), DVector::zeros(n)];
        let (mut q, mut qd, mut qdd) = (DVector::zeros(n), DVector::zeros(n), DVector::zeros(n));
        let mut u = 0.0;
        for k in 1..=1000 {
            let u1 = road.height_at(k as f64 * 1e-3);
            exact.step(&mut z, u, u1);
            u = u1;
            exact.physical(&z, u, &mut q, &mut qd, &mut qdd, &mut work);
            black_box(&q);
        }
    });
    let spec = SimulationSpec {
        duration_s: 1.0,
        ..SimulationSpec::default()
    };
    let with_setup = best_ms(3, || {
        simulate(&fe.model, &road, &spec, &mut Discard).unwrap();
    });
    let setup = best_ms(3, || {
        let sys = LinearSystem::new(&fe.model).unwrap();
        drop(
            ExactDiscretisation::new(&sys, fe.model.damping.a1_per_s, fe.model.damping.a2_s, 1e-3)
                .unwrap(),
        )
    });
    line(
        "fe_loaded: exact integrator, 1 s at 1 kHz (setup apart)",
        old,
        with_setup - setup,
    );
    println!(
        "  {:<58} {setup:>9.1} ms",
        "fe_loaded: exact integrator setup (modes, step maps)"
    );
    let analyses = best_ms(2, || drop(scene_analyses(s, &models).unwrap()));
    println!(
        "  {:<58} {analyses:>9.1} ms",
        "scene_analyses (all of `run`'s analyses, new)"
    );
    let all = best_ms(2, || {
        let models = solve_scene(&scene).unwrap();
        drop(scene_analyses(s, &models).unwrap());
        for &v in &s.speeds_kmh {
            let road = wishbone::scene::build::road_input(&s.road, v);
            for m in &models {
                simulate(&m.model, &road, &SimulationSpec::default(), &mut Discard).unwrap();
            }
        }
    });
    println!(
        "  {:<58} {all:>9.1} ms",
        "the whole pipeline of `run` without the viewer (new)"
    );
}
