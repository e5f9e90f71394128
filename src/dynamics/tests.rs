//! Cross-module tests of the time response, each naming its independent
//! source: the closed-form frequency response of the hand-built thesis 2-DOF
//! model (thesis eqs 3.31–3.33, 3.36, Section 4.2.2), a second integrator, or
//! the convergence order of a method.

use super::reference_models::{frequency_response, stiff_chain, thesis_rigid_2dof};
use super::steady_state::whole_period_window_start;
use super::*;
use crate::model::Model;
use nalgebra::DVector;
use std::ops::ControlFlow;

const Y_M: f64 = 0.02;
const L_R_M: f64 = 6.0;

fn sine_road(speed_kmh: f64) -> RoadInput {
    RoadInput::from_kmh(
        RoadProfile::Sine {
            wavelength_m: L_R_M,
            amplitude_m: Y_M,
        },
        speed_kmh,
    )
}

fn spec(integrator: IntegratorKind, duration_s: f64, output_hz: f64) -> SimulationSpec {
    SimulationSpec {
        duration_s,
        output_hz,
        integrator,
        rtol: 1e-10,
        atol: 1e-13,
        max_steps: 50_000_000,
        initial: None,
    }
}

fn record(model: &Model, road: &RoadInput, spec: &SimulationSpec) -> (Channels, RunStats) {
    let mut ch = Channels::new(model.outputs.as_ref().unwrap());
    let stats = simulate(model, road, spec, &mut ch).unwrap();
    (ch, stats)
}

/// Closed-form steady-state amplitude of a dof, |X_dof|·Y.
fn closed_amplitude(model: &Model, omega: f64, dof: usize) -> f64 {
    let (re, im) = frequency_response(model, omega);
    re[dof].hypot(im[dof]) * Y_M
}

/// Steady-state amplitudes (body, wheel) fitted over the last ≤ 5 s of a 15 s exact run.
fn fitted_amplitudes(model: &Model, speed_kmh: f64) -> (f64, f64) {
    let road = sine_road(speed_kmh);
    let w = road.excitation_rad_s().unwrap();
    let s = spec(IntegratorKind::Exact, 15.0, 1000.0);
    let start = whole_period_window_start(w, 15.0, 5.0).unwrap();
    let mut obs = SteadyStateObserver::new(model.outputs.as_ref().unwrap(), w, start);
    simulate(model, &road, &s, &mut obs).unwrap();
    (
        obs.amplitude("body_displacement_m").unwrap(),
        obs.amplitude("wheel_displacement_m").unwrap(),
    )
}

fn rel_max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

#[test]
fn two_dof_steady_state_matches_closed_form_transmissibility() {
    // Source: (K − ω²M + iωC)X = rY solved directly (eq 3.40 in the
    // frequency domain); the closed form of docs/derivations.md gives
    // |X_body/Y| = 0.1935 (80 km/h) and 0.0885 (120 km/h) — checked here to 4 digits as
    // a cross-check of the hand-built model, the 0.05 % is on the time run.
    let model = thesis_rigid_2dof();
    for (speed, printed) in [(80.0, 0.1935), (120.0, 0.0885)] {
        let w = sine_road(speed).excitation_rad_s().unwrap();
        let closed_body = closed_amplitude(&model, w, 0);
        let closed_wheel = closed_amplitude(&model, w, 1);
        assert!(
            (closed_body / Y_M - printed).abs() < 6e-5,
            "{speed} km/h: closed form {}",
            closed_body / Y_M
        );
        let (body, wheel) = fitted_amplitudes(&model, speed);
        let (eb, ew) = (body / closed_body - 1.0, wheel / closed_wheel - 1.0);
        println!(
            "{speed} km/h: body {body:.6e} m (closed {closed_body:.6e}, rel {eb:.1e}), wheel {wheel:.6e} m (closed {closed_wheel:.6e}, rel {ew:.1e})"
        );
        assert!(
            eb.abs() < 5e-4 && ew.abs() < 5e-4,
            "{speed} km/h: relative errors {eb:e}, {ew:e}"
        );
    }
}

#[test]
fn body_amplitude_falls_with_speed_and_stays_below_wheel() {
    // Thesis Section 4.5, remarks on Figures 4.1–4.2.
    let model = thesis_rigid_2dof();
    let (b80, w80) = fitted_amplitudes(&model, 80.0);
    let (b120, w120) = fitted_amplitudes(&model, 120.0);
    assert!(b120 < b80, "body {b80} → {b120}");
    assert!(
        b80 < w80 && b120 < w120,
        "body {b80}, {b120} vs wheel {w80}, {w120}"
    );
}

/// Max |q_body − q_ss| over the last whole periods of a 15 s exact run.
fn hold_error(output_hz: f64) -> f64 {
    let model = thesis_rigid_2dof();
    let road = sine_road(80.0);
    let w = road.excitation_rad_s().unwrap();
    let (re, im) = frequency_response(&model, w);
    let start = whole_period_window_start(w, 15.0, 3.0).unwrap();
    let mut worst = 0.0f64;
    let mut obs = |s: &Sample| {
        if s.t_s >= start {
            // q_ss = Im(X e^{iωt}) Y
            let ss = Y_M * (re[0] * (w * s.t_s).sin() + im[0] * (w * s.t_s).cos());
            worst = worst.max((s.q[0] - ss).abs());
        }
        ControlFlow::Continue(())
    };
    simulate(
        &model,
        &road,
        &spec(IntegratorKind::Exact, 15.0, output_hz),
        &mut obs,
    )
    .unwrap();
    worst
}

#[test]
fn exact_hold_error_is_second_order() {
    // The first-order hold is the exact method's only error: O(h²), so
    // halving h divides it by ≈ 4 (its leading term is (ωh)²/12 of the amplitude).
    let (e1, e2) = (hold_error(200.0), hold_error(400.0));
    let ratio = e1 / e2;
    println!("hold error: {e1:.3e} m at 200 Hz, {e2:.3e} m at 400 Hz, ratio {ratio:.3}");
    assert!((3.6..4.4).contains(&ratio), "ratio {ratio}");
    let w = sine_road(80.0).excitation_rad_s().unwrap();
    let predicted = closed_amplitude(&thesis_rigid_2dof(), w, 0) * (w / 200.0).powi(2) / 12.0;
    assert!(e1 < 2.0 * predicted, "{e1} vs predicted ~{predicted}");
}

#[test]
fn exact_and_dormand_prince_agree_on_two_dof() {
    // Two independent methods, 5 s from rest at 80 km/h; the exact method at
    // 20 kHz so that its hold error (~1e-7) is below the 1e-6 target.
    let model = thesis_rigid_2dof();
    let road = sine_road(80.0);
    let (a, _) = record(&model, &road, &spec(IntegratorKind::Exact, 5.0, 20_000.0));
    let (b, stats) = record(&model, &road, &spec(IntegratorKind::Rk45, 5.0, 20_000.0));
    for name in [
        Channel::BodyDisplacement,
        Channel::BodyVelocity,
        Channel::BodyAcceleration,
        Channel::WheelDisplacement,
        Channel::TireForce,
    ] {
        let d = rel_max_diff(a.series(name), b.series(name));
        println!(
            "2-DOF {name}: exact vs rk45 {d:.2e} (rk45 {} steps, {} evaluations)",
            stats.integrator_steps, stats.rhs_evaluations
        );
        assert!(d < 1e-6, "{name}: {d:e}");
    }
}

#[test]
fn exact_and_dormand_prince_agree_on_stiff_chain() {
    // 14 DOFs with state eigenvalues near −3.6e7 1/s. Sine road over 2 ms at
    // 100 kHz (hold error ~1e-12), and a free vibration from an initial
    // displacement of the stubs (no input, so no hold error at all).
    let model = stiff_chain(12);
    let road = sine_road(80.0);
    let (a, _) = record(&model, &road, &spec(IntegratorKind::Exact, 2e-3, 1e5));
    let (b, stats) = record(&model, &road, &spec(IntegratorKind::Rk45, 2e-3, 1e5));
    println!(
        "stiff chain rk45: {} steps, {} rejected, {} evaluations over 2 ms",
        stats.integrator_steps, stats.rejected_steps, stats.rhs_evaluations
    );
    assert!(
        stats.integrator_steps > 10_000,
        "rk45 should be stability-limited here"
    );
    for name in [
        Channel::BodyDisplacement,
        Channel::WheelDisplacement,
        Channel::TireForce,
    ] {
        let d = rel_max_diff(a.series(name), b.series(name));
        println!("stiff {name}: {d:.2e}");
        assert!(d < 1e-6, "{name}: {d:e}");
    }
    let d = rel_max_diff(&a.link_axial_force_n[0], &b.link_axial_force_n[0]);
    assert!(d < 1e-6, "stub force: {d:e}");

    let n = model.dof_count();
    let q0 = DVector::from_fn(n, |i, _| if i >= 2 { 1e-6 * (i as f64 - 1.0) } else { 0.0 });
    let flat = RoadInput {
        profile: RoadProfile::Sine {
            wavelength_m: 1.0,
            amplitude_m: 0.0,
        },
        speed_m_s: 0.0,
    };
    let mut s_exact = spec(IntegratorKind::Exact, 1e-3, 1e5);
    s_exact.initial = Some((q0.clone(), DVector::zeros(n)));
    let mut s_rk = s_exact.clone();
    s_rk.integrator = IntegratorKind::Rk45;
    let (a, _) = record(&model, &flat, &s_exact);
    let (b, _) = record(&model, &flat, &s_rk);
    for name in [Channel::WheelDisplacement, Channel::BodyAcceleration] {
        let d = rel_max_diff(a.series(name), b.series(name));
        println!("stiff free vibration {name}: {d:.2e}");
        assert!(d < 1e-6, "free vibration {name}: {d:e}");
    }
}

/// Max |Newmark − exact (at 16 kHz)| of the body displacement over 2 s.
fn newmark_error(output_hz: f64, reference: &Channels) -> f64 {
    let model = thesis_rigid_2dof();
    let (nm, _) = record(
        &model,
        &sine_road(80.0),
        &spec(IntegratorKind::Newmark, 2.0, output_hz),
    );
    let stride = (16_000.0 / output_hz) as usize;
    nm.body_displacement_m
        .iter()
        .enumerate()
        .map(|(k, v)| (v - reference.body_displacement_m[k * stride]).abs())
        .fold(0.0, f64::max)
}

#[test]
fn newmark_converges_at_second_order_to_exact() {
    // Average acceleration is second order (Chopra, Section 5.4): halving
    // h divides the error by ≈ 4.
    let model = thesis_rigid_2dof();
    let (reference, _) = record(
        &model,
        &sine_road(80.0),
        &spec(IntegratorKind::Exact, 2.0, 16_000.0),
    );
    let (e1, e2) = (
        newmark_error(500.0, &reference),
        newmark_error(1000.0, &reference),
    );
    let peak = reference
        .body_displacement_m
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    println!(
        "newmark error: {e1:.3e} m at 500 Hz, {e2:.3e} m at 1 kHz (peak {peak:.3e}), ratio {:.3}",
        e1 / e2
    );
    assert!((3.5..4.5).contains(&(e1 / e2)), "ratio {}", e1 / e2);
    assert!(e2 < 1e-3 * peak);
}

#[test]
fn rk45_step_budget_gives_clear_error() {
    let model = stiff_chain(12);
    let mut s = spec(IntegratorKind::Rk45, 1.0, 100.0);
    s.max_steps = 2_000;
    let err = simulate(&model, &sine_road(80.0), &s, &mut observer::Discard).unwrap_err();
    let msg = err.to_string();
    assert!(
        matches!(
            err,
            SimulationError::StepBudgetExceeded {
                max_steps: 2_000,
                ..
            }
        ),
        "{err:?}"
    );
    assert!(
        msg.contains("stiff_chain_14dof") && msg.contains("2000 steps") && msg.contains("t = "),
        "{msg}"
    );
}

#[test]
fn unreasonable_specs_are_refused_with_the_parameter_named() {
    let model = thesis_rigid_2dof();
    let road = sine_road(80.0);
    let cases = [
        (0.0, 1000.0, "duration_s"),
        (f64::NAN, 1000.0, "duration_s"),
        (1.0, 0.0, "output_hz"),
        (1.0, 1e12, "output_hz"),
        (1e6, 1e6, "output steps"),
        (1e-4, 10.0, "no output step"),
    ];
    for (d, hz, what) in cases {
        let err = simulate(
            &model,
            &road,
            &spec(IntegratorKind::Exact, d, hz),
            &mut observer::Discard,
        )
        .unwrap_err();
        assert!(
            matches!(err, SimulationError::InvalidSpec(_)) && err.to_string().contains(what),
            "{d}, {hz}: {err}"
        );
    }
    let mut s = spec(IntegratorKind::Exact, 1.0, 100.0);
    s.initial = Some((DVector::zeros(3), DVector::zeros(2)));
    assert!(
        simulate(&model, &road, &s, &mut observer::Discard)
            .unwrap_err()
            .to_string()
            .contains("rigid")
    );
    let mut bad = model.clone();
    bad.mass[(1, 1)] = -1.0;
    let err = simulate(
        &bad,
        &road,
        &spec(IntegratorKind::Exact, 1.0, 100.0),
        &mut observer::Discard,
    )
    .unwrap_err();
    assert!(
        err.to_string().contains("rigid") && err.to_string().contains("positive definite"),
        "{err}"
    );
}

#[test]
fn divergence_is_reported_with_time_model_and_channel() {
    // An unstable model (negative stiffness) overflows; each integrator must
    // name the model, the time and the quantity.
    let mut model = thesis_rigid_2dof();
    model.name = "unstable".into();
    model.elastic_stiffness *= -1e3;
    model.damping = crate::model::Rayleigh::NONE;
    for kind in [
        IntegratorKind::Exact,
        IntegratorKind::Newmark,
        IntegratorKind::Rk45,
    ] {
        let mut s = spec(kind, 50.0, 1000.0);
        s.rtol = 1e-6;
        s.atol = 1e-9;
        let err = simulate(&model, &sine_road(80.0), &s, &mut observer::Discard).unwrap_err();
        let msg = err.to_string();
        assert!(
            matches!(err, SimulationError::NonFinite { .. })
                || matches!(err, SimulationError::InvalidModel { .. }),
            "{kind:?}: {msg}"
        );
        assert!(msg.contains("unstable"), "{kind:?}: {msg}");
        if let SimulationError::NonFinite { channel, .. } = &err {
            assert!(channel.contains("dof") && msg.contains("t = "), "{msg}");
        }
    }
}

#[test]
fn observer_can_stop_the_run() {
    let model = thesis_rigid_2dof();
    for kind in [
        IntegratorKind::Exact,
        IntegratorKind::Newmark,
        IntegratorKind::Rk45,
    ] {
        let mut seen = 0;
        let mut obs = |_: &Sample| {
            seen += 1;
            if seen == 10 {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        };
        let stats = simulate(&model, &sine_road(80.0), &spec(kind, 1.0, 1000.0), &mut obs).unwrap();
        assert!(
            stats.stopped_early && stats.output_steps == 10,
            "{kind:?}: {stats:?}"
        );
    }
}

#[test]
fn channels_follow_their_definitions() {
    let model = thesis_rigid_2dof();
    let outputs = model.outputs.as_ref().unwrap();
    let (ch, stats) = record(
        &model,
        &sine_road(120.0),
        &spec(IntegratorKind::Exact, 0.5, 200.0),
    );
    assert_eq!(stats.output_steps as usize, ch.len());
    assert_eq!(ch.len(), 101);
    assert_eq!(channel_names(outputs).len(), FIXED_LEN);
    for k in 0..ch.len() {
        let tire = outputs.tire_stiffness_n_per_m * (ch.road_m[k] - ch.wheel_displacement_m[k]);
        assert_eq!(ch.tire_force_n[k], tire);
        let defl = 0.5 * (ch.wheel_displacement_m[k] - ch.body_displacement_m[k]);
        assert!((ch.suspension_deflection_m[k] - defl).abs() < 1e-18);
    }
    // Body acceleration is the derivative of its velocity (central difference).
    let h = 1.0 / 200.0;
    for k in 1..ch.len() - 1 {
        let fd = (ch.body_velocity_m_s[k + 1] - ch.body_velocity_m_s[k - 1]) / (2.0 * h);
        assert!(
            (fd - ch.body_acceleration_m_s2[k]).abs()
                < 0.02
                    * ch.body_acceleration_m_s2
                        .iter()
                        .fold(0.0f64, |m, v| m.max(v.abs()))
        );
    }
}

const FIXED_LEN: usize = channels::FIXED_CHANNEL_NAMES.len();

#[test]
fn bump_step_and_random_roads_run_and_integrators_agree() {
    // Any profile goes through every integrator; exact vs rk45 on a smooth
    // bump (hold error O(h²) at 20 kHz) agree to 1e-5.
    let model = thesis_rigid_2dof();
    let bump = RoadInput::from_kmh(
        RoadProfile::Bump {
            length_m: 0.5,
            height_m: 0.05,
            start_m: 1.0,
        },
        30.0,
    );
    let (a, _) = record(&model, &bump, &spec(IntegratorKind::Exact, 1.0, 20_000.0));
    let (b, _) = record(&model, &bump, &spec(IntegratorKind::Rk45, 1.0, 20_000.0));
    let d = rel_max_diff(&a.body_displacement_m, &b.body_displacement_m);
    assert!(d < 1e-5, "bump: {d:e}");
    let kerb = RoadInput::from_kmh(
        RoadProfile::Step {
            height_m: 0.05,
            start_m: 1.0,
        },
        30.0,
    );
    let (k, _) = record(&model, &kerb, &spec(IntegratorKind::Exact, 6.0, 500.0));
    // After the kerb the car settles at the kerb height (static equilibrium).
    assert!((k.body_displacement_m.last().unwrap() - 0.05).abs() < 1e-4);
    let random = RoadInput::from_kmh(
        RoadProfile::Random(Iso8608Road::new(Iso8608Class::C, 1)),
        60.0,
    );
    for kind in [IntegratorKind::Exact, IntegratorKind::Newmark] {
        let (r, _) = record(&model, &random, &spec(kind, 0.5, 1000.0));
        assert!(
            r.body_displacement_m
                .iter()
                .all(|v| v.is_finite() && v.abs() < 0.2)
        );
    }
}
