"""Real time: the wall time of every single fmi2DoStep at 1 ms, worst case, not mean.

A hardware-in-the-loop host calls fmi2DoStep once per 1 ms tick; what matters is the slowest
call. For each experiment (10 s simulated, 1 ms communication steps, the FMUs' default
rel_tol = 1e-6, recording off) this times every doStep with time.perf_counter_ns() around the
call through fmpy's FMU2Slave and prints median, p99, p99.9 and max, and the margin left in a
1 ms tick (1 ms minus the slowest step):

  * ServoValve, 0 -> 10 mA step at 0.1 s,
  * the same with a 3 mA / 100 Hz dither,
  * ServoValve, a +-20 mA current reversal: +20 mA from 0.1 s, its sign reversed every 0.5 s,
  * HydrostaticGuide, closed loop, the +10 % load (+42.3 N) on from 0.1 s, off and on every 0.5 s,
  * FeedAxis alone, +-1 L/min into A / out of B from 0.1 s, reversed every 1 s.

The host's own cost per call is measured the same way: perf_counter_ns() around a getReal of
one variable (one ctypes call through fmpy's status-checking wrapper, as a doStep is) on the
same instance, and around nothing. Python's garbage collector is off during the loops. Each
experiment runs 3 times; the table shows the run with the smallest maximum ("best of 3") and
the largest maximum of the three.

    .venv/bin/python benches/bench_realtime.py [--quick] [--fmu-dir DIR] [--seconds S]

--quick: 1 s simulated, one run each (to check the script, not for numbers).
"""

import argparse
import gc
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from fmuhost import GUIDE_LOAD, L_PER_MIN, MA, REPO, Experiment, Fmu, Host, axis_square, square  # noqa: E402

H = 1e-3


def cases(stop):
    load = {t: {"F_ext": v["F_ext"] if v["F_ext"] > 0 else 0.0}
            for t, v in square(0.1, 0.5, stop, "F_ext", GUIDE_LOAD).items()}
    return [
        Experiment("valve step 0→10 mA", "ServoValve", "y_spool", {0.1: {"i_diff": 10 * MA}}),
        Experiment("valve step, 3 mA / 100 Hz dither", "ServoValve", "y_spool", {0.1: {"i_diff": 10 * MA}},
                   {"dither_amplitude": 3 * MA, "dither_frequency": 100.0}),
        Experiment("valve step, 3 mA / 100 Hz dither, averaged", "ServoValve", "y_spool",
                   {0.1: {"i_diff": 10 * MA}}, {"dither_amplitude": 3 * MA, "dither_frequency": 100.0},
                   {"dither_model": "averaged"}),
        Experiment("valve ±20 mA reversal every 0.5 s", "ServoValve", "y_spool",
                   square(0.1, 0.5, stop, "i_diff", 20 * MA)),
        Experiment("guide +10 % load on/off every 0.5 s", "HydrostaticGuide", "h_table", load),
        Experiment("axis ±1 L/min reversed every 1 s", "FeedAxis", "x_table",
                   axis_square(0.1, 1.0, stop, L_PER_MIN)),
    ]


def timed_steps(host, n):
    """ns of every doStep of one run (inputs set and the output read outside the timed span)."""
    ev = host.events_by_step(H, n)
    set_real, comp = host.slave.fmi2SetReal, host.slave.component
    do, get, clock = host.slave.doStep, host.get, time.perf_counter_ns
    dt = np.empty(n, dtype=np.int64)
    host.init()
    gc.disable()
    for k in range(n):
        a = ev.get(k)
        if a is not None:
            set_real(comp, *a)
        t0 = clock()
        do(k * H, H)
        t1 = clock()
        dt[k] = t1 - t0
        get()
    gc.enable()
    return dt


def timed_host(host, n):
    """ns of a getReal of one variable and of an empty span, n times each, the same way."""
    get, clock = host.get, time.perf_counter_ns
    call, empty = np.empty(n, dtype=np.int64), np.empty(n, dtype=np.int64)
    gc.disable()
    for k in range(n):
        t0 = clock()
        get()
        t1 = clock()
        call[k] = t1 - t0
    for k in range(n):
        t0 = clock()
        t1 = clock()
        empty[k] = t1 - t0
    gc.enable()
    return call, empty


def stats(ns):
    us = ns / 1e3
    return {"t_max": float(np.argmax(us) * H), "over_500": int((us > 500).sum()),"median": float(np.median(us)), "p99": float(np.percentile(us, 99)),
            "p99.9": float(np.percentile(us, 99.9)), "max": float(us.max()), "mean": float(us.mean())}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="1 s simulated, one run each")
    ap.add_argument("--seconds", type=float, help="simulated seconds per run (default 10, --quick 1)")
    ap.add_argument("--fmu-dir", default=str(REPO / "target" / "fmu"))
    args = ap.parse_args()
    stop = args.seconds or (1.0 if args.quick else 10.0)
    repeat = 1 if args.quick else 3
    n = int(round(stop / H))
    print(f"wall time of each fmi2DoStep at 1 ms through fmpy FMU2Slave, {stop:g} s simulated "
          f"({n} steps) per run, {repeat} run(s); µs\n")
    print(f"| experiment | median | p99 | p99.9 | max (best of {repeat}) | max (worst of {repeat}) | mean | "
          "margin in a 1 ms tick, worst | the worst step: run, t | steps > 0.5 ms (all runs) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    host_rows = []
    for exp in cases(stop):
        host = Host(Fmu(exp.model, args.fmu_dir), exp)
        runs = [stats(timed_steps(host, n)) for _ in range(repeat)]
        call, empty = timed_host(host, n)
        host.free()
        host_rows.append((exp.model, stats(call), stats(empty)))
        best = min(runs, key=lambda r: r["max"])
        iw = max(range(repeat), key=lambda i: runs[i]["max"])
        worst = runs[iw]["max"]
        print(f"| {exp.label} | {best['median']:.0f} | {best['p99']:.0f} | {best['p99.9']:.0f} | "
              f"{best['max']:.0f} | {worst:.0f} | {best['mean']:.0f} | {1000 - worst:.0f} µs | "
              f"{iw + 1}, {runs[iw]['t_max']:.3f} s | {sum(r['over_500'] for r in runs)} |", flush=True)
    print("\nthe host's own cost per call, measured the same way (after each experiment's runs, "
          "same instance; µs):\n")
    print("| measured span | median | p99 | p99.9 | max |")
    print("|---|---|---|---|---|")
    for name, call, empty in host_rows[:1] + host_rows[3:]:
        for label, s in ((f"getReal of one variable ({name})", call), (f"nothing ({name})", empty)):
            print(f"| {label} | {s['median']:.2f} | {s['p99']:.2f} | {s['p99.9']:.2f} | {s['max']:.1f} |")


if __name__ == "__main__":
    main()
