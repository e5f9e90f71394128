//! Whole curves on an abscissa timeline: a static style (name, colour) and
//! one `send_columns` call per series. Lines join a curve's points; markers
//! stand alone (resonances, mode speeds, wrapped phases).

use rerun::{Color, RecordingStream, RecordingStreamResult};

/// Logs the static style of a line series at `path`.
pub fn line_style(rec: &RecordingStream, path: &str, name: &str, colour: Color) -> RecordingStreamResult<()> {
    rec.log_static(path, &rerun::SeriesLines::new().with_names([name]).with_colors([colour]).with_widths([1.5]))
}

/// Logs the static style of a marker series at `path`.
pub fn marker_style(rec: &RecordingStream, path: &str, name: &str, colour: Color, size: f32) -> RecordingStreamResult<()> {
    let points = rerun::SeriesPoints::new().with_names([name]).with_colors([colour]).with_markers([rerun::components::MarkerShape::Circle]).with_marker_sizes([size]);
    rec.log_static(path, &points)
}

/// Sends the series `y(x)` to `path`, `x` on the duration timeline
/// `timeline` (1 s ≡ one unit of the abscissa).
pub fn send(rec: &RecordingStream, path: &str, timeline: &'static str, x: &[f64], y: impl IntoIterator<Item = f64>) -> RecordingStreamResult<()> {
    let time = rerun::TimeColumn::new_duration_secs(timeline, x.iter().copied());
    rec.send_columns(path, [time], rerun::Scalars::new(y).columns_of_unit_batches()?)
}

/// A line: style and values.
pub fn line(rec: &RecordingStream, path: &str, name: &str, colour: Color, timeline: &'static str, x: &[f64], y: impl IntoIterator<Item = f64>) -> RecordingStreamResult<()> {
    line_style(rec, path, name, colour)?;
    send(rec, path, timeline, x, y)
}

/// Markers: style and values.
pub fn markers(rec: &RecordingStream, path: &str, name: &str, colour: Color, timeline: &'static str, x: &[f64], y: impl IntoIterator<Item = f64>) -> RecordingStreamResult<()> {
    marker_style(rec, path, name, colour, 5.0)?;
    send(rec, path, timeline, x, y)
}
