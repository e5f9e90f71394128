//! The load sweep against `load_factor`: the lowest [`SWEEP_MODES`] natural
//! frequencies of the FE model as each load case's link forces grow by λ,
//! one plot per mode and one line per case, with the service load λ = 1
//! marked and, on the first mode, the buckling points (λ_cr, ω = 0) where
//! the sweeps end; and a markdown table of each case's margin. The curves
//! and marks are also on `buckling_load_percent` (100 λ/λ_cr), where every case that
//! buckles ends at 100 % and its service mark sits at 100 P/P_cr.

use super::curves;
use crate::analysis::load_sweep::CaseSweep;
use crate::viz::paths::analysis::{
    BUCKLING_MARKS, LOAD_FACTOR, LOAD_PERCENT, MARKS, SWEEP_MODES, SWEEP_TABLE, case, load_sweep,
    series,
};
use rerun::{Color, RecordingStream, RecordingStreamResult};
use std::fmt::Write;

/// Colour of load case `index`.
pub fn case_colour(index: usize) -> Color {
    const PALETTE: [(u8, u8, u8); 9] = [
        (60, 130, 230),
        (240, 140, 30),
        (60, 190, 90),
        (220, 60, 70),
        (160, 100, 220),
        (150, 90, 60),
        (230, 110, 190),
        (140, 140, 140),
        (190, 190, 40),
    ];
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

/// Load factors on `load_factor`, and on `buckling_load_percent` when the case buckles.
fn abscissae(lambda: &[f64], lambda_cr: Option<f64>) -> Vec<rerun::TimeColumn> {
    let mut columns = vec![curves::abscissa(LOAD_FACTOR, lambda)];
    if let Some(l) = lambda_cr {
        let percent: Vec<f64> = lambda.iter().map(|x| 100.0 * x / l).collect();
        columns.push(curves::abscissa(LOAD_PERCENT, &percent));
    }
    columns
}

/// Marks `(λ, λ_cr, ω)` of every case in one series: on `load_factor`, and
/// on `buckling_load_percent` too when every marked case buckles.
fn send_marks(
    rec: &RecordingStream,
    path: &str,
    name: &str,
    mut marks: Vec<(f64, Option<f64>, f64)>,
) -> RecordingStreamResult<()> {
    marks.sort_by(|a, b| a.0.total_cmp(&b.0));
    let lambda: Vec<f64> = marks.iter().map(|m| m.0).collect();
    let mut columns = vec![curves::abscissa(LOAD_FACTOR, &lambda)];
    if let Some(percent) = marks
        .iter()
        .map(|m| m.1.map(|l| 100.0 * m.0 / l))
        .collect::<Option<Vec<f64>>>()
    {
        columns.push(curves::abscissa(LOAD_PERCENT, &percent));
    }
    curves::marker_style(rec, path, name, curves::MARK, 5.0)?;
    curves::send_indexed(rec, path, columns, marks.into_iter().map(|m| m.2))
}

/// Logs the sweep of every case (colours by position): per followed mode a
/// line per case, the service-load marks and, on mode 1, the buckling marks.
pub fn log_sweeps(rec: &RecordingStream, sweeps: &[CaseSweep]) -> RecordingStreamResult<()> {
    for n in 1..=SWEEP_MODES {
        let plot = load_sweep(n);
        let (mut service, mut buckling) = (Vec::new(), Vec::new());
        for (i, s) in sweeps.iter().enumerate() {
            let Some(modes) = s.natural_frequencies_rad_s.first().map(Vec::len) else {
                continue;
            };
            if modes < n {
                continue;
            }
            let lambda_cr = s.buckling.as_ref().map(|b| b.load_factor);
            let limit = lambda_cr.map_or_else(
                || {
                    format!(
                        "stable to λ = {}",
                        s.load_factors.last().copied().unwrap_or(0.0)
                    )
                },
                |l| format!("λ_cr = {l:.3}"),
            );
            let omega = s.natural_frequencies_rad_s.iter().map(|row| row[n - 1]);
            let path = series(&plot, &case(&s.case.name, s.case.speed_kmh));
            curves::line_style(
                rec,
                &path,
                &format!("{} ({limit})", case_label(s)),
                case_colour(i),
            )?;
            curves::send_indexed(rec, &path, abscissae(&s.load_factors, lambda_cr), omega)?;
            service.extend(
                s.unit_load_index
                    .map(|k| (1.0, lambda_cr, s.natural_frequencies_rad_s[k][n - 1])),
            );
            buckling.extend(lambda_cr.filter(|_| n == 1).map(|l| (l, Some(l), 0.0)));
        }
        send_marks(
            rec,
            &series(&plot, MARKS),
            "λ = 1, the service load",
            service,
        )?;
        if !buckling.is_empty() {
            send_marks(
                rec,
                &series(&plot, BUCKLING_MARKS),
                "buckling, (λ_cr, ω = 0)",
                buckling,
            )?;
        }
    }
    Ok(())
}

/// The margins table (pure): per case the link forces at λ = 1, λ_cr,
/// P/P_cr and each link's own Euler ratio, and ω₁ unloaded and at λ = 1.
pub fn margins_table(sweeps: &[CaseSweep]) -> String {
    let links: Vec<&str> = sweeps
        .first()
        .map(|s| s.links.iter().map(|l| l.name.as_str()).collect())
        .unwrap_or_default();
    let mut md = String::from(
        "## Load sweep to buckling\n\n(K + λS₁ − ω²M)φ = 0 up to λ_cr of (K + λS₁)φ = 0; link forces at λ = 1, tension positive.\n\n| case |",
    );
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
        let lambda = s
            .buckling
            .as_ref()
            .map_or("none".into(), |b| format!("{:.3}", b.load_factor));
        let ratio = s
            .links
            .first()
            .map_or(String::new(), |l| format!("{:.4}", l.load_ratio));
        let _ = write!(md, " {lambda} | {ratio} |");
        for l in &s.links {
            let _ = write!(md, " {:.2e} |", l.euler_ratio);
        }
        let w1 = |i: Option<usize>| {
            i.and_then(|i| s.natural_frequencies_rad_s[i].first())
                .map_or("–".into(), |w| format!("{w:.4}"))
        };
        let _ = writeln!(md, " {} | {} |", w1(Some(0)), w1(s.unit_load_index));
    }
    md.push_str("\nP/P_cr = 1/λ_cr holds for every link of a case; P/P_Euler is the link's compression against its own pinned–pinned Euler load π²EI/L².\n");
    md
}

/// Logs the margins table.
pub fn log_table(rec: &RecordingStream, sweeps: &[CaseSweep]) -> RecordingStreamResult<()> {
    rec.log_static(
        SWEEP_TABLE,
        &rerun::TextDocument::from_markdown(margins_table(sweeps)),
    )
}
