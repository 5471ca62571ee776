"""Model Exchange: the same FMUs integrated by fmpy's CVode (BDF, its own
error control) reproduce the co-simulation results of the FMU's internal
RODAS4 — so the exposed state vector, derivatives, time events and
outputs are the ones co-simulation integrates.

Tolerances: the co-simulation runs at the FMUs' rel_tol = 1e-6 (1 ms
communication steps), CVode at relative_tolerance = 1e-8. Measured
differences, as a fraction of each signal's range over the run: valve
≤ 1.5e-6, guide ≤ 4.5e-7, axis ≤ 2.1e-6, the valve under 3 mA / 100 Hz
dither (200 stick/slip switches per second, each an event for CVode and a
located switch for RODAS4) ≤ 6.3e-6; the test allows 2e-5, far below what a
wrong derivative, a missed time or state event or a held input would give
(≥ 1e-2). Samples within 1.5 ms of an input step are left out: there
co-simulation holds the input over a communication step while ME sees it at
the event. (Under dither the nozzle back pressure, which jumps with the
spool's acceleration at each switch, differs by up to 5e-5 of its range: it
is not compared.)"""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import FMU_DIR

REL = 2e-5


def _step(name, t_step, before, after, stop):
    return np.array([(0.0, before), (t_step, before), (t_step, after), (stop, after)],
                    dtype=[("time", np.float64), (name, np.float64)])


CASES = {
    # valve: 0 → 10 mA current step at 0.1 s, 70 kgf/cm² supply, no load
    "valve-step": ("ServoValve", 0.3, _step("i_diff", 0.1, 0.0, 10e-3, 0.3), {}, 0.1,
                   ["y_spool", "Q_A", "x_flapper", "p_nozzle_left"]),
    # the same step with 3 mA / 100 Hz dither: stick/slip events
    "valve-dither": ("ServoValve", 0.3, _step("i_diff", 0.1, 0.0, 10e-3, 0.3), {"dither_amplitude": 3e-3}, 0.1,
                     ["y_spool", "Q_A", "x_flapper"]),
    # guide: +50 N (≈ 10 % of the table load) at 0.1 s, closed loop
    "guide-load-step": ("HydrostaticGuide", 0.5, _step("F_ext", 0.1, 0.0, 50.0, 0.5), {}, 0.1,
                        ["h_table", "H_film", "y_spool", "P_pocket"]),
    # axis: a move under constant valve flows, with the built-in 500 N cut
    # switching on at 0.2505 s (a time event inside a communication step)
    "axis-move-cut": ("FeedAxis", 0.5, None,
                      {"Q_A": 2e-5, "Q_B": -2e-5, "F_cut_step": 500.0, "t_cut_step": 0.2505}, None,
                      ["x_table", "v_table", "p_A", "p_B"]),
}


@pytest.mark.parametrize("model", ["ServoValve", "HydrostaticGuide", "FeedAxis"])
def test_the_fmu_declares_model_exchange_and_validates(model):
    path = FMU_DIR / f"{model}.fmu"
    assert validate_fmu(str(path)) == []
    md = read_model_description(str(path))
    assert md.modelExchange is not None and md.coSimulation is not None
    states = [v for v in md.modelVariables if v.name.startswith("state.")]
    ders = [v for v in md.modelVariables if v.derivative is not None]
    assert len(states) == len(ders) == len(md.derivatives) > 0
    assert {d.derivative.name for d in ders} == {s.name for s in states}


@pytest.mark.parametrize("case", sorted(CASES))
def test_cvode_on_model_exchange_reproduces_co_simulation(case):
    model, stop, inp, start, t_event, outputs = CASES[case]
    fmu = str(FMU_DIR / f"{model}.fmu")
    kw = dict(stop_time=stop, output_interval=1e-3, input=inp, start_values=start)
    cs = simulate_fmu(fmu, fmi_type="CoSimulation", step_size=1e-3, **kw)
    me = simulate_fmu(fmu, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8, **kw)
    t = cs["time"]
    keep = np.ones_like(t, bool) if t_event is None else np.abs(t - t_event) > 1.5e-3
    for name in outputs:
        span = np.ptp(cs[name])
        assert span > 0, f"{case}: {name} does not move: the experiment shows nothing"
        got = np.interp(t[keep], me["time"], me[name])
        err = np.max(np.abs(got - cs[name][keep])) / span
        assert err < REL, f"{case}: {name} differs by {err:.2e} of its range"


def test_a_model_exchange_run_records_like_co_simulation(tmp_path):
    """The Rerun layer records an ME instance too: a row per completed
    integrator step, and the recording is valid."""
    from recording_util import read, series, verify

    rrd = tmp_path / "me.rrd"
    model, stop, inp, start, _, _ = CASES["valve-step"]
    simulate_fmu(str(FMU_DIR / f"{model}.fmu"), fmi_type="ModelExchange", solver="CVode",
                 relative_tolerance=1e-8, stop_time=stop, output_interval=1e-3, input=inp,
                 start_values={**start, "rerun_recording": str(rrd)})
    rc, out = verify(rrd)
    assert rc == 0, out
    t, y = series(read(rrd), "/valve/spool/y")
    assert len(t) > 20 and t[-1] == pytest.approx(stop, abs=2e-3)
    assert max(y) > 5e-5, "the 10 mA step opens the spool in the recording too"
