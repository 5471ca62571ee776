"""Helpers shared by the FMI behaviour tests of every model: stepping with
a schedule of inputs, refused calls and their logged reasons."""

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Error, fmi2False

H = 1e-3  # communication step [s]


def step_range(s, vr, outs, k_from, k_to, schedule=None):
    """Steps k_from..k_to-1 (t = k*H); `schedule[k]` = {name: value} set before step k.

    Returns the list of output tuples after each step.
    """
    schedule = schedule or {}
    out_vrs = [vr[n] for n in outs]
    rows = []
    for k in range(k_from, k_to):
        for name, value in schedule.get(k, {}).items():
            s.setReal([vr[name]], [value])
        s.doStep(k * H, H, noSetFMUStatePriorToCurrentPoint=fmi2False)
        rows.append(tuple(s.getReal(out_vrs)))
    return rows


def assert_refused(fn, *args, **kwargs):
    with pytest.raises(FMICallException) as exc:
        fn(*args, **kwargs)
    assert exc.value.status == fmi2Error, f"expected fmi2Error, got {exc.value.status}"
    return exc.value


def assert_error_logged(log, instance, *words):
    errs = log.errors(instance)
    assert errs, f"no fmi2Error message logged for '{instance}'; log:\n{log.dump()}"
    text = " | ".join(e[3] for e in errs)
    for w in words:
        assert w in text, f"error message does not mention '{w}': {text!r}"
    return errs


def first_difference(a, b):
    for i, (ra, rb) in enumerate(zip(a, b)):
        if ra != rb:
            return i, ra, rb
    return None


def twin_run(factory, vr, outputs, phase, bad_call, before, after, k_end):
    """A victim (which gets `bad_call` in `phase`: "instantiated", "initmode"
    or "step") and a control, stepped side by side: both get the input
    setting `before` = (name, value) and 20 steps, then `after` and steps
    20..k_end. Returns (victim, control, [victim outputs, control outputs])
    of the later steps, which must agree exactly if the bad call changed nothing."""
    victim, control = factory("victim"), factory("control")
    for s in (victim, control):
        s.setupExperiment(startTime=0.0)
    if phase == "instantiated":
        bad_call(victim)
    for s in (victim, control):
        s.enterInitializationMode()
    if phase == "initmode":
        bad_call(victim)
    for s in (victim, control):
        s.exitInitializationMode()
        s.setReal([vr[before[0]]], [before[1]])
        step_range(s, vr, outputs, 0, 20)
    if phase == "step":
        bad_call(victim)
    res = []
    for s in (victim, control):
        s.setReal([vr[after[0]]], [after[1]])
        res.append(step_range(s, vr, outputs, 20, k_end))
    return victim, control, res


def slave_factory(new):
    """Generator behind the `factory` fixtures: yields make(name) -> an
    instantiated slave from `new(name)`, with make.release(s) to free one
    early; frees the rest at teardown."""
    made = []

    def make(name="inst"):
        s = new(name)
        made.append(s)
        return s

    def release(s):
        made.remove(s)
        s.freeInstance()

    make.release = release
    yield make
    for s in reversed(made):
        try:
            s.freeInstance()
        except Exception:
            pass
