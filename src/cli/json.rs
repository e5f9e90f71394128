//! The JSON documents of `loads` and `modes` (the keys are a contract other
//! tools read; README.md lists them).

use crate::scene::build::SolvedModel;
use crate::vehicle::report::{LoadReport, SpeedLoads};
use serde_json::{Value, json};

/// `wishbone loads --json`.
pub fn loads(report: &LoadReport) -> Value {
    let s = &report.static_loads;
    json!({
        "static": { "front_axle_n": s.front_axle_n, "rear_axle_n": s.rear_axle_n, "front_wheel_n": s.front_wheel_n },
        "speeds": report.speeds.iter().map(speed).collect::<Vec<_>>(),
    })
}

fn speed(s: &SpeedLoads) -> Value {
    let j = &s.joints;
    let b = &s.downhill_braking;
    json!({
        "speed_kmh": s.speed_kmh,
        "g_dyn_n": s.wheel.vertical_n,
        "s_dyn_n": s.wheel.lateral_n,
        "joint_forces_n": { "a_x": j.a_x, "a_y": j.a_y, "b_x": j.b_x, "b_y": j.b_y },
        "link_axial_forces_n": { "upper": j.upper_link_n(), "lower": j.lower_link_n() },
        "load_cases": {
            "braking_level": { "front_axle_n": s.braking_level.front_n, "rear_axle_n": s.braking_level.rear_n },
            "cornering": { "outer_side_n": s.cornering.outer_n, "inner_side_n": s.cornering.inner_n, "cornering_force_n": s.cornering.cornering_force_n },
            "downhill": { "front_axle_n": s.downhill.front_n, "rear_axle_n": s.downhill.rear_n },
            "downhill_braking": {
                "front_axle_n": b.axles.front_n, "rear_axle_n": b.axles.rear_n,
                "deceleration_m_s2": b.deceleration_m_s2, "inertia_force_n": b.inertia_force_n,
                "drag_n": b.drag_n, "rolling_resistance_n": b.rolling_resistance_n,
            },
        },
    })
}

/// The path of the first `null` in `v` (where `json!` put a NaN or an
/// infinity), e.g. `speeds[1].g_dyn_n`.
pub fn first_non_finite(v: &Value) -> Option<String> {
    match v {
        Value::Null => Some(String::new()),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .find_map(|(i, x)| first_non_finite(x).map(|p| format!("[{i}]{}", dotted(&p)))),
        Value::Object(o) => o
            .iter()
            .find_map(|(k, x)| first_non_finite(x).map(|p| format!("{k}{}", dotted(&p)))),
        _ => None,
    }
}

fn dotted(rest: &str) -> String {
    if rest.is_empty() || rest.starts_with('[') {
        rest.to_string()
    } else {
        format!(".{rest}")
    }
}

/// One model of `wishbone modes --json`.
pub fn model(m: &SolvedModel, reference: Option<&Vec<f64>>) -> Value {
    let w = &m.modes.omega_rad_s;
    let ratios: Vec<f64> = (0..w.len())
        .map(|i| m.model.damping_ratio(w[i], &m.modes.shape(i)))
        .collect();
    let modes: Vec<Value> = (0..w.len())
        .map(|i| {
            let phi = m.modes.shape(i);
            let shape: serde_json::Map<String, Value> = m.model.dof_labels.iter().zip(phi.iter()).map(|(l, v)| (l.clone(), json!(v))).collect();
            json!({ "omega_rad_s": w[i], "frequency_hz": m.modes.frequencies_hz()[i], "damping_ratio": ratios[i], "overdamped": ratios[i] >= 1.0, "shape": shape })
        })
        .collect();
    let mut v = json!({
        "name": m.model.name,
        "kind": m.model.kind.as_str(),
        "dof_count": m.model.dof_count(),
        "natural_frequencies_rad_s": w,
        "natural_frequencies_hz": m.modes.frequencies_hz(),
        "damping_ratios": ratios,
        "rayleigh": { "a1": m.model.damping.a1_per_s, "a2": m.model.damping.a2_s },
        "modes": modes,
    });
    if let Some(r) = m.rayleigh_from_ratio {
        v["rayleigh_from_ratio"] = json!({ "a1": r.a1_per_s, "a2": r.a2_s });
    }
    if let Some(f) = m.link_forces {
        v["link_axial_forces_n"] = json!({ "upper": f.upper_n, "lower": f.lower_n });
    }
    if let Some(r) = reference {
        v["reference_rad_s"] = json!(r);
    }
    v
}

/// The `suspension` block of `modes --json` and `loads --json`: motion
/// ratios, wheel rate k·MR², ride rate and ride frequency at design
/// (docs/kinematics.md §4).
pub fn suspension(r: &crate::kinematics::Rates) -> Value {
    json!({
        "spring_motion_ratio": r.spring_motion_ratio,
        "damper_motion_ratio": r.damper_motion_ratio,
        "spring_rate_n_per_m": r.spring_rate_n_per_m,
        "wheel_rate_n_per_m": r.wheel_rate_n_per_m,
        "tire_rate_n_per_m": r.tire_rate_n_per_m,
        "ride_rate_n_per_m": r.ride_rate_n_per_m,
        "ride_frequency_hz": r.ride_frequency_hz,
    })
}

/// The `static_sag` block of `modes --json` and `loads --json`.
pub fn static_sag(s: &crate::scene::WishboneScene) -> Value {
    serde_json::to_value(crate::rigid::static_sag(
        &s.quarter_car,
        s.vehicle.gravity_m_s2,
    ))
    .expect("plain numbers")
}

/// One line of `modes` and `loads`: the static sag under the car's weight.
pub fn static_sag_line(s: &crate::scene::WishboneScene) -> String {
    let sag = crate::rigid::static_sag(&s.quarter_car, s.vehicle.gravity_m_s2);
    format!(
        "Static sag under the corner's weight: suspension {:.1} mm at the wheel (the spring compresses {:.1} mm), tire {:.1} mm",
        sag.suspension_m * 1e3,
        sag.spring_m * 1e3,
        sag.tire_m * 1e3
    )
}

/// One line of `modes` and `loads`: the rates at design.
pub fn suspension_line(r: &crate::kinematics::Rates) -> String {
    format!(
        "Suspension at design (3-D kinematics): motion ratio {:.4} (damper {:.4}), wheel rate k·MR² = {:.1} N/mm (coil {:.1} N/mm), ride rate {:.1} N/mm with the tire, ride frequency {:.3} Hz",
        r.spring_motion_ratio,
        r.damper_motion_ratio,
        r.wheel_rate_n_per_m / 1e3,
        r.spring_rate_n_per_m / 1e3,
        r.ride_rate_n_per_m / 1e3,
        r.ride_frequency_hz
    )
}

/// The `joint_geometry` block of `loads --json`: the lever arms used, those
/// of the hardpoints, and whether δ is overridden.
pub fn joint_geometry(
    used: &crate::vehicle::joint_forces::JointGeometry,
    geometry: &crate::vehicle::joint_forces::JointGeometry,
) -> Value {
    let one = |j: &crate::vehicle::joint_forces::JointGeometry| json!({ "a_m": j.a_m, "b_m": j.b_m, "c_m": j.c_m, "d_m": j.d_m, "upper_link_angle_deg": j.upper_link_angle_rad.to_degrees() });
    json!({
        "used": one(used),
        "from_hardpoints": one(geometry),
        "upper_link_angle_override_deg": (used.upper_link_angle_rad - geometry.upper_link_angle_rad).to_degrees(),
    })
}
