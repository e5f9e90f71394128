//! Projections of the 3-D parts to a picture plane: the front view looks
//! rearward along −x onto the suspension plane (lateral y to the right,
//! height z up, as the thesis' Fig. 3.5), the iso view from front-left-above.

use super::parts::P3;

/// A camera.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum View {
    /// Onto the y–z plane: picture x = y (lateral), picture y = z.
    Front,
    /// Isometric from ahead, outboard and above.
    Iso,
}

impl View {
    /// Parses `front` or `iso`.
    pub fn parse(s: &str) -> Option<View> {
        match s {
            "front" => Some(View::Front),
            "iso" => Some(View::Iso),
            _ => None,
        }
    }
}

/// The picture coordinates of `p` (m; y up), and its depth (larger: nearer).
pub fn project(view: View, p: P3) -> ([f64; 2], f64) {
    match view {
        View::Front => ([p[1], p[2]], p[0]),
        View::Iso => {
            // Azimuth 35° from the front towards the outboard side, 25° down.
            let (sa, ca) = 35f64.to_radians().sin_cos();
            let (se, ce) = 25f64.to_radians().sin_cos();
            let right = ca * p[1] - sa * p[0];
            let fwd = sa * p[1] + ca * p[0];
            ([right, ce * p[2] - se * fwd], ce * fwd + se * p[2])
        }
    }
}
