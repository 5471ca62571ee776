"""FMI 2.0 co-simulation behaviour of the ServoValve FMU, through fmpy.

Every test here checks something a sloppy FMU gets wrong: FMU states that
do not restore the integrator exactly, shared global state between
instances, a reset that forgets parameters, out-of-range inputs silently
accepted (or crashing the process), wrong call sequences accepted, events
that are never logged, and NULL pointers dereferenced.

fmpy raises ``FMICallException`` (with ``.status``) whenever a call returns
more than fmi2Warning, so a refused call shows up as an exception with
status 3 (fmi2Error).

The FMU's log messages are captured through fmpy's native logger proxy
(``fmpy.logging.addLoggerProxy``), which formats the variadic message before
handing it to the Python callback. That proxy keeps the Python logger in one
process-wide variable, so every test re-registers the recorder before it
instantiates (fixture ``log``) and the records carry the instance name.
"""

import ctypes
import math
import random
import struct

import pytest
from fmpy.fmi2 import (
    fmi2Error,
    fmi2FMUstate,
    fmi2LastSuccessfulTime,
    fmi2OK,
    fmi2Warning,
)

from conftest import KGF_CM2, L_MIN, MA, new_slave


LOG_CATEGORIES = [
    "logEvents",
    "logSolver",
    "logCalls",
    "logStatusWarning",
    "logStatusError",
    "logStatusFatal",
]


# ---------------------------------------------------------------- logging


from fmi_checks import (  # noqa: E402
    H,  # the communication step [s]
    assert_error_logged,
    assert_refused,
    first_difference,
    step_range,
    slave_factory,
    twin_run,
)


@pytest.fixture
def factory(servo_md, servo_unzipped, log):
    """make(name) -> an instantiated FMU2Slave logging into `log`; freed at teardown."""
    yield from slave_factory(lambda n: new_slave(servo_md, servo_unzipped, name=n, logger=log.callbacks))


# ---------------------------------------------------------------- helpers


@pytest.fixture(scope="session")
def outputs(servo_md):
    return [v.name for v in servo_md.modelVariables if v.causality == "output"]


@pytest.fixture(scope="session")
def start_values(servo_md):
    """name -> start value as declared in modelDescription.xml (Real and Boolean)."""
    out = {}
    for v in servo_md.modelVariables:
        if v.start is None:
            continue
        if v.type == "Real":
            out[v.name] = float(v.start)
        elif v.type == "Boolean":
            out[v.name] = str(v.start).lower() in ("true", "1")
    return out


def initialise(s, vr, params=None, bools=None, start=0.0):
    """setupExperiment + initialisation, with parameters/inputs set in Instantiated."""
    s.setupExperiment(startTime=start)
    for name, value in (params or {}).items():
        s.setReal([vr[name]], [value])
    for name, value in (bools or {}).items():
        s.setBoolean([vr[name]], [value])
    s.enterInitializationMode()
    s.exitInitializationMode()


# ---------------------------------------------------------------- 1. FMU state

# a current step before the snapshot, input changes after it
SCHED_STATE = {
    100: {"i_diff": 10 * MA},
    420: {"i_diff": -15 * MA},
    500: {"p_A": 50 * KGF_CM2, "dither_amplitude": 1 * MA},
    550: {"i_diff": 3 * MA},
}
K_SNAP, K_END = 300, 600


def test_fmu_state_get_set_replays_bit_for_bit(factory, servo_vr, outputs, log):
    vr = servo_vr
    s = factory("state")
    initialise(s, vr)
    step_range(s, vr, outputs, 0, K_SNAP, SCHED_STATE)
    state = s.getFMUstate()
    t_snap = s.getRealStatus(fmi2LastSuccessfulTime)
    assert t_snap == pytest.approx(0.3, abs=1e-12)
    first = step_range(s, vr, outputs, K_SNAP, K_END, SCHED_STATE)

    # the continuation has real dynamics (else the comparison proves nothing)
    y = [r[outputs.index("y_spool")] for r in first]
    assert max(y) - min(y) > 1e-4, "scenario does not move the spool"

    # perturb inputs and tunables before restoring: the state must bring them back
    s.setReal([vr["i_diff"], vr["dither_amplitude"]], [-20 * MA, 5 * MA])
    s.setFMUstate(state)
    assert s.getRealStatus(fmi2LastSuccessfulTime) == t_snap
    assert s.getReal([vr["i_diff"], vr["dither_amplitude"]]) == [10 * MA, 0.0]
    second = step_range(s, vr, outputs, K_SNAP, K_END, SCHED_STATE)
    assert first_difference(first, second) is None
    assert first == second

    # the same state can be set again (setFMUstate must not consume it)
    s.setFMUstate(state)
    third = step_range(s, vr, outputs, K_SNAP, K_END, SCHED_STATE)
    assert first == third
    s.freeFMUstate(state)
    assert not log.errors(), log.dump()


def test_fmu_state_serialize_deserialize_replays_bit_for_bit(factory, servo_vr, outputs, log):
    vr = servo_vr
    s = factory("ser")
    initialise(s, vr)
    step_range(s, vr, outputs, 0, K_SNAP, SCHED_STATE)
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    assert isinstance(blob, bytes) and len(blob) > 64
    assert s.serializeFMUstate(state) == blob, "serialisation is not deterministic"
    first = step_range(s, vr, outputs, K_SNAP, K_END, SCHED_STATE)
    s.freeFMUstate(state)

    # same instance: deserialise into a new state object, set it, replay
    restored = s.deSerializeFMUstate(blob)
    assert restored.value
    assert s.serializeFMUstate(restored) == blob, "round trip changes the bytes"
    s.setFMUstate(restored)
    assert s.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(0.3, abs=1e-12)
    again = step_range(s, vr, outputs, K_SNAP, K_END, SCHED_STATE)
    assert first_difference(first, again) is None
    s.freeFMUstate(restored)

    # another instance, never initialised: the serialised state carries everything
    other = factory("ser_other")
    st2 = other.deSerializeFMUstate(blob)
    other.setFMUstate(st2)
    other.freeFMUstate(st2)
    elsewhere = step_range(other, vr, outputs, K_SNAP, K_END, SCHED_STATE)
    assert first_difference(first, elsewhere) is None
    assert not log.errors(), log.dump()


def _fnv1a(data, h=0xCBF29CE484222325):
    for b in data:
        h ^= b
        h = (h * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def _split_state(blob):
    """(header incl. token, checksum, body) of a serialised state (see simulation.rs)."""
    assert blob[:4] == b"HSv1"
    tlen = struct.unpack_from("<H", blob, 6)[0]
    head = blob[: 8 + tlen]
    (chk,) = struct.unpack_from("<Q", blob, 8 + tlen)
    body = blob[8 + tlen + 8 :]
    assert chk == _fnv1a(body), "test's view of the state layout is out of date"
    return head, body


def _corrupt(kind, blob):
    rnd = random.Random(1234)
    if kind == "flip_middle_byte":
        b = bytearray(blob)
        b[len(b) // 2] ^= 0x5A
        return bytes(b)
    if kind == "flip_last_byte":
        b = bytearray(blob)
        b[-1] ^= 0x01
        return bytes(b)
    if kind == "truncated_half":
        return blob[: len(blob) // 2]
    if kind == "truncated_by_one":
        return blob[:-1]
    if kind == "header_only":
        return blob[:8]
    if kind == "random_bytes":
        return bytes(rnd.randrange(256) for _ in range(len(blob)))
    if kind == "random_short":
        return bytes(rnd.randrange(256) for _ in range(5))
    if kind == "zeros":
        return bytes(len(blob))
    if kind == "foreign_model_token":
        # right magic and layout, but the instantiation token of "another model"
        b = bytearray(blob)
        b[9] = ord("0") if b[9] != ord("0") else ord("1")
        return bytes(b)
    if kind == "future_version":
        b = bytearray(blob)
        b[4:6] = struct.pack("<H", 99)
        return bytes(b)
    if kind == "body_truncated_valid_checksum":
        head, body = _split_state(blob)
        short = body[: len(body) // 2]
        return head + struct.pack("<Q", _fnv1a(short)) + short
    if kind == "body_garbage_valid_checksum":
        head, body = _split_state(blob)
        junk = bytes([0xFF]) * len(body)
        return head + struct.pack("<Q", _fnv1a(junk)) + junk
    raise ValueError(kind)


CORRUPTIONS = [
    "flip_middle_byte",
    "flip_last_byte",
    "truncated_half",
    "truncated_by_one",
    "header_only",
    "random_bytes",
    "random_short",
    "zeros",
    "foreign_model_token",
    "future_version",
    "body_truncated_valid_checksum",
    "body_garbage_valid_checksum",
]


@pytest.mark.parametrize("kind", CORRUPTIONS)
def test_corrupt_serialized_state_is_rejected(kind, factory, servo_vr, outputs, log):
    vr = servo_vr
    s = factory("corrupt")
    initialise(s, vr)
    step_range(s, vr, outputs, 0, 150, SCHED_STATE)
    good = s.getFMUstate()
    blob = s.serializeFMUstate(good)
    ref = step_range(s, vr, outputs, 150, 200, SCHED_STATE)
    s.setFMUstate(good)
    bad = _corrupt(kind, blob)
    assert bad != blob
    log.clear()

    # into a fresh state object
    assert_refused(s.deSerializeFMUstate, bad)
    assert_error_logged(log, "corrupt", "fmi2DeSerializeFMUstate")
    # into the existing valid state object: a rejected call must leave it intact
    log.clear()
    assert_refused(s.deSerializeFMUstate, bad, good)
    assert_error_logged(log, "corrupt", "fmi2DeSerializeFMUstate")

    # the instance is unharmed: still at t = 0.15, steps exactly as before
    assert s.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(0.15, abs=1e-12)
    after = step_range(s, vr, outputs, 150, 200, SCHED_STATE)
    assert after == ref
    # and the old state object still works
    s.setFMUstate(good)
    assert step_range(s, vr, outputs, 150, 200, SCHED_STATE) == ref
    s.freeFMUstate(good)


def test_deserialize_empty_buffer_is_rejected(factory, servo_vr, log):
    s = factory("empty")
    initialise(s, servo_vr)
    st = fmi2FMUstate()
    assert_refused(s.fmi2DeSerializeFMUstate, s.component, None, 0, ctypes.byref(st))
    assert not st.value
    assert_error_logged(log, "empty", "fmi2DeSerializeFMUstate")
    s.doStep(0.0, H)


# ---------------------------------------------------------------- 2. two instances

SCHED_A = {50: {"i_diff": 10 * MA}, 200: {"p_A": 60 * KGF_CM2}}
SCHED_B = {20: {"i_diff": -25 * MA}, 150: {"p_T": 2 * KGF_CM2, "i_diff": 30 * MA}}
PAR_A = dict(params={"dither_amplitude": 2 * MA, "dither_frequency": 150.0, "p_A": 50 * KGF_CM2})
PAR_B = dict(
    params={"p_S": 100 * KGF_CM2, "rel_tol": 1e-7, "spool_mass_m": 7e-3},
    bools={"compressible": True},
)
N_TWO = 300


def test_two_instances_interleaved_equal_separate_runs(factory, servo_vr, outputs):
    vr = servo_vr
    alone = {}
    for name, par, sched in (("A", PAR_A, SCHED_A), ("B", PAR_B, SCHED_B)):
        s = factory(name)
        initialise(s, vr, **par)
        alone[name] = step_range(s, vr, outputs, 0, N_TWO, sched)
        factory.release(s)
    assert alone["A"] != alone["B"], "the two scenarios must differ"

    a, b = factory("A"), factory("B")
    assert a.dll._handle == b.dll._handle, "not the same loaded library"
    assert a.component and b.component and a.component != b.component
    # interleave every phase, including the parameter sets
    a.setupExperiment(startTime=0.0)
    b.setupExperiment(startTime=0.0)
    for name, value in PAR_A["params"].items():
        a.setReal([vr[name]], [value])
    for name, value in PAR_B["params"].items():
        b.setReal([vr[name]], [value])
    b.setBoolean([vr["compressible"]], [True])
    a.enterInitializationMode()
    b.enterInitializationMode()
    b.exitInitializationMode()
    a.exitInitializationMode()
    rows = {"A": [], "B": []}
    for k in range(N_TWO):
        rows["A"] += step_range(a, vr, outputs, k, k + 1, SCHED_A)
        rows["B"] += step_range(b, vr, outputs, k, k + 1, SCHED_B)
    assert first_difference(alone["A"], rows["A"]) is None
    assert first_difference(alone["B"], rows["B"]) is None
    # freeing one leaves the other running
    factory.release(a)
    b.doStep(N_TWO * H, H)


# ---------------------------------------------------------------- 3. reset

SCHED_RESET = {50: {"i_diff": 12 * MA}, 250: {"i_diff": -8 * MA}}
N_RESET = 400


def test_reset_restores_start_values_and_reproduces_run(
    factory, servo_vr, outputs, start_values
):
    vr = servo_vr
    s = factory("reset")
    initialise(s, vr)
    first = step_range(s, vr, outputs, 0, N_RESET, SCHED_RESET)

    # leave the instance far from its start: tunables and inputs changed in StepComplete
    s.setReal(
        [vr["dither_amplitude"], vr["dither_frequency"], vr["i_diff"], vr["p_S"]],
        [5 * MA, 333.0, -30 * MA, 90 * KGF_CM2],
    )
    step_range(s, vr, outputs, N_RESET, N_RESET + 20)
    s.reset()

    # second life with fixed parameters and an option changed, then terminate + reset
    changed = {
        "spool_mass_m": 9e-3,
        "rel_tol": 1e-4,
        "lock_friction": 0.05,
        "dither_amplitude": 3 * MA,
        "p_S": 120 * KGF_CM2,
    }
    initialise(s, vr, params=changed, bools={"compressible": True})
    other = step_range(s, vr, outputs, 0, 100, SCHED_RESET)
    assert other != first[:100], "changed parameters had no effect"
    s.terminate()
    s.reset()

    # after reset: setup again, every parameter is back at its start value
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for name in list(changed) + ["dither_frequency", "i_diff"]:
        (got,) = s.getReal([vr[name]])
        assert got == start_values[name], f"{name} = {got} after reset, start {start_values[name]}"
    assert s.getBoolean([vr["compressible"]]) == [start_values["compressible"]]
    s.exitInitializationMode()
    assert s.getRealStatus(fmi2LastSuccessfulTime) == 0.0
    third = step_range(s, vr, outputs, 0, N_RESET, SCHED_RESET)
    assert first_difference(first, third) is None

    # and a fresh instance agrees (reset == a new instantiation)
    fresh = factory("fresh")
    initialise(fresh, vr)
    assert step_range(fresh, vr, outputs, 0, N_RESET, SCHED_RESET) == first


# ---------------------------------------------------------------- 4. bad inputs

PREV = {"i_diff": 5 * MA}

# (id, phase the set is made in, variable, rejected value)
BAD_REALS = [
    ("i_diff=NaN", "step", "i_diff", math.nan),
    ("i_diff=+Inf", "step", "i_diff", math.inf),
    ("i_diff=-Inf", "step", "i_diff", -math.inf),
    ("i_diff=1A", "step", "i_diff", 1.0),
    ("i_diff=-51mA", "step", "i_diff", -51 * MA),
    ("p_S=-2e5", "step", "p_S", -2e5),
    ("p_S=NaN", "step", "p_S", math.nan),
    ("p_T=-2e5", "step", "p_T", -2e5),
    ("p_A=-2e5", "step", "p_A", -2e5),
    ("p_B=-2e5", "step", "p_B", -2e5),
    ("dither_amplitude=-1mA", "step", "dither_amplitude", -1e-3),
    ("dither_frequency=0", "step", "dither_frequency", 0.0),
    ("dither_frequency=-100", "step", "dither_frequency", -100.0),
    ("rel_tol=0", "instantiated", "rel_tol", 0.0),
    ("rel_tol=-1e-6", "instantiated", "rel_tol", -1e-6),
    ("rel_tol=NaN", "instantiated", "rel_tol", math.nan),
    ("spool_mass_m=0", "instantiated", "spool_mass_m", 0.0),
    ("spool_mass_m=-1g", "instantiated", "spool_mass_m", -1e-3),
    ("spool_mass_m=0@initmode", "initmode", "spool_mass_m", 0.0),
    ("spool_mass_m=6g@stepComplete", "step", "spool_mass_m", 6e-3),
    ("compressible-as-Real", "step", "compressible", 1.0),
]


def _twin_run(factory, vr, outputs, phase, bad_call):
    return twin_run(factory, vr, outputs, phase, bad_call, ("i_diff", PREV["i_diff"]), ("i_diff", 7 * MA), 60)


@pytest.mark.parametrize("phase,name,value", [c[1:] for c in BAD_REALS], ids=[c[0] for c in BAD_REALS])
def test_bad_real_is_rejected_and_not_applied(
    phase, name, value, factory, servo_vr, outputs, start_values, log
):
    vr = servo_vr
    seen = {}

    def bad_call(s):
        if phase == "step" and name in start_values and name != "compressible":
            seen["before"] = s.getReal([vr[name]])[0]
        log.clear()
        assert_refused(s.setReal, [vr[name]], [value])
        seen["errors"] = assert_error_logged(log, "victim", name)
        if phase != "instantiated" and name != "compressible":
            (after,) = s.getReal([vr[name]])
            expected = seen.get("before", start_values[name])
            assert after == expected, f"rejected {name} = {value} was applied ({after})"

    victim, control, (rv, rc) = _twin_run(factory, vr, outputs, phase, bad_call)
    if phase == "instantiated":
        (after,) = victim.getReal([vr[name]])
        assert after == start_values[name], f"rejected {name} = {value} was applied ({after})"
    assert all(e[2] == "logStatusError" for e in seen["errors"])
    assert first_difference(rv, rc) is None, "the rejected value changed the simulation"
    assert not log.errors("control")


def test_rejected_multi_value_set_changes_nothing(factory, servo_vr, outputs, log):
    vr = servo_vr

    def bad_call(s):
        log.clear()
        assert_refused(s.setReal, [vr["i_diff"], vr["p_S"]], [9 * MA, -2e5])
        assert_error_logged(log, "victim", "p_S")
        assert s.getReal([vr["i_diff"]]) == [PREV["i_diff"]], "valid half of a rejected call applied"

    _, _, (rv, rc) = _twin_run(factory, vr, outputs, "step", bad_call)
    assert rv == rc


@pytest.mark.parametrize("phase", ["instantiated", "step"])
def test_unknown_value_reference_is_rejected(phase, factory, servo_vr, outputs, log):
    vr = servo_vr

    def bad_call(s):
        log.clear()
        assert_refused(s.setReal, [9999], [1.0])
        assert_error_logged(log, "victim", "9999")
        log.clear()
        assert_refused(s.setBoolean, [9999], [True])
        assert_error_logged(log, "victim", "9999")
        if phase != "instantiated":
            log.clear()
            assert_refused(s.getReal, [9999])
            assert_error_logged(log, "victim", "9999")

    _, _, (rv, rc) = _twin_run(factory, vr, outputs, phase, bad_call)
    assert rv == rc


def test_wrong_type_is_rejected(factory, servo_vr, outputs, log):
    vr = servo_vr

    def bad_call(s):
        for fn, args, word in (
            (s.setReal, ([vr["compressible"]], [1.0]), "compressible"),
            (s.setBoolean, ([vr["i_diff"]], [True]), "i_diff"),
            (s.setInteger, ([vr["i_diff"]], [1]), "Integer"),
            (s.getBoolean, ([vr["y_spool"]],), "y_spool"),
            (s.getReal, ([vr["compressible"]],), "compressible"),
        ):
            log.clear()
            assert_refused(fn, *args)
            assert_error_logged(log, "victim", word)
        assert s.getReal([vr["i_diff"]]) == [PREV["i_diff"]]
        assert s.getBoolean([vr["compressible"]]) == [False]

    _, _, (rv, rc) = _twin_run(factory, vr, outputs, "step", bad_call)
    assert rv == rc


def test_compressible_cannot_change_after_init(factory, servo_vr, outputs, log):
    vr = servo_vr

    def bad_call(s):
        log.clear()
        assert_refused(s.setBoolean, [vr["compressible"]], [True])
        assert_error_logged(log, "victim", "compressible")
        assert s.getBoolean([vr["compressible"]]) == [False]

    _, _, (rv, rc) = _twin_run(factory, vr, outputs, "step", bad_call)
    assert rv == rc


def test_outputs_cannot_be_set(factory, servo_vr, outputs, log):
    vr = servo_vr

    def bad_call(s):
        log.clear()
        assert_refused(s.setReal, [vr["y_spool"]], [1e-4])
        assert_error_logged(log, "victim", "y_spool")

    _, _, (rv, rc) = _twin_run(factory, vr, outputs, "step", bad_call)
    assert rv == rc


def test_load_pressure_above_supply_is_accepted_reverse_flow(factory, servo_vr, outputs, log):
    vr = servo_vr
    s = factory("reverse")
    initialise(s, vr, params={"i_diff": 10 * MA})
    step_range(s, vr, outputs, 0, 50)
    (q_forward,) = s.getReal([vr["Q_A"]])
    assert q_forward > 0.5 * L_MIN, "with p_A < p_S the valve must feed port A"
    (p_s,) = s.getReal([vr["p_S"]])
    assert p_s == pytest.approx(70 * KGF_CM2)

    log.clear()
    s.setReal([vr["p_A"]], [100 * KGF_CM2])  # 30 kgf/cm2 above supply: no exception
    assert not log.errors(), log.dump()
    assert s.getReal([vr["p_A"]]) == [100 * KGF_CM2]
    rows = step_range(s, vr, outputs, 50, 150)
    q_a = [r[outputs.index("Q_A")] for r in rows]
    assert all(math.isfinite(q) for r in rows for q in r)
    assert all(q < 0.0 for q in q_a), "Q_A must reverse (flow from the load into the valve)"
    assert q_a[-1] < -0.5 * L_MIN, f"reverse flow implausibly small: {q_a[-1] / L_MIN} L/min"
    assert not log.errors(), log.dump()


# ---------------------------------------------------------------- 5. call order


def test_doStep_before_initialisation_is_an_error(factory, servo_vr, log):
    s = factory("order")
    assert_refused(s.doStep, 0.0, H)
    assert_error_logged(log, "order", "fmi2DoStep")
    s.setupExperiment(startTime=0.0)
    log.clear()
    assert_refused(s.doStep, 0.0, H)
    assert_error_logged(log, "order", "fmi2DoStep")
    s.enterInitializationMode()
    log.clear()
    assert_refused(s.doStep, 0.0, H)  # still in initialisation mode
    assert_error_logged(log, "order", "fmi2DoStep")
    s.exitInitializationMode()
    s.doStep(0.0, H)
    assert s.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(H)


def test_exitInitializationMode_without_enter_is_an_error(factory, servo_vr, log):
    s = factory("order")
    s.setupExperiment(startTime=0.0)
    assert_refused(s.exitInitializationMode)
    assert_error_logged(log, "order", "fmi2ExitInitializationMode")
    s.enterInitializationMode()
    log.clear()
    assert_refused(s.enterInitializationMode)  # entering twice is wrong too
    assert_error_logged(log, "order", "fmi2EnterInitializationMode")
    s.exitInitializationMode()
    log.clear()
    assert_refused(s.exitInitializationMode)  # and so is leaving twice
    assert_error_logged(log, "order", "fmi2ExitInitializationMode")
    s.doStep(0.0, H)


def test_setupExperiment_after_init_is_an_error(factory, servo_vr, log):
    s = factory("order")
    initialise(s, servo_vr)
    assert_refused(s.setupExperiment, startTime=5.0)
    assert_error_logged(log, "order", "fmi2SetupExperiment")
    # the rejected start time was not taken: the FMU is still at t = 0
    assert s.getRealStatus(fmi2LastSuccessfulTime) == 0.0
    s.doStep(0.0, H)


def test_setupExperiment_in_initialization_mode_is_an_error(factory, servo_vr, log):
    s = factory("order")
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    assert_refused(s.setupExperiment, startTime=1.0)
    assert_error_logged(log, "order", "fmi2SetupExperiment")
    s.exitInitializationMode()
    s.doStep(0.0, H)


def test_doStep_time_mismatch_is_an_error_and_recoverable(factory, servo_vr, outputs, log):
    vr = servo_vr
    s, control = factory("order"), factory("control")
    for x in (s, control):
        initialise(x, vr, params={"i_diff": 8 * MA})
        step_range(x, vr, outputs, 0, 10)
    t = s.getRealStatus(fmi2LastSuccessfulTime)
    assert t == pytest.approx(10 * H)
    for wrong in (0.0, 5 * H, 11 * H, 20 * H, 10 * H + 1e-6, 10 * H - 1e-6, math.nan, math.inf):
        log.clear()
        assert_refused(s.doStep, wrong, H)
        assert_error_logged(log, "order", "currentCommunicationPoint")
        assert s.getRealStatus(fmi2LastSuccessfulTime) == t, f"time moved after doStep({wrong})"
    # the right time is still accepted and the refused calls did not integrate anything
    assert step_range(s, vr, outputs, 10, 30) == step_range(control, vr, outputs, 10, 30)


def test_startTime_is_honoured(factory, servo_vr, outputs, log):
    """A start time other than 0: the FMU starts there, refuses t = 0, and (the
    model being time invariant, dither phase counted from the start) gives
    the same trajectory as a run from 0, to the integrator's accuracy (tight
    rel_tol: the two runs see different rounding of t, so not bit for bit).
    t0 * dither_frequency is not an integer, so an FMU that took the dither
    phase from absolute time (or ignored startTime) would differ."""
    vr = servo_vr
    t0 = 1.2345
    par = {"dither_amplitude": 1 * MA, "dither_frequency": 120.0, "rel_tol": 1e-9}
    sched = {20: {"i_diff": 10 * MA}}
    ref = factory("from0")
    initialise(ref, vr, params=par)
    rows_ref = step_range(ref, vr, outputs, 0, 100, sched)

    s = factory("from2")
    initialise(s, vr, params=par, start=t0)
    assert s.getRealStatus(fmi2LastSuccessfulTime) == t0
    log.clear()
    assert_refused(s.doStep, 0.0, H)
    assert_error_logged(log, "from2", "currentCommunicationPoint")
    rows = []
    for k in range(100):
        for name, value in sched.get(k, {}).items():
            s.setReal([vr[name]], [value])
        s.doStep(t0 + k * H, H)
        rows.append(s.getReal([vr[n] for n in outputs]))
    assert s.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(t0 + 0.1, abs=1e-12)
    for j, name in enumerate(outputs):
        col_ref = [r[j] for r in rows_ref]
        scale = max(abs(x) for x in col_ref) or 1.0
        for k, (a, b) in enumerate(zip(col_ref, (r[j] for r in rows))):
            assert abs(a - b) <= 1e-5 * scale, f"{name} at step {k}: {b} from t0 = {t0} vs {a} from 0"


def test_doStep_past_stopTime_is_an_error(factory, servo_vr, outputs, log):
    """FMI 2.0 fmi2SetupExperiment: with stopTimeDefined = fmi2True, "if the
    environment tries to compute past stopTime the FMU has to return fmi2Error"."""
    vr = servo_vr
    s = factory("stop")
    s.setupExperiment(startTime=0.0, stopTime=10 * H)
    s.enterInitializationMode()
    s.exitInitializationMode()
    step_range(s, vr, outputs, 0, 10)  # up to stopTime (within rounding): fine
    t = s.getRealStatus(fmi2LastSuccessfulTime)
    log.clear()
    assert_refused(s.doStep, 10 * H, H)  # a whole step past stopTime
    assert_error_logged(log, "stop", "stopTime")
    assert s.getRealStatus(fmi2LastSuccessfulTime) == t


@pytest.mark.parametrize("h", [0.0, -H, -0.0, math.nan, math.inf, -math.inf])
def test_doStep_bad_step_size_is_an_error(h, factory, servo_vr, outputs, log):
    vr = servo_vr
    s = factory("order")
    initialise(s, vr)
    step_range(s, vr, outputs, 0, 5)
    t = s.getRealStatus(fmi2LastSuccessfulTime)
    log.clear()
    assert_refused(s.doStep, 5 * H, h)
    assert_error_logged(log, "order", "communicationStepSize")
    assert s.getRealStatus(fmi2LastSuccessfulTime) == t
    s.doStep(5 * H, H)


def test_setDebugLogging_categories(factory, servo_vr, outputs, log):
    vr = servo_vr
    s = factory("dbg")
    initialise(s, vr)
    log.clear()
    assert_refused(s.setDebugLogging, True, ["logNoSuchThing"])
    assert_error_logged(log, "dbg", "logNoSuchThing")
    log.clear()
    assert_refused(s.setDebugLogging, True, ["logSolver", "bogus"])
    assert_error_logged(log, "dbg", "bogus")
    log.clear()
    assert_refused(s.setDebugLogging, True, ["logsolver"])  # names are case sensitive
    assert_error_logged(log, "dbg", "logsolver")
    # the refused calls enabled nothing (not even the valid half of the mixed one)
    log.clear()
    step_range(s, vr, outputs, 0, 3)
    assert not log.records, log.dump()

    # a known category is accepted and takes effect, and only that one
    s.setDebugLogging(True, ["logSolver"])
    step_range(s, vr, outputs, 3, 6)
    solver = log.select(instance="dbg", category="logSolver")
    assert len(solver) >= 3, log.dump()
    assert all(r[1] == fmi2OK for r in solver)
    assert not log.select(category="logCalls"), "logCalls was not requested"
    # switched off again
    s.setDebugLogging(False, ["logSolver"])
    log.clear()
    step_range(s, vr, outputs, 6, 8)
    assert not log.select(category="logSolver"), log.dump()
    # every declared category, and the empty list (= all), are accepted
    s.setDebugLogging(True, LOG_CATEGORIES)
    s.setDebugLogging(True, [])
    log.clear()
    step_range(s, vr, outputs, 8, 9)
    assert log.select(instance="dbg", category="logCalls"), log.dump()
    s.setDebugLogging(False, [])
    log.clear()
    step_range(s, vr, outputs, 9, 11)
    assert not log.records, log.dump()


# ---------------------------------------------------------------- 6. logging


SCHED_STOP = {100: {"i_diff": 45 * MA}, 300: {"i_diff": 0.0}}


def _end_stop_run(factory, vr, outputs, name, categories, logging_on=True):
    s = factory(name)
    if categories is not None:
        s.setDebugLogging(logging_on, categories)
    initialise(s, vr)
    rows = step_range(s, vr, outputs, 0, 500, SCHED_STOP)
    return s, rows


def test_end_stop_warning_logged_under_logEvents(factory, servo_vr, outputs, servo_md, log):
    vr = servo_vr
    (stop,) = [float(v.start) for v in servo_md.modelVariables if v.name == "spool_stop"]
    assert stop == pytest.approx(0.25e-3)
    s, rows = _end_stop_run(factory, vr, outputs, "stop", ["logEvents"])
    y = [r[outputs.index("y_spool")] for r in rows]
    assert max(y) >= stop * (1 - 1e-6), f"45 mA did not reach the end stop: y max = {max(y)}"
    assert max(y) <= stop * 1.01, f"spool went through its end stop: y max = {max(y)}"

    events = log.select(instance="stop", category="logEvents")
    hits = [r for r in events if "end stop" in r[3]]
    assert hits, f"no end-stop message; log:\n{log.dump()}"
    arrive = [r for r in hits if "at its end stop" in r[3]]
    assert len(arrive) == 1, f"end stop reported {len(arrive)} times:\n{log.dump()}"
    assert arrive[0][1] == fmi2Warning
    t_msg = float(arrive[0][3].split("t = ")[1].split(" s")[0])
    assert 0.1 < t_msg < 0.3, f"end stop reported at t = {t_msg}"
    # leaving the stop after the current is removed is reported too
    assert any("left its end stop" in r[3] for r in hits), log.dump()
    assert not log.errors(), log.dump()


@pytest.mark.parametrize(
    "categories,logging_on",
    [(None, False), (["logSolver"], True), (["logEvents"], False)],
    ids=["logging-off", "other-category", "logEvents-switched-off"],
)
def test_end_stop_not_logged_when_category_off(categories, logging_on, factory, servo_vr, outputs, log):
    _end_stop_run(factory, servo_vr, outputs, "quiet", categories, logging_on)
    assert not log.select(category="logEvents"), log.dump()
    assert not [r for r in log.records if "end stop" in r[3]], log.dump()


def test_errors_logged_even_with_logging_off(factory, servo_vr, log):
    s = factory("quiet")
    s.setDebugLogging(False, [])
    initialise(s, servo_vr)
    log.clear()
    assert_refused(s.setReal, [servo_vr["i_diff"]], [math.nan])
    errs = assert_error_logged(log, "quiet", "i_diff")
    assert errs[0][2] == "logStatusError"


# ---------------------------------------------------------------- 7. NULL pointers

c_vr_p = ctypes.POINTER(ctypes.c_uint)
c_dbl_p = ctypes.POINTER(ctypes.c_double)


def _raw(dll, name, restype, argtypes):
    f = dll[name]  # a fresh function pointer: fmpy's own prototypes stay untouched
    f.restype = restype
    f.argtypes = argtypes
    return f


def _raw_instantiate(dll):
    return _raw(
        dll,
        "fmi2Instantiate",
        ctypes.c_void_p,
        [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_void_p, ctypes.c_int, ctypes.c_int],
    )


def test_null_pointers_return_error(factory, servo_vr, log):
    s = factory("nul")
    initialise(s, servo_vr)
    dll, c = s.dll, s.component
    get_real = _raw(dll, "fmi2GetReal", ctypes.c_int, [ctypes.c_void_p, c_vr_p, ctypes.c_size_t, c_dbl_p])
    buf = (ctypes.c_double * 4)()
    vrs = (ctypes.c_uint * 1)(servo_vr["y_spool"])

    log.clear()
    assert get_real(c, None, 1, buf) == fmi2Error
    assert_error_logged(log, "nul", "NULL")
    log.clear()
    assert get_real(c, vrs, 1, None) == fmi2Error
    assert_error_logged(log, "nul", "NULL")
    assert get_real(c, None, 0, None) == fmi2OK  # nvr = 0: nothing to read
    assert get_real(c, vrs, 1, buf) == fmi2OK
    assert get_real(None, vrs, 1, buf) == fmi2Error

    set_real = _raw(dll, "fmi2SetReal", ctypes.c_int, [ctypes.c_void_p, c_vr_p, ctypes.c_size_t, c_dbl_p])
    assert set_real(c, None, 1, buf) == fmi2Error
    assert set_real(c, vrs, 1, None) == fmi2Error

    do_step = _raw(dll, "fmi2DoStep", ctypes.c_int, [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int])
    assert do_step(None, 0.0, H, 1) == fmi2Error

    # a pointer that is not a component of this library (zeroed memory we own)
    fake = ctypes.create_string_buffer(4096)
    assert do_step(ctypes.addressof(fake), 0.0, H, 1) == fmi2Error

    get_state = _raw(dll, "fmi2GetFMUstate", ctypes.c_int, [ctypes.c_void_p, ctypes.c_void_p])
    assert get_state(c, None) == fmi2Error
    set_state = _raw(dll, "fmi2SetFMUstate", ctypes.c_int, [ctypes.c_void_p, ctypes.c_void_p])
    assert set_state(c, None) == fmi2Error
    assert set_state(c, ctypes.addressof(fake)) == fmi2Error  # not an FMU state
    free_state = _raw(dll, "fmi2FreeFMUstate", ctypes.c_int, [ctypes.c_void_p, ctypes.c_void_p])
    assert free_state(c, None) == fmi2Error
    size_fn = _raw(dll, "fmi2SerializedFMUstateSize", ctypes.c_int, [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p])
    assert size_fn(c, None, None) == fmi2Error
    rstat = _raw(dll, "fmi2GetRealStatus", ctypes.c_int, [ctypes.c_void_p, ctypes.c_int, ctypes.c_void_p])
    assert rstat(c, fmi2LastSuccessfulTime, None) == fmi2Error
    dbg = _raw(dll, "fmi2SetDebugLogging", ctypes.c_int, [ctypes.c_void_p, ctypes.c_int, ctypes.c_size_t, ctypes.c_void_p])
    assert dbg(c, 1, 2, None) == fmi2Error

    free_instance = _raw(dll, "fmi2FreeInstance", None, [ctypes.c_void_p])
    free_instance(None)  # must not crash

    # the instance survived all of it
    s.doStep(0.0, H)
    assert s.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(H)


def test_instantiate_rejects_unknown_guid_and_model_exchange(factory, servo_md, servo_unzipped, log):
    import pathlib

    s = factory("host")
    inst = _raw_instantiate(s.dll)
    uri = pathlib.Path(servo_unzipped, "resources").as_uri().encode()
    cb = ctypes.byref(log.callbacks)
    guid = servo_md.guid.encode()

    log.clear()
    bad_guid = b"{00000000-0000-0000-0000-000000000000}"
    assert inst(b"g", 1, bad_guid, uri, cb, 0, 0) is None
    assert_error_logged(log, "g", "00000000-0000-0000-0000-000000000000")

    log.clear()
    me = inst(b"me", 0, guid, uri, cb, 0, 0)  # fmi2ModelExchange: served too
    assert me, log.dump()
    _raw(s.dll, "fmi2FreeInstance", None, [ctypes.c_void_p])(me)

    log.clear()
    assert inst(b"nullguid", 1, None, uri, cb, 0, 0) is None
    assert log.errors("nullguid"), log.dump()
    assert inst(b"nocb", 1, guid, uri, None, 0, 0) is None  # functions = NULL
    assert inst(b"t2", 2, guid, uri, cb, 0, 0) is None  # not an fmi2Type at all

    # the right call still works from the same library
    ok = inst(b"ok", 1, guid, uri, cb, 0, 0)
    assert ok
    _raw(s.dll, "fmi2FreeInstance", None, [ctypes.c_void_p])(ok)
