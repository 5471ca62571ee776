"""HYDROSERVO_RERUN with several instances — the documented way to make an
unmodified host record: every recording of every instance is a file of its
own (X.<model>.<instance>.<pid>.<n>.rrd beside X.rrd), valid and complete,
in one fmpy process, in libcosim and across dask workers."""

import os
import sys

from conftest import FMU_DIR, REPO
from recording_util import read, verify

sys.path.insert(0, str(REPO / "scripts"))
import nc_axis_fmpy  # noqa: E402
import nc_axis_libcosim  # noqa: E402
import nc_axis_sweep  # noqa: E402

SSP = FMU_DIR / "NCAxis.ssp"
MODELS = ("ServoValve", "FeedAxis", "HydrostaticGuide")


def check_files(d, n_steps, per_model=1):
    files = sorted(d.glob("shared.*.rrd"))
    assert not (d / "shared.rrd").exists()
    for model in MODELS:
        mine = [f for f in files if f.name.startswith(f"shared.{model}.")]
        assert len(mine) == per_model, (model, [f.name for f in files])
    for f in files:
        code, text = verify(f)
        assert code == 0, (f.name, text)
        # complete: every communication point of the run is in it
        assert len(read(f)) >= n_steps, (f.name, len(read(f)))
    return files


def test_three_instances_in_one_fmpy_process(tmp_path, monkeypatch):
    monkeypatch.setenv("HYDROSERVO_RERUN", str(tmp_path / "shared.rrd"))
    nc_axis_fmpy.run(1e-3, 0.2, SSP)
    files = check_files(tmp_path, 200)
    assert all(f".{os.getpid()}." in f.name for f in files)


def test_three_instances_in_libcosim(tmp_path, monkeypatch):
    monkeypatch.setenv("HYDROSERVO_RERUN", str(tmp_path / "shared.rrd"))
    nc_axis_libcosim.run(1e-3, 0.2, SSP)
    check_files(tmp_path, 200)


def test_a_dask_sweep_keeps_every_run(tmp_path, monkeypatch):
    # the workers inherit the variable; each reuses its master (fmi2Reset), and
    # every run it records is a file of its own
    monkeypatch.setenv("HYDROSERVO_RERUN", str(tmp_path / "shared.rrd"))
    points = [{"axis.K_v": k} for k in (15.0, 20.0, 25.0, 30.0)]
    df = nc_axis_sweep.run_sweep(points, SSP, 0.2, 1e-3, n_workers=2, show_progress=False)
    assert len(df) == 4
    files = check_files(tmp_path, 200, per_model=4)
    # written by the workers, not by this process
    assert not any(f".{os.getpid()}." in f.name for f in files)
