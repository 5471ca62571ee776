"""Work-precision: error against a 1e-10 reference versus CPU time per simulated second.

For each experiment (1 s, 1 ms communication grid)

  * ServoValve, 0 -> 10 mA step at 0.1 s (y_spool),
  * the same with a 3 mA / 100 Hz dither (dither_amplitude, dither_frequency),
  * HydrostaticGuide, +10 % load step (+42.3 N) at 0.1 s, closed loop (h_table),
  * FeedAxis alone, 1 L/min into A and out of B from 0.1 s (x_table; the experiment of
    target/fmu/compat/FeedAxis),

it runs

  * our co-simulation (fmi2DoStep, RODAS4 inside the FMU) with the FMU parameter
    rel_tol = 1e-3 ... 1e-8, through fmpy's FMU2Slave: CPU time of the doStep loop minus the
    same loop without the doStep calls (the host's own work: loop, setReal of the inputs,
    one getReal per step), so what is left is the FMU (and one ctypes call per step);
  * fmpy + CVode on our Model Exchange interface, fmpy.simulate_fmu(fmi_type='ModelExchange',
    solver='CVode', relative_tolerance=1e-3 ... 1e-8), end to end minus simulate_fmu's
    start-up (the same call for one 1 ms interval, measured and printed): this includes fmpy's
    Python right-hand-side callbacks, which is what an fmpy user gets (the RHS count, the
    host-independent work, is printed beside it).

Error = max over the 1 ms grid of |y - y_ref| / range(y_ref), y_ref = our co-simulation at
rel_tol = 1e-10 on the same grid. Times are best of 3 (process CPU time; wall time printed too).
Prints a markdown table and writes an SVG plot (hand-written, no plotting library) to
docs/img/work_precision.svg.

    .venv/bin/python benches/bench_work_precision.py [--quick] [--fmu-dir DIR] [--svg PATH]

--quick: 0.3 s, tolerances 1e-3 and 1e-6, one run each (to check the script, not for numbers;
its plot goes to a temporary file unless --svg is given).
"""

import argparse
import ctypes
import gc
import math
import pathlib
import sys
import tempfile
import time

import numpy as np
from fmpy import simulate_fmu
from fmpy.fmi2 import FMU2Model

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from fmuhost import GUIDE_LOAD, L_PER_MIN, MA, REPO, Experiment, Fmu, Host  # noqa: E402

H = 1e-3
CASES = [
    Experiment("valve step 0→10 mA", "ServoValve", "y_spool", {0.1: {"i_diff": 10 * MA}}),
    Experiment("valve step, 3 mA / 100 Hz dither", "ServoValve", "y_spool", {0.1: {"i_diff": 10 * MA}},
               {"dither_amplitude": 3 * MA, "dither_frequency": 100.0}),
    Experiment("valve step, 3 mA / 100 Hz dither, averaged", "ServoValve", "y_spool",
               {0.1: {"i_diff": 10 * MA}}, {"dither_amplitude": 3 * MA, "dither_frequency": 100.0},
               {"dither_model": "averaged"}),
    Experiment("guide +10 % load step", "HydrostaticGuide", "h_table", {0.1: {"F_ext": GUIDE_LOAD}}),
    Experiment("axis, 1 L/min from 0.1 s", "FeedAxis", "x_table",
               {0.1: {"Q_A": L_PER_MIN, "Q_B": -L_PER_MIN}}),
]


def cs_loop(host, n, step=True):
    """One run of n steps; (outputs on the grid, CPU s, wall s) of the stepping loop."""
    ev = host.events_by_step(H, n)
    set_real, comp = host.slave.fmi2SetReal, host.slave.component
    do, get = host.slave.doStep, host.get
    ys = np.empty(n + 1)
    host.init()
    ys[0] = get()
    gc.disable()
    c0, w0 = time.process_time(), time.perf_counter()
    for k in range(n):
        a = ev.get(k)
        if a is not None:
            set_real(comp, *a)
        if step:
            do(k * H, H)
        ys[k + 1] = get()
    c1, w1 = time.process_time(), time.perf_counter()
    gc.enable()
    return ys, c1 - c0, w1 - w0


def fmi_call_cost(fmu, exp, n, repeat):
    """fmpy's own CPU cost of one FMI call [s]: the doStep loop with each doStep replaced by the
    cheapest call into the FMU, fmi2SetDebugLogging(off, no categories) through fmpy's checking
    wrapper behind one Python method (as FMU2Slave.doStep is), minus the loop without it. What the
    FMU does in that call (find the instance, check its state) is in it too: an upper bound."""
    host = Host(fmu, exp, {})
    sdl, comp = host.slave.fmi2SetDebugLogging, host.slave.component

    def one_call(t, h):
        return sdl(comp, 0, 0, None)

    def loop(call):
        host.init()
        gc.disable()
        c0 = time.process_time()
        for k in range(n):
            call(k * H, H)
            host.get()
        c1 = time.process_time()
        gc.enable()
        return c1 - c0

    # interleaved, so that a slow minute of the machine hits both loops
    calls, empty = math.inf, math.inf
    for _ in range(repeat):
        calls = min(calls, loop(one_call))
        empty = min(empty, loop(lambda t, h: None))
    host.free()
    return max(calls - empty, 0.0) / n


def cs_point(fmu, exp, rel_tol, n, repeat):
    """Our co-simulation at rel_tol: outputs, FMU CPU s, loop CPU s, host CPU s, wall s, solver totals."""
    host = Host(fmu, exp, {"rel_tol": rel_tol})
    runs = [cs_loop(host, n) for _ in range(repeat)]
    empty = [cs_loop(host, n, step=False) for _ in range(repeat)]
    host.free()
    ys = runs[0][0]
    loop_cpu, host_cpu = min(r[1] for r in runs), min(r[1] for r in empty)
    wall = min(r[2] for r in runs) - min(r[2] for r in empty)
    counted = Host(fmu, exp, {"rel_tol": rel_tol}, log_solver=True)
    ys_counted = cs_loop(counted, n)[0]
    totals = counted.solver_totals()
    counted.free()
    assert np.array_equal(ys, ys_counted), "co-simulation is not repeatable"
    return ys, loop_cpu - host_cpu, loop_cpu, host_cpu, wall, totals


def me_point(fmu, exp, rtol, stop, repeat, timeout):
    """fmpy + CVode on Model Exchange: result, CPU s, wall s (best of repeat), RHS evaluations, and
    None, or the time where the run stalled (it ran past the timeout without reaching stop)."""
    table = exp.input_table(stop, fmu.md)

    def run():
        return simulate_fmu(fmu.unzip, model_description=fmu.md, fmi_type="ModelExchange", solver="CVode",
                            relative_tolerance=rtol, stop_time=stop, output_interval=H, timeout=timeout,
                            input=table, output=[exp.output],
                            start_values={**exp.start, **exp.strings})

    cpu, wall = [], []
    for _ in range(repeat):
        gc.collect()
        c0, w0 = time.process_time(), time.perf_counter()
        r = run()
        cpu.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
        if r["time"][-1] < stop - 1e-9:
            return r, cpu[-1], wall[-1], None, float(r["time"][-1])
    # count the right-hand sides in one more (untimed) run
    calls = [0]
    original = FMU2Model.getDerivatives

    def counting(self, dx, nx):
        calls[0] += 1
        return original(self, dx, nx)

    FMU2Model.getDerivatives = counting
    try:
        run()
    finally:
        FMU2Model.getDerivatives = original
    return r, min(cpu), min(wall), calls[0], None


def me_startup(fmu, exp, repeat):
    """CPU s of simulate_fmu for one output interval: instantiation, initialisation, result set-up."""
    table = exp.input_table(H, fmu.md)
    cpu = []
    for _ in range(max(repeat, 3)):
        c0 = time.process_time()
        simulate_fmu(fmu.unzip, model_description=fmu.md, fmi_type="ModelExchange", solver="CVode",
                     relative_tolerance=1e-6, stop_time=H, output_interval=H, input=table,
                     output=[exp.output], start_values=exp.start)
        cpu.append(time.process_time() - c0)
    return min(cpu)


def rhs_callback_cost(fmu, n=20000):
    """CPU s of one right-hand side the way fmpy's CVodeSolver.f calls it (setTime,
    setContinuousStates, getDerivatives through fmpy's wrappers), the FMU's own evaluation included."""
    md = fmu.md
    m = FMU2Model(guid=md.guid, unzipDirectory=fmu.unzip, modelIdentifier=md.modelExchange.modelIdentifier,
                  instanceName="rhs")
    m.instantiate()
    m.setupExperiment(startTime=0.0)
    m.enterInitializationMode()
    m.exitInitializationMode()
    while m.newDiscreteStates()[0]:
        pass
    m.enterContinuousTimeMode()
    nx = md.numberOfContinuousStates
    x, dx = (ctypes.c_double * nx)(), (ctypes.c_double * nx)()
    m.getContinuousStates(x, nx)
    best = float("inf")
    for _ in range(3):
        gc.disable()
        c0 = time.process_time()
        for k in range(n):
            m.setTime(k * 1e-6)
            m.setContinuousStates(x, nx)
            m.getDerivatives(dx, nx)
        best = min(best, time.process_time() - c0)
        gc.enable()
    m.terminate()
    m.freeInstance()
    return best / n


def error(grid, t, y, yref, span):
    return float(np.max(np.abs(np.interp(grid, t, y) - yref)) / span)


# --------------------------------------------------------------------------- SVG

COLOURS = {"cs": "#1f77b4", "cs_host": "#1f77b4", "me": "#d62728"}
LABELS = {"cs": "our co-simulation, FMU CPU (fmpy host subtracted), rel_tol",
          "cs_host": "our co-simulation incl. the fmpy FMU2Slave loop",
          "me": "fmpy + CVode on our Model Exchange (start-up subtracted), rtol"}


def svg_plot(results, path, title, stop, repeat):
    pw, ph, ml, mr, mt, mb = 430, 300, 70, 20, 34, 46
    cols = 2
    rows = math.ceil(len(results) / cols)
    legend_h = 70
    W, Hh = cols * pw, rows * ph + legend_h + 30
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{Hh}" viewBox="0 0 {W} {Hh}" '
           'font-family="DejaVu Sans, Arial, sans-serif" font-size="11">',
           f'<rect width="{W}" height="{Hh}" fill="white"/>',
           f'<text x="{W / 2}" y="20" text-anchor="middle" font-size="14">{title}</text>']
    for i, res in enumerate(results):
        x0, y0 = (i % cols) * pw, 30 + (i // cols) * ph
        pts = [(p["cpu_ms"], p["err"]) for m in ("cs", "cs_host", "me") for p in res[m]]
        xs = [max(x, 1e-3) for x, _ in pts]
        es = [max(e, 1e-13) for _, e in pts]
        lx0, lx1 = math.floor(math.log10(min(xs))), math.ceil(math.log10(max(xs)))
        ly0, ly1 = math.floor(math.log10(min(es))), math.ceil(math.log10(max(es)))
        lx1, ly1 = max(lx1, lx0 + 1), max(ly1, ly0 + 1)
        iw, ih = pw - ml - mr, ph - mt - mb

        def X(v, lx0=lx0, lx1=lx1, x0=x0, iw=iw):
            return x0 + ml + (math.log10(max(v, 1e-3)) - lx0) / (lx1 - lx0) * iw

        def Y(v, ly0=ly0, ly1=ly1, y0=y0, ih=ih):
            return y0 + mt + (ly1 - math.log10(max(v, 1e-13))) / (ly1 - ly0) * ih

        out.append(f'<text x="{x0 + ml + iw / 2}" y="{y0 + 20}" text-anchor="middle" font-size="12" '
                   f'font-weight="bold">{res["label"]} ({res["output"]})</text>')
        out.append(f'<rect x="{x0 + ml}" y="{y0 + mt}" width="{iw}" height="{ih}" fill="none" stroke="#444"/>')
        for j, (tol, t_stall) in enumerate(res["stalled"]):
            out.append(f'<text x="{x0 + ml + iw - 6}" y="{y0 + mt + ih - 8 - 13 * j}" text-anchor="end" font-size="9" '
                       f'fill="{COLOURS["me"]}">CVode rtol {tol:.0e}: did not finish (stalled at t = {t_stall:.4f} s)'
                       '</text>')
        for d in range(lx0, lx1 + 1):
            xx = X(10.0 ** d)
            out.append(f'<line x1="{xx:.1f}" y1="{y0 + mt}" x2="{xx:.1f}" y2="{y0 + mt + ih}" stroke="#ddd"/>')
            out.append(f'<text x="{xx:.1f}" y="{y0 + mt + ih + 14}" text-anchor="middle">{10.0 ** d:g}</text>')
        step = 1 if ly1 - ly0 <= 8 else 2
        for d in range(ly0, ly1 + 1):
            yy = Y(10.0 ** d)
            out.append(f'<line x1="{x0 + ml}" y1="{yy:.1f}" x2="{x0 + ml + iw}" y2="{yy:.1f}" stroke="#ddd"/>')
            if (d - ly0) % step == 0:
                out.append(f'<text x="{x0 + ml - 5}" y="{yy + 4:.1f}" text-anchor="end">1e{d}</text>')
        out.append(f'<text x="{x0 + ml + iw / 2}" y="{y0 + mt + ih + 32}" text-anchor="middle">'
                   'CPU ms per simulated second</text>')
        out.append(f'<text transform="translate({x0 + 16},{y0 + mt + ih / 2}) rotate(-90)" '
                   'text-anchor="middle">max |y − y_ref| / range</text>')
        for m in ("cs_host", "cs", "me"):
            line = sorted(res[m], key=lambda p: p["tol"], reverse=True)
            coords = " ".join(f'{X(p["cpu_ms"]):.1f},{Y(p["err"]):.1f}' for p in line)
            dash = ' stroke-dasharray="4,3"' if m == "cs_host" else ""
            out.append(f'<polyline points="{coords}" fill="none" stroke="{COLOURS[m]}" stroke-width="1.6"{dash}/>')
            for p in line:
                cx, cy = X(p["cpu_ms"]), Y(p["err"])
                if m == "me":
                    out.append(f'<rect x="{cx - 3:.1f}" y="{cy - 3:.1f}" width="6" height="6" fill="{COLOURS[m]}"/>')
                elif m == "cs":
                    out.append(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="3.2" fill="{COLOURS[m]}"/>')
                else:
                    out.append(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="2.6" fill="white" '
                               f'stroke="{COLOURS[m]}"/>')
                if m != "cs_host":
                    anchor, dx = ("start", 5) if m == "cs" else ("end", -5)
                    out.append(f'<text x="{cx + dx:.1f}" y="{cy - 4:.1f}" text-anchor="{anchor}" font-size="9" '
                               f'fill="{COLOURS[m]}">{p["tol"]:.0e}</text>')
    ly = 30 + rows * ph + 10
    for j, m in enumerate(("cs", "cs_host", "me")):
        yy = ly + 16 * j
        dash = ' stroke-dasharray="4,3"' if m == "cs_host" else ""
        out.append(f'<line x1="40" y1="{yy}" x2="80" y2="{yy}" stroke="{COLOURS[m]}" stroke-width="1.6"{dash}/>')
        out.append(f'<text x="90" y="{yy + 4}">{LABELS[m]} (point labels: the tolerance)</text>'
                   if m != "cs_host" else f'<text x="90" y="{yy + 4}">{LABELS[m]}</text>')
    out.append(f'<text x="40" y="{ly + 52}" fill="#555">error against our co-simulation at rel_tol 1e-10 on '
               f'the same 1 ms grid; {stop:g} s simulated; best-of-{repeat} process CPU time per simulated second</text>')
    out.append("</svg>")
    pathlib.Path(path).parent.mkdir(parents=True, exist_ok=True)
    pathlib.Path(path).write_text("\n".join(out) + "\n")


# --------------------------------------------------------------------------- main

def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="0.3 s, two tolerances, one run each")
    ap.add_argument("--fmu-dir", default=str(REPO / "target" / "fmu"))
    ap.add_argument("--svg", help="default docs/img/work_precision.svg, with --quick a temporary file")
    ap.add_argument("--case", action="append", help="only the cases whose label contains this")
    ap.add_argument("--timeout", type=float, default=60.0,
                    help="wall seconds after which a CVode run is stopped and reported as not finished (60)")
    args = ap.parse_args()
    if args.svg is None:
        args.svg = (str(pathlib.Path(tempfile.gettempdir()) / "work_precision_quick.svg") if args.quick
                    else str(REPO / "docs" / "img" / "work_precision.svg"))
    stop = 0.3 if args.quick else 1.0
    tols = (1e-3, 1e-6) if args.quick else (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8)
    repeat = 1 if args.quick else 3
    n = int(round(stop / H))
    grid = np.arange(n + 1) * H
    cases = [c for c in CASES if not args.case or any(s in c.label for s in args.case)]
    results = []
    startup_cpu = me_startup(Fmu("ServoValve", args.fmu_dir), CASES[0], repeat)
    rhs_cost = rhs_callback_cost(Fmu("ServoValve", args.fmu_dir))
    call_cost = fmi_call_cost(Fmu("ServoValve", args.fmu_dir), CASES[0], n, max(repeat, 9))
    print(f"work-precision, {stop:g} s simulated, 1 ms grid, best of {repeat}; times per simulated second")
    for exp in cases:
        fmu = Fmu(exp.model, args.fmu_dir)
        yref = cs_point(fmu, exp, 1e-10, n, 1)[0]
        span = float(np.ptp(yref))
        res = {"label": exp.label, "output": exp.output, "cs": [], "cs_host": [], "me": [], "stalled": []}
        print(f"\n### {exp.label} ({exp.output}, range {span:.4g})\n")
        print("| method | tolerance | error / range | CPU ms | wall ms | host CPU ms | steps (rejected) | "
              "RHS evaluations | CPU µs per RHS |")
        print("|---|---|---|---|---|---|---|---|---|")
        for tol in tols:
            ys, fmu_cpu, loop_cpu, host_cpu, wall, totals = cs_point(fmu, exp, tol, n, repeat)
            err = float(np.max(np.abs(ys - yref)) / span)
            acc, rej, rhs = totals
            res["cs"].append({"tol": tol, "err": err, "cpu_ms": fmu_cpu / stop * 1e3, "rhs": rhs / stop,
                              "wall_ms": wall / stop * 1e3})
            res["cs_host"].append({"tol": tol, "err": err, "cpu_ms": loop_cpu / stop * 1e3})
            print(f"| our CS (FMU, host subtracted) | rel_tol {tol:.0e} | {err:.1e} | {fmu_cpu / stop * 1e3:.2f} | "
                  f"{wall / stop * 1e3:.2f} | {host_cpu / stop * 1e3:.2f} | {acc / stop:.0f} ({rej / stop:.0f}) | "
                  f"{rhs / stop:.0f} | {fmu_cpu / rhs * 1e6:.2f} |", flush=True)
        for tol in tols:
            r, cpu, wall, rhs, stalled = me_point(fmu, exp, tol, stop, repeat, args.timeout)
            cpu, wall = cpu - startup_cpu, wall - startup_cpu
            if stalled is not None:
                t_last = np.abs(r["time"] - r["time"][-1]) < 1e-9
                res["stalled"].append((tol, stalled))
                print(f"| fmpy + CVode on ME | rtol {tol:.0e} | **did not finish**: stopped by the {args.timeout:g} s "
                      f"timeout at t = {stalled:.6f} s, {int(t_last.sum())} result rows (events) at that one time "
                      f"| {cpu * 1e3:.0f} (CPU until stopped) | | | | | |", flush=True)
                continue
            err = error(grid, r["time"], r[exp.output], yref, span)
            res["me"].append({"tol": tol, "err": err, "cpu_ms": cpu / stop * 1e3, "rhs": rhs / stop,
                              "wall_ms": wall / stop * 1e3})
            print(f"| fmpy + CVode on ME (start-up subtracted) | rtol {tol:.0e} | {err:.1e} | {cpu / stop * 1e3:.1f} | "
                  f"{wall / stop * 1e3:.1f} | (included) | — | {rhs / stop:.0f} | {cpu / rhs * 1e6:.1f} |", flush=True)
        results.append(res)
    print(f"\n(fmpy + CVode: simulate_fmu end to end minus its start-up — the same call for one 1 ms output "
          f"interval: {startup_cpu * 1e3:.1f} ms CPU, best of {repeat}, measured on the valve and subtracted "
          "once per run; our CS: the doStep loop minus the same loop without doStep, \"host CPU ms\", "
          "initialisation not timed either; one right-hand side as fmpy's CVode callback makes it — setTime, "
          f"setContinuousStates, getDerivatives through fmpy, the valve's evaluation included — costs "
          f"{rhs_cost * 1e6:.1f} µs CPU, so of CVode's time at least RHS evaluations × that is the Python host)")
    print(f"\n(fmpy's own cost of one FMI call, the cheapest call into the FMU in the doStep's place — "
          f"fmi2SetDebugLogging(off) through fmpy's wrapper behind one Python method: {call_cost * 1e6:.2f} µs "
          f"CPU, {call_cost * n / stop * 1e3:.2f} ms per simulated second at 1 ms steps; it is in \"our CS\" "
          "above; the FMU's own time is that column minus it)")
    for res in results:
        for p in res["cs"]:
            if abs(p["tol"] - 1e-6) < 1e-12:
                own = p["cpu_ms"] - call_cost * n / stop * 1e3
                print(f"  {res['label']}, rel_tol 1e-6: {p['cpu_ms']:.2f} ms with fmpy's call "
                      f"({1e3 / p['cpu_ms']:.0f}× real time), {own:.2f} ms the FMU's own "
                      f"({1e3 / own:.0f}×)" if own > 0 else "")

    print("\n### equal accuracy: the cheapest run of each method at or below each error level\n")
    print("| experiment | error ≤ | our CS: CPU ms (rel_tol) | fmpy + CVode: CPU ms (rtol) | ratio |")
    print("|---|---|---|---|---|")
    for res in results:
        for level in (1e-3, 1e-4, 1e-5, 1e-6, 1e-7):
            def cheapest(m):
                ok = [p for p in res[m] if p["err"] <= level]
                return min(ok, key=lambda p: p["cpu_ms"]) if ok else None
            cs, me = cheapest("cs"), cheapest("me")
            if cs is None and me is None:
                continue
            fcs = f'{cs["cpu_ms"]:.2f} ({cs["tol"]:.0e})' if cs else "not reached"
            fme = f'{me["cpu_ms"]:.1f} ({me["tol"]:.0e})' if me else "not reached"
            ratio = f'{me["cpu_ms"] / cs["cpu_ms"]:.0f}×' if cs and me else "—"
            print(f"| {res['label']} | {level:.0e} | {fcs} | {fme} | {ratio} |")
    title = "Work-precision of the hydroservo FMUs" + (" (--quick: 0.3 s, not for numbers)" if args.quick else "")
    svg_plot(results, args.svg, title, stop, repeat)
    print(f"\nwrote {args.svg}")
    return results


if __name__ == "__main__":
    main()
