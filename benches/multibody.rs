//! Cost of the multibody corner (`src/multibody/`, docs/multibody.md) on
//! the passenger-car scene's hardpoints and quarter car (default parts:
//! slender-rod arms from `links.section`, the wheel as a disc): the static
//! solve (Newton with the joint forces), the linearisation with its modes,
//! and a simulated second over a 50 mm, 50 ms cosine bump at 1 kHz output
//! (Dormand–Prince rtol 1e-9, the exact linkage at every evaluation, joint
//! forces per sample). Issue 18's target: a 2 s bump event ≥ 50× faster
//! than Exudyn with Python force callbacks (about 4 s), i.e. ≤ 80 ms.

use std::hint::black_box;
use std::time::Instant;
use wishbone::multibody::linear::linearise;
use wishbone::multibody::simulate::{SimSettings, simulate};
use wishbone::multibody::{Multibody, MultibodyParams, RoadPoint, static_equilibrium};
use wishbone::scene::{SceneKind, load};

fn mean_ms(reps: usize, mut f: impl FnMut()) -> f64 {
    let start = Instant::now();
    for _ in 0..reps {
        f();
    }
    start.elapsed().as_secs_f64() * 1e3 / reps as f64
}

/// Prints the multibody timings.
pub fn run() {
    let scene = load(std::path::Path::new("scenes/passenger_car.toml"), &[]).unwrap();
    let SceneKind::DoubleWishbone(s) = &scene.kind else {
        unreachable!()
    };
    let q = &s.quarter_car;
    let mut params = MultibodyParams::with_defaults(
        &s.corner,
        q.body_mass_kg,
        q.wheel_mass_kg,
        s.section.density_kg_m3 * s.section.area_m2,
        q.spring_rate_n_per_m,
        q.tire_rate_n_per_m,
        s.vehicle.gravity_m_s2,
    );
    params.damper = wishbone::dynamics::damper::DamperLaw::Linear(2500.0);
    let model = Multibody::new(&params).unwrap();
    println!("multibody corner (passenger car, minimal coordinates, exact linkage):");
    let statics = mean_ms(200, || {
        black_box(static_equilibrium(&model).unwrap());
    });
    let eq = static_equilibrium(&model).unwrap();
    let modes = mean_ms(2000, || {
        black_box(linearise(&model, &eq).modes());
    });
    let hz: Vec<String> = linearise(&model, &eq)
        .modes()
        .iter()
        .map(|m| format!("{:.3} Hz ζ {:.3}", m.natural_hz, m.damping_ratio))
        .collect();
    println!(
        "  static solve with joint forces: {statics:.3} ms; linearisation + modes: {modes:.4} ms ({})",
        hz.join(", ")
    );
    let road = |t: f64| {
        let (t0, d, h) = (0.1, 0.05, 0.05);
        if (t0..t0 + d).contains(&t) {
            let w = 2.0 * std::f64::consts::PI / d;
            RoadPoint {
                height_m: 0.5 * h * (1.0 - (w * (t - t0)).cos()),
                rate_m_per_s: 0.5 * h * w * (w * (t - t0)).sin(),
            }
        } else {
            RoadPoint::default()
        }
    };
    for duration_s in [1.0, 2.0] {
        let settings = SimSettings {
            duration_s,
            ..SimSettings::default()
        };
        let mut stats = None;
        let ms = mean_ms(10, || {
            stats = Some(simulate(&model, &road, &settings).unwrap().stats);
        });
        let st = stats.unwrap();
        println!(
            "  {duration_s} s over a 50 mm bump (1 kHz output): {ms:.1} ms ({} steps, {} rejected, {} evaluations)",
            st.accepted_steps, st.rejected_steps, st.rhs_evaluations
        );
    }
}
