//! The parts of one drawn suspension state in 3-D (x forward, y left, z up,
//! m): what the viewer's 3-D view shows (`viz::scene3d`), as plain polylines
//! and polygons. Rigid models move their arms straight between body and
//! wheel (thesis eq 3.26); FE models bend them through the element shape
//! functions (eq 3.4), magnified off the chord between the true end
//! displacements.

use super::coil::helix;
use super::rig::FrontRig;
use crate::fe::layout::FrameLayout;
use crate::model::ModelKind;
use crate::scene::build::SolvedModel;
use nalgebra::DVector;
use std::f64::consts::TAU;

/// A point in the vehicle frame, m.
pub type P3 = [f64; 3];

/// Polyline samples per coil turn of the drawn spring.
pub const COIL_SAMPLES_PER_TURN: usize = 24;

/// What a part is (it picks the colour and the stroke).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PartKind {
    /// The sprung mass, a box.
    Body,
    /// Chassis brackets to the pivots.
    Chassis,
    /// Upper A-arm.
    UpperArm,
    /// Lower A-arm.
    LowerArm,
    /// Upright between the ball joints.
    Upright,
    /// Tie rod, rack to steering arm.
    TieRod,
    /// Coil spring.
    Spring,
    /// Tire tread.
    Tire,
    /// Rim.
    Rim,
    /// Road surface.
    Road,
    /// Pivots and ball joints (dots).
    Joint,
}

/// How a part is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    /// An open polyline.
    Line,
    /// A closed, filled polygon.
    Fill,
    /// A dot at each point.
    Dot,
}

/// One drawn part.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// What it is.
    pub kind: PartKind,
    /// How it is drawn.
    pub stroke: Stroke,
    /// Its points, m.
    pub points: Vec<P3>,
}

pub(crate) fn part(kind: PartKind, stroke: Stroke, points: Vec<P3>) -> Part {
    Part {
        kind,
        stroke,
        points,
    }
}

fn lerp2(a: [f64; 2], b: [f64; 2], t: f64) -> [f64; 2] {
    [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
}

/// Displacement along an arm: `(ξ, [Δy, Δz])`, ξ from 0 (pivot) to 1 (joint).
pub type Profile = Vec<(f64, [f64; 2])>;

/// Shape-function samples per element.
const SAMPLES: usize = 7;

/// The drawn profile of FE member `member`: the chord between the end
/// displacements × `rigid_scale` plus what bends off it × `bend_scale`.
pub(crate) fn fe_profile(
    layout: &FrameLayout,
    member: &str,
    q_all: &DVector<f64>,
    rigid_scale: f64,
    bend_scale: f64,
) -> Profile {
    let elements: Vec<usize> = (0..layout.elements.len())
        .filter(|&i| layout.elements[i].member == member)
        .collect();
    let (Some(&first), Some(&last)) = (elements.first(), elements.last()) else {
        return vec![(0.0, [0.0; 2]), (1.0, [0.0; 2])];
    };
    let (n0, n1) = (layout.elements[first].start, layout.elements[last].end);
    let (a, b) = (layout.nodes[n0].position_m, layout.nodes[n1].position_m);
    let end = |n: usize| {
        let d = layout.node_displacement(n, q_all);
        [d[0], d[1]]
    };
    let (d_in, d_out) = (end(n0), end(n1));
    let chord2 = (b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2);
    let mut out = Profile::new();
    for (j, &e) in elements.iter().enumerate() {
        let el = &layout.elements[e];
        let (p0, p1) = (
            layout.nodes[el.start].position_m,
            layout.nodes[el.end].position_m,
        );
        let bent = layout.deflected_element(e, q_all, SAMPLES, 1.0);
        for (k, p) in bent.iter().enumerate().skip(usize::from(j > 0)) {
            let x0 = lerp2(p0, p1, k as f64 / (SAMPLES - 1) as f64);
            let xi = ((x0[0] - a[0]) * (b[0] - a[0]) + (x0[1] - a[1]) * (b[1] - a[1])) / chord2;
            let chord = lerp2(d_in, d_out, xi);
            let d = [p[0] - x0[0], p[1] - x0[1]];
            out.push((
                xi,
                [0, 1].map(|i| rigid_scale * chord[i] + bend_scale * (d[i] - chord[i])),
            ));
        }
    }
    out
}

/// The profile's displacement at `xi` (linear between samples).
pub(crate) fn profile_at(p: &Profile, xi: f64) -> [f64; 2] {
    let i = p
        .iter()
        .position(|(x, _)| *x >= xi)
        .unwrap_or(p.len() - 1)
        .max(1);
    let ((x0, d0), (x1, d1)) = (p[i - 1], p[i]);
    let t = if x1 > x0 {
        ((xi - x0) / (x1 - x0)).clamp(0.0, 1.0)
    } else {
        1.0
    };
    lerp2(d0, d1, t)
}

/// A drawn state: body and wheel lifts and both arm profiles, m.
#[derive(Debug, Clone)]
pub struct DrawnState {
    /// Body lift, up positive.
    pub body_dz_m: f64,
    /// Wheel lift, up positive.
    pub wheel_dz_m: f64,
    /// Upper arm.
    pub upper: Profile,
    /// Lower arm.
    pub lower: Profile,
}

/// The state of `m` at coordinates `q`: rigid-body motion × `rigid_scale`,
/// link bending and stretching × `bend_scale`.
pub fn drawn_state(
    m: &SolvedModel,
    q: &DVector<f64>,
    rigid_scale: f64,
    bend_scale: f64,
) -> DrawnState {
    let out = m
        .model
        .outputs
        .as_ref()
        .expect("a quarter-car model has outputs");
    let (body, wheel) = (
        rigid_scale * q[out.body_dof],
        rigid_scale * q[out.wheel_dof],
    );
    let (upper, lower) = match (&m.layout, m.model.kind) {
        (Some(layout), ModelKind::Frame) => {
            let q_all = layout.expand(q);
            (
                fe_profile(layout, "upper", &q_all, rigid_scale, bend_scale),
                fe_profile(layout, "lower", &q_all, rigid_scale, bend_scale),
            )
        }
        _ => {
            let arm = vec![(0.0, [0.0, body]), (1.0, [0.0, wheel])];
            (arm.clone(), arm)
        }
    };
    DrawnState {
        body_dz_m: body,
        wheel_dz_m: wheel,
        upper,
        lower,
    }
}

impl DrawnState {
    /// The largest drawn translation, m.
    pub fn peak_m(&self) -> f64 {
        self.upper
            .iter()
            .chain(&self.lower)
            .flat_map(|(_, d)| [d[0].abs(), d[1].abs()])
            .chain([self.body_dz_m.abs(), self.wheel_dz_m.abs()])
            .fold(0.0, f64::max)
    }
}

fn arm(inner: [f64; 2], outer: [f64; 2], spread_m: f64, p: &Profile) -> [Vec<P3>; 2] {
    [0.5, -0.5].map(|side| {
        p.iter()
            .map(|&(xi, d)| {
                let x = side * spread_m * (1.0 - xi);
                let q = lerp2(inner, outer, xi);
                [x, q[0] + d[0], q[1] + d[1]]
            })
            .collect()
    })
}

fn ring(c: P3, r: f64, n: usize) -> Vec<P3> {
    (0..=n)
        .map(|k| {
            let (s, co) = (TAU * k as f64 / n as f64).sin_cos();
            [c[0] + r * co, c[1], c[2] + r * s]
        })
        .collect()
}

/// A box's six faces as polygons.
pub(crate) fn box_faces(lo: P3, hi: P3) -> Vec<Vec<P3>> {
    let c = |i: usize| -> P3 {
        [
            if i & 1 == 0 { lo[0] } else { hi[0] },
            if i & 2 == 0 { lo[1] } else { hi[1] },
            if i & 4 == 0 { lo[2] } else { hi[2] },
        ]
    };
    [
        [0, 1, 3, 2],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 3, 7, 6],
        [0, 2, 6, 4],
        [1, 3, 7, 5],
    ]
    .iter()
    .map(|f| f.iter().map(|&i| c(i)).collect())
    .collect()
}

/// The parts of a drawn state, back to front for a front view; `road_m` is
/// the road height under the tire (None: no road drawn).
pub fn parts(rig: &FrontRig, st: &DrawnState, road_m: Option<f64>) -> Vec<Part> {
    use PartKind::*;
    use Stroke::*;
    let mut out = Vec::new();
    let (bz, wz) = (st.body_dz_m, st.wheel_dz_m);
    let face = rig.body_face_m();
    let z = rig.body_z_m();
    let half = rig.arm_spread_m / 2.0 + 0.1;
    for f in box_faces([-half, face - 0.45, z[0] + bz], [half, face, z[1] + bz]) {
        out.push(part(Body, Fill, f));
    }
    let sp = rig.arm_spread_m / 2.0;
    for p in [rig.upper_inner_m, rig.lower_inner_m] {
        for x in [sp, -sp] {
            out.push(part(
                Chassis,
                Line,
                vec![[x, face, p[1] + bz], [x, p[0], p[1] + bz]],
            ));
        }
    }
    let top = [0.0, rig.spring_top_m[0], rig.spring_top_m[1] + bz];
    out.push(part(
        Chassis,
        Line,
        vec![
            [0.0, face, top[2] + 0.02],
            [0.0, top[1] + rig.coil_radius_m, top[2] + 0.02],
        ],
    ));
    if let Some(h) = road_m {
        let (y, w) = (rig.wheel_center_m[0], rig.tire_width_m + 0.25);
        out.push(part(
            Road,
            Fill,
            vec![
                [-0.75, y - w / 2.0, h],
                [-0.75, y + w / 2.0, h],
                [0.75, y + w / 2.0, h - 0.02],
                [0.75, y - w / 2.0, h - 0.02],
            ],
        ));
    }
    let lower = arm(
        rig.lower_inner_m,
        rig.lower_outer_m,
        rig.arm_spread_m,
        &st.lower,
    );
    let seat0 = lerp2(rig.lower_inner_m, rig.lower_outer_m, rig.seat_fraction);
    let sd = profile_at(&st.lower, rig.seat_fraction);
    let seat = [0.0, seat0[0] + sd[0], seat0[1] + sd[1]];
    out.push(part(
        Spring,
        Line,
        helix(
            seat,
            top,
            rig.coil_radius_m,
            rig.coil_turns,
            COIL_SAMPLES_PER_TURN,
        ),
    ));
    let a = *arm(
        rig.upper_inner_m,
        rig.upper_outer_m,
        rig.arm_spread_m,
        &st.upper,
    )[0]
    .last()
    .expect("arm points");
    let b = *lower[0].last().expect("arm points");
    for m in lower {
        out.push(part(LowerArm, Line, m));
    }
    for m in arm(
        rig.upper_inner_m,
        rig.upper_outer_m,
        rig.arm_spread_m,
        &st.upper,
    ) {
        out.push(part(UpperArm, Line, m));
    }
    let c = [0.0, rig.wheel_center_m[0], rig.wheel_center_m[1] + wz];
    let (r, w) = (rig.wheel_radius_m, rig.tire_width_m);
    let (inner, outer) = (
        ring([c[0], c[1] - w / 2.0, c[2]], r, 48),
        ring([c[0], c[1] + w / 2.0, c[2]], r, 48),
    );
    for k in 0..48 {
        out.push(part(
            Tire,
            Fill,
            vec![inner[k], inner[k + 1], outer[k + 1], outer[k]],
        ));
    }
    out.push(part(Tire, Fill, outer.clone()));
    let rim_r = 0.62 * r;
    let face_c = [c[0], c[1] + 0.45 * w, c[2]];
    out.push(part(Rim, Line, ring(face_c, rim_r, 48)));
    out.push(part(
        Rim,
        Line,
        ring([c[0], c[1] - 0.45 * w, c[2]], rim_r, 48),
    ));
    for k in 0..5 {
        out.push(part(Rim, Line, vec![face_c, ring(face_c, rim_r, 5)[k]]));
    }
    out.push(part(
        Upright,
        Line,
        vec![b, [0.0, c[1] - 0.45 * w, c[2]], a],
    ));
    out.push(part(Upright, Line, vec![b, a]));
    out.push(part(
        Joint,
        Dot,
        vec![
            [sp, rig.upper_inner_m[0], rig.upper_inner_m[1] + bz],
            [sp, rig.lower_inner_m[0], rig.lower_inner_m[1] + bz],
            a,
            b,
        ],
    ));
    out
}

/// The parts of model `m` at coordinates `q` (see [`drawn_state`], [`parts`]).
pub fn draw_model(
    m: &SolvedModel,
    rig: &FrontRig,
    q: &DVector<f64>,
    rigid_scale: f64,
    bend_scale: f64,
    road_m: Option<f64>,
) -> Vec<Part> {
    parts(rig, &drawn_state(m, q, rigid_scale, bend_scale), road_m)
}

/// Physical peak translation a drawn mode is scaled to, m (then × the
/// scene's magnification), as in the viewer.
pub const MODE_AMPLITUDE_M: f64 = 0.005;

/// The factor on mode shape `phi` of `m` that makes its largest drawn
/// translation [`MODE_AMPLITUDE_M`] × `magnification`.
pub fn mode_scale(m: &SolvedModel, phi: &DVector<f64>, magnification: f64) -> f64 {
    let peak = drawn_state(m, phi, 1.0, 1.0).peak_m();
    magnification * MODE_AMPLITUDE_M / peak.max(f64::MIN_POSITIVE)
}

/// The picture-plane box `[x0, y0, x1, y1]` a front or iso drawing of `rig`
/// needs for drawn motions up to `reach_m`, m.
pub fn picture_bounds(rig: &FrontRig, view: super::View, reach_m: f64) -> [f64; 4] {
    let ghost = DrawnState {
        body_dz_m: 0.0,
        wheel_dz_m: 0.0,
        upper: vec![(0.0, [0.0; 2]), (1.0, [0.0; 2])],
        lower: vec![(0.0, [0.0; 2]), (1.0, [0.0; 2])],
    };
    let mut b = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    for p in parts(rig, &ghost, Some(0.0)).iter().flat_map(|p| &p.points) {
        let (q, _) = super::project(view, *p);
        b = [
            b[0].min(q[0]),
            b[1].min(q[1]),
            b[2].max(q[0]),
            b[3].max(q[1]),
        ];
    }
    [
        b[0] - reach_m,
        b[1] - reach_m,
        b[2] + reach_m,
        b[3] + reach_m,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drawing::{View, front_rig, project};
    use crate::scene::build::solve_scene;
    use crate::scene::load_embedded_thesis;

    #[test]
    fn drawn_arms_end_on_the_moved_joints_and_modes_peak_at_the_set_amplitude() {
        let scene = load_embedded_thesis(&[]).unwrap();
        let crate::scene::SceneKind::DoubleWishbone(s) = &scene.kind else {
            panic!("wishbone scene")
        };
        let rig = front_rig(s);
        assert_eq!(rig.upper_outer_m, s.hardpoints.upper_outer_m);
        for m in solve_scene(&scene).unwrap() {
            let phi = m.modes.shape(0);
            let k = mode_scale(&m, &phi, 20.0);
            let st = drawn_state(&m, &(&phi * k), 1.0, 1.0);
            assert!((st.peak_m() - 20.0 * MODE_AMPLITUDE_M).abs() < 1e-12);
            let out = m.model.outputs.as_ref().unwrap();
            let wheel = k * phi[out.wheel_dof];
            let ps = parts(&rig, &st, Some(0.0));
            let upper: Vec<&Part> = ps.iter().filter(|p| p.kind == PartKind::UpperArm).collect();
            assert_eq!(upper.len(), 2, "two members per A-arm");
            for arm in upper {
                let end = *arm.points.last().unwrap();
                // The outer joint moves with the wheel (the upright shares v₃).
                assert!(
                    (end[2] - (rig.upper_outer_m[1] + wheel)).abs() < 1e-9,
                    "{}",
                    m.model.name
                );
                assert!(end[0].abs() < 1e-12);
            }
            // The front view is the suspension plane: picture (x, y) = (y, z).
            assert_eq!(project(View::Front, [0.3, 0.5, 0.7]).0, [0.5, 0.7]);
        }
    }
}
