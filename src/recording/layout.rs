//! The default Rerun blueprint an FMU sends with its recording: the schematic,
//! time series grouped by subsystem and unit, the FMI call log, the events
//! and the solver panel, with the time panel on `sim_time`.

use super::buffer::Series;
use rerun::blueprint::components::PanelState;
use rerun::blueprint::{
    Blueprint, BlueprintPanel, ContainerLike, Grid, Horizontal, SelectionPanel, Spatial2DView,
    Tabs, TextDocumentView, TextLogView, TimePanel, TimeSeriesView, Vertical,
};

/// Group series by subsystem (second path segment) and unit (from the label).
pub fn groups(series: &[(u32, f64, Series)]) -> Vec<(String, Vec<String>)> {
    let mut out: Vec<(String, Vec<String>)> = Vec::new();
    for (_, _, s) in series {
        let sub = s
            .entity
            .split('/')
            .nth(2)
            .unwrap_or("model")
            .replace('_', " ");
        let unit = s
            .label
            .rsplit_once('[')
            .map(|(_, u)| u.trim_end_matches(']').to_string())
            .unwrap_or_default();
        let key = format!("{sub} [{unit}]");
        match out.iter_mut().find(|(k, _)| *k == key) {
            Some((_, v)) => v.push(s.entity.clone()),
            None => out.push((key, vec![s.entity.clone()])),
        }
    }
    out
}

/// The blueprint for a model whose entities live under `root` (e.g. `/valve`).
pub fn blueprint(root: &str, series: &[(u32, f64, Series)]) -> Blueprint {
    let mut plots: Vec<ContainerLike> = groups(series)
        .into_iter()
        .map(|(name, entities)| TimeSeriesView::new(name).with_contents(entities).into())
        .collect();
    plots.push(TimeSeriesView::new("solver").with_origin("/solver").into());
    let left = Vertical::new([
        Spatial2DView::new("schematic")
            .with_origin(format!("{root}/schematic"))
            .into(),
        Tabs::new([
            TextLogView::new("FMI calls")
                .with_origin("/fmi/calls")
                .into(),
            TextLogView::new("events").with_origin("/events").into(),
            TextDocumentView::new("legend")
                .with_origin(format!("{root}/schematic/legend"))
                .into(),
        ])
        .into(),
    ])
    .with_row_shares(vec![3.0, 2.0]);
    let cols = if plots.len() > 6 { 3 } else { 2 };
    Blueprint::new(
        Horizontal::new([left.into(), Grid::new(plots).with_grid_columns(cols).into()])
            .with_column_shares(vec![2.0, 3.0]),
    )
    .with_time_panel(TimePanel::new().with_timeline("sim_time"))
    .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
    .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
}
