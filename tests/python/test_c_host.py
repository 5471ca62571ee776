"""Proof that any C host can use the FMU: tests/c/host.c.

* The cbindgen header ``hydroservo_fmi2.h`` compiles together with the
  official ``fmi2Functions.h`` (shipped with fmpy) and every exported FMI 2.0
  function is assigned to a pointer of its official ``fmi2...TYPE``
  (``-DTYPECHECK -c``: compile only, nothing is linked).
* Negative controls show that check can fail: a conflicting prototype, a
  wrong assignment and a drifted copy of the generated header are all
  compile errors.
* The runtime host loads the binary with dlopen/dlsym only, runs a current
  step and prints y_spool and Q_A, which must equal fmpy's numbers for the
  same scenario (same binary, same inputs).
"""

import os
import pathlib
import re
import shutil
import subprocess

import pytest

from conftest import FMU_DIR, MA, new_slave

REPO = pathlib.Path(__file__).resolve().parents[2]
HOST_C = REPO / "tests" / "c" / "host.c"

def _official_fmi2_functions():
    """Every function the FMI 2.0 standard defines (its fmi2…TYPE typedefs in
    the official fmi2FunctionTypes.h shipped with fmpy): the list the
    library must export and the C host must check, taken from the standard
    rather than kept by hand."""
    import fmpy

    header = pathlib.Path(os.path.dirname(fmpy.__file__)) / "c-code" / "fmi2FunctionTypes.h"
    names = re.findall(r"typedef\s+[\w\s\*]+?\(?\s*(fmi2\w+)TYPE\s*\)?\s*\(", header.read_text())
    return sorted(set(names))


FMI2_ALL = _official_fmi2_functions()

CFLAGS = ["-std=c11", "-Wall", "-Wextra", "-pedantic", "-Werror"]

N_STEPS = 300
H = 1e-3
K_STEP = 100  # i_diff = 10 mA from t = 0.1 s
I_STEP = 10 * MA


@pytest.fixture(scope="session")
def gcc():
    path = shutil.which("gcc")
    if path is None:
        pytest.fail("gcc not found on PATH (needed to prove a C host works)")
    return path


@pytest.fixture(scope="session")
def fmpy_c_code():
    import fmpy

    d = pathlib.Path(os.path.dirname(fmpy.__file__)) / "c-code"
    return d


@pytest.fixture(scope="session")
def include_dir():
    d = FMU_DIR / "include"
    if not (d / "hydroservo_fmi2.h").exists():
        pytest.fail(f"{d / 'hydroservo_fmi2.h'} missing: the cbindgen header is not in the FMU dir")
    return d


@pytest.fixture(scope="session")
def servo_lib(servo_unzipped, servo_md):
    """The binary fmpy loads: the one inside ServoValve.fmu."""
    lib = pathlib.Path(servo_unzipped, "binaries", "linux64", servo_md.coSimulation.modelIdentifier + ".so")
    assert lib.is_file(), lib
    return lib


def compile_c(gcc, args, cwd):
    return subprocess.run([gcc, *args], cwd=cwd, capture_output=True, text=True, timeout=120)


def includes(fmpy_c_code, include_dir):
    # the header's directory first: a test may put a modified copy in front
    return [f"-I{include_dir}", f"-I{fmpy_c_code}"]


# ---------------------------------------------------------------- compile-time checks


def test_fmpy_ships_the_official_headers(fmpy_c_code):
    for h in ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h"):
        assert (fmpy_c_code / h).is_file(), f"{h} not in {fmpy_c_code}"
    text = (fmpy_c_code / "fmi2Functions.h").read_text()
    assert "fmi2GetRealTYPE" in text and "fmi2DoStepTYPE" in text


def test_header_includes_official_fmi2Functions(include_dir):
    text = (include_dir / "hydroservo_fmi2.h").read_text()
    assert re.search(r'#include\s+"fmi2Functions\.h"', text)
    for name in FMI2_ALL:
        assert re.search(rf"\b{name}\s*\(", text), f"{name} not declared in hydroservo_fmi2.h"


def test_host_checks_every_exported_function(servo_lib):
    """host.c assigns each FMI 2.0 function to its official type, and the
    library exports exactly these fmi2 functions (none unchecked)."""
    src = HOST_C.read_text()
    tc = src[src.index("#ifdef TYPECHECK") : src.index("#else /* the runtime host */")]
    for name in FMI2_ALL:
        assert re.search(rf"\b{name}TYPE\s*\*\s*\w+\s*=\s*{name}\s*;", tc), f"no type check of {name}"
        assert re.search(rf"LOAD\(\w+,\s*{name}\)", src), f"runtime host does not load {name}"

    nm = shutil.which("nm")
    if nm is None:
        import ctypes

        lib = ctypes.CDLL(str(servo_lib))
        missing = [n for n in FMI2_ALL if not hasattr(lib, n)]
        assert not missing, missing
        return
    out = subprocess.run([nm, "-D", "--defined-only", str(servo_lib)], capture_output=True, text=True, check=True)
    exported = {line.split()[-1] for line in out.stdout.splitlines() if line.split() and line.split()[-1].startswith("fmi2")}
    assert exported == set(FMI2_ALL), (
        f"exported but not checked: {sorted(exported - set(FMI2_ALL))}; "
        f"checked but not exported: {sorted(set(FMI2_ALL) - exported)}"
    )


def test_typecheck_compiles(gcc, fmpy_c_code, include_dir, tmp_path):
    obj = tmp_path / "typecheck.o"
    r = compile_c(gcc, [*CFLAGS, *includes(fmpy_c_code, include_dir), "-DTYPECHECK", "-c", str(HOST_C), "-o", str(obj)], tmp_path)
    assert r.returncode == 0, f"type check failed:\n{r.stderr}"
    assert obj.is_file()
    nm = shutil.which("nm")
    if nm:
        # every function really was referenced by the check (left undefined: nothing linked)
        out = subprocess.run([nm, "-u", str(obj)], capture_output=True, text=True, check=True)
        undefined = {line.split()[-1] for line in out.stdout.splitlines() if line.strip()}
        assert set(FMI2_ALL) <= undefined, sorted(set(FMI2_ALL) - undefined)


def test_typecheck_negative_control_conflicting_prototype(gcc, fmpy_c_code, tmp_path):
    bad = tmp_path / "bad_prototype.c"
    bad.write_text('#include "fmi2Functions.h"\nint fmi2GetReal(void *c, int n);\n')
    r = compile_c(gcc, [*CFLAGS, f"-I{fmpy_c_code}", "-c", str(bad), "-o", str(tmp_path / "bad.o")], tmp_path)
    assert r.returncode != 0, "a prototype conflicting with fmi2Functions.h compiled"
    assert "conflicting types" in r.stderr, r.stderr


def test_typecheck_negative_control_wrong_assignment(gcc, fmpy_c_code, include_dir, tmp_path):
    r = compile_c(
        gcc,
        [*CFLAGS, *includes(fmpy_c_code, include_dir), "-DTYPECHECK", "-DTYPECHECK_MUST_FAIL", "-c", str(HOST_C), "-o", str(tmp_path / "x.o")],
        tmp_path,
    )
    assert r.returncode != 0, "assigning fmi2SetReal to an fmi2GetRealTYPE* compiled"
    assert "incompatible pointer type" in r.stderr, r.stderr


@pytest.mark.parametrize(
    "name,pattern,replacement",
    [
        # size_t nvr -> int nvr
        ("fmi2GetReal", r"(fmi2Status fmi2GetReal\(fmi2Component c,\s*const fmi2ValueReference \*vr,\s*)size_t(\s+nvr)", r"\1int\2"),
        # fmi2Boolean -> int* for the last argument
        ("fmi2DoStep", r"(fmi2Real\s+communicationStepSize,\s+)fmi2Boolean(\s+noSetFMUStatePriorToCurrentPoint)", r"\1int *\2"),
        # void -> fmi2Status return type
        ("fmi2FreeInstance", r"\bvoid(\s+fmi2FreeInstance\()", r"fmi2Status\1"),
    ],
    ids=["GetReal-nvr-int", "DoStep-last-arg", "FreeInstance-return"],
)
def test_typecheck_negative_control_drifted_header(name, pattern, replacement, gcc, fmpy_c_code, include_dir, tmp_path):
    """A copy of the generated header with one prototype changed must not compile."""
    text = (include_dir / "hydroservo_fmi2.h").read_text()
    drifted, n = re.subn(pattern, replacement, text)
    assert n == 1, f"could not find the {name} prototype to alter"
    d = tmp_path / "drifted"
    d.mkdir()
    (d / "hydroservo_fmi2.h").write_text(drifted)
    r = compile_c(gcc, [*CFLAGS, *includes(fmpy_c_code, d), "-DTYPECHECK", "-c", str(HOST_C), "-o", str(tmp_path / "x.o")], tmp_path)
    assert r.returncode != 0, f"a drifted {name} prototype compiled"
    assert "conflicting types" in r.stderr or "incompatible" in r.stderr, r.stderr


# ---------------------------------------------------------------- the runtime host


@pytest.fixture(scope="session")
def host_exe(gcc, fmpy_c_code, include_dir, tmp_path_factory):
    d = tmp_path_factory.mktemp("chost")
    exe = d / "host"
    r = compile_c(gcc, [*CFLAGS, *includes(fmpy_c_code, include_dir), str(HOST_C), "-o", str(exe), "-ldl"], d)
    assert r.returncode == 0, f"host.c does not build:\n{r.stderr}"
    return exe


def test_host_is_not_linked_against_the_fmu(host_exe):
    readelf = shutil.which("readelf")
    if readelf is None:
        pytest.skip("readelf not available")
    out = subprocess.run([readelf, "-d", str(host_exe)], capture_output=True, text=True, check=True).stdout
    needed = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", out)
    assert needed, out
    assert not [n for n in needed if "ServoValve" in n or "hydroservo" in n], needed


def fmpy_reference(servo_md, servo_unzipped, vr):
    s = new_slave(servo_md, servo_unzipped, name="pyhost")
    try:
        s.setupExperiment(startTime=0.0, stopTime=0.3)
        s.enterInitializationMode()
        s.exitInitializationMode()
        rows = []
        for k in range(N_STEPS):
            if k == K_STEP:
                s.setReal([vr["i_diff"]], [I_STEP])
            s.doStep(k * H, H)
            rows.append(tuple(s.getReal([vr["y_spool"], vr["Q_A"]])))
        s.terminate()
        return rows
    finally:
        s.freeInstance()


def fmpy_me_euler(md, unzipdir, vr):
    """host.c's Model Exchange loop, through fmpy's FMU2Model."""
    import ctypes

    from fmpy.fmi2 import FMU2Model

    m = FMU2Model(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.modelExchange.modelIdentifier,
                  instanceName="pyme")
    m.instantiate()
    try:
        m.setupExperiment(startTime=0.0)
        m.setReal([vr["i_diff"]], [10e-3])
        m.enterInitializationMode()
        m.exitInitializationMode()
        m.newDiscreteStates()
        m.enterContinuousTimeMode()
        nx = md.numberOfContinuousStates
        x, dx = (ctypes.c_double * nx)(), (ctypes.c_double * nx)()
        t = 0.0
        for _ in range(1000):
            m.getContinuousStates(x, nx)
            m.getDerivatives(dx, nx)
            for j in range(nx):
                x[j] += 1e-6 * dx[j]
            t += 1e-6
            m.setTime(t)
            m.setContinuousStates(x, nx)
            m.completedIntegratorStep()
        m.enterEventMode()
        y, q = m.getReal([vr["y_spool"], vr["Q_A"]])
        m.terminate()
    finally:
        m.freeInstance()
    return y, q


def test_c_host_reproduces_fmpy(host_exe, servo_lib, servo_md, servo_unzipped, servo_vr):
    vr = servo_vr
    uri = pathlib.Path(servo_unzipped, "resources").as_uri()
    r = subprocess.run(
        [str(host_exe), str(servo_lib), servo_md.guid, uri, str(vr["i_diff"]), str(vr["y_spool"]), str(vr["Q_A"])],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0, f"host exited {r.returncode}\nstdout:\n{r.stdout[-3000:]}\nstderr:\n{r.stderr}"
    lines = r.stdout.splitlines()
    assert "symbols 44" in lines
    assert "version 2.0" in lines
    assert "platform default" in lines
    assert lines[-1] == "done"
    # the refused doStep came back through the variadic logger, formatted
    assert any(
        ln.startswith("log [chost|3|logStatusError] fmi2DoStep: currentCommunicationPoint = 1") for ln in lines
    ), r.stdout[:2000]

    steps = [tuple(map(float, ln.split()[1:])) for ln in lines if ln.startswith("step ")]
    assert len(steps) == N_STEPS
    (final,) = [tuple(map(float, ln.split()[1:])) for ln in lines if ln.startswith("final ")]

    ref = fmpy_reference(servo_md, servo_unzipped, vr)
    y_ref, q_ref = ref[-1]
    assert y_ref > 1e-5 and q_ref > 0, "the 10 mA step must open the valve"
    assert final[0] == pytest.approx(y_ref, rel=1e-9, abs=0)
    assert final[1] == pytest.approx(q_ref, rel=1e-9, abs=0)
    # the whole trajectory (printed with %.17g, so exact round trip)
    for k, ((t, y, q), (yr, qr)) in enumerate(zip(steps, ref)):
        assert t == pytest.approx((k + 1) * H, rel=1e-12)
        assert y == pytest.approx(yr, rel=1e-9, abs=1e-300), f"step {k}"
        assert q == pytest.approx(qr, rel=1e-9, abs=1e-300), f"step {k}"
    assert [s[1:] for s in steps] == ref, "same binary, same inputs: expected identical numbers"
    # Model Exchange from the same C host: 1000 explicit Euler steps of 1 µs
    # through fmi2GetDerivatives / fmi2SetContinuousStates from the initial
    # state at 10 mA; fmpy's FMU2Model doing the same arithmetic on the same
    # binary must give the same numbers, bit for bit
    (me,) = [ln.split()[1:] for ln in lines if ln.startswith("me ")]
    y_me, q_me, enter, stop, nominal_y = float(me[0]), float(me[1]), int(me[2]), int(me[3]), float(me[4])
    assert (y_me, q_me) == fmpy_me_euler(servo_md, servo_unzipped, vr)
    assert y_me > 1e-5, "10 mA opens the valve"
    assert (enter, stop) == (0, 0)
    assert nominal_y == 1e-4
    assert int(me[5]) == 0, "at 10 mA no stop or contact is engaged"


def test_c_host_run_is_clean_under_valgrind(host_exe, servo_lib, servo_md, servo_unzipped, servo_vr):
    """The whole C host session (instantiate, every call of the API including
    refused ones, FMU states, 1000 steps, free, dlclose) under memcheck: no
    invalid access, nothing of ours left allocated (no suppressions)."""
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        pytest.fail("valgrind not found (./scripts/test.sh installs it: apt-get install valgrind)")
    vr = servo_vr
    uri = pathlib.Path(servo_unzipped, "resources").as_uri()
    r = subprocess.run(
        [valgrind, "--leak-check=full", "--errors-for-leak-kinds=definite,indirect", "--error-exitcode=97",
         str(host_exe), str(servo_lib), servo_md.guid, uri, str(vr["i_diff"]), str(vr["y_spool"]), str(vr["Q_A"])],
        capture_output=True, text=True, timeout=600,
    )
    assert r.returncode == 0, r.stderr[-4000:]
    assert "ERROR SUMMARY: 0 errors" in r.stderr, r.stderr[-2000:]
    assert r.stdout.splitlines()[-1] == "done"


# ---------------------------------------------------------------- many instances under memcheck

LOOP_C = REPO / "tests" / "c" / "loop_host.c"
LOOPS = 1000


@pytest.fixture(scope="session")
def loop_exe(gcc, fmpy_c_code, include_dir, tmp_path_factory):
    d = tmp_path_factory.mktemp("loophost")
    exe = d / "loop_host"
    r = compile_c(gcc, [*CFLAGS, *includes(fmpy_c_code, include_dir), str(LOOP_C), "-o", str(exe), "-ldl"], d)
    assert r.returncode == 0, f"loop_host.c does not build:\n{r.stderr}"
    return exe


def _model_args():
    """guid and the value reference of rerun_recording for each of the three models."""
    from fmpy import read_model_description

    args = []
    for model in ("ServoValve", "HydrostaticGuide", "FeedAxis"):
        md = read_model_description(str(FMU_DIR / f"{model}.fmu"))
        vr = next(v.valueReference for v in md.modelVariables if v.name == "rerun_recording")
        args += [md.guid, str(vr)]
    return args


@pytest.mark.parametrize("recording", ["off", "on"])
def test_thousand_instances_leave_nothing_behind_under_valgrind(recording, loop_exe, servo_lib, tmp_path):
    """1000 × (instantiate, setup, init, 20 steps, FMU state, terminate,
    free), the three models in turn, then dlclose — with each instance's
    Rerun recording off and on (a file each time): memcheck finds no invalid
    access and no definitely or indirectly lost byte. No suppressions: the
    recording's threads are joined and its buffers freed at fmi2FreeInstance."""
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        pytest.fail("valgrind not found (./scripts/test.sh installs it: apt-get install valgrind)")
    rec = str(tmp_path / "loop.rrd") if recording == "on" else "-"
    r = subprocess.run(
        [valgrind, "--leak-check=full", "--errors-for-leak-kinds=definite,indirect", "--error-exitcode=97",
         str(loop_exe), str(servo_lib), str(LOOPS), rec, *_model_args()],
        capture_output=True, text=True, timeout=1800,
    )
    assert r.returncode == 0, r.stderr[-4000:]
    assert "ERROR SUMMARY: 0 errors" in r.stderr, r.stderr[-2000:]
    assert r.stdout.splitlines()[-1] == f"done {LOOPS}"
    leaks = re.search(r"definitely lost: ([\d,]+) bytes.*?indirectly lost: ([\d,]+) bytes", r.stderr, re.S)
    if leaks:  # memcheck prints the summary only when something is still allocated
        assert leaks.group(1) == "0" and leaks.group(2) == "0", r.stderr[-2000:]
    if recording == "on":
        # the last instance's recording is complete and valid
        from recording_util import verify

        rc, out = verify(tmp_path / "loop.rrd")
        assert rc == 0, out


# ---------------------------------------------------------------- FMI 3.0


HOST3_C = HOST_C.parent / "host3.c"


def test_fmi3_c_host_reproduces_fmi2(gcc, fmpy_c_code, include_dir, servo_md, servo_unzipped, servo_vr, tmp_path):
    """host3.c, compiled against hydroservo_fmi3.h and the official
    fmi3Functions.h, loads the FMI 3.0 archive's binary through the official
    fmi3…TYPE pointers and runs the 10 mA step with eventModeUsed and
    earlyReturnAllowed: the same numbers as fmpy on the FMI 2.0 FMU, bit for
    bit (no event at 10 mA, so no step is split), the exact dQ_A/dp_A,
    and a refused call logged through fmi3LogMessageCallback."""
    from fmpy import extract, read_model_description

    exe = tmp_path / "host3"
    r = compile_c(gcc, [*CFLAGS, *includes(fmpy_c_code, include_dir), str(HOST3_C), "-o", str(exe), "-ldl"], tmp_path)
    assert r.returncode == 0, f"host3.c does not build:\n{r.stderr}"
    path = FMU_DIR / "fmi3" / "ServoValve.fmu"
    md3 = read_model_description(str(path))
    d = pathlib.Path(extract(str(path), str(tmp_path / "sv3")))
    lib = d / "binaries" / "x86_64-linux" / f"{md3.coSimulation.modelIdentifier}.so"
    vr = servo_vr
    r = subprocess.run([str(exe), str(lib), md3.guid, str(d / "resources") + "/", str(vr["i_diff"]),
                        str(vr["y_spool"]), str(vr["Q_A"]), str(vr["p_A"])],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, f"host3 exited {r.returncode}\n{r.stdout[-2000:]}\n{r.stderr}"
    lines = r.stdout.splitlines()
    assert lines[0] == "version 3.0" and lines[-1] == "done"
    assert "events 0" in lines
    assert any(ln.startswith("log [3|logStatusError] fmi3DoStep") for ln in lines), r.stdout[-2000:]
    steps = [tuple(map(float, ln.split()[1:])) for ln in lines if ln.startswith("step ")]
    assert len(steps) == N_STEPS
    ref = fmpy_reference(servo_md, servo_unzipped, vr)
    assert [s[1:] for s in steps] == ref, "FMI 3.0 co-simulation is FMI 2.0 co-simulation, bit for bit"
    (dq,) = [float(ln.split()[1]) for ln in lines if ln.startswith("dQdp ")]
    # against a central difference of Q_A in the load pressure at the same point (FMI 2.0, fmpy)
    s = new_slave(servo_md, servo_unzipped, name="cd")
    try:
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        for k in range(N_STEPS):
            if k == K_STEP:
                s.setReal([vr["i_diff"]], [I_STEP])
            s.doStep(k * H, H)
        (p0,) = s.getReal([vr["p_A"]])
        h = 1e-6 * p0
        q = []
        for p in (h, -h, h / 2, -h / 2):
            s.setReal([vr["p_A"]], [p0 + p])
            q.append(s.getReal([vr["Q_A"]])[0])
        d1, d2 = (q[0] - q[1]) / (2 * h), (q[2] - q[3]) / h
        cd = (4 * d2 - d1) / 3
    finally:
        s.freeInstance()
    assert dq < 0, "a load pressure at A reduces the flow out of A"
    assert dq == pytest.approx(cd, rel=1e-6), (dq, cd)
