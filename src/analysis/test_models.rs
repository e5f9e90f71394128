//! Reference models built by hand for the analysis tests: the thesis' rigid
//! 2-DOF quarter car (shared with the dynamics tests) and a pinned–pinned
//! beam-column.

pub use crate::dynamics::reference_models::thesis_rigid_2dof as quarter_car_2dof;

use crate::analysis::speed_map::SinusoidalRoad;
use crate::dynamics::road::RoadProfile;
use crate::scene::{SceneKind, load_embedded_thesis};

/// The sine road of Section 4.2.2 as the embedded thesis scene gives it.
pub fn thesis_road() -> SinusoidalRoad {
    let scene = load_embedded_thesis(&[]).unwrap();
    let SceneKind::DoubleWishbone(s) = scene.kind else {
        unreachable!("the thesis scene is a double wishbone")
    };
    let RoadProfile::Sine {
        wavelength_m,
        amplitude_m,
    } = s.road
    else {
        unreachable!("the thesis road is a sine")
    };
    SinusoidalRoad {
        wavelength_m,
        amplitude_m,
    }
}

/// A pinned–pinned Euler–Bernoulli beam-column, bending freedoms only,
/// assembled by hand from the thesis' element matrices (a test stand-in for
/// the project's fe module).
pub mod column {
    use nalgebra::DMatrix;

    /// Steel column data: E, Pa.
    pub const E_PA: f64 = 210e9;
    /// Second moment of area, m⁴.
    pub const I_M4: f64 = 8.0e-9;
    /// Mass per length, kg/m.
    pub const RHO_A_KG_PER_M: f64 = 2.0;
    /// Column length, m.
    pub const LENGTH_M: f64 = 0.4;
    /// Number of elements.
    pub const ELEMENTS: usize = 8;

    /// Bending part of the Euler–Bernoulli plane-frame element, thesis eqs
    /// 3.6 (K), 3.8 (S, per unit axial force, tension positive) and 3.10 (M)
    /// with ℓ = 2a, in the freedoms (v₁, θ₁, v₂, θ₂).
    fn element(l: f64) -> ([f64; 16], [f64; 16], [f64; 16]) {
        let k = E_PA * I_M4 / l.powi(3);
        let stiffness = [
            12.0,
            6.0 * l,
            -12.0,
            6.0 * l,
            6.0 * l,
            4.0 * l * l,
            -6.0 * l,
            2.0 * l * l,
            -12.0,
            -6.0 * l,
            12.0,
            -6.0 * l,
            6.0 * l,
            2.0 * l * l,
            -6.0 * l,
            4.0 * l * l,
        ]
        .map(|v| v * k);
        let geometric = [
            36.0,
            3.0 * l,
            -36.0,
            3.0 * l,
            3.0 * l,
            4.0 * l * l,
            -3.0 * l,
            -l * l,
            -36.0,
            -3.0 * l,
            36.0,
            -3.0 * l,
            3.0 * l,
            -l * l,
            -3.0 * l,
            4.0 * l * l,
        ]
        .map(|v| v / (30.0 * l));
        let mass = [
            156.0,
            22.0 * l,
            54.0,
            -13.0 * l,
            22.0 * l,
            4.0 * l * l,
            13.0 * l,
            -3.0 * l * l,
            54.0,
            13.0 * l,
            156.0,
            -22.0 * l,
            -13.0 * l,
            -3.0 * l * l,
            -22.0 * l,
            4.0 * l * l,
        ]
        .map(|v| v * RHO_A_KG_PER_M * l / 420.0);
        (stiffness, geometric, mass)
    }

    /// A pinned–pinned column of `ELEMENTS` elements, axial force
    /// `axial_force_n` (tension positive) in S. Freedoms (v, θ) per node with
    /// v = 0 removed at both ends: θ₀, (v₁, θ₁), …, θ_n.
    pub fn pinned_column(axial_force_n: f64) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        let full = 2 * (ELEMENTS + 1);
        let (mut k, mut s, mut m) = (
            DMatrix::zeros(full, full),
            DMatrix::zeros(full, full),
            DMatrix::zeros(full, full),
        );
        let (ke, se, me) = element(LENGTH_M / ELEMENTS as f64);
        for e in 0..ELEMENTS {
            for a in 0..4 {
                for b in 0..4 {
                    let (i, j) = (2 * e + a, 2 * e + b);
                    k[(i, j)] += ke[4 * a + b];
                    s[(i, j)] += se[4 * a + b] * axial_force_n;
                    m[(i, j)] += me[4 * a + b];
                }
            }
        }
        let kept: Vec<usize> = (0..full).filter(|&i| i != 0 && i != full - 2).collect();
        let reduce = |x: &DMatrix<f64>| {
            DMatrix::from_fn(kept.len(), kept.len(), |i, j| x[(kept[i], kept[j])])
        };
        (reduce(&k), reduce(&m), reduce(&s))
    }
}
