//! The viewer layout, built in Rust from small functions returning
//! containers: a "Time response" tab with the 3-D view large and the plots
//! beside it (one tab per speed), a "Mode shapes" tab with one 3-D view per
//! model, an "Analyses" tab (frequency response, speed map, load sweep,
//! damping and comfort; each sub-tab names the timeline its plots are on,
//! picked in the time panel), and a "Tables" tab with the markdown summary.

use super::paths::{self, analysis as an};
use crate::analysis::suite::BUCKLING_MODEL;
use rerun::blueprint::components::PanelState;
use rerun::blueprint::{
    Blueprint, BlueprintPanel, ContainerLike, Grid, Horizontal, SelectionPanel, Spatial3DView,
    Tabs, TextDocumentView, TimePanel, TimeSeriesView, Vertical,
};

/// The 3-D views of the time response, one tab per speed.
fn sim_views(speeds_kmh: &[f64]) -> ContainerLike {
    let views = speeds_kmh.iter().map(|&v| {
        Spatial3DView::new(format!("3-D suspension, {} km/h", v.round()))
            .with_origin(paths::sim_speed(v))
            .into()
    });
    Tabs::new(views).with_name("3-D").into()
}

/// The plots of one speed, stacked.
fn plots(speed_kmh: f64) -> ContainerLike {
    let views = paths::QUANTITIES.iter().map(|(q, title)| {
        TimeSeriesView::new(*title)
            .with_origin(paths::plot(speed_kmh, q))
            .into()
    });
    Vertical::new(views)
        .with_name(format!("Plots, {} km/h", speed_kmh.round()))
        .into()
}

/// The "Time response" tab.
fn time_response(speeds_kmh: &[f64]) -> ContainerLike {
    let plot_tabs = Tabs::new(speeds_kmh.iter().map(|&v| plots(v))).into();
    Horizontal::new([sim_views(speeds_kmh), plot_tabs])
        .with_name("Time response")
        .with_column_shares([0.62, 0.38])
        .into()
}

fn mode_view_title(m: &str) -> String {
    let buckling = if m == BUCKLING_MODEL {
        format!("timeline {}", paths::buckling_timeline(m))
    } else {
        String::new()
    };
    format!("Modes of {m} (press play; {buckling} for the buckling mode)")
}

/// The "Mode shapes" tab: one view per model.
fn mode_views(models: &[&str]) -> ContainerLike {
    let views = models.iter().map(|m| {
        Spatial3DView::new(mode_view_title(m))
            .with_origin(paths::modes_model(m))
            .into()
    });
    Grid::new(views).with_name("Mode shapes").into()
}

/// A time series plot of `origin` titled `title`, its abscissa `x`.
fn plot(title: &str, x: &str, origin: String) -> ContainerLike {
    TimeSeriesView::new(format!("{title} vs {x}"))
        .with_origin(origin)
        .into()
}

/// Frequency response: magnitudes beside phases, one row per channel.
pub fn frequency_response() -> ContainerLike {
    let column = |part: an::Part| {
        let views = an::FRF_CHANNELS.iter().map(move |(key, title)| match part {
            an::Part::Magnitude => plot(title, "f (Hz)", an::frf(key, part)),
            an::Part::Phase => plot(
                &format!(
                    "{} phase arg H (°)",
                    title.split(" |").next().unwrap_or(title)
                ),
                "f (Hz)",
                an::frf(key, part),
            ),
        });
        Vertical::new(views).into()
    };
    Horizontal::new([column(an::Part::Magnitude), column(an::Part::Phase)])
        .with_name(format!(
            "Frequency response (timeline {})",
            an::FREQUENCY_HZ
        ))
        .into()
}

/// Speed map: one plot per amplitude.
pub fn speed_map() -> ContainerLike {
    let views = an::SPEED_QUANTITIES
        .iter()
        .map(|(q, title)| plot(title, "speed (km/h)", an::speed_map(q)));
    Grid::new(views)
        .with_name(format!("Speed map (timeline {})", an::SPEED_KMH))
        .into()
}

/// Load sweep: one plot per followed mode, the buckling mode and the margins.
pub fn load_sweep(models: &[&str]) -> ContainerLike {
    let views = (1..=an::SWEEP_MODES).map(|n| {
        plot(
            &format!("Natural frequency ω{n} (rad/s)"),
            "load factor λ (–) or % of λ_cr",
            an::load_sweep(n),
        )
    });
    let mut side = vec![
        TextDocumentView::new("Buckling margins")
            .with_origin(an::SWEEP_TABLE)
            .into(),
    ];
    if models.contains(&BUCKLING_MODEL) {
        let title = format!(
            "Buckling mode of {BUCKLING_MODEL} (timeline {})",
            paths::buckling_timeline(BUCKLING_MODEL)
        );
        side.insert(
            0,
            Spatial3DView::new(title)
                .with_origin(paths::buckling(BUCKLING_MODEL))
                .into(),
        );
    }
    Horizontal::new([Vertical::new(views).into(), Vertical::new(side).into()])
        .with_name(format!(
            "Load sweep (timeline {} or {})",
            an::LOAD_FACTOR,
            an::LOAD_PERCENT
        ))
        .into()
}

/// Damping curve and ride comfort.
pub fn damping_and_comfort() -> ContainerLike {
    let plots = [
        plot(
            "Rayleigh damping ratio ξ (–)",
            "f (Hz)",
            an::RAYLEIGH.into(),
        ),
        plot(
            "W_k-weighted body acceleration PSD ((m/s²)²/Hz)",
            "f (Hz)",
            an::COMFORT_PSD.into(),
        ),
    ];
    let table = TextDocumentView::new("Ride comfort a_w")
        .with_origin(an::COMFORT_TABLE)
        .into();
    Horizontal::new([Vertical::new(plots).into(), table])
        .with_name(format!(
            "Damping and comfort (timeline {})",
            an::FREQUENCY_HZ
        ))
        .into()
}

/// The "Analyses" tab: one sub-tab per abscissa.
pub fn analyses(models: &[&str]) -> ContainerLike {
    Tabs::new([
        frequency_response(),
        speed_map(),
        load_sweep(models),
        damping_and_comfort(),
    ])
    .with_name("Analyses")
    .into()
}

/// The whole layout for `speeds_kmh` and `models`.
pub fn blueprint(speeds_kmh: &[f64], models: &[&str]) -> Blueprint {
    let table = TextDocumentView::new("Frequencies, loads, scene")
        .with_origin(paths::TABLE)
        .into();
    Blueprint::new(Tabs::new([
        time_response(speeds_kmh),
        mode_views(models),
        analyses(models),
        table,
    ]))
    .with_auto_views(false)
    .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
    .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
    .with_time_panel(
        TimePanel::new()
            .with_timeline(paths::SIM_TIME)
            .with_state(PanelState::Collapsed),
    )
}
