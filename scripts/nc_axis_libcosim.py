"""The NC feed axis in the Open Simulation Platform's libcosim (libcosimpy):
libcosim loads the same SSP archive (`target/fmu/NCAxis.ssp`) itself — its
connections, parameter bindings and the OSP fixed-step annotation; no OSP
system-structure file is needed. The archive is checked with
`ssp_system.load` first, because libcosim does not check units or missing
connections.

libcosim's fixed-step algorithm steps all FMUs on the previous step's outputs
(Jacobi). Times are integer nanoseconds in libcosim.

    .venv/bin/python scripts/nc_axis_libcosim.py [SSP] [step_size] [stop_time]
"""

import pathlib
import shutil
import sys
import tempfile

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import ssp_system  # noqa: E402
from nc_axis_fmpy import OUTPUTS, SSP  # noqa: E402

NS_PER_S = 1_000_000_000


def _ns(t):
    return int(round(t * NS_PER_S))


def run(h=1e-3, stop=8.0, ssp=SSP, parameters=None, outputs=OUTPUTS):
    """Simulate in libcosim; returns {"t": ..., key: array} like nc_axis_fmpy.run
    but without the initial point (t = h, 2h, ..., stop)."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy._internal import get_last_error_message

    system = ssp_system.load(ssp)
    log_output_level(CosimLogLevel.ERROR)
    # libcosim reads the SSD's element names literally: hand it the same
    # system written with the standard prefixes
    tmp = tempfile.mkdtemp(prefix="ssp_std_")
    try:
        std = ssp_system.with_standard_prefixes(ssp, pathlib.Path(tmp) / pathlib.Path(ssp).name)
        ex = CosimExecution.from_ssp_file(str(std), step_size=_ns(h))
    except AssertionError as e:
        sources = ", ".join(f"{n} = {c.source}" for n, c in system.components.items())
        raise RuntimeError(f"libcosim could not load {ssp} ({sources}): {get_last_error_message()}") from e
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    index = {}
    for info in ex.slave_infos():
        name = info.name.decode()
        index[name] = (info.index, {v.name.decode(): v.reference for v in ex.slave_variables(info.index)})
    for key, value in (parameters or {}).items():
        comp, var = system.target(key)
        slave, vr = index[comp][0], index[comp][1][var.name]
        {"Real": ex.real_initial_value, "Integer": ex.integer_initial_value,
         "Boolean": ex.boolean_initial_value, "String": ex.string_initial_value}[var.type](slave, vr, value)
    n = ssp_system.step_count(0.0, stop, h)
    obs = CosimObserver.create_time_series(buffer_size=n + 10)
    ex.add_observer(obs)
    probes = [(key, *index[c][:1], index[c][1][v]) for key, c, v in outputs]
    for _, slave, vr in probes:
        obs.start_time_series(slave, vr, CosimVariableType.REAL)
    ok = ex.simulate_until(_ns(stop))
    if not ok:
        raise RuntimeError(f"libcosim stopped: {get_last_error_message()}")
    res = {}
    for key, slave, vr in probes:
        # (libcosimpy 0.0.6 trims samples by counting step numbers equal to 0,
        # so step 0 cannot be read back: the series start at step 1, t = h)
        times, steps, values = obs.time_series_real_samples(slave, vr, from_step=1, sample_count=n)
        if len(values) != n or steps[-1] != n:
            raise RuntimeError(f"libcosim returned {len(values)} of {n} samples of {key}")
        res[key] = np.asarray(values)
        res.setdefault("t", np.asarray(times, dtype=float) / NS_PER_S)
    return res


if __name__ == "__main__":
    from nc_axis_fmpy import engine_main

    engine_main("nc_axis_libcosim.py", run)
