//! The exact drawing against its own definitions: the wheel's rigid motion
//! carries every upright point of the design to the solved pose, the FE
//! bending vanishes at the member ends, and the tyre circles are normal to
//! the spin axis.

use super::*;
use crate::scene::build::solve_scene;
use crate::scene::{SceneKind, load_embedded_thesis};

fn dist(a: &P3, b: &P3) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

fn thesis() -> (WishboneScene, Vec<SolvedModel>) {
    let scene = load_embedded_thesis(&[]).unwrap();
    let models = solve_scene(&scene).unwrap();
    let SceneKind::DoubleWishbone(s) = scene.kind else {
        panic!("a wishbone scene")
    };
    (*s, models)
}

#[test]
fn the_wheel_motion_carries_the_design_upright_onto_the_pose() {
    let (s, models) = thesis();
    let rig = exact_rig(&s);
    let c = &rig.corner;
    for m in &models {
        let n = m.model.dof_count();
        let mut f = rig.follower();
        for k in 0..40 {
            let q = DVector::from_fn(n, |i, _| 0.03 * ((k as f64) * 0.3 + i as f64).sin());
            let st = exact_state(&rig, m, &mut f, &q, 1.0, 20.0);
            let l = exact_lines(&rig, &st);
            let bz = st.body_dz_m;
            for (design, now) in [
                (c.lca_outer, st.pose.lca_outer),
                (c.uca_outer, st.pose.uca_outer),
                (c.tierod_outer, st.pose.tierod_outer),
                (c.wheel_center, st.pose.wheel_center),
                (c.spindle_inner, st.pose.spindle_inner),
            ] {
                assert!(dist(&l.wheel.apply(&p3(&design)), &up(&now, bz)) < 1e-12);
            }
            // the members end on the exact pivots and joints, bent or not
            for (arm, joint) in [(&l.upper, st.pose.uca_outer), (&l.lower, st.pose.lca_outer)] {
                for member in arm {
                    assert!(dist(member.last().unwrap(), &up(&joint, bz)) < 1e-12);
                }
            }
            assert!(dist(&l.lower[0][0], &up(&c.lca_front, bz)) < 1e-12);
            assert!(dist(&l.upper[1][0], &up(&c.uca_rear, bz)) < 1e-12);
            assert!(dist(&l.tie_rod[0], &up(&c.tierod_inner, bz)) < 1e-12);
        }
    }
}

#[test]
fn fe_bending_is_the_shape_function_deflection_off_the_chord() {
    let (s, models) = thesis();
    let rig = exact_rig(&s);
    let fe = crate::scene::build::find(&models, crate::model_id::ModelId::Fe).unwrap();
    let layout = fe.layout.as_ref().unwrap();
    let q = DVector::from_fn(fe.model.dof_count(), |i, _| 1e-3 * ((i as f64) * 1.3).cos());
    let st = exact_state(&rig, fe, &mut rig.follower(), &q, 1.0, 20.0);
    let q_all = layout.expand(&q);
    // the spring seat node: its FE displacement off the lower chord, × 20, is added at the seat
    let node = |name: &str| layout.nodes.iter().position(|n| n.name == name).unwrap();
    let d = |n| layout.node_displacement(node(n), &q_all);
    let (i, o, seat) = (d("lower_inner"), d("lower_outer"), d("spring_seat"));
    let f = rig.front.seat_fraction;
    let want = [0, 1].map(|k| 20.0 * (seat[k] - (i[k] + f * (o[k] - i[k]))));
    let l = exact_lines(&rig, &st);
    let exact_seat = up(&st.pose.spring_lower, st.body_dz_m);
    for k in 0..2 {
        assert!((l.spring[0][k + 1] - exact_seat[k + 1] - want[k]).abs() < 1e-12);
    }
    assert!(want[1].abs() > 1e-6, "the test shape bends the arm");
}

#[test]
fn the_tyre_circles_are_normal_to_the_spin_axis() {
    let (s, _) = thesis();
    let c = s.corner;
    let w = wheel_at_design(&c, 24);
    let axis = c.spin_axis();
    for (edge, off) in w.tire_edges.iter().zip([-0.5, 0.5]) {
        let centre = c.wheel_center + axis * (off * c.tire_width_m);
        for p in edge {
            let v = Point::new(p[0], p[1], p[2]) - centre;
            assert!(v.dot(&axis).abs() < 1e-12);
            assert!((v.norm() - c.tire_radius_m).abs() < 1e-12);
        }
    }
}
