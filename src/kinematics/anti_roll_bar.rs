//! The anti-roll bar (a U-bar on the body) as a linkage driven by the
//! corner (docs/kinematics.md §7): the bar turns in bearings on the body
//! about a transverse axis (along y through `bar_pivot`, the left bearing;
//! the bar symmetric left/right), its left arm ends at `bar_arm_end`, and a
//! drop link of fixed length joins the arm end to a point of the lower arm,
//! the upper arm or the upright, which moves with the exact solution of the
//! corner ([`super::solver::Linkage::point_on`]).
//!
//! The arm's angle β (a right-hand rotation about +y) follows from the drop
//! link's length in closed form: with r = arm end − pivot, d = pivot − L
//! (L the link's lower end), |d + Rot_y(β)·r|² = ℓ² reads
//! A·cos β + B·sin β = C, A = d_x r_x + d_z r_z, B = d_x r_z − d_z r_x,
//! C = (ℓ² − |d|² − |r|²)/2 − d_y r_y, so β = atan2(B, A) ± acos(C/√(A²+B²)),
//! the sign the one that gives β = 0 at design (the branch cannot change
//! without passing through C = ±√(A²+B²), the link in line with the arm:
//! over centre). Hand-written because it is two lines of trigonometry.
//!
//! The right arm is the mirror image: its angle is the left corner's at the
//! mirrored input, and as a rotation about +y the mirror leaves it as it is
//! (a rotation about y acts on x and z only), so the bar's twist is
//! β_left − β_right and a bounce (both sides alike) twists it not at all.

use super::corner::{Part, Point};
use super::solver::{Linkage, State, Vector5};
use nalgebra::Vector3;

/// The bar and its drop link, left side, design positions (body frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AntiRollBar {
    /// The bar's left bearing on the body: a point of its axis (along y), m.
    pub pivot: Point,
    /// The left arm's end (the drop link's upper end) at design, m.
    pub arm_end: Point,
    /// The drop link's lower end at design, on `link_on`, m.
    pub link_lower: Point,
    /// The part that carries `link_lower`.
    pub link_on: Part,
    /// The bar's torsional rate: torque per radian of twist between its two
    /// arms, N·m/rad.
    pub rate_n_m_per_rad: f64,
}

/// A check of the bar's geometry that failed: the scene key stem (without
/// `_m`) and the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct BarGeometryError {
    /// The point at fault (`bar_pivot`, `bar_arm_end`, `drop_link_lower`).
    pub point: &'static str,
    /// What is wrong.
    pub problem: String,
}

/// The smallest |cos| of the angle between the drop link and the path of
/// the arm end accepted at design: below it the link stands within 5.7° of
/// square to that path (in line with the arm, or along the bar's axis: over
/// centre, the bar cannot be driven).
pub const MIN_LINK_LEVERAGE: f64 = 0.1;

/// The bar prepared for solving.
#[derive(Debug, Clone, Copy)]
pub struct BarLinkage {
    /// The bar at design.
    pub bar: AntiRollBar,
    r: Vector3<f64>,
    length_m: f64,
    branch: f64,
}

/// The bar's left arm in one pose of the corner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BarPose {
    /// The arm's angle from design about +y, rad.
    pub angle_rad: f64,
    /// The arm end, m.
    pub arm_end: Point,
    /// The drop link's lower end, m.
    pub link_lower: Point,
}

impl BarPose {
    /// The unit vector along the drop link, from its lower end to the arm.
    pub fn link_axis(&self) -> Vector3<f64> {
        (self.arm_end - self.link_lower).normalize()
    }
}

impl BarLinkage {
    /// Checks the bar's geometry (arm off its axis, link of non-zero length,
    /// not over centre) and prepares it.
    pub fn new(bar: &AntiRollBar) -> Result<BarLinkage, BarGeometryError> {
        let err = |point, problem: String| Err(BarGeometryError { point, problem });
        if bar.pivot.y <= 0.0 {
            return err(
                "bar_pivot",
                format!(
                    "the bar's left bearing must lie left of the centreline (y > 0; the right one is its mirror), got y = {} m",
                    bar.pivot.y
                ),
            );
        }
        let r = bar.arm_end - bar.pivot;
        let lever = (r.x * r.x + r.z * r.z).sqrt();
        if lever < 1e-3 {
            return err(
                "bar_arm_end",
                format!(
                    "the arm end lies on (or within 1 mm of) the bar's axis (along y through bar_pivot_m): the arm has zero length ({lever} m)"
                ),
            );
        }
        let link = bar.arm_end - bar.link_lower;
        let length_m = link.norm();
        if length_m < 1e-3 {
            return err(
                "drop_link_lower",
                format!("the drop link must be at least 1 mm long, got {length_m} m"),
            );
        }
        let path = Vector3::y().cross(&r) / lever;
        let leverage = (link / length_m).dot(&path).abs();
        if leverage < MIN_LINK_LEVERAGE {
            return err(
                "drop_link_lower",
                format!(
                    "the drop link stands {:.1}° from square to the path of the bar arm's end (in line with the arm or along the bar's axis: over centre, the link cannot turn the bar); it must be at least {:.1}° from square",
                    leverage.asin().to_degrees(),
                    MIN_LINK_LEVERAGE.asin().to_degrees()
                ),
            );
        }
        let mut out = BarLinkage {
            bar: *bar,
            r,
            length_m,
            branch: 1.0,
        };
        let plus = out.angle(&bar.link_lower).unwrap_or(f64::NAN);
        out.branch = -1.0;
        let minus = out.angle(&bar.link_lower).unwrap_or(f64::NAN);
        out.branch = if plus.abs() <= minus.abs() { 1.0 } else { -1.0 };
        Ok(out)
    }

    /// The drop link's length, m.
    pub fn link_length_m(&self) -> f64 {
        self.length_m
    }

    /// The arm's length about the bar's axis, m.
    pub fn lever_m(&self) -> f64 {
        (self.r.x * self.r.x + self.r.z * self.r.z).sqrt()
    }

    /// The arm's angle for the link's lower end at `lower`, rad (the closed
    /// form of the module doc); an error when the link cannot reach.
    pub fn angle(&self, lower: &Point) -> Result<f64, String> {
        let (d, r, l) = (self.bar.pivot - lower, self.r, self.length_m);
        let a = d.x * r.x + d.z * r.z;
        let b = d.x * r.z - d.z * r.x;
        let c = 0.5 * (l * l - d.norm_squared() - r.norm_squared()) - d.y * r.y;
        let radius = a.hypot(b);
        let cos = c / radius;
        if !cos.is_finite() || cos.abs() > 1.0 {
            // the arm end's circle: centre on the axis at the arm's y, radius the lever
            let centre = self.bar.pivot + Vector3::new(0.0, r.y, 0.0);
            let off = lower - centre;
            let (rho, dy) = (off.x.hypot(off.z), off.y);
            let lever = self.lever_m();
            return Err(format!(
                "the drop link ({:.1} mm) cannot reach the bar arm: from where its lower end is, it would have to be {:.1}–{:.1} mm long",
                l * 1e3,
                (rho - lever).hypot(dy) * 1e3,
                (rho + lever).hypot(dy) * 1e3
            ));
        }
        let beta = b.atan2(a) + self.branch * cos.acos();
        // wrap to (−π, π]
        Ok((beta + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI)
    }

    /// The bar's left arm in the corner's pose `state`.
    pub fn pose(&self, linkage: &Linkage, state: &State) -> Result<BarPose, String> {
        let lower = linkage.point_on(self.bar.link_on, &self.bar.link_lower, state);
        let beta = self.angle(&lower)?;
        let (s, c) = beta.sin_cos();
        let r = self.r;
        let arm = Vector3::new(r.x * c + r.z * s, r.y, -r.x * s + r.z * c);
        Ok(BarPose {
            angle_rad: beta,
            arm_end: self.bar.pivot + arm,
            link_lower: lower,
        })
    }

    /// The effective lever of the link on the bar, m: the arm end's speed
    /// along the link per unit arm rotation, e·(ŷ × (P − pivot)).
    pub fn link_lever_m(&self, pose: &BarPose) -> f64 {
        pose.link_axis()
            .dot(&Vector3::y().cross(&(pose.arm_end - self.bar.pivot)))
    }

    /// The arm's rotation and the drop link's travel (its lower end's
    /// velocity along the link, toward the arm positive) per unit of the
    /// corner's driver, for the rate `dx` of the unknowns (a tangent):
    /// from (P − L)·(dP − dL) = 0, dβ = e·dL / (e·(ŷ × (P − pivot))).
    pub fn rates(
        &self,
        linkage: &Linkage,
        state: &State,
        pose: &BarPose,
        dx: &Vector5,
    ) -> (f64, f64) {
        let v = linkage.velocity_on(self.bar.link_on, &pose.link_lower, state, dx);
        let travel = pose.link_axis().dot(&v);
        (travel / self.link_lever_m(pose), travel)
    }

    /// The drop link's axial force, N, tension positive, for the bar twisted
    /// by `twist_rad` (left arm's angle minus the right's): the massless arm
    /// balances the bar's torque −k·twist with the link's, −F·e·(ŷ × r).
    pub fn link_force_n(&self, pose: &BarPose, twist_rad: f64) -> f64 {
        -self.bar.rate_n_m_per_rad * twist_rad / self.link_lever_m(pose)
    }
}
