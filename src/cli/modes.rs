//! `wishbone modes`: natural frequencies, damping ratios and mode shapes of
//! every model of a scene (thesis §3.5.1, §§4.2.1, 4.3.1, 4.4.1).

use super::{SceneArgs, json, output};
use crate::scene::build::{MULTIBODY, SolvedModel};
use crate::scene::{Scene, SceneKind};
use clap::Args;
use serde_json::json;
use std::io::Write;
use std::process::ExitCode;

/// Arguments of `wishbone modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Show every mode in the table, not only the first six.
    #[arg(long)]
    all: bool,
    /// Model to show (repeatable): rigid, fe, fe_loaded, multibody (with a `[multibody]` table). Default: all.
    #[arg(long = "model", value_name = "NAME")]
    models: Vec<String>,
}

/// The published frequencies a scene gives for `model`.
pub fn reference<'a>(scene: &'a Scene, model: &str) -> Option<&'a Vec<f64>> {
    match &scene.kind {
        SceneKind::DoubleWishbone(s) => s.reference.natural_frequencies_rad_s.get(model),
        SceneKind::Frame(_) => None,
    }
}

/// Runs the command.
pub fn run(args: &ModesArgs) -> anyhow::Result<ExitCode> {
    let scene = args.scene.load()?;
    if matches!(scene.kind, SceneKind::DoubleWishbone(_)) {
        super::simulate::select_models(&scene.file, Vec::new(), &args.models)?;
    }
    let (models, failed) = super::partial::solve(&scene, &args.models)?;
    let multibody = super::json_multibody::solve_wanted(&scene, &args.models)?;
    if args.json {
        let mut list: Vec<_> = models
            .iter()
            .map(|m| json::model(m, reference(&scene, &m.model.name)))
            .collect();
        if let Some(m) = &multibody {
            list.push(super::json_multibody::model(
                m,
                reference(&scene, MULTIBODY),
            ));
        }
        let mut doc = json!({ "models": list });
        if let SceneKind::DoubleWishbone(s) = &scene.kind {
            doc["suspension"] = json::suspension(&s.rates);
            doc["static_sag"] = json::static_sag(s);
        }
        output::print_json(&args.scene.provenance("modes")?.stamp(doc))?;
    } else {
        let out = &mut std::io::stdout().lock();
        writeln!(out, "{}", scene.title)?;
        if let SceneKind::DoubleWishbone(s) = &scene.kind {
            writeln!(out, "{}", json::suspension_line(&s.rates))?;
            writeln!(out, "{}", json::static_sag_line(s))?;
        }
        for m in &models {
            print_model(out, m, reference(&scene, &m.model.name), args.all)?;
        }
        if let Some(m) = &multibody {
            super::json_multibody::print_modes(out, m, reference(&scene, MULTIBODY))?;
        }
    }
    Ok(super::partial::finish(&failed))
}

fn print_model(
    out: &mut dyn Write,
    m: &SolvedModel,
    reference: Option<&Vec<f64>>,
    all: bool,
) -> std::io::Result<()> {
    let d = m.model.damping;
    writeln!(
        out,
        "\nmodel `{}` ({}, {} coordinates), Rayleigh a₁ = {:.4} 1/s, a₂ = {:.6} s",
        m.model.name,
        m.model.kind.as_str(),
        m.model.dof_count(),
        d.a1_per_s,
        d.a2_s
    )?;
    if let Some(c) = m
        .model
        .suspension
        .as_ref()
        .map(|s| s.linear_damper_n_s_per_m())
        .filter(|c| *c > 0.0)
    {
        writeln!(
            out,
            "  damper between body and wheel: {c:.1} N·s/m on the suspension line (ξ below: diagonal modal estimate)"
        )?;
    }
    if let Some(r) = m.rayleigh_from_ratio {
        writeln!(
            out,
            "  (from the damping ratio and this model's ω₁, ω₂, eq 3.39: a₁ = {:.4} 1/s, a₂ = {:.6} s)",
            r.a1_per_s, r.a2_s
        )?;
    }
    writeln!(
        out,
        "  {:>4}  {:>14}  {:>12}  {:>8}  {:>12}",
        "mode", "ω (rad/s)", "f (Hz)", "ξ", "published"
    )?;
    let shown = if all {
        m.modes.omega_rad_s.len()
    } else {
        m.modes.omega_rad_s.len().min(6)
    };
    let hz = m.modes.frequencies_hz();
    for (i, (&w, f)) in m.modes.omega_rad_s.iter().zip(&hz).enumerate().take(shown) {
        let published = reference
            .and_then(|r| r.get(i))
            .map(|p| format!("{p:.3}"))
            .unwrap_or_default();
        let xi = m.model.damping_ratio(w, &m.modes.shape(i));
        // ξ ≥ 1: the mode decays without oscillating at its f.
        let note = if xi >= 1.0 { "  overdamped" } else { "" };
        writeln!(
            out,
            "  {:>4}  {:>14.4}  {:>12.4}  {:>8.4}  {:>12}{note}",
            i + 1,
            w,
            f,
            xi,
            published
        )?;
    }
    if shown < m.modes.omega_rad_s.len() {
        writeln!(
            out,
            "  … {} more (use --all)",
            m.modes.omega_rad_s.len() - shown
        )?;
    }
    Ok(())
}
