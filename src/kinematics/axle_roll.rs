//! The axle in roll (docs/kinematics.md §7): the roll stiffness of the
//! springs, the anti-roll bar and the tyres, the bar's motion ratios, the
//! drop-link force at 1° of roll and the car's roll gradient, after
//! W. F. and D. L. Milliken, *Race Car Vehicle Dynamics* (SAE, 1995), ch. 16
//! (ride and roll rates: K_φ = k·t²/2 per axle, the tyres in series) and
//! T. D. Gillespie, *Fundamentals of Vehicle Dynamics* (SAE, 1992), ch. 8
//! (the roll gradient φ/a_y = W·h₁/(K_φf + K_φr − W·h₁)).
//!
//! Everything follows from the exact roll of §2.1: the road turns by −φ in
//! the body frame and each wheel centre keeps its height over it, so a
//! wheel's travel per radian of roll is ∂z/∂φ = −n′·(W − g) = −y_W at design
//! (y_W the wheel centre's distance from the centreline, half the track with
//! zero static camber), and the linkage's rates are
//! [`Linkage::roll_tangent`]. With the potential energy of the axle
//! U(φ) = Σ_sides ½ k_w z² + ½ k_bar (β_L − β_R)²:
//!
//! - springs: K_s = 2·k_w·y_W² (Milliken's k_w·t²/2 with t = 2·y_W);
//! - bar: K_b = k_bar·(dβ_L/dφ − dβ_R/dφ)² = 4·k_bar·(dβ/dz·y_W)²;
//! - tyres: K_t = 2·k_t·y_C² = k_t·t²/2, t = 2·y_C the contact patches' track;
//! - the axle: K = (K_s + K_b)·K_t / (K_s + K_b + K_t).

use super::anti_roll_bar::{AntiRollBar, BarLinkage, BarPose};
use super::corner::Corner;
use super::solver::{Input, Linkage, State};
use super::sweep::{ReachError, sweep};

/// What the axle's roll needs besides the corner and its bar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollInputs {
    /// The wheel rate of the springs at design (k·MR²), N/m.
    pub wheel_rate_n_per_m: f64,
    /// The tyre's vertical rate, N/m.
    pub tire_rate_n_per_m: f64,
    /// The car's mass, kg (the roll gradient).
    pub mass_kg: f64,
    /// Gravity, m/s².
    pub gravity_m_s2: f64,
    /// The car's CG height above the road, m.
    pub cg_height_m: f64,
}

/// The axle in roll at design.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxleRoll {
    /// The bar's torsional rate, N·m/rad.
    pub bar_rate_n_m_per_rad: f64,
    /// The bar arm's rotation per unit wheel travel, dβ/dz, rad/m.
    pub bar_motion_ratio_rad_per_m: f64,
    /// The drop link's travel (its lower end along the link, toward the
    /// bar) per unit wheel travel, m/m.
    pub drop_link_motion_ratio: f64,
    /// The drop link's length, m.
    pub drop_link_length_m: f64,
    /// The link's lever on the bar at design, e·(ŷ × r), m.
    pub bar_lever_m: f64,
    /// The bar's rate at the wheel with the two wheels moving in opposite
    /// senses (the roll mode): force per wheel per travel, 2·k_bar·(dβ/dz)², N/m.
    pub bar_wheel_rate_n_per_m: f64,
    /// The wheel's travel per radian of roll, y_W, m.
    pub roll_lever_m: f64,
    /// The track at the contact patches, 2·y_C, m.
    pub track_m: f64,
    /// Roll stiffness of the springs, N·m/rad.
    pub springs_n_m_per_rad: f64,
    /// Roll stiffness of the bar, N·m/rad.
    pub bar_n_m_per_rad: f64,
    /// Roll stiffness of the tyres, N·m/rad.
    pub tires_n_m_per_rad: f64,
    /// Roll stiffness of the axle: springs and bar in series with the tyres, N·m/rad.
    pub axle_n_m_per_rad: f64,
    /// The bar's twist at 1° of body roll (exact), rad.
    pub twist_at_1deg_rad: f64,
    /// The left drop link's force at 1° of body roll (left side up), N,
    /// tension positive (exact pose, the bar linear in its twist).
    pub drop_link_force_at_1deg_n: f64,
    /// The roll-centre height used, m (the kinematic one at design).
    pub roll_centre_height_m: f64,
    /// Body roll per g of lateral acceleration, rad/g, outward positive;
    /// NaN where the roll centre is undefined or the car has no roll stiffness
    /// left against its own weight (K_φ ≤ W·h₁).
    pub roll_gradient_rad_per_g: f64,
}

/// One degree, rad.
const ONE_DEG: f64 = std::f64::consts::PI / 180.0;

/// The bar's pose at corner roll `roll_rad` (the left corner's solution).
fn bar_at(
    linkage: &Linkage,
    bar: &BarLinkage,
    roll_rad: &[f64],
) -> Result<Vec<(State, BarPose)>, String> {
    let input = |phi| Input {
        roll_rad: phi,
        ..Input::default()
    };
    let states = sweep(linkage, roll_rad, input).map_err(|e: ReachError| e.reason)?;
    states
        .into_iter()
        .map(|st| Ok((st, bar.pose(linkage, &st)?)))
        .collect()
}

/// One point of the bar along a roll sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BarRollPoint {
    /// Body roll, rad, left side up positive.
    pub roll_rad: f64,
    /// The left arm's angle, rad.
    pub left_angle_rad: f64,
    /// The bar's twist β_L − β_R, rad.
    pub twist_rad: f64,
    /// The left drop link's force, N, tension positive.
    pub drop_link_force_n: f64,
}

/// The bar along the body roll `roll_rad` (the left corner at φ and the
/// mirror of the left at −φ, as [`super::curves::roll`]).
pub fn bar_roll(
    corner: &Corner,
    bar: &AntiRollBar,
    roll_rad: &[f64],
) -> Result<Vec<BarRollPoint>, String> {
    let linkage = Linkage::new(corner);
    let bar = BarLinkage::new(bar).map_err(|e| e.problem)?;
    let mirrored: Vec<f64> = roll_rad.iter().map(|r| -r).collect();
    let left = bar_at(&linkage, &bar, roll_rad)?;
    let right = bar_at(&linkage, &bar, &mirrored).map_err(|e| format!("the right side: {e}"))?;
    Ok(roll_rad
        .iter()
        .zip(left.iter().zip(&right))
        .map(|(&phi, ((_, l), (_, r)))| {
            let twist = l.angle_rad - r.angle_rad;
            BarRollPoint {
                roll_rad: phi,
                left_angle_rad: l.angle_rad,
                twist_rad: twist,
                drop_link_force_n: bar.link_force_n(l, twist),
            }
        })
        .collect())
}

/// The axle in roll at design; an error (the reason) where the corner or
/// the bar cannot be solved at design or at ±1° of roll.
pub fn axle_roll(
    corner: &Corner,
    bar: &AntiRollBar,
    inputs: &RollInputs,
    roll_centre_height_m: Option<f64>,
) -> Result<AxleRoll, String> {
    let linkage = Linkage::new(corner);
    let prepared = BarLinkage::new(bar).map_err(|e| e.problem)?;
    let (state, input) = (State::design(), Input::default());
    let singular = || "the corner's constraint Jacobian is singular at design".to_string();
    let pose = prepared.pose(&linkage, &state)?;
    let tangent = linkage.tangent(&state, &input).ok_or_else(singular)?;
    let (bar_mr, link_mr) = prepared.rates(&linkage, &state, &pose, &tangent);
    let roll = linkage.roll_tangent(&state, &input).ok_or_else(singular)?;
    let (dbeta_dphi, _) = prepared.rates(&linkage, &state, &pose, &roll);
    // the wheel's travel per radian of roll: z = n·(W − g) − h₀ at fixed body points
    let roll_lever_m = corner.wheel_center.y;
    let k_bar = bar.rate_n_m_per_rad;
    let springs = 2.0 * inputs.wheel_rate_n_per_m * roll_lever_m * roll_lever_m;
    // dβ_R/dφ = −dβ_L/dφ (the right side is the left at −φ)
    let bar_k = k_bar * (2.0 * dbeta_dphi).powi(2);
    let half_track = corner.contact_patch().y;
    let tires = 2.0 * inputs.tire_rate_n_per_m * half_track * half_track;
    let suspension = springs + bar_k;
    let axle = suspension * tires / (suspension + tires);
    let at = bar_at(&linkage, &prepared, &[ONE_DEG, -ONE_DEG])?;
    let twist = at[0].1.angle_rad - at[1].1.angle_rad;
    let force = prepared.link_force_n(&at[0].1, twist);
    let weight = inputs.mass_kg * inputs.gravity_m_s2;
    let gradient = match roll_centre_height_m {
        Some(h) => {
            let h1 = inputs.cg_height_m - h;
            // both axles taken as this one: K_φf + K_φr = 2·K
            let spare = 2.0 * axle - weight * h1;
            if spare > 0.0 {
                weight * h1 / spare
            } else {
                f64::NAN
            }
        }
        None => f64::NAN,
    };
    Ok(AxleRoll {
        bar_rate_n_m_per_rad: k_bar,
        bar_motion_ratio_rad_per_m: bar_mr,
        drop_link_motion_ratio: link_mr,
        drop_link_length_m: prepared.link_length_m(),
        bar_lever_m: prepared.link_lever_m(&pose),
        bar_wheel_rate_n_per_m: 2.0 * k_bar * bar_mr * bar_mr,
        roll_lever_m,
        track_m: 2.0 * half_track,
        springs_n_m_per_rad: springs,
        bar_n_m_per_rad: bar_k,
        tires_n_m_per_rad: tires,
        axle_n_m_per_rad: axle,
        twist_at_1deg_rad: twist,
        drop_link_force_at_1deg_n: force,
        roll_centre_height_m: roll_centre_height_m.unwrap_or(f64::NAN),
        roll_gradient_rad_per_g: gradient,
    })
}

/// The solid round bar's torsional rate G·J/L, J = π·d⁴/32 (the polar
/// second moment of a solid circular section; e.g. Roark's Formulas for
/// Stress and Strain, table 10.1 case 1), N·m/rad.
pub fn solid_bar_rate_n_m_per_rad(diameter_m: f64, shear_modulus_pa: f64, length_m: f64) -> f64 {
    shear_modulus_pa * std::f64::consts::PI * diameter_m.powi(4) / 32.0 / length_m
}
