"""The NC feed axis in Vico's ecos (PyPI `ecospy`; its native library needs
Debian's `libtbb12`): ecos loads the SSP archive itself — components,
connections and the parameter sets. The archive is checked with
`ssp_system.load` first.

Two things an ecos user must know about any SSP, ours included:
- ecos applies one *named* parameter set, the one given to
  `init(parameter_set=NAME)`, and none after a plain `init()`. Every
  component's set in NCAxis.ssp is named after the system, `NCAxis`, so
  `init(parameter_set="NCAxis")` applies them all.
- ecos reads no step size from the SSD (neither `osp:FixedStepAlgorithm`
  nor the default experiment): it is the `step_size` of `EcosSimulation`.
  This script passes the SSD's `baseStepSize`.

ecos's fixed-step algorithm sets every FMU's inputs from the others'
outputs of the previous communication point (Jacobi), as libcosim and
OMSimulator do; values are read with `get_real("component::variable")` at
every step (its CSV writer prints six decimals, too few for micrometres).

    .venv/bin/python scripts/nc_axis_ecos.py [SSP] [step_size] [stop_time]
"""

import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import ssp_system  # noqa: E402
from nc_axis_fmpy import OUTPUTS, SSP  # noqa: E402

PARAMETER_SET = "NCAxis"


def run(h=None, stop=8.0, ssp=SSP, parameters=None, outputs=OUTPUTS, parameter_set=PARAMETER_SET):
    """Simulate in ecos; returns {"t": ..., key: array} like nc_axis_fmpy.run
    without the initial point (t = h, 2h, ..., stop)."""
    from ecospy import EcosLib, EcosSimulation

    system = ssp_system.load(ssp)
    h = h or system.step_size or 1e-3
    n = ssp_system.step_count(0.0, stop, h)
    EcosLib.set_log_level("warn")
    res = {key: np.empty(n) for key, _, _ in outputs}
    res["t"] = np.empty(n)
    with EcosSimulation(ssp_path=str(pathlib.Path(ssp).resolve()), step_size=h) as sim:
        for key, value in (parameters or {}).items():
            comp, var = system.target(key)
            setter = {"Real": sim.set_real, "Integer": sim.set_integer,
                      "Boolean": sim.set_bool, "String": sim.set_string}[var.type]
            setter(f"{comp}::{var.name}", value)
        if not sim.init(parameter_set=parameter_set):
            raise RuntimeError(f"ecos could not initialise {ssp}")
        ids = [(key, f"{comp}::{var}") for key, comp, var in outputs]
        for k in range(n):
            sim.step(1)
            res["t"][k] = (k + 1) * h  # ecos accumulates its time as a float sum
            for key, ident in ids:
                res[key][k] = sim.get_real(ident)
        sim.terminate()
    return res


if __name__ == "__main__":
    from nc_axis_fmpy import engine_main

    engine_main("nc_axis_ecos.py", run, errors=(ImportError,))
