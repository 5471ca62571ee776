"""The coupled NC axis (valve -> axis -> guide, target/fmu/NCAxis.ssp) in three
engines: the fmpy master (scripts/nc_axis_fmpy.py, Gauss-Seidel), libcosim
(scripts/nc_axis_libcosim.py, loading the SSP itself; Jacobi) and the Rust
demo (viewer, through the FMI ABI with the `fmi` crate, Gauss-Seidel). Same
trajectories and timing; halving the step changes little; the stiff link."""

import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import FMU_DIR, REPO
from recording_util import read, series, verify, viewer_binary

sys.path.insert(0, str(REPO / "scripts"))
import nc_axis_fmpy  # noqa: E402
import nc_axis_libcosim  # noqa: E402

SSP = FMU_DIR / "NCAxis.ssp"
STROKE = 0.5
H = 1e-3
X0, TARGET = 0.25, 0.30


@pytest.fixture(scope="module")
def fmpy_gs():
    r = nc_axis_fmpy.run(H, 8.0, SSP)
    # the initial point is not in the libcosim and Rust series
    return {k: v[1:] for k, v in r.items()}


@pytest.fixture(scope="module")
def libcosim():
    return nc_axis_libcosim.run(H, 8.0, SSP)


@pytest.fixture(scope="module")
def rust_demo(tmp_path_factory):
    out = tmp_path_factory.mktemp("demo")
    viewer = viewer_binary()
    if viewer is None:
        pytest.fail("the hydroservo command (the viewer crate) is missing: cargo build --release --workspace")
    r = subprocess.run([str(viewer), "demo", "--out", str(out), "--no-open"], capture_output=True,
                       text=True, timeout=600, env={**os.environ, "HYDROSERVO_FMU_DIR": str(FMU_DIR)})
    assert r.returncode == 0, r.stderr
    # one merged, valid file (merged in-process: no Rerun CLI needed) and no parts left
    assert sorted(p.name for p in out.iterdir()) == ["demo.rrd"]
    code, msg = verify(out / "demo.rrd")
    assert code == 0, msg
    from rerun.experimental import RrdReader

    reader = RrdReader(str(out / "demo.rrd"))
    assert {s.application_id for s in reader.recordings()} == {
        "ServoValve", "FeedAxis", "HydrostaticGuide", "hydroservo-demo"}
    store = next(s for s in reader.recordings() if s.application_id == "hydroservo-demo")
    df = reader.stream(store=store).collect().reader(index="sim_time").to_pandas()
    res = {}
    for key, scale in (("x_table", 1e-3), ("H_film", 1e-6)):
        col = f"/demo/{key}:Scalars:scalars"
        sel = df[col].notna()
        res.setdefault("t", df.loc[sel, "sim_time"].dt.total_seconds().to_numpy())
        res[key] = np.array([v[0] for v in df.loc[sel, col]]) * scale
    res["summary"] = r.stdout
    return res


def crossing_times(t, x, fractions=(0.1, 0.5, 0.9, 0.99)):
    """When the table first passes each fraction of the 50 mm move."""
    return np.array([t[np.argmax(x >= X0 + f * (TARGET - X0))] for f in fractions])


@pytest.mark.parametrize("engine", ["libcosim", "rust_demo"])
def test_engines_give_the_same_trajectory_and_timing(engine, fmpy_gs, request):
    other = request.getfixturevalue(engine)
    assert np.allclose(other["t"], fmpy_gs["t"], atol=1e-9), "different communication points"
    dx = np.abs(other["x_table"] - fmpy_gs["x_table"]).max()
    assert dx < 0.01 * STROKE, f"max |x_{engine} - x_fmpy| = {dx * 1e3:.4f} mm"
    # what the engines differ in: libcosim steps all FMUs on the previous step's
    # outputs (Jacobi; one step more delay in the valve flow), and forms t from
    # integer nanoseconds, which moves the valve's dither phase by round-off
    # and so its stick-slip instants: a few um of a 50 mm move
    assert dx < 20e-6, f"{engine}: {dx * 1e6:.2f} um"
    dh = np.abs(other["H_film"] - fmpy_gs["H_film"]).max()
    assert dh < 1e-6, f"{engine}: film differs by {dh * 1e6:.3f} um"
    dt = np.abs(crossing_times(other["t"], other["x_table"])
                - crossing_times(fmpy_gs["t"], fmpy_gs["x_table"]))
    assert dt.max() <= H + 1e-9, f"{engine}: crossing times differ by {dt} s"


def test_rust_demo_is_the_same_gauss_seidel_master(rust_demo, fmpy_gs):
    # both run the SSP's FMUs in the same order with the same parameters, the
    # same initialisation sweeps and communication points t0 + k*h: the same
    # numbers, up to the recording's round trip through mm
    dx = np.abs(rust_demo["x_table"] - fmpy_gs["x_table"]).max()
    assert dx < 1e-12, dx
    assert "overshoot" in rust_demo["summary"] and "positioning time" in rust_demo["summary"]


def test_libcosim_runs_the_jacobi_algorithm(libcosim, fmpy_gs):
    # the fmpy master in Jacobi mode reproduces libcosim closely, closer than
    # the Gauss-Seidel run does (its extra one-step delay shows in i_cmd)
    ja = nc_axis_fmpy.run(H, 8.0, SSP, jacobi=True)
    d_ja = np.abs(ja["H_film"][1:] - libcosim["H_film"]).max()
    d_gs = np.abs(fmpy_gs["H_film"] - libcosim["H_film"]).max()
    assert d_ja < 0.1 * d_gs, (d_ja, d_gs)


@pytest.mark.parametrize("engine", ["fmpy", "libcosim"])
def test_halving_the_communication_step_changes_the_results_by_less_than_one_percent(engine, fmpy_gs,
                                                                                   libcosim):
    coarse, fine = ((fmpy_gs, nc_axis_fmpy.run(H / 2, 8.0, SSP)) if engine == "fmpy"
                    else (libcosim, nc_axis_libcosim.run(H / 2, 8.0, SSP)))
    k = 2 if engine == "libcosim" else 3  # fine series: libcosim from t = h/2, fmpy from 0
    x_fine = fine["x_table"][k - 1::2]
    assert np.allclose(fine["t"][k - 1::2], coarse["t"], atol=1e-9)
    move = coarse["x_table"].max() - coarse["x_table"].min()
    dx = np.abs(x_fine - coarse["x_table"]).max()
    assert dx < 0.01 * move, f"{H} vs {H / 2} s: {dx * 1e6:.1f} um of a {move * 1e3:.1f} mm move"
    # the following error (what the P loop makes of the coupling) within 1 % too
    e_c = coarse["following_error"]
    e_f = fine["following_error"][k - 1::2]
    assert np.abs(e_f - e_c).max() < 0.01 * np.abs(e_c).max()
    # and the guide's film
    dh = np.abs(fine["H_film"][k - 1::2] - coarse["H_film"]).max()
    assert dh < 0.01 * 100e-6, dh


def test_the_valve_cylinder_pressure_flow_exchange_is_the_stiff_link():
    """A full-speed move (i_cmd saturated at 20 mA, valve wide open): the
    chambers' pressure-flow time constant tau = V/(beta*K_c) is ~10 ms there
    (docs/feed_axis.md), and the explicit exchange of p and Q across the FMU
    boundary is unstable once h exceeds ~1.5 tau; at 1 ms it is accurate."""
    outs = nc_axis_fmpy.OUTPUTS + [("p_A", "axis", "p_A")]
    fast = {"axis.feed_rate": 0.3, "axis.accel": 5.0, "axis.x_target": 0.45}
    m = nc_axis_fmpy.Master(SSP)
    try:
        ref = m.run(1.05, 0.25e-3, fast, outs)
        runs = {h: m.run(1.05, h, fast, outs) for h in (1e-3, 15e-3)}
    finally:
        m.close()
    cruise = (ref["t"] > 0.3) & (ref["t"] < 0.8)
    assert (ref["i_cmd"][cruise] > 19.9e-3).all(), "the move must saturate the valve current"
    ripple = {h: np.ptp(r["p_A"][(r["t"] > 0.3) & (r["t"] < 0.8)]) for h, r in runs.items()}
    ref_ripple = np.ptp(ref["p_A"][cruise])
    assert ripple[1e-3] < 2 * ref_ripple + 0.5e5, (ripple, ref_ripple)
    x1 = runs[1e-3]["x_table"]
    assert np.abs(x1 - ref["x_table"][::4]).max() < 0.2e-3
    # 15 ms: the chamber pressure swings by tens of bar (oscillating exchange)
    assert ripple[15e-3] > 20e5, ripple


def test_the_fmus_record_to_rerun_inside_libcosim(tmp_path):
    """The logging layer needs nothing from the host: libcosim sets the String
    parameters from its parameter overrides, the FMUs write their recordings,
    and those hold what libcosim's own observer saw."""
    rec = {c: tmp_path / f"{c}.rrd" for c in ("axis", "guide")}
    r = nc_axis_libcosim.run(H, 0.5, SSP, parameters={f"{c}.rerun_recording": str(p) for c, p in rec.items()})
    for p in rec.values():
        code, out = verify(p)
        assert code == 0, out
    t, x_mm = series(read(rec["axis"]), "/axis/table/x")
    x = np.asarray(x_mm) * 1e-3  # recorded in the display unit mm
    # one row per communication point, the initial point included
    assert len(t) == len(r["t"]) + 1 and abs(t[-1] - 0.5) < 1e-9
    assert np.abs(x[1:] - r["x_table"]).max() < 1e-9
    t, h_um = series(read(rec["guide"]), "/guide/film/H")
    assert np.abs(np.asarray(h_um)[1:] * 1e-6 - r["H_film"]).max() < 1e-12


def demo_figures(summary):
    """The Rust demo's printed figures: positioning time [s], final position error, steady
    following error, straightness over the waviness and its peak after the cut, film range [um]."""
    import re

    def num(pattern):
        m = re.search(pattern, summary)
        assert m, f"{pattern!r} not in the demo's summary:\n{summary}"
        return [float(g) for g in m.groups()]

    (t_pos,) = num(r"positioning time ([0-9.]+) s")
    (final,) = num(r"final position error ([0-9.-]+) um")
    (follow,) = num(r"steady following error ([0-9.-]+) um")
    straight, peak = num(r"waviness ([0-9.]+) um; peak ([0-9.]+) um")
    film = num(r"film thickness ([0-9.]+) \.\. ([0-9.]+) um")
    return {"positioning time": t_pos, "final position error": final, "following error": follow,
            "straightness": straight, "straightness peak": peak, "film min": film[0], "film max": film[1]}


def test_the_dither_averaged_valve_gives_the_demos_figures(rust_demo, tmp_path):
    """NCAxis.ssp with the valve's dither_model = averaged against the SSP's resolved valve
    (docs/dither_averaging.md): the table's rest position (the mean over the last 0.1 s: the
    resolved valve's dither moves the table 3.1 um peak to peak at 100 Hz) within 1 um, measured
    0.01 um (2.2 um while the averaged spool's ripple was the describing function's, 24 % too
    large); positioning time within 10 ms (measured 3 ms; the resolved table's own +-1.6 um ripple
    blurs its crossing of the 10 um band by +-7.5 ms at the 0.21 um/ms creep there), following
    error within 1 % (measured 0.22 %; halving the step 0.07 %, libcosim 0.5 %) and the film and
    straightness within 0.1 um (halving the step: 0.22 um over the move)."""
    r = subprocess.run([str(viewer_binary()), "demo", "--out", str(tmp_path), "--no-open",
                        "--no-fmu-recording", "--set", "valve.dither_model=averaged"],
                       capture_output=True, text=True, timeout=600,
                       env={**os.environ, "HYDROSERVO_FMU_DIR": str(FMU_DIR)})
    assert r.returncode == 0, r.stderr
    res, avg = demo_figures(rust_demo["summary"]), demo_figures(r.stdout)
    gap = {k: avg[k] - res[k] for k in res}
    assert abs(gap["final position error"]) < 1.0, (res, avg)
    assert abs(gap["positioning time"]) <= 0.010, (res, avg)
    assert abs(gap["following error"]) < 0.01 * abs(res["following error"]), (res, avg)
    for k in ("straightness", "straightness peak", "film min", "film max"):
        assert abs(gap[k]) < 0.1, (k, res, avg)
    # the rest position is the resolved run's mean, not one sample of its ripple
    assert "ripple there 3." in rust_demo["summary"], rust_demo["summary"]
