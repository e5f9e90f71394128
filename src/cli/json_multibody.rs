//! The multibody corner's blocks in the JSON documents and tables of
//! `loads`, `modes` and `simulate` (issue 18; README.md lists the keys):
//! the static equilibrium under gravity with the force at every joint, and
//! the modes of the model linearised there.

use crate::multibody::StaticEquilibrium;
use crate::multibody::joints::JointForces;
use crate::scene::build::{MULTIBODY, SolvedMultibody};
use serde_json::{Value, json};
use std::io::Write;

fn xyz(v: &nalgebra::Vector3<f64>) -> Value {
    json!([v.x, v.y, v.z])
}

/// `joint_forces_n`: the ball joints (the arm on the upright), the pivots
/// (the body on the arm), the tie rod's tension, vehicle frame, N.
pub fn joint_forces(j: &JointForces) -> Value {
    json!({
        "lca_outer": xyz(&j.lca_outer_n),
        "uca_outer": xyz(&j.uca_outer_n),
        "lca_front": xyz(&j.lca_front_n),
        "lca_rear": xyz(&j.lca_rear_n),
        "uca_front": xyz(&j.uca_front_n),
        "uca_rear": xyz(&j.uca_rear_n),
        "tierod_n": j.tierod_n,
    })
}

/// `static_equilibrium`: the corner at rest under gravity (Newton).
pub fn static_equilibrium(eq: &StaticEquilibrium) -> Value {
    json!({
        "wheel_travel_m": eq.wheel_travel_m,
        "body_displacement_m": eq.body_z_m,
        "spring_length_m": eq.spring_length_m,
        "spring_force_n": eq.spring_force_n,
        "spring_free_length_m": eq.free_length_m,
        "free_length_from_equilibrium": eq.free_length_from_equilibrium,
        "tire_force_n": eq.tire_force_n,
        "joint_forces_n": joint_forces(&eq.joint_forces),
    })
}

/// The `multibody` block of `loads --json`.
pub fn loads(m: &SolvedMultibody) -> Value {
    json!({
        "model": MULTIBODY,
        "total_mass_kg": m.model.total_mass_kg(),
        "gravity_m_s2": m.model.params.gravity_m_s2,
        "static_equilibrium": static_equilibrium(&m.equilibrium),
    })
}

/// The sentence about the free length.
pub fn free_length_line(eq: &StaticEquilibrium) -> String {
    if eq.free_length_from_equilibrium {
        format!(
            "spring free length {:.6} m, chosen so that the design pose is in static equilibrium (no `multibody.spring.free_length_m`)",
            eq.free_length_m
        )
    } else {
        format!(
            "spring free length {:.6} m (multibody.spring.free_length_m)",
            eq.free_length_m
        )
    }
}

/// The static equilibrium as `loads` prints it.
pub fn print_static(out: &mut dyn Write, m: &SolvedMultibody) -> std::io::Result<()> {
    let eq = &m.equilibrium;
    let j = &eq.joint_forces;
    writeln!(
        out,
        "\nMultibody corner at rest under gravity (model `{MULTIBODY}`, {:.2} kg, Newton)",
        m.model.total_mass_kg()
    )?;
    writeln!(
        out,
        "  wheel travel from design {:>+10.2} mm (bump +), body {:>+9.2} mm",
        eq.wheel_travel_m * 1e3,
        eq.body_z_m * 1e3
    )?;
    writeln!(
        out,
        "  spring length {:.2} mm, force {:.1} N (compression +)",
        eq.spring_length_m * 1e3,
        eq.spring_force_n
    )?;
    writeln!(out, "  {}", free_length_line(eq))?;
    writeln!(out, "  tyre load {:.1} N", eq.tire_force_n)?;
    writeln!(
        out,
        "  joint forces, vehicle frame (ball joints: arm on upright; pivots: body on arm, axial share halved), N:"
    )?;
    writeln!(
        out,
        "  {:>10}  {:>10}  {:>10}  {:>10}",
        "joint", "x", "y", "z"
    )?;
    for (name, f) in [
        ("lca_outer", &j.lca_outer_n),
        ("uca_outer", &j.uca_outer_n),
        ("lca_front", &j.lca_front_n),
        ("lca_rear", &j.lca_rear_n),
        ("uca_front", &j.uca_front_n),
        ("uca_rear", &j.uca_rear_n),
    ] {
        writeln!(
            out,
            "  {name:>10}  {:>10.1}  {:>10.1}  {:>10.1}",
            f.x, f.y, f.z
        )?;
    }
    writeln!(out, "  tie rod tension {:.1} N", j.tierod_n)
}

/// The `multibody` entry of `modes --json`, shaped as the other models'
/// ([`super::json::model`]): frequencies and damping ratios from the complex
/// eigenvalues of the model linearised at rest, undamped mode shapes over
/// the coordinates `body.z` (heave) and `wheel.travel` (the wheel centre's
/// travel relative to the body), largest component 1; its M, C, K.
pub fn model(m: &SolvedMultibody, reference: Option<&Vec<f64>>) -> Value {
    let labels = crate::multibody::linear::DOF_LABELS;
    let hz: Vec<f64> = m.modes.iter().map(|x| x.natural_hz).collect();
    let w: Vec<f64> = hz.iter().map(|f| f * std::f64::consts::TAU).collect();
    let ratios: Vec<f64> = m.modes.iter().map(|x| x.damping_ratio).collect();
    let modes: Vec<Value> = m
        .modes
        .iter()
        .zip(&w)
        .map(|(x, w)| {
            let shape: serde_json::Map<String, Value> = labels
                .iter()
                .zip(x.shape.iter())
                .map(|(l, v)| (l.to_string(), json!(v)))
                .collect();
            json!({ "omega_rad_s": w, "frequency_hz": x.natural_hz, "damping_ratio": x.damping_ratio, "overdamped": x.damping_ratio >= 1.0, "shape": shape })
        })
        .collect();
    let mat = |a: &nalgebra::Matrix2<f64>| json!([[a[(0, 0)], a[(0, 1)]], [a[(1, 0)], a[(1, 1)]]]);
    let l = &m.linear;
    let mut v = json!({
        "name": MULTIBODY,
        "kind": MULTIBODY,
        "dof_count": 2,
        "natural_frequencies_rad_s": w,
        "natural_frequencies_hz": hz,
        "damping_ratios": ratios,
        "modes": modes,
        "linearised": {
            "dof_labels": labels,
            "mass_kg": mat(&l.mass),
            "damping_n_s_per_m": mat(&l.damping),
            "stiffness_n_per_m": mat(&l.stiffness),
        },
        "static_equilibrium": static_equilibrium(&m.equilibrium),
    });
    if let Some(r) = reference {
        v["reference_rad_s"] = json!(r);
    }
    v
}

/// The multibody's modes as `modes` prints them.
pub fn print_modes(
    out: &mut dyn Write,
    m: &SolvedMultibody,
    reference: Option<&Vec<f64>>,
) -> std::io::Result<()> {
    writeln!(
        out,
        "\nmodel `{MULTIBODY}` (3-D multibody, 2 coordinates: body heave z_b, wheel travel relative to the body s), linearised at the static equilibrium (wheel travel {:+.2} mm from design); ξ from the complex eigenvalues",
        m.equilibrium.wheel_travel_m * 1e3
    )?;
    writeln!(
        out,
        "  {:>4}  {:>14}  {:>12}  {:>8}  {:>12}  {:>18}",
        "mode", "ω (rad/s)", "f (Hz)", "ξ", "published", "shape (z_b, s)"
    )?;
    for (i, x) in m.modes.iter().enumerate() {
        let published = reference
            .and_then(|r| r.get(i))
            .map(|p| format!("{p:.3}"))
            .unwrap_or_default();
        let note = if x.damping_ratio >= 1.0 {
            "  overdamped"
        } else {
            ""
        };
        writeln!(
            out,
            "  {:>4}  {:>14.4}  {:>12.4}  {:>8.4}  {:>12}  {:>8.4}, {:>8.4}{note}",
            i + 1,
            x.natural_hz * std::f64::consts::TAU,
            x.natural_hz,
            x.damping_ratio,
            published,
            x.shape[0],
            x.shape[1]
        )?;
    }
    Ok(())
}

/// The multibody corner when `wanted` (the `--model` list, all when empty)
/// asks for it; an error when it is asked for by name and the scene has no
/// `[multibody]` table, or when it cannot be solved (exit 2).
pub fn solve_wanted(
    scene: &crate::scene::Scene,
    wanted: &[String],
) -> anyhow::Result<Option<SolvedMultibody>> {
    let named = wanted.iter().any(|m| m == MULTIBODY);
    if !wanted.is_empty() && !named {
        return Ok(None);
    }
    if let (true, crate::scene::SceneKind::DoubleWishbone(s)) = (named, &scene.kind)
        && let Some(r) = &s.corner.rocker
    {
        return Err(crate::scene::SceneError {
                file: scene.file.clone(),
                key: "hardpoints.actuation".into(),
                problem: format!(
                    "--model multibody carries direct actuation only (the spring and damper on an arm), not a {} and rocker: use --model rigid, fe or fe_loaded (docs/kinematics.md §8)",
                    r.kind.as_str()
                ),
            }
            .into());
    }
    match crate::scene::build::solve_multibody(scene).transpose()? {
        None if named => Err(crate::scene::SceneError {
            file: scene.file.clone(),
            key: "multibody".into(),
            problem:
                "--model multibody needs a `[multibody]` table in the scene (scenes/README.md)"
                    .into(),
        }
        .into()),
        m => Ok(m),
    }
}

/// The linear models `frf`, `speed-map` and `comfort` analyse: the scene's
/// `rigid`, `fe`, `fe_loaded` and, where the scene has a `[multibody]`
/// table, the multibody corner linearised at rest (the model `multibody`,
/// last), those of `wanted` (all when empty).
pub fn linear_models(
    scene: &crate::scene::Scene,
    wanted: &[String],
) -> anyhow::Result<Vec<crate::scene::build::SolvedModel>> {
    super::simulate::select_models(&scene.file, Vec::new(), wanted)?;
    let mut models = super::simulate::select_models(
        &scene.file,
        crate::scene::build::solve_scene(scene)?,
        wanted,
    )?;
    if let Some(m) = solve_wanted(scene, wanted)? {
        models.push(m.linear_model?);
    }
    Ok(models)
}
