//! Where the hardpoint names stand in the 3-D views: each off its part on a
//! leader line at a preferred offset (the pivots' inboard, the upper ones'
//! and the spring top's above, the lower ones' below), moved up or down by
//! a label's height or sideways (pivots inboard, joints outboard) by half
//! its width where it would overlap a name already placed in the front or
//! the iso picture ([`mod@crate::drawing::project`]), and never below the
//! road. Label sizes are those of the viewer's text at the default framing,
//! in metres of the scene.

use super::geometry::P3;
use crate::drawing::{View, project};
use crate::kinematics::Corner;
use crate::kinematics::corner::Point;

/// Width of one character of a label, m (the viewer's text at the default framing).
const CHAR_W_M: f64 = 0.03;
/// Height of a label, m.
const LABEL_H_M: f64 = 0.11;
/// The least gap between two labels side by side, m.
const GAP_M: f64 = 0.06;
/// The lowest a label stands, m above the design road.
const MIN_Z_M: f64 = 0.03;

/// A named hardpoint: the part's point, where its name stands, the name.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Name {
    /// The point named, m (model frame, design).
    pub part: P3,
    /// Where the name stands, m.
    pub anchor: P3,
    /// The name.
    pub text: &'static str,
}

fn p3(p: &Point) -> P3 {
    [p.x, p.y, p.z]
}

fn overlaps(a: &Name, b: &Name) -> bool {
    [View::Front, View::Iso].iter().any(|&v| {
        let (pa, pb) = (project(v, a.anchor).0, project(v, b.anchor).0);
        let half =
            CHAR_W_M * (a.text.chars().count() + b.text.chars().count()) as f64 / 2.0 + GAP_M;
        (pa[0] - pb[0]).abs() < half && (pa[1] - pb[1]).abs() < LABEL_H_M
    })
}

/// The five names of corner `c` — spring top, upper pivot axis, A, lower
/// pivot axis, B — placed clear of each other where the steps allow.
pub fn hardpoint_names(c: &Corner) -> [Name; 5] {
    let mid = |a: &Point, b: &Point| p3(&((a + b) / 2.0));
    // part, preferred offset [dy, dz], the side it may move to (−1 inboard, +1 outboard), name
    let wanted: [(P3, [f64; 2], f64, &'static str); 5] = [
        (p3(&c.spring_upper), [0.0, 0.07], -1.0, "spring top"),
        (
            mid(&c.uca_front, &c.uca_rear),
            [-0.1, 0.085],
            -1.0,
            "upper pivot axis",
        ),
        (p3(&c.uca_outer), [0.1, 0.14], 1.0, "A · upper ball joint"),
        (
            mid(&c.lca_front, &c.lca_rear),
            [-0.1, -0.12],
            -1.0,
            "lower pivot axis",
        ),
        (p3(&c.lca_outer), [0.0, -0.24], 1.0, "B · lower ball joint"),
    ];
    // steps tried in turn: (label heights up, label widths sideways)
    let steps = [
        (0.0, 0.0),
        (1.0, 0.0),
        (-1.0, 0.0),
        (0.0, 1.0),
        (1.0, 1.0),
        (-1.0, 1.0),
        (2.0, 0.0),
        (-2.0, 0.0),
        (2.0, 1.0),
        (-2.0, 1.0),
        (0.0, 2.0),
        (3.0, 0.0),
        (3.0, 1.0),
    ];
    let mut placed: Vec<Name> = Vec::new();
    for (part, d, side, text) in wanted {
        let width = CHAR_W_M * text.chars().count() as f64;
        let at = |(k, j): (f64, f64)| Name {
            part,
            anchor: [
                part[0],
                part[1] + d[0] + side * j * width / 2.0,
                (part[2] + d[1] + k * LABEL_H_M).max(MIN_Z_M),
            ],
            text,
        };
        let clashes = |n: &Name| placed.iter().filter(|p| overlaps(n, p)).count();
        let name = steps
            .iter()
            .map(|&k| at(k))
            .min_by_key(|n| clashes(n))
            .expect("steps");
        placed.push(name);
    }
    [placed[0], placed[1], placed[2], placed[3], placed[4]]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_corners_names_do_not_overlap_and_stand_above_the_road() {
        for s in [
            crate::scene::load_embedded_thesis(&[]).unwrap(),
            crate::scene::load(std::path::Path::new("scenes/passenger_car.toml"), &[]).unwrap(),
        ] {
            let crate::scene::SceneKind::DoubleWishbone(w) = &s.kind else {
                panic!("a wishbone scene")
            };
            let names = hardpoint_names(&w.corner);
            for (i, a) in names.iter().enumerate() {
                assert!(a.anchor[2] >= MIN_Z_M);
                for b in &names[i + 1..] {
                    assert!(
                        !overlaps(a, b),
                        "{} and {} overlap: {names:?}",
                        a.text,
                        b.text
                    );
                }
            }
        }
    }
}
