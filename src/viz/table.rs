//! The markdown summary shown in a text view: the frequency table with the
//! thesis' value beside each computed one, the vehicle loads, and the scene.
//! Text building is pure; [`log_table`] sends it.

use super::paths;
use crate::drawing::mode_captions;
use crate::scene::WishboneScene;
use crate::scene::build::SolvedModel;
use crate::vehicle::report::LoadReport;
use rerun::{RecordingStream, RecordingStreamResult};
use std::f64::consts::TAU;
use std::fmt::Write;

/// The frequency table: one row per displayed mode (`view.modes_per_model`)
/// of each model, with its name and, for ξ ≥ 1, "overdamped".
pub fn frequency_table(s: &WishboneScene, models: &[SolvedModel]) -> String {
    let mut md = String::from(
        "## Natural frequencies\n\n| model | mode | ω (rad/s) | thesis ω (rad/s) | Δ | f (Hz) | ξ | mode |\n|---|---:|---:|---:|---:|---:|---:|---|\n",
    );
    for m in models {
        let published = s.reference.natural_frequencies_rad_s.get(&m.model.name);
        for c in mode_captions(m, published, s.view.modes_per_model) {
            let w = c.omega_rad_s;
            let (thesis, delta) = c.thesis_rad_s.map_or(("–".into(), "–".into()), |p| {
                (format!("{p:.3}"), format!("{:+.2} %", 100.0 * (w - p) / p))
            });
            let mut note = c.name.clone().unwrap_or_default();
            if c.overdamped() {
                note = format!("{note} — overdamped (ξ ≥ 1): decays, does not oscillate");
            }
            let _ = writeln!(
                md,
                "| {} | {} | {w:.3} | {thesis} | {delta} | {:.3} | {:.3} | {note} |",
                m.model.name,
                c.number,
                w / TAU,
                c.damping_ratio
            );
        }
        let more = m
            .modes
            .omega_rad_s
            .len()
            .saturating_sub(s.view.modes_per_model);
        if more > 0 {
            let _ = writeln!(
                md,
                "| {} | … {more} more (`wishbone modes --all`) | | | | | | |",
                m.model.name
            );
        }
    }
    if let Some(src) = &s.reference.source {
        let _ = writeln!(md, "\nThesis values: {src}.");
    }
    md
}

/// The loads: static wheel load, then per speed the wheel and joint forces.
pub fn loads_table(r: &LoadReport) -> String {
    let mut md = format!(
        "\n## Loads\n\nStatic front wheel load G_FAw = {:.1} N.\n\n",
        r.static_loads.front_wheel_n
    );
    md.push_str("| speed (km/h) | G_dyn (N) | S_dyn (N) | A_x (N) | A_y (N) | B_x (N) | B_y (N) | upper link (N) | lower link (N) |\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for sp in &r.speeds {
        let j = &sp.joints;
        let _ = writeln!(
            md,
            "| {} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} |",
            sp.speed_kmh,
            sp.wheel.vertical_n,
            sp.wheel.lateral_n,
            j.a_x,
            j.a_y,
            j.b_x,
            j.b_y,
            j.upper_link_n(),
            j.lower_link_n()
        );
    }
    md.push_str("\nLink forces: tension positive.\n");
    md
}

/// The scene summary.
pub fn scene_summary(title: &str, s: &WishboneScene, models: &[SolvedModel]) -> String {
    let q = &s.quarter_car;
    let road = s.road.to_string();
    let mut md = format!("\n## Scene: {title}\n\n");
    let _ = writeln!(
        md,
        "- body m_c = {} kg, wheel m_t = {} kg, spring k = {} N/m, tire k_t = {} N/m, seat at {} of the lower arm",
        q.body_mass_kg,
        q.wheel_mass_kg,
        q.spring_rate_n_per_m,
        q.tire_rate_n_per_m,
        q.spring_seat_fraction
    );
    let _ = writeln!(
        md,
        "- links: {} elements per arm; E = {:e} Pa, A = {:e} m², I = {:e} m⁴",
        s.elements_per_arm,
        s.section.youngs_modulus_pa,
        s.section.area_m2,
        s.section.second_moment_m4
    );
    for m in models {
        let f = m
            .link_forces
            .map(|f| {
                format!(
                    ", link forces upper {:.0} N, lower {:.0} N",
                    f.upper_n, f.lower_n
                )
            })
            .unwrap_or_default();
        let _ = writeln!(
            md,
            "- model `{}`: {} coordinates, Rayleigh a₁ = {:.4} 1/s, a₂ = {:.6} s{f}",
            m.model.name,
            m.model.dof_count(),
            m.model.damping.a1_per_s,
            m.model.damping.a2_s
        );
    }
    let _ = writeln!(
        md,
        "- road: {road}; speeds {:?} km/h; {} s at {} Hz ({})",
        s.speeds_kmh,
        s.simulation.duration_s,
        s.simulation.output_hz,
        s.simulation.integrator.as_str()
    );
    let _ = writeln!(
        md,
        "- drawing: link bending magnified ×{}; body and wheel motion true to scale; modes peak at {} mm × magnification",
        s.view.magnification,
        super::modes::MODE_AMPLITUDE_M * 1e3
    );
    md
}

/// Logs the whole summary as one static markdown document at `/table`.
pub fn log_table(
    rec: &RecordingStream,
    title: &str,
    s: &WishboneScene,
    models: &[SolvedModel],
    loads: &LoadReport,
) -> RecordingStreamResult<()> {
    let md = format!(
        "# {title}\n\n{}{}{}",
        frequency_table(s, models),
        loads_table(loads),
        scene_summary(title, s, models)
    );
    rec.log_static(paths::TABLE, &rerun::TextDocument::from_markdown(md))
}
