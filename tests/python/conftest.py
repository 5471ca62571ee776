"""Shared fixtures for the fmpy tests.

The FMUs are looked up in $HYDROSERVO_FMU_DIR (default: <repo>/target/fmu),
which `cargo run --release -p fmu` fills.
"""

import os
import pathlib
import shutil
import tempfile

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = pathlib.Path(os.environ.get("HYDROSERVO_FMU_DIR", REPO / "target" / "fmu"))

KGF_CM2 = 98066.5  # Pa
MA = 1e-3  # A
L_MIN = 1e-3 / 60.0  # m^3/s


def fmu_file(model: str) -> pathlib.Path:
    path = FMU_DIR / f"{model}.fmu"
    if not path.exists():
        pytest.fail(f"{path} missing: run `cargo run --release -p fmu` first")
    return path


@pytest.fixture(scope="session")
def servo_fmu() -> str:
    return str(fmu_file("ServoValve"))


@pytest.fixture(scope="session")
def servo_unzipped(servo_fmu):
    from fmpy import extract

    d = tempfile.mkdtemp(prefix="servo_")
    extract(servo_fmu, d)
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="session")
def servo_md(servo_fmu):
    from fmpy import read_model_description

    return read_model_description(servo_fmu)


@pytest.fixture(scope="session")
def servo_vr(servo_md):
    """name -> value reference, from the FMU's own modelDescription.xml."""
    return {v.name: v.valueReference for v in servo_md.modelVariables}


def new_slave(md, unzipdir, name="inst", logger=None):
    """An instantiated FMU2Slave (caller runs setup/init)."""
    from fmpy.fmi2 import FMU2Slave

    slave = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipdir,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName=name,
    )
    if logger is None:
        slave.instantiate()
    else:
        slave.instantiate(callbacks=logger)
    return slave


@pytest.fixture(scope="session")
def guide_fmu():
    """The HydrostaticGuide FMU unpacked once for the session (guide_sim.GuideFMU)."""
    from fmpy import extract

    from guide_sim import GuideFMU

    d = tempfile.mkdtemp(prefix="guide_")
    extract(str(fmu_file("HydrostaticGuide")), d)
    yield GuideFMU(d)
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture
def log():
    """Records every message the FMUs send through the fmpy logger proxy."""
    from fmi_log import LogRecorder, make_callbacks, restore_print_logger

    rec = LogRecorder()
    rec.callbacks = make_callbacks(rec)
    yield rec
    # hand the proxy back to fmpy's printing logger for tests in other files
    restore_print_logger()


@pytest.fixture(autouse=True)
def _fmpy_logger_stays_alive():
    """After each test: fmpy's logger proxy points at a live logger again (a
    test that passed `logger=` to simulate_fmu leaves it pointing at a freed
    callback; see scripts/nc_axis_fmpy.keep_fmpy_logger_alive)."""
    yield
    import sys

    sys.path.insert(0, str(REPO / "scripts"))
    import nc_axis_fmpy

    nc_axis_fmpy.keep_fmpy_logger_alive()
