"""Read an SSP archive (System Structure and Parameterization 1.0) of FMUs and
check its coupling against the FMUs' own modelDescription.xml, so that every
engine (the fmpy master, libcosim, a dask sweep) starts from a checked system
or stops with a clear error before any FMU is stepped.

Checks, each a `CouplingError` naming the element, connector and FMU:
- the SSD conforms to the SSP 1.0 schema (fmpy's XSDs);
- every component's FMU is in the archive; every connector, parameter and
  connection end names a variable of that FMU with a matching causality
  (connector kind input/output, parameters are parameters) and type;
- units: a connector's or parameter's unit is defined in the SSD's <Units> and
  is the same physical unit (SI base-unit exponents, factor and offset) as the
  FMU variable's unit; both ends of a connection carry the same unit (no
  conversion is applied by this coupling);
- every input connector is driven by exactly one connection (a missing
  connection would leave it silently at its start value).

    .venv/bin/python scripts/ssp_system.py target/fmu/NCAxis.ssp
"""

import dataclasses
import pathlib
import shutil
import sys
import tempfile
import weakref
import xml.etree.ElementTree as ET
import zipfile

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
BASE = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")
# value element of a connector / parameter -> FMI type
TYPES = {"Real": "Real", "Integer": "Integer", "Boolean": "Boolean", "String": "String"}


class CouplingError(ValueError):
    """The SSP does not describe a consistent coupling of its FMUs."""


@dataclasses.dataclass
class Connector:
    name: str
    kind: str  # input | output | parameter
    type: str
    unit: str | None


@dataclasses.dataclass
class Component:
    name: str
    source: str
    fmu: pathlib.Path  # extracted .fmu file
    md: object  # fmpy ModelDescription
    connectors: dict
    parameters: dict  # variable name -> value (typed)

    def variable(self, name):
        return self._vars[name]

    def __post_init__(self):
        self._vars = {v.name: v for v in self.md.modelVariables}


@dataclasses.dataclass
class Connection:
    start: tuple  # (component, connector)
    end: tuple

    def __str__(self):
        return f"{self.start[0]}.{self.start[1]} -> {self.end[0]}.{self.end[1]}"


@dataclasses.dataclass
class System:
    name: str
    path: pathlib.Path
    components: dict  # name -> Component, in SSD order (the Gauss-Seidel order)
    connections: list
    start_time: float
    stop_time: float
    step_size: float | None

    def target(self, key):
        """"component.variable" -> (component name, variable), checked."""
        comp, _, var = key.partition(".")
        if comp not in self.components:
            raise CouplingError(f"{key}: no component '{comp}' in {self.path.name}")
        c = self.components[comp]
        try:
            return comp, c.variable(var)
        except KeyError:
            raise CouplingError(f"{key}: {c.source} has no variable '{var}'") from None

    def nominal(self, key):
        """The value "component.variable" starts with: its parameter binding,
        else the FMU's start value."""
        comp, var = self.target(key)
        return self.components[comp].parameters.get(var.name, var.start)


def step_count(t0, stop, h):
    """Steps of `h` from `t0` to `stop`; an error unless they land on it."""
    n = int(round((stop - t0) / h))
    if abs(n * h - (stop - t0)) > 1e-9 * max(1.0, abs(stop)):
        raise ValueError(f"stop - start = {stop - t0} s is not a multiple of the step {h} s")
    return n


def _unit_signature(unit):
    """(exponents..., factor, offset) of an SSD <ssc:Unit> or an fmpy Unit."""
    if unit is None:
        return None
    b = unit
    return tuple(int(getattr(b, k, 0) or 0) for k in BASE) + (
        float(getattr(b, "factor", 1.0) or 1.0), float(getattr(b, "offset", 0.0) or 0.0))


class _SsdUnit:
    def __init__(self, el):
        bu = el.find("ssc:BaseUnit", NS)
        attrs = {} if bu is None else bu.attrib
        for k in BASE:
            setattr(self, k, int(attrs.get(k, 0)))
        self.factor = float(attrs.get("factor", 1.0))
        self.offset = float(attrs.get("offset", 0.0))


def _fmu_unit(md, var):
    """Unit name and SI signature of an FMU variable (fmpy model description)."""
    name = var.unit or (var.declaredType.unit if var.declaredType is not None else None)
    if not name:
        return None, None
    for u in md.unitDefinitions:
        if u.name == name:
            return name, _unit_signature(u.baseUnit) if u.baseUnit is not None else None
    return name, None


def _value_element(el):
    for t in TYPES:
        v = el.find(f"ssc:{t}", NS)
        if v is None:
            v = el.find(f"ssv:{t}", NS)
        if v is not None:
            return t, v
    return None, None


def _typed(t, text):
    if t == "Real":
        return float(text)
    if t == "Integer":
        return int(text)
    if t == "Boolean":
        return text.strip().lower() in ("true", "1")
    return text


def _check_unit(where, unit, units, md, var):
    """A connector's/parameter's unit against the SSD's <Units> and the FMU."""
    fmu_name, fmu_sig = _fmu_unit(md, var)
    if unit is None:
        return
    if unit not in units:
        raise CouplingError(f"{where}: unit '{unit}' is not defined in the SSD's <Units>")
    if fmu_name is None:
        raise CouplingError(f"{where}: declares unit '{unit}' but the FMU's {var.name} has no unit")
    ssd_sig = _unit_signature(units[unit])
    if unit != fmu_name and ssd_sig != fmu_sig:
        raise CouplingError(
            f"unit mismatch: {where} is declared in '{unit}' but the FMU's {var.name} is in "
            f"'{fmu_name}' (no unit conversion is applied)")
    if fmu_sig is not None and ssd_sig != fmu_sig:
        raise CouplingError(
            f"unit mismatch: {where}: the SSD defines '{unit}' differently from the FMU")


def with_standard_prefixes(ssp_path, out_path):
    """A copy of the archive whose SSD is written with the prefixes of the
    SSP standard (ssd:, ssc:, ssv:, osp:). The same XML to any namespace-aware
    reader, but libcosim matches the element names literally and rejects a
    default namespace or other prefixes. Returns `out_path`, or `ssp_path`
    itself when it already uses them."""
    ssp_path, out_path = pathlib.Path(ssp_path), pathlib.Path(out_path)
    with zipfile.ZipFile(ssp_path) as zf:
        text = zf.read("SystemStructure.ssd").decode("utf-8")
    if all(f'xmlns:{p}="{ns}"' in text for p, ns in NS.items() if f'"{ns}"' in text) \
            and "<ssd:SystemStructureDescription" in text:
        return ssp_path
    for prefix, ns in NS.items():
        ET.register_namespace(prefix, ns)
    root = ET.fromstring(text)
    new = ET.tostring(root, encoding="unicode", xml_declaration=True)
    with zipfile.ZipFile(ssp_path) as src, zipfile.ZipFile(out_path, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = new.encode("utf-8") if item.filename == "SystemStructure.ssd" else src.read(item)
            dst.writestr(item, data)
    return out_path


def load(ssp_path, workdir=None) -> System:
    """Read and check `ssp_path`; the FMUs are extracted into `workdir` (by
    default a temporary directory, removed when the System is garbage
    collected)."""
    from fmpy.ssp.ssd import read_ssd

    ssp_path = pathlib.Path(ssp_path)
    if not ssp_path.exists():
        raise CouplingError(f"{ssp_path}: no such SSP archive")
    try:
        read_ssd(str(ssp_path), validate=True)
    except Exception as e:  # fmpy raises plain Exceptions for schema errors
        raise CouplingError(f"{ssp_path.name}: SystemStructure.ssd is not valid SSP 1.0: {e}") from e
    own_dir = workdir is None
    workdir = pathlib.Path(workdir or tempfile.mkdtemp(prefix="ssp_"))
    try:
        return _load(ssp_path, workdir, own_dir)
    except BaseException:
        if own_dir:
            shutil.rmtree(workdir, ignore_errors=True)
        raise


def _fmu_description(fmu, where):
    """The FMU's model description, after checking that it is an FMU this
    platform can load: a zip archive with modelDescription.xml and an ELF
    shared object at binaries/linux64/<modelIdentifier>.so. Anything else is
    a CouplingError naming `where` (an engine would fail later with a
    message about a temporary file)."""
    from fmpy import read_model_description

    try:
        with zipfile.ZipFile(fmu) as z:
            names = set(z.namelist())
            if "modelDescription.xml" not in names:
                raise CouplingError(f"{where}: no modelDescription.xml in the FMU")
            md = read_model_description(str(fmu))
            ident = md.coSimulation.modelIdentifier if md.coSimulation else None
            if ident is None:
                raise CouplingError(f"{where}: not a co-simulation FMU")
            so = f"binaries/linux64/{ident}.so"
            if so not in names:
                raise CouplingError(f"{where}: no {so} (no binary for this platform)")
            head = z.read(so)[:18]
    except zipfile.BadZipFile as e:
        raise CouplingError(f"{where}: not a valid FMU (not a zip archive: {e}; truncated?)") from None
    # ELF magic, and e_type (bytes 16-17, little endian) 3 = shared object
    if head[:4] != b"\x7fELF" or len(head) < 18 or int.from_bytes(head[16:18], "little") != 3:
        raise CouplingError(f"{where}: {so} is not a shared library")
    return md


def _load(ssp_path, workdir, own_dir):
    with zipfile.ZipFile(ssp_path) as zf:
        zf.extractall(workdir)
    root = ET.parse(workdir / "SystemStructure.ssd").getroot()
    units = {u.get("name"): _SsdUnit(u) for u in root.findall("ssd:Units/ssc:Unit", NS)}
    system_el = root.find("ssd:System", NS)

    components = {}
    for c in system_el.findall("ssd:Elements/ssd:Component", NS):
        name, source = c.get("name"), c.get("source")
        fmu = workdir / source
        if not fmu.exists():
            raise CouplingError(f"component '{name}': {source} is not in {ssp_path.name}")
        md = _fmu_description(fmu, f"component '{name}': {source} in {ssp_path.name}")
        variables = {v.name: v for v in md.modelVariables}
        connectors = {}
        for k in c.findall("ssd:Connectors/ssd:Connector", NS):
            cname, kind = k.get("name"), k.get("kind")
            t, v = _value_element(k)
            where = f"connector {name}.{cname}"
            var = variables.get(cname)
            if var is None:
                raise CouplingError(f"{where}: {source} has no variable '{cname}'")
            if kind in ("input", "output") and var.causality != kind:
                raise CouplingError(
                    f"{where}: declared {kind} but {cname} is {var.causality} in {source}")
            if t is not None and TYPES[t] != var.type:
                raise CouplingError(f"{where}: declared {t} but {cname} is {var.type} in {source}")
            unit = v.get("unit") if v is not None else None
            _check_unit(where, unit, units, md, var)
            connectors[cname] = Connector(cname, kind, var.type, unit)
        parameters = {}
        for p in c.findall(".//ssv:ParameterSet/ssv:Parameters/ssv:Parameter", NS):
            pname = p.get("name")
            t, v = _value_element(p)
            where = f"parameter {name}.{pname}"
            var = variables.get(pname)
            if var is None:
                raise CouplingError(f"{where}: {source} has no variable '{pname}'")
            if var.causality not in ("parameter", "input"):
                raise CouplingError(f"{where}: {pname} is {var.causality} in {source}, not a parameter")
            if t is None or TYPES[t] != var.type:
                raise CouplingError(f"{where}: value of type {t} for the {var.type} variable {pname}")
            _check_unit(where, v.get("unit"), units, md, var)
            parameters[pname] = _typed(t, v.get("value"))
        components[name] = Component(name, source, fmu, md, connectors, parameters)

    connections = []
    for k in system_el.findall("ssd:Connections/ssd:Connection", NS):
        conn = Connection((k.get("startElement"), k.get("startConnector")),
                          (k.get("endElement"), k.get("endConnector")))
        for (el, cn), role, kind in ((conn.start, "start", "output"), (conn.end, "end", "input")):
            if el is None:
                raise CouplingError(f"connection {conn}: its {role} names no element (connectors of the "
                                    "system itself are not supported; name the component)")
            if el not in components:
                raise CouplingError(f"connection {conn}: no component '{el}'")
            c = components[el].connectors.get(cn)
            if c is None:
                raise CouplingError(f"connection {conn}: '{el}' has no connector '{cn}'")
            if c.kind != kind:
                raise CouplingError(f"connection {conn}: its {role} {el}.{cn} is an {c.kind}, not an {kind}")
        a = components[conn.start[0]].connectors[conn.start[1]]
        b = components[conn.end[0]].connectors[conn.end[1]]
        if a.type != b.type:
            raise CouplingError(f"connection {conn}: {a.type} to {b.type}")
        if a.unit != b.unit and _unit_signature(units.get(a.unit)) != _unit_signature(units.get(b.unit)):
            raise CouplingError(
                f"unit mismatch: connection {conn} joins '{a.unit}' to '{b.unit}' (no unit conversion is applied)")
        connections.append(conn)

    for cname, comp in components.items():
        for k in comp.connectors.values():
            if k.kind != "input":
                continue
            drivers = [c for c in connections if c.end == (cname, k.name)]
            if not drivers:
                raise CouplingError(
                    f"missing connection: the input connector {cname}.{k.name} is driven by no "
                    f"connection (it would stay at its start value)")
            if len(drivers) > 1:
                raise CouplingError(
                    f"input connector {cname}.{k.name} is driven by {len(drivers)} connections: "
                    + ", ".join(map(str, drivers)))

    de = root.find("ssd:DefaultExperiment", NS)
    start = float(de.get("startTime", 0.0)) if de is not None else 0.0
    stop = float(de.get("stopTime", 1.0)) if de is not None else 1.0
    fs = root.find(".//osp:FixedStepAlgorithm", NS)
    step = float(fs.get("baseStepSize")) if fs is not None else None
    system = System(root.get("name"), ssp_path, components, connections, start, stop, step)
    if own_dir:
        weakref.finalize(system, shutil.rmtree, workdir, True)
    return system


if __name__ == "__main__":
    s = load(sys.argv[1])
    print(f"{s.name}: {len(s.components)} components, {len(s.connections)} connections, "
          f"{s.start_time}..{s.stop_time} s, step {s.step_size} s: coupling OK")
    for c in s.connections:
        print("  ", c)
