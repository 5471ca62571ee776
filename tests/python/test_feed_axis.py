"""FeedAxis through fmpy: a standard FMU, and coupled to the ServoValve by a
small fixed-step master (Gauss-Seidel, 1 ms) it positions the table."""

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from conftest import fmu_file


def test_feed_axis_validates():
    assert validate_fmu(str(fmu_file("FeedAxis"))) == []


def _slave(model, name, tmp):
    path = str(fmu_file(model))
    md = read_model_description(path)
    unzip = extract(path, str(tmp / name))  # under pytest's tmp dir: cleaned up
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=model, instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s, {v.name: v.valueReference for v in md.modelVariables}, md


def _move(dither, tmp):
    valve, vv, _ = _slave("ServoValve", "valve", tmp)
    valve.setReal([vv["dither_amplitude"]], [dither])
    axis, va, amd = _slave("FeedAxis", "axis", tmp)
    start = {v.name: float(v.start) for v in amd.modelVariables if v.start is not None and v.type == "Real"}
    h, n = 1e-3, 8000
    err, xs = [], []
    for k in range(n):
        i_cmd, p_a, p_b = axis.getReal([va["i_cmd"], va["p_A"], va["p_B"]])
        valve.setReal([vv["i_diff"], vv["p_A"], vv["p_B"]], [i_cmd, p_a, p_b])
        valve.doStep(k * h, h)
        q_a, q_b = valve.getReal([vv["Q_A"], vv["Q_B"]])
        axis.setReal([va["Q_A"], va["Q_B"]], [q_a, q_b])
        axis.doStep(k * h, h)
        x, e, v_ref = axis.getReal([va["x_table"], va["following_error"], va["v_ref"]])
        xs.append(x)
        if abs(v_ref - start["feed_rate"]) < 1e-9:
            err.append(e)
    for s in (valve, axis):
        s.terminate()
        s.freeInstance()
    return start, np.array(xs), np.array(err)


def test_valve_drives_axis_to_target_with_the_following_error_of_the_loop_gain(tmp_path):
    """With the paper's 3 mA, 100 Hz dither the valve is linear: the table ends on
    target and follows the feed with e = v/K_v."""
    start, xs, err = _move(3e-3, tmp_path)
    assert xs[-1] == pytest.approx(start["x_target"], abs=20e-6)
    cruise = err[len(err) // 3:]
    assert cruise.size > 100
    assert np.mean(cruise) == pytest.approx(start["feed_rate"] / start["K_v"], rel=0.10)


def test_valve_dead_band_stalls_the_axis_off_target_without_dither(tmp_path):
    """Without dither the valve's +-2 mA dead band (spool stiction) leaves a final
    error the P loop cannot remove: up to i_dead*K_q/K_v, i.e. about 0.8 mm here.
    The stuck spool lags its command by the friction band in the direction it
    moves, so on this monotone approach it closes only once the current has
    reversed by the band: the table stops past the target (-0.83 mm), and stays
    there (a stuck spool does not creep)."""
    start, xs, _ = _move(0.0, tmp_path)
    residual = start["x_target"] - xs[-1]
    bound = 2.2e-3 * start["K_q"] / start["K_v"]
    assert 0.2 * bound < -residual < bound, (residual, bound)
    assert np.ptp(xs[-2000:]) < 1e-6, "stalled: the table does not move in the last 2 s"
