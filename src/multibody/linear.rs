//! The model linearised at its static equilibrium (docs/multibody.md §7,
//! eqs 25–28): M Δq̈ + C Δq̇ + K Δq = k_u Δu + c_u Δu̇ with M the mass matrix
//! at rest, K = −∂Q/∂q and C = −∂Q/∂q̇ analytic (the quadratic velocity terms
//! vanish at rest, and so does ∂M/∂q·q̈), the natural frequencies and damping
//! ratios from the complex eigenvalues of the first-order system, the
//! undamped frequencies and mode shapes from det(K − ω²M) = 0. A second,
//! independent linearisation by central differences of the generalized
//! forces ([`finite_difference`]) checks the analytic one.

use super::model::{Multibody, OutOfReach, RoadPoint};
use super::params::TireContact;
use super::statics::StaticEquilibrium;
use nalgebra::{Matrix2, Matrix4, Vector2};

/// The generalized coordinates' names: body heave, wheel travel relative to the body.
pub const DOF_LABELS: [&str; 2] = ["body.z", "wheel.travel"];

/// The linear model at rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linearised {
    /// Mass matrix, kg.
    pub mass: Matrix2<f64>,
    /// Damping matrix, N·s/m.
    pub damping: Matrix2<f64>,
    /// Stiffness matrix, N/m.
    pub stiffness: Matrix2<f64>,
    /// Road input through the tyre's rate: Q = k_u·u, N/m.
    pub road_stiffness_n_per_m: Vector2<f64>,
    /// Road input through the tyre's damping: Q = c_u·u̇, N·s/m.
    pub road_damping_n_s_per_m: Vector2<f64>,
}

/// One mode of the damped linear model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// Undamped natural frequency |λ|/2π of the eigenvalue pair, Hz.
    pub natural_hz: f64,
    /// Damping ratio −Re λ/|λ|.
    pub damping_ratio: f64,
    /// The undamped mode shape (z_b, s), largest component 1.
    pub shape: Vector2<f64>,
}

/// The analytic linearisation at `eq` (eqs 25–27).
pub fn linearise(model: &Multibody, eq: &StaticEquilibrium) -> Linearised {
    let p = &model.params;
    let m = &eq.motion;
    let law = &p.spring.law;
    let kt = match p.tire_contact {
        TireContact::Unilateral if eq.forces.tire_deflection_m <= 0.0 => 0.0,
        _ => p.tire_rate_n_per_m,
    };
    let ct = if kt == 0.0 {
        0.0
    } else {
        p.tire_damping_n_s_per_m
    };
    let g = p.gravity_m_s2;
    let curved: f64 = m.parts.iter().map(|p| p.mass_kg * p.com.a.z).sum();
    let sp = &m.spring;
    let ks = law.rate_n_per_m(eq.forces.spring_deflection_m);
    // eq 26: −∂Q_s/∂s
    let k_ss = kt + ks * sp.rate * sp.rate - eq.forces.spring_n * sp.curvature_per_m + g * curved;
    // a table damper: the mean of its bump and rebound slopes at rest
    let c_ss = ct + p.damper.linear_coefficient() * m.damper.rate * m.damper.rate;
    Linearised {
        mass: model.mass_matrix(m),
        damping: Matrix2::new(ct, ct, ct, c_ss),
        stiffness: Matrix2::new(kt, kt, kt, k_ss),
        road_stiffness_n_per_m: Vector2::new(kt, kt),
        road_damping_n_s_per_m: Vector2::new(ct, ct),
    }
}

/// The same matrices by central differences of the generalized forces
/// about the equilibrium, steps `h_m` in q and `h_m_per_s` in q̇ (the second
/// method: it shares only the force evaluation, not the derivatives, and
/// includes ∂M/∂q·q̈ and ∂h/∂q̇, both zero at rest). Fails where a step
/// leaves the linkage's reach.
pub fn finite_difference(
    model: &Multibody,
    eq: &StaticEquilibrium,
    h_m: f64,
    h_m_per_s: f64,
) -> Result<Linearised, OutOfReach> {
    // −(M q̈ + h − Q) at (q, q̇) with q̈ = 0: the generalized force left over,
    // under the road input (u, u̇)
    let left = |q: &Vector2<f64>, qd: &Vector2<f64>, u: f64, ud: f64| {
        let m = model.motion_at(q[1])?;
        let road = RoadPoint {
            height_m: u,
            rate_m_per_s: ud,
        };
        Ok::<_, OutOfReach>(
            model.forces(&m, q, qd, &road).generalized_n - model.velocity_terms(&m, qd[1]),
        )
    };
    let (q0, z) = (eq.q, Vector2::zeros());
    let mut stiffness = Matrix2::zeros();
    let mut damping = Matrix2::zeros();
    for j in 0..2 {
        let mut e = Vector2::zeros();
        e[j] = 1.0;
        let dk = (left(&(q0 + e * h_m), &z, 0.0, 0.0)? - left(&(q0 - e * h_m), &z, 0.0, 0.0)?)
            / (2.0 * h_m);
        let dc = (left(&q0, &(e * h_m_per_s), 0.0, 0.0)? - left(&q0, &(-e * h_m_per_s), 0.0, 0.0)?)
            / (2.0 * h_m_per_s);
        stiffness.set_column(j, &(-dk));
        damping.set_column(j, &(-dc));
    }
    Ok(Linearised {
        mass: model.mass_matrix(&model.motion_at(q0[1])?),
        damping,
        stiffness,
        road_stiffness_n_per_m: (left(&q0, &z, h_m, 0.0)? - left(&q0, &z, -h_m, 0.0)?)
            / (2.0 * h_m),
        road_damping_n_s_per_m: (left(&q0, &z, 0.0, h_m_per_s)? - left(&q0, &z, 0.0, -h_m_per_s)?)
            / (2.0 * h_m_per_s),
    })
}

impl Linearised {
    /// The undamped natural frequencies, rad/s, ascending: the roots ω² of
    /// det(K − ω²M) = 0, a quadratic in ω² (eq 28), solved without cancellation.
    pub fn undamped_rad_s(&self) -> [f64; 2] {
        let (m, k) = (&self.mass, &self.stiffness);
        let a = m.determinant();
        let b = -(m[(0, 0)] * k[(1, 1)] + m[(1, 1)] * k[(0, 0)]
            - m[(0, 1)] * k[(1, 0)]
            - m[(1, 0)] * k[(0, 1)]);
        let c = k.determinant();
        let disc = (b * b - 4.0 * a * c).max(0.0).sqrt();
        let big = (-b + disc.copysign(-b)) / (2.0 * a);
        let small = if big != 0.0 { c / (a * big) } else { 0.0 };
        let (lo, hi) = if small <= big {
            (small, big)
        } else {
            (big, small)
        };
        [lo.max(0.0).sqrt(), hi.max(0.0).sqrt()]
    }

    /// The undamped mode shape at ω²: the null vector of K − ω²M.
    fn shape(&self, w2: f64) -> Vector2<f64> {
        let d = self.stiffness - self.mass * w2;
        // the row with the larger entries gives the direction
        let r = if d.row(0).amax() >= d.row(1).amax() {
            0
        } else {
            1
        };
        let v = Vector2::new(d[(r, 1)], -d[(r, 0)]);
        let v = if v.amax() == 0.0 {
            Vector2::new(1.0, 0.0)
        } else {
            v
        };
        let big = if v[0].abs() >= v[1].abs() { v[0] } else { v[1] };
        v / big
    }

    /// The modes, ascending in frequency: natural frequency and damping
    /// ratio of each complex eigenvalue pair λ of [[0, I], [−M⁻¹K, −M⁻¹C]]
    /// (ω_n = |λ|, ζ = −Re λ/|λ|; an overdamped pair gives two real roots,
    /// reported as one mode with ζ from their product and sum), with the
    /// undamped mode shapes.
    pub fn modes(&self) -> Vec<Mode> {
        let minv = self.mass.try_inverse().unwrap_or_else(Matrix2::zeros);
        let (mk, mc) = (minv * self.stiffness, minv * self.damping);
        let mut a = Matrix4::zeros();
        for i in 0..2 {
            a[(i, i + 2)] = 1.0;
            for j in 0..2 {
                a[(2 + i, j)] = -mk[(i, j)];
                a[(2 + i, 2 + j)] = -mc[(i, j)];
            }
        }
        let ev = a.complex_eigenvalues();
        let mut complex: Vec<(f64, f64)> = ev
            .iter()
            .filter(|l| l.im > 0.0)
            .map(|l| (l.norm(), -l.re / l.norm()))
            .collect();
        let mut real: Vec<f64> = ev.iter().filter(|l| l.im == 0.0).map(|l| l.re).collect();
        real.sort_by(|x, y| y.total_cmp(x));
        for pair in real.chunks(2) {
            if let [l1, l2] = pair {
                let wn = (l1 * l2).abs().sqrt();
                complex.push((wn, -(l1 + l2) / (2.0 * wn)));
            }
        }
        complex.sort_by(|x, y| x.0.total_cmp(&y.0));
        let undamped = self.undamped_rad_s();
        complex
            .iter()
            .zip(undamped)
            .map(|(&(wn, zeta), w0)| Mode {
                natural_hz: wn / (2.0 * std::f64::consts::PI),
                damping_ratio: zeta,
                shape: self.shape(w0 * w0),
            })
            .collect()
    }
}
