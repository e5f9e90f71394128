//! The pushrod (pullrod) and rocker of one corner (docs/kinematics.md §8).
//!
//! The rocker (bellcrank) turns on the body about a fixed pivot axis by an
//! angle θ_R; the rod joins its outer end on an arm or the upright to its
//! inner end on the rocker and keeps its length L. With the linkage's five
//! unknowns solved (`super::solver`), the rod's outer end P_o is known and
//! θ_R solves one scalar equation,
//!
//! f(θ_R) = (|P_o − P_i(θ_R)|² − L²)/(2L) = 0,  P_i(θ) = R(θ)·(P_i₀ − O) + O,
//!
//! by Newton's method to 1e-12 m (f is a length: the rod's stretch to first
//! order). f′(θ) = −e·(a × (P_i − O)), e = (P_o − P_i)/L: zero where the
//! rod is square to its inner end's path — the rod over centre on the
//! rocker, where the rocker cannot be driven on. The rates follow from the
//! implicit-function theorem: dθ_R = e·dP_o / e·(a × (P_i − O)).
//!
//! Hand-written: one scalar Newton iteration with its exact derivative, a
//! few lines that need no solver crate.

use super::corner::{Point, RodKind, RodMount};
use super::solver::{Arm, SolveError};
use nalgebra::{Unit, Vector3};

/// Iterations of the rocker's Newton solve at most.
const MAX_ITERATIONS: usize = 30;

/// The rod and rocker prepared for solving.
#[derive(Debug, Clone, Copy)]
pub struct RockerLink {
    /// Pushrod or pullrod.
    pub kind: RodKind,
    /// What carries the rod's outer end.
    pub mount: RodMount,
    /// The rocker's pivot axis.
    pub(crate) arm: Arm,
    /// The rod's outer end at design.
    pub rod_outer: Point,
    /// The rod's inner end at design.
    pub rod_inner: Point,
    /// The rod's length, m.
    pub length_m: f64,
}

impl RockerLink {
    /// The rod and rocker of `r`.
    pub fn new(r: &super::corner::Rocker) -> RockerLink {
        RockerLink {
            kind: r.kind,
            mount: r.mount,
            arm: Arm {
                pivot: r.pivot,
                axis: Unit::new_normalize(r.axis_point - r.pivot),
            },
            rod_outer: r.rod_outer,
            rod_inner: r.rod_inner,
            length_m: (r.rod_inner - r.rod_outer).norm(),
        }
    }

    /// A point of the rocker (given at design) turned by `theta`.
    pub fn rotate(&self, p: &Point, theta: f64) -> Point {
        self.arm.rotate(p, theta)
    }

    /// d p/dθ of a rocker point `p` (turned).
    pub fn velocity(&self, p: &Point) -> Vector3<f64> {
        self.arm.velocity(p)
    }

    /// The rocker's unit pivot axis.
    pub fn axis(&self) -> Vector3<f64> {
        self.arm.axis.into_inner()
    }

    /// A point on the pivot axis.
    pub fn pivot(&self) -> Point {
        self.arm.pivot
    }

    /// f(θ) and f′(θ) for the rod's outer end at `outer`.
    pub fn residual_and_slope(&self, outer: &Point, theta: f64) -> (f64, f64) {
        let inner = self.rotate(&self.rod_inner, theta);
        let d = outer - inner;
        let l = self.length_m;
        let e = d / l;
        (
            (d.norm_squared() - l * l) / (2.0 * l),
            -e.dot(&self.velocity(&inner)),
        )
    }

    /// |cos| of the angle between the rod and its inner end's path on the
    /// rocker (0: the rod over centre, square to the path).
    pub fn leverage(&self, outer: &Point, theta: f64) -> f64 {
        let inner = self.rotate(&self.rod_inner, theta);
        let v = self.velocity(&inner);
        let d = outer - inner;
        if v.norm() > 0.0 && d.norm() > 0.0 {
            (d.dot(&v) / (d.norm() * v.norm())).abs()
        } else {
            0.0
        }
    }

    /// The rocker angle with the rod's outer end at `outer`, by Newton's
    /// method from `guess`, converged to 1e-12 m.
    pub fn solve(&self, outer: &Point, guess: f64) -> Result<f64, SolveError> {
        let mut theta = guess;
        let mut best = f64::INFINITY;
        for _ in 0..MAX_ITERATIONS {
            let (f, slope) = self.residual_and_slope(outer, theta);
            if !f.is_finite() {
                break;
            }
            best = best.min(f.abs());
            if f.abs() <= super::solver::TOLERANCE_M * 0.1 {
                return Ok(theta);
            }
            // a slope below 1e-6 m/rad: the rod is square to the rocker
            if slope.abs() < 1e-6 * self.length_m {
                return Err(SolveError::RockerOverCentre);
            }
            let step = -f / slope;
            if step.abs() > 1.0 {
                return Err(SolveError::RockerUnreachable { residual_m: best });
            }
            theta += step;
        }
        let f = self.residual_and_slope(outer, theta).0;
        if f.abs() <= super::solver::TOLERANCE_M {
            Ok(theta)
        } else {
            Err(SolveError::RockerUnreachable {
                residual_m: best.min(f.abs()),
            })
        }
    }

    /// dθ_R per unit motion `outer_velocity` of the rod's outer end, at the
    /// solved angle `theta` (`None`: the rod over centre).
    pub fn rate(&self, outer: &Point, theta: f64, outer_velocity: &Vector3<f64>) -> Option<f64> {
        let inner = self.rotate(&self.rod_inner, theta);
        let e = (outer - inner) / self.length_m;
        let den = e.dot(&self.velocity(&inner));
        (den.abs() > 1e-12 * self.length_m).then(|| e.dot(outer_velocity) / den)
    }
}
