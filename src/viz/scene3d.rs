//! The 3-D suspension in the viewer, drawn from the exact kinematics
//! ([`mod@crate::drawing::exact_rig`]): the rigid shapes (body box, chassis
//! brackets and pivot axes, pivots; tire, rim, upright and ball joints) are
//! logged once at design and moved by the `body` transform (the body
//! coordinate) and the `wheel` transform (the upright's exact rotation and
//! translation as the linkage follows the wheel's travel relative to the
//! body); only what deforms — both A-arms turning about their pivot axes
//! (with the FE bending), the tie rod, the spring helix between its exact
//! seats and the passing road — is re-logged per frame. Each model's
//! subtree is placed by a static root transform at its lateral offset, so
//! all coordinates below it are model-local. The hardpoint names stand off
//! their parts on leader lines, each at its own height (the pivots' inboard,
//! the upper ones' and the spring top's above, the lower ones' below), so
//! that no two overlap in the front or the iso view.

use super::geometry::{Mesh, P3, body_box, road_ribbon};
use super::labels::{Name, hardpoint_names};
use super::paths::{join, part};
use crate::drawing::coil::helix;
use crate::drawing::exact_rig::{
    ExactRig, ExactState, chassis_at_design, exact_lines, member_point, p3, upright_at_design,
    wheel_at_design,
};
use crate::kinematics::SpringArm;
use rerun::{AsComponents, Color, RecordingStream, RecordingStreamResult};

/// Part colours.
pub mod colour {
    use rerun::{Color, datatypes::Rgba32};
    /// Body (sprung mass).
    pub const BODY: Color = Color(Rgba32::from_rgb(96, 125, 160));
    /// Chassis brackets and pivots.
    pub const CHASSIS: Color = Color(Rgba32::from_rgb(60, 75, 100));
    /// Upper A-arm.
    pub const UPPER_ARM: Color = Color(Rgba32::from_rgb(240, 140, 30));
    /// Lower A-arm.
    pub const LOWER_ARM: Color = Color(Rgba32::from_rgb(220, 90, 40));
    /// Upright.
    pub const UPRIGHT: Color = Color(Rgba32::from_rgb(200, 40, 60));
    /// Tie rod.
    pub const TIE_ROD: Color = Color(Rgba32::from_rgb(175, 130, 215));
    /// Coil spring.
    pub const SPRING: Color = Color(Rgba32::from_rgb(60, 200, 90));
    /// Tire.
    pub const TIRE: Color = Color(Rgba32::from_rgb(45, 45, 50));
    /// Rim.
    pub const RIM: Color = Color(Rgba32::from_rgb(190, 190, 200));
    /// Road.
    pub const ROAD: Color = Color(Rgba32::from_rgb(150, 130, 105));
    /// Labels and markers.
    pub const LABEL: Color = Color(Rgba32::from_rgb(235, 235, 235));
}

/// Whether shapes go in as static data or at the current time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Lifetime {
    /// `log_static`: shown on every timeline.
    Static,
    /// `log` at the stream's current time (e.g. frame 0 of a mode timeline).
    Temporal,
}

fn put(
    rec: &RecordingStream,
    path: String,
    life: Lifetime,
    arch: &impl AsComponents,
) -> RecordingStreamResult<()> {
    match life {
        Lifetime::Static => rec.log_static(path, arch),
        Lifetime::Temporal => rec.log(path, arch),
    }
}

fn f32s(p: P3) -> [f32; 3] {
    p.map(|v| v as f32)
}

fn strips(
    lines: impl IntoIterator<Item = Vec<P3>>,
    radius_m: f32,
    color: Color,
) -> rerun::LineStrips3D {
    let lines: Vec<Vec<[f32; 3]>> = lines
        .into_iter()
        .map(|l| l.into_iter().map(f32s).collect())
        .collect();
    rerun::LineStrips3D::new(lines)
        .with_radii([radius_m])
        .with_colors([color])
}

fn mesh(m: &Mesh, color: Color) -> rerun::Mesh3D {
    rerun::Mesh3D::new(m.positions.iter().map(|p| f32s(*p)))
        .with_triangle_indices(m.triangles.iter().copied())
        .with_albedo_factor(color.0)
}

fn translation(dz_m: f64) -> rerun::Transform3D {
    rerun::Transform3D::from_translation([0.0, 0.0, dz_m as f32])
}

/// Segments of the drawn tire and rim.
const WHEEL_SEGMENTS: usize = 48;
/// Points per coil turn of the drawn spring (its seats move in 3-D each
/// frame, so every point is new data in the recording).
const COIL_SAMPLES_PER_TURN: usize = 14;

/// Names at their anchors, with leader lines back to their parts.
fn labelled(
    rec: &RecordingStream,
    paths: [String; 2],
    life: Lifetime,
    names: &[Name],
) -> RecordingStreamResult<()> {
    let labels = rerun::Points3D::new(names.iter().map(|n| f32s(n.anchor)))
        .with_radii([0.001])
        .with_colors([colour::LABEL])
        .with_labels(names.iter().map(|n| n.text));
    put(rec, paths[0].clone(), life, &labels)?;
    let leaders = names.iter().map(|n| vec![n.anchor, n.part]);
    put(
        rec,
        paths[1].clone(),
        life,
        &strips(leaders, 0.002, colour::LABEL),
    )
}

/// Logs the fixed shapes of one suspension under `root`, offset laterally by `x_m`;
/// `label` names the model, `hardpoint_labels` adds names to the pivots and joints.
pub fn log_rig(
    rec: &RecordingStream,
    root: &str,
    rig: &ExactRig,
    x_m: f64,
    label: &str,
    hardpoint_labels: bool,
    life: Lifetime,
) -> RecordingStreamResult<()> {
    let at = |p: &str| join(root, p);
    let (f, c) = (&rig.front, &rig.corner);
    rec.log_static(
        root.to_string(),
        &rerun::Transform3D::from_translation([0.0, x_m as f32, 0.0]),
    )?;
    let z = f.body_z_m();
    let (centre, h) = body_box(0.0, f.body_face_m(), 0.45, z, f.arm_spread_m + 0.2);
    let body = rerun::Boxes3D::from_centers_and_half_sizes([f32s(centre)], [f32s(h)])
        .with_colors([colour::BODY])
        .with_fill_mode(rerun::FillMode::Solid);
    put(rec, at(part::BODY_BOX), life, &body)?;
    let chassis = chassis_at_design(rig);
    let axes = [
        vec![p3(&c.uca_front), p3(&c.uca_rear)],
        vec![p3(&c.lca_front), p3(&c.lca_rear)],
    ];
    put(
        rec,
        at(part::CHASSIS),
        life,
        &strips(
            chassis.brackets.into_iter().chain(axes),
            0.010,
            colour::CHASSIS,
        ),
    )?;
    let points = rerun::Points3D::new(chassis.pivots.map(f32s))
        .with_radii([0.016])
        .with_colors([colour::LABEL]);
    put(rec, at(part::PIVOTS), life, &points)?;
    if hardpoint_labels {
        let n = hardpoint_names(c);
        labelled(
            rec,
            [at(part::PIVOT_LABELS), at(part::PIVOT_LEADERS)],
            life,
            &[n[0], n[1], n[3]],
        )?;
    }
    log_wheel(rec, root, rig, hardpoint_labels, life)?;
    let label_at = [0.0, f.wheel_center_m[0] - 0.2, z[1] + 0.45];
    let name = rerun::Points3D::new([f32s(label_at)])
        .with_radii([0.001])
        .with_colors([colour::LABEL])
        .with_labels([label]);
    put(rec, at(part::LABEL), life, &name)
}

/// The tread of a tire between its two edge circles (equal lengths, closed).
fn tire_band(edges: &[Vec<P3>; 2]) -> Mesh {
    let n = edges[0].len() - 1;
    let mut m = Mesh::default();
    for e in edges {
        m.positions.extend(e.iter().take(n));
    }
    let n32 = n as u32;
    for k in 0..n32 {
        let (a, b) = (k, (k + 1) % n32);
        m.triangles.push([a, b, n32 + b]);
        m.triangles.push([a, n32 + b, n32 + a]);
    }
    m
}

fn log_wheel(
    rec: &RecordingStream,
    root: &str,
    rig: &ExactRig,
    hardpoint_labels: bool,
    life: Lifetime,
) -> RecordingStreamResult<()> {
    let at = |p: &str| join(root, p);
    let c = &rig.corner;
    let wheel = wheel_at_design(c, WHEEL_SEGMENTS);
    put(
        rec,
        at(part::TIRE),
        life,
        &mesh(&tire_band(&wheel.tire_edges), colour::TIRE),
    )?;
    put(
        rec,
        at(part::RIM),
        life,
        &strips(wheel.rim, 0.006, colour::RIM),
    )?;
    put(
        rec,
        at(part::UPRIGHT),
        life,
        &strips(upright_at_design(c), 0.018, colour::UPRIGHT),
    )?;
    let (a, b, t) = (p3(&c.uca_outer), p3(&c.lca_outer), p3(&c.tierod_outer));
    let points = rerun::Points3D::new([a, b, t].map(f32s))
        .with_radii([0.02, 0.02, 0.014])
        .with_colors([colour::UPRIGHT]);
    put(rec, at(part::BALL_JOINTS), life, &points)?;
    if hardpoint_labels {
        let n = hardpoint_names(c);
        labelled(
            rec,
            [at(part::JOINT_LABELS), at(part::JOINT_LEADERS)],
            life,
            &[n[2], n[4]],
        )?;
    }
    Ok(())
}

/// Logs one drawn state under `root` at the stream's current time.
pub fn log_pose(
    rec: &RecordingStream,
    root: &str,
    rig: &ExactRig,
    st: &ExactState,
) -> RecordingStreamResult<()> {
    let at = |p: &str| join(root, p);
    let lines = exact_lines(rig, st);
    rec.log(at(part::BODY), &translation(st.body_dz_m))?;
    let (q, t) = (lines.wheel.rotation, lines.wheel.translation);
    rec.log(
        at(part::WHEEL),
        &rerun::Transform3D::from_translation_rotation(
            [t.x as f32, t.y as f32, t.z as f32],
            rerun::datatypes::Quaternion::from_xyzw([q.i, q.j, q.k, q.w].map(|v| v as f32)),
        ),
    )?;
    // the spring's arm carries the seat pad between its two members
    let s = rig.front.seat_fraction;
    let (arm, bend) = match rig.corner.spring_arm {
        SpringArm::Lower => (&lines.lower, &st.lower_bend),
        SpringArm::Upper => (&lines.upper, &st.upper_bend),
    };
    let on = |m: &Vec<P3>| member_point(&m[0], m.last().expect("arm points"), bend, s);
    let pad = vec![on(&arm[0]), lines.spring[0], on(&arm[1])];
    let (upper_pad, lower_pad) = match rig.corner.spring_arm {
        SpringArm::Lower => (None, Some(pad)),
        SpringArm::Upper => (Some(pad), None),
    };
    rec.log(
        at(part::UPPER_ARM),
        &strips(
            lines.upper.iter().cloned().chain(upper_pad),
            0.014,
            colour::UPPER_ARM,
        ),
    )?;
    rec.log(
        at(part::LOWER_ARM),
        &strips(
            lines.lower.iter().cloned().chain(lower_pad),
            0.016,
            colour::LOWER_ARM,
        ),
    )?;
    rec.log(
        at(part::TIE_ROD),
        &strips([lines.tie_rod.to_vec()], 0.009, colour::TIE_ROD),
    )?;
    if let Some(d) = lines.damper {
        rec.log(
            at(part::DAMPER),
            &strips([d.to_vec()], 0.012, colour::CHASSIS),
        )?;
    }
    let [seat, top] = lines.spring;
    let coil = helix(
        seat,
        top,
        rig.front.coil_radius_m,
        rig.front.coil_turns,
        COIL_SAMPLES_PER_TURN,
    );
    rec.log(at(part::SPRING), &strips([coil], 0.007, colour::SPRING))
}

/// Logs the road under the tire of `root` when the vehicle has travelled
/// `distance_m`: `height_m(s)` is the profile at road coordinate s.
pub fn log_road(
    rec: &RecordingStream,
    root: &str,
    rig: &ExactRig,
    distance_m: f64,
    height_m: impl Fn(f64) -> f64,
) -> RecordingStreamResult<()> {
    let sections: Vec<(f64, f64)> = (0..=30)
        .map(|k| -0.75 + 0.05 * k as f64)
        .map(|x| (x, height_m(distance_m + x)))
        .collect();
    let ribbon = road_ribbon(
        &sections,
        rig.front.wheel_center_m[0],
        rig.front.tire_width_m + 0.25,
    );
    rec.log(join(root, part::ROAD), &mesh(&ribbon, colour::ROAD))
}
