//! The exact-kinematic drawing of one suspension: each frame the
//! wheel's vertical displacement relative to the body (wheel minus body
//! coordinate of the model) drives the 3-D linkage of
//! [`crate::kinematics`], continued from the previous frame
//! ([`Follower`]), so the A-arms turn about their pivot axes and the
//! upright (ball joints, spindle, steering arm), tie rod, spring and damper
//! ends and the wheel are where the hardpoints put them at any amplitude.
//! The body translates with its own coordinate. An FE model's link bending
//! (thesis eq 3.4, magnified as the scene says) is added on the exact arm
//! lines: the member displacement off the chord between its end
//! displacements, in the front-view plane the FE model lives in (Fig. 3.5).
//!
//! Points are `[x, y, z]` in m (ISO 8855: x forward, y left, z up) in the
//! model's frame: the body frame of the kinematics moved up by the body
//! coordinate. No viewer types.

use super::parts::{P3, Profile, fe_profile, profile_at};
use super::rig::FrontRig;
use crate::kinematics::Corner;
use crate::kinematics::SpringArm;
use crate::kinematics::corner::Point;
use crate::kinematics::follow::{Clamp, Follower};
use crate::kinematics::solver::{Input, Linkage, Pose, State};
use crate::model::ModelKind;
use crate::scene::WishboneScene;
use crate::scene::build::SolvedModel;
use nalgebra::{DVector, UnitQuaternion, Vector3};

/// The fixed data of an exact drawing: the 3-D corner, its linkage and the
/// front-view drawing data (body box, coil, spring seat fraction).
#[derive(Debug, Clone, Copy)]
pub struct ExactRig {
    /// Front-view drawing data (body box, coil, the FE plane).
    pub front: FrontRig,
    /// The hardpoints at design.
    pub corner: Corner,
    /// The linkage solved each frame.
    pub linkage: Linkage,
}

/// The exact rig of scene `s`.
pub fn exact_rig(s: &WishboneScene) -> ExactRig {
    ExactRig {
        front: super::rig::front_rig(s),
        corner: s.corner,
        linkage: Linkage::new(&s.corner),
    }
}

impl ExactRig {
    /// A follower of this rig's linkage, at design.
    pub fn follower(&self) -> Follower {
        Follower::new(self.linkage)
    }
}

/// A point as `[x, y, z]`.
pub fn p3(p: &Point) -> P3 {
    [p.x, p.y, p.z]
}

fn up(p: &Point, dz: f64) -> P3 {
    [p.x, p.y, p.z + dz]
}

/// One exactly drawn state.
#[derive(Debug, Clone)]
pub struct ExactState {
    /// Body displacement, m, up positive.
    pub body_dz_m: f64,
    /// The wheel's displacement relative to the body the model asks for, m.
    pub asked_travel_m: f64,
    /// The travel drawn, m: the asked one unless out of reach.
    pub travel_m: f64,
    /// The linkage's configuration.
    pub state: State,
    /// Every linkage point in the body frame.
    pub pose: Pose,
    /// The upper arm's drawn bending off its chord (Δy, Δz) along ξ, m (zero for rigid arms).
    pub upper_bend: Profile,
    /// The lower arm's drawn bending.
    pub lower_bend: Profile,
    /// Set when the asked travel is beyond the linkage's reach.
    pub clamp: Option<Clamp>,
}

fn straight() -> Profile {
    vec![(0.0, [0.0; 2]), (1.0, [0.0; 2])]
}

/// The exact state of `m` at coordinates `q`: body and wheel motion ×
/// `rigid_scale` (the wheel-minus-body travel drives `follower`), FE link
/// bending off the chord × `bend_scale`.
pub fn exact_state(
    rig: &ExactRig,
    m: &SolvedModel,
    follower: &mut Follower,
    q: &DVector<f64>,
    rigid_scale: f64,
    bend_scale: f64,
) -> ExactState {
    let out = m
        .model
        .outputs
        .as_ref()
        .expect("a quarter-car model has outputs");
    let body = rigid_scale * q[out.body_dof];
    let travel = rigid_scale * (q[out.wheel_dof] - q[out.body_dof]);
    let (upper_bend, lower_bend) = match (&m.layout, m.model.kind) {
        (Some(layout), ModelKind::Frame) => {
            let q_all = layout.expand(q);
            (
                fe_profile(layout, "upper", &q_all, 0.0, bend_scale),
                fe_profile(layout, "lower", &q_all, 0.0, bend_scale),
            )
        }
        _ => (straight(), straight()),
    };
    state_at(rig, follower, body, travel, upper_bend, lower_bend)
}

/// The exact state at body displacement `body_dz_m` and wheel-minus-body
/// travel `travel_m`, with the arms' drawn bending.
pub fn state_at(
    rig: &ExactRig,
    follower: &mut Follower,
    body_dz_m: f64,
    travel_m: f64,
    upper_bend: Profile,
    lower_bend: Profile,
) -> ExactState {
    let f = follower.follow(travel_m);
    let pose = rig.linkage.pose(
        &f.state,
        &Input {
            travel_m: f.travel_m,
            ..Input::default()
        },
    );
    ExactState {
        body_dz_m,
        asked_travel_m: travel_m,
        travel_m: f.travel_m,
        state: f.state,
        pose,
        upper_bend,
        lower_bend,
        clamp: f.clamp,
    }
}

/// The design state (zero travel, no bending).
pub fn design_state(rig: &ExactRig) -> ExactState {
    state_at(rig, &mut rig.follower(), 0.0, 0.0, straight(), straight())
}

/// A rigid motion `p ↦ R·p + t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidMotion {
    /// R.
    pub rotation: UnitQuaternion<f64>,
    /// t, m.
    pub translation: Vector3<f64>,
}

impl RigidMotion {
    /// The moved point.
    pub fn apply(&self, p: &P3) -> P3 {
        let q = self.rotation * Vector3::new(p[0], p[1], p[2]) + self.translation;
        [q.x, q.y, q.z]
    }
}

/// The drawn geometry of one state that moves, in the model's frame.
#[derive(Debug, Clone)]
pub struct ExactLines {
    /// The upper A-arm: front pivot → ball joint A, rear pivot → A, bent.
    pub upper: [Vec<P3>; 2],
    /// The lower A-arm: front pivot → ball joint B, rear pivot → B, bent.
    pub lower: [Vec<P3>; 2],
    /// The spring's seat on its arm (with the arm's bending) and on the body.
    pub spring: [P3; 2],
    /// The damper's ends, where they differ from the spring's.
    pub damper: Option<[P3; 2]>,
    /// The tie rod: rack end, steering-arm end.
    pub tie_rod: [P3; 2],
    /// The upright's motion from design (it carries the wheel): every
    /// upright and wheel point at design maps through it.
    pub wheel: RigidMotion,
}

/// A point at `xi` along the member from `inner` to `outer`, with the
/// arm's drawn bending (front-view plane: Δy, Δz) there.
pub fn member_point(inner: &P3, outer: &P3, bend: &Profile, xi: f64) -> P3 {
    let d = profile_at(bend, xi);
    [
        inner[0] + xi * (outer[0] - inner[0]),
        inner[1] + xi * (outer[1] - inner[1]) + d[0],
        inner[2] + xi * (outer[2] - inner[2]) + d[1],
    ]
}

fn member(inner: P3, outer: P3, bend: &Profile) -> Vec<P3> {
    bend.iter()
        .map(|&(xi, _)| member_point(&inner, &outer, bend, xi))
        .collect()
}

/// The moving geometry of `st` on `rig`.
pub fn exact_lines(rig: &ExactRig, st: &ExactState) -> ExactLines {
    let c = &rig.corner;
    let (p, bz) = (&st.pose, st.body_dz_m);
    let (a, b) = (up(&p.uca_outer, bz), up(&p.lca_outer, bz));
    let upper = [
        member(up(&c.uca_front, bz), a, &st.upper_bend),
        member(up(&c.uca_rear, bz), a, &st.upper_bend),
    ];
    let lower = [
        member(up(&c.lca_front, bz), b, &st.lower_bend),
        member(up(&c.lca_rear, bz), b, &st.lower_bend),
    ];
    // the spring's arm seat carries that arm's bending at the seat fraction
    let bend = match c.spring_arm {
        SpringArm::Lower => &st.lower_bend,
        SpringArm::Upper => &st.upper_bend,
    };
    // (a seat on a rocker does not bend with an arm)
    let d = if c.rocker.is_some() {
        [0.0, 0.0]
    } else {
        profile_at(bend, rig.front.seat_fraction)
    };
    let seat = up(&p.spring_lower, bz);
    let seat = [seat[0], seat[1] + d[0], seat[2] + d[1]];
    let damper_differs = c.damper_lower != c.spring_lower || c.damper_upper != c.spring_upper;
    let rotation = st.state.upright;
    let translation = p.lca_outer + Vector3::new(0.0, 0.0, bz) - rotation * c.lca_outer;
    ExactLines {
        upper,
        lower,
        spring: [seat, up(&c.spring_upper, bz)],
        damper: damper_differs.then(|| {
            let e = up(&p.damper_lower, bz);
            [[e[0], e[1] + d[0], e[2] + d[1]], up(&c.damper_upper, bz)]
        }),
        tie_rod: [up(&p.tierod_inner, bz), up(&p.tierod_outer, bz)],
        wheel: RigidMotion {
            rotation,
            translation,
        },
    }
}

/// The upright at design as polylines: B → spindle → A (the upright), the
/// spindle to the wheel centre, and the steering arm to the tie rod end.
pub fn upright_at_design(c: &Corner) -> Vec<Vec<P3>> {
    let (a, b, s, w, t) = (
        p3(&c.uca_outer),
        p3(&c.lca_outer),
        p3(&c.spindle_inner),
        p3(&c.wheel_center),
        p3(&c.tierod_outer),
    );
    vec![vec![b, s, a], vec![s, w], vec![s, t]]
}

/// A circle of `radius_m` about `center` in the plane normal to `axis`,
/// `n` segments, closed; it starts at the top.
pub fn ring_about(center: &P3, axis: &P3, radius_m: f64, n: usize) -> Vec<P3> {
    let a = Vector3::new(axis[0], axis[1], axis[2]).normalize();
    let z = Vector3::z();
    let e1 = (z - a * a.dot(&z))
        .try_normalize(1e-9)
        .unwrap_or(Vector3::x());
    let e2 = a.cross(&e1);
    (0..=n)
        .map(|k| {
            let (s, co) = (std::f64::consts::TAU * k as f64 / n as f64).sin_cos();
            let v = e1 * co + e2 * s;
            [0, 1, 2].map(|i| center[i] + radius_m * v[i])
        })
        .collect()
}

/// The wheel at design: the tyre's inner and outer edge circles (`n`
/// segments each), the rim's two rings and its five spokes, about the spin
/// axis from `spindle_inner` to `wheel_center`.
pub struct WheelShape {
    /// Tyre edges: inboard, outboard.
    pub tire_edges: [Vec<P3>; 2],
    /// Rim rings and spokes.
    pub rim: Vec<Vec<P3>>,
}

/// The wheel of corner `c` at design.
pub fn wheel_at_design(c: &Corner, n: usize) -> WheelShape {
    let axis = c.spin_axis();
    let at = |k: f64| p3(&(c.wheel_center + axis * k));
    let ax = p3(&axis);
    let (w, r) = (c.tire_width_m, c.tire_radius_m);
    let rim_r = 0.62 * r;
    let face = at(0.45 * w);
    let mut rim = vec![
        ring_about(&face, &ax, rim_r, n),
        ring_about(&at(-0.45 * w), &ax, rim_r, n),
    ];
    let spokes = ring_about(&face, &ax, rim_r, 5);
    rim.extend(spokes.iter().take(5).map(|s| vec![face, *s]));
    WheelShape {
        tire_edges: [
            ring_about(&at(-0.5 * w), &ax, r, n),
            ring_about(&at(0.5 * w), &ax, r, n),
        ],
        rim,
    }
}

/// The body-fixed chassis at design: brackets from the body's inboard face
/// to each arm pivot and to the rack end of the tie rod, and the spring
/// tower; and the pivots drawn as dots (arm pivots, spring top).
pub struct Chassis {
    /// Bracket polylines.
    pub brackets: Vec<Vec<P3>>,
    /// Pivot dots: upper front, upper rear, lower front, lower rear, spring top.
    pub pivots: [P3; 5],
}

/// The chassis of `rig` at design.
pub fn chassis_at_design(rig: &ExactRig) -> Chassis {
    let c = &rig.corner;
    let face = rig.front.body_face_m();
    let to_face = |p: &Point| vec![[p.x, face, p.z], p3(p)];
    let mut brackets: Vec<Vec<P3>> = [
        c.uca_front,
        c.uca_rear,
        c.lca_front,
        c.lca_rear,
        c.tierod_inner,
    ]
    .iter()
    .map(to_face)
    .collect();
    let top = c.spring_upper;
    let r = rig.front.coil_radius_m;
    brackets.push(vec![
        [top.x, face, top.z + 0.02],
        [top.x, top.y.max(face) + r, top.z + 0.02],
    ]);
    Chassis {
        brackets,
        pivots: [
            p3(&c.uca_front),
            p3(&c.uca_rear),
            p3(&c.lca_front),
            p3(&c.lca_rear),
            p3(&c.spring_upper),
        ],
    }
}

#[cfg(test)]
mod tests;
