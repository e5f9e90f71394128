//! Where a frame model's elements are, so results can be drawn and probed:
//! node positions, each element's end freedoms, and the element shape
//! functions (thesis eq 3.4: linear in u, cubic Hermite in v) that draw a
//! member bent.

use super::frame::{Frame, Node};
use nalgebra::{DMatrix, DVector};

/// One element as placed in the plane.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementLayout {
    /// The member it belongs to (`upper`, `lower`, …).
    pub member: String,
    /// Start node index.
    pub start: usize,
    /// End node index.
    pub end: usize,
    /// Length ℓ, m.
    pub length_m: f64,
    /// Inclination β, rad.
    pub angle_rad: f64,
    /// Equation numbers of its end freedoms in the assembled (unreduced) frame.
    pub dofs: [Option<usize>; 6],
}

/// Geometry of a frame model and the map from its coordinates to every
/// assembled freedom.
#[derive(Debug, Clone)]
pub struct FrameLayout {
    /// Nodes with names and positions.
    pub nodes: Vec<Node>,
    /// Each node's (u, v, rot) equation numbers in the assembled frame.
    pub node_dofs: Vec<[Option<usize>; 3]>,
    /// Elements.
    pub elements: Vec<ElementLayout>,
    /// Assembled freedoms from model coordinates: `q_all = expand · q`.
    pub expand: DMatrix<f64>,
}

impl FrameLayout {
    /// Builds the layout of `frame` whose assembly gave `node_dofs`,
    /// `member_dofs`, reduced with `expand`.
    pub fn new(
        frame: &Frame,
        node_dofs: Vec<[Option<usize>; 3]>,
        member_dofs: &[[Option<usize>; 6]],
        expand: DMatrix<f64>,
    ) -> Self {
        let elements = frame
            .members
            .iter()
            .enumerate()
            .map(|(i, m)| {
                let (length_m, angle_rad) = frame.member_length_and_angle(i);
                ElementLayout {
                    member: m.name.clone(),
                    start: m.start,
                    end: m.end,
                    length_m,
                    angle_rad,
                    dofs: member_dofs[i],
                }
            })
            .collect();
        FrameLayout {
            nodes: frame.nodes.clone(),
            node_dofs,
            elements,
            expand,
        }
    }

    /// All assembled freedoms for model coordinates `q`.
    pub fn expand(&self, q: &DVector<f64>) -> DVector<f64> {
        &self.expand * q
    }

    /// Global displacement (u, v, rot) of node `node` for expanded freedoms.
    pub fn node_displacement(&self, node: usize, q_all: &DVector<f64>) -> [f64; 3] {
        self.node_dofs[node].map(|d| d.map_or(0.0, |e| q_all[e]))
    }

    /// Global end displacements of element `element` for expanded freedoms.
    pub fn end_displacements(&self, element: usize, q_all: &DVector<f64>) -> [f64; 6] {
        self.elements[element]
            .dofs
            .map(|d| d.map_or(0.0, |e| q_all[e]))
    }

    /// Points along element `element`, bent by its shape functions: `samples`
    /// points (≥ 2) from start to end, each the undeformed position plus
    /// `magnification` times the interpolated displacement, m.
    pub fn deflected_element(
        &self,
        element: usize,
        q_all: &DVector<f64>,
        samples: usize,
        magnification: f64,
    ) -> Vec<[f64; 2]> {
        let e = &self.elements[element];
        let d = self.end_displacements(element, q_all);
        let (s, c) = e.angle_rad.sin_cos();
        // Global -> local end displacements, eq 3.13.
        let local = [
            c * d[0] + s * d[1],
            -s * d[0] + c * d[1],
            d[2],
            c * d[3] + s * d[4],
            -s * d[3] + c * d[4],
            d[5],
        ];
        let p0 = self.nodes[e.start].position_m;
        (0..samples)
            .map(|k| {
                let xi = k as f64 / (samples - 1) as f64;
                let (u, v) = local_displacement(&local, e.length_m, xi);
                let x = xi * e.length_m + magnification * u;
                let y = magnification * v;
                [p0[0] + c * x - s * y, p0[1] + s * x + c * y]
            })
            .collect()
    }
}

/// Axial (linear) and transverse (cubic Hermite) displacement at `xi ∈ [0, 1]`
/// along an element of length `length_m` with local end displacements
/// `{u₁, v₁, θ₁, u₂, v₂, θ₂}` (eq 3.4).
pub fn local_displacement(d: &[f64; 6], length_m: f64, xi: f64) -> (f64, f64) {
    let u = (1.0 - xi) * d[0] + xi * d[3];
    let (x2, x3) = (xi * xi, xi * xi * xi);
    let n1 = 1.0 - 3.0 * x2 + 2.0 * x3;
    let n2 = length_m * (xi - 2.0 * x2 + x3);
    let n3 = 3.0 * x2 - 2.0 * x3;
    let n4 = length_m * (x3 - x2);
    (u, n1 * d[1] + n2 * d[2] + n3 * d[4] + n4 * d[5])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermite_interpolation_matches_end_values_and_slopes() {
        let d = [0.1, 0.2, 0.3, -0.4, 0.5, -0.6];
        let l = 0.7;
        assert_eq!(local_displacement(&d, l, 0.0), (0.1, 0.2));
        let (u1, v1) = local_displacement(&d, l, 1.0);
        assert!((u1 + 0.4).abs() < 1e-15 && (v1 - 0.5).abs() < 1e-15);
        let h = 1e-6;
        for (xi, slope) in [(0.0_f64, d[2]), (1.0_f64, d[5])] {
            let a = local_displacement(&d, l, (xi - h).max(0.0)).1;
            let b = local_displacement(&d, l, (xi + h).min(1.0)).1;
            let dv_dx = (b - a) / ((xi + h).min(1.0) - (xi - h).max(0.0)) / l;
            assert!((dv_dx - slope).abs() < 1e-5, "{dv_dx} vs {slope}");
        }
    }

    #[test]
    fn hermite_reproduces_a_cubic_exactly() {
        // v(x) = x³ − x on [0, L]: end slopes −1 and 3L² − 1.
        let l = 2.0;
        let exact = |x: f64| x * x * x - x;
        let d = [0.0, exact(0.0), -1.0, 0.0, exact(l), 3.0 * l * l - 1.0];
        for k in 0..=10 {
            let xi = k as f64 / 10.0;
            assert!((local_displacement(&d, l, xi).1 - exact(xi * l)).abs() < 1e-12);
        }
    }
}
