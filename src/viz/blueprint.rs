//! The viewer layout, built in Rust from small functions returning
//! containers: a "Time response" tab with the 3-D view large and the plots
//! beside it (one tab per speed), a "Mode shapes" tab with one 3-D view per
//! model, and a "Tables" tab with the markdown summary.

use super::paths;
use rerun::blueprint::components::PanelState;
use rerun::blueprint::{Blueprint, BlueprintPanel, SelectionPanel, ContainerLike, Grid, Horizontal, Spatial3DView, Tabs, TextDocumentView, TimePanel, TimeSeriesView, Vertical};

/// The 3-D views of the time response, one tab per speed.
fn sim_views(speeds_kmh: &[f64]) -> ContainerLike {
    let views = speeds_kmh.iter().map(|&v| Spatial3DView::new(format!("3-D suspension, {} km/h", v.round())).with_origin(paths::sim_speed(v)).into());
    Tabs::new(views).with_name("3-D").into()
}

/// The plots of one speed, stacked.
fn plots(speed_kmh: f64) -> ContainerLike {
    let views = paths::QUANTITIES.iter().map(|(q, title)| TimeSeriesView::new(*title).with_origin(paths::plot(speed_kmh, q)).into());
    Vertical::new(views).with_name(format!("Plots, {} km/h", speed_kmh.round())).into()
}

/// The "Time response" tab.
fn time_response(speeds_kmh: &[f64]) -> ContainerLike {
    let plot_tabs = Tabs::new(speeds_kmh.iter().map(|&v| plots(v))).into();
    Horizontal::new([sim_views(speeds_kmh), plot_tabs]).with_name("Time response").with_column_shares([0.62, 0.38]).into()
}

/// The "Mode shapes" tab: one view per model.
fn mode_views(models: &[&str]) -> ContainerLike {
    let views = models.iter().map(|m| Spatial3DView::new(format!("Modes of {m} (pick a mode_{m}_<n> timeline)")).with_origin(paths::modes_model(m)).into());
    Grid::new(views).with_name("Mode shapes").into()
}

/// The whole layout for `speeds_kmh` and `models`.
pub fn blueprint(speeds_kmh: &[f64], models: &[&str]) -> Blueprint {
    let table = TextDocumentView::new("Frequencies, loads, scene").with_origin(paths::TABLE).into();
    Blueprint::new(Tabs::new([time_response(speeds_kmh), mode_views(models), table]))
        .with_auto_views(false)
        .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
        .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
        .with_time_panel(TimePanel::new().with_timeline(paths::SIM_TIME).with_state(PanelState::Collapsed))
}
