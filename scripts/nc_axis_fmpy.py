"""The NC feed axis co-simulated with fmpy: a fixed-step master over the SSP
archive `target/fmu/NCAxis.ssp` (fmu/ssp/SystemStructure.ssd and the three
FMUs), using fmpy's FMU2Slave API. The coupling, the parameters and the
default experiment all come from the SSD, checked by `ssp_system.load`:

    ServoValve        i_diff <- FeedAxis.i_cmd; p_A, p_B <- FeedAxis.p_A, p_B
    FeedAxis          Q_A, Q_B <- ServoValve.Q_A, Q_B; built-in cut 500 N from 3 s
    HydrostaticGuide  F_ext <- FeedAxis.F_normal (the load besides the table weight);
                      x_table <- FeedAxis.x_table (built-in 5 um waviness, 20 mm pitch)

Algorithm: Gauss-Seidel in the SSD's component order (valve, axis, guide; each
sees the others' latest outputs, as `cargo run -p viewer -- demo` does) or
Jacobi (`jacobi=True`: all step on the previous step's outputs, as libcosim's
fixed-step algorithm does). Communication points are t_k = t0 + k*h. Inputs are
initialised in initialisation mode by two Gauss-Seidel sweeps over the
connections, so every FMU starts from its partners' initial outputs.

`Master` keeps its FMU instances: `run()` again resets them with fmi2Reset
(the dask sweep reuses one master per worker).

    .venv/bin/python scripts/nc_axis_fmpy.py [step_size] [stop_time] [--jacobi]
"""

import pathlib
import shutil
import sys
import time

import numpy as np
from fmpy.fmi2 import FMU2Slave

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import ssp_system  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[1]
SSP = REPO / "target" / "fmu" / "NCAxis.ssp"

# what run() returns by default: (result key, component, variable)
OUTPUTS = [
    ("x_table", "axis", "x_table"),
    ("following_error", "axis", "following_error"),
    ("i_cmd", "axis", "i_cmd"),
    ("H_film", "guide", "H_film"),
    ("straightness_error", "guide", "straightness_error"),
]


class Master:
    """Fixed-step co-simulation of an SSP system with fmpy."""

    def __init__(self, ssp=SSP, jacobi=False):
        self.system = ssp if isinstance(ssp, ssp_system.System) else ssp_system.load(ssp)
        self.jacobi = jacobi
        self.slaves = {}
        self.vr = {}
        self._unzipped = []
        from fmpy import extract

        for name, c in self.system.components.items():
            unzip = extract(str(c.fmu))
            self._unzipped.append(unzip)
            self.vr[name] = {v.name: v.valueReference for v in c.md.modelVariables}
            s = FMU2Slave(guid=c.md.guid, unzipDirectory=unzip,
                          modelIdentifier=c.md.coSimulation.modelIdentifier, instanceName=name)
            s.instantiate()
            self.slaves[name] = s
        self._used = False
        # per component: its input connections (end connector vr, start component, start vr)
        self._inputs = {name: [] for name in self.slaves}
        for k in self.system.connections:
            (a, ac), (b, bc) = k.start, k.end
            self._inputs[b].append((self.vr[b][bc], a, self.vr[a][ac]))

    def _set(self, comp, name, value):
        s, vr = self.slaves[comp], self.vr[comp][name]
        if isinstance(value, bool):
            s.setBoolean([vr], [value])
        elif isinstance(value, int) and not isinstance(value, bool):
            var = self.system.components[comp].variable(name)
            (s.setInteger if var.type == "Integer" else s.setReal)([vr], [value])
        elif isinstance(value, str):
            s.setString([vr], [value])
        else:
            s.setReal([vr], [float(value)])

    def _propagate(self, comp):
        """Set `comp`'s connected inputs from its partners' current outputs."""
        ins = self._inputs[comp]
        if ins:
            vals = [self.slaves[a].getReal([avr])[0] for _, a, avr in ins]
            self.slaves[comp].setReal([vr for vr, _, _ in ins], vals)

    def run(self, stop=None, h=None, parameters=None, outputs=OUTPUTS):
        """Simulate from the SSD's start time to `stop` at step `h` (defaults:
        the SSD's DefaultExperiment and step). `parameters` overrides or adds
        start values: {"axis.K_v": 30.0, ...}. Returns {"t": ..., key: array}."""
        sysd = self.system
        t0 = sysd.start_time
        stop = sysd.stop_time if stop is None else stop
        h = sysd.step_size if h is None else h
        overrides = {}
        for key, value in (parameters or {}).items():
            comp, var = sysd.target(key)
            overrides.setdefault(comp, {})[var.name] = value
        for name, s in self.slaves.items():
            if self._used:
                s.reset()
            s.setupExperiment(startTime=t0, stopTime=stop)
            for var, value in {**sysd.components[name].parameters, **overrides.get(name, {})}.items():
                self._set(name, var, value)
            s.enterInitializationMode()
        self._used = True
        for _ in range(2):
            for name in self.slaves:
                self._propagate(name)
        for s in self.slaves.values():
            s.exitInitializationMode()
        n = ssp_system.step_count(t0, stop, h)
        order = list(self.slaves)
        probes = [(key, self.slaves[c], self.vr[c][v]) for key, c, v in outputs]
        out = np.empty((n + 1, len(probes)))
        out[0] = [s.getReal([vr])[0] for _, s, vr in probes]
        for k in range(n):
            t = t0 + k * h
            if self.jacobi:
                for name in order:
                    self._propagate(name)
                for name in order:
                    self.slaves[name].doStep(t, h)
            else:
                for name in order:
                    self._propagate(name)
                    self.slaves[name].doStep(t, h)
            out[k + 1] = [s.getReal([vr])[0] for _, s, vr in probes]
        res = {"t": t0 + h * np.arange(n + 1)}
        res.update({key: out[:, j] for j, (key, _, _) in enumerate(probes)})
        return res

    def close(self):
        """Terminate and free the instances (fmpy unloads the libraries) and
        remove the unpacked FMUs."""
        for s in self.slaves.values():
            s.terminate()
            s.freeInstance()
        self.slaves = {}
        for d in self._unzipped:
            shutil.rmtree(d, ignore_errors=True)
        self._unzipped = []

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def run(h=1e-3, stop=8.0, ssp=SSP, jacobi=False, parameters=None):
    """One run on a fresh master."""
    m = Master(ssp, jacobi)
    try:
        return m.run(stop, h, parameters)
    finally:
        m.close()


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    h = float(args[0]) if args else 1e-3
    stop = float(args[1]) if len(args) > 1 else 8.0
    w = time.perf_counter()
    r = run(h, stop, jacobi="--jacobi" in sys.argv)
    w = time.perf_counter() - w
    print(f"final x {r['x_table'][-1] * 1e3:.4f} mm, film {r['H_film'].min() * 1e6:.2f}"
          f"..{r['H_film'].max() * 1e6:.2f} um; {w:.2f} s wall for {stop:g} s "
          f"({w / stop:.3f} s per simulated second)")
