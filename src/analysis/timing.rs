//! Not a correctness test: run time of the analyses, for issue 6's "Speed"
//! note. Run with `cargo test --release --no-default-features --lib
//! analysis::timing -- --ignored --nocapture`.

use std::time::Instant;

use super::frequency_response::{frequency_response, log_grid};
use super::generalized_eigen::natural_frequencies_rad_s;
use super::iso2631::weighted_rms_m_per_s2;
use super::load_sweep::load_sweep;
use super::rayleigh_curve::rayleigh_curve;
use super::ride_comfort::{RoadClass, ride_comfort_of_model};
use super::speed_map::{SinusoidalRoad, speed_grid_km_h, speed_map};
use super::test_models::column::pinned_column;
use super::test_models::quarter_car_2dof;

fn time<T>(label: &str, f: impl FnOnce() -> T) -> T {
    let start = Instant::now();
    let out = f();
    eprintln!("{label}: {:.3} ms", start.elapsed().as_secs_f64() * 1e3);
    out
}

#[test]
#[ignore = "timing only"]
fn analyses_take_milliseconds() {
    let model = quarter_car_2dof();
    let w = natural_frequencies_rad_s(&model.elastic_stiffness, &model.mass).unwrap();
    let grid = log_grid(0.1, 100.0, 500).unwrap();
    time("2-DOF frequency response, 500 points", || {
        frequency_response(&model, &grid).unwrap()
    });
    let speeds = speed_grid_km_h(5.0, 200.0, 196).unwrap();
    let road = SinusoidalRoad {
        wavelength_m: 6.0,
        amplitude_m: 0.02,
    };
    time("2-DOF speed map, 196 speeds", || {
        speed_map(&model, road, &speeds, &w).unwrap()
    });
    time("Rayleigh curve, 500 points", || {
        rayleigh_curve(model.damping, &grid, &w)
    });
    let comfort_grid = log_grid(0.5, 80.0, 800).unwrap();
    time("2-DOF ride comfort, 800 points", || {
        ride_comfort_of_model(&model, RoadClass::C, 22.2, &comfort_grid).unwrap()
    });
    let (k, m, s) = pinned_column(-1000.0);
    time("16-DOF load sweep, 50 load factors + buckling", || {
        load_sweep(&k, &m, &s, 50, 0.0).unwrap()
    });
    let signal: Vec<f64> = (0..60_000).map(|i| (i as f64 * 0.01).sin()).collect();
    time("W_k time filter, 60 000 samples", || {
        weighted_rms_m_per_s2(&signal, 1000.0, 0.0).unwrap()
    });
}
