//! The time response: energy conserved by the conservative model, joint
//! forces that balance every part in motion, the damped run settles back
//! to the equilibrium, and a run that leaves the linkage's reach stops with
//! the samples so far.

use super::{car_params, conservative_params};
use crate::multibody::model::{Multibody, RoadPoint};
use crate::multibody::simulate::{SimSettings, SimulationError, flat_road, simulate};
use nalgebra::{Vector2, Vector3};

#[test]
fn energy_is_conserved_without_damping_or_road_input() {
    let model = Multibody::new(&conservative_params()).unwrap();
    let settings = SimSettings {
        duration_s: 10.0,
        output_dt_s: 0.01,
        rtol: 1e-12,
        atol: 1e-14,
        max_steps_per_output: 1_000_000,
        initial: Some((Vector2::new(0.02, -0.03), Vector2::new(0.1, 0.6))),
    };
    let r = simulate(&model, &flat_road, &settings).unwrap();
    let eq = &r.equilibrium;
    let rest = model.energy_j(&eq.motion, &eq.q, &Vector2::zeros(), 0.0);
    let e0 = r.samples[0].energy_j;
    // relative to the energy of the motion (above the equilibrium's)
    let scale = e0 - rest;
    assert!(scale > 1.0, "the motion has {scale} J");
    let worst = r
        .samples
        .iter()
        .map(|s| (s.energy_j - e0).abs())
        .fold(0.0, f64::max);
    assert!(
        worst <= 1e-8 * scale,
        "energy drift {worst:e} J of {scale} J"
    );
    assert_eq!(r.samples.len(), 1001);
    // it moved: the wheel travels through tens of mm
    let span = r
        .samples
        .iter()
        .map(|s| s.q[1])
        .fold(f64::NEG_INFINITY, f64::max)
        - r.samples
            .iter()
            .map(|s| s.q[1])
            .fold(f64::INFINITY, f64::min);
    assert!(span > 0.02, "{span}");
}

#[test]
fn joint_forces_balance_every_part_in_motion() {
    let params = car_params();
    let model = Multibody::new(&params).unwrap();
    // a 40 mm, 0.1 s cosine bump under the tyre
    let road = |t: f64| {
        let (t0, d, h) = (0.05, 0.1, 0.04);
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
    let settings = SimSettings {
        duration_s: 0.4,
        ..SimSettings::default()
    };
    let r = simulate(&model, &road, &settings).unwrap();
    let g = params.gravity_m_s2;
    let mut peak: f64 = 0.0;
    let c = &params.corner;
    let (tie, kingpin) = (
        (c.tierod_outer - c.tierod_inner).norm(),
        (c.uca_outer - c.lca_outer).norm(),
    );
    for s in &r.samples {
        let j = &s.joints;
        assert!(j.residual < 1e-6, "t {}: residual {}", s.t_s, j.residual);
        // no constraint drift: the tie rod and the upright keep their lengths
        let pose = model.motion_at(s.q[1]).unwrap().pose;
        assert!(((pose.tierod_outer - pose.tierod_inner).norm() - tie).abs() < 1e-12);
        assert!(((pose.uca_outer - pose.lca_outer).norm() - kingpin).abs() < 1e-12);
        // the body: m_b z̈_b = forces on it − m_b g (vertical guide)
        let spring_top = model.motion_at(s.q[1]).unwrap();
        let on_body = -(j.lca_front_n + j.lca_rear_n + j.uca_front_n + j.uca_rear_n)
            + spring_top.spring.unit * s.spring_force_n
            + spring_top.damper.unit * s.damper_force_n
            + j.tierod_unit * j.tierod_n;
        let net = on_body.z - params.body_mass_kg * (g + s.qdd[0]);
        assert!(net.abs() < 1e-6, "t {}: body off by {net} N", s.t_s);
        peak = peak.max(j.lca_outer_n.norm());
        let tire = r.equilibrium.tire_force_n + s.tire_force_n;
        assert!(tire >= 0.0);
        // the upright's force balance with its acceleration
        let m = spring_top.parts[2];
        let a = Vector3::z() * s.qdd[0] + m.com.v * s.qdd[1] + m.com.a * s.qd[1] * s.qd[1];
        let sum = j.lca_outer_n + j.uca_outer_n - j.tierod_unit * j.tierod_n
            + Vector3::z() * (tire - m.mass_kg * g)
            - a * m.mass_kg;
        assert!(sum.amax() < 1e-6, "t {}: upright off by {sum:?}", s.t_s);
    }
    // the columns and their summary
    let names = crate::multibody::channels::names();
    assert_eq!(
        names.len(),
        crate::multibody::channels::values(&r.samples[0]).len()
    );
    assert!(names.contains(&"joint_force_uca_rear_z_n".to_string()));
    let summary = crate::multibody::channels::summarize(&r.samples);
    let body = summary
        .iter()
        .find(|c| c.name == "body_displacement_m")
        .unwrap();
    let n = r.samples.len() as f64;
    let rms = (r
        .samples
        .iter()
        .map(|s| s.body_displacement_m.powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    assert!((body.rms - rms).abs() < 1e-15 && body.peak >= body.max && body.max > 0.0);
    let lz = summary
        .iter()
        .find(|c| c.name == "joint_force_lca_outer_z_n")
        .unwrap();
    let want = r
        .samples
        .iter()
        .map(|s| s.joints.lca_outer_n.z)
        .fold(f64::INFINITY, f64::min);
    assert_eq!(lz.min, want);
    // the bump loads the lower ball joint beyond its static load
    assert!(peak > 1.2 * r.equilibrium.joint_forces.lca_outer_n.norm());
    // and the damped corner settles back toward its equilibrium
    let last = r.samples.last().unwrap();
    assert!(last.body_displacement_m.abs() < 0.01 && last.wheel_displacement_m.abs() < 0.01);
}

#[test]
fn a_run_that_leaves_the_linkages_reach_stops_and_keeps_its_samples() {
    // the body dropped onto the wheel at 6 m/s drives the arms far into bump
    let model = Multibody::new(&car_params()).unwrap();
    let settings = SimSettings {
        duration_s: 1.0,
        initial: Some((Vector2::zeros(), Vector2::new(-6.0, 6.0))),
        ..SimSettings::default()
    };
    // how far the linkage reaches in bump, from the kinematics alone
    let limit = crate::kinematics::follow::Follower::new(model.geometry.linkage)
        .follow(2.0)
        .clamp
        .expect("2 m of bump is out of reach")
        .reached_m;
    match simulate(&model, &flat_road, &settings) {
        Err(e @ SimulationError::LeftReach { .. }) => {
            let msg = e.to_string();
            let SimulationError::LeftReach {
                t_s,
                reached_m,
                reason,
                partial,
                ..
            } = e
            else {
                unreachable!()
            };
            assert!(
                (reached_m - limit).abs() < 1e-3,
                "reached {reached_m}, reach {limit}"
            );
            assert!(t_s > 0.0 && t_s < 0.5, "{t_s}");
            assert!(
                !reason.is_empty() && msg.contains("leaves the linkage's reach"),
                "{msg}"
            );
            // every sample so far is kept, up to the stop
            assert!(partial.samples.len() > 5);
            let last = partial.samples.last().unwrap();
            assert!(last.t_s <= t_s && last.q[1] > 0.5 * limit && last.q[1] <= limit);
            for (k, s) in partial.samples.iter().enumerate() {
                assert_eq!(s.t_s, k as f64 * settings.output_dt_s);
            }
        }
        other => panic!("expected LeftReach, got {other:?}"),
    }
}

#[test]
fn small_amplitude_response_equals_the_rigid_models() {
    // The massless parallelogram without gravity or preload over a 0.1 mm
    // cosine bump: the rigid 2-DOF model (body x₁, wheel x₂, wheel rate k f²,
    // damper c f² between them, tyre k_t to the road) integrated here to the
    // same tolerance; the multibody's body and wheel-centre displacements
    // agree with it to 1e-6 of their peaks (the linkage's nonlinearity is
    // O((s/ℓ)²) ≈ 1e-7 at this amplitude).
    let f = 0.6;
    let c = super::parallelogram(f);
    let (mb, mw, k, kt, cd) = (350.0, 45.0, 28_000.0, 210_000.0, 1500.0);
    let mut params =
        crate::multibody::params::MultibodyParams::with_defaults(&c, mb, mw, 0.0, k, kt, 0.0);
    params.lower_arm = crate::multibody::params::Part::massless(c.lca_outer);
    params.upper_arm = crate::multibody::params::Part::massless(c.uca_outer);
    params.damper = crate::dynamics::damper::DamperLaw::Linear(cd);
    let model = Multibody::new(&params).unwrap();
    let (t0, d, h) = (0.02, 0.05, 1e-4);
    let w = 2.0 * std::f64::consts::PI / d;
    let height = move |t: f64| {
        if (t0..t0 + d).contains(&t) {
            (
                0.5 * h * (1.0 - (w * (t - t0)).cos()),
                0.5 * h * w * (w * (t - t0)).sin(),
            )
        } else {
            (0.0, 0.0)
        }
    };
    let road = move |t: f64| {
        let (height_m, rate_m_per_s) = height(t);
        RoadPoint {
            height_m,
            rate_m_per_s,
        }
    };
    let settings = SimSettings {
        duration_s: 0.5,
        rtol: 1e-12,
        atol: 1e-16,
        ..SimSettings::default()
    };
    let r = simulate(&model, &road, &settings).unwrap();
    let (kw, cw) = (k * f * f, cd * f * f);
    let mut rigid = |t: f64, y: &nalgebra::DVector<f64>, dy: &mut nalgebra::DVector<f64>| {
        let u = height(t).0;
        let spring = kw * (y[1] - y[0]) + cw * (y[3] - y[2]);
        dy[0] = y[2];
        dy[1] = y[3];
        dy[2] = spring / mb;
        dy[3] = (-spring + kt * (u - y[1])) / mw;
    };
    let mut dp = crate::dynamics::dopri::DormandPrince::new(4, 1e-12, 1e-16, 1_000_000);
    let (mut t, mut y) = (0.0, nalgebra::DVector::zeros(4));
    let (mut worst, mut peak) = ([0.0f64; 2], [0.0f64; 2]);
    for s in &r.samples {
        if s.t_s > t {
            dp.integrate_to(&mut rigid, &mut t, &mut y, s.t_s).unwrap();
        }
        for (i, (mbd, rig)) in [
            (s.body_displacement_m, y[0]),
            (s.wheel_displacement_m, y[1]),
        ]
        .into_iter()
        .enumerate()
        {
            worst[i] = worst[i].max((mbd - rig).abs());
            peak[i] = peak[i].max(rig.abs());
        }
    }
    for i in 0..2 {
        assert!(peak[i] > 1e-5, "{peak:?}");
        assert!(
            worst[i] <= 1e-6 * peak[i],
            "dof {i}: {} of {}",
            worst[i],
            peak[i]
        );
    }
}

#[test]
fn the_tyre_lifts_off_and_lands_at_located_instants_and_energy_is_kept() {
    // the conservative corner on a unilateral tyre, the wheel thrown up at
    // 3 m/s: it leaves the road and lands again; the tyre's energy ½k_tδ²
    // (δ > 0) is smooth enough at δ = 0 that, with each switch located, the
    // total energy still holds to 1e-8 of the motion's
    let mut params = conservative_params();
    params.tire_contact = crate::multibody::params::TireContact::Unilateral;
    let model = Multibody::new(&params).unwrap();
    let settings = SimSettings {
        duration_s: 2.0,
        output_dt_s: 0.002,
        rtol: 1e-12,
        atol: 1e-14,
        max_steps_per_output: 1_000_000,
        initial: Some((Vector2::zeros(), Vector2::new(0.0, 3.0))),
    };
    let r = simulate(&model, &flat_road, &settings).unwrap();
    assert!(r.events.len() >= 2, "{:?}", r.events);
    for (i, e) in r.events.iter().enumerate() {
        assert_eq!(e.element, "tyre");
        assert_eq!(e.engaged, i % 2 == 1, "lift-offs and landings alternate");
    }
    let eq = &r.equilibrium;
    let rest = model.energy_j(&eq.motion, &eq.q, &Vector2::zeros(), 0.0);
    let e0 = r.samples[0].energy_j;
    let worst = r
        .samples
        .iter()
        .map(|s| (s.energy_j - e0).abs())
        .fold(0.0, f64::max);
    assert!(
        worst <= 1e-8 * (e0 - rest),
        "drift {worst:e} J of {} J",
        e0 - rest
    );
    // off the road the tyre carries nothing, on it never pulls
    let airborne = r
        .samples
        .iter()
        .filter(|s| s.q[0] + s.q[1] > 0.0)
        .inspect(|s| assert_eq!(s.tire_force_n + eq.tire_force_n, 0.0))
        .count();
    assert!(airborne > 0);
    assert!(
        r.samples
            .iter()
            .all(|s| s.tire_force_n + eq.tire_force_n >= 0.0)
    );
}

#[test]
fn a_run_that_comes_close_to_the_reach_completes() {
    // dropped at 3 m/s the body drives the wheel to within a few percent of
    // the reach; coarse tolerances (long trial steps that overshoot it)
    // must not stop the run
    let mut params = car_params();
    params.damper = crate::dynamics::damper::DamperLaw::Linear(3000.0);
    let model = Multibody::new(&params).unwrap();
    let limit = crate::kinematics::follow::Follower::new(model.geometry.linkage)
        .follow(2.0)
        .clamp
        .expect("2 m of bump is out of reach")
        .reached_m;
    let settings = SimSettings {
        duration_s: 0.5,
        output_dt_s: 0.01,
        rtol: 1e-6,
        atol: 1e-9,
        initial: Some((Vector2::zeros(), Vector2::new(-3.0, 3.0))),
        ..SimSettings::default()
    };
    let r = simulate(&model, &flat_road, &settings).expect("within reach");
    let peak = r.samples.iter().map(|s| s.q[1]).fold(f64::MIN, f64::max);
    assert!(peak > 0.9 * limit && peak < limit, "peak {peak} of {limit}");
}

#[test]
fn the_stops_engage_at_located_instants_and_energy_is_kept() {
    // the conservative corner with progressive bump and rebound stops on the
    // damper's length (20 mm and 25 mm from rest), the body dropped at
    // 1 m/s: the stops store ½ke² + ¼k₃e⁴, smooth enough at contact that
    // with each switch located the energy holds to 1e-8 of the motion's
    use crate::dynamics::nonlinear::elements::{Stop, Stops};
    let mut params = conservative_params();
    params.stops = Some(Stops {
        bump: Stop {
            travel_m: 0.02,
            rate_n_per_m: 2e5,
            cubic_n_per_m3: 1e8,
        },
        rebound: Stop {
            travel_m: 0.025,
            rate_n_per_m: 2e5,
            cubic_n_per_m3: 1e8,
        },
    });
    let model = Multibody::new(&params).unwrap();
    let settings = SimSettings {
        duration_s: 2.0,
        output_dt_s: 0.002,
        rtol: 1e-12,
        atol: 1e-14,
        max_steps_per_output: 1_000_000,
        initial: Some((Vector2::zeros(), Vector2::new(-1.0, 1.0))),
    };
    let r = simulate(&model, &flat_road, &settings).unwrap();
    let bumps: Vec<_> = r
        .events
        .iter()
        .filter(|e| e.element == "bump_stop")
        .collect();
    assert!(bumps.len() >= 2, "{:?}", r.events);
    for (i, e) in bumps.iter().enumerate() {
        assert_eq!(e.engaged, i % 2 == 0, "contacts and releases alternate");
    }
    let eq = &r.equilibrium;
    let rest = model.energy_j(&eq.motion, &eq.q, &Vector2::zeros(), 0.0);
    let e0 = r.samples[0].energy_j;
    let worst = r
        .samples
        .iter()
        .map(|s| (s.energy_j - e0).abs())
        .fold(0.0, f64::max);
    assert!(
        worst <= 1e-8 * (e0 - rest),
        "drift {worst:e} J of {} J",
        e0 - rest
    );
    // the stop force: the bump stop's law past its travel, nothing inside
    let st = params.stops.unwrap();
    for s in &r.samples {
        let m = model.motion_at(s.q[1]).unwrap();
        let compression = model.damper_reference_m - m.damper.length_m;
        let want = st.bump.force_and_slope(compression - st.bump.travel_m).0
            - st.rebound
                .force_and_slope(-compression - st.rebound.travel_m)
                .0;
        assert!((s.stop_force_n - want).abs() <= 1e-9 * want.abs().max(1.0));
    }
    assert!(r.samples.iter().any(|s| s.stop_force_n > 100.0));
    // at rest the stops are clear: the equilibrium is the one without them
    let free = Multibody::new(&conservative_params()).unwrap();
    let eq_free = crate::multibody::statics::static_equilibrium(&free).unwrap();
    assert_eq!(eq.q, eq_free.q);
    assert_eq!(eq.forces.stop_n, 0.0);
}

#[test]
fn small_amplitude_response_equals_the_linearised_models() {
    // The 3-D corner with gravity, preload, arm inertias, damper and tyre
    // damping over a 1 µm cosine bump: its displacements from rest against
    // M Δq̈ + C Δq̇ + K Δq = k_u u + c_u u̇ of eqs 25–27 integrated here agree
    // to 1e-4 of their peaks (the difference is the nonlinearity: it grows
    // in proportion to the amplitude, about 1.5e-5 of the body's peak here).
    let mut params = conservative_params();
    params.damper = crate::dynamics::damper::DamperLaw::Linear(3000.0);
    params.tire_damping_n_s_per_m = 150.0;
    let model = Multibody::new(&params).unwrap();
    let eq = crate::multibody::statics::static_equilibrium(&model).unwrap();
    let lin = crate::multibody::linear::linearise(&model, &eq);
    let (t0, d, h) = (0.02, 0.05, 1e-6);
    let w = 2.0 * std::f64::consts::PI / d;
    let height = move |t: f64| {
        if (t0..t0 + d).contains(&t) {
            (
                0.5 * h * (1.0 - (w * (t - t0)).cos()),
                0.5 * h * w * (w * (t - t0)).sin(),
            )
        } else {
            (0.0, 0.0)
        }
    };
    let road = move |t: f64| {
        let (height_m, rate_m_per_s) = height(t);
        RoadPoint {
            height_m,
            rate_m_per_s,
        }
    };
    let settings = SimSettings {
        duration_s: 0.4,
        rtol: 1e-12,
        atol: 1e-17,
        ..SimSettings::default()
    };
    let r = simulate(&model, &road, &settings).unwrap();
    let minv = lin.mass.try_inverse().unwrap();
    let mut linear = |t: f64, y: &nalgebra::DVector<f64>, dy: &mut nalgebra::DVector<f64>| {
        let (u, ud) = height(t);
        let (q, qd) = (Vector2::new(y[0], y[1]), Vector2::new(y[2], y[3]));
        let f = lin.road_stiffness_n_per_m * u + lin.road_damping_n_s_per_m * ud
            - lin.stiffness * q
            - lin.damping * qd;
        let a = minv * f;
        dy[0] = y[2];
        dy[1] = y[3];
        dy[2] = a[0];
        dy[3] = a[1];
    };
    let mut dp = crate::dynamics::dopri::DormandPrince::new(4, 1e-12, 1e-17, 1_000_000);
    let (mut t, mut y) = (0.0, nalgebra::DVector::zeros(4));
    let (mut worst, mut peak) = ([0.0f64; 2], [0.0f64; 2]);
    for s in &r.samples {
        if s.t_s > t {
            dp.integrate_to(&mut linear, &mut t, &mut y, s.t_s).unwrap();
        }
        let dq = s.q - eq.q;
        for i in 0..2 {
            worst[i] = worst[i].max((dq[i] - y[i]).abs());
            peak[i] = peak[i].max(y[i].abs());
        }
    }
    for i in 0..2 {
        assert!(peak[i] > 1e-8, "{peak:?}");
        assert!(
            worst[i] <= 1e-4 * peak[i],
            "dof {i}: {} of {}",
            worst[i],
            peak[i]
        );
    }
}
