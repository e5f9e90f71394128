//! The force at every joint from Newton–Euler on each part, given the
//! motion and the accelerations (docs/multibody.md §5, eqs 18–21).
//!
//! The stops act along the damper's line with the damper.
//!
//! Unknowns: the forces the arms exert on the upright at the ball joints,
//! F_B (`lca_outer`) and F_A (`uca_outer`), and the tie rod's tension τ
//! (a massless two-force link: it pulls the upright toward the rack with
//! −τ·ê_T). Equations: the upright's force and moment balance about its
//! centre of mass (6, eq 18) and each arm's moment balance about its pivot
//! axis, where the revolute joint carries no moment (2, eq 19): 8 equations
//! for 7 unknowns, consistent because the equation of motion along s holds
//! (their residual is reported); solved by SVD least squares. Then each
//! arm's revolute reaction (the force the body exerts on the arm) follows
//! from its Newton–Euler balance (eq 20) and is split onto the two pivots:
//! the moment about the front pivot, perpendicular to the axis, is carried
//! by a couple of forces across the axis length; the axial force is shared
//! half and half (an assumption: the split along the axis is statically
//! indeterminate, eq 21).

use super::model::{ElementForces, Multibody};
use super::motion::{Axis, LOWER_ARM, Motion, PartMotion, UPPER_ARM, UPRIGHT};
use nalgebra::{SMatrix, SVector, Vector2, Vector3};

/// The joint forces of one instant, vehicle frame, N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointForces {
    /// Lower ball joint: the force the lower arm exerts on the upright.
    pub lca_outer_n: Vector3<f64>,
    /// Upper ball joint: the force the upper arm exerts on the upright.
    pub uca_outer_n: Vector3<f64>,
    /// Lower arm front pivot: the force the body exerts on the arm.
    pub lca_front_n: Vector3<f64>,
    /// Lower arm rear pivot: the force the body exerts on the arm.
    pub lca_rear_n: Vector3<f64>,
    /// Upper arm front pivot: the force the body exerts on the arm.
    pub uca_front_n: Vector3<f64>,
    /// Upper arm rear pivot: the force the body exerts on the arm.
    pub uca_rear_n: Vector3<f64>,
    /// Tie rod tension, N (tension +).
    pub tierod_n: f64,
    /// Unit vector from the rack end to the tie rod's outer end.
    pub tierod_unit: Vector3<f64>,
    /// The least-squares residual of the 8 balance equations, N or N·m
    /// (zero up to rounding when the motion obeys the equations of motion).
    pub residual: f64,
}

/// Acceleration of a part's centre of mass and its angular velocity and
/// acceleration, from q̈ and ṡ.
fn kinematics(p: &PartMotion, qdd: &Vector2<f64>, sd: f64) -> [Vector3<f64>; 3] {
    let a = Vector3::z() * qdd[0] + p.com.v * qdd[1] + p.com.a * (sd * sd);
    let w = p.w * sd;
    let alpha = p.w * qdd[1] + p.wd * (sd * sd);
    [a, w, alpha]
}

/// The moment a part needs about a point `o`: d/dt of its angular momentum
/// about its centre plus the moment of m·a, (c − o)×m a + Iα + ω×Iω.
fn needed_moment(p: &PartMotion, o: &Vector3<f64>, k: &[Vector3<f64>; 3]) -> Vector3<f64> {
    let [a, w, alpha] = k;
    (p.com.p - o).cross(&(a * p.mass_kg)) + p.inertia * alpha + w.cross(&(p.inertia * w))
}

/// The joint forces at the motion `m` with accelerations `qdd`, velocity
/// ṡ = `sd` and element forces `f`.
pub fn joint_forces(
    model: &Multibody,
    m: &Motion,
    f: &ElementForces,
    qdd: &Vector2<f64>,
    sd: f64,
) -> JointForces {
    let g = Vector3::z() * model.params.gravity_m_s2;
    let up = &m.parts[UPRIGHT];
    let ku = kinematics(up, qdd, sd);
    let c = up.com.p;
    let (b, a, t, w) = (
        m.lca_outer.p,
        m.uca_outer.p,
        m.tierod_outer.p,
        m.wheel_center.p,
    );
    let e_t = (t - m.pose.tierod_inner).normalize();
    let tire = Vector3::z() * f.tire_n;
    // element forces on the arm carrying the seats: −F·ê at the seat
    let spring_on_arm = -m.spring.unit * f.spring_n;
    let damper_on_arm = -m.damper.unit * (f.damper_n + f.stop_n);
    let on_upper = model.params.corner.spring_arm == crate::kinematics::SpringArm::Upper;
    let loads = |arm: usize| -> Vec<(Vector3<f64>, Vector3<f64>)> {
        if (arm == UPPER_ARM) == on_upper {
            vec![
                (m.spring.seat.p, spring_on_arm),
                (m.damper.seat.p, damper_on_arm),
            ]
        } else {
            Vec::new()
        }
    };
    let mut mat = SMatrix::<f64, 8, 7>::zeros();
    let mut rhs = SVector::<f64, 8>::zeros();
    // eq 18: the upright's force balance …
    let fr = ku[0] * up.mass_kg + g * up.mass_kg - tire;
    // … and moment balance about its centre of mass
    let mr = needed_moment(up, &c, &ku) - (w - c).cross(&tire);
    let (rb, ra, rt) = (
        (b - c).cross_matrix(),
        (a - c).cross_matrix(),
        (t - c).cross(&e_t),
    );
    for i in 0..3 {
        mat[(i, i)] = 1.0;
        mat[(i, 3 + i)] = 1.0;
        mat[(i, 6)] = -e_t[i];
        rhs[i] = fr[i];
        for j in 0..3 {
            mat[(3 + i, j)] = rb[(i, j)];
            mat[(3 + i, 3 + j)] = ra[(i, j)];
        }
        mat[(3 + i, 6)] = -rt[i];
        rhs[3 + i] = mr[i];
    }
    // eq 19: each arm about its pivot axis, the joint force on the arm −F
    let axes = [&model.geometry.lower, &model.geometry.upper];
    let joints = [b, a];
    for arm in [LOWER_ARM, UPPER_ARM] {
        let ax: &Axis = axes[arm];
        let p = &m.parts[arm];
        let k = kinematics(p, qdd, sd);
        let mut need =
            needed_moment(p, &ax.pivot, &k) + (p.com.p - ax.pivot).cross(&(g * p.mass_kg));
        for (at, force) in loads(arm) {
            need -= (at - ax.pivot).cross(&force);
        }
        // u·((J − P)×(−F)) = −(u×(J − P))·F
        let lever = ax.u.cross(&(joints[arm] - ax.pivot));
        for j in 0..3 {
            mat[(6 + arm, 3 * arm + j)] = -lever[j];
        }
        rhs[6 + arm] = ax.u.dot(&need);
    }
    let x = mat
        .svd(true, true)
        .solve(&rhs, 1e-14)
        .unwrap_or_else(|_| SVector::<f64, 7>::repeat(f64::NAN));
    let residual = (mat * x - rhs).amax();
    let f_b = Vector3::new(x[0], x[1], x[2]);
    let f_a = Vector3::new(x[3], x[4], x[5]);
    // eq 20–21: the revolute reactions, split onto the pivots
    let split = |arm: usize, joint_force: &Vector3<f64>| -> (Vector3<f64>, Vector3<f64>) {
        let ax: &Axis = axes[arm];
        let p = &m.parts[arm];
        let k = kinematics(p, qdd, sd);
        let jp = joints[arm];
        let mut force = k[0] * p.mass_kg + g * p.mass_kg + joint_force;
        let mut moment = needed_moment(p, &ax.pivot, &k)
            + (p.com.p - ax.pivot).cross(&(g * p.mass_kg))
            + (jp - ax.pivot).cross(joint_force);
        for (at, fo) in loads(arm) {
            force -= fo;
            moment -= (at - ax.pivot).cross(&fo);
        }
        let u = ax.u;
        let len = (ax.rear - ax.pivot).norm();
        let rear = moment.cross(&u) / len + u * (0.5 * u.dot(&force));
        (force - rear, rear)
    };
    let (lf, lr) = split(LOWER_ARM, &f_b);
    let (uf, ur) = split(UPPER_ARM, &f_a);
    JointForces {
        lca_outer_n: f_b,
        uca_outer_n: f_a,
        lca_front_n: lf,
        lca_rear_n: lr,
        uca_front_n: uf,
        uca_rear_n: ur,
        tierod_n: x[6],
        tierod_unit: e_t,
        residual,
    }
}
