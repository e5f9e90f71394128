//! The ride figures of `wishbone simulate`: road holding
//! (dynamic tyre load RMS over the static load, lift-off), suspension
//! travel against the travel to the stops, body acceleration RMS and VDV
//! ([`crate::dynamics::ride_metrics`]), as a table and as JSON.

use super::simulate::Run;
use crate::dynamics::response::ResponseSummary;
use crate::scene::WishboneScene;
use crate::scene::build_suspension::damper_motion_ratio;
use serde_json::{Value, json};
use std::io::Write;

/// "5 s", or the range of the runs' durations with where it comes from.
pub fn durations_text(s: &WishboneScene, runs: &[Run]) -> String {
    let (lo, hi) = runs.iter().fold((f64::INFINITY, 0.0_f64), |(lo, hi), r| {
        (lo.min(r.3), hi.max(r.3))
    });
    if runs.is_empty() || !s.simulation.duration_auto || lo == s.simulation.duration_s && hi == lo {
        format!("{} s", s.simulation.duration_s)
    } else if lo == hi {
        format!("{lo} s (the event and its settling)")
    } else {
        format!("{lo}–{hi} s (the event and its settling)")
    }
}

/// The scene's integrator, with what `auto` picked.
pub fn integrators_text(s: &WishboneScene, runs: &[Run]) -> String {
    let name = s.simulation.integrator.as_str();
    if name != "auto" {
        return name.into();
    }
    let mut picked: Vec<&str> = runs.iter().map(|r| r.2).collect();
    picked.dedup();
    format!("auto: {}", picked.join(", "))
}

/// The ride figures of one run as JSON.
pub fn ride_json(r: &ResponseSummary, s: &WishboneScene) -> Value {
    let f = &r.ride;
    json!({
        "static_wheel_load_n": r.static_load_n,
        "tire_load_rms_ratio": f.tire_load_rms_ratio,
        "lift_off_s": r.lift_off.map(|l| l.0),
        "airborne_s": r.lift_off.map(|l| l.1).unwrap_or(0.0),
        "tire_contact": if s.tire_contact == crate::scene::TireContact::Unilateral { "unilateral" } else { "linear" },
        "suspension_deflection_rms_m": f.deflection_rms_m,
        "suspension_deflection_max_bump_m": f.deflection_max_bump_m,
        "suspension_deflection_max_rebound_m": f.deflection_max_rebound_m,
        "bump_travel_m": s.stops.map(|t| t.bump.travel_m),
        "rebound_travel_m": s.stops.map(|t| t.rebound.travel_m),
        "body_acceleration_rms_m_s2": f.body_accel_rms_m_s2,
        "body_vdv_m_s175": f.body_vdv_m_s175,
        "events": r.events.iter().map(|e| json!({ "t_s": e.t_s, "element": e.element, "engaged": e.engaged })).collect::<Vec<_>>(),
    })
}

/// The ride table.
pub fn print_ride(out: &mut dyn Write, s: &WishboneScene, runs: &[Run]) -> std::io::Result<()> {
    writeln!(
        out,
        "\nRide and road holding (RMS over the whole run; suspension deflection at the damper, motion ratio {:.3})",
        damper_motion_ratio(s)
    )?;
    writeln!(
        out,
        "  {:<10} {:>7}   {:>10} {:>10} {:>10}   {:>10} {:>10} {:>10}   {:>10} {:>10}",
        "model",
        "km/h",
        "ΔF_t/F_0",
        "lift-off s",
        "airborne s",
        "defl. mm",
        "bump mm",
        "rebound mm",
        "a m/s²",
        "VDV"
    )?;
    for (m, v, _, _, r, _) in runs {
        let f = &r.ride;
        let (lift, air) = r
            .lift_off
            .map(|(a, b)| (format!("{a:.4}"), format!("{b:.4}")))
            .unwrap_or_else(|| ("—".into(), "0".into()));
        writeln!(
            out,
            "  {:<10} {:>7}   {:>10.4} {:>10} {:>10}   {:>10.3} {:>10.3} {:>10.3}   {:>10.4} {:>10.4}",
            m,
            v,
            f.tire_load_rms_ratio,
            lift,
            air,
            f.deflection_rms_m * 1e3,
            f.deflection_max_bump_m * 1e3,
            f.deflection_max_rebound_m * 1e3,
            f.body_accel_rms_m_s2,
            f.body_vdv_m_s175
        )?;
    }
    if let Some(t) = s.stops {
        writeln!(
            out,
            "  travel to the stops: bump {:.1} mm, rebound {:.1} mm (stops.bump_travel_m, stops.rebound_travel_m)",
            t.bump.travel_m * 1e3,
            t.rebound.travel_m * 1e3
        )?;
    }
    if s.tire_contact == crate::scene::TireContact::Linear
        && runs.iter().any(|r| r.4.lift_off.is_some())
    {
        writeln!(
            out,
            "  the linear tyre pulled the wheel down (lift-off columns: where its force went below zero); set quarter_car.tire_contact = \"unilateral\" to let it lift off"
        )?;
    }
    writeln!(out, "  (VDV of the unweighted body acceleration, m/s^1.75)")?;
    Ok(())
}
