//! The anti-roll bar and the axle in roll as printed by `kinematics` and
//! `loads` (JSON object `axle_roll`, a table block), from
//! [`crate::kinematics::axle_roll`]; docs/kinematics.md §7.

use crate::scene::AntiRollBarScene;
use serde_json::{Value, json};
use std::io::Write;

fn finite(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

/// N·m/rad in N·m/deg.
fn per_deg(v: f64) -> f64 {
    v.to_radians()
}

/// The `axle_roll` object.
pub fn axle_roll(a: &AntiRollBarScene) -> Value {
    let r = &a.roll;
    json!({
        "drop_link_on": a.bar.link_on.as_str(),
        "torsional_rate_n_m_per_deg": per_deg(r.bar_rate_n_m_per_rad),
        "bar_motion_ratio_rad_per_m": r.bar_motion_ratio_rad_per_m,
        "drop_link_motion_ratio": r.drop_link_motion_ratio,
        "drop_link_length_m": r.drop_link_length_m,
        "bar_lever_m": r.bar_lever_m,
        "bar_wheel_rate_n_per_m": r.bar_wheel_rate_n_per_m,
        "roll_lever_m": r.roll_lever_m,
        "track_m": r.track_m,
        "roll_stiffness_springs_n_m_per_deg": per_deg(r.springs_n_m_per_rad),
        "roll_stiffness_bar_n_m_per_deg": per_deg(r.bar_n_m_per_rad),
        "roll_stiffness_tires_n_m_per_deg": per_deg(r.tires_n_m_per_rad),
        "roll_stiffness_n_m_per_deg": per_deg(r.axle_n_m_per_rad),
        "bar_twist_at_1deg_deg": r.twist_at_1deg_rad.to_degrees(),
        "drop_link_force_at_1deg_n": r.drop_link_force_at_1deg_n,
        "roll_centre_height_m": finite(r.roll_centre_height_m),
        "roll_gradient_deg_per_g": finite(r.roll_gradient_rad_per_g.to_degrees()),
    })
}

/// The table block.
pub fn print_axle_roll(
    w: &mut dyn Write,
    a: &AntiRollBarScene,
    mass_kg: f64,
    cg_height_m: f64,
) -> std::io::Result<()> {
    let r = &a.roll;
    writeln!(w, "\nAnti-roll bar and the axle in roll")?;
    writeln!(
        w,
        "  bar {:.1} N·m/deg; drop link on the {} {:.1} mm long, on a lever of {:.1} mm",
        per_deg(r.bar_rate_n_m_per_rad),
        a.bar.link_on.as_str().replace('_', " "),
        r.drop_link_length_m * 1e3,
        r.bar_lever_m * 1e3
    )?;
    writeln!(
        w,
        "  motion ratio: bar {:.4} rad/m ({:.4} °/mm), drop link {:.4} (link travel per wheel travel); bar rate at the wheel {:.1} N/mm (wheels in opposite senses)",
        r.bar_motion_ratio_rad_per_m,
        r.bar_motion_ratio_rad_per_m.to_degrees() / 1e3,
        r.drop_link_motion_ratio,
        r.bar_wheel_rate_n_per_m / 1e3
    )?;
    writeln!(
        w,
        "  roll stiffness: springs {:.1}, bar {:.1}, tyres {:.1} N·m/deg; axle {:.1} N·m/deg (springs and bar in series with the tyres)",
        per_deg(r.springs_n_m_per_rad),
        per_deg(r.bar_n_m_per_rad),
        per_deg(r.tires_n_m_per_rad),
        per_deg(r.axle_n_m_per_rad)
    )?;
    writeln!(
        w,
        "  at 1° of roll (left side up): bar twist {:.3}°, left drop link {:.1} N (tension +)",
        r.twist_at_1deg_rad.to_degrees(),
        r.drop_link_force_at_1deg_n
    )?;
    let gradient = r.roll_gradient_rad_per_g.to_degrees();
    let rc = r.roll_centre_height_m;
    if gradient.is_finite() {
        writeln!(
            w,
            "  roll gradient {:.3} °/g (car {:.0} kg, CG {:.1} mm above the roll axis at the roll centre's {:.1} mm; both axles taken as this one)",
            gradient,
            mass_kg,
            (cg_height_m - rc) * 1e3,
            rc * 1e3
        )?;
    } else {
        writeln!(
            w,
            "  roll gradient — (the roll centre is undefined, or the roll stiffness does not hold the car's weight over the roll axis)"
        )?;
    }
    Ok(())
}
