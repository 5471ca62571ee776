"""The NC feed axis in OpenModelica's OMSimulator (Python package
`OMSimulator`, 3.0): OMSimulator loads the SSP archive itself — components,
connections, parameter bindings, the default experiment and the fixed step
of its weakly coupled master (the SSD's `org.openmodelica` annotation,
`oms:SimulationInformation name="ma" method="oms_ma" fixedStepSize`).
The archive is checked with `ssp_system.load` first.

OMSimulator's weakly coupled master steps every FMU on the outputs of the
previous communication point (Jacobi), like libcosim. Its CSV result has a
row at every communication point; the last row of a time (it writes the
point again after the inputs are exchanged) is the one kept.

    .venv/bin/python scripts/nc_axis_omsimulator.py [SSP] [step_size] [stop_time]

The OMSimulator wheel is not on PyPI in a form that installs here: see the
README's engine list (`pip install` the wheel into .venv).
"""

import csv
import pathlib
import shutil
import sys
import tempfile

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import ssp_system  # noqa: E402
from nc_axis_fmpy import OUTPUTS, SSP  # noqa: E402


def read_csv(path):
    """{column: array} of an OMSimulator CSV result, one row per time (the
    last row written for a time wins)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head, body = rows[0], rows[1:]
    last = {}
    for row in body:
        last[float(row[0])] = row
    times = sorted(last)
    return {name: np.array([float(last[t][i]) for t in times]) for i, name in enumerate(head)}


def run(h=1e-3, stop=8.0, ssp=SSP, parameters=None, outputs=OUTPUTS):
    """Simulate NCAxis.ssp in OMSimulator; returns {"t": ..., key: array}
    like nc_axis_fmpy.run, without the initial point (t = h, 2h, ..., stop)."""
    from OMSimulator import SSP as OmsSSP

    system = ssp_system.load(ssp)
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="oms_"))
    try:
        model = OmsSSP(str(pathlib.Path(ssp).resolve()), temp_dir=str(tmp / "work")).instantiate()
        # the SSD's own experiment and step, checked, not set: a run that
        # needs these calls reads the archive differently from the others
        model.setStopTime(stop)
        if abs(h - 1e-3) > 1e-15:
            model.setFixedStepSize(h)
        result = tmp / "oms.csv"
        model.setResultFile(str(result))
        model.setLoggingInterval(h)
        for key, value in (parameters or {}).items():
            comp, var = system.target(key)
            setter = {"Real": model.setReal, "Integer": model.setInteger,
                      "Boolean": model.setBoolean, "String": model.setString}[var.type]
            setter(f"{model.modelName}.{system.name}.{comp}.{var.name}", value)
        # (each call raises RuntimeError with OMSimulator's status on failure)
        model.initialize()
        model.simulate()
        model.terminate()
        model.delete()
        table = read_csv(result)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    t = table["time"]
    keep = t > h / 2
    res = {"t": t[keep]}
    for key, comp, var in outputs:
        # columns are <system>.<component>.<variable>
        col = next((c for c in table if c.endswith(f".{comp}.{var}")), None)
        if col is None:
            raise RuntimeError(f"OMSimulator's result has no column for {comp}.{var}")
        res[key] = table[col][keep]
    return res


if __name__ == "__main__":
    from nc_axis_fmpy import engine_main

    engine_main("nc_axis_omsimulator.py", run, errors=(ImportError,))
