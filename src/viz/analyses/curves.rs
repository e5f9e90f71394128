//! Whole curves on an abscissa timeline: a static style (name, colour) and
//! one `send_columns` call per series. Lines join a curve's points; markers
//! stand alone (wrapped phases; and the marks — resonances, mode speeds,
//! service and buckling loads — one series per plot, in [`MARK`] colour).

use crate::viz::paths::analysis::steps_per_unit;
use rerun::{Color, RecordingStream, RecordingStreamResult};

/// Logs the static style of a line series at `path`.
pub fn line_style(
    rec: &RecordingStream,
    path: &str,
    name: &str,
    colour: Color,
) -> RecordingStreamResult<()> {
    rec.log_static(
        path,
        &rerun::SeriesLines::new()
            .with_names([name])
            .with_colors([colour])
            .with_widths([1.5]),
    )
}

/// Logs the static style of a marker series at `path`.
pub fn marker_style(
    rec: &RecordingStream,
    path: &str,
    name: &str,
    colour: Color,
    size: f32,
) -> RecordingStreamResult<()> {
    let points = rerun::SeriesPoints::new()
        .with_names([name])
        .with_colors([colour])
        .with_markers([rerun::components::MarkerShape::Circle])
        .with_marker_sizes([size]);
    rec.log_static(path, &points)
}

/// Abscissa values `x` on the sequence timeline `timeline`, rounded to its
/// integer unit ([`steps_per_unit`]).
pub fn abscissa(timeline: &'static str, x: &[f64]) -> rerun::TimeColumn {
    let k = steps_per_unit(timeline);
    rerun::TimeColumn::new_sequence(timeline, x.iter().map(|v| (v * k).round() as i64))
}

/// 20 log₁₀ of an amplitude ratio, dB.
pub fn db(amplitude: f64) -> f64 {
    20.0 * amplitude.log10()
}

/// Sends the series `y` to `path` indexed by `columns` (one value each).
pub fn send_indexed(
    rec: &RecordingStream,
    path: &str,
    columns: Vec<rerun::TimeColumn>,
    y: impl IntoIterator<Item = f64>,
) -> RecordingStreamResult<()> {
    rec.send_columns(
        path,
        columns,
        rerun::Scalars::new(y).columns_of_unit_batches()?,
    )
}

/// Sends the series `y(x)` to `path`, `x` on the abscissa `timeline`.
pub fn send(
    rec: &RecordingStream,
    path: &str,
    timeline: &'static str,
    x: &[f64],
    y: impl IntoIterator<Item = f64>,
) -> RecordingStreamResult<()> {
    send_indexed(rec, path, vec![abscissa(timeline, x)], y)
}

/// A line: style and values.
pub fn line(
    rec: &RecordingStream,
    path: &str,
    name: &str,
    colour: Color,
    timeline: &'static str,
    x: &[f64],
    y: impl IntoIterator<Item = f64>,
) -> RecordingStreamResult<()> {
    line_style(rec, path, name, colour)?;
    send(rec, path, timeline, x, y)
}

/// Colour of the marks shared by all series of a plot.
pub const MARK: Color = Color(rerun::datatypes::Rgba32::from_rgb(235, 235, 235));

/// Marks `(x, y)` of every series of a plot in one marker series (one
/// legend entry), sorted by x.
pub fn marks(
    rec: &RecordingStream,
    path: &str,
    name: &str,
    timeline: &'static str,
    mut points: Vec<(f64, f64)>,
) -> RecordingStreamResult<()> {
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    let x: Vec<f64> = points.iter().map(|p| p.0).collect();
    marker_style(rec, path, name, MARK, 5.0)?;
    send(rec, path, timeline, &x, points.into_iter().map(|p| p.1))
}
