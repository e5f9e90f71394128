//! The 3-D animation driven by the exact kinematics,
//! checked against the hardpoints as the scene files write them (read here
//! with a TOML parser, not through the program): at every frame of every
//! model's time response the drawn A-arm members keep their lengths, the
//! ball joints, tie rod and upright keep theirs, the ball joints lie on
//! circles about their arms' pivot axes, and the drawn wheel centre is as
//! far above its design height, relative to the body, as the response's
//! wheel coordinate is above its body coordinate; at zero travel the drawing
//! is the design. Beyond the linkage's reach the animation clamps and says
//! so once.

use crate::util::{repo_root, run_in};
use nalgebra::{DVector, Vector3};
use std::collections::HashMap;
use std::ops::ControlFlow;
use wishbone::drawing::exact_rig::{ExactLines, exact_lines};
use wishbone::drawing::{ExactAnimation, ExactRig, PartKind, exact_parts, exact_rig, exact_state};
use wishbone::dynamics::{Observer, Sample, simulate};
use wishbone::scene::build::{SolvedModel, road_input, solve_scene};
use wishbone::scene::{SceneKind, WishboneScene, load};

type V = Vector3<f64>;

/// The `[hardpoints]` points of a scene file, by name without `_m`.
fn hardpoints(file: &str) -> HashMap<String, V> {
    let text = std::fs::read_to_string(repo_root().join("scenes").join(file)).unwrap();
    let doc: toml::Table = text.parse().unwrap();
    let h = doc["hardpoints"].as_table().unwrap();
    h.iter()
        .filter_map(|(k, v)| {
            let a = v.as_array()?;
            let f = |i: usize| a[i].as_float().unwrap();
            Some((
                k.trim_end_matches("_m").to_string(),
                V::new(f(0), f(1), f(2)),
            ))
        })
        .collect()
}

fn scene(file: &str) -> (WishboneScene, Vec<SolvedModel>) {
    let scene = load(&repo_root().join("scenes").join(file), &[]).unwrap();
    let models = solve_scene(&scene).unwrap();
    let SceneKind::DoubleWishbone(s) = scene.kind else {
        panic!("{file} is a wishbone scene")
    };
    (*s, models)
}

fn v(p: &[f64; 3]) -> V {
    V::new(p[0], p[1], p[2])
}

/// Keeps q at 50 Hz.
struct Frames(Vec<DVector<f64>>, f64);

impl Observer for Frames {
    fn observe(&mut self, s: &Sample) -> ControlFlow<()> {
        if s.t_s >= self.1 - 1e-9 {
            self.0.push(s.q.clone());
            self.1 += 0.02;
        }
        ControlFlow::Continue(())
    }
}

/// The response of `m` to the scene's road at `speed_kmh`, at 50 Hz.
fn response(s: &WishboneScene, m: &SolvedModel, speed_kmh: f64) -> Vec<DVector<f64>> {
    let spec = s.simulation.spec();
    let mut f = Frames(Vec::new(), 0.0);
    simulate(&m.model, &road_input(&s.road, speed_kmh), &spec, &mut f).unwrap();
    f.0
}

/// Every check of one drawn frame against the file's hardpoints `h`.
fn check_frame(h: &HashMap<String, V>, l: &ExactLines, body_m: f64, travel_m: f64, what: &str) {
    let lift = V::new(0.0, 0.0, body_m);
    let d = |a: &str, b: &str| (h[a] - h[b]).norm();
    let tol = 1e-9;
    let (a, b) = (v(l.upper[0].last().unwrap()), v(l.lower[0].last().unwrap()));
    for (arm, front, rear, outer, joint) in [
        (&l.upper, "uca_front", "uca_rear", "uca_outer", a),
        (&l.lower, "lca_front", "lca_rear", "lca_outer", b),
    ] {
        for (member, pivot) in arm.iter().zip([front, rear]) {
            let (p0, p1) = (v(&member[0]), v(member.last().unwrap()));
            assert!(
                (p0 - (h[pivot] + lift)).norm() < tol,
                "{what}: {pivot} moved"
            );
            assert!(
                ((p1 - p0).norm() - d(outer, pivot)).abs() < tol,
                "{what}: member {pivot}–{outer} is {} m, the hardpoints give {} m",
                (p1 - p0).norm(),
                d(outer, pivot)
            );
            assert!((p1 - joint).norm() < tol, "{what}: the two members meet");
        }
        // on the circle about the pivot axis through the design joint
        let u = (h[rear] - h[front]).normalize();
        let (now, design) = (joint - lift - h[front], h[outer] - h[front]);
        let radius = |r: V| (r - u * u.dot(&r)).norm();
        assert!(
            (radius(now) - radius(design)).abs() < tol,
            "{what}: {outer} off its circle"
        );
        assert!(
            (u.dot(&now) - u.dot(&design)).abs() < tol,
            "{what}: {outer} left its plane"
        );
    }
    let moved = |name: &str| {
        let p = h[name];
        v(&l.wheel.apply(&[p.x, p.y, p.z]))
    };
    // the upright carries the ball joints and the wheel rigidly
    assert!((moved("uca_outer") - a).norm() < tol && (moved("lca_outer") - b).norm() < tol);
    let t = v(&l.tie_rod[1]);
    assert!(
        (moved("tierod_outer") - t).norm() < tol,
        "{what}: tie rod end"
    );
    assert!(((a - b).norm() - d("uca_outer", "lca_outer")).abs() < tol);
    assert!((v(&l.tie_rod[0]) - (h["tierod_inner"] + lift)).norm() < tol);
    assert!(((t - v(&l.tie_rod[0])).norm() - d("tierod_outer", "tierod_inner")).abs() < tol);
    assert!(((t - b).norm() - d("tierod_outer", "lca_outer")).abs() < tol);
    assert!(((t - a).norm() - d("tierod_outer", "uca_outer")).abs() < tol);
    let w = moved("wheel_center");
    assert!(((w - b).norm() - d("wheel_center", "lca_outer")).abs() < tol);
    assert!(((w - a).norm() - d("wheel_center", "uca_outer")).abs() < tol);
    // the wheel centre rises, relative to the body, by the response's wheel − body
    let rise = w.z - h["wheel_center"].z - body_m;
    assert!(
        (rise - travel_m).abs() < tol,
        "{what}: wheel centre {rise} m above design relative to the body, the response says {travel_m} m"
    );
    // the spring runs from its seat to the body's spring top
    assert!((v(&l.spring[1]) - (h["spring_upper"] + lift)).norm() < tol);
}

#[test]
fn every_frame_of_the_thesis_response_keeps_the_hardpoints_constraint_lengths() {
    let h = hardpoints("thesis.toml");
    let (s, models) = scene("thesis.toml");
    let rig = exact_rig(&s);
    for m in &models {
        let out = m.model.outputs.as_ref().unwrap();
        for &speed in &s.speeds_kmh {
            let frames = response(&s, m, speed);
            assert_eq!(frames.len(), 251);
            let mut anim = ExactAnimation::new(&rig, m, "test");
            let mut largest: f64 = 0.0;
            for (k, q) in frames.iter().enumerate() {
                let st = anim.state(q, 1.0, s.view.magnification, || format!("frame {k}"));
                let travel = q[out.wheel_dof] - q[out.body_dof];
                largest = largest.max(travel.abs());
                assert!(st.clamp.is_none());
                assert_eq!(st.body_dz_m, q[out.body_dof]);
                let what = format!("{} at {speed} km/h, frame {k}", m.model.name);
                check_frame(&h, &exact_lines(&rig, &st), q[out.body_dof], travel, &what);
            }
            assert!(largest > 5e-3, "the response moves the wheel ({largest} m)");
            assert!(anim.take_warning().is_none());
        }
    }
}

#[test]
fn the_passenger_car_corner_keeps_its_lengths_through_80_mm_of_bump_and_rebound() {
    let h = hardpoints("passenger_car.toml");
    let (s, models) = scene("passenger_car.toml");
    let rig = exact_rig(&s);
    for m in &models {
        let out = m.model.outputs.as_ref().unwrap();
        let mut anim = ExactAnimation::new(&rig, m, "test");
        for k in 0..400 {
            let t = k as f64 * 0.01;
            let mut q = DVector::zeros(m.model.dof_count());
            q[out.body_dof] = 0.03 * (3.0 * t).sin();
            q[out.wheel_dof] = q[out.body_dof] + 0.08 * (5.0 * t).sin();
            let st = anim.state(&q, 1.0, 1.0, || format!("{t}"));
            let what = format!("{} frame {k}", m.model.name);
            check_frame(
                &h,
                &exact_lines(&rig, &st),
                q[out.body_dof],
                0.08 * (5.0 * t).sin(),
                &what,
            );
        }
    }
}

fn arm_ends(rig: &ExactRig, st: &wishbone::drawing::ExactState, kind: PartKind) -> Vec<[f64; 3]> {
    exact_parts(rig, st, Some(0.0))
        .into_iter()
        .filter(|p| p.kind == kind)
        .flat_map(|p| [p.points[0], *p.points.last().unwrap()])
        .collect()
}

#[test]
fn at_zero_travel_the_drawing_is_the_design() {
    for file in ["thesis.toml", "passenger_car.toml"] {
        let h = hardpoints(file);
        let (s, models) = scene(file);
        let rig = exact_rig(&s);
        for m in &models {
            let zero = DVector::zeros(m.model.dof_count());
            let st = exact_state(&rig, m, &mut rig.follower(), &zero, 1.0, 20.0);
            let p = &st.pose;
            for (name, got) in [
                ("lca_outer", p.lca_outer),
                ("uca_outer", p.uca_outer),
                ("tierod_outer", p.tierod_outer),
                ("tierod_inner", p.tierod_inner),
                ("wheel_center", p.wheel_center),
                ("spindle_inner", p.spindle_inner),
                ("spring_lower", p.spring_lower),
            ] {
                assert!(
                    (got - h[name]).norm() < 1e-12,
                    "{file} {name}: {got} vs {}",
                    h[name]
                );
            }
            // the CPU renderer's arms (animate) run from the pivots to the design joints
            let want = |a: &str, b: &str, c: &str| {
                [h[a], h[c], h[b], h[c]].map(|p| [p.x, p.y, p.z]).to_vec()
            };
            for (kind, names) in [
                (PartKind::LowerArm, ["lca_front", "lca_rear", "lca_outer"]),
                (PartKind::UpperArm, ["uca_front", "uca_rear", "uca_outer"]),
            ] {
                let got = arm_ends(&rig, &st, kind);
                let want = want(names[0], names[1], names[2]);
                assert_eq!(got.len(), want.len(), "{file}: two members per arm");
                for (g, w) in got.iter().zip(&want) {
                    assert!(
                        (v(g) - v(w)).norm() < 1e-12,
                        "{file} {kind:?}: {g:?} vs {w:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn beyond_reach_the_animation_clamps_and_warns_once_naming_the_travel() {
    let (s, models) = scene("thesis.toml");
    let rig = exact_rig(&s);
    let m = models.iter().find(|m| m.model.name == "rigid").unwrap();
    let out = m.model.outputs.as_ref().unwrap();
    let mut anim = ExactAnimation::new(&rig, m, "model `rigid` at 80 km/h");
    let mut q = DVector::zeros(2);
    // both 0.4 m arms level at design: the wheel cannot rise more than 0.4 m
    q[out.wheel_dof] = 0.6;
    let st = anim.state(&q, 1.0, 1.0, || "t = 1.000 s".into());
    let c = st.clamp.clone().expect("0.6 m is beyond reach");
    assert!(c.reached_m > 0.399 && c.reached_m < 0.4, "{c:?}");
    assert_eq!(st.travel_m, c.reached_m);
    let w = anim.take_warning().expect("a warning");
    for part in [
        "model `rigid` at 80 km/h",
        "+600.0 mm",
        "t = 1.000 s",
        "over centre",
        "+400.0 mm",
    ] {
        assert!(w.contains(part), "{w}");
    }
    anim.state(&q, 1.0, 1.0, || "later".into());
    assert!(anim.take_warning().is_none(), "warned once");
    // the drawn geometry at the clamp is still exact
    let h = hardpoints("thesis.toml");
    check_frame(&h, &exact_lines(&rig, &st), 0.0, c.reached_m, "clamped");
    // back within reach the animation follows the response again
    q[out.wheel_dof] = 0.05;
    let back = anim.state(&q, 1.0, 1.0, || "back".into());
    assert!(back.clamp.is_none());
    check_frame(&h, &exact_lines(&rig, &back), 0.0, 0.05, "back");
}

#[test]
fn animate_warns_when_the_response_travel_is_beyond_reach() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_in(
        dir.path(),
        &[
            "animate",
            "--response",
            "rigid:80",
            "--out",
            "r.gif",
            "--fps",
            "10",
            "--size",
            "160x90",
            "--set",
            "road.amplitude_m=0.6",
            "--set",
            "simulation.duration_s=0.5",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8_lossy(&out.stderr);
    let warnings: Vec<&str> = err
        .lines()
        .filter(|l| l.contains("beyond the linkage's reach"))
        .collect();
    assert_eq!(warnings.len(), 1, "{err}");
    assert!(
        warnings[0].starts_with("warning: model `rigid` at 80 km/h"),
        "{err}"
    );
}
