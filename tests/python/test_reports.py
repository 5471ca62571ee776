"""`viewer report valve|guide|all`: the test reports.

- the files: one self-contained HTML per model (well-formed XML, no external URL,
  no script), the CSV of every plot, summary.csv, the .rrd of the runs;
- the report's numbers for the default FMUs agree with the physics tests' own
  measurements of the same quantities (the same procedure through fmpy);
- the page renders in headless Chromium with its plots drawn;
- `--set` changes the design under test; bad arguments are refused with a
  message that names what is wrong.
"""

import csv
import os
import pathlib
import re
import shutil
import subprocess
import time
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from conftest import FMU_DIR, MA, REPO
from recording_util import viewer_binary

MODELS = ["ServoValve", "HydrostaticGuide"]


def run_viewer(*args, check=True):
    env = {**os.environ, "HYDROSERVO_FMU_DIR": str(FMU_DIR)}
    r = subprocess.run([str(viewer_binary()), *args], capture_output=True, text=True, env=env, timeout=600)
    if check:
        assert r.returncode == 0, r.stderr
    return r


@pytest.fixture(scope="module")
def reports(tmp_path_factory):
    out = tmp_path_factory.mktemp("reports")
    t = time.perf_counter()
    r = run_viewer("report", "all", "--out", str(out))
    print(f"\nreport all: {time.perf_counter() - t:.1f} s\n{r.stdout}")
    return out


def summary(out, model):
    with open(out / f"{model}-report" / "summary.csv") as f:
        return {row["key"]: float(row["value"]) for row in csv.DictReader(f)}


@pytest.mark.parametrize("model", MODELS)
def test_report_files_are_complete_and_self_contained(reports, model):
    html = (reports / f"{model}-report.html").read_text()
    assert html.startswith("<!DOCTYPE html>")
    # well-formed: the page parses as XML (polyglot XHTML)
    root = ET.fromstring(html.split("\n", 1)[1])
    svgs = root.findall(".//{http://www.w3.org/2000/svg}svg")
    csvs = sorted((reports / f"{model}-report").glob("*.csv"))
    assert len(svgs) >= 5 and len(csvs) == len(svgs) + 1  # + summary.csv
    # self-contained: the only URLs are XML namespace names
    urls = set(re.findall(r"https?://[^\s\"'<>]+", html))
    assert urls <= {"http://www.w3.org/2000/svg", "http://www.w3.org/1999/xhtml"}, urls
    assert "<script" not in html and "<link" not in html and "src=" not in html
    # the header: the FMU's instantiation token and the date
    guid = re.search(r'guid="([^"]+)"', (REPO / "modelDescription" / f"{model}.xml").read_text()).group(1)
    assert guid in html
    assert re.search(r"\d{4}-\d\d-\d\d \d\d:\d\d UTC", html)
    # every plot's data is in its CSV: series,x,y rows with finite numbers
    for path in csvs:
        if path.name == "summary.csv":
            continue
        rows = path.read_text().splitlines()
        assert rows[0].startswith("# ") and rows[1].startswith('"series",')
        vals = np.array([[float(x) for x in r.rsplit(",", 2)[1:]] for r in rows[2:]])
        assert len(vals) >= 5 and np.isfinite(vals).all(), path
    rrd = reports / f"{model}-report.rrd"
    assert rrd.stat().st_size > 10_000
    rerun = shutil.which("rerun", path=str(REPO / ".venv" / "bin")) or shutil.which("rerun")
    if rerun:
        v = subprocess.run([rerun, "rrd", "verify", str(rrd)], capture_output=True, text=True)
        assert v.returncode == 0, v.stderr


def test_valve_report_agrees_with_the_physics_tests(reports, servo_md, servo_unzipped, servo_vr):
    """Same quantities measured by the physics tests' own helpers through fmpy."""
    from servo_sim import Servo, whole_period_mean
    from conftest import KGF_CM2
    s = summary(reports, "ServoValve")
    ps = 70 * KGF_CM2
    start = {"p_S": ps, "p_T": 0.0, "p_A": ps / 2, "p_B": ps / 2}

    def flow(i, dither):
        st = dict(start, dither_amplitude=3 * MA if dither else 0.0)
        with Servo(servo_md, servo_unzipped, servo_vr, start=st, outputs=("Q_A",)) as v:
            t, o = v.hold(i, 1.0, 5e-4)
        return whole_period_mean(t, o[:, 0], 100.0, 0.5)

    q_lin = 1.5 / 20 * 0.5 * (flow(20 * MA, True) - flow(-20 * MA, True))
    # the same steps through the same binary: the same numbers (to rounding)
    assert s["flow_1p5mA_plain"] == pytest.approx(flow(1.5 * MA, False) / q_lin, rel=1e-9)
    assert s["flow_1p5mA_dither"] == pytest.approx(flow(1.5 * MA, True) / q_lin, rel=1e-9)
    # Fig. 9: the physics test's loop (slow ±20 mA triangle, 2 s period, 1 ms steps, the
    # widest gap between the branches over the middle half of the travel)
    h, period = 1e-3, 2.0
    tm = (np.arange(2500) + 0.5) * h
    ph = (tm / period) % 1.0
    i = 20 * MA * np.where(ph < 0.25, 4 * ph, np.where(ph < 0.75, 2 - 4 * ph, 4 * ph - 4))
    with Servo(servo_md, servo_unzipped, servo_vr, start=start, outputs=("x_flapper",)) as v:
        _, o = v.run(i, h)
    sel = tm > period / 4
    ii, xx = i[sel], o[sel, 0]
    di = np.gradient(ii)
    levels = np.linspace(-0.5, 0.5, 41) * np.max(np.abs(xx))

    def current_at(mask):
        order = np.argsort(xx[mask])
        return np.interp(levels, xx[mask][order], ii[mask][order])

    width = 100 * np.max(current_at(di > 0) - current_at(di < 0)) / (20 * MA)
    # (the report reads each branch at its first crossing of a level, numpy interpolates
    # the branch sorted by x: the same for monotone branches)
    assert s["flapper_hysteresis"] == pytest.approx(width, rel=1e-6), (s["flapper_hysteresis"], width)
    # the paper's figures (the physics tests' bounds)
    assert 3.0 <= s["flapper_hysteresis"] <= 7.0
    assert 360.0 <= s["flapper_peak"] <= 440.0
    assert 80.0 <= s["f_minus3db_90"] <= 130.0
    assert s["flow_1p5mA_plain"] < 0.25 < 0.5 < s["flow_1p5mA_dither"]
    assert s["sqrt_ps_spread"] <= 2.0
    # ISO figures consistent with each other: the dead band shrinks with dither,
    # the normal gain is the rated flow over the rated current within 10 %
    assert s["dead_band_dither"] < 0.5 * s["dead_band_plain"]
    assert s["flow_gain_dither"] == pytest.approx(s["rated_flow"] / 20.0, rel=0.10)
    assert abs(s["symmetry_dither"]) < 5.0 and s["linearity_dither"] < 5.0


def test_guide_report_agrees_with_the_physics_tests(reports, guide_fmu):
    from guide_sim import Guide
    s = summary(reports, "HydrostaticGuide")

    def film_change(closed, f):
        with Guide(guide_fmu, booleans={"closed_loop": closed}, outputs=("H_film",)) as g:
            _, o = g.hold(0.2, 1e-3)
            before = o["H_film"][-1]
            _, o = g.hold(1.5, 1e-3, F_ext=f)
        return o["H_film"][-1] - before

    w = 43.1 * 9.80665
    for frac, key in [(0.1, "10"), (1.0, "100")]:
        dc, do = film_change(True, frac * w), film_change(False, frac * w)
        assert s[f"dH_closed_{key}"] == pytest.approx(dc * 1e6, rel=1e-6)
        assert s[f"dH_held_{key}"] == pytest.approx(do * 1e6, rel=1e-6)
    assert s["stiffening_10"] == pytest.approx(s["stiffening_linear"], rel=0.20)
    assert s["stiffening_10"] > s["stiffening_50"] > s["stiffening_100"] > 1.0
    assert s["bode_worst_db"] < 1.0
    r = s["stiffening_linear"]  # 1 + K1/C: the closed loop follows z_ref by K1/(C + K1)
    assert s["zref_final"] == pytest.approx((r - 1) / r, rel=0.02)


def test_report_renders_in_headless_chromium(reports, tmp_path):
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        pytest.fail("chromium not installed (scripts/test.sh installs it: apt-get install chromium)")
    import matplotlib.image as mpimg
    for model in MODELS:
        png = tmp_path / f"{model}.png"
        subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                        f"--screenshot={png}", "--window-size=1200,2400",
                        (reports / f"{model}-report.html").as_uri()],
                       capture_output=True, timeout=120, check=True)
        img = mpimg.imread(str(png))[:, :, :3]
        assert img.std() > 0.05, f"{model}: blank page"
        # the first series colour of the plots (31, 100, 200) is drawn
        blue = np.all(np.abs(img - np.array([31, 100, 200]) / 255) < 0.03, axis=2)
        assert blue.sum() > 500, f"{model}: no plotted line on the first screen"


def test_set_changes_the_design_and_bad_arguments_are_refused(tmp_path):
    """`all --fmu X.fmu` reports X's model only; --set applies to every test of it."""
    r = run_viewer("report", "all", "--fmu", str(FMU_DIR / "HydrostaticGuide.fmu"), "--out", str(tmp_path),
                   "--set", "closed_loop=false", check=False)
    assert r.returncode == 0, r.stderr
    assert not (tmp_path / "ServoValve-report.html").exists()
    s = summary(tmp_path, "HydrostaticGuide")
    # with the loop open "closed loop" is the held spool: no stiffening
    assert s["stiffening_10"] == pytest.approx(1.0, abs=1e-9)
    html = (tmp_path / "HydrostaticGuide-report.html").read_text()
    assert "closed_loop = false" in html
    for args, words in [
        (["report", "valve", "--set", "no_such_thing=1"], ["no_such_thing", "no reported FMU"]),
        (["report", "valve", "--set", "i_coercive=1kg"], ["i_coercive", "mA"]),
        (["report", "valve", "--fmu", str(tmp_path / "missing.fmu")], ["missing.fmu"]),
        (["report", "pump"], ["unknown report", "valve|guide|all"]),
        (["report", "valve", "--fmu", str(FMU_DIR / "HydrostaticGuide.fmu")], ["HydrostaticGuide", "ServoValve"]),
    ]:
        r = run_viewer(*args, "--out", str(tmp_path / "x"), check=False)
        assert r.returncode != 0
        for w in words:
            assert w in r.stderr, (args, r.stderr)
