"""FMI 2.0 co-simulation behaviour of the HydrostaticGuide FMU, through fmpy.

FMU states must restore the integrator and every input exactly (a closed-loop
run with a load step and a reference change is replayed bit for bit, from
get/set and from serialised bytes, also in another instance), instances must
not share state, reset must bring back the start values, and bad values must
be refused by name with fmi2Error while the instance stays usable.

fmpy raises ``FMICallException`` (with ``.status``) whenever a call returns
more than fmi2Warning. Messages are captured through fmpy's native logger
proxy (guide_sim.make_callbacks), re-registered before each instantiation.
"""

import math
import shutil
import tempfile

import pytest
from fmpy import extract
from fmpy.fmi2 import fmi2LastSuccessfulTime

from conftest import KGF_CM2, fmu_file
from fmi_checks import (  # noqa: E402
    H,  # the communication step [s]
    assert_error_logged,
    assert_refused,
    first_difference,
    step_range,
    slave_factory,
    twin_run,
)
from guide_sim import KGF, UM



@pytest.fixture(scope="module")
def gfmu(guide_fmu):
    return guide_fmu


@pytest.fixture
def factory(gfmu, log):
    """make(name) -> an instantiated FMU2Slave logging into `log`; freed at teardown."""
    yield from slave_factory(lambda n: gfmu.slave(name=n, logger=log.callbacks))


def initialise(s, vr, params=None, bools=None, start=0.0):
    s.setupExperiment(startTime=start)
    for name, value in (bools or {}).items():
        s.setBoolean([vr[name]], [value])
    for name, value in (params or {}).items():
        s.setReal([vr[name]], [value])
    s.enterInitializationMode()
    s.exitInitializationMode()


# ---------------------------------------------------------------- 10. FMU state

W = 43.1 * KGF
# closed loop: a load step before the snapshot, reference and load changes after it
SCHED = {
    50: {"F_ext": 0.5 * W},
    330: {"z_ref": 3 * UM},
    420: {"F_ext": -0.2 * W, "w_guide": 2 * UM},
    500: {"p_S": 5.0 * KGF_CM2},
}
K_SNAP, K_END = 300, 600


def test_fmu_state_get_set_replays_bit_for_bit(factory, gfmu, log):
    vr, outs = gfmu.vr, gfmu.outputs
    s = factory("state")
    initialise(s, vr)
    step_range(s, vr, outs, 0, K_SNAP, SCHED)
    state = s.getFMUstate()
    t_snap = s.getRealStatus(fmi2LastSuccessfulTime)
    assert t_snap == pytest.approx(K_SNAP * H, abs=1e-12)
    first = step_range(s, vr, outs, K_SNAP, K_END, SCHED)
    # the continuation has real dynamics (else the comparison proves nothing)
    hh = [r[outs.index("h_table")] for r in first]
    assert max(hh) - min(hh) > 1 * UM, "scenario does not move the table"

    # perturb the inputs before restoring: the state must bring them back
    s.setReal([vr["F_ext"], vr["z_ref"]], [3 * W, -5 * UM])
    s.setFMUstate(state)
    assert s.getRealStatus(fmi2LastSuccessfulTime) == t_snap
    assert s.getReal([vr["F_ext"], vr["z_ref"]]) == [0.5 * W, 0.0]
    second = step_range(s, vr, outs, K_SNAP, K_END, SCHED)
    assert first_difference(first, second) is None
    # the same state can be set again
    s.setFMUstate(state)
    assert step_range(s, vr, outs, K_SNAP, K_END, SCHED) == first
    s.freeFMUstate(state)
    assert not log.errors(), log.dump()


def test_fmu_state_serialize_deserialize_replays_bit_for_bit(factory, gfmu, log):
    vr, outs = gfmu.vr, gfmu.outputs
    s = factory("ser")
    initialise(s, vr, bools={"compressible": True})
    step_range(s, vr, outs, 0, K_SNAP, SCHED)
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    assert isinstance(blob, bytes) and len(blob) > 64
    assert s.serializeFMUstate(state) == blob, "serialisation is not deterministic"
    first = step_range(s, vr, outs, K_SNAP, K_END, SCHED)
    s.freeFMUstate(state)

    restored = s.deSerializeFMUstate(blob)
    assert s.serializeFMUstate(restored) == blob, "round trip changes the bytes"
    s.setFMUstate(restored)
    assert s.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(K_SNAP * H, abs=1e-12)
    assert first_difference(first, step_range(s, vr, outs, K_SNAP, K_END, SCHED)) is None
    s.freeFMUstate(restored)

    # another instance, never initialised: the bytes carry everything (incl. the options)
    other = factory("ser_other")
    st2 = other.deSerializeFMUstate(blob)
    other.setFMUstate(st2)
    other.freeFMUstate(st2)
    assert other.getBoolean([vr["compressible"]]) == [True]
    assert first_difference(first, step_range(other, vr, outs, K_SNAP, K_END, SCHED)) is None
    assert not log.errors(), log.dump()


def test_foreign_model_state_is_rejected(factory, gfmu, log):
    """A ServoValve state (same library family, other model) must not load."""
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Slave

    servo_path = str(fmu_file("ServoValve"))
    d = tempfile.mkdtemp(prefix="servo_foreign_")
    try:
        extract(servo_path, d)
        md = read_model_description(servo_path)
        servo = FMU2Slave(guid=md.guid, unzipDirectory=d,
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName="sv")
        servo.instantiate(callbacks=log.callbacks)
        try:
            servo.setupExperiment(startTime=0.0)
            servo.enterInitializationMode()
            servo.exitInitializationMode()
            st = servo.getFMUstate()
            blob = servo.serializeFMUstate(st)
            servo.freeFMUstate(st)
        finally:
            servo.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)
    s = factory("guide")
    initialise(s, gfmu.vr)
    log.clear()
    assert_refused(s.deSerializeFMUstate, blob)
    assert_error_logged(log, "guide", "fmi2DeSerializeFMUstate")
    s.doStep(0.0, H)


SCHED_A = {20: {"F_ext": 0.3 * W}, 150: {"z_ref": 2 * UM}}
SCHED_B = {10: {"x_cam": 1 * UM}, 120: {"F_ext": 0.2 * W}}
N_TWO = 250


def test_two_instances_interleaved_equal_separate_runs(factory, gfmu):
    vr, outs = gfmu.vr, gfmu.outputs
    cfg = {
        "A": (dict(), dict(), SCHED_A),
        "B": (dict(m_spool=0.05, rel_tol=1e-7), dict(closed_loop=False, compressible=True), SCHED_B),
    }
    alone = {}
    for name, (par, bools, sched) in cfg.items():
        s = factory(name)
        initialise(s, vr, params=par, bools=bools)
        alone[name] = step_range(s, vr, outs, 0, N_TWO, sched)
        factory.release(s)
    assert alone["A"] != alone["B"], "the two scenarios must differ"

    a, b = factory("A"), factory("B")
    assert a.component and b.component and a.component != b.component
    a.setupExperiment(startTime=0.0)
    b.setupExperiment(startTime=0.0)
    b.setBoolean([vr["closed_loop"], vr["compressible"]], [False, True])
    b.setReal([vr["m_spool"], vr["rel_tol"]], [0.05, 1e-7])
    b.enterInitializationMode()
    a.enterInitializationMode()
    a.exitInitializationMode()
    b.exitInitializationMode()
    rows = {"A": [], "B": []}
    for k in range(N_TWO):
        rows["B"] += step_range(b, vr, outs, k, k + 1, SCHED_B)
        rows["A"] += step_range(a, vr, outs, k, k + 1, SCHED_A)
    assert first_difference(alone["A"], rows["A"]) is None
    assert first_difference(alone["B"], rows["B"]) is None
    factory.release(a)
    b.doStep(N_TWO * H, H)


def test_reset_restores_start_values_and_reproduces_run(factory, gfmu):
    vr, outs, start = gfmu.vr, gfmu.outputs, gfmu.start
    s = factory("reset")
    initialise(s, vr)
    first = step_range(s, vr, outs, 0, 300, SCHED_A)
    s.setReal([vr["F_ext"], vr["p_S"], vr["x_cam"]], [2 * W, 4 * KGF_CM2, 5 * UM])
    step_range(s, vr, outs, 300, 320)
    s.reset()

    changed = {"H0": 80 * UM, "m_spool": 0.1, "P30": 2.5 * KGF_CM2, "rel_tol": 1e-5}
    initialise(s, vr, params=changed, bools={"closed_loop": False, "compressible": True})
    other = step_range(s, vr, outs, 0, 100, SCHED_A)
    assert other != first[:100], "changed parameters had no effect"
    s.terminate()
    s.reset()

    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for name in list(changed) + ["F_ext", "p_S", "x_cam", "z_ref"]:
        (got,) = s.getReal([vr[name]])
        assert got == start[name], f"{name} = {got} after reset, start {start[name]}"
    assert s.getBoolean([vr["closed_loop"], vr["compressible"]]) == [
        start["closed_loop"], start["compressible"]]
    s.exitInitializationMode()
    assert s.getRealStatus(fmi2LastSuccessfulTime) == 0.0
    assert first_difference(first, step_range(s, vr, outs, 0, 300, SCHED_A)) is None

    fresh = factory("fresh")
    initialise(fresh, vr)
    assert step_range(fresh, vr, outs, 0, 300, SCHED_A) == first


# ---------------------------------------------------------------- 11. bad inputs

PREV = {"F_ext": 0.1 * W}

# (id, phase of the set, variable, rejected value)
BAD_REALS = [
    ("z_ref=NaN", "step", "z_ref", math.nan),
    ("F_ext=+Inf", "step", "F_ext", math.inf),
    ("F_ext=-Inf", "step", "F_ext", -math.inf),
    ("p_S=-1e5", "step", "p_S", -1e5),
    ("w_guide=NaN", "step", "w_guide", math.nan),
    ("x_cam=NaN", "step", "x_cam", math.nan),
    ("H0=0", "instantiated", "H0", 0.0),
    ("H0=-1um", "initmode", "H0", -1e-6),
    ("m_spool=0", "instantiated", "m_spool", 0.0),
    ("m_spool=-1g", "initmode", "m_spool", -1e-3),
    ("rel_tol=0", "instantiated", "rel_tol", 0.0),
    ("rel_tol=-1e-6", "instantiated", "rel_tol", -1e-6),
    ("rel_tol=NaN", "instantiated", "rel_tol", math.nan),
    ("m_spool@step", "step", "m_spool", 0.05),
    ("P30@step", "step", "P30", 2.0 * KGF_CM2),
]


def _twin_run(factory, vr, outputs, phase, bad_call):
    return twin_run(factory, vr, outputs, phase, bad_call, ("F_ext", PREV["F_ext"]), ("z_ref", 1 * UM), 80)


@pytest.mark.parametrize("phase,name,value", [c[1:] for c in BAD_REALS], ids=[c[0] for c in BAD_REALS])
def test_bad_real_is_rejected_and_not_applied(phase, name, value, factory, gfmu, log):
    vr, outs, start = gfmu.vr, gfmu.outputs, gfmu.start
    seen = {}

    def bad_call(s):
        if phase == "step":
            seen["before"] = s.getReal([vr[name]])[0]
        log.clear()
        assert_refused(s.setReal, [vr[name]], [value])
        seen["errors"] = assert_error_logged(log, "victim", name)
        if phase != "instantiated":
            (after,) = s.getReal([vr[name]])
            assert after == seen.get("before", start[name]), f"rejected {name} = {value} applied"

    victim, control, (rv, rc) = _twin_run(factory, vr, outs, phase, bad_call)
    if phase == "instantiated":
        assert victim.getReal([vr[name]]) == [start[name]]
    assert all(e[2] == "logStatusError" for e in seen["errors"])
    assert first_difference(rv, rc) is None, "the rejected value changed the simulation"
    assert all(math.isfinite(v) for r in rv for v in r)
    assert not log.errors("control")


@pytest.mark.parametrize("p30_kgf", [6.0, 5.30], ids=["above_supply", "equal_supply"])
def test_pocket_pressure_at_or_above_supply_fails_initialisation(p30_kgf, factory, gfmu, log):
    """P30 ≥ p_S cannot be fed through the ports (Q3 ∝ √(Ps − P3)): initialisation must
    fail with a message naming P30; fixing it in initialisation mode then works."""
    vr, outs = gfmu.vr, gfmu.outputs
    s = factory("p30")
    s.setupExperiment(startTime=0.0)
    s.setReal([vr["P30"]], [p30_kgf * KGF_CM2])  # a valid value on its own
    s.enterInitializationMode()
    log.clear()
    assert_refused(s.exitInitializationMode)
    assert_error_logged(log, "p30", "P30")
    # still usable: a supply above P30 (or a lower P30) makes the initialisation succeed
    s.setReal([vr["P30"]], [gfmu.start["P30"]])
    s.exitInitializationMode()
    rows = step_range(s, vr, outs, 0, 20)
    assert all(math.isfinite(v) for r in rows for v in r)
    (p3,) = s.getReal([vr["P_pocket"]])
    assert p3 == pytest.approx(gfmu.start["P30"], rel=1e-3)


def test_closed_loop_cannot_change_after_init(factory, gfmu, log):
    vr, outs = gfmu.vr, gfmu.outputs

    def bad_call(s):
        for flag in ("closed_loop", "compressible"):
            (before,) = s.getBoolean([vr[flag]])
            log.clear()
            assert_refused(s.setBoolean, [vr[flag]], [not before])
            assert_error_logged(log, "victim", flag)
            assert s.getBoolean([vr[flag]]) == [before]

    _, _, (rv, rc) = _twin_run(factory, vr, outs, "step", bad_call)
    assert rv == rc


@pytest.mark.parametrize("phase", ["instantiated", "step"])
def test_unknown_value_reference_is_rejected(phase, factory, gfmu, log):
    vr, outs = gfmu.vr, gfmu.outputs

    def bad_call(s):
        for fn, args in ((s.setReal, ([9999], [1.0])), (s.setBoolean, ([9999], [True]))):
            log.clear()
            assert_refused(fn, *args)
            assert_error_logged(log, "victim", "9999")
        if phase != "instantiated":
            log.clear()
            assert_refused(s.getReal, [9999])
            assert_error_logged(log, "victim", "9999")

    _, _, (rv, rc) = _twin_run(factory, vr, outs, phase, bad_call)
    assert rv == rc


def test_outputs_and_calculated_parameters_cannot_be_set(factory, gfmu, log):
    vr, outs = gfmu.vr, gfmu.outputs

    def bad_call(s):
        for name, value in (("h_table", 1e-6), ("H_film", 1e-4), ("P20", 4e5), ("alpha_3", 0.2)):
            log.clear()
            assert_refused(s.setReal, [vr[name]], [value])
            assert_error_logged(log, "victim", name)

    _, _, (rv, rc) = _twin_run(factory, vr, outs, "step", bad_call)
    assert rv == rc
