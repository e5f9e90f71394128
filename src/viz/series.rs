//! Time-series plots on the `sim_time` timeline: road, wheel and body
//! displacement together; body velocity; body acceleration; suspension
//! deflection; dynamic tire force — per model and speed, each series named
//! with its unit. A finished run goes in whole with `send_columns`; a live
//! run logs step by step.

use super::paths::{self, DISPLACEMENT};
use crate::dynamics::{Channel, ChannelSample, Channels};
use rerun::{Color, RecordingStream, RecordingStreamResult, datatypes::Rgba32};

/// Series colour of each model (body; the wheel is drawn lighter).
pub fn model_colour(model_index: usize) -> Color {
    [
        Color(Rgba32::from_rgb(60, 130, 230)),
        Color::from_rgb(240, 140, 30),
        Color::from_rgb(60, 190, 90),
    ][model_index % 3]
}

fn lighter(c: Color) -> Color {
    let [r, g, b, _] = c.to_array();
    let mix = |v: u8| ((v as u16 + 255) / 2) as u8;
    Color::from_rgb(mix(r), mix(g), mix(b))
}

/// Road colour in the plots.
pub const ROAD: Color = Color(Rgba32::from_rgb(150, 150, 150));

/// Reads one channel off a sample.
type Reader = fn(&ChannelSample) -> f64;

/// The series of one model at one speed: path and channel value.
fn series(speed_kmh: f64, model: &str) -> [(String, Reader); 6] {
    let p = |q: &str, leaf: &str| format!("{}/{model}{leaf}", paths::plot(speed_kmh, q));
    [
        (p(DISPLACEMENT, "/wheel"), |c| c.wheel_displacement_m),
        (p(DISPLACEMENT, "/body"), |c| c.body_displacement_m),
        (p(Channel::BodyVelocity.key(), ""), |c| c.body_velocity_m_s),
        (p(Channel::BodyAcceleration.key(), ""), |c| {
            c.body_acceleration_m_s2
        }),
        (p(Channel::SuspensionDeflection.key(), ""), |c| {
            c.suspension_deflection_m
        }),
        (p(Channel::TireForce.key(), ""), |c| c.tire_force_n),
    ]
}

fn road_path(speed_kmh: f64) -> String {
    format!("{}/road", paths::plot(speed_kmh, DISPLACEMENT))
}

/// Logs the static names and colours of every series of one model at one
/// speed (the road too for the first model).
pub fn log_styles(
    rec: &RecordingStream,
    speed_kmh: f64,
    model: &str,
    model_index: usize,
) -> RecordingStreamResult<()> {
    let c = model_colour(model_index);
    let kmh = speed_kmh.round();
    let names = [
        (format!("{model} wheel (m), {kmh} km/h"), lighter(c)),
        (format!("{model} body (m), {kmh} km/h"), c),
        (format!("{model} body velocity (m/s)"), c),
        (format!("{model} body acceleration (m/s²)"), c),
        (format!("{model} suspension deflection (m)"), c),
        (format!("{model} tire force (N)"), c),
    ];
    for ((path, _), (name, colour)) in series(speed_kmh, model).into_iter().zip(names) {
        rec.log_static(
            path,
            &rerun::SeriesLines::new()
                .with_names([name])
                .with_colors([colour])
                .with_widths([1.5]),
        )?;
    }
    if model_index == 0 {
        rec.log_static(
            road_path(speed_kmh),
            &rerun::SeriesLines::new()
                .with_names([format!("road (m), {kmh} km/h")])
                .with_colors([ROAD])
                .with_widths([2.0]),
        )?;
    }
    Ok(())
}

/// Logs one step at the stream's current `sim_time`.
pub fn log_step(
    rec: &RecordingStream,
    speed_kmh: f64,
    model: &str,
    with_road: bool,
    c: &ChannelSample,
) -> RecordingStreamResult<()> {
    for (path, value) in series(speed_kmh, model) {
        rec.log(path, &rerun::Scalars::single(value(c)))?;
    }
    if with_road {
        rec.log(road_path(speed_kmh), &rerun::Scalars::single(c.road_m))?;
    }
    Ok(())
}

/// Sends a whole run's series at once.
pub fn send_run(
    rec: &RecordingStream,
    speed_kmh: f64,
    model: &str,
    with_road: bool,
    ch: &Channels,
) -> RecordingStreamResult<()> {
    let time = || rerun::TimeColumn::new_duration_secs(paths::SIM_TIME, ch.time_s.iter().copied());
    let values: [&[f64]; 6] = [
        &ch.wheel_displacement_m,
        &ch.body_displacement_m,
        &ch.body_velocity_m_s,
        &ch.body_acceleration_m_s2,
        &ch.suspension_deflection_m,
        &ch.tire_force_n,
    ];
    let columns = series(speed_kmh, model)
        .into_iter()
        .map(|(path, _)| path)
        .zip(values);
    let road = with_road.then(|| (road_path(speed_kmh), ch.road_m.as_slice()));
    for (path, values) in columns.into_iter().chain(road) {
        rec.send_columns(
            path,
            [time()],
            rerun::Scalars::new(values.iter().copied()).columns_of_unit_batches()?,
        )?;
    }
    Ok(())
}
