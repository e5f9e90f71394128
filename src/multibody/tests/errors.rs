//! Bad input: each error names its parameter and the constraint it breaks;
//! a free length that leaves no equilibrium says how far the search got.

use super::{car_params, progressive};
use crate::dynamics::damper::{DamperBranch, DamperLaw};
use crate::multibody::error::ParamsError;
use crate::multibody::model::Multibody;
use crate::multibody::params::Inertia;
use crate::multibody::spring::SpringLaw;
use crate::multibody::statics::static_equilibrium;

fn error_of(edit: impl Fn(&mut crate::multibody::params::MultibodyParams)) -> ParamsError {
    let mut p = car_params();
    edit(&mut p);
    Multibody::new(&p).expect_err("bad input must be rejected")
}

#[test]
fn negative_masses_and_rates_are_rejected_with_their_key() {
    let e = error_of(|p| p.lower_arm.mass_kg = -1.0);
    assert_eq!(e.field(), "lower_arm.mass_kg");
    assert!(e.to_string().contains("negative mass"), "{e}");
    assert_eq!(
        error_of(|p| p.upright.mass_kg = 0.0).field(),
        "upright.mass_kg"
    );
    assert_eq!(
        error_of(|p| p.body_mass_kg = f64::NAN).field(),
        "body_mass_kg"
    );
    assert_eq!(
        error_of(|p| p.tire_rate_n_per_m = 0.0).field(),
        "tire_rate_n_per_m"
    );
    assert_eq!(
        error_of(|p| p.damper = DamperLaw::Linear(-5.0)).field(),
        "damper.rate_n_s_per_m"
    );
    assert_eq!(error_of(|p| p.gravity_m_s2 = -9.81).field(), "gravity_m_s2");
    assert_eq!(
        error_of(|p| p.spring.law = SpringLaw::Linear { rate_n_per_m: -1.0 }).field(),
        "spring.rate_n_per_m"
    );
    assert_eq!(
        error_of(|p| p.spring.free_length_m = Some(0.0)).field(),
        "spring.free_length_m"
    );
    // a massless part with inertia
    let e = error_of(|p| {
        p.upper_arm.mass_kg = 0.0;
    });
    assert!(
        matches!(e, ParamsError::Inertia { .. }) && e.field() == "upper_arm.inertia_kg_m2",
        "{e}"
    );
}

#[test]
fn non_physical_inertia_tensors_are_rejected() {
    // not positive definite: a negative moment
    let e = error_of(|p| {
        p.upright.inertia_kg_m2 = Inertia::from_components([1.0, -0.1, 1.0, 0.0, 0.0, 0.0])
    });
    assert_eq!(e.field(), "upright.inertia_kg_m2");
    assert!(e.to_string().contains("positive definite"), "{e}");
    // positive diagonal, but a product of inertia too large: Ixy² > Ixx·Iyy
    let e = error_of(|p| {
        p.lower_arm.inertia_kg_m2 = Inertia::from_components([0.1, 0.1, 0.2, 0.15, 0.0, 0.0])
    });
    assert!(e.to_string().contains("positive definite"), "{e}");
    // positive definite but Izz > Ixx + Iyy: no body has it
    let e = error_of(|p| {
        p.upright.inertia_kg_m2 = Inertia::from_components([0.5, 0.6, 1.2, 0.0, 0.0, 0.0])
    });
    assert_eq!(e.field(), "upright.inertia_kg_m2");
    assert!(e.to_string().contains("triangle inequality"), "{e}");
    // a flat disc (Izz = Ixx + Iyy exactly) is physical
    let mut p = car_params();
    p.upright.inertia_kg_m2 = Inertia::from_components([0.5, 0.7, 1.2, 0.0, 0.0, 0.0]);
    Multibody::new(&p).unwrap();
}

#[test]
fn spring_tables_must_rise_strictly() {
    let e = error_of(|p| {
        p.spring.law = SpringLaw::Table {
            deflection_m: vec![0.0, 0.05, 0.04],
            force_n: vec![0.0, 1000.0, 2000.0],
        }
    });
    assert_eq!(e.field(), "spring.deflection_m");
    assert!(
        e.to_string().contains("not monotonic") && e.to_string().contains("entry 2"),
        "{e}"
    );
    let e = error_of(|p| {
        p.spring.law = SpringLaw::Table {
            deflection_m: vec![0.0, 0.05, 0.1],
            force_n: vec![0.0, 1000.0, 900.0],
        }
    });
    assert_eq!(e.field(), "spring.force_n");
    let e = error_of(|p| {
        p.spring.law = SpringLaw::Table {
            deflection_m: vec![0.0, 0.05],
            force_n: vec![0.0],
        }
    });
    assert!(matches!(e, ParamsError::Table { .. }), "{e}");
}

#[test]
fn a_free_length_with_no_equilibrium_in_reach_says_how_far_it_got() {
    // a spring 1 m too long for the corner: it would push the wheel far below reach
    let mut p = car_params();
    p.spring = crate::multibody::params::Spring {
        law: progressive(),
        free_length_m: Some(1.6),
    };
    let model = Multibody::new(&p).unwrap();
    match static_equilibrium(&model) {
        Err(ParamsError::NoEquilibrium {
            field,
            reached_travel_m,
            residual_n,
            reason,
        }) => {
            assert_eq!(field, "spring.free_length_m");
            assert!(reached_travel_m < -0.1, "reached {reached_travel_m}");
            assert!(residual_n.abs() > 1.0, "{residual_n}");
            assert!(!reason.is_empty());
        }
        other => panic!("expected NoEquilibrium, got {other:?}"),
    }
    let msg = static_equilibrium(&model).unwrap_err().to_string();
    assert!(msg.contains("reached wheel travel"), "{msg}");
}

#[test]
fn bad_hardpoints_are_rejected_with_the_point() {
    let e = error_of(|p| p.corner.uca_rear = p.corner.uca_front);
    assert_eq!(e.field(), "uca_rear_m");
}

#[test]
fn damper_tables_must_rise_with_speed() {
    let branch = |v: Vec<f64>, f: Vec<f64>| DamperBranch {
        velocity_m_s: v,
        force_n: f,
    };
    let e = error_of(|p| {
        p.damper = DamperLaw::Table {
            bump: branch(vec![0.1, 0.5], vec![200.0, 500.0]),
            rebound: branch(vec![0.2, 0.1], vec![300.0, 900.0]),
        }
    });
    assert_eq!(e.field(), "damper.rebound.velocity_m_s");
    assert!(e.to_string().contains("not monotonic"), "{e}");
    let e = error_of(|p| {
        p.damper = DamperLaw::Table {
            bump: branch(vec![0.1, 0.5], vec![200.0, 150.0]),
            rebound: branch(vec![0.1], vec![300.0]),
        }
    });
    assert_eq!(e.field(), "damper.bump.force_n");
}

#[test]
fn stops_need_a_positive_travel_and_rates() {
    use crate::dynamics::nonlinear::elements::{Stop, Stops};
    let stop = |travel_m: f64, rate_n_per_m: f64| Stop {
        travel_m,
        rate_n_per_m,
        cubic_n_per_m3: 0.0,
    };
    let e = error_of(|p| {
        p.stops = Some(Stops {
            bump: stop(0.0, 1e5),
            rebound: stop(0.02, 1e5),
        })
    });
    assert_eq!(e.field(), "stops.bump.travel_m");
    let e = error_of(|p| {
        p.stops = Some(Stops {
            bump: stop(0.02, 1e5),
            rebound: stop(0.02, -1.0),
        })
    });
    assert_eq!(e.field(), "stops.rebound.rate_n_per_m");
}

#[test]
fn bad_run_settings_are_rejected_before_the_run() {
    use crate::multibody::simulate::{SimSettings, SimulationError, flat_road, simulate};
    let model = Multibody::new(&car_params()).unwrap();
    for (settings, field) in [
        (
            SimSettings {
                output_dt_s: 0.0,
                ..SimSettings::default()
            },
            "simulation.output_dt_s",
        ),
        (
            SimSettings {
                duration_s: f64::NAN,
                ..SimSettings::default()
            },
            "simulation.duration_s",
        ),
        (
            SimSettings {
                rtol: -1e-6,
                ..SimSettings::default()
            },
            "simulation.rtol",
        ),
    ] {
        match simulate(&model, &flat_road, &settings) {
            Err(SimulationError::Params(e)) => assert_eq!(e.field(), field),
            other => panic!("expected a settings error, got {other:?}"),
        }
    }
}
