//! Pure drawing geometry, no viewer types: the plane (lateral y, height z) to
//! 3-D FLU mapping, the coil helix between its seats, A-arms as two members
//! from the fore and aft inner pivots to the outer joint, arm displacement
//! profiles through the element shape functions, and the wheel, body and
//! road shapes. Points are `[x, y, z]` in m (x forward, y left, z up).

use crate::fe::layout::FrameLayout;
use nalgebra::DVector;
use std::f64::consts::TAU;

/// A point in the vehicle frame, m.
pub type P3 = [f64; 3];

/// Plane point (lateral, vertical) to 3-D at fore–aft position `x_m`.
pub fn to_3d(plane_m: [f64; 2], x_m: f64) -> P3 {
    [x_m, plane_m[0], plane_m[1]]
}

/// `a + t (b − a)`.
pub fn lerp3(a: P3, b: P3, t: f64) -> P3 {
    [
        a[0] + t * (b[0] - a[0]),
        a[1] + t * (b[1] - a[1]),
        a[2] + t * (b[2] - a[2]),
    ]
}

/// `a + t (b − a)` in the plane.
pub fn lerp2(a: [f64; 2], b: [f64; 2], t: f64) -> [f64; 2] {
    [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
}

/// A coil spring from the seat `bottom` to the seat `top`: the polyline
/// starts at `bottom`, runs `turns` coils of `radius_m` about the axis and
/// ends at `top`, so its end points sit on the seats whatever their distance.
pub fn helix(bottom: P3, top: P3, radius_m: f64, turns: f64, samples_per_turn: usize) -> Vec<P3> {
    let axis = [top[0] - bottom[0], top[1] - bottom[1], top[2] - bottom[2]];
    let (e1, e2) = perpendicular_basis(axis);
    let n = ((turns * samples_per_turn as f64).ceil() as usize).max(2);
    let mut out = Vec::with_capacity(n + 3);
    out.push(bottom);
    for k in 0..=n {
        let t = k as f64 / n as f64;
        let (s, c) = (TAU * turns * t).sin_cos();
        let on_axis = lerp3(bottom, top, t);
        out.push([0, 1, 2].map(|i| on_axis[i] + radius_m * (c * e1[i] + s * e2[i])));
    }
    out.push(top);
    out
}

/// Two unit vectors perpendicular to `axis` and to each other.
fn perpendicular_basis(axis: P3) -> (P3, P3) {
    let len = norm(axis).max(f64::MIN_POSITIVE);
    let a = axis.map(|v| v / len);
    let helper = if a[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = normalise(cross(a, helper));
    (e1, cross(a, e1))
}

fn cross(a: P3, b: P3) -> P3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: P3) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

fn normalise(a: P3) -> P3 {
    let n = norm(a);
    a.map(|v| v / n)
}

/// A displacement profile along an arm: `(ξ, [Δy, Δz])` pairs, ξ ∈ [0, 1]
/// from the inner pivot line to the outer joint, Δ the drawn displacement, m.
pub type Profile = Vec<(f64, [f64; 2])>;

/// The straight profile of a rigid arm whose ends move by `inner` and `outer`.
pub fn rigid_profile(inner: [f64; 2], outer: [f64; 2]) -> Profile {
    vec![(0.0, inner), (1.0, outer)]
}

/// The drawn displacement profile of the FE arm `member` (its elements in
/// order from inner to outer node) for expanded freedoms `q_all`: the chord
/// between the true end displacements scaled by `rigid_scale`, plus the
/// bending and stretching off that chord (element shape functions, eq 3.4)
/// scaled by `bend_scale`. With `rigid_scale = 1` the ends are the nodal
/// displacements exactly.
pub fn fe_profile(
    layout: &FrameLayout,
    member: &str,
    q_all: &DVector<f64>,
    samples_per_element: usize,
    rigid_scale: f64,
    bend_scale: f64,
) -> Profile {
    let elements: Vec<usize> = (0..layout.elements.len())
        .filter(|&i| layout.elements[i].member == member)
        .collect();
    let (Some(&first), Some(&last)) = (elements.first(), elements.last()) else {
        return Profile::new();
    };
    let (n0, n1) = (layout.elements[first].start, layout.elements[last].end);
    let (a, b) = (layout.nodes[n0].position_m, layout.nodes[n1].position_m);
    let plane = |n: usize| {
        let d = layout.node_displacement(n, q_all);
        [d[0], d[1]]
    };
    let (d_in, d_out) = (plane(n0), plane(n1));
    let chord_len2 = (b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2);
    let samples = samples_per_element.max(2);
    let mut out = Profile::new();
    for (j, &e) in elements.iter().enumerate() {
        let el = &layout.elements[e];
        let (p0, p1) = (
            layout.nodes[el.start].position_m,
            layout.nodes[el.end].position_m,
        );
        let bent = layout.deflected_element(e, q_all, samples, 1.0);
        for (k, p) in bent.iter().enumerate().skip(usize::from(j > 0)) {
            let x0 = lerp2(p0, p1, k as f64 / (samples - 1) as f64);
            let xi = ((x0[0] - a[0]) * (b[0] - a[0]) + (x0[1] - a[1]) * (b[1] - a[1])) / chord_len2;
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

/// The drawn displacement of a profile at `xi` (linear between samples).
pub fn profile_at(profile: &Profile, xi: f64) -> [f64; 2] {
    let i = profile
        .iter()
        .position(|(x, _)| *x >= xi)
        .unwrap_or(profile.len() - 1)
        .max(1);
    let ((x0, d0), (x1, d1)) = (profile[i - 1], profile[i]);
    let t = if x1 > x0 {
        ((xi - x0) / (x1 - x0)).clamp(0.0, 1.0)
    } else {
        1.0
    };
    lerp2(d0, d1, t)
}

/// An A-arm: two members from the inner pivots at `x_m ± spread_m/2` on the
/// pivot line `inner_m` to the outer joint `outer_m` at `x_m`, each displaced
/// along its length by `profile`.
pub fn a_arm(
    inner_m: [f64; 2],
    outer_m: [f64; 2],
    x_m: f64,
    spread_m: f64,
    profile: &Profile,
) -> [Vec<P3>; 2] {
    let outer = to_3d(outer_m, x_m);
    [1.0, -1.0].map(|side| {
        let inner = to_3d(inner_m, x_m + side * spread_m / 2.0);
        profile
            .iter()
            .map(|&(xi, d)| {
                let p = lerp3(inner, outer, xi);
                [p[0], p[1] + d[0], p[2] + d[1]]
            })
            .collect()
    })
}

/// A circle of `radius_m` about `center` in the x–z plane (a wheel turning
/// about the lateral axis), `n` segments, closed.
pub fn wheel_ring(center: P3, radius_m: f64, n: usize) -> Vec<P3> {
    (0..=n)
        .map(|k| {
            let (s, c) = (TAU * k as f64 / n as f64).sin_cos();
            [
                center[0] + radius_m * c,
                center[1],
                center[2] + radius_m * s,
            ]
        })
        .collect()
}

/// A triangle mesh: positions and index triples.
#[derive(Debug, Clone, Default)]
pub struct Mesh {
    /// Vertex positions, m.
    pub positions: Vec<P3>,
    /// Triangles as vertex indices.
    pub triangles: Vec<[u32; 3]>,
}

/// The tread of a tire: an open band of radius `radius_m`, width `width_m`
/// about the lateral axis through `center`, with `n` segments.
pub fn tire_band(center: P3, radius_m: f64, width_m: f64, n: usize) -> Mesh {
    let mut mesh = Mesh::default();
    for side in [-0.5, 0.5] {
        let c = [center[0], center[1] + side * width_m, center[2]];
        mesh.positions
            .extend(wheel_ring(c, radius_m, n).into_iter().take(n));
    }
    let n32 = n as u32;
    for k in 0..n32 {
        let (a, b) = (k, (k + 1) % n32);
        mesh.triangles.push([a, b, n32 + b]);
        mesh.triangles.push([a, n32 + b, n32 + a]);
    }
    mesh
}

/// A road ribbon of width `width_m` centred on lateral `y_m`: one cross
/// section at each `(x, height)` pair.
pub fn road_ribbon(sections: &[(f64, f64)], y_m: f64, width_m: f64) -> Mesh {
    let mut mesh = Mesh::default();
    for &(x, z) in sections {
        mesh.positions.push([x, y_m - width_m / 2.0, z]);
        mesh.positions.push([x, y_m + width_m / 2.0, z]);
    }
    for k in 0..sections.len().saturating_sub(1) as u32 {
        let (a, b, c, d) = (2 * k, 2 * k + 1, 2 * k + 2, 2 * k + 3);
        mesh.triangles.push([a, c, b]);
        mesh.triangles.push([b, c, d]);
    }
    mesh
}

/// An axis-aligned box as (centre, half sizes), m.
pub type BoxShape = (P3, P3);

/// The body drawn as a box inboard of the inner pivots: from `inboard_m`
/// (lateral, ≤ the pivots) inward by `width_m`, between heights `z_m`, and
/// `length_m` long, centred on `x_m`.
pub fn body_box(x_m: f64, inboard_m: f64, width_m: f64, z_m: [f64; 2], length_m: f64) -> BoxShape {
    let center = [x_m, inboard_m - width_m / 2.0, (z_m[0] + z_m[1]) / 2.0];
    (
        center,
        [length_m / 2.0, width_m / 2.0, (z_m[1] - z_m[0]) / 2.0],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fe::element::Section;
    use crate::fe::wishbone::{Hardpoints, LinkForces, WishboneSpec, wishbone_model};
    use crate::fe::wishbone_node::WishboneNode;
    use crate::model::Rayleigh;
    use crate::rigid::QuarterCar;

    fn dist(a: P3, b: P3) -> f64 {
        norm([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
    }

    #[test]
    fn spring_ends_sit_on_the_seats_at_every_frame() {
        let top = [0.0, 0.5, 0.76];
        for frame in 0..50 {
            let bottom = [0.0, 0.5, 0.39 + 0.05 * (frame as f64 * 0.3).sin()];
            let h = helix(bottom, top, 0.05, 6.25, 24);
            assert_eq!(h[0], bottom);
            assert_eq!(*h.last().unwrap(), top);
            for p in &h {
                assert!(p[2] >= bottom[2] - 1e-12 && p[2] <= top[2] + 1e-12);
                let r = ((p[0]).powi(2) + (p[1] - 0.5).powi(2)).sqrt();
                assert!(r <= 0.05 + 1e-12);
            }
        }
    }

    fn thesis_fe() -> crate::fe::wishbone::FrameModel {
        let spec = WishboneSpec {
            quarter_car: QuarterCar {
                body_mass_kg: 750.0,
                wheel_mass_kg: 50.0,
                spring_rate_n_per_m: 340e3,
                tire_rate_n_per_m: 235e3,
                spring_seat_fraction: 0.5,
                spring_on_upper_arm: false,
                spring_motion_ratio: 0.5,
            },
            section: Section {
                youngs_modulus_pa: 2.1e11,
                density_kg_m3: 7830.0,
                area_m2: 6e-4,
                second_moment_m4: 1.2e-7,
            },
            elements_per_arm: 2,
            hardpoints: Hardpoints {
                upper_inner_m: [0.242, 0.51384],
                upper_outer_m: [0.642, 0.51384],
                lower_inner_m: [0.3, 0.26567],
                lower_outer_m: [0.7, 0.26567],
            },
        };
        wishbone_model("fe", &spec, LinkForces::default(), Rayleigh::NONE).unwrap()
    }

    #[test]
    fn bent_arm_ends_are_the_nodal_displacements() {
        let fe = thesis_fe();
        let q = DVector::from_fn(fe.model.dof_count(), |i, _| 1e-3 * ((i as f64) * 1.7).sin());
        let q_all = fe.layout.expand(&q);
        let node = WishboneNode::index;
        for (member, inner, outer) in [
            ("upper", WishboneNode::UpperInner, WishboneNode::UpperOuter),
            ("lower", WishboneNode::LowerInner, WishboneNode::LowerOuter),
        ] {
            let p = fe_profile(&fe.layout, member, &q_all, 9, 1.0, 20.0);
            let (di, d_o) = (
                fe.layout.node_displacement(node(inner), &q_all),
                fe.layout.node_displacement(node(outer), &q_all),
            );
            assert_eq!(p[0].0, 0.0);
            assert!((p.last().unwrap().0 - 1.0).abs() < 1e-12);
            for (got, want) in [(p[0].1, di), (p.last().unwrap().1, d_o)] {
                assert!(
                    (got[0] - want[0]).abs() < 1e-15 && (got[1] - want[1]).abs() < 1e-15,
                    "{got:?} vs {want:?}"
                );
            }
            // Drawn in 3-D, both members of the A-arm end on the displaced joints.
            let (hi, ho) = (
                fe.layout.nodes[node(inner)].position_m,
                fe.layout.nodes[node(outer)].position_m,
            );
            for m in a_arm(hi, ho, 1.0, 0.36, &p) {
                assert!(dist(*m.last().unwrap(), [1.0, ho[0] + d_o[0], ho[1] + d_o[1]]) < 1e-12);
            }
        }
    }

    #[test]
    fn unit_scales_reproduce_the_shape_functions_at_interior_nodes() {
        let fe = thesis_fe();
        let q = DVector::from_fn(fe.model.dof_count(), |i, _| 1e-3 * ((i as f64) * 0.9).cos());
        let q_all = fe.layout.expand(&q);
        let seat = WishboneNode::SpringSeat.index();
        let want = fe.layout.node_displacement(seat, &q_all);
        let got = profile_at(&fe_profile(&fe.layout, "lower", &q_all, 5, 1.0, 1.0), 0.5);
        assert!((got[0] - want[0]).abs() < 1e-14 && (got[1] - want[1]).abs() < 1e-14);
    }

    #[test]
    fn a_rigid_arm_is_straight_between_its_moved_ends() {
        let p = rigid_profile([0.0, 0.01], [0.0, -0.02]);
        let [fore, aft] = a_arm([0.3, 0.27], [0.7, 0.27], 0.0, 0.36, &p);
        assert!(
            dist(fore[0], [0.18, 0.3, 0.28]) < 1e-12 && dist(aft[0], [-0.18, 0.3, 0.28]) < 1e-12
        );
        assert!(dist(fore[1], [0.0, 0.7, 0.25]) < 1e-12);
        assert!((profile_at(&p, 0.5)[1] + 0.005).abs() < 1e-15);
    }

    #[test]
    fn tire_and_road_meshes_index_their_vertices() {
        let t = tire_band([0.0, 0.8, 0.33], 0.33, 0.225, 32);
        assert_eq!(t.positions.len(), 64);
        assert!(
            t.triangles
                .iter()
                .flatten()
                .all(|&i| (i as usize) < t.positions.len())
        );
        let r = road_ribbon(&[(0.0, 0.0), (0.1, 0.01), (0.2, 0.0)], 0.8, 0.4);
        assert_eq!((r.positions.len(), r.triangles.len()), (6, 4));
    }
}
