//! The parts of an exactly drawn state ([`mod@super::exact_rig`]) as the plain
//! polylines and polygons of [`mod@super::parts`], for the CPU renderer
//! (`wishbone animate`): body, chassis brackets and pivots moved by the body
//! coordinate; both A-arms from their front and rear pivots to the exact
//! ball joints (with the FE bending); the tie rod; the spring from its exact
//! seat to the body; and the upright and the wheel moved rigidly by the
//! upright's motion, so camber and half-track change show at any amplitude.

use super::coil::helix;
use super::exact_rig::{
    ExactRig, ExactState, chassis_at_design, exact_lines, upright_at_design, wheel_at_design,
};
use super::parts::{COIL_SAMPLES_PER_TURN, P3, Part, PartKind, Stroke, box_faces, part};

/// Segments of the tyre's edge circles.
const TIRE_SEGMENTS: usize = 48;

fn lift(p: &P3, dz: f64) -> P3 {
    [p[0], p[1], p[2] + dz]
}

/// The parts of `st`, back to front for a front view; `road_m` is the road
/// height under the tire (None: no road drawn).
pub fn exact_parts(rig: &ExactRig, st: &ExactState, road_m: Option<f64>) -> Vec<Part> {
    use PartKind::*;
    use Stroke::*;
    let f = &rig.front;
    let c = &rig.corner;
    let bz = st.body_dz_m;
    let lines = exact_lines(rig, st);
    let mut out = Vec::new();
    let face = f.body_face_m();
    let z = f.body_z_m();
    let half = f.arm_spread_m / 2.0 + 0.1;
    for p in box_faces([-half, face - 0.45, z[0] + bz], [half, face, z[1] + bz]) {
        out.push(part(Body, Fill, p));
    }
    let chassis = chassis_at_design(rig);
    for b in &chassis.brackets {
        out.push(part(Chassis, Line, b.iter().map(|p| lift(p, bz)).collect()));
    }
    if let Some(h) = road_m {
        let (y, w) = (c.wheel_center.y, c.tire_width_m + 0.25);
        let x = c.wheel_center.x;
        out.push(part(
            Road,
            Fill,
            vec![
                [x - 0.75, y - w / 2.0, h],
                [x - 0.75, y + w / 2.0, h],
                [x + 0.75, y + w / 2.0, h - 0.02],
                [x + 0.75, y - w / 2.0, h - 0.02],
            ],
        ));
    }
    let [seat, top] = lines.spring;
    out.push(part(
        Spring,
        Line,
        helix(
            seat,
            top,
            f.coil_radius_m,
            f.coil_turns,
            COIL_SAMPLES_PER_TURN,
        ),
    ));
    if let Some(d) = lines.damper {
        out.push(part(Spring, Line, d.to_vec()));
    }
    for (kind, arm) in [(LowerArm, &lines.lower), (UpperArm, &lines.upper)] {
        for m in arm {
            out.push(part(kind, Line, m.clone()));
        }
    }
    out.push(part(TieRod, Line, lines.tie_rod.to_vec()));
    let wheel = wheel_at_design(c, TIRE_SEGMENTS);
    let moved = |l: &Vec<P3>| -> Vec<P3> { l.iter().map(|p| lines.wheel.apply(p)).collect() };
    let [inner, outer] = [moved(&wheel.tire_edges[0]), moved(&wheel.tire_edges[1])];
    for k in 0..TIRE_SEGMENTS {
        out.push(part(
            Tire,
            Fill,
            vec![inner[k], inner[k + 1], outer[k + 1], outer[k]],
        ));
    }
    out.push(part(Tire, Fill, outer));
    for r in &wheel.rim {
        out.push(part(Rim, Line, moved(r)));
    }
    for u in upright_at_design(c) {
        out.push(part(Upright, Line, moved(&u)));
    }
    let a = *lines.upper[0].last().expect("arm points");
    let b = *lines.lower[0].last().expect("arm points");
    let mut dots: Vec<P3> = chassis.pivots[..4].iter().map(|p| lift(p, bz)).collect();
    dots.extend([a, b, lines.tie_rod[1]]);
    out.push(part(Joint, Dot, dots));
    out
}
