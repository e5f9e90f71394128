//! Cost of the time-response integrators (issue 3, "Benchmark"): microseconds
//! per output step of each integrator on the thesis rigid 2-DOF model and on
//! a stiff 14-DOF chain (state eigenvalues near −3.6·10⁷ 1/s, like the FE
//! model's axial link modes), and the one-time setup (modal decomposition and
//! matrix exponentials of the exact method, factorisation of Newmark).
//!
//! Run with `cargo bench --no-default-features --bench bench`.

use std::hint::black_box;
use std::time::Instant;
use wishbone::dynamics::exact::ExactDiscretisation;
use wishbone::dynamics::newmark::Newmark;
use wishbone::dynamics::observer::Discard;
use wishbone::dynamics::reference_models::{stiff_chain, thesis_rigid_2dof};
use wishbone::dynamics::system::LinearSystem;
use wishbone::dynamics::{simulate, IntegratorKind, RoadInput, RoadProfile, SimulationSpec};
use wishbone::model::Model;

fn setup_us(model: &Model, h_s: f64) -> (f64, f64) {
    let reps = 200;
    let start = Instant::now();
    for _ in 0..reps {
        let sys = LinearSystem::new(model).unwrap();
        black_box(ExactDiscretisation::new(&sys, model.damping.a1_per_s, model.damping.a2_s, h_s).unwrap());
    }
    let exact = start.elapsed().as_secs_f64() * 1e6 / reps as f64;
    let start = Instant::now();
    for _ in 0..reps {
        let sys = LinearSystem::new(model).unwrap();
        black_box(Newmark::new(&sys, h_s).unwrap());
    }
    (exact, start.elapsed().as_secs_f64() * 1e6 / reps as f64)
}

fn per_step_us(model: &Model, road: &RoadInput, integrator: IntegratorKind, duration_s: f64, output_hz: f64) -> String {
    let spec = SimulationSpec { duration_s, output_hz, integrator, rtol: 1e-6, atol: 1e-9, max_steps: 100_000_000, initial: None };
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

fn main() {
    let road = RoadInput::from_kmh(RoadProfile::Sine { wavelength_m: 6.0, amplitude_m: 0.02 }, 80.0);
    let rigid = thesis_rigid_2dof();
    let stiff = stiff_chain(12);
    println!("one-time setup (step 1 ms):");
    for m in [&rigid, &stiff] {
        let (exact, newmark) = setup_us(m, 1e-3);
        println!("  {:>18}: exact (modal decomposition + expm per mode) {exact:.1} µs, newmark (factorisation) {newmark:.1} µs", m.name);
    }
    println!("per output step (1 kHz output, V = 80 km/h sine, rk45 rtol 1e-6 atol 1e-9):");
    for kind in [IntegratorKind::Exact, IntegratorKind::Newmark, IntegratorKind::Rk45] {
        println!("  {}", per_step_us(&rigid, &road, kind, 10.0, 1000.0));
    }
    for kind in [IntegratorKind::Exact, IntegratorKind::Newmark] {
        println!("  {}", per_step_us(&stiff, &road, kind, 10.0, 1000.0));
    }
    // rk45 is stability-limited on the stiff chain (h ≈ 1e-7 s): a short window.
    println!("  {}", per_step_us(&stiff, &road, IntegratorKind::Rk45, 0.02, 1000.0));
}
