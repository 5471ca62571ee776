"""A small parameter sweep of the NC axis on a dask LocalCluster (8 points,
two workers, one reused fmpy master each): results equal serial runs on fresh
instances, the table and plot are written, and the swept physics shows."""

import sys

import numpy as np
import pandas as pd
import pytest

from conftest import FMU_DIR, REPO

sys.path.insert(0, str(REPO / "scripts"))
import nc_axis_sweep  # noqa: E402

SSP = FMU_DIR / "NCAxis.ssp"
PARAMS = {"axis.K_v": [10.0, 20.0, 30.0, 40.0], "supply": [50e5, 70e5]}
STOP = 6.0


@pytest.fixture(scope="module")
def sweep():
    points = nc_axis_sweep.grid(PARAMS)
    df = nc_axis_sweep.run_sweep(points, SSP, STOP, 1e-3, n_workers=2, show_progress=False)
    return points, df


def test_dask_results_equal_serial_runs_on_fresh_instances(sweep):
    points, df = sweep
    assert len(points) == len(df) == 8
    serial = nc_axis_sweep.run_serial(points, SSP, STOP, 1e-3)
    for (_, row), ref in zip(df.iterrows(), serial):
        for m in nc_axis_sweep.METRICS:
            # fmi2Reset gives exactly the fresh instance's run
            assert row[m] == pytest.approx(ref[m], rel=1e-12, abs=1e-15), (m, row.to_dict(), ref)


def test_each_worker_reused_one_master(sweep):
    _, df = sweep
    per_worker = df.groupby("worker")["worker_run"]
    assert 1 <= df["worker"].nunique() <= 2
    # run counts on each worker are 1..n (one master, reset between points)
    for _, runs in per_worker:
        assert sorted(runs) == list(range(1, len(runs) + 1))
    assert df["worker_run"].max() >= 4


def test_the_sweep_shows_the_physics(sweep):
    _, df = sweep
    # following error at constant feed: e = v/(K_v * K_q(p_S)/K_q(design));
    # the valve's flow gain goes with sqrt(p_S) (orifice flow)
    v = 10e-3
    for _, row in df.iterrows():
        design = 70 * 98066.5
        expected = v / row["axis.K_v"] * np.sqrt(design / row["supply"])
        assert row["cruise_following_error"] == pytest.approx(expected, rel=0.05), row.to_dict()
    # the static error under the 500 N cut falls as 1/K_v (leakage compliance)
    lo = df[df["supply"] == 70e5].sort_values("axis.K_v")
    ratio = lo["final_position_error"].to_numpy() * lo["axis.K_v"].to_numpy()
    assert np.ptp(ratio) < 0.1 * ratio.mean(), ratio


def test_results_written_as_csv_parquet_and_png(sweep, tmp_path):
    _, df = sweep
    files = nc_axis_sweep.write(df, tmp_path / "sweep", PARAMS)
    csv, parquet, png = files
    back = pd.read_csv(csv)
    assert np.allclose(back["cruise_following_error"], df["cruise_following_error"])
    pq = pd.read_parquet(parquet)
    assert list(pq.columns) == list(df.columns) and len(pq) == 8
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000


def test_a_sweep_runs_on_a_cluster_given_by_its_scheduler_address():
    from distributed import LocalCluster

    points = nc_axis_sweep.grid({"axis.K_v": [15.0, 25.0]})
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        df = nc_axis_sweep.run_sweep(points, SSP, 2.0, 1e-3, scheduler=cluster.scheduler_address,
                                     show_progress=False)
        # the cluster is the caller's: still up after the sweep
        assert cluster.status.name == "running"
    serial = nc_axis_sweep.run_serial(points, SSP, 2.0, 1e-3)
    assert list(df["worker_run"]) == [1, 2]
    for (_, row), ref in zip(df.iterrows(), serial):
        assert row["cruise_following_error"] == pytest.approx(ref["cruise_following_error"], rel=1e-12)


def test_tolerance_study_samples_a_latin_hypercube_around_the_ssp_nominal():
    import ssp_system

    system = ssp_system.load(SSP)
    tol = {"valve.dither_amplitude": 0.2, "axis.bulk_modulus": 0.1}
    pts = nc_axis_sweep.tolerance_points(system, tol, 8, seed=3)
    assert pts == nc_axis_sweep.tolerance_points(system, tol, 8, seed=3)  # reproducible
    # nominal: the SSP's binding (3 mA dither), else the FMU's start (1.4 GPa)
    for name, x0 in (("valve.dither_amplitude", 3e-3), ("axis.bulk_modulus", 1.4e9)):
        assert nc_axis_sweep.nominal(system, name) == pytest.approx(x0)
        u = np.array([(p[name] / x0 - 1) / tol[name] for p in pts])  # in [-1, 1]
        assert np.all(np.abs(u) <= 1)
        # one sample in each of the 8 strata
        assert sorted(np.floor((u + 1) / 2 * 8).astype(int)) == list(range(8))
    with pytest.raises(ssp_system.CouplingError, match="no variable 'bulk'"):
        nc_axis_sweep.nominal(system, "axis.bulk")


def test_tolerance_study_on_dask_shows_which_tolerance_matters(tmp_path):
    import ssp_system

    system = ssp_system.load(SSP)
    tol = {"supply": 0.1, "axis.bulk_modulus": 0.2}
    pts = nc_axis_sweep.tolerance_points(system, tol, 8, seed=1)
    df = nc_axis_sweep.run_sweep(pts, SSP, 2.0, 1e-3, n_workers=2, show_progress=False)
    # the cruise following error goes with 1/sqrt(p_S) (valve flow gain) and not
    # with the oil's bulk modulus (a steady cruise does not compress the oil)
    k = df["cruise_following_error"] * np.sqrt(df["supply"])
    assert np.ptp(k) < 0.02 * k.mean(), k.to_numpy()
    assert np.ptp(df["cruise_following_error"]) > 0.05 * df["cruise_following_error"].mean()
    png = nc_axis_sweep.write(df, tmp_path / "tol", tol, tolerance=True)[2]
    assert png.stat().st_size > 20_000
