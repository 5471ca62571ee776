"""Model Exchange with fmpy's CVode against our co-simulation, at equal accuracy.

What a user would otherwise do: let fmpy integrate our Model Exchange
interface with CVode. For each experiment — the ServoValve 1 s step response
(0 -> 10 mA at 0.1 s), the same with 3 mA / 100 Hz dither, the
HydrostaticGuide 2 s +10 % load step (+50 N at 0.1 s) — this prints the wall
time (best of three) and the error against a tight reference (our
co-simulation at rel_tol = 1e-10, 0.1 ms steps) of

  * fmpy + CVode on Model Exchange at relative tolerances 1e-6 … 1e-9,
  * fmpy driving our co-simulation (1 ms steps, rel_tol = 1e-6),

and the ratio of the CVode run whose error is at most the co-simulation's
("equal accuracy") to the co-simulation. The error is the largest deviation
on the 1 ms grid of the observed signal (y_spool, h_table) as a fraction of
its range. Our co-simulation natively (no Python host): `cargo bench`.

    .venv/bin/python benches/bench_me.py [fmu_dir]
"""

import pathlib
import sys
import time

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu

REPO = pathlib.Path(__file__).resolve().parents[1]


def step(name, t, before, after, stop):
    return np.array([(0.0, before), (t, before), (t, after), (stop, after)],
                    dtype=[("time", float), (name, float)])


CASES = [
    ("valve 1 s step", "ServoValve", 1.0, step("i_diff", 0.1, 0.0, 10e-3, 1.0), {}, "y_spool"),
    ("valve 1 s step, 3 mA / 100 Hz dither", "ServoValve", 1.0, step("i_diff", 0.1, 0.0, 10e-3, 1.0),
     {"dither_amplitude": 3e-3}, "y_spool"),
    ("guide 2 s +10 % load step", "HydrostaticGuide", 2.0, step("F_ext", 0.1, 0.0, 50.0, 2.0), {}, "h_table"),
]


def best(f, n=3):
    times, out = [], None
    for _ in range(n):
        t0 = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t0)
    return min(times), out


def main() -> None:
    fmu_dir = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else REPO / "target" / "fmu"
    rows = []
    for label, model, stop, inp, start, signal in CASES:
        fmu = str(fmu_dir / f"{model}.fmu")
        md = read_model_description(fmu)
        unzip = extract(fmu)
        kw = dict(model_description=md, stop_time=stop, output_interval=1e-3, input=inp, output=[signal])
        ref = simulate_fmu(unzip, fmi_type="CoSimulation", step_size=1e-4,
                           start_values={**start, "rel_tol": 1e-10}, **kw)
        grid, yref = ref["time"][::10], ref[signal][::10]
        span = np.ptp(yref)

        def error(r):
            return np.max(np.abs(np.interp(grid, r["time"], r[signal]) - yref)) / span

        wall_cs, cs = best(lambda: simulate_fmu(unzip, fmi_type="CoSimulation", step_size=1e-3,
                                                start_values=start, **kw))
        err_cs = error(cs)
        print(f"{label}: fmpy + our co-simulation {wall_cs / stop * 1e3:.1f} ms per simulated second, "
              f"error {err_cs:.1e}")
        me_runs = []
        for rtol in (1e-6, 1e-7, 1e-8, 1e-9):
            wall, me = best(lambda: simulate_fmu(unzip, fmi_type="ModelExchange", solver="CVode",
                                                 relative_tolerance=rtol, start_values=start, **kw), n=1)
            me_runs.append((rtol, wall, error(me)))
            print(f"  fmpy + CVode on Model Exchange, rtol {rtol:.0e}: {wall / stop * 1e3:.1f} ms per simulated "
                  f"second, error {me_runs[-1][2]:.1e}")
        equal = [r for r in me_runs if r[2] <= err_cs]
        if equal:
            rtol, wall, err = equal[0]
            print(f"  equal accuracy: CVode rtol {rtol:.0e} ({err:.1e} <= {err_cs:.1e}) takes "
                  f"{wall / wall_cs:.1f}x the wall time of fmpy + our co-simulation")
        else:
            print(f"  no CVode tolerance tried reaches the co-simulation's error {err_cs:.1e}")
        rows.append((label, wall_cs, err_cs, me_runs))
    return rows


if __name__ == "__main__":
    main()
