"""The coupled NC axis (valve -> axis -> guide) in two engines: the fmpy master
(scripts/nc_axis_fmpy.py) and the Rust demo (viewer, through the FMI ABI with
the `fmi` crate). Same trajectories; halving the step changes little."""

import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import FMU_DIR, REPO
from recording_util import viewer_binary

sys.path.insert(0, str(REPO / "scripts"))
import nc_axis_fmpy  # noqa: E402

STROKE = 0.5


@pytest.fixture(scope="module")
def fmpy_1ms():
    return nc_axis_fmpy.run(1e-3, 8.0, FMU_DIR)


def _rust_demo(tmp_path):
    viewer = viewer_binary()
    if viewer is None:
        pytest.fail("viewer binary missing: cargo build --release --workspace")
    r = subprocess.run([str(viewer), "demo", "--out", str(tmp_path), "--no-open"], capture_output=True,
                       text=True, timeout=600, env={**os.environ, "HYDROSERVO_FMU_DIR": str(FMU_DIR)})
    assert r.returncode == 0, r.stderr
    from rerun.experimental import RrdReader

    reader = RrdReader(str(tmp_path / "demo.rrd"))
    store = next(s for s in reader.recordings() if s.application_id == "hydroservo-demo")
    df = reader.stream(store=store).collect().reader(index="sim_time").to_pandas()
    col = "/demo/x_table:Scalars:scalars"
    sel = df[col].notna()
    t = df.loc[sel, "sim_time"].dt.total_seconds().to_numpy()
    x = np.array([v[0] for v in df.loc[sel, col]]) * 1e-3
    return t, x


def test_rust_demo_and_fmpy_master_give_the_same_trajectory(fmpy_1ms, tmp_path):
    t, x = _rust_demo(tmp_path)
    assert len(t) == len(fmpy_1ms["t"])
    assert np.allclose(t, fmpy_1ms["t"], atol=1e-9)
    dx = np.abs(x - fmpy_1ms["x_table"]).max()
    assert dx < 0.01 * STROKE, f"max |x_rust - x_fmpy| = {dx * 1e3:.4f} mm"
    # both engines call the same FMUs in the same order; what differs is only how the
    # host forms the communication points (k*h here, t += h in the Rust host), which
    # moves the valve's internal dither phase by round-off: a few nm at most
    assert dx < 1e-6, dx


def test_halving_the_communication_step_changes_the_move_by_less_than_one_percent(fmpy_1ms):
    fine = nc_axis_fmpy.run(0.5e-3, 8.0, FMU_DIR)
    x_fine = fine["x_table"][1::2]
    move = fmpy_1ms["x_table"].max() - fmpy_1ms["x_table"].min()
    dx = np.abs(x_fine - fmpy_1ms["x_table"]).max()
    assert dx < 0.01 * move, f"1 ms vs 0.5 ms: {dx * 1e6:.1f} um of a {move * 1e3:.1f} mm move"
    # and the guide's film, the stiff link's victim, too
    dh = np.abs(fine["H_film"][1::2] - fmpy_1ms["H_film"]).max()
    assert dh < 0.01 * 100e-6, dh
