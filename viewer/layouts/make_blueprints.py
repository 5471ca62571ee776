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


def valve():
    return model_layout("/valve", ((-95, 75), (-65, 45)), [
        ts("current [mA]", ["/valve/torque_motor/i_diff", "/valve/torque_motor/i_eff"], -22, 22),
        ts("flapper x [um]", ["/valve/flapper/x"], -20, 20),
        ts("spool y [um]", ["/valve/spool/y"], -260, 260),
        ts("nozzle back pressures [kgf/cm2]", ["/valve/nozzle/p_left", "/valve/nozzle/p_right"], 0, 75),
        ts("port flows [L/min]", ["/valve/ports/Q_A", "/valve/ports/Q_B", "/valve/ports/Q_S"], -12, 12),
        ts("pole forces [kgf]", ["/valve/torque_motor/F1", "/valve/torque_motor/F2", "/valve/torque_motor/F_net"]),
        ts("spool friction [kgf]", ["/valve/spool/F_friction"]),
        ts("solver", ["/solver/**"]),
    ])


def guide():
    return model_layout("/guide", ((-125, 160), (-70, 20)), [
        ts("table h, straightness error, guide surface [um]",
           ["/guide/table/h", "/guide/table/straightness_error", "/guide/reference/z", "/guide/guide/w_surface"]),
        ts("film H [um]", ["/guide/film/H"], 0, 200),
        ts("spool y [um]", ["/guide/spool/y"]),
        ts("pressures [kgf/cm2]", ["/guide/detector/P2", "/guide/detector/P2b", "/guide/pocket/P", "/guide/supply/p_S"], 0, 6),
        ts("flows [L/min]", ["/guide/port/Q3", "/guide/film/Q4", "/guide/supply/Q"]),
        ts("loads [kgf]", ["/guide/table/F_ext", "/guide/film/F"]),
        ts("solver", ["/solver/**"]),
    ])


def axis():
    return model_layout("/axis", ((-165, 165), (-72, 32)), [
        ts("position [mm]", ["/axis/table/x", "/axis/profile/x_ref"]),
        ts("following error [um]", ["/axis/controller/following_error"]),
        ts("velocity [mm/s]", ["/axis/table/v", "/axis/profile/v_ref"]),
        ts("valve current [mA]", ["/axis/controller/i_cmd"], -22, 22),
        ts("chamber pressures [kgf/cm2]", ["/axis/cylinder/p_A", "/axis/cylinder/p_B"], -2, 75),
        ts("valve flows [L/min]", ["/axis/cylinder/Q_A", "/axis/cylinder/Q_B"]),
        ts("forces [kgf]", ["/axis/table/F_cut_total", "/axis/table/F_friction", "/axis/cylinder/F_stop"]),
        ts("guide load [kgf]", ["/axis/guide/F_normal"]),
    ])


if __name__ == "__main__":
    for app, bp in [("ServoValve", valve()), ("HydrostaticGuide", guide()), ("FeedAxis", axis())]:
        path = HERE / f"{app}.rbl"
        bp.save(app, str(path))
        print("wrote", path)
