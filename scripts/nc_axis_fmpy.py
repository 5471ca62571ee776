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

    .venv/bin/python scripts/nc_axis_fmpy.py [SSP] [step_size] [stop_time] [--jacobi]

(SSP: any SSP 1.0 archive coupling a FeedAxis and a HydrostaticGuide, whatever
the components are called; default target/fmu/NCAxis.ssp.)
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


def keep_fmpy_logger_alive():
    """Point fmpy's native logger proxy at a logger that lives as long as the
    process. fmpy keeps one global target for the proxy that formats the
    FMUs' variadic messages; `simulate_fmu(logger=...)` sets it to a callback
    that is freed when simulate_fmu returns, and the next message any FMU
    logs through fmpy's default callbacks then jumps into freed memory
    (a segmentation fault). Called before every instantiation."""
    from ctypes import byref

    import fmpy.logging
    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, printLogMessage

    # kept on fmpy's module (not on this one, which dask pickles by value)
    live = getattr(fmpy.logging, "_hydroservo_live_callbacks", None)
    if live is None:
        live = fmpy.logging._hydroservo_live_callbacks = fmi2CallbackFunctions()
    live.logger = fmi2CallbackLoggerTYPE(printLogMessage)
    fmpy.logging.addLoggerProxy(byref(live))


class Master:
    """Fixed-step co-simulation of an SSP system with fmpy."""

    def __init__(self, ssp=SSP, jacobi=False):
        self.system = ssp if isinstance(ssp, ssp_system.System) else ssp_system.load(ssp)
        self.jacobi = jacobi
        self.slaves = {}
        self.vr = {}
        self._unzipped = []
        from fmpy import extract

        keep_fmpy_logger_alive()
        for name, c in self.system.components.items():
            unzip = extract(str(c.fmu))
            self._unzipped.append(unzip)
            self.vr[name] = {v.name: v.valueReference for v in c.md.modelVariables}
            s = FMU2Slave(guid=c.md.guid, unzipDirectory=unzip,
                          modelIdentifier=c.md.coSimulation.modelIdentifier, instanceName=name)
            try:
                s.instantiate(loggingOn=False)
            except Exception as e:
                # the others are only instantiated: free them, nothing to terminate
                for other in self.slaves.values():
                    other.freeInstance()
                self.slaves = {}
                self.close()
                raise ssp_system.CouplingError(
                    f"component '{name}': {c.source} in {self.system.path.name} refused to instantiate ({e}); "
                    "an FMU whose modelDescription.xml and binary come from different builds does (see its log above)"
                ) from None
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


def run(h=1e-3, stop=8.0, ssp=SSP, jacobi=False, parameters=None, outputs=OUTPUTS):
    """One run on a fresh master."""
    m = Master(ssp, jacobi)
    try:
        return m.run(stop, h, parameters, outputs)
    finally:
        m.close()


def outputs_by_model(system):
    """OUTPUTS for any SSP: the component of the model (FeedAxis,
    HydrostaticGuide) whatever it is called in the SSD; the keys stay."""
    model_of = {"axis": "FeedAxis", "guide": "HydrostaticGuide"}
    by_model = {c.md.modelName: name for name, c in system.components.items()}
    missing = sorted({model_of[c] for _, c, _ in OUTPUTS} - set(by_model))
    if missing:
        raise ssp_system.CouplingError(
            f"{system.path.name}: no component of model {', '.join(missing)}; "
            "the summary reads the feed axis and the guide")
    return [(key, by_model[model_of[c]], v) for key, c, v in OUTPUTS]


def cli_args(argv, usage, flags=()):
    """[SSP] [step_size] [stop_time] [flags]: an argument ending in .ssp is
    the archive (default target/fmu/NCAxis.ssp), numbers are step and stop
    (default: the SSD's experiment); a flag not in `flags` is refused."""
    ssp, numbers = SSP, []
    for a in argv:
        if a.startswith("--"):
            if a not in flags:
                sys.exit(f"{usage}\nunknown option '{a}'")
            continue
        if a.endswith(".ssp"):
            ssp = pathlib.Path(a)
            continue
        try:
            numbers.append(float(a))
        except ValueError:
            sys.exit(f"{usage}\n'{a}' is neither an .ssp archive nor a number")
    if not ssp.exists():
        sys.exit(f"{ssp}: no such SSP archive (cargo run --release -p fmu packages NCAxis.ssp)")
    system = ssp_system.load(ssp)
    h = numbers[0] if numbers else (system.step_size or 1e-3)
    stop = numbers[1] if len(numbers) > 1 else system.stop_time
    return system, h, stop


def engine_main(script, run, errors=()):
    """The command line of an engine script that loads the SSP itself
    (libcosim, OMSimulator, ecos): `script [SSP] [step_size] [stop_time]`,
    `run(h, stop, ssp=..., outputs=...)`; the errors in `errors` (and a
    CouplingError) end it with the script's name and the message."""
    try:
        system, h, stop = cli_args(sys.argv[1:], f"usage: {script} [SSP] [step_size] [stop_time]")
        w = time.perf_counter()
        r = run(h, stop, ssp=system.path, outputs=outputs_by_model(system))
    except (ssp_system.CouplingError, RuntimeError, *errors) as e:
        sys.exit(f"{script.removesuffix('.py')}: {e}")
    print(f"{system.path.name}: {len(r['t'])} points {r['t'][0]}..{r['t'][-1]} s: "
          f"{summary(r, stop, time.perf_counter() - w)}")


def summary(r, stop, wall):
    return (f"final x {r['x_table'][-1] * 1e3:.4f} mm, film {r['H_film'].min() * 1e6:.2f}"
            f"..{r['H_film'].max() * 1e6:.2f} um; {wall:.2f} s wall for {stop:g} s "
            f"({wall / stop:.3f} s per simulated second)")


if __name__ == "__main__":
    usage = "usage: nc_axis_fmpy.py [SSP] [step_size] [stop_time] [--jacobi]"
    try:
        system, h, stop = cli_args(sys.argv[1:], usage, flags=("--jacobi",))
        w = time.perf_counter()
        with Master(system, jacobi="--jacobi" in sys.argv) as m:
            r = m.run(stop, h, outputs=outputs_by_model(system))
    except ssp_system.CouplingError as e:
        sys.exit(f"nc_axis_fmpy: {e}")
    print(f"{system.path.name}: {summary(r, stop, time.perf_counter() - w)}")
