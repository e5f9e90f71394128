//! The Kinematics tab: the corner moving through bump travel on its own
//! sequence timeline `travel_mm` (one frame per millimetre of wheel-centre
//! travel), drawn from the exact 3-D solution — both A-arms turning about
//! their pivot axes, the upright, tie rod, spring and tire — with the
//! front-view construction of the instant centre and the roll centre
//! (docs/kinematics.md §3), and the K&C curves beside it on the same
//! timeline. Everything is read off [`crate::kinematics`].

use super::blueprint_tree::Node;
use crate::kinematics::corner::{Point, axis_point_at_x};
use crate::kinematics::curves;
use crate::kinematics::scene::context;
use crate::kinematics::solver::{Input, Linkage, Pose};
use crate::kinematics::sweep::sweep;
use crate::scene::WishboneScene;
use rerun::{Color, RecordingStream, RecordingStreamResult, datatypes::Rgba32};

/// The sequence timeline: wheel-centre travel, whole millimetres, bump +.
pub const TRAVEL_MM: &str = "travel_mm";
/// Root of the drawn corner.
pub const CORNER: &str = "kinematics/corner";
/// Root of the curves.
pub const CURVES: &str = "kinematics/curves";
/// The travel drawn, mm either side of design.
pub const TRAVEL_RANGE_MM: i64 = 80;

/// The curves: entity name, plot title.
pub const CURVE_NAMES: [(&str, &str); 6] = [
    ("camber_deg", "camber (°)"),
    ("toe_deg", "toe, toe-in + (°)"),
    ("half_track_change_mm", "half-track change (mm)"),
    ("roll_centre_height_mm", "roll-centre height (mm)"),
    ("spring_motion_ratio", "spring motion ratio"),
    ("wheel_rate_n_per_mm", "wheel rate k·MR² (N/mm)"),
];

const ARM: Color = Color(Rgba32::from_rgb(70, 130, 200));
const UPRIGHT: Color = Color(Rgba32::from_rgb(200, 90, 40));
const TIE_ROD: Color = Color(Rgba32::from_rgb(120, 160, 60));
const SPRING: Color = Color(Rgba32::from_rgb(180, 150, 40));
const TIRE: Color = Color(Rgba32::from_rgb(60, 60, 60));
const CONSTRUCTION: Color = Color(Rgba32::from_rgb(150, 150, 150));
const CENTRE: Color = Color(Rgba32::from_rgb(210, 40, 120));

fn f32s(p: &Point) -> [f32; 3] {
    [p.x as f32, p.y as f32, p.z as f32]
}

fn strips(lines: &[Vec<Point>], radius_m: f32, color: Color) -> rerun::LineStrips3D {
    let lines: Vec<Vec<[f32; 3]>> = lines.iter().map(|l| l.iter().map(f32s).collect()).collect();
    rerun::LineStrips3D::new(lines)
        .with_radii([radius_m])
        .with_colors([color])
}

/// The tire's mid-plane circle about `center`, normal `axis`, radius `r`.
fn tire_circle(center: &Point, axis: &Point, r: f64) -> Vec<Point> {
    let a = axis.normalize();
    let up = Point::z();
    let e1 = (up - a * a.dot(&up)).normalize();
    let e2 = a.cross(&e1);
    (0..=48)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / 48.0;
            center + (e1 * t.cos() + e2 * t.sin()) * r
        })
        .collect()
}

/// The segment from `from` to `to`, cut where it leaves the box
/// y ∈ [`y_min`, 2 m], z ∈ [−1 m, 2 m] (so a far instant centre does not zoom the view out).
fn toward(from: &Point, to: &Point, y_min: f64) -> Vec<Point> {
    let d = to - from;
    let mut t: f64 = 1.0;
    for (v, dv, lo, hi) in [(from.y, d.y, y_min, 2.0), (from.z, d.z, -1.0, 2.0)] {
        if dv < 0.0 && v + dv * t < lo {
            t = t.min((lo - v) / dv);
        }
        if dv > 0.0 && v + dv * t > hi {
            t = t.min((hi - v) / dv);
        }
    }
    vec![*from, from + d * t.max(0.0)]
}

/// Logs the corner and the curves through ±[`TRAVEL_RANGE_MM`] of bump.
pub fn log_kinematics(rec: &RecordingStream, s: &WishboneScene) -> RecordingStreamResult<()> {
    let c = &s.corner;
    let link = Linkage::new(c);
    let mm: Vec<i64> = (-TRAVEL_RANGE_MM..=TRAVEL_RANGE_MM).collect();
    let travel: Vec<f64> = mm.iter().map(|v| *v as f64 * 1e-3).collect();
    let input = |z| Input {
        travel_m: z,
        ..Input::default()
    };
    // the scene was validated at design; a corner that cannot travel ±80 mm draws what it reaches
    let (mm, travel, states) = match sweep(&link, &travel, input) {
        Ok(states) => (mm, travel, states),
        Err(_) => (
            vec![0],
            vec![0.0],
            vec![crate::kinematics::solver::State::design()],
        ),
    };
    let points = curves::bump(c, &context(s), &travel).unwrap_or_default();
    rec.log_static(CORNER, &rerun::ViewCoordinates::FLU())?;
    let pivots = [
        c.lca_front,
        c.lca_rear,
        c.uca_front,
        c.uca_rear,
        c.spring_upper,
        c.damper_upper,
    ];
    rec.log_static(
        format!("{CORNER}/chassis_pivots"),
        &rerun::Points3D::new(pivots.iter().map(f32s))
            .with_radii([0.012])
            .with_colors([ARM]),
    )?;
    rec.log_static(
        format!("{CORNER}/pivot_axes"),
        &strips(
            &[vec![c.lca_front, c.lca_rear], vec![c.uca_front, c.uca_rear]],
            0.004,
            CONSTRUCTION,
        ),
    )?;
    for (name, title) in CURVE_NAMES {
        rec.log_static(
            format!("{CURVES}/{name}"),
            &rerun::SeriesLines::new()
                .with_names([title])
                .with_widths([2.0]),
        )?;
    }
    for ((v, st), z) in mm.iter().zip(&states).zip(&travel) {
        rec.set_time_sequence(TRAVEL_MM, *v);
        let p = link.pose(st, &input(*z));
        log_pose(rec, s, &p)?;
        if let Some(pt) = points.iter().find(|q| q.travel_m == *z) {
            let m = &pt.metrics;
            log_construction(rec, s, &p, m)?;
            let values = [
                m.camber_rad.to_degrees(),
                m.toe_rad.to_degrees(),
                pt.half_track_change_m * 1e3,
                m.roll_centre_height_m().unwrap_or(f64::NAN) * 1e3,
                pt.spring_motion_ratio,
                pt.wheel_rate_n_per_m / 1e3,
            ];
            for ((name, _), y) in CURVE_NAMES.iter().zip(values) {
                if y.is_finite() {
                    rec.log(format!("{CURVES}/{name}"), &rerun::Scalars::single(y))?;
                }
            }
        }
    }
    rec.reset_time();
    Ok(())
}

fn log_pose(rec: &RecordingStream, s: &WishboneScene, p: &Pose) -> RecordingStreamResult<()> {
    let c = &s.corner;
    let arms = [
        vec![c.lca_front, p.lca_outer, c.lca_rear],
        vec![c.uca_front, p.uca_outer, c.uca_rear],
    ];
    rec.log(format!("{CORNER}/arms"), &strips(&arms, 0.009, ARM))?;
    let upright = [
        vec![p.lca_outer, p.uca_outer, p.tierod_outer, p.lca_outer],
        vec![p.spindle_inner, p.wheel_center],
    ];
    rec.log(
        format!("{CORNER}/upright"),
        &strips(&upright, 0.008, UPRIGHT),
    )?;
    rec.log(
        format!("{CORNER}/tie_rod"),
        &strips(&[vec![p.tierod_inner, p.tierod_outer]], 0.006, TIE_ROD),
    )?;
    rec.log(
        format!("{CORNER}/spring"),
        &strips(
            &[
                vec![p.spring_lower, c.spring_upper],
                vec![p.damper_lower, c.damper_upper],
            ],
            0.012,
            SPRING,
        ),
    )?;
    let axis = p.wheel_center - p.spindle_inner;
    let half = axis.normalize() * (c.tire_width_m / 2.0);
    let circle = |offset: Point| tire_circle(&(p.wheel_center + offset), &axis, c.tire_radius_m);
    rec.log(
        format!("{CORNER}/tire"),
        &strips(&[circle(half), circle(-half)], 0.004, TIRE),
    )?;
    rec.log(
        format!("{CORNER}/joints"),
        &rerun::Points3D::new([
            f32s(&p.lca_outer),
            f32s(&p.uca_outer),
            f32s(&p.tierod_outer),
        ])
        .with_radii([0.014])
        .with_colors([UPRIGHT]),
    )
}

/// The front-view instant centre (the arm lines extended) and the roll
/// centre (the line from the contact patch through it to the centreline),
/// in the transverse plane of the contact patch.
fn log_construction(
    rec: &RecordingStream,
    s: &WishboneScene,
    p: &Pose,
    m: &crate::kinematics::metrics::Metrics,
) -> RecordingStreamResult<()> {
    let c = &s.corner;
    let x = m.contact_patch.x;
    let at_x = |q: &Point| Point::new(x, q.y, q.z);
    let lower = axis_point_at_x(&c.lca_front, &c.lca_rear, p.lca_outer.x);
    let upper = axis_point_at_x(&c.uca_front, &c.uca_rear, p.uca_outer.x);
    let y_min = -0.6;
    let cp = m.contact_patch;
    let (lines, centre) = match m.fv_instant_centre {
        Some([y, z]) => {
            let ic = Point::new(x, y, z);
            (
                vec![
                    toward(&at_x(&p.lca_outer), &ic, y_min),
                    toward(&at_x(&p.uca_outer), &ic, y_min),
                    toward(&cp, &ic, y_min),
                ],
                (y >= y_min && y <= 2.0 && (-1.0..=2.0).contains(&z)).then_some(ic),
            )
        }
        None => {
            let along = |joint: &Point, pivot: &Point| {
                let (a, b) = (at_x(joint), at_x(pivot));
                let far = b + (b - a) * 10.0;
                toward(&a, &far, y_min)
            };
            let [dy, dz] = m.fv_force_line;
            let far = cp + Point::new(0.0, dy, dz) * 10.0;
            (
                vec![
                    along(&p.lca_outer, &lower),
                    along(&p.uca_outer, &upper),
                    toward(&cp, &far, y_min),
                ],
                None,
            )
        }
    };
    rec.log(
        format!("{CORNER}/construction"),
        &strips(&lines, 0.003, CONSTRUCTION),
    )?;
    let mut centres = Vec::new();
    let mut labels = Vec::new();
    if let Some(ic) = centre {
        centres.push(f32s(&ic));
        labels.push("IC");
    }
    if let Some(h) = m.roll_centre_height_m() {
        centres.push(f32s(&Point::new(x, 0.0, cp.z + h)));
        labels.push("RC");
    }
    rec.log(
        format!("{CORNER}/centres"),
        &rerun::Points3D::new(centres)
            .with_radii([0.015])
            .with_colors([CENTRE])
            .with_labels(labels),
    )
}

/// The Kinematics tab: the corner beside its curves.
pub fn tab() -> Node {
    let view = Node::view(
        "3D",
        "Corner through bump travel (timeline travel_mm)",
        CORNER,
    );
    let plots = CURVE_NAMES
        .iter()
        .map(|(name, title)| {
            Node::view(
                "TimeSeries",
                format!("{title} vs travel (mm)"),
                format!("{CURVES}/{name}"),
            )
        })
        .collect();
    Node::horizontal(
        format!("Kinematics (timeline {TRAVEL_MM})"),
        vec![view, Node::grid("", plots)],
    )
}
