//! `wishbone loads`: the vehicle load analysis (thesis Ch. 2, §4.1).

use super::{SceneArgs, json, output};
use crate::scene::{SceneKind, WishboneScene};
use crate::vehicle::report::{LoadReport, load_report};
use clap::Args;
use std::io::Write;
use std::process::ExitCode;

/// Arguments of `wishbone loads`.
#[derive(Debug, Args)]
pub struct LoadsArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// The wishbone scene of `args`, or an error for other templates.
pub fn wishbone_scene(scene: &crate::scene::Scene, command: &str) -> anyhow::Result<WishboneScene> {
    match &scene.kind {
        SceneKind::DoubleWishbone(s) => Ok((**s).clone()),
        SceneKind::Frame(_) => anyhow::bail!(
            "{}: template: `{command}` needs a `double_wishbone` scene, this one is a `frame`",
            scene.file
        ),
    }
}

/// Runs the command.
pub fn run(args: &LoadsArgs) -> anyhow::Result<ExitCode> {
    let scene = args.scene.load_showing_loads()?;
    let s = wishbone_scene(&scene, "loads")?;
    let report = load_report(&s.vehicle, &s.joints, &s.speeds_kmh);
    let mut doc = json::loads(&report);
    doc["joint_geometry"] = json::joint_geometry(&s.joints, &s.joints_from_hardpoints);
    doc["suspension"] = json::suspension(&s.rates);
    doc["static_sag"] = json::static_sag(&s);
    let multibody = crate::scene::build::solve_multibody(&scene).transpose()?;
    if let Some(m) = &multibody {
        doc["multibody"] = super::json_multibody::loads(m);
    }
    if let Some(a) = &s.anti_roll_bar {
        doc["axle_roll"] = super::json_roll::axle_roll(a);
    }
    if let Some(at) = json::first_non_finite(&doc) {
        return Err(crate::scene::SceneError {
            file: scene.file.clone(),
            key: "vehicle".into(),
            problem: format!(
                "the load analysis overflows: `{at}` is not a finite number (a vehicle or joint_geometry value is out of range)"
            ),
        }
        .into());
    }
    if args.json {
        output::print_json(&args.scene.provenance("loads")?.stamp(doc))?;
    } else {
        let out = &mut std::io::stdout().lock();
        print_table(out, &report)?;
        print_geometry(out, &s)?;
        if let Some(a) = &s.anti_roll_bar {
            super::json_roll::print_axle_roll(out, a, s.vehicle.mass_kg, s.vehicle.cg_height_m)?;
        }
        if let Some(m) = &multibody {
            super::json_multibody::print_static(out, m)?;
        }
    }
    Ok(ExitCode::SUCCESS)
}

fn print_table(out: &mut dyn Write, r: &LoadReport) -> std::io::Result<()> {
    let s = &r.static_loads;
    writeln!(out, "Static loads (eqs 2.1–2.4)")?;
    writeln!(out, "  front axle G_FA  {:>10.1} N", s.front_axle_n)?;
    writeln!(out, "  rear axle  G_RA  {:>10.1} N", s.rear_axle_n)?;
    writeln!(out, "  front wheel G_FAw {:>9.1} N", s.front_wheel_n)?;
    for sp in &r.speeds {
        let j = &sp.joints;
        writeln!(out, "\nAt {} km/h", sp.speed_kmh)?;
        writeln!(
            out,
            "  Case 1 braking, level     front {:>9.1} N  rear {:>9.1} N",
            sp.braking_level.front_n, sp.braking_level.rear_n
        )?;
        writeln!(
            out,
            "  Case 2 cornering          outer {:>9.1} N  inner {:>8.1} N",
            sp.cornering.outer_n, sp.cornering.inner_n
        )?;
        writeln!(
            out,
            "  Case 3 downhill           front {:>9.1} N  rear {:>9.1} N",
            sp.downhill.front_n, sp.downhill.rear_n
        )?;
        println!(
            "  Case 4 braking, downhill  front {:>9.1} N  rear {:>9.1} N  (a = {:.3} m/s²)",
            sp.downhill_braking.axles.front_n,
            sp.downhill_braking.axles.rear_n,
            sp.downhill_braking.deceleration_m_s2
        );
        writeln!(
            out,
            "  Front wheel G_dyn {:>9.1} N   S_dyn {:>9.1} N",
            sp.wheel.vertical_n, sp.wheel.lateral_n
        )?;
        writeln!(out, "  Joint A  A_x {:>9.1} N  A_y {:>9.1} N", j.a_x, j.a_y)?;
        writeln!(out, "  Joint B  B_x {:>9.1} N  B_y {:>9.1} N", j.b_x, j.b_y)?;
        writeln!(
            out,
            "  Link axial force (tension +)  upper {:>9.1} N  lower {:>9.1} N",
            j.upper_link_n(),
            j.lower_link_n()
        )?;
    }
    Ok(())
}

/// The lever arms of eqs 2.24–2.26 from the hardpoints, the δ used, and the rates.
fn print_geometry(out: &mut dyn Write, s: &WishboneScene) -> std::io::Result<()> {
    let (j, g) = (&s.joints, &s.joints_from_hardpoints);
    writeln!(
        out,
        "\nJoint geometry (eqs 2.24–2.26, Fig. 2.10b) from the hardpoints: a = {:.2} mm, b = {:.2} mm, c = {:.2} mm, d = {:.2} mm",
        g.a_m * 1e3,
        g.b_m * 1e3,
        g.c_m * 1e3,
        g.d_m * 1e3
    )?;
    let (used, drawn) = (
        j.upper_link_angle_rad.to_degrees(),
        g.upper_link_angle_rad.to_degrees(),
    );
    if used == drawn {
        writeln!(
            out,
            "  upper link angle δ = {used:.3}° (from the hardpoints)"
        )?;
    } else {
        writeln!(
            out,
            "  upper link angle δ = {used:.3}° (joint_geometry.upper_link_angle_deg override; the hardpoints give {drawn:.3}°, a difference of {:+.3}°)",
            used - drawn
        )?;
    }
    writeln!(out, "{}", json::suspension_line(&s.rates))?;
    writeln!(out, "{}", json::static_sag_line(s))
}
