"""Parameter sweeps and tolerance studies of the NC axis (NCAxis.ssp) on dask.

Each point is one run of the coupled system through the fmpy master
(`nc_axis_fmpy.Master`) with some start values overridden. Every dask worker
holds one master — three FMU instances — for the whole sweep and reuses it
with fmi2Reset between points; the SSP archive travels to the workers with
the worker plugin, so a real cluster needs only fmpy/numpy installed.

    # 3 x 3 grid on a LocalCluster (2 workers), results in sweep.csv/.parquet/.png
    .venv/bin/python scripts/nc_axis_sweep.py --param axis.K_v=10,20,30 \\
        --param supply=50e5,60e5,70e5 --stop 8 --out sweep
    # on a running cluster
    .venv/bin/python scripts/nc_axis_sweep.py --scheduler tcp://10.0.0.5:8786 ...

    # tolerance study: 32 Latin-hypercube samples within +-10 % / +-40 % of nominal
    .venv/bin/python scripts/nc_axis_sweep.py --tol axis.bulk_modulus=10% \\
        --tol valve.i_coercive=40% --samples 32 --out tolerance

`--param NAME=v1,v2,...` sweeps a start value (component.variable, SI units);
several --param give the full grid. `supply` is the supply pressure: it sets
the valve's p_S and the axis's initial chamber pressure p_init = p_S/2
together. `--tol NAME=10%` draws the points instead, uniformly within the
tolerance around the SSP's nominal value (valve hysteresis `valve.i_coercive`,
`axis.bulk_modulus`, `supply`, ...); the plot is then a histogram per metric.
`--set NAME=VALUE` gives every point the same start value, a String too:
`--set valve.dither_model=averaged` runs the sweep on the dither-averaged valve.

Per point (the metrics of `cargo run -p viewer -- demo`): cruise following
error, final position error, positioning time, overshoot, film range, table
straightness error, peak current.
"""

import argparse
import itertools
import pathlib
import shutil
import sys
import tempfile
import time

import numpy as np
from distributed import WorkerPlugin

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import nc_axis_fmpy  # noqa: E402
import ssp_system  # noqa: E402

OUTPUTS = nc_axis_fmpy.OUTPUTS + [("x_ref", "axis", "x_ref"), ("v_ref", "axis", "v_ref")]
METRICS = ["cruise_following_error", "final_position_error", "positioning_time", "overshoot",
           "film_min", "film_max", "straightness_max", "i_cmd_peak"]


def expand(point):
    """Pseudo-parameters -> start values of the components."""
    out = {}
    for k, v in point.items():
        if k == "supply":
            out["valve.p_S"] = v
            out["axis.p_init"] = v / 2
        else:
            out[k] = v
    return out


REST_WINDOW = 0.1  # [s] ten periods of the paper's 100 Hz dither (viewer/src/demo.rs alike)


def metrics(r, target, feed_rate, t_cut):
    """The demo's summary figures of one run (SI units)."""
    t, x = r["t"], r["x_table"]
    cruise = (np.abs(r["v_ref"] - feed_rate) < 1e-9) & (t < t_cut)
    # where the table rests: the mean over the last REST_WINDOW (the resolved valve's 100 Hz
    # dither moves it by a few um; one sample would depend on the dither's phase), as the demo
    x_end = x[t > t[-1] - REST_WINDOW].mean() if t[-1] - t[0] > 2 * REST_WINDOW else x[-1]
    off = np.nonzero(np.abs(x - x_end) > 10e-6)[0]
    settle = t[off[-1]] if len(off) else t[0]
    late = t > min(0.5, t[-1] / 2)  # after the start-up transient
    return {
        "cruise_following_error": float(r["following_error"][cruise].mean()) if cruise.any() else np.nan,
        "final_position_error": float(target - x_end),
        "positioning_time": float(settle),
        "overshoot": float(max(0.0, x.max() - target)),
        "film_min": float(r["H_film"][late].min()),
        "film_max": float(r["H_film"][late].max()),
        "straightness_max": float(np.abs(r["straightness_error"][late]).max()),
        "i_cmd_peak": float(np.abs(r["i_cmd"]).max()),
    }


def simulate(master, point, stop, h):
    """One point on `master` (reset and reused)."""
    values = expand(point)
    r = master.run(stop, h, values, OUTPUTS)
    get = lambda name: float(values.get(f"axis.{name}", master.system.nominal(f"axis.{name}")))  # noqa: E731
    return metrics(r, get("x_target"), get("feed_rate"),
                   get("t_cut_step") if get("F_cut_step") != 0 else np.inf)


class MasterPlugin(WorkerPlugin):
    """Dask worker plugin: one fmpy master per worker, made from the SSP
    archive's bytes on the worker's own disk, reused for every point."""

    name = "ncaxis-master"

    def __init__(self, ssp_bytes):
        self.ssp_bytes = ssp_bytes

    def setup(self, worker):
        d = pathlib.Path(tempfile.mkdtemp(prefix="ncaxis_"))
        (d / "NCAxis.ssp").write_bytes(self.ssp_bytes)
        worker.ncaxis_dir = d
        worker.ncaxis_master = nc_axis_fmpy.Master(d / "NCAxis.ssp")
        worker.ncaxis_runs = 0

    def teardown(self, worker):
        m = getattr(worker, "ncaxis_master", None)
        if m is not None:
            m.close()
            worker.ncaxis_master = None
        shutil.rmtree(getattr(worker, "ncaxis_dir", ""), ignore_errors=True)


def _worker_task(point, stop, h):
    from distributed import get_worker

    w = get_worker()
    w.ncaxis_runs += 1
    res = simulate(w.ncaxis_master, point, stop, h)
    res["worker"] = w.address
    res["worker_run"] = w.ncaxis_runs
    return res


def grid(params):
    """{"axis.K_v": [10, 20], ...} -> list of point dicts (full grid)."""
    names = list(params)
    return [dict(zip(names, combo)) for combo in itertools.product(*(params[n] for n in names))]


def nominal(system, name):
    """The SSP's value of a (pseudo-)parameter: its binding, else the FMU's start."""
    return float(system.nominal("valve.p_S" if name == "supply" else name))


def tolerance_points(system, tolerances, n, seed=0):
    """A tolerance study: {"axis.bulk_modulus": 0.1, ...} (relative half-widths)
    -> n points, each parameter uniform in nominal*(1 +- tol) by Latin hypercube
    sampling (its range cut into n strata, one sample in each, the strata
    shuffled independently per parameter; seeded, so reproducible)."""
    rng = np.random.default_rng(seed)
    cols = {}
    for name, tol in tolerances.items():
        x0 = nominal(system, name)
        u = (rng.permutation(n) + rng.random(n)) / n
        cols[name] = x0 * (1.0 + tol * (2.0 * u - 1.0))
    return [{k: float(v[i]) for k, v in cols.items()} for i in range(n)]


def run_sweep(points, ssp=nc_axis_fmpy.SSP, stop=8.0, h=1e-3, scheduler=None, n_workers=2,
              show_progress=True):
    """Run `points` on dask; returns a pandas DataFrame (one row per point, in
    order: the point's values, the metrics, the worker and its run count)."""
    import cloudpickle
    import pandas as pd
    from distributed import Client, LocalCluster, progress

    # check the coupling here, before anything is shipped to workers
    ssp_system.load(ssp)
    # our modules travel by value, so workers need not have them on their path
    for mod in (sys.modules[__name__], nc_axis_fmpy, ssp_system):
        cloudpickle.register_pickle_by_value(mod)
    cluster = None
    if scheduler is None:
        cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                               host="127.0.0.1", dashboard_address=None)
    client = Client(scheduler or cluster)
    try:
        client.register_plugin(MasterPlugin(pathlib.Path(ssp).read_bytes()))
        futures = [client.submit(_worker_task, p, stop, h, pure=False) for p in points]
        if show_progress:
            progress(futures)
            print()
        results = client.gather(futures)
        # teardown: each worker frees its master (the cluster may be someone else's)
        client.unregister_worker_plugin(MasterPlugin.name)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    rows = [{**p, **r} for p, r in zip(points, results)]
    return pd.DataFrame(rows)


def run_serial(points, ssp=nc_axis_fmpy.SSP, stop=8.0, h=1e-3):
    """The same points, one fresh master each (the reference for the dask run)."""
    out = []
    for p in points:
        m = nc_axis_fmpy.Master(ssp)
        try:
            out.append(simulate(m, p, stop, h))
        finally:
            m.close()
    return out


PANELS = [("cruise_following_error", 1e6, "cruise following error [um]"),
          ("final_position_error", 1e6, "final position error under the cut [um]"),
          ("film_min", 1e6, "minimum film thickness [um]"),
          ("straightness_max", 1e6, "table straightness error [um]")]


def write(df, out, params, tolerance=False):
    """<out>.csv, <out>.parquet and <out>.png: for a grid, the metrics over the
    first swept parameter, one line per value of the others; for a tolerance
    study (`tolerance=True`), their histograms."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = pathlib.Path(out)
    df.to_csv(out.with_suffix(".csv"), index=False)
    df.to_parquet(out.with_suffix(".parquet"), index=False)
    names = list(params)
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), constrained_layout=True)
    if tolerance:
        for ax, (col, scale, title) in zip(axes.flat, PANELS):
            ax.hist(df[col] * scale, bins=max(5, len(df) // 4), color="tab:blue", alpha=0.8)
            ax.set_title(title)
            ax.set_ylabel("samples")
            ax.grid(True, alpha=0.3)
            ax.ticklabel_format(axis="x", useOffset=False)
        tols = ", ".join(f"{n} +-{params[n] * 100:g} %" for n in names)
        fig.suptitle(f"NC axis tolerance study ({len(df)} samples: {tols})")
        fig.savefig(out.with_suffix(".png"), dpi=110)
        plt.close(fig)
        return [out.with_suffix(s) for s in (".csv", ".parquet", ".png")]
    xname, others = names[0], names[1:]
    panels = PANELS
    groups = df.groupby(others) if others else [((), df)]
    for key, g in groups:
        key = key if isinstance(key, tuple) else (key,)
        label = ", ".join(f"{n} = {v:g}" for n, v in zip(others, key)) or None
        g = g.sort_values(xname)
        for ax, (col, scale, title) in zip(axes.flat, panels):
            ax.plot(g[xname], g[col] * scale, "o-", label=label)
            ax.set_title(title)
            ax.set_xlabel(xname)
            ax.grid(True, alpha=0.3)
            ax.ticklabel_format(axis="y", useOffset=False)
    if others:
        axes.flat[0].legend(fontsize=8)
    fig.suptitle(f"NC axis sweep ({len(df)} points)")
    fig.savefig(out.with_suffix(".png"), dpi=110)
    plt.close(fig)
    return [out.with_suffix(s) for s in (".csv", ".parquet", ".png")]


def parse_param(spec):
    name, _, values = spec.partition("=")
    if not values:
        raise argparse.ArgumentTypeError(f"--param {spec}: expected NAME=v1,v2,...")
    return name.strip(), [float(v) for v in values.split(",")]


def parse_tol(spec):
    name, _, value = spec.partition("=")
    value = value.strip()
    try:
        tol = float(value[:-1]) / 100 if value.endswith("%") else float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--tol {spec}: expected NAME=10% or NAME=0.1") from None
    return name.strip(), tol


def parse_set(spec):
    """NAME=VALUE: a start value every point gets (a number, or a String such as
    valve.dither_model=averaged)."""
    name, _, value = spec.partition("=")
    if not value or "." not in name:
        raise argparse.ArgumentTypeError(f"--set {spec}: expected COMPONENT.NAME=VALUE")
    try:
        return name.strip(), float(value)
    except ValueError:
        return name.strip(), value.strip()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--param", type=parse_param, action="append", help="grid: NAME=v1,v2,...")
    ap.add_argument("--tol", type=parse_tol, action="append",
                    help="tolerance study: NAME=10%% (uniform in nominal +-10 %%, Latin hypercube)")
    ap.add_argument("--samples", type=int, default=16, help="tolerance study: number of samples")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--ssp", default=str(nc_axis_fmpy.SSP))
    ap.add_argument("--stop", type=float, default=8.0)
    ap.add_argument("--step", type=float, default=1e-3)
    ap.add_argument("--scheduler", default=None, help="address of a running dask scheduler")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster size")
    ap.add_argument("--out", default="sweep")
    ap.add_argument("--set", type=parse_set, action="append", default=[],
                    help="COMPONENT.NAME=VALUE for every point, e.g. valve.dither_model=averaged")
    a = ap.parse_args(argv)
    if bool(a.param) == bool(a.tol):
        ap.error("give either --param (a grid) or --tol (a tolerance study)")
    if a.param:
        params = dict(a.param)
        points = grid(params)
    else:
        params = dict(a.tol)
        points = tolerance_points(ssp_system.load(a.ssp), params, a.samples, a.seed)
    points = [{**dict(a.set), **p} for p in points]
    t0 = time.perf_counter()
    df = run_sweep(points, a.ssp, a.stop, a.step, a.scheduler, a.workers)
    wall = time.perf_counter() - t0
    print(f"{len(points)} points in {wall:.1f} s on {a.workers} workers: "
          f"{len(points) / wall * 60:.1f} points per minute (cluster start included)")
    for p in write(df, a.out, params, tolerance=bool(a.tol)):
        print("wrote", p)
    print(df[list(params) + METRICS].to_string(index=False))


if __name__ == "__main__":
    main()
