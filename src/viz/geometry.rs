//! Pure drawing geometry of the viewer's static shapes, no viewer types:
//! the body box and the road ribbon. The moving parts (arms, upright, coil,
//! tyre) come from [`crate::drawing`]. Points are `[x, y, z]` in m (x forward,
//! y left, z up).

pub use crate::drawing::parts::P3;

/// A triangle mesh: positions and index triples.
#[derive(Debug, Clone, Default)]
pub struct Mesh {
    /// Vertex positions, m.
    pub positions: Vec<P3>,
    /// Triangles as vertex indices.
    pub triangles: Vec<[u32; 3]>,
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

    #[test]
    fn road_ribbon_indexes_its_vertices() {
        let r = road_ribbon(&[(0.0, 0.0), (0.1, 0.01), (0.2, 0.0)], 0.8, 0.4);
        assert_eq!((r.positions.len(), r.triangles.len()), (6, 4));
        assert!(
            r.triangles
                .iter()
                .flatten()
                .all(|&i| (i as usize) < r.positions.len())
        );
    }
}
