//! The kinematic state of the corner at one wheel travel and its velocity
//! Jacobians (docs/multibody.md §2, eqs 4–9).
//!
//! The generalized coordinates are q = (z_b, s): the body's heave on its
//! vertical guide and the wheel centre's travel relative to the body (the
//! driven travel of [`crate::kinematics::solver::Linkage`], bump +). The body
//! does not rotate, so every point of the linkage moves as
//! ṗ = ẑ·ż_b + p′(s)·ṡ and every part turns with ω = w(s)·ṡ. From the exact
//! pose x(s) = (θ_L, θ_U, R) the first derivatives come from the
//! implicit-function theorem, J·x′ = e₅ (eq 5), and the second from the
//! constraints differentiated twice, J·x″ = −γ(x′) (eq 6), with the same
//! Jacobian J: the centripetal terms of each arm's turn and of the upright's
//! rotation. So the velocity Jacobians and their derivatives along s are
//! analytic (no finite differences), which the energy balance needs.

use super::params::{MultibodyParams, Part};
use crate::kinematics::corner::Point;
use crate::kinematics::solver::{Input, Linkage, Pose, State, Vector5};
use nalgebra::{Matrix3, Vector3};

/// Index of the lower arm in [`Motion::parts`].
pub const LOWER_ARM: usize = 0;
/// Index of the upper arm in [`Motion::parts`].
pub const UPPER_ARM: usize = 1;
/// Index of the upright (the unsprung body) in [`Motion::parts`].
pub const UPRIGHT: usize = 2;

/// A point's position (body frame) and its first two derivatives along s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMotion {
    /// Position in the body frame, m.
    pub p: Point,
    /// dp/ds (eq 7).
    pub v: Vector3<f64>,
    /// d²p/ds² (eq 8).
    pub a: Vector3<f64>,
}

/// One part's motion: its centre of mass as a [`PointMotion`], its angular
/// velocity per unit ṡ and that rate's derivative, its inertia turned with it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PartMotion {
    /// Mass, kg.
    pub mass_kg: f64,
    /// The centre of mass.
    pub com: PointMotion,
    /// Angular velocity per unit ṡ, rad/m.
    pub w: Vector3<f64>,
    /// dw/ds, rad/m².
    pub wd: Vector3<f64>,
    /// Inertia about the centre of mass in the current orientation,
    /// R·I₀·Rᵀ, kg·m².
    pub inertia: Matrix3<f64>,
}

/// A two-point element (spring, damper): length and its derivatives along s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineMotion {
    /// Length L, m.
    pub length_m: f64,
    /// dL/ds (−L′ is the motion ratio).
    pub rate: f64,
    /// d²L/ds², 1/m.
    pub curvature_per_m: f64,
    /// Unit vector from the arm end to the body end.
    pub unit: Vector3<f64>,
    /// The arm end.
    pub seat: PointMotion,
}

/// Everything that depends on the wheel travel s alone.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    /// The wheel travel s, m.
    pub travel_m: f64,
    /// The linkage's configuration.
    pub state: State,
    /// Every hardpoint (body frame).
    pub pose: Pose,
    /// x′ = (θ_L′, θ_U′, ω_u) per unit s (eq 5).
    pub dx: Vector5,
    /// x″ (eq 6).
    pub ddx: Vector5,
    /// Lower arm, upper arm, upright ([`LOWER_ARM`], [`UPPER_ARM`], [`UPRIGHT`]).
    pub parts: [PartMotion; 3],
    /// The lower ball joint B.
    pub lca_outer: PointMotion,
    /// The upper ball joint A.
    pub uca_outer: PointMotion,
    /// The tie rod's outer end T.
    pub tierod_outer: PointMotion,
    /// The wheel centre W.
    pub wheel_center: PointMotion,
    /// The spring.
    pub spring: LineMotion,
    /// The damper.
    pub damper: LineMotion,
}

/// One arm's pivot axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// The front pivot (a point of the axis), m.
    pub pivot: Point,
    /// The rear pivot, m.
    pub rear: Point,
    /// Unit direction front → rear.
    pub u: Vector3<f64>,
}

impl Axis {
    fn new(front: Point, rear: Point) -> Axis {
        Axis {
            pivot: front,
            rear,
            u: (rear - front).normalize(),
        }
    }

    /// Rodrigues' rotation by θ about u.
    pub fn rotation(&self, theta: f64) -> Matrix3<f64> {
        let u = self.u;
        let (s, c) = theta.sin_cos();
        Matrix3::identity() * c + u.cross_matrix() * s + u * u.transpose() * (1.0 - c)
    }

    /// A point of the arm, design position `p0`, at θ with θ′, θ″ (eqs 7–8):
    /// p′ = θ′ u×r, p″ = θ″ u×r + θ′² u×(u×r), r = p − P.
    fn point(&self, p0: &Point, theta: f64, d1: f64, d2: f64) -> PointMotion {
        let r = self.rotation(theta) * (p0 - self.pivot);
        let ur = self.u.cross(&r);
        PointMotion {
            p: self.pivot + r,
            v: ur * d1,
            a: ur * d2 + self.u.cross(&ur) * (d1 * d1),
        }
    }
}

/// The linkage prepared for the multibody model.
#[derive(Debug, Clone)]
pub struct Geometry {
    /// The exact position solver.
    pub linkage: Linkage,
    /// The lower arm's pivot axis.
    pub lower: Axis,
    /// The upper arm's pivot axis.
    pub upper: Axis,
    parts: [Part; 3],
    spring_on_upper: bool,
}

/// The travel-driven input of the linkage (no roll, no rack travel).
pub fn bump(travel_m: f64) -> Input {
    Input {
        travel_m,
        ..Input::default()
    }
}

impl Geometry {
    /// Prepares validated parameters.
    pub fn new(p: &MultibodyParams) -> Geometry {
        let c = &p.corner;
        Geometry {
            linkage: Linkage::new(c),
            lower: Axis::new(c.lca_front, c.lca_rear),
            upper: Axis::new(c.uca_front, c.uca_rear),
            parts: [p.lower_arm, p.upper_arm, p.upright],
            spring_on_upper: c.spring_arm == crate::kinematics::SpringArm::Upper,
        }
    }

    /// The motion at travel `s` in the solved configuration `state`
    /// (`None` where the constraint Jacobian is singular).
    pub fn motion(&self, s: f64, state: &State) -> Option<Motion> {
        let input = bump(s);
        let (_, j) = self.linkage.residual_and_jacobian(state, &input);
        let lu = j.lu();
        let mut e5 = Vector5::zeros();
        e5[4] = 1.0;
        let dx = lu.solve(&e5)?;
        let c = &self.linkage.corner;
        let pose = self.linkage.pose(state, &input);
        let (tl, tu) = (state.theta_lower, state.theta_upper);
        let omega = Vector3::new(dx[2], dx[3], dx[4]);
        let rot = state.upright.to_rotation_matrix().into_inner();
        // first derivatives, then γ of eq 6 from them
        let b1 = self.lower.point(&c.lca_outer, tl, dx[0], 0.0);
        let a1 = self.upper.point(&c.uca_outer, tu, dx[1], 0.0);
        let b = b1.p;
        let cent = |p: &Point| omega.cross(&omega.cross(&(p - b)));
        let rt = pose.tierod_outer - b;
        let t_v = b1.v + omega.cross(&rt);
        let d = pose.tierod_outer - pose.tierod_inner;
        let l = self.linkage.tie_rod_m();
        let mut gamma = Vector5::zeros();
        let g3 = b1.a + cent(&pose.uca_outer) - a1.a;
        gamma[0] = g3.x;
        gamma[1] = g3.y;
        gamma[2] = g3.z;
        gamma[3] = (t_v.norm_squared() + d.dot(&(b1.a + cent(&pose.tierod_outer)))) / l;
        gamma[4] = b1.a.z + cent(&pose.wheel_center).z;
        let ddx = lu.solve(&(-gamma))?;
        let alpha = Vector3::new(ddx[2], ddx[3], ddx[4]);
        let lower_pt = |p0: &Point| self.lower.point(p0, tl, dx[0], ddx[0]);
        let upper_pt = |p0: &Point| self.upper.point(p0, tu, dx[1], ddx[1]);
        let bm = lower_pt(&c.lca_outer);
        // a point of the upright (eqs 7–8): p′ = B′ + ω×r, p″ = B″ + α×r + ω×(ω×r)
        let upright_pt = |p0: &Point| {
            let r = rot * (p0 - c.lca_outer);
            PointMotion {
                p: bm.p + r,
                v: bm.v + omega.cross(&r),
                a: bm.a + alpha.cross(&r) + omega.cross(&omega.cross(&r)),
            }
        };
        let arm_part = |part: &Part, axis: &Axis, theta: f64, k: usize| {
            let rm = axis.rotation(theta);
            PartMotion {
                mass_kg: part.mass_kg,
                com: axis.point(&part.com_m, theta, dx[k], ddx[k]),
                w: axis.u * dx[k],
                wd: axis.u * ddx[k],
                inertia: rm * part.inertia_kg_m2.tensor() * rm.transpose(),
            }
        };
        let [pl, pu, pr] = &self.parts;
        let parts = [
            arm_part(pl, &self.lower, tl, 0),
            arm_part(pu, &self.upper, tu, 1),
            PartMotion {
                mass_kg: pr.mass_kg,
                com: upright_pt(&pr.com_m),
                w: omega,
                wd: alpha,
                inertia: rot * pr.inertia_kg_m2.tensor() * rot.transpose(),
            },
        ];
        let seat = |p0: &Point| {
            if self.spring_on_upper {
                upper_pt(p0)
            } else {
                lower_pt(p0)
            }
        };
        let line = |top: &Point, p0: &Point| {
            let seat = seat(p0);
            let r = top - seat.p;
            let len = r.norm();
            let unit = r / len;
            let rate = -unit.dot(&seat.v);
            // eq 9: L″ = (|p′|² − L′²)/L − ê·p″
            let curvature = (seat.v.norm_squared() - rate * rate) / len - unit.dot(&seat.a);
            LineMotion {
                length_m: len,
                rate,
                curvature_per_m: curvature,
                unit,
                seat,
            }
        };
        Some(Motion {
            travel_m: s,
            state: *state,
            pose,
            dx,
            ddx,
            parts,
            lca_outer: bm,
            uca_outer: upper_pt(&c.uca_outer),
            tierod_outer: upright_pt(&c.tierod_outer),
            wheel_center: upright_pt(&c.wheel_center),
            spring: line(&c.spring_upper, &c.spring_lower),
            damper: line(&c.damper_upper, &c.damper_lower),
        })
    }
}
