//! The logging layer alone, into `RecordingStreamBuilder::memory()`.

use wishbone::dynamics::{RoadInput, RoadProfile, SimulationSpec, simulate};
use wishbone::scene::build::solve_scene;
use wishbone::scene::{SceneKind, load_embedded_thesis};
use wishbone::vehicle::report::load_report;
use wishbone::viz::{RerunObserver, log_setup};

#[test]
fn the_thesis_scene_logs_into_memory_at_the_frame_rate() {
    let scene = load_embedded_thesis(&[]).unwrap();
    let SceneKind::DoubleWishbone(s) = &scene.kind else {
        panic!("wishbone scene")
    };
    let models = solve_scene(&scene).unwrap();
    let loads = load_report(&s.vehicle, &s.joints, &s.speeds_kmh);
    let (rec, storage) = rerun::RecordingStreamBuilder::new("wishbone_test")
        .memory()
        .unwrap();
    log_setup(&rec, &scene.title, s, &models, &loads).unwrap();
    let setup_messages = storage.take().len();
    assert!(
        setup_messages > 50,
        "setup logged only {setup_messages} messages"
    );
    let road = RoadInput::from_kmh(
        RoadProfile::Sine {
            wavelength_m: 6.0,
            amplitude_m: 0.02,
        },
        80.0,
    );
    let spec = SimulationSpec {
        duration_s: 0.5,
        output_hz: 200.0,
        ..SimulationSpec::default()
    };
    for (i, m) in models.iter().enumerate() {
        for live in [false, true] {
            let mut obs = RerunObserver::new(&rec, s, m, i, 80.0, &road, live);
            simulate(&m.model, &road, &spec, &mut obs).unwrap();
            // 0.5 s of 3-D frames at view.frame_hz = 50 Hz
            assert_eq!(obs.finish().unwrap(), 26, "model {}", m.model.name);
        }
    }
    rec.flush_blocking().unwrap();
    assert!(!storage.take().is_empty());
}
