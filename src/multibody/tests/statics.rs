//! The static equilibrium: the upright's balance (joint forces, tyre force
//! and weight sum to zero), the body's and each arm's, virtual work against
//! Newton, the free length from the design-pose equilibrium, a given free length.

use super::{car_params, conservative_params};
use crate::multibody::model::Multibody;
use crate::multibody::motion::UPRIGHT;
use crate::multibody::params::{MultibodyParams, Part};
use crate::multibody::statics::static_equilibrium;
use nalgebra::Vector3;

#[test]
fn joint_forces_on_the_upright_tyre_force_and_its_weight_sum_to_zero() {
    let mut upper = car_params();
    // the spring and damper on the upper arm instead
    let c = &mut upper.corner;
    c.spring_arm = crate::kinematics::SpringArm::Upper;
    c.spring_lower = super::p(-0.02, 0.60, 0.51);
    c.spring_upper = super::p(-0.02, 0.55, 0.80);
    c.damper_lower = super::p(-0.03, 0.61, 0.51);
    c.damper_upper = super::p(-0.03, 0.56, 0.82);
    for params in [car_params(), conservative_params(), upper] {
        let model = Multibody::new(&params).unwrap();
        let eq = static_equilibrium(&model).unwrap();
        let j = &eq.joint_forces;
        let weight = Vector3::z() * (-params.gravity_m_s2 * params.upright.mass_kg);
        let sum = j.lca_outer_n + j.uca_outer_n - j.tierod_unit * j.tierod_n
            + Vector3::z() * eq.tire_force_n
            + weight;
        assert!(sum.amax() < 1e-9, "upright force balance off by {sum:?} N");
        assert!(
            j.residual < 1e-9,
            "balance equations residual {}",
            j.residual
        );
        // the moments about the wheel centre balance too
        let m = &eq.motion;
        let w = m.wheel_center.p;
        let moment = (m.lca_outer.p - w).cross(&j.lca_outer_n)
            + (m.uca_outer.p - w).cross(&j.uca_outer_n)
            + (m.tierod_outer.p - w).cross(&(-j.tierod_unit * j.tierod_n))
            + (m.parts[UPRIGHT].com.p - w).cross(&weight);
        assert!(moment.amax() < 1e-9, "upright moment {moment:?} N·m");
        // the tyre carries the whole weight
        let total = params.gravity_m_s2 * model.total_mass_kg();
        assert!((eq.tire_force_n - total).abs() < 1e-9 * total);
        // the body's vertical balance: its weight against the pivots, spring, damper, rack
        let body = -(j.lca_front_n + j.lca_rear_n + j.uca_front_n + j.uca_rear_n)
            + m.spring.unit * eq.spring_force_n
            + j.tierod_unit * j.tierod_n;
        let net = body.z - params.gravity_m_s2 * params.body_mass_kg;
        assert!(net.abs() < 1e-8, "body vertical balance off by {net} N");
    }
}

#[test]
fn virtual_work_gives_the_newton_spring_force() {
    // δW = −g Σ mᵢ δzᵢ + F_t δs + F_s δL = 0 for a virtual δs (body held):
    // F_s = (g Σ mᵢ dzᵢ/ds − F_t)/(dL/ds), the rates by central differences
    // of exactly solved poses — no Jacobian of the model used.
    let params = car_params();
    let model = Multibody::new(&params).unwrap();
    let eq = static_equilibrium(&model).unwrap();
    let h = 1e-5;
    let (a, b) = (
        model.motion_at(eq.wheel_travel_m + h).unwrap(),
        model.motion_at(eq.wheel_travel_m - h).unwrap(),
    );
    let g = params.gravity_m_s2;
    let lifted: f64 = (0..3)
        .map(|i| a.parts[i].mass_kg * (a.parts[i].com.p.z - b.parts[i].com.p.z) / (2.0 * h))
        .sum();
    let dl = (a.spring.length_m - b.spring.length_m) / (2.0 * h);
    let virtual_work = (g * lifted - eq.tire_force_n) / dl;
    let rel = (virtual_work - eq.spring_force_n).abs() / eq.spring_force_n;
    assert!(
        rel < 1e-7,
        "virtual work {virtual_work} N vs Newton {} N",
        eq.spring_force_n
    );
    assert!(eq.spring_force_n > 0.0);
}

#[test]
fn without_a_free_length_the_design_pose_is_the_equilibrium() {
    let model = Multibody::new(&car_params()).unwrap();
    assert!(model.free_length_from_equilibrium);
    let eq = static_equilibrium(&model).unwrap();
    assert!(
        eq.wheel_travel_m.abs() < 1e-12,
        "travel {}",
        eq.wheel_travel_m
    );
    let design_length =
        (model.params.corner.spring_upper - model.params.corner.spring_lower).norm();
    assert!((eq.spring_length_m - design_length).abs() < 1e-12);
    // the spring's deflection carries its force through the table
    let law = &model.params.spring.law;
    assert!((law.force_n(eq.free_length_m - eq.spring_length_m) - eq.spring_force_n).abs() < 1e-9);
}

#[test]
fn a_longer_free_length_sits_the_corner_higher_with_the_same_spring_force_balance() {
    let mut params = car_params();
    let base = Multibody::new(&params).unwrap();
    params.spring.free_length_m = Some(base.free_length_m + 0.01);
    let model = Multibody::new(&params).unwrap();
    let eq = static_equilibrium(&model).unwrap();
    // a longer spring pushes the wheel down (rebound, s < 0)
    assert!(eq.wheel_travel_m < -0.005, "travel {}", eq.wheel_travel_m);
    assert!(eq.residual_n.abs() < 1e-6);
    // the balance along s holds there with the analytic motion ratio (eq 23)
    let m = &eq.motion;
    let g = params.gravity_m_s2;
    let lifted: f64 = m.parts.iter().map(|p| p.mass_kg * p.com.v.z).sum();
    let balance = g * (model.total_mass_kg() - lifted) + eq.spring_force_n * m.spring.rate;
    assert!(balance.abs() < 1e-7, "{balance}");
}

#[test]
fn thesis_corner_joint_forces_match_the_planar_closed_form() {
    // Massless level arms, the spring vertical at the middle of the lower
    // arm, the upright's mass at the wheel centre, everything in the plane
    // x = 0 but the tie rod (at x = −0.15, along y). Then:
    // - the upper arm, level and massless, takes no vertical force at A;
    // - the lower arm about its axis: F_s·ℓ/2 = F_B,z·ℓ, and the upright's
    //   vertical balance F_t = m_u g + F_s/2 with F_t = g(m_b + m_u):
    //   F_s = 2 g m_b, the arm pushes the upright down with g m_b at B;
    // - the tie rod is the only force off x = 0 along y: no moment about z
    //   leaves it slack, τ = 0;
    // - moments about the x axis through B: h_A·F_A,y = (W − B)_y·g m_b;
    //   F_B,y = −F_A,y;
    // - every revolute reaction splits half and half (all loads at x = 0,
    //   midway between the pivots).
    let c = super::thesis();
    let (mb, mw, g) = (750.0, 50.0, 9.81);
    let mut params = MultibodyParams::with_defaults(&c, mb, mw, 0.0, 340e3, 235e3, g);
    params.lower_arm = Part::massless(c.lca_outer);
    params.upper_arm = Part::massless(c.uca_outer);
    let model = Multibody::new(&params).unwrap();
    let eq = static_equilibrium(&model).unwrap();
    let j = &eq.joint_forces;
    let tol = 1e-9 * g * (mb + mw);
    assert!((eq.spring_force_n - 2.0 * g * mb).abs() < tol);
    let h_a = c.uca_outer.z - c.lca_outer.z;
    let f_ay = (c.wheel_center.y - c.lca_outer.y) * g * mb / h_a;
    let close = |got: &Vector3<f64>, want: Vector3<f64>, what: &str| {
        assert!((got - want).amax() < tol, "{what}: {got:?} vs {want:?}");
    };
    close(&j.uca_outer_n, Vector3::new(0.0, f_ay, 0.0), "A");
    close(&j.lca_outer_n, Vector3::new(0.0, -f_ay, -g * mb), "B");
    assert!(j.tierod_n.abs() < tol, "tie rod {}", j.tierod_n);
    close(
        &j.uca_front_n,
        Vector3::new(0.0, f_ay / 2.0, 0.0),
        "uca_front",
    );
    close(
        &j.uca_rear_n,
        Vector3::new(0.0, f_ay / 2.0, 0.0),
        "uca_rear",
    );
    // the lower arm: B's reaction and the spring's push, F_s ẑ − (−F_B)
    let lower = Vector3::new(0.0, -f_ay, g * mb) / 2.0;
    close(&j.lca_front_n, lower, "lca_front");
    close(&j.lca_rear_n, lower, "lca_rear");
}
