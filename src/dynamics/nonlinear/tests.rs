//! The nonlinear path against closed forms and the linear integrators.

use super::elements::{Contact, Stop, Stops, SuspensionElements};
use crate::dynamics::damper::{DamperBranch, DamperLaw};
use crate::dynamics::observer::Sample;
use crate::dynamics::road::{RoadInput, RoadProfile};
use crate::dynamics::simulate::{IntegratorKind, SimulationSpec, simulate, simulate_reporting};
use crate::model::{Model, Rayleigh};
use crate::rigid::{QuarterCar, rigid_model};
use nalgebra::DVector;
use std::ops::ControlFlow;

const G: f64 = 9.81;

fn car() -> QuarterCar {
    QuarterCar {
        body_mass_kg: 750.0,
        wheel_mass_kg: 50.0,
        spring_rate_n_per_m: 340e3,
        tire_rate_n_per_m: 235e3,
        spring_seat_fraction: 0.5,
        spring_on_upper_arm: false,
        spring_motion_ratio: 0.5,
    }
}

/// The rigid model with `elements` on its suspension line [−s, s].
fn with_elements(
    damping: Rayleigh,
    damper: Option<DamperLaw>,
    stops: Option<Stops>,
    contact: bool,
) -> Model {
    let qc = car();
    let mut m = rigid_model(&qc, damping);
    let f0 = (qc.body_mass_kg + qc.wheel_mass_kg) * G;
    m.suspension = Some(Box::new(SuspensionElements {
        line: DVector::from_vec(vec![-0.5, 0.5]),
        damper,
        stops,
        contact: contact.then_some(Contact {
            wheel_dof: 1,
            tire_rate_n_per_m: qc.tire_rate_n_per_m,
            static_load_n: f0,
        }),
    }));
    if contact {
        m.outputs.as_mut().unwrap().tire_static_load_n = Some(f0);
    }
    m
}

fn record(
    model: &Model,
    road: &RoadInput,
    spec: &SimulationSpec,
) -> (Vec<(f64, DVector<f64>)>, Option<super::NonlinearReport>) {
    let mut out = Vec::new();
    let mut obs = |s: &Sample| {
        out.push((s.t_s, s.q.clone()));
        ControlFlow::Continue(())
    };
    let (_, report) = simulate_reporting(model, road, spec, &mut obs).unwrap();
    (out, report)
}

fn flat() -> RoadInput {
    RoadInput::from_kmh(
        RoadProfile::Step {
            height_m: 0.0,
            start_m: 0.0,
        },
        80.0,
    )
}

fn far_stops() -> Stops {
    let far = Stop {
        travel_m: 1.0,
        rate_n_per_m: 1e5,
        cubic_n_per_m3: 1e8,
    };
    Stops {
        bump: far,
        rebound: far,
    }
}

#[test]
fn inactive_nonlinearities_reproduce_the_exact_linear_solution() {
    // free vibration (the exact integrator's hold is then exact): stops 1 m
    // away, a tyre that never unloads, a one-line damper table
    let damping = Rayleigh {
        a1_per_s: 3.236,
        a2_s: 0.0045,
    };
    let linear = rigid_model(&car(), damping);
    let nonlinear = with_elements(damping, None, Some(far_stops()), true);
    assert!(nonlinear.is_nonlinear());
    let spec = SimulationSpec {
        duration_s: 2.0,
        output_hz: 1000.0,
        rtol: 1e-10,
        atol: 1e-13,
        initial: Some((
            DVector::from_vec(vec![0.01, 0.005]),
            DVector::from_vec(vec![0.0, 0.1]),
        )),
        ..SimulationSpec::default()
    };
    let (exact, _) = record(&linear, &flat(), &spec);
    let auto = SimulationSpec {
        integrator: IntegratorKind::Auto,
        ..spec.clone()
    };
    let (events, report) = record(&nonlinear, &flat(), &auto);
    assert!(report.unwrap().events.is_empty());
    let scale = exact.iter().map(|(_, q)| q.amax()).fold(0.0, f64::max);
    let err = exact
        .iter()
        .zip(&events)
        .map(|((_, a), (_, b))| (a - b).amax())
        .fold(0.0, f64::max);
    assert!(err / scale <= 1e-6, "relative error {}", err / scale);
}

#[test]
fn inactive_nonlinearities_on_newmark_reproduce_linear_newmark() {
    let damping = Rayleigh {
        a1_per_s: 3.236,
        a2_s: 0.0045,
    };
    let linear = rigid_model(&car(), damping);
    let nonlinear = with_elements(damping, None, Some(far_stops()), true);
    let road = RoadInput::from_kmh(
        RoadProfile::Bump {
            length_m: 1.0,
            height_m: 0.01,
            start_m: 1.0,
        },
        30.0,
    );
    let spec = SimulationSpec {
        duration_s: 1.5,
        integrator: IntegratorKind::Newmark,
        ..SimulationSpec::default()
    };
    let (a, _) = record(&linear, &road, &spec);
    let (b, _) = record(&nonlinear, &road, &spec);
    let scale = a.iter().map(|(_, q)| q.amax()).fold(0.0, f64::max);
    let err = a
        .iter()
        .zip(&b)
        .map(|((_, x), (_, y))| (x - y).amax())
        .fold(0.0, f64::max);
    assert!(err / scale <= 1e-9, "relative error {}", err / scale);
}

/// Closed-form flight of the rigid quarter car with an internal damper c:
/// the centre of mass falls freely, the relative coordinate z = q_w − q_b
/// rings as μz̈ + c_e ż + k_e z = −μ·F₀/m_t.
struct Flight {
    m_c: f64,
    m_t: f64,
    k_e: f64,
    c_e: f64,
    f0: f64,
    z0: f64,
    zd0: f64,
    x0: f64,
    v0: f64,
}

impl Flight {
    fn at(&self, t: f64) -> (f64, f64) {
        let m = self.m_c + self.m_t;
        let mu = self.m_c * self.m_t / m;
        let z_star = -self.f0 * mu / (self.m_t * self.k_e);
        let wn = (self.k_e / mu).sqrt();
        let zeta = self.c_e / (2.0 * (self.k_e * mu).sqrt());
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        let a = self.z0 - z_star;
        let b = (self.zd0 + zeta * wn * a) / wd;
        let z = z_star + (-zeta * wn * t).exp() * (a * (wd * t).cos() + b * (wd * t).sin());
        let x = self.x0 + self.v0 * t - 0.5 * self.f0 / m * t * t;
        (x - self.m_t / m * z, x + self.m_c / m * z) // body, wheel
    }
}

#[test]
fn a_wheel_off_the_ground_follows_closed_form_free_flight_until_it_lands() {
    let c = 1000.0;
    let model = with_elements(Rayleigh::NONE, Some(DamperLaw::Linear(c)), None, true);
    let qc = car();
    let f0 = (qc.body_mass_kg + qc.wheel_mass_kg) * G;
    // wheel lifted 60 mm above its static position: the tyre would pull 6.3 kN
    let (qb0, qw0, vb0, vw0) = (0.0, 0.06, 0.0, 0.3);
    let spec = SimulationSpec {
        duration_s: 0.5,
        output_hz: 2000.0,
        integrator: IntegratorKind::Auto,
        rtol: 1e-11,
        atol: 1e-14,
        initial: Some((
            DVector::from_vec(vec![qb0, qw0]),
            DVector::from_vec(vec![vb0, vw0]),
        )),
        ..SimulationSpec::default()
    };
    let (out, report) = record(&model, &flat(), &spec);
    let report = report.unwrap();
    let m = qc.body_mass_kg + qc.wheel_mass_kg;
    let flight = Flight {
        m_c: qc.body_mass_kg,
        m_t: qc.wheel_mass_kg,
        k_e: 0.25 * qc.spring_rate_n_per_m,
        c_e: 0.25 * c,
        f0,
        z0: qw0 - qb0,
        zd0: vw0 - vb0,
        x0: (qc.body_mass_kg * qb0 + qc.wheel_mass_kg * qw0) / m,
        v0: (qc.body_mass_kg * vb0 + qc.wheel_mass_kg * vw0) / m,
    };
    // landing: the closed-form wheel comes down to q_w = F₀/k_t
    let touch = f0 / qc.tire_rate_n_per_m;
    let (mut lo, mut hi) = (0.0, 0.0);
    while flight.at(hi).1 > touch {
        lo = hi;
        hi += 1e-4;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if flight.at(mid).1 > touch {
            lo = mid
        } else {
            hi = mid
        }
    }
    let landing = report
        .events
        .iter()
        .find(|e| e.element == "tyre" && !e.engaged)
        .expect("the wheel lands");
    assert!(
        landing.t_s > 0.01,
        "flight lasts, landed at {}",
        landing.t_s
    );
    assert!(
        (landing.t_s - hi).abs() < 1e-9,
        "landing {} vs closed form {hi}",
        landing.t_s
    );
    let mut checked = 0;
    for (t, q) in out.iter().filter(|(t, _)| *t < landing.t_s) {
        let (xb, xw) = flight.at(*t);
        assert!(
            (q[0] - xb).abs() < 1e-9 && (q[1] - xw).abs() < 1e-9,
            "t = {t}: {q} vs ({xb}, {xw})"
        );
        checked += 1;
    }
    assert!(checked > 10, "{checked} samples in flight");
}

fn digressive() -> DamperLaw {
    DamperLaw::Table {
        bump: DamperBranch {
            velocity_m_s: vec![0.1, 0.3, 1.0],
            force_n: vec![500.0, 900.0, 1400.0],
        },
        rebound: DamperBranch {
            velocity_m_s: vec![0.1, 0.3, 1.0],
            force_n: vec![1200.0, 2200.0, 3200.0],
        },
    }
}

fn hard_model() -> Model {
    let stops = Stops {
        bump: Stop {
            travel_m: 0.02,
            rate_n_per_m: 2e5,
            cubic_n_per_m3: 5e9,
        },
        rebound: Stop {
            travel_m: 0.025,
            rate_n_per_m: 5e5,
            cubic_n_per_m3: 0.0,
        },
    };
    with_elements(Rayleigh::NONE, Some(digressive()), Some(stops), true)
}

fn big_bump() -> RoadInput {
    RoadInput::from_kmh(
        RoadProfile::Bump {
            length_m: 0.6,
            height_m: 0.10,
            start_m: 1.0,
        },
        40.0,
    )
}

#[test]
fn the_energy_balance_closes_on_a_bump_with_lift_off_and_stops() {
    let model = hard_model();
    let spec = SimulationSpec {
        duration_s: 1.5,
        output_hz: 1000.0,
        integrator: IntegratorKind::Auto,
        rtol: 1e-10,
        atol: 1e-13,
        ..SimulationSpec::default()
    };
    let (_, report) = record(&model, &big_bump(), &spec);
    let r = report.unwrap();
    for (element, engaged) in [("tyre", true), ("bump stop", true), ("rebound stop", true)] {
        assert!(
            r.events
                .iter()
                .any(|e| e.element == element && e.engaged == engaged),
            "{element} never switched: {:?}",
            r.events
        );
    }
    let e = r.energy;
    let scale = e.work_in_j.abs().max(e.dissipated_j);
    assert!(scale > 1.0, "{e:?}");
    assert!(
        e.residual_j().abs() <= 1e-6 * scale,
        "{e:?}: residual {}",
        e.residual_j()
    );
}

#[test]
fn newmark_newton_agrees_with_the_event_integrator_on_the_bump() {
    let model = hard_model();
    let run = |integrator, hz| {
        let spec = SimulationSpec {
            duration_s: 1.0,
            output_hz: hz,
            integrator,
            rtol: 1e-10,
            atol: 1e-13,
            ..SimulationSpec::default()
        };
        let mut last = Vec::new();
        let mut obs = |s: &Sample| {
            if (s.t_s * 1000.0 - (s.t_s * 1000.0).round()).abs() < 1e-6 {
                last.push(s.q[0]);
            }
            ControlFlow::Continue(())
        };
        simulate(&model, &big_bump(), &spec, &mut obs).unwrap();
        last
    };
    let reference = run(IntegratorKind::Rk45, 1000.0);
    let newmark = run(IntegratorKind::Newmark, 20000.0);
    let scale = reference.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
    let err = reference
        .iter()
        .zip(newmark.iter())
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(err <= 2e-3 * scale, "body: {err} vs scale {scale}");
}
