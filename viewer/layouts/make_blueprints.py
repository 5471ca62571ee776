"""Write the viewer's .rbl layouts with the view properties the Rust blueprint
API cannot set (axis ranges, 2D visual bounds).

    .venv/bin/python viewer/layouts/make_blueprints.py

Open a recording with one: `rerun valve-step.rrd viewer/layouts/ServoValve.rbl`
(the application id, i.e. the model name, must match).
"""

import pathlib

import rerun.blueprint as rrb

HERE = pathlib.Path(__file__).resolve().parent


def ts(name, contents, lo=None, hi=None):
    axis = rrb.ScalarAxis(range=(lo, hi)) if lo is not None else None
    return rrb.TimeSeriesView(name=name, contents=contents, axis_y=axis)


def model_layout(root, bounds, panels):
    """The layout every model shares: its schematic (2D view with `bounds` =
    (x_range, y_range) in mm) over FMI calls, events and the legend, beside
    a two-column grid of time series `panels`."""
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.Spatial2DView(name="schematic", origin=f"{root}/schematic",
                                  visual_bounds=rrb.VisualBounds2D(x_range=bounds[0], y_range=bounds[1])),
                rrb.Tabs(rrb.TextLogView(name="FMI calls", origin="/fmi/calls"),
                         rrb.TextLogView(name="events", origin="/events"),
                         rrb.TextDocumentView(name="legend", origin=f"{root}/schematic/legend")),
                row_shares=[3, 2]),
            rrb.Grid(*panels, grid_columns=2),
            column_shares=[2, 3]),
        rrb.TimePanel(timeline="sim_time", play_state="paused"),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
    )


# Each model's schematic root, its 2D bounds and its plot panels
# (title, entity paths, y range). Every path here is checked against a real
# recording of the model by tests/python/test_layouts.py: a renamed
# variable or entity fails that test instead of leaving a plot empty.
LAYOUTS = {
    "ServoValve": ("/valve", ((-95, 75), (-65, 45)), [
        ("current [mA]", ["/valve/torque_motor/i_diff", "/valve/torque_motor/i_eff"], -22, 22),
        ("flapper x [um]", ["/valve/flapper/x"], -20, 20),
        ("spool y [um]", ["/valve/spool/y"], -260, 260),
        ("nozzle back pressures [kgf/cm2]", ["/valve/nozzle/p_left", "/valve/nozzle/p_right"], 0, 75),
        ("port flows [L/min]", ["/valve/ports/Q_A", "/valve/ports/Q_B", "/valve/ports/Q_S"], -12, 12),
        ("pole forces [kgf]", ["/valve/torque_motor/F1", "/valve/torque_motor/F2", "/valve/torque_motor/F_net"], None, None),
        ("spool friction [kgf]", ["/valve/spool/F_friction"], None, None),
        ("solver", ["/solver/**"], None, None),
    ]),
    "HydrostaticGuide": ("/guide", ((-125, 160), (-70, 20)), [
        ("table h, straightness error, guide surface [um]",
         ["/guide/table/h", "/guide/table/straightness_error", "/guide/reference/z", "/guide/guide/w_surface"], None, None),
        ("film H [um]", ["/guide/film/H"], 0, 200),
        ("spool y [um]", ["/guide/spool/y"], None, None),
        ("pressures [kgf/cm2]", ["/guide/detector/P2", "/guide/detector/P2b", "/guide/pocket/P", "/guide/supply/p_S"], 0, 6),
        ("flows [L/min]", ["/guide/port/Q3", "/guide/film/Q4", "/guide/supply/Q"], None, None),
        ("loads [kgf]", ["/guide/table/F_ext", "/guide/film/F"], None, None),
        ("solver", ["/solver/**"], None, None),
    ]),
    "FeedAxis": ("/axis", ((-165, 165), (-72, 32)), [
        ("position [mm]", ["/axis/table/x", "/axis/profile/x_ref"], None, None),
        ("following error [um]", ["/axis/controller/following_error"], None, None),
        ("velocity [mm/s]", ["/axis/table/v", "/axis/profile/v_ref"], None, None),
        ("valve current [mA]", ["/axis/controller/i_cmd"], -22, 22),
        ("chamber pressures [kgf/cm2]", ["/axis/cylinder/p_A", "/axis/cylinder/p_B"], -2, 75),
        ("valve flows [L/min]", ["/axis/cylinder/Q_A", "/axis/cylinder/Q_B"], None, None),
        ("forces [kgf]", ["/axis/table/F_cut_total", "/axis/table/F_friction", "/axis/cylinder/F_stop"], None, None),
        ("guide load [kgf]", ["/axis/guide/F_normal"], None, None),
    ]),
}


def layout(model):
    root, bounds, panels = LAYOUTS[model]
    return model_layout(root, bounds, [ts(title, contents, lo, hi) for title, contents, lo, hi in panels])


if __name__ == "__main__":
    for app in LAYOUTS:
        path = HERE / f"{app}.rbl"
        layout(app).save(app, str(path))
        print("wrote", path)
