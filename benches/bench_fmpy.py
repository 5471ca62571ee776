"""Time fmpy's simulate_fmu on the benchmark case of benches/servo_valve.rs.

A 1 s step response of the ServoValve (0 -> 10 mA at t = 0.1 s), 1 ms
communication steps, rel_tol = 1e-6, through fmpy's Python master loop.
Prints wall time per simulated second, the real-time factor and the ratio
to the native doStep loop (run `cargo bench --bench servo_valve` for that).

    .venv/bin/python benches/bench_fmpy.py [path/to/ServoValve.fmu]
"""

import pathlib
import sys
import time

import numpy as np
from fmpy import read_model_description, extract, simulate_fmu
from fmpy.fmi2 import FMU2Slave

REPO = pathlib.Path(__file__).resolve().parents[1]


def main() -> None:
    fmu = sys.argv[1] if len(sys.argv) > 1 else str(REPO / "target" / "fmu" / "ServoValve.fmu")
    signal = np.array([(0.0, 0.0), (0.1, 0.0), (0.1, 0.01), (1.0, 0.01)],
                      dtype=[("time", float), ("i_diff", float)])
    md = read_model_description(fmu)
    unzip = extract(fmu)
    runs = []
    for _ in range(3):
        t0 = time.perf_counter()
        simulate_fmu(unzip, model_description=md, fmi_type="CoSimulation", stop_time=1.0,
                     step_size=1e-3, output_interval=1e-3, input=signal,
                     output=["y_spool", "Q_A"])
        runs.append(time.perf_counter() - t0)
    wall = min(runs)
    print(f"fmpy simulate_fmu: {wall * 1e3:.1f} ms per simulated second ({1 / wall:.0f}x real time)")

    # the FMU's own share: a bare FMU2Slave loop with one get per step
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    slave.instantiate()
    best = float("inf")
    for _ in range(3):
        slave.reset()
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        t0 = time.perf_counter()
        for k in range(1000):
            if k == 100:
                slave.setReal([vr["i_diff"]], [0.01])
            slave.doStep(k * 1e-3, 1e-3)
            slave.getReal([vr["y_spool"]])
        best = min(best, time.perf_counter() - t0)
        slave.terminate()
    slave.freeInstance()
    print(f"fmpy FMU2Slave loop: {best * 1e3:.1f} ms per simulated second ({1 / best:.0f}x real time)")
    print(f"ratio simulate_fmu / bare loop: {wall / best:.1f}")


if __name__ == "__main__":
    main()
