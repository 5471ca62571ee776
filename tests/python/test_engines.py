"""The six archives and NCAxis.ssp in the engines engineers use beside fmpy:
OpenModelica's OMSimulator (co-simulation on its weakly coupled master,
model exchange on its CVODE) and Vico's ecos (the SSP).

Every engine runs in a child process (tests/python/engine_run.py); its own
console lines are read, and a warning or error line fails the test. Inputs
are stepped after initialisation (a start value is "it has always been so":
the FMU would start in that input's equilibrium).

OMSimulator is installed into .venv by scripts/test.sh from the wheel in
../shared/engines/ when that file exists; where it does not (a user's clone)
its tests are skipped, and test.sh says so once.
"""

import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest

from conftest import FMU_DIR, REPO

sys.path.insert(0, str(REPO / "scripts"))
import nc_axis_fmpy  # noqa: E402

ENGINE = REPO / "tests" / "python" / "engine_run.py"
SSP = FMU_DIR / "NCAxis.ssp"


def have(module):
    try:
        __import__(module)
        return True
    except ImportError:
        return False


needs_oms = pytest.mark.skipif(not have("OMSimulator"), reason=(
    "OMSimulator is not installed (its wheel is not on PyPI in a form that installs here: "
    "scripts/test.sh installs ../shared/engines/omsimulator-*.whl when present)"))

# what each engine prints about a problem (OMSimulator: "warning:"/"error:";
# ecos: spdlog's "[warning]"/"[error]"/"[critical]")
BAD_LINE = re.compile(r"^\s*(warning|error|fatal):|\[(warning|error|critical)\]", re.I)


def engine(*args, timeout=600):
    """Run engine_run.py in a child process; (its console lines, results)."""
    out = args[-1]
    r = subprocess.run([sys.executable, str(ENGINE), *map(str, args)], capture_output=True,
                       text=True, timeout=timeout, env={**os.environ, "PYTHONUNBUFFERED": "1"})
    lines = (r.stdout + r.stderr).splitlines()
    assert r.returncode == 0, "\n".join(lines[-30:])
    bad = [ln for ln in lines if BAD_LINE.search(ln)]
    assert not bad, "the engine complained:\n" + "\n".join(bad)
    return lines, dict(np.load(out))


# (archive, inputs stepped at T_STEP, outputs compared, stop)
T_STEP = 0.05
CASES = {
    "ServoValve": ([("i_diff", 0.005)], ["y_spool", "Q_A", "x_flapper"], 0.2),
    "HydrostaticGuide": ([("F_ext", 100.0)], ["h_table", "H_film", "P_pocket"], 0.3),
    "FeedAxis": ([("Q_A", 1e-5), ("Q_B", -1e-5)], ["x_table", "p_A", "v_table"], 0.3),
}


def archive(model, version):
    return FMU_DIR / ("fmi3" if version == 3 else "") / f"{model}.fmu"


def fmpy_cs(model, version, h=1e-3, start_values=None):
    """fmpy's slave stepped at h, the inputs set after the step ending at T_STEP."""
    from fmpy import extract, instantiate_fmu, read_model_description

    path = archive(model, version)
    md = read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    steps, outputs, stop = CASES[model]
    d = extract(str(path))
    fmu = instantiate_fmu(d, md, fmi_type="CoSimulation")
    get = fmu.getFloat64 if version == 3 else fmu.getReal
    set_ = fmu.setFloat64 if version == 3 else fmu.setReal
    for name, value in (start_values or {}).items():
        (fmu.setString if isinstance(value, str) else set_)([vr[name]], [value])
    if version == 3:
        fmu.enterInitializationMode(startTime=0.0)
    else:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    n = int(round(stop / h))
    t = np.arange(n + 1) * h
    y = np.empty((n + 1, len(outputs)))
    y[0] = get([vr[o] for o in outputs])
    for k in range(n):
        if abs(t[k] - T_STEP) < h / 2:
            set_([vr[s] for s, _ in steps], [v for _, v in steps])
        fmu.doStep(t[k], h)
        y[k + 1] = get([vr[o] for o in outputs])
    fmu.terminate()
    fmu.freeInstance()
    return t, y


def fmpy_me(model, version, solver="CVode", h=None, rtol=1e-9, start_values=None):
    """fmpy's Model Exchange run with the input step at T_STEP."""
    from fmpy import simulate_fmu

    steps, outputs, stop = CASES[model]
    names = [s for s, _ in steps]
    rows = [(0.0, *[0.0] * len(steps)), (T_STEP, *[0.0] * len(steps)),
            (T_STEP, *[v for _, v in steps]), (stop, *[v for _, v in steps])]
    signals = np.array(rows, dtype=[("time", np.float64)] + [(s, np.float64) for s in names])
    kw = dict(step_size=h, output_interval=h) if h else dict(output_interval=1e-3)
    r = simulate_fmu(str(archive(model, version)), fmi_type="ModelExchange", solver=solver,
                     relative_tolerance=rtol, stop_time=stop, input=signals, output=outputs,
                     start_values=start_values or {}, **kw)
    return r["time"], np.column_stack([r[o] for o in outputs])


def on(t_ref, y_ref, t):
    """y_ref at the times t (the last sample of a time: after an event)."""
    idx = np.searchsorted(t_ref, t + 1e-12, side="right") - 1
    return y_ref[idx]


def oms_single(model, version, system_type, tmp_path, start_values=None):
    """One archive in OMSimulator (1 = its master, 2 = its CVODE), the
    case's inputs stepped at T_STEP; the outputs every 1 ms."""
    steps, outputs, stop = CASES[model]
    _, res = engine("oms-fmu", archive(model, version), system_type, stop, 1e-3,
                    json.dumps([[T_STEP, s, v] for s, v in steps]), json.dumps(outputs),
                    json.dumps(start_values or {}), tmp_path / "oms.npz")
    return res


# the dither-averaged valve (docs/dither_averaging.md) under a 3 mA dither
AVERAGED = {"dither_amplitude": 3e-3, "dither_model": "averaged"}


@needs_oms
@pytest.mark.parametrize("version", [2, pytest.param(3, marks=pytest.mark.xfail(strict=True, reason=(
    "OMSimulator 3.0 with an FMI 3.0 archive does not pass the String parameter on: "
    "'warning: It is not allowed to provide a start value if initial=\"calculated\"' for "
    "dither_model, whose XML says initial=\"exact\"; the valve stays resolved")))])
def test_omsimulator_runs_the_dither_averaged_valve(version, tmp_path):
    """The String parameter reaches the FMU and both OMSimulator systems follow
    fmpy: its master as fmpy's slave, its CVODE as fmpy's CVode."""
    _, outputs, _ = CASES["ServoValve"]
    cs = oms_single("ServoValve", version, 1, tmp_path, AVERAGED)
    t_ref, y_ref = fmpy_cs("ServoValve", version, start_values=AVERAGED)
    for o, err in range_errors(cs, outputs, t_ref, y_ref, cs["time"] >= 0).items():
        assert err < 1e-8, f"FMI {version} {o}: OMSimulator vs fmpy {err:.2e} of range"
    # not the resolved valve: its spool ends elsewhere in its dither ripple
    _, y_res = fmpy_cs("ServoValve", version, start_values={"dither_amplitude": 3e-3})
    assert abs(y_ref[-1, 0] - y_res[-1, 0]) > 1e-7, "dither_model did not reach the FMU"
    me = oms_single("ServoValve", version, 2, tmp_path, AVERAGED)
    t_me, y_me = fmpy_me("ServoValve", version, start_values=AVERAGED)
    late = me["time"] > T_STEP + 5e-3
    for o, err in range_errors(me, outputs, t_me, y_me, late).items():
        assert err < 3e-3, f"FMI {version} {o}: OMSimulator CVODE vs fmpy CVode {err:.2e} of range"


def range_errors(res, outputs, t_ref, y_ref, mask):
    """{output: max |engine − reference| / the reference's range} over the
    engine's times where `mask`; every output must move."""
    t = res["time"][mask]
    errors = {}
    for j, o in enumerate(outputs):
        span = np.ptp(y_ref[:, j])
        assert span > 0, f"{o} does not move: the input step did not reach the FMU"
        errors[o] = np.max(np.abs(res[o][mask] - on(t_ref, y_ref[:, j], t))) / span
    return errors


@needs_oms
@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("model", list(CASES))
def test_omsimulator_co_simulation_matches_fmpy(model, version, tmp_path):
    _, outputs, stop = CASES[model]
    res = oms_single(model, version, 1, tmp_path)
    t_ref, y_ref = fmpy_cs(model, version)
    t = res["time"]
    assert t[-1] == pytest.approx(stop) and len(t) == len(t_ref)
    for o, err in range_errors(res, outputs, t_ref, y_ref, t >= 0).items():
        # measured: the valve bit for bit, the guide 5.8e-10, the axis 1.6e-11 of the range
        assert err < 1e-8, f"{model} FMI {version} {o}: OMSimulator vs fmpy {err:.2e} of range"


@needs_oms
@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("model", list(CASES))
def test_omsimulator_model_exchange_matches_fmpy_cvode(model, version, tmp_path):
    _, outputs, _ = CASES[model]
    res = oms_single(model, version, 2, tmp_path)
    t_ref, y_ref = fmpy_me(model, version)
    late = res["time"] > T_STEP + 5e-3  # away from the step, where the two solvers restart differently
    for o, err in range_errors(res, outputs, t_ref, y_ref, late).items():
        # measured <= 1.5e-3 of the range (two CVODEs; OMSimulator's takes the
        # input step without a restart, inside its 0.1 ms maximum step)
        assert err < 3e-3, f"{model} FMI {version} {o}: OMSimulator CVODE vs fmpy CVode {err:.2e} of range"


@pytest.fixture(scope="module")
def jacobi():
    r = nc_axis_fmpy.run(1e-3, 8.0, SSP, jacobi=True)
    return {k: v[1:] for k, v in r.items()}


@needs_oms
def test_omsimulator_runs_the_ssp_as_the_jacobi_master_does(jacobi, tmp_path):
    lines, r = engine("oms-ssp", SSP, 8.0, tmp_path / "oms.npz")
    # exactly the loop the physics has: none at initialisation (the axis
    # starts at rest, its outputs do not depend on the valve's flows) and
    # none in the weakly coupled system
    assert not [ln for ln in lines if "Alg. loop" in ln], "\n".join(lines)
    assert len(r["t"]) == len(jacobi["t"]) and r["t"][0] == pytest.approx(1e-3)
    dx = np.max(np.abs(r["x_table"] - jacobi["x_table"]))
    # measured 6.7e-10 m: OMSimulator couples like Jacobi
    assert dx < 1e-8, f"x_table: OMSimulator vs fmpy --jacobi {dx:.3e} m"
    # the SSD's parameters reached the FMUs: the move ends at 299.86 mm, not 300.83
    assert abs(r["x_table"][-1] - jacobi["x_table"][-1]) < 1e-8
    assert np.ptp(r["straightness_error"]) > 1e-6  # the waviness is there


@pytest.mark.skipif(not have("ecospy"), reason="ecospy is not installed (requirements.txt)")
def test_ecos_runs_the_ssp_with_every_parameter_set(jacobi, tmp_path):
    lines, r = engine("ecos-ssp", SSP, 8.0, tmp_path / "ecos.npz")
    assert len(r["t"]) == len(jacobi["t"])
    dx = np.max(np.abs(r["x_table"] - jacobi["x_table"]))
    # measured 2.4 um over the move: ecos also couples on the previous
    # point's outputs, but its step order within a point differs
    assert dx < 5e-6, f"x_table: ecos vs fmpy --jacobi {dx * 1e6:.2f} um"
    # with no parameter set applied the table would end at 300.83 mm and the film at 0.88 um
    assert abs(r["x_table"][-1] - jacobi["x_table"][-1]) < 5e-6
    assert r["H_film"].min() > 90e-6


def documented_euler_step(model, version):
    """The stable explicit-Euler step the FMU's documentation states."""
    import zipfile

    with zipfile.ZipFile(archive(model, version)) as z:
        page = z.read("documentation/index.html").decode()
    m = re.search(r'<span id="euler-step-max">([^<]+)</span>', page)
    assert m, f"{model}: the documentation states no explicit-Euler step"
    return float(m.group(1))


# Euler at half the stable step against CVode, max over the outputs, of
# their ranges (measured: valve 2.9e-2, guide 3.7e-4, axis 1.3e-1 — its
# lightly damped 32 Hz mode, which Euler near its limit under-damps —,
# massless guide 3.5e-3, the dither-averaged valve 2.3e-2): bounds at 1.4-1.7x
EULER_ACCURACY = {"ServoValve": 5e-2, "HydrostaticGuide": 1e-3, "FeedAxis": 0.2,
                  "HydrostaticGuide massless_spool": 5e-3, "ServoValve averaged": 4e-2}

# the guide's massless_spool option: its stable step (docs/model_exchange.md,
# MASSLESS_EULER_STEP_MAX in tests/me_stiffness.rs)
MASSLESS_EULER_STEP = 2.0e-4


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("model", list(CASES) + ["HydrostaticGuide massless_spool", "ServoValve averaged"])
def test_model_exchange_under_explicit_euler_at_half_the_documented_step(model, version):
    """A fixed-step explicit host (fmpy's Euler, which steps by output_interval)
    at half and a quarter of the documented stable step, with the input step:
    it follows CVode, and the error halves with the step (first order). The
    dither-averaged valve (3 mA) has the resolved valve's stable step; its
    reference is CVode at 1e-8 (at 1e-10 fmpy's CVode stops with "mxstep" after
    the input step: docs/dither_averaging.md)."""
    case = model
    model, _, option = model.partition(" ")
    rtol = 1e-10
    if option == "averaged":
        start, h, rtol = AVERAGED, documented_euler_step(model, version) / 2, 1e-8
    elif option:
        start, h = {option: True}, MASSLESS_EULER_STEP / 2
    else:
        start, h = {}, documented_euler_step(model, version) / 2
    t_ref, y_ref = fmpy_me(model, version, rtol=rtol, start_values=start)
    grid = np.arange(0.0, CASES[model][2] + 1e-9, 1e-3)
    errors = []
    for step in (h, h / 2):
        t, y = fmpy_me(model, version, solver="Euler", h=step, start_values=start)
        e = [np.max(np.abs(on(t, y[:, j], grid) - on(t_ref, y_ref[:, j], grid))) / np.ptp(y_ref[:, j])
             for j in range(y.shape[1])]
        errors.append(max(e))
    assert errors[0] < EULER_ACCURACY[case], f"{case}: Euler at {h:.2e} s is {errors[0]:.1e} of the range off CVode"
    ratio = errors[0] / errors[1]
    assert 1.6 < ratio < 2.5, f"{model}: error {errors[0]:.2e} -> {errors[1]:.2e} when the step halves (ratio {ratio:.2f})"


def averaged_ssp(tmp_path):
    """NCAxis.ssp with the valve's parameter set asking for dither_model = "averaged" (an SSV
    String binding beside its dither_amplitude), written to tmp_path."""
    import zipfile

    out = tmp_path / "NCAxisAveraged.ssp"
    amp = '<ssv:Parameter name="dither_amplitude">'
    with zipfile.ZipFile(SSP) as src, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "SystemStructure.ssd":
                ssd = data.decode()
                assert ssd.count(amp) == 1, "the valve's parameter set is not where it was"
                ssd = ssd.replace(amp, '<ssv:Parameter name="dither_model"><ssv:String value="averaged"/>'
                                       '</ssv:Parameter>\n                  ' + amp)
                data = ssd.encode()
            dst.writestr(item, data)
    return out


def at_rest(r):
    """The table's rest position (the mean over the last 0.1 s) and its ripple there [m]."""
    t, x = np.asarray(r["t"]), np.asarray(r["x_table"])
    last = x[t > t[-1] - 0.1]
    return last.mean(), np.ptp(last)


@pytest.fixture(scope="module")
def averaged_fmpy(tmp_path_factory):
    ssp = averaged_ssp(tmp_path_factory.mktemp("averaged"))
    return ssp, nc_axis_fmpy.run(1e-3, 8.0, ssp, jacobi=True)


def test_libcosim_and_ecos_run_the_dither_averaged_ssp(averaged_fmpy, jacobi, tmp_path):
    """The averaged valve through the SSP's own parameter binding (a String) in libcosim and
    ecos: both pass it on (the table rests without the resolved valve's 3.1 um ripple at 100 Hz)
    and rest where fmpy's Jacobi master puts it (measured: the same to 1 nm), within 1 um of the
    resolved system's rest position (measured 0.004 um with fmpy)."""
    import nc_axis_libcosim

    ssp, ref = averaged_fmpy
    x_ref, ripple_ref = at_rest(ref)
    x_res, ripple_res = at_rest(jacobi)
    assert ripple_ref < 0.05e-6 < 2e-6 < ripple_res, (ripple_ref, ripple_res)
    assert abs(x_ref - x_res) < 1e-6, (x_ref, x_res)
    runs = {"libcosim": nc_axis_libcosim.run(1e-3, 8.0, ssp=ssp)}
    if have("ecospy"):
        runs["ecos"] = engine("ecos-ssp", ssp, 8.0, tmp_path / "ecos.npz")[1]
    for name, r in runs.items():
        x, ripple = at_rest(r)
        assert ripple < 0.05e-6, f"{name}: the table still ripples {ripple * 1e6:.3f} um: resolved"
        assert abs(x - x_ref) < 0.05e-6, f"{name}: rests {(x - x_ref) * 1e6:.3f} um from fmpy's"


@needs_oms
@pytest.mark.xfail(strict=True, reason=(
    "OMSimulator 3.0 does not pass the SSP's String parameter binding (dither_model) to the "
    "FMU and says nothing: the valve stays resolved, the table ripples 3.1 um at rest"))
def test_omsimulator_runs_the_dither_averaged_ssp(averaged_fmpy, tmp_path):
    ssp, ref = averaged_fmpy
    _, r = engine("oms-ssp", ssp, 8.0, tmp_path / "oms.npz")
    x, ripple = at_rest(r)
    assert ripple < 0.05e-6, f"the table ripples {ripple * 1e6:.3f} um: the valve is resolved"
    assert abs(x - at_rest(ref)[0]) < 0.05e-6
