//! Time-response tests on the crate's real models (`scene::solve_scene` of
//! the embedded thesis scene: `rigid`, `fe`, `fe_loaded`; thesis Sections
//! 4.2.2–4.5).

use super::exact::ExactDiscretisation;
use super::steady_state::whole_period_window_start;
use super::system::LinearSystem;
use super::*;
use crate::model::Model;
use crate::model_id::ModelId;
use crate::scene::{self, SceneKind};

fn sine_road(speed_kmh: f64) -> RoadInput {
    RoadInput::from_kmh(
        RoadProfile::Sine {
            wavelength_m: 6.0,
            amplitude_m: 0.02,
        },
        speed_kmh,
    )
}

fn thesis_models(stiff_massless_arms: bool) -> Vec<(ModelId, Model)> {
    let mut scene = scene::load::load_embedded_thesis(&[]).unwrap();
    if stiff_massless_arms {
        let SceneKind::DoubleWishbone(s) = &mut scene.kind else {
            panic!("thesis scene is a wishbone")
        };
        s.section.youngs_modulus_pa *= 1e4;
        s.section.density_kg_m3 = 0.0;
    }
    scene::build::solve_scene(&scene)
        .unwrap()
        .into_iter()
        .map(|m| (m.id.unwrap(), m.model))
        .collect()
}

/// One model of [`thesis_models`].
fn thesis_model(id: ModelId, stiff_massless_arms: bool) -> Model {
    let mut models = thesis_models(stiff_massless_arms).into_iter();
    models.find(|m| m.0 == id).unwrap().1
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

fn record(model: &Model, road: &RoadInput, spec: &SimulationSpec) -> Channels {
    let mut ch = Channels::new(model.outputs.as_ref().unwrap());
    simulate(model, road, spec, &mut ch).unwrap();
    ch
}

fn rel_max_diff(a: &[f64], b: &[f64]) -> f64 {
    let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

fn body_wheel_amplitudes(model: &Model, speed_kmh: f64) -> (f64, f64) {
    let road = sine_road(speed_kmh);
    let w = road.excitation_rad_s().unwrap();
    let start = whole_period_window_start(w, 15.0, 5.0).unwrap();
    let mut obs = SteadyStateObserver::new(model.outputs.as_ref().unwrap(), w, start);
    simulate(
        model,
        &road,
        &spec(IntegratorKind::Exact, 15.0, 1000.0),
        &mut obs,
    )
    .unwrap();
    (
        obs.amplitude("body_displacement_m").unwrap(),
        obs.amplitude("wheel_displacement_m").unwrap(),
    )
}

#[test]
fn exact_and_dormand_prince_agree_on_fe_models_over_a_short_window() {
    // Second method as the reference; 2 ms at 100 kHz (hold error ≪ 1e-6).
    for (_, model) in thesis_models(false)
        .iter()
        .filter(|m| m.0 != ModelId::Rigid)
    {
        let sys = LinearSystem::new(model).unwrap();
        let ex = ExactDiscretisation::new(&sys, model.damping.a1_per_s, model.damping.a2_s, 1e-3)
            .unwrap();
        let w_max = ex
            .natural_frequencies_rad_s()
            .into_iter()
            .fold(0.0, f64::max);
        let road = sine_road(80.0);
        let a = record(model, &road, &spec(IntegratorKind::Exact, 2e-3, 1e5));
        let mut s = spec(IntegratorKind::Rk45, 2e-3, 1e5);
        let mut rk = Channels::new(model.outputs.as_ref().unwrap());
        s.rtol = 1e-10;
        let stats = simulate(model, &road, &s, &mut rk).unwrap();
        println!(
            "{}: {} dofs, fastest decay a₂ω² ≈ {:.2e} 1/s; rk45 {} steps, {} evaluations over 2 ms",
            model.name,
            model.dof_count(),
            model.damping.a2_s * w_max * w_max,
            stats.integrator_steps,
            stats.rhs_evaluations
        );
        for name in [
            Channel::BodyDisplacement,
            Channel::WheelDisplacement,
            Channel::SuspensionDeflection,
            Channel::TireForce,
        ] {
            let d = rel_max_diff(a.series(name), rk.series(name));
            println!("  {name}: {d:.2e}");
            assert!(d < 1e-6, "{} {name}: {d:e}", model.name);
        }
        // Horizontal arms carry almost no axial force increment under vertical
        // motion: compare on the scale of the larger of the link force and
        // 10⁻⁶ of the tire force, so that rounding noise is not "relative".
        let tire_scale = a.tire_force_n.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (i, link) in a.link_names.iter().enumerate() {
            let (x, y) = (&a.link_axial_force_n[i], &rk.link_axial_force_n[i]);
            let scale = x.iter().fold(1e-6 * tire_scale, |m, v| m.max(v.abs()));
            let d = x
                .iter()
                .zip(y)
                .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()))
                / scale;
            println!(
                "  link {link}: max |force| {:.2e} N, difference {d:.2e} of {scale:.2e} N",
                x.iter().fold(0.0f64, |m, v| m.max(v.abs()))
            );
            assert!(d < 1e-6, "{} link {link}: {d:e}", model.name);
        }
    }
}

#[test]
fn three_models_body_amplitudes_are_close_and_follow_the_thesis() {
    // Thesis Section 4.5: body amplitude falls with speed, stays below the
    // wheel's, and is close for the three models. Measured: the unloaded FE
    // is within 1.2 % of rigid; the loaded FE is 21–24 % lower (its first mode
    // falls from 9.03 to 8.00 rad/s, so at ω_e/ω₁ ≈ 2.9–4.4 it isolates
    // better). Asserted: unloaded within 3 %, loaded lower and within 30 %.
    // Each model's amplitude is also checked against its own closed-form
    // frequency response, (K + S − ω²M + iωC)X = rY, to 0.05 %.
    let models = thesis_models(false);
    let mut body = std::collections::BTreeMap::new();
    for (id, m) in &models {
        let (b80, w80) = body_wheel_amplitudes(m, 80.0);
        let (b120, w120) = body_wheel_amplitudes(m, 120.0);
        println!(
            "{}: body {b80:.4e} / {b120:.4e} m, wheel {w80:.4e} / {w120:.4e} m (80 / 120 km/h)",
            m.name
        );
        assert!(b120 < b80 && b80 < w80 && b120 < w120, "{}", m.name);
        for (speed, b) in [(80.0, b80), (120.0, b120)] {
            let (re, im) = reference_models::frequency_response(
                m,
                sine_road(speed).excitation_rad_s().unwrap(),
            );
            let dof = m.outputs.as_ref().unwrap().body_dof;
            let closed = re[dof].hypot(im[dof]) * 0.02;
            assert!(
                (b / closed - 1.0).abs() < 5e-4,
                "{} at {speed} km/h: {b} vs closed form {closed}",
                m.name
            );
        }
        body.insert(*id, (b80, b120));
    }
    let (r80, r120) = body[&ModelId::Rigid];
    assert!(body[&ModelId::FeLoaded].0 < r80 && body[&ModelId::FeLoaded].1 < r120);
    for (name, tol) in [(ModelId::Fe, 0.03), (ModelId::FeLoaded, 0.30)] {
        let (b80, b120) = body[&name];
        let (d80, d120) = (b80 / r80 - 1.0, b120 / r120 - 1.0);
        println!(
            "{name} vs rigid: {:+.2} % at 80, {:+.2} % at 120 km/h",
            100.0 * d80,
            100.0 * d120
        );
        assert!(d80.abs() < tol && d120.abs() < tol, "{name}: {d80}, {d120}");
    }
}

#[test]
fn fe_with_stiff_massless_arms_reproduces_the_two_dof_response() {
    // Two models of one system (thesis Section 4.5: "the simple model is
    // adequate"): E × 10⁴ and massless arms must give the rigid time response.
    let road = sine_road(80.0);
    let run = |id| {
        let model = thesis_model(id, true);
        record(&model, &road, &spec(IntegratorKind::Exact, 3.0, 1000.0))
    };
    let (rigid, fe) = (run(ModelId::Rigid), run(ModelId::Fe));
    for name in [
        Channel::BodyDisplacement,
        Channel::WheelDisplacement,
        Channel::BodyAcceleration,
    ] {
        let d = rel_max_diff(rigid.series(name), fe.series(name));
        println!("stiff massless FE vs rigid {name}: {d:.2e}");
        assert!(d < 1e-3, "{name}: {d:e}");
    }
}
