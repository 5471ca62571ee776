"""The dither-averaged ServoValve (`dither_model = "averaged"`) through fmpy,
against the resolved valve (docs/dither_averaging.md).

The averaged model replaces the 100 Hz dither by its effect over one period;
what it must keep is what the paper's section 5 says the dither does: the
static flow curve (Fig. 10) and the dead band removed. Both are read here as
whole-period means of Q_A, for the resolved and the averaged valve alike.
"""

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import KGF_CM2, L_MIN, MA
from servo_sim import Servo, no_load_pressures, whole_period_mean

DITHER = {"dither_amplitude": 3.0 * MA, "dither_frequency": 100.0}
AVERAGED = {"dither_model": "averaged"}
CURRENTS = [s * k * MA for k in (5.0, 10.0, 15.0, 20.0) for s in (1.0, -1.0)]


@pytest.fixture(scope="module")
def sim(servo_md, servo_unzipped, servo_vr):
    def make(start=None, strings=None):
        return Servo(servo_md, servo_unzipped, servo_vr, start=start, strings=strings,
                     outputs=("Q_A",))

    return make


def no_load_flow(sim, i, ps, averaged, dither=True, t_from=0.3, t_end=0.6, h=5e-4):
    """Mean Q_A over whole dither periods in (t_from, t_end] after a step 0 -> i."""
    start = no_load_pressures(ps)
    start.update(DITHER if dither else {"dither_amplitude": 0.0})
    with sim(start=start, strings=AVERAGED if averaged else None) as s:
        t, o = s.hold(i, t_end, h)
    return whole_period_mean(t, o[:, 0], DITHER["dither_frequency"], t_from)


@pytest.mark.parametrize("ps_kgf", [30.0, 70.0])
def test_the_fig_10_flow_curve_with_dither_is_the_resolved_one(sim, ps_kgf):
    """Fig. 10 (no-load flow against current, with dither) at 30 and 70 kgf/cm2:
    the averaged valve's flows at +-5..20 mA within 0.5 % of full-scale flow of
    the resolved valve's whole-period means (the spool's dither ripple enters
    the mean flow through the metering edges' curvature only near null). Measured 0.10 % at both pressures."""
    ps = ps_kgf * KGF_CM2
    res = np.array([no_load_flow(sim, i, ps, averaged=False) for i in CURRENTS])
    avg = np.array([no_load_flow(sim, i, ps, averaged=True) for i in CURRENTS])
    q_fs = 0.5 * (res[CURRENTS.index(20 * MA)] - res[CURRENTS.index(-20 * MA)])
    assert q_fs > 0.4 * 10.0 * L_MIN * np.sqrt(ps_kgf / 70.0)  # a real flow curve
    gap = np.max(np.abs(avg - res)) / q_fs
    assert gap < 0.005, f"averaged vs resolved: {gap:.2%} of full scale ({avg / L_MIN} L/min)"


def test_the_averaged_dither_removes_the_dead_band_and_no_dither_keeps_it(sim):
    """Section 5: 1.5 mA gives almost no flow without dither (the +-2 mA dead band)
    and about the linear flow with the 3 mA dither. The averaged valve has the
    same two facts: with the dither it flows like the resolved valve (within
    2 % of the linear flow; measured 0.999 against 1.000 of it), and asked to average a zero dither it keeps the
    dead band (the averaging is the dither's effect, not a smaller friction;
    measured 0.015 of the linear flow, as the resolved valve without dither)."""
    ps = 70.0 * KGF_CM2
    i = 1.5 * MA
    q_fs = 0.5 * (no_load_flow(sim, 20 * MA, ps, averaged=False)
                  - no_load_flow(sim, -20 * MA, ps, averaged=False))
    q_lin = i / (20 * MA) * q_fs
    q_res = no_load_flow(sim, i, ps, averaged=False, t_from=0.5, t_end=1.0)
    q_avg = no_load_flow(sim, i, ps, averaged=True, t_from=0.5, t_end=1.0)
    q_none = no_load_flow(sim, i, ps, averaged=True, dither=False, t_from=0.5, t_end=1.0)
    assert q_avg > 0.5 * q_lin, f"averaged with dither: {q_avg / q_lin:.3f} of linear"
    assert abs(q_avg - q_res) < 0.02 * q_lin, \
        f"averaged {q_avg / q_lin:.3f}, resolved {q_res / q_lin:.3f} of linear"
    assert abs(q_none) < 0.25 * q_lin, f"averaged, no dither: {q_none / q_lin:.3f} of linear"


def test_an_unknown_dither_model_is_refused_by_name(servo_md, servo_unzipped, servo_vr, log):
    """A misspelt choice is an error at initialisation that names the variable and
    the choices, through the host's logger; nothing runs with a guessed model."""
    from conftest import new_slave

    slave = new_slave(servo_md, servo_unzipped, name="bad", logger=log.callbacks)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.setString([servo_vr["dither_model"]], ["average"])
    with pytest.raises(FMICallException):
        slave.exitInitializationMode()
    text = " ".join(r[3] for r in log.errors())
    assert "dither_model" in text and '"resolved"' in text and '"averaged"' in text, log.dump()
    slave.freeInstance()


def test_held_inputs_are_stepped_past_and_a_state_saved_inside_a_step_restores(
        servo_md, servo_unzipped, servo_vr, log):
    """Through the FMI ABI: while the averaged valve's inputs are held it steps past the
    communication points (logSolver counts its steps: a handful for 200 points once it has
    settled, where landing on each point takes one or more a point); a host that sets an
    input to the value it already has is holding it (the same numbers, bit for bit); and an
    FMU state saved inside a long step — got, or serialised and read back — restores the run
    bit for bit."""
    import re

    from conftest import new_slave

    slave = new_slave(servo_md, servo_unzipped, name="held", logger=log.callbacks)
    slave.setDebugLogging(True, ["logSolver"])
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.setString([servo_vr["dither_model"]], ["averaged"])
    slave.setReal([servo_vr["dither_amplitude"]], [3.0 * MA])
    slave.exitInitializationMode()
    vi, vy = servo_vr["i_diff"], servo_vr["y_spool"]
    h = 1e-3

    def run(k0, k1, set_every_step=False):
        ys = []
        for k in range(k0, k1):
            if k == 100 or set_every_step:
                slave.setReal([vi], [10.0 * MA])
            slave.doStep(k * h, h)
            ys.append(slave.getReal([vy])[0])
        return ys

    def steps_logged():
        msgs = [r[3] for r in log.select(category="logSolver")]
        return sum(int(m.group(1)) for m in (re.search(r"(\d+) steps accepted", t) for t in msgs) if m)

    run(0, 400)
    state = slave.getFMUstate()
    blob = slave.serializeFMUstate(state)
    log.clear()
    first = run(400, 600)
    steps = steps_logged()
    assert steps <= 10, f"{steps} steps for 200 held points, settled"
    slave.setFMUstate(state)
    assert run(400, 600, set_every_step=True) == first
    again = slave.deSerializeFMUstate(blob)
    slave.setFMUstate(again)
    assert run(400, 600) == first
    slave.freeFMUstate(again)
    slave.freeFMUstate(state)
    slave.terminate()
    slave.freeInstance()
