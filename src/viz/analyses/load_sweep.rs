//! The load sweep against `load_factor`: the lowest [`SWEEP_MODES`] natural
//! frequencies of the FE model as each load case's link forces grow by λ,
//! one plot per mode and one line per case, with the service load λ = 1
//! marked and, on the first mode, the buckling point (λ_cr, ω = 0) where
//! the sweep ends; and a markdown table of each case's margin.

use super::curves;
use crate::analysis::load_cases::CaseSweep;
use crate::viz::paths::analysis::{case, load_sweep, series, LOAD_FACTOR, SWEEP_MODES, SWEEP_TABLE};
use rerun::{Color, RecordingStream, RecordingStreamResult};
use std::fmt::Write;

/// Colour of load case `index`.
pub fn case_colour(index: usize) -> Color {
    const PALETTE: [(u8, u8, u8); 9] = [(60, 130, 230), (240, 140, 30), (60, 190, 90), (220, 60, 70), (160, 100, 220), (150, 90, 60), (230, 110, 190), (140, 140, 140), (190, 190, 40)];
    let (r, g, b) = PALETTE[index % PALETTE.len()];
    Color::from_rgb(r, g, b)
}

/// A case's name for people: `combined, 80 km/h`.
pub fn case_label(s: &CaseSweep) -> String {
    match s.case.speed_kmh {
        Some(v) => format!("{}, {v} km/h", s.case.name),
        None => s.case.name.clone(),
    }
}

/// Logs the sweep of case number `index`.
pub fn log_sweep(rec: &RecordingStream, index: usize, s: &CaseSweep) -> RecordingStreamResult<()> {
    let (colour, label, leaf) = (case_colour(index), case_label(s), case(&s.case.name, s.case.speed_kmh));
    let lambda_cr = s.buckling.as_ref().map(|b| b.load_factor);
    let limit = lambda_cr.map_or_else(|| format!("no buckling up to λ = {}", s.load_factors.last().copied().unwrap_or(0.0)), |l| format!("λ_cr = {l:.3}"));
    let modes = s.natural_frequencies_rad_s.first().map_or(0, Vec::len).min(SWEEP_MODES);
    for n in 1..=modes {
        let plot = load_sweep(n);
        let omega = s.natural_frequencies_rad_s.iter().map(|row| row[n - 1]);
        curves::line(rec, &series(&plot, &leaf), &format!("{label}: ω{n} (rad/s), {limit}"), colour, LOAD_FACTOR, &s.load_factors, omega)?;
        let mut at = Vec::new();
        let mut values = Vec::new();
        if let Some(k) = s.unit_load_index {
            at.push(1.0);
            values.push(s.natural_frequencies_rad_s[k][n - 1]);
        }
        if let (1, Some(l)) = (n, lambda_cr) {
            at.push(l);
            values.push(0.0);
        }
        let what = if n == 1 && lambda_cr.is_some() { "λ = 1 (service load) and buckling" } else { "λ = 1 (service load)" };
        curves::markers(rec, &series(&plot, &format!("{leaf}/marks")), &format!("{label}: {what}"), colour, LOAD_FACTOR, &at, values)?;
    }
    Ok(())
}

/// The margins table (pure): per case the link forces at λ = 1, λ_cr,
/// P/P_cr and each link's own Euler ratio, and ω₁ unloaded and at λ = 1.
pub fn margins_table(sweeps: &[CaseSweep]) -> String {
    let links: Vec<&str> = sweeps.first().map(|s| s.links.iter().map(|l| l.name.as_str()).collect()).unwrap_or_default();
    let mut md = String::from("## Load sweep to buckling\n\n(K + λS₁ − ω²M)φ = 0 up to λ_cr of (K + λS₁)φ = 0; link forces at λ = 1, tension positive.\n\n| case |");
    let mut rule = String::from("|---|");
    for l in &links {
        let _ = write!(md, " P {l} (N) |");
        rule.push_str("---:|");
    }
    md.push_str(" λ_cr | P/P_cr |");
    rule.push_str("---:|---:|");
    for l in &links {
        let _ = write!(md, " {l} P/P_Euler |");
        rule.push_str("---:|");
    }
    md.push_str(" ω₁(0) (rad/s) | ω₁(1) (rad/s) |\n");
    rule.push_str("---:|---:|\n");
    md.push_str(&rule);
    for s in sweeps {
        let _ = write!(md, "| {} |", case_label(s));
        for (_, p) in &s.case.link_forces_n {
            let _ = write!(md, " {p:+.1} |");
        }
        let lambda = s.buckling.as_ref().map_or("none".into(), |b| format!("{:.3}", b.load_factor));
        let ratio = s.links.first().map_or(String::new(), |l| format!("{:.4}", l.load_ratio));
        let _ = write!(md, " {lambda} | {ratio} |");
        for l in &s.links {
            let _ = write!(md, " {:.2e} |", l.euler_ratio);
        }
        let w1 = |i: Option<usize>| i.and_then(|i| s.natural_frequencies_rad_s[i].first()).map_or("–".into(), |w| format!("{w:.4}"));
        let _ = writeln!(md, " {} | {} |", w1(Some(0)), w1(s.unit_load_index));
    }
    md.push_str("\nP/P_cr = 1/λ_cr holds for every link of a case; P/P_Euler is the link's compression against its own pinned–pinned Euler load π²EI/L².\n");
    md
}

/// Logs the margins table.
pub fn log_table(rec: &RecordingStream, sweeps: &[CaseSweep]) -> RecordingStreamResult<()> {
    rec.log_static(SWEEP_TABLE, &rerun::TextDocument::from_markdown(margins_table(sweeps)))
}
