"""The NC feed axis co-simulated with fmpy: a fixed-step Gauss-Seidel master
over the three FMUs, with the same coupling as `cargo run -p viewer -- demo`.

    ServoValve  i_diff <- FeedAxis.i_cmd; p_A, p_B <- FeedAxis.p_A, p_B
    FeedAxis    Q_A, Q_B <- ServoValve.Q_A, Q_B; F_cut = 500 N from t = 3 s
    HydrostaticGuide  F_ext <- FeedAxis.F_normal - F_normal(0) (the pad is sized for
                      the table weight); w_guide <- 5 um sin(2 pi x_table / 20 mm)

Order per communication step: valve, axis, guide (each sees the others'
latest outputs). The valve runs with the paper's 3 mA, 100 Hz dither.

    .venv/bin/python scripts/nc_axis_fmpy.py [step_size] [stop_time]
"""

import math
import pathlib
import sys

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO = pathlib.Path(__file__).resolve().parents[1]


class Slave:
    """One FMU instance with name-based get/set."""

    def __init__(self, fmu_dir, model, start=None, stop=10.0):
        path = str(pathlib.Path(fmu_dir) / f"{model}.fmu")
        md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.start = {v.name: float(v.start) for v in md.modelVariables
                      if v.start is not None and v.type == "Real"}
        self.s = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=model,
                           instanceName=model)
        self.s.instantiate()
        self.s.setupExperiment(startTime=0.0, stopTime=stop)
        self.s.enterInitializationMode()
        for k, v in (start or {}).items():
            self.s.setReal([self.vr[k]], [v])
        self.s.exitInitializationMode()

    def get(self, *names):
        return self.s.getReal([self.vr[n] for n in names])

    def set(self, **values):
        self.s.setReal([self.vr[k] for k in values], list(values.values()))

    def close(self):
        self.s.terminate()
        self.s.freeInstance()


def run(h=1e-3, stop=8.0, fmu_dir=REPO / "target" / "fmu"):
    """Simulate; returns arrays t, x_table, following_error, i_cmd, H_film, straightness_error."""
    valve = Slave(fmu_dir, "ServoValve", {"dither_amplitude": 3e-3}, stop)
    axis = Slave(fmu_dir, "FeedAxis", None, stop)
    guide = Slave(fmu_dir, "HydrostaticGuide", None, stop)
    f_normal0 = axis.get("F_normal")[0]
    n = int(round(stop / h))
    out = np.empty((n, 6))
    for k in range(n):
        t = k * h
        i, pa, pb = axis.get("i_cmd", "p_A", "p_B")
        valve.set(i_diff=i, p_A=pa, p_B=pb)
        valve.s.doStep(t, h)
        qa, qb = valve.get("Q_A", "Q_B")
        axis.set(Q_A=qa, Q_B=qb, F_cut=500.0 if t >= 3.0 else 0.0)
        axis.s.doStep(t, h)
        x, e, f_normal = axis.get("x_table", "following_error", "F_normal")
        guide.set(F_ext=f_normal - f_normal0, w_guide=5e-6 * math.sin(2 * math.pi * x / 0.02))
        guide.s.doStep(t, h)
        hf, se = guide.get("H_film", "straightness_error")
        out[k] = (t + h, x, e, i, hf, se)
    for s in (valve, axis, guide):
        s.close()
    return {name: out[:, j] for j, name in
            enumerate(["t", "x_table", "following_error", "i_cmd", "H_film", "straightness_error"])}


if __name__ == "__main__":
    h = float(sys.argv[1]) if len(sys.argv) > 1 else 1e-3
    stop = float(sys.argv[2]) if len(sys.argv) > 2 else 8.0
    r = run(h, stop)
    print(f"final x {r['x_table'][-1] * 1e3:.4f} mm, film {r['H_film'].min() * 1e6:.2f}"
          f"..{r['H_film'].max() * 1e6:.2f} um")
