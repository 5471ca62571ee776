"""The Rerun logging layer inside the FMUs, through fmpy: what is recorded,
on which timeline, that it matches what the host received, and that every
failure is harmless."""

import os
import time

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

from conftest import fmu_file
from recording_util import display_factors, entities, read, series, verify

pytest.importorskip("rerun")

STEP = np.array([(0.0, 0.0, 70 * 98066.5, 0.0, 35 * 98066.5, 35 * 98066.5),
                 (0.05, 0.0, 70 * 98066.5, 0.0, 35 * 98066.5, 35 * 98066.5),
                 (0.05, 0.01, 70 * 98066.5, 0.0, 35 * 98066.5, 35 * 98066.5)],
                dtype=[("time", float), ("i_diff", float), ("p_S", float), ("p_T", float), ("p_A", float), ("p_B", float)])
OUTS = ["x_flapper", "y_spool", "Q_A", "Q_B", "p_nozzle_left", "p_nozzle_right", "F_magnetic"]


def run(path, recording="", n=150, h=1e-3, extra=None):
    start = {"rerun_recording": recording}
    start.update(extra or {})
    return simulate_fmu(str(path), fmi_type="CoSimulation", stop_time=n * h, step_size=h,
                        output_interval=h, input=STEP, output=OUTS, start_values=start)


@pytest.fixture(scope="module")
def valve():
    return fmu_file("ServoValve")


@pytest.fixture(scope="module")
def md(valve):
    return read_model_description(str(valve))


def test_recording_holds_every_series_one_row_per_step_equal_to_the_host_values(valve, md, tmp_path):
    rrd = tmp_path / "valve.rrd"
    res = run(valve, str(rrd))
    df = read(rrd)
    ents = entities(df)
    table = {v.name: v for v in md.modelVariables}
    # entity paths come from the variable table: every input and output is there
    expected = {"/valve/torque_motor/i_diff", "/valve/flapper/x", "/valve/spool/y", "/valve/nozzle/p_left",
                "/valve/ports/Q_A", "/fmi/calls", "/solver/h_last", "/solver/rhs_evals", "/valve/schematic/parts"}
    assert expected <= set(ents), sorted(expected - set(ents))
    factors = display_factors(md)
    for name in OUTS:
        entity = {"x_flapper": "/valve/flapper/x", "y_spool": "/valve/spool/y", "Q_A": "/valve/ports/Q_A",
                  "Q_B": "/valve/ports/Q_B", "p_nozzle_left": "/valve/nozzle/p_left",
                  "p_nozzle_right": "/valve/nozzle/p_right", "F_magnetic": "/valve/torque_motor/F_net"}[name]
        t, v = series(df, entity)
        # one row per communication point (the initial one included), on sim_time
        assert len(t) == 151, (name, len(t))
        assert np.allclose(t, np.arange(0, 151) * 1e-3, atol=1e-9)
        # the values equal what fmpy received, in the declared display unit
        got = np.interp(t, res["time"], res[name]) * factors[name]
        assert np.allclose(v, got, rtol=1e-6, atol=1e-9 * max(1.0, np.abs(got).max())), name
        # the series is named with the display unit its values are in
        shown = table[name].displayUnit or table[name].unit
        assert df[f"{entity}:SeriesLines:names"].dropna().iloc[0][0] == f"{name} [{shown}]", name
    # the host's calls are logged with their status
    from recording_util import texts

    flat = " ".join(texts(rrd, "/fmi/calls"))
    assert len(texts(rrd, "/fmi/calls")) >= 150
    assert "fmi2DoStep" in flat and "fmi2OK" in flat and "i_diff = 0.01" in flat
    code, text = verify(rrd)
    assert code == 0, text


def test_environment_variable_switches_recording_on(valve, tmp_path, monkeypatch):
    monkeypatch.setenv("HYDROSERVO_RERUN", str(tmp_path / "env.rrd"))
    run(valve, "", n=20)
    # one file per instance beside the named one: env.<model>.<instance>.<pid>.<n>.rrd
    files = list(tmp_path.glob(f"env.ServoValve.*.{os.getpid()}.*.rrd"))
    assert len(files) == 1 and files[0].stat().st_size > 0, list(tmp_path.iterdir())
    assert not (tmp_path / "env.rrd").exists()
    assert verify(files[0])[0] == 0


def test_unwritable_path_warns_and_changes_nothing(valve, tmp_path):
    messages = []
    ref = run(valve, "")
    res = simulate_fmu(str(valve), fmi_type="CoSimulation", stop_time=0.15, step_size=1e-3, output_interval=1e-3,
                       input=STEP, output=OUTS, start_values={"rerun_recording": "/nonexistent_dir/x/rec.rrd"},
                       logger=lambda *a: messages.append(a), debug_logging=False)
    for name in OUTS:
        assert np.array_equal(ref[name], res[name]), name
    text = " ".join(str(m) for m in messages)
    assert "Rerun recording off" in text and "nonexistent_dir" in text, text


def test_unreachable_viewer_warns_without_blocking(valve):
    from recording_util import free_port

    port = free_port()
    t0 = time.time()
    messages = []
    res = simulate_fmu(str(valve), fmi_type="CoSimulation", stop_time=0.05, step_size=1e-3, output_interval=1e-3,
                       input=STEP, output=OUTS, logger=lambda *a: messages.append(a),
                       start_values={"rerun_recording": f"rerun+http://127.0.0.1:{port}/proxy"})
    assert time.time() - t0 < 20
    assert "no viewer listening" in " ".join(str(m) for m in messages)
    assert np.isfinite(res["y_spool"]).all()


def _slave(unzip, md, name):
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    s.instantiate()
    return s


def test_two_instances_give_two_separate_recordings(valve, md, tmp_path):
    unzip = extract(str(valve), str(tmp_path / "fmu"))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    files = [tmp_path / "a.rrd", tmp_path / "b.rrd"]
    slaves = [_slave(unzip, md, n) for n in ("a", "b")]
    for s, f, i in zip(slaves, files, (5e-3, -8e-3)):
        s.setupExperiment(startTime=0.0)
        s.setString([vr["rerun_recording"]], [str(f)])
        s.enterInitializationMode()
        s.exitInitializationMode()
        s.setReal([vr["i_diff"]], [i])
    for k in range(50):
        for s in slaves:
            s.doStep(k * 1e-3, 1e-3)
    finals = [s.getReal([vr["y_spool"]])[0] for s in slaves]
    for s in slaves:
        s.terminate()
        s.freeInstance()
    for f, y in zip(files, finals):
        df = read(f)
        t, v = series(df, "/valve/spool/y")
        assert len(t) == 51
        assert v[-1] == pytest.approx(y * 1e6, rel=1e-9)
    # they did not mix: opposite currents, opposite spool positions
    assert finals[0] > 0 > finals[1]


def _threads():
    return len(os.listdir("/proc/self/task"))


def test_load_simulate_free_unload_twenty_times(valve, md, tmp_path):
    """With logging on, every cycle ends its threads, writes a complete file and
    the library can be unloaded; nothing hangs."""
    unzip = extract(str(valve), str(tmp_path / "fmu"))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    before = _threads()
    t0 = time.time()
    for k in range(20):
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier="ServoValve", instanceName=f"c{k}")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.setString([vr["rerun_recording"]], [str(tmp_path / f"c{k}.rrd")])
        s.enterInitializationMode()
        s.exitInitializationMode()
        s.setReal([vr["i_diff"]], [10e-3])
        for n in range(30):
            s.doStep(n * 1e-3, 1e-3)
        s.terminate()
        s.freeInstance()  # fmpy also unloads the library (dlclose) here
    assert time.time() - t0 < 60
    # give joined threads a moment to disappear from /proc
    for _ in range(50):
        if _threads() <= before:
            break
        time.sleep(0.05)
    assert _threads() <= before, f"{_threads() - before} threads leaked"
    for k in (0, 19):
        assert verify(tmp_path / f"c{k}.rrd")[0] == 0
