//! The exact position solution of one corner (docs/kinematics.md §2).
//!
//! Each arm turns about its pivot axis by an angle θ; the upright is a rigid
//! body carried by the lower ball joint B, whose position the lower arm
//! gives, and turned by a rotation R. Five unknowns `x = (θ_L, θ_U, φ)`, with
//! φ a rotation increment (R ← exp(φ)·R), meet five equations:
//!
//! - `B(θ_L) + R·(A₀ − B₀) − A(θ_U) = 0` — the upright reaches the upper ball joint (3),
//! - `(|T − T_i|² − ℓ²)/(2ℓ) = 0` — the tie rod keeps its length ℓ, with the
//!   rack end `T_i` moved by the rack travel along y (1),
//! - `n·(W − g) − h = 0` — the wheel centre W is at the driven height above the
//!   road plane (normal n, through g): bump travel, body roll (1).
//!
//! Newton's method with the analytic Jacobian, converged to 1e-12 m. A
//! singular Jacobian or no convergence is an error, never a best fit.
//!
//! With pushrod or pullrod actuation the rocker's angle follows once the
//! five are solved: one scalar equation, the rod's length ([`super::rocker`]).

use super::corner::{Corner, Part, Point, RodMount};
use super::rocker::RockerLink;
use nalgebra::{Matrix3, SMatrix, SVector, Unit, UnitQuaternion, Vector3};

/// Residual tolerance of a solved pose, m.
pub const TOLERANCE_M: f64 = 1e-12;
const MAX_ITERATIONS: usize = 30;

/// The five unknowns' vector.
pub type Vector5 = SVector<f64, 5>;
/// The 5×5 Jacobian.
pub type Matrix5 = SMatrix<f64, 5, 5>;

/// What drives the linkage.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Input {
    /// Wheel-centre travel normal to the road, m, bump positive.
    pub travel_m: f64,
    /// Body roll about the x axis through the ground point on the centreline,
    /// rad, positive left side up (ISO 8855): in the body frame the road tilts by −roll.
    pub roll_rad: f64,
    /// Rack travel, m, positive toward +y (left).
    pub rack_m: f64,
}

/// The linkage's configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// Lower arm rotation about its pivot axis (front → rear), rad.
    pub theta_lower: f64,
    /// Upper arm rotation about its pivot axis (front → rear), rad.
    pub theta_upper: f64,
    /// Upright rotation from design.
    pub upright: UnitQuaternion<f64>,
    /// Rocker rotation about its pivot axis, rad (0 with direct actuation).
    pub theta_rocker: f64,
}

impl State {
    /// The design position.
    pub fn design() -> State {
        State {
            theta_lower: 0.0,
            theta_upper: 0.0,
            upright: UnitQuaternion::identity(),
            theta_rocker: 0.0,
        }
    }

    /// The state moved by the increment `dx`.
    pub fn step(&self, dx: &Vector5) -> State {
        State {
            theta_lower: self.theta_lower + dx[0],
            theta_upper: self.theta_upper + dx[1],
            upright: UnitQuaternion::from_scaled_axis(Vector3::new(dx[2], dx[3], dx[4]))
                * self.upright,
            theta_rocker: self.theta_rocker,
        }
    }
}

/// Why a pose could not be found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SolveError {
    /// The Jacobian is singular: an arm over centre, the tie rod straight in
    /// line with the upright's motion, or a mechanism.
    Singular,
    /// Newton's method did not reach the tolerance (the target lies beyond
    /// the linkage's reach).
    NoConvergence {
        /// The smallest residual reached, m.
        residual_m: f64,
    },
    /// The pushrod is square to its inner end's path on the rocker: over
    /// centre, the rocker cannot be driven on.
    RockerOverCentre,
    /// No rocker angle gives the pushrod its length: the rocker past its
    /// travel (the rod too short or too long for the rocker's reach).
    RockerUnreachable {
        /// The smallest length error reached, m.
        residual_m: f64,
    },
}

impl std::fmt::Display for SolveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolveError::Singular => write!(f, "the constraint Jacobian is singular"),
            SolveError::NoConvergence { residual_m } => write!(
                f,
                "Newton's method does not converge (best residual {residual_m:.3e} m)"
            ),
            SolveError::RockerOverCentre => write!(
                f,
                "the pushrod is over centre on the rocker (square to its inner end's path)"
            ),
            SolveError::RockerUnreachable { residual_m } => write!(
                f,
                "the rocker is past its travel: no rocker angle gives the pushrod its length (best length error {residual_m:.3e} m)"
            ),
        }
    }
}

/// One arm (or the rocker): a pivot axis and the points it carries.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Arm {
    pub(crate) pivot: Point,
    pub(crate) axis: Unit<Vector3<f64>>,
}

impl Arm {
    pub(crate) fn rotate(&self, p: &Point, theta: f64) -> Point {
        let v = p - self.pivot;
        let u = self.axis.into_inner();
        let (s, c) = theta.sin_cos();
        self.pivot + v * c + u.cross(&v) * s + u * (u.dot(&v) * (1.0 - c))
    }

    /// d p/dθ at the rotated point `p`.
    pub(crate) fn velocity(&self, p: &Point) -> Vector3<f64> {
        self.axis.cross(&(p - self.pivot))
    }
}

/// The positions of every point in one pose (body frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Lower ball joint B.
    pub lca_outer: Point,
    /// Upper ball joint A.
    pub uca_outer: Point,
    /// Tie rod outer end.
    pub tierod_outer: Point,
    /// Tie rod inner end (moved by the rack).
    pub tierod_inner: Point,
    /// Wheel centre.
    pub wheel_center: Point,
    /// The second spin-axis point.
    pub spindle_inner: Point,
    /// The spring's arm seat.
    pub spring_lower: Point,
    /// The damper's arm end.
    pub damper_lower: Point,
}

/// A corner prepared for solving.
#[derive(Debug, Clone, Copy)]
pub struct Linkage {
    /// The hardpoints at design.
    pub corner: Corner,
    lower: Arm,
    upper: Arm,
    spring_on_upper: bool,
    tie_rod_m: f64,
    /// Upright points relative to B at design: A, T, W, spindle.
    r_a: Vector3<f64>,
    r_t: Vector3<f64>,
    r_w: Vector3<f64>,
    r_s: Vector3<f64>,
    /// Height of the road plane (the design contact patch), m.
    ground_z: f64,
    /// The pushrod (pullrod) and rocker, when the corner has them.
    rocker: Option<RockerLink>,
}

impl Linkage {
    /// Prepares `corner` (checked by [`super::corner::check`]).
    pub fn new(corner: &Corner) -> Linkage {
        let c = corner;
        let arm = |front: Point, rear: Point| Arm {
            pivot: front,
            axis: Unit::new_normalize(rear - front),
        };
        let b = c.lca_outer;
        Linkage {
            corner: *c,
            lower: arm(c.lca_front, c.lca_rear),
            upper: arm(c.uca_front, c.uca_rear),
            spring_on_upper: c.spring_arm == super::corner::SpringArm::Upper,
            tie_rod_m: (c.tierod_outer - c.tierod_inner).norm(),
            r_a: c.uca_outer - b,
            r_t: c.tierod_outer - b,
            r_w: c.wheel_center - b,
            r_s: c.spindle_inner - b,
            ground_z: c.contact_patch().z,
            rocker: c.rocker.as_ref().map(RockerLink::new),
        }
    }

    /// The pushrod and rocker, when the corner has them.
    pub fn rocker(&self) -> Option<&RockerLink> {
        self.rocker.as_ref()
    }

    /// Where the rod's outer end is in `state` (the origin with direct
    /// actuation, where there is none).
    pub fn rod_outer(&self, state: &State) -> Point {
        let Some(r) = &self.rocker else {
            return Point::zeros();
        };
        let c = &self.corner;
        match r.mount {
            RodMount::LowerArm => self.lower.rotate(&r.rod_outer, state.theta_lower),
            RodMount::UpperArm => self.upper.rotate(&r.rod_outer, state.theta_upper),
            RodMount::Upright => {
                self.lower.rotate(&c.lca_outer, state.theta_lower)
                    + state.upright * (r.rod_outer - c.lca_outer)
            }
        }
    }

    /// The rod's outer end's velocity for the unknowns' rate `t`
    /// (`(θ̇_L, θ̇_U, ω)`), in `state`.
    pub fn rod_outer_velocity(&self, state: &State, t: &Vector5) -> Vector3<f64> {
        let Some(r) = &self.rocker else {
            return Vector3::zeros();
        };
        let p = self.rod_outer(state);
        match r.mount {
            RodMount::LowerArm => self.lower.velocity(&p) * t[0],
            RodMount::UpperArm => self.upper.velocity(&p) * t[1],
            RodMount::Upright => {
                let b = self.lower.rotate(&self.corner.lca_outer, state.theta_lower);
                let omega = Vector3::new(t[2], t[3], t[4]);
                self.lower.velocity(&b) * t[0] + omega.cross(&(p - b))
            }
        }
    }

    /// The rocker's rate dθ_R/dz in `state` (`None`: direct actuation, or
    /// the linkage or rod singular).
    pub fn rocker_rate(&self, state: &State, input: &Input) -> Option<f64> {
        let r = self.rocker.as_ref()?;
        let t = self.tangent(state, input)?;
        let v = self.rod_outer_velocity(state, &t);
        r.rate(&self.rod_outer(state), state.theta_rocker, &v)
    }

    /// Height of the road plane at design, m.
    pub fn ground_z(&self) -> f64 {
        self.ground_z
    }

    /// The road normal in the body frame and the height the wheel centre
    /// must have above the road plane.
    fn drive(&self, input: &Input) -> (Vector3<f64>, f64) {
        let (s, c) = input.roll_rad.sin_cos();
        let n = Vector3::new(0.0, s, c);
        (
            n,
            self.corner.wheel_center.z - self.ground_z + input.travel_m,
        )
    }

    fn rack_end(&self, input: &Input) -> Point {
        self.corner.tierod_inner + Vector3::y() * input.rack_m
    }

    /// Every point in `state` under `input`.
    pub fn pose(&self, state: &State, input: &Input) -> Pose {
        let c = &self.corner;
        let b = self.lower.rotate(&c.lca_outer, state.theta_lower);
        let r = state.upright;
        let (arm, theta) = if let Some(rk) = &self.rocker {
            (&rk.arm, state.theta_rocker)
        } else if self.spring_on_upper {
            (&self.upper, state.theta_upper)
        } else {
            (&self.lower, state.theta_lower)
        };
        Pose {
            lca_outer: b,
            uca_outer: b + r * self.r_a,
            tierod_outer: b + r * self.r_t,
            tierod_inner: self.rack_end(input),
            wheel_center: b + r * self.r_w,
            spindle_inner: b + r * self.r_s,
            spring_lower: arm.rotate(&c.spring_lower, theta),
            damper_lower: arm.rotate(&c.damper_lower, theta),
        }
    }

    /// The residual of the five constraints, m.
    pub fn residual(&self, state: &State, input: &Input) -> Vector5 {
        self.residual_and_jacobian(state, input).0
    }

    /// The residual and its analytic Jacobian with respect to
    /// `(θ_L, θ_U, φ_x, φ_y, φ_z)`.
    pub fn residual_and_jacobian(&self, state: &State, input: &Input) -> (Vector5, Matrix5) {
        let c = &self.corner;
        let b = self.lower.rotate(&c.lca_outer, state.theta_lower);
        let a_arm = self.upper.rotate(&c.uca_outer, state.theta_upper);
        let r = state.upright;
        let (ra, rt, rw) = (r * self.r_a, r * self.r_t, r * self.r_w);
        let (n, h) = self.drive(input);
        let ti = self.rack_end(input);
        let t = b + rt;
        let w = b + rw;
        let l = self.tie_rod_m;
        let d = t - ti;
        let g = Vector3::new(0.0, 0.0, self.ground_z);
        let ra_gap = b + ra - a_arm;
        let res = Vector5::new(
            ra_gap.x,
            ra_gap.y,
            ra_gap.z,
            (d.norm_squared() - l * l) / (2.0 * l),
            n.dot(&(w - g)) - h,
        );
        let vb = self.lower.velocity(&b);
        let va = self.upper.velocity(&a_arm);
        let e = d / l;
        let mut j = Matrix5::zeros();
        let skew = -skew(&ra);
        for i in 0..3 {
            j[(i, 0)] = vb[i];
            j[(i, 1)] = -va[i];
            for k in 0..3 {
                j[(i, 2 + k)] = skew[(i, k)];
            }
        }
        let tie = rt.cross(&e);
        let wheel = rw.cross(&n);
        j[(3, 0)] = e.dot(&vb);
        j[(4, 0)] = n.dot(&vb);
        for k in 0..3 {
            j[(3, 2 + k)] = tie[k];
            j[(4, 2 + k)] = wheel[k];
        }
        (res, j)
    }

    /// Solves for the pose under `input` by Newton's method from `guess`.
    pub fn solve(&self, input: &Input, guess: &State) -> Result<State, SolveError> {
        let mut x = *guess;
        let mut best = f64::INFINITY;
        for _ in 0..MAX_ITERATIONS {
            let (r, j) = self.residual_and_jacobian(&x, input);
            let size = r.amax();
            if !size.is_finite() {
                break;
            }
            best = best.min(size);
            if size <= TOLERANCE_M * 0.1 {
                return self.with_rocker(x, guess);
            }
            let dx = j.lu().solve(&(-r)).ok_or(SolveError::Singular)?;
            if !dx.iter().all(|v| v.is_finite()) {
                return Err(SolveError::Singular);
            }
            if dx.amax() > 1.0 {
                // a step of more than a radian: far outside the linkage's reach
                return Err(SolveError::NoConvergence { residual_m: best });
            }
            x = x.step(&dx);
        }
        let size = self.residual(&x, input).amax();
        if size <= TOLERANCE_M {
            self.with_rocker(x, guess)
        } else {
            Err(SolveError::NoConvergence {
                residual_m: best.min(size),
            })
        }
    }

    /// `x` with its rocker angle solved from the rod's length, from the
    /// guess's angle (`x` as it is with direct actuation).
    fn with_rocker(&self, mut x: State, guess: &State) -> Result<State, SolveError> {
        if let Some(r) = &self.rocker {
            x.theta_rocker = r.solve(&self.rod_outer(&x), guess.theta_rocker)?;
        }
        Ok(x)
    }

    /// The rod's length error in `state`, m (0 with direct actuation): the
    /// rocker's constraint, solved by [`Linkage::solve`] with the five.
    pub fn rocker_residual(&self, state: &State) -> f64 {
        self.rocker.as_ref().map_or(0.0, |r| {
            r.residual_and_slope(&self.rod_outer(state), state.theta_rocker)
                .0
        })
    }

    /// The rate of change of the unknowns with the driven wheel travel,
    /// dx/dz = J⁻¹·e₅ (the implicit-function theorem); `None` where J is singular.
    pub fn tangent(&self, state: &State, input: &Input) -> Option<Vector5> {
        let (_, j) = self.residual_and_jacobian(state, input);
        let mut e = Vector5::zeros();
        e[4] = 1.0;
        j.lu().solve(&e)
    }

    /// The smallest singular value of the Jacobian over its largest: how
    /// far the linkage is from a singular (mechanism or over-centre) pose.
    pub fn conditioning(&self, state: &State, input: &Input) -> f64 {
        let (_, j) = self.residual_and_jacobian(state, input);
        let sv = j.singular_values();
        let (lo, hi) = (sv.min(), sv.max());
        if hi > 0.0 { lo / hi } else { 0.0 }
    }

    /// The spring's length rate per unit state change, for motion ratios.
    fn length_gradient(&self, top: &Point, seat: &Point) -> Vector5 {
        let arm = if self.spring_on_upper {
            &self.upper
        } else {
            &self.lower
        };
        let axis = (top - seat).normalize();
        // the seat moves by v·dθ; the length changes by −axis·v·dθ
        let rate = -axis.dot(&arm.velocity(seat));
        let mut g = Vector5::zeros();
        g[if self.spring_on_upper { 1 } else { 0 }] = rate;
        g
    }

    /// The spring and damper motion ratios at `state`: their compression per
    /// unit wheel travel, −dL/dz (docs/kinematics.md §4), `None` where singular.
    pub fn motion_ratios(&self, state: &State, input: &Input) -> Option<(f64, f64)> {
        let t = self.tangent(state, input)?;
        let p = self.pose(state, input);
        let c = &self.corner;
        if let Some(r) = &self.rocker {
            // the seats turn with the rocker: v = (a × (p − O))·dθ_R/dz
            let rate = r.rate(
                &self.rod_outer(state),
                state.theta_rocker,
                &self.rod_outer_velocity(state, &t),
            )?;
            let ratio =
                |top: &Point, seat: &Point| (top - seat).normalize().dot(&r.velocity(seat)) * rate;
            return Some((
                ratio(&c.spring_upper, &p.spring_lower),
                ratio(&c.damper_upper, &p.damper_lower),
            ));
        }
        let spring = -self
            .length_gradient(&c.spring_upper, &p.spring_lower)
            .dot(&t);
        let damper = -self
            .length_gradient(&c.damper_upper, &p.damper_lower)
            .dot(&t);
        Some((spring, damper))
    }

    /// The angle of each arm (lower, upper) from the road plane, rad: 90° is
    /// over centre for vertical travel.
    pub fn arm_inclinations(&self, state: &State, input: &Input) -> [f64; 2] {
        let p = self.pose(state, input);
        let (n, _) = self.drive(input);
        [(&self.lower, p.lca_outer), (&self.upper, p.uca_outer)].map(|(arm, joint)| {
            let u = arm.axis.into_inner();
            let v = joint - arm.pivot;
            let radius = (v - u * u.dot(&v)).normalize();
            radius.dot(&n).clamp(-1.0, 1.0).asin()
        })
    }

    /// How well the tie rod holds the steering: |cos| of the angle between
    /// the tie rod and the motion of its outer end as the upright turns
    /// about the steering axis (0: the tie rod cannot hold the steer).
    pub fn steering_leverage(&self, state: &State, input: &Input) -> f64 {
        let p = self.pose(state, input);
        let k = (p.uca_outer - p.lca_outer).normalize();
        let v = k.cross(&(p.tierod_outer - p.lca_outer));
        let e = (p.tierod_outer - p.tierod_inner).normalize();
        if v.norm() > 0.0 {
            e.dot(&v.normalize()).abs()
        } else {
            0.0
        }
    }

    /// The tie rod's length, m.
    pub fn tie_rod_m(&self) -> f64 {
        self.tie_rod_m
    }

    /// Where the point `p0` (its design position) of `part` is in `state`.
    pub fn point_on(&self, part: Part, p0: &Point, state: &State) -> Point {
        match part {
            Part::LowerArm => self.lower.rotate(p0, state.theta_lower),
            Part::UpperArm => self.upper.rotate(p0, state.theta_upper),
            Part::Upright => {
                let b0 = self.corner.lca_outer;
                self.lower.rotate(&b0, state.theta_lower) + state.upright * (p0 - b0)
            }
        }
    }

    /// The velocity of the point `p` (where it is in `state`) of `part`
    /// under the rate `dx` of the unknowns (e.g. a [`Self::tangent`]).
    pub fn velocity_on(&self, part: Part, p: &Point, state: &State, dx: &Vector5) -> Vector3<f64> {
        match part {
            Part::LowerArm => self.lower.velocity(p) * dx[0],
            Part::UpperArm => self.upper.velocity(p) * dx[1],
            Part::Upright => {
                let b = self.lower.rotate(&self.corner.lca_outer, state.theta_lower);
                self.lower.velocity(&b) * dx[0] + Vector3::new(dx[2], dx[3], dx[4]).cross(&(p - b))
            }
        }
    }

    /// The rate of change of the unknowns with the body roll at `state`,
    /// dx/dφ = −J⁻¹·∂r/∂φ: only the driver row depends on φ, through the
    /// road normal n(φ) = (0, sin φ, cos φ), so ∂r₅/∂φ = n′(φ)·(W − g) and
    /// dx/dφ = −[`Self::tangent`]·n′·(W − g). `None` where J is singular.
    pub fn roll_tangent(&self, state: &State, input: &Input) -> Option<Vector5> {
        let t = self.tangent(state, input)?;
        let w = self.pose(state, input).wheel_center;
        let (s, c) = input.roll_rad.sin_cos();
        let dn = Vector3::new(0.0, c, -s);
        let g = Vector3::new(0.0, 0.0, self.ground_z);
        Some(t * -dn.dot(&(w - g)))
    }
}

/// The cross-product matrix: `skew(a)·b = a × b`.
fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}
