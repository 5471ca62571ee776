"""FMI 3.0 archives (target/fmu/fmi3/<Model>.fmu): the same binary and
models as FMI 2.0, through the fmi3 functions.

* validate_fmu = [] for each archive;
* Co-Simulation through fmpy's FMI 3.0 host gives bit for bit the FMI 2.0
  co-simulation numbers (the same solver on the same state);
* Model Exchange (CVode) reproduces FMI 2.0 co-simulation within the
  tolerance of test_model_exchange.py;
* the cbindgen header compiles with the official fmi3Functions.h and every
  fmi3…TYPE of the official header is assigned its export (a drifted
  prototype does not compile);
* a call in the wrong state is refused with the reason through
  fmi3LogMessageCallback, and the instance stays usable.
"""

import os
import pathlib
import re
import shutil
import subprocess

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from conftest import FMU_DIR
from test_model_exchange import CASES, REL

FMI3_DIR = FMU_DIR / "fmi3"
MODELS = ["ServoValve", "HydrostaticGuide", "FeedAxis"]


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_archive_validates(model):
    path = FMI3_DIR / f"{model}.fmu"
    assert validate_fmu(str(path)) == []
    md = read_model_description(str(path))
    assert md.fmiVersion == "3.0"
    assert md.coSimulation is not None and md.modelExchange is not None


@pytest.mark.parametrize("case", sorted(CASES))
def test_fmi3_co_simulation_is_fmi2_co_simulation_bit_for_bit(case):
    model, stop, inp, start, _, outputs = CASES[case]
    kw = dict(fmi_type="CoSimulation", stop_time=stop, step_size=1e-3, output_interval=1e-3,
              input=inp, start_values=start, output=outputs)
    two = simulate_fmu(str(FMU_DIR / f"{model}.fmu"), **kw)
    three = simulate_fmu(str(FMI3_DIR / f"{model}.fmu"), **kw)
    assert len(two) == len(three)
    for name in outputs:
        assert np.ptp(two[name]) > 0, name
        assert np.array_equal(two[name], three[name]), f"{case}: {name}"


@pytest.mark.parametrize("case", sorted(CASES))
def test_fmi3_model_exchange_reproduces_co_simulation(case):
    model, stop, inp, start, t_event, outputs = CASES[case]
    kw = dict(stop_time=stop, output_interval=1e-3, input=inp, start_values=start)
    cs = simulate_fmu(str(FMU_DIR / f"{model}.fmu"), fmi_type="CoSimulation", step_size=1e-3, **kw)
    me = simulate_fmu(str(FMI3_DIR / f"{model}.fmu"), fmi_type="ModelExchange", solver="CVode",
                      relative_tolerance=1e-8, **kw)
    t = cs["time"]
    keep = np.ones_like(t, bool) if t_event is None else np.abs(t - t_event) > 1.5e-3
    for name in outputs:
        got = np.interp(t[keep], me["time"], me[name])
        err = np.max(np.abs(got - cs[name][keep])) / np.ptp(cs[name])
        assert err < REL, f"{case}: {name} differs by {err:.2e} of its range"


def _official_types():
    import fmpy

    d = pathlib.Path(os.path.dirname(fmpy.__file__)) / "c-code"
    names = sorted(set(re.findall(r"typedef\s+[\w\s\*]+?\s(fmi3\w+)TYPE\s*\(", (d / "fmi3FunctionTypes.h").read_text())))
    return d, names


def _typecheck(header_dir, tmp_path, extra=""):
    d, names = _official_types()
    body = "\n".join(f"    {n}TYPE *p_{n} = {n};\n    (void)p_{n};" for n in names)
    src = tmp_path / "tc3.c"
    src.write_text(f'#include "hydroservo_fmi3.h"\nvoid tc(void);\nvoid tc(void)\n{{\n{body}\n{extra}}}\n')
    gcc = shutil.which("gcc")
    assert gcc, "gcc not found"
    return subprocess.run([gcc, "-std=c11", "-Wall", "-Wextra", "-pedantic", "-Werror", f"-I{header_dir}",
                           f"-I{d}", "-c", str(src), "-o", str(tmp_path / "tc3.o")],
                          capture_output=True, text=True, timeout=120), names


def test_fmi3_header_matches_every_official_function_type(tmp_path):
    r, names = _typecheck(FMU_DIR / "include", tmp_path)
    assert len(names) >= 70, names
    assert r.returncode == 0, r.stderr


def test_fmi3_typecheck_can_fail(tmp_path):
    text = (FMU_DIR / "include" / "hydroservo_fmi3.h").read_text()
    drifted, n = re.subn(r"(fmi3Status fmi3DoStep\(fmi3Instance instance,\s+)fmi3Float64", r"\1fmi3Float32", text)
    assert n == 1, "could not find the fmi3DoStep prototype"
    d = tmp_path / "drifted"
    d.mkdir()
    (d / "hydroservo_fmi3.h").write_text(drifted)
    r, _ = _typecheck(d, tmp_path)
    assert r.returncode != 0, "a drifted fmi3DoStep prototype compiled"


def test_fmi3_refuses_a_call_in_the_wrong_state_with_the_reason(tmp_path):
    path = FMI3_DIR / "ServoValve.fmu"
    md = read_model_description(str(path))
    unzipped = extract(str(path), str(tmp_path / "sv3"))
    messages = []

    def log(env, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    s = FMU3Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="fmi3")
    s.instantiate(logMessage=log)
    with pytest.raises(Exception):
        s.doStep(0.0, 1e-3)  # before initialisation
    assert any(st == 3 and "fmi3DoStep is not allowed in state instantiated" in m for st, _, m in messages), messages
    # FMI 3.0 §2.3.1: after an fmi3Error the instance is Terminated (unlike
    # FMI 2.0, where a refused call that changed nothing leaves it usable)
    with pytest.raises(Exception):
        s.enterInitializationMode(startTime=0.0)
    assert any("fmi3EnterInitializationMode is not allowed in state terminated" in m for _, _, m in messages)
    # fmi3Reset brings it back to Instantiated, where the getters read start values
    s.reset()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    assert s.getFloat64([vr["dither_frequency"]]) == [100.0]
    # a type the model has no variables of: refused by name
    with pytest.raises(Exception):
        s.getInt32([vr["i_diff"]])
    assert any("fmi3GetInt32" in m and "has no Int32 variables" in m for _, _, m in messages), messages
    s.reset()
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    s.setFloat64([vr["i_diff"]], [10e-3])
    for k in range(50):
        s.doStep(k * 1e-3, 1e-3)
    (t,) = s.getFloat64([vr["time"]])
    (y,) = s.getFloat64([vr["y_spool"]])
    assert t == pytest.approx(0.05) and y > 1e-5
    s.terminate()
    s.freeInstance()


def _slave(tmp_path, early):
    path = FMI3_DIR / "ServoValve.fmu"
    md = read_model_description(str(path))
    unzipped = extract(str(path), str(tmp_path / f"sv3_{early}"))
    s = FMU3Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=f"early{early}")
    s.instantiate(earlyReturnAllowed=early)
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s.setFloat64([vr["i_diff"]], [50e-3])  # the coil rating: the spool runs onto its stop
    return s, vr


def test_early_return_ends_the_step_where_the_spool_reaches_its_stop(tmp_path):
    s, vr = _slave(tmp_path, True)
    _, _, early, t_event = s.doStep(0.0, 0.05)
    assert early and 0.0 < t_event < 0.05, (early, t_event)
    (y, stop, z, t) = s.getFloat64([vr["y_spool"], vr["spool_stop"], vr["event_indicator[1]"], vr["time"]])
    assert t == t_event
    assert y == pytest.approx(stop, abs=1e-9), "the step ends where y reaches the stop (to 1 nm)"
    assert -1e-9 < z <= 0.0
    # the host continues from the event to its communication point (the
    # spool settles on the stop: at most a few more early returns)
    t, returns = t_event, 0
    while t < 0.05 - 1e-12:
        _, _, e, t = s.doStep(t, 0.05 - t)
        returns += e
    assert t == pytest.approx(0.05) and returns <= 3
    s.terminate()
    s.freeInstance()
    # without earlyReturnAllowed the same step runs to its end
    s, vr = _slave(tmp_path, False)
    _, _, early, t_end = s.doStep(0.0, 0.05)
    assert not early and t_end == pytest.approx(0.05)
    s.terminate()
    s.freeInstance()


def _cs3(tmp_path, model, name, **flags):
    path = FMI3_DIR / f"{model}.fmu"
    md = read_model_description(str(path))
    unzipped = extract(str(path), str(tmp_path / name))
    s = FMU3Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    s.instantiate(**flags)
    return s, {v.name: v.valueReference for v in md.modelVariables}


def _update_and_step(s):
    """Event Mode → fmi3UpdateDiscreteStates until settled → Step Mode; the next time event."""
    need, terminate, _, changed, defined, t_next = s.updateDiscreteStates()
    assert not need and not terminate and not changed, "no discrete states: one update settles"
    s.enterStepMode()
    return t_next if defined else None


def test_event_mode_in_co_simulation(tmp_path):
    from fmpy.fmi1 import FMICallException

    s, vr = _cs3(tmp_path, "ServoValve", "ev", eventModeUsed=True, earlyReturnAllowed=True)
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    # with eventModeUsed the FMU starts in Event Mode: no step before
    # fmi3EnterStepMode (the fmi3Error leaves it Terminated, FMI 3.0 §2.3.1:
    # the host goes back to the state it saved)
    saved = s.getFMUState()
    with pytest.raises(FMICallException):
        s.doStep(0.0, 1e-3)
    with pytest.raises(FMICallException):
        s.enterStepMode()  # Terminated now
    s.setFMUState(saved)
    assert _update_and_step(s) is None
    s.setFloat64([vr["i_diff"]], [50e-3])
    event, _, early, t_event = s.doStep(0.0, 0.05)
    assert event and early and 0.0 < t_event < 0.05
    (y, stop) = s.getFloat64([vr["y_spool"], vr["spool_stop"]])
    assert y == pytest.approx(stop, abs=1e-9)
    # a step in Event Mode is refused; the host updates and returns to Step Mode
    s.enterEventMode()
    s.freeFMUState(saved)
    saved = s.getFMUState()
    with pytest.raises(FMICallException):
        s.doStep(t_event, 1e-3)
    s.setFMUState(saved)
    s.freeFMUState(saved)
    s.setFloat64([vr["i_diff"]], [50e-3])  # inputs may be set in Event Mode
    _update_and_step(s)
    # a step without a crossing asks for no event handling
    event, _, early, t = s.doStep(t_event, 1e-3)
    assert not early and t == pytest.approx(t_event + 1e-3)
    assert not event
    s.terminate()
    s.freeInstance()
    # without eventModeUsed: no Event Mode in co-simulation, and never asked for
    s, vr = _cs3(tmp_path, "ServoValve", "noev", earlyReturnAllowed=True)
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    s.setFloat64([vr["i_diff"]], [50e-3])
    event, _, early, _ = s.doStep(0.0, 0.05)
    assert early and not event
    saved = s.getFMUState()
    with pytest.raises(FMICallException):
        s.enterEventMode()
    s.setFMUState(saved)
    with pytest.raises(FMICallException):
        s.enterStepMode()
    s.setFMUState(saved)
    s.freeFMUState(saved)
    s.terminate()
    s.freeInstance()


def test_time_event_ends_the_step_exactly_and_asks_for_event_mode(tmp_path):
    # the axis's built-in cut at t_cut_step inside a 10 ms step
    t_cut = 0.2505
    s, vr = _cs3(tmp_path, "FeedAxis", "cut", eventModeUsed=True, earlyReturnAllowed=True)
    s.setFloat64([vr["F_cut_step"], vr["t_cut_step"]], [500.0, t_cut])
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    assert _update_and_step(s) == t_cut, "the time event is announced in Event Mode"
    t = 0.0
    while t < 0.25 - 1e-12:
        event, _, early, t = s.doStep(t, 0.01)
        assert not event and not early
    event, _, early, t = s.doStep(t, 0.01)
    assert event and early and t == pytest.approx(t_cut, abs=1e-12)
    (f_before,) = s.getFloat64([vr["F_cut_total"]])
    s.enterEventMode()
    assert _update_and_step(s) is None, "no time event after the cut"
    event, _, early, t2 = s.doStep(t, 0.26 - t)
    (f_after,) = s.getFloat64([vr["F_cut_total"]])
    assert not early and t2 == pytest.approx(0.26)
    assert f_after == pytest.approx(500.0) and f_before in (0.0, 500.0)
    s.terminate()
    s.freeInstance()


def _logged_valve(tmp_path, cls, name):
    """An instantiated FMI 3.0 ServoValve (FMU3Slave or FMU3Model) whose log
    messages are collected as (status, text): (instance, md, messages)."""
    path = FMI3_DIR / "ServoValve.fmu"
    md = read_model_description(str(path))
    unzipped = extract(str(path), str(tmp_path / name))
    messages = []

    def log(env, status, category, message):
        messages.append((status, message.decode()))

    ident = (md.coSimulation if cls is FMU3Slave else md.modelExchange).modelIdentifier
    inst = cls(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=ident, instanceName=name)
    inst.instantiate(logMessage=log)
    # the callback must live as long as the instance
    inst._hydroservo_log = log
    return inst, md, messages


def test_fmi3_bad_calls_are_refused_with_the_reason_and_change_nothing(tmp_path):
    """NULL, NaN, a fixed parameter after initialisation, a corrupt
    serialized state, a derivative of a non-output — each fmi3Error with the
    reason through fmi3LogMessageCallback and nothing changed; unlike FMI 2.0
    the instance is then Terminated (FMI 3.0 §2.3.1): no step, but getters,
    and fmi3SetFMUState back to a saved state, from which it goes on."""
    import ctypes

    from fmpy.fmi1 import FMICallException

    s, md, messages = _logged_valve(tmp_path, FMU3Slave, "bad3")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    s.setFloat64([vr["i_diff"]], [5e-3])
    s.doStep(0.0, 1e-3)
    before = s.getFloat64([vr["i_diff"], vr["rel_tol"], vr["y_spool"]])
    state = s.getFMUState()

    def refused(call, *needles):
        n = len(messages)
        with pytest.raises(FMICallException):
            call()
        new = [m for st, m in messages[n:] if st == 3]
        assert new and all(x in new[-1] for x in needles), (needles, messages[n:])
        assert s.getFloat64([vr["i_diff"], vr["rel_tol"], vr["y_spool"]]) == before, "a refused call changes nothing"
        with pytest.raises(FMICallException):
            s.doStep(1e-3, 1e-3)  # Terminated after the fmi3Error
        s.setFMUState(state)

    one = (ctypes.c_uint * 1)(vr["i_diff"])
    refused(lambda: s.fmi3GetFloat64(s.component, one, 1, None, 1), "NULL")
    refused(lambda: s.setFloat64([vr["i_diff"]], [float("nan")]), "i_diff")
    refused(lambda: s.setFloat64([vr["rel_tol"]], [1e-8]), "rel_tol")
    refused(lambda: s.deserializeFMUState(b"\x00garbage" * 8), "fmi3DeserializeFMUState")
    refused(lambda: s.getDirectionalDerivative([vr["i_diff"]], [vr["i_diff"]], [1.0]),
            "fmi3GetDirectionalDerivative", "neither")
    assert s.getFloat64([vr["i_diff"], vr["rel_tol"], vr["y_spool"]]) == before, "a refused call changes nothing"
    # and the instance goes on: a step, then back to the saved state, bit for bit
    s.doStep(1e-3, 1e-3)
    s.setFMUState(state)
    assert s.getFloat64([vr["i_diff"], vr["rel_tol"], vr["y_spool"]]) == before
    s.freeFMUState(state)
    s.terminate()
    s.freeInstance()


def test_set_time_before_the_start_time_is_refused(tmp_path):
    """FMI 3.0 §3.2.1: time must be >= startTime; fmi3SetTime(-1) after a
    start at 0 is an fmi3Error with the reason (and, as every fmi3Error,
    leaves the instance Terminated)."""
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi3 import FMU3Model

    m, _, messages = _logged_valve(tmp_path, FMU3Model, "t3")
    m.enterInitializationMode(startTime=0.0)
    m.exitInitializationMode()
    m.enterContinuousTimeMode()
    m.setTime(0.5)
    with pytest.raises(FMICallException):
        m.setTime(-1.0)
    assert any(st == 3 and "fmi3SetTime" in msg and "before the start time" in msg for st, msg in messages), messages
    with pytest.raises(FMICallException):
        m.setTime(0.6)  # Terminated
    m.freeInstance()


def test_fmi2_and_fmi3_record_the_same_run_alike(tmp_path):
    """The recording filter follows each FMI 3.0 function's FMI 2.0 row: the
    getters and steps are not text rows, fmi3SetFloat64 names what it set.
    Measured: the same valve run recorded 302.6 kB in both (the FMI 3.0 one
    was 7.1 % larger when fmi3Get*/fmi3DoStep were recorded as calls)."""
    sizes = {}
    step = np.array([(0.0, 0.0), (0.1, 0.0), (0.1, 0.010)], dtype=[("time", float), ("i_diff", float)])
    for version, path in ((2, FMI3_DIR.parent / "ServoValve.fmu"), (3, FMI3_DIR / "ServoValve.fmu")):
        out = tmp_path / f"valve{version}.rrd"
        simulate_fmu(str(path), fmi_type="CoSimulation", stop_time=0.5, step_size=1e-3, input=step,
                     start_values={"rerun_recording": str(out)}, output=["y_spool"])
        sizes[version] = out.stat().st_size
    assert abs(sizes[3] - sizes[2]) < 0.01 * sizes[2], sizes
