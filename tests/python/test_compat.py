"""The FMI reference results the packager writes (target/fmu/compat/<Model>/,
the FMI cross-check format): fmpy re-simulates each experiment from the FMU
file with the given input file and options and must reproduce the reference
(same binary, same experiment: within the stated RelTol of each signal's range —
the hosts' communication points differ in the last bits, so the integrator's steps do), the files
must pass fmpy's own checks of the cross-check rules, and the reference must
show what its README says it shows."""

import shutil

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.cross_check import validate_result
from fmpy.cross_check.validate_vendor_repo import read_csv, validate_test_fmu
from fmpy.util import read_ref_opt_file

from conftest import FMU_DIR, L_MIN

MODELS = ["ServoValve", "HydrostaticGuide", "FeedAxis"]


def compat_dir(model):
    d = FMU_DIR / "compat" / model
    assert d.is_dir(), f"{d} missing: run `cargo run --release -p fmu`"
    return d


def reference(model):
    d = compat_dir(model)
    opts = read_ref_opt_file(str(d / f"{model}_ref.opt"))
    ref = read_csv(str(d / f"{model}_ref.csv"))
    inp = d / f"{model}_in.csv"
    return opts, ref, (read_csv(str(inp)) if inp.exists() else None)


def resimulate(model):
    opts, ref, inp = reference(model)
    res = simulate_fmu(str(FMU_DIR / f"{model}.fmu"), start_time=opts["StartTime"],
                       stop_time=opts["StopTime"], step_size=opts["StepSize"],
                       output_interval=opts["StepSize"], relative_tolerance=opts["RelTol"],
                       input=inp, output=list(ref.dtype.names[1:]))
    return opts, ref, res


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_reproduces_the_reference_result(model):
    opts, ref, res = resimulate(model)
    assert validate_result(res, ref, opts["StartTime"], opts["StopTime"]) is None
    assert len(res) == len(ref)
    np.testing.assert_allclose(res["time"], ref["time"], rtol=0, atol=1e-12)
    for name in ref.dtype.names[1:]:
        span = np.ptp(ref[name]) or max(abs(ref[name][0]), 1e-30)
        err = np.max(np.abs(res[name] - ref[name]))
        assert err <= opts["RelTol"] * span, \
            f"{model}.{name}: fmpy differs by {err:g} ({err / span:.2g} of its range)"


@pytest.mark.parametrize("model", MODELS)
def test_reference_files_follow_the_cross_check_rules(model, tmp_path):
    """fmpy's validator of a cross-check vendor directory: fmi-version/type/platform/tool/version/model."""
    d = tmp_path / "2.0" / "cs" / "linux64" / "hydroservo" / "0.1" / model
    shutil.copytree(compat_dir(model), d)
    shutil.copy(FMU_DIR / f"{model}.fmu", d / f"{model}.fmu")
    assert validate_test_fmu(str(d)) == []
    _, ref, inp = reference(model)
    names = ref.dtype.names
    assert names[0] == "time" and 1 <= len(names) - 1 <= 10
    md = read_model_description(str(FMU_DIR / f"{model}.fmu"))
    causality = {v.name: v.causality for v in md.modelVariables}
    assert all(causality[n] == "output" for n in names[1:])
    if inp is not None:
        assert all(causality[n] == "input" for n in inp.dtype.names[1:])
    header = (compat_dir(model) / f"{model}_ref.csv").read_text().splitlines()[0]
    assert header == ",".join(f'"{n}"' for n in names)
    readme = (compat_dir(model) / "README.md").read_text()
    assert "fmpy" in readme and f"{model}_ref.opt" in readme


def test_valve_reference_shows_the_step_it_describes():
    """0 → 10 mA at 0.1 s, no load at 70 kgf/cm²: nothing moves before the step; after
    it the spool settles near (Y/X)·x of the flapper (eq. 41 statically: y/x = 10; without
    dither its stiction holds it a little short) and the flow at a little less than half
    the ≈ 10 L/min rated flow (the ±2 mA dead band); A and B flows balance at no load."""
    _, ref, inp = reference("ServoValve")
    assert list(inp["i_diff"]) == [0.0, 0.0, 0.01, 0.01]
    assert list(inp["time"]) == [0.0, 0.1, 0.1, 1.0]
    assert np.all(inp["p_A"] == inp["p_A"][0]) and inp["p_S"][0] == pytest.approx(2 * inp["p_A"][0])
    before = ref["time"] <= 0.1
    assert np.all(np.abs(ref["y_spool"][before]) < 1e-9)
    end = ref[-1]
    assert 0.85 <= end["y_spool"] / end["x_flapper"] / 10.0 <= 1.0
    assert 0.75 <= end["Q_A"] / L_MIN / 5.0 <= 1.0
    assert end["Q_A"] == pytest.approx(-end["Q_B"], rel=1e-3)


def test_guide_reference_shows_the_stiffened_load_step():
    """+10 % load at 0.1 s: the film first gives way, then the loop brings the table back
    up — the final sag is a small part of the largest one."""
    _, ref, _ = reference("HydrostaticGuide")
    h0 = ref["h_table"][ref["time"] <= 0.1][-1]
    dh = ref["h_table"] - h0
    assert dh.min() < -0.05e-6
    assert abs(dh[-1]) < 0.5 * abs(dh.min())


def test_axis_reference_moves_at_the_flow_over_the_area():
    """1 L/min into A and out of B: once moving, v_table = Q/A_A."""
    _, ref, _ = reference("FeedAxis")
    md = read_model_description(str(FMU_DIR / "FeedAxis.fmu"))
    area = float(next(v.start for v in md.modelVariables if v.name == "A_A"))
    late = ref["time"] > 0.8
    assert np.mean(ref["v_table"][late]) == pytest.approx(L_MIN / area, rel=0.02)
