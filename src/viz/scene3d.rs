//! The 3-D suspension in the viewer: the rigid shapes (body box, chassis
//! brackets, pivots, tire, rim) are logged once and moved by the `body` and
//! `wheel` transforms; only what deforms — the arms, the upright between the
//! moved joints, the spring helix and the passing road — is re-logged per
//! frame. Each model's subtree is placed by a static root transform at its
//! fore–aft offset, so all coordinates below it are model-local.

use super::geometry::{
    Mesh, P3, a_arm, body_box, helix, lerp3, road_ribbon, tire_band, to_3d, wheel_ring,
};
use super::paths::{join, part};
use super::pose::{Pose, Rig};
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

/// Logs the fixed shapes of one suspension under `root`, offset laterally by `x_m`;
/// `label` names the model, `hardpoint_labels` adds names to the pivots.
pub fn log_rig(
    rec: &RecordingStream,
    root: &str,
    rig: &Rig,
    x_m: f64,
    label: &str,
    hardpoint_labels: bool,
    life: Lifetime,
) -> RecordingStreamResult<()> {
    let at = |p: &str| join(root, p);
    rec.log_static(
        root.to_string(),
        &rerun::Transform3D::from_translation([0.0, x_m as f32, 0.0]),
    )?;
    let inboard = rig.upper_inner_m[0].min(rig.lower_inner_m[0]) - 0.05;
    let z = [rig.lower_inner_m[1] - 0.1, rig.spring_top_m[1] + 0.04];
    let (c, h) = body_box(0.0, inboard, 0.45, z, rig.arm_spread_m + 0.2);
    let body = rerun::Boxes3D::from_centers_and_half_sizes([f32s(c)], [f32s(h)])
        .with_colors([colour::BODY])
        .with_fill_mode(rerun::FillMode::Solid);
    put(rec, at(part::BODY_BOX), life, &body)?;
    let half = rig.arm_spread_m / 2.0;
    let mut brackets = Vec::new();
    for p in [rig.upper_inner_m, rig.lower_inner_m] {
        for x in [half, -half] {
            brackets.push(vec![[x, inboard, p[1]], to_3d(p, x)]);
        }
    }
    let top = to_3d(rig.spring_top_m, 0.0);
    brackets.push(vec![
        [0.0, inboard, top[2] + 0.02],
        [0.0, top[1] + rig.coil_radius_m, top[2] + 0.02],
    ]);
    put(
        rec,
        at(part::CHASSIS),
        life,
        &strips(brackets, 0.012, colour::CHASSIS),
    )?;
    let pivots = [
        to_3d(rig.upper_inner_m, half),
        to_3d(rig.lower_inner_m, half),
        top,
    ];
    let mut points = rerun::Points3D::new(pivots.map(f32s))
        .with_radii([0.018])
        .with_colors([colour::LABEL]);
    if hardpoint_labels {
        points = points.with_labels(["upper pivot", "lower pivot", "spring top"]);
    }
    put(rec, at(part::PIVOTS), life, &points)?;
    log_wheel(rec, root, rig, hardpoint_labels, life)?;
    let label_at = [0.0, rig.wheel_center_m[0] - 0.2, z[1] + 0.45];
    let name = rerun::Points3D::new([f32s(label_at)])
        .with_radii([0.001])
        .with_colors([colour::LABEL])
        .with_labels([label]);
    put(rec, at(part::LABEL), life, &name)
}

fn log_wheel(
    rec: &RecordingStream,
    root: &str,
    rig: &Rig,
    hardpoint_labels: bool,
    life: Lifetime,
) -> RecordingStreamResult<()> {
    let at = |p: &str| join(root, p);
    let centre = to_3d(rig.wheel_center_m, 0.0);
    put(
        rec,
        at(part::TIRE),
        life,
        &mesh(
            &tire_band(centre, rig.wheel_radius_m, rig.tire_width_m, 48),
            colour::TIRE,
        ),
    )?;
    let rim_r = 0.62 * rig.wheel_radius_m;
    let mut rims: Vec<Vec<P3>> = [-0.45, 0.45]
        .map(|s| {
            wheel_ring(
                [centre[0], centre[1] + s * rig.tire_width_m, centre[2]],
                rim_r,
                48,
            )
        })
        .into();
    let outer_face = [centre[0], centre[1] + 0.45 * rig.tire_width_m, centre[2]];
    rims.extend((0..5).map(|k| vec![outer_face, wheel_ring(outer_face, rim_r, 5)[k]]));
    put(rec, at(part::RIM), life, &strips(rims, 0.006, colour::RIM))?;
    let joints = [to_3d(rig.upper_outer_m, 0.0), to_3d(rig.lower_outer_m, 0.0)];
    let points = rerun::Points3D::new(joints.map(f32s))
        .with_radii([0.02])
        .with_colors([colour::UPRIGHT]);
    put(rec, at(part::BALL_JOINTS), life, &points)?;
    if hardpoint_labels {
        // Light labels (readable over the dark tire), at the joints.
        let labels = rerun::Points3D::new(joints.map(f32s))
            .with_radii([0.001])
            .with_colors([colour::LABEL])
            .with_labels(["A upper ball joint", "B lower ball joint"]);
        put(rec, at(part::JOINT_LABELS), life, &labels)?;
    }
    Ok(())
}

/// Logs one drawn state under `root` at the stream's current time.
pub fn log_pose(
    rec: &RecordingStream,
    root: &str,
    rig: &Rig,
    pose: &Pose,
) -> RecordingStreamResult<()> {
    let at = |p: &str| join(root, p);
    rec.log(at(part::BODY), &translation(pose.body_dz_m))?;
    rec.log(at(part::WHEEL), &translation(pose.wheel_dz_m))?;
    let upper = a_arm(
        rig.upper_inner_m,
        rig.upper_outer_m,
        0.0,
        rig.arm_spread_m,
        &pose.upper,
    );
    rec.log(
        at(part::UPPER_ARM),
        &strips(upper.clone(), 0.014, colour::UPPER_ARM),
    )?;
    let lower = a_arm(
        rig.lower_inner_m,
        rig.lower_outer_m,
        0.0,
        rig.arm_spread_m,
        &pose.lower,
    );
    let seat_plane = super::pose::seat_m(rig);
    let seat = to_3d(
        [
            seat_plane[0] + pose.seat_d_m[0],
            seat_plane[1] + pose.seat_d_m[1],
        ],
        0.0,
    );
    let s = rig.seat_fraction;
    let pad = vec![
        lerp3(lower[0][0], lower[0][lower[0].len() - 1], s),
        seat,
        lerp3(lower[1][0], lower[1][lower[1].len() - 1], s),
    ];
    let (a, b) = (
        *upper[0].last().expect("arm points"),
        *lower[0].last().expect("arm points"),
    );
    rec.log(
        at(part::LOWER_ARM),
        &strips(lower.into_iter().chain([pad]), 0.016, colour::LOWER_ARM),
    )?;
    rec.log(
        at(part::UPRIGHT),
        &strips([vec![b, lerp3(b, a, 0.5), a]], 0.022, colour::UPRIGHT),
    )?;
    let top = to_3d(
        [rig.spring_top_m[0], rig.spring_top_m[1] + pose.body_dz_m],
        0.0,
    );
    let coil = helix(seat, top, rig.coil_radius_m, rig.coil_turns, 20);
    rec.log(at(part::SPRING), &strips([coil], 0.007, colour::SPRING))
}

/// Logs the road under the tire of `root` when the vehicle has travelled
/// `distance_m`: `height_m(s)` is the profile at road coordinate s.
pub fn log_road(
    rec: &RecordingStream,
    root: &str,
    rig: &Rig,
    distance_m: f64,
    height_m: impl Fn(f64) -> f64,
) -> RecordingStreamResult<()> {
    let sections: Vec<(f64, f64)> = (0..=30)
        .map(|k| -0.75 + 0.05 * k as f64)
        .map(|x| (x, height_m(distance_m + x)))
        .collect();
    let ribbon = road_ribbon(&sections, rig.wheel_center_m[0], rig.tire_width_m + 0.25);
    rec.log(join(root, part::ROAD), &mesh(&ribbon, colour::ROAD))
}
