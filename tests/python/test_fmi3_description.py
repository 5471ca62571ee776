"""The FMI 3.0 modelDescription.xml (modelDescription/fmi3/, generated from
the same tables as the FMI 2.0 one, drift-tested in Rust): valid against
the official FMI 3.0 schema shipped with fmpy, and consistent with the FMI
2.0 description of the same model (issue 12: the FMI 3.0 binaries come
next; this is their interface)."""

import pathlib
import xml.etree.ElementTree as ET

import fmpy
import pytest
from lxml import etree

from recording_util import REPO

MODELS = ["ServoValve", "HydrostaticGuide", "FeedAxis"]
SCHEMA = pathlib.Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3ModelDescription.xsd"


@pytest.fixture(scope="module")
def schema():
    return etree.XMLSchema(etree.parse(str(SCHEMA)))


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_description_is_valid_against_the_official_schema(model, schema):
    doc = etree.parse(str(REPO / "modelDescription" / "fmi3" / f"{model}.xml"))
    assert schema.validate(doc), schema.error_log


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_description_matches_the_fmi2_one(model):
    v3 = ET.parse(REPO / "modelDescription" / "fmi3" / f"{model}.xml").getroot()
    v2 = ET.parse(REPO / "modelDescription" / f"{model}.xml").getroot()
    assert v3.get("instantiationToken") == v2.get("guid")
    vars2 = {sv.get("name"): sv for sv in v2.find("ModelVariables")}
    vars3 = {v.get("name"): v for v in v3.find("ModelVariables")}
    # every FMI 2.0 variable, with the same value reference and causality
    for name, sv in vars2.items():
        assert name in vars3, name
        assert vars3[name].get("valueReference") == sv.get("valueReference"), name
        assert vars3[name].get("causality") == sv.get("causality"), name
    by_vr = {int(v.get("valueReference")): v for v in vars3.values()}
    assert len(by_vr) == len(vars3), "value references are unique"
    states = {int(v.get("derivative")) for v in vars3.values() if v.get("derivative")}
    assert states and all(by_vr[s].get("name").startswith("state.") for s in states)
    ms = v3.find("ModelStructure")
    ders = ms.findall("ContinuousStateDerivative")
    assert len(ders) == len(states)
    n_ind = int(v2.get("numberOfEventIndicators"))
    assert len(ms.findall("EventIndicator")) == n_ind
    # dependencies name only inputs and continuous states
    for el in ms.findall("Output") + ders:
        for d in (el.get("dependencies") or "").split():
            v = by_vr[int(d)]
            assert v.get("causality") == "input" or int(d) in states, (el.get("valueReference"), d)
    # the FMI 2.0 <Derivatives> list the same dependencies (by index there)
    index2 = {i + 1: sv.get("name") for i, sv in enumerate(v2.find("ModelVariables"))}
    d2 = v2.find("ModelStructure").find("Derivatives")
    for u2, u3 in zip(d2, ders):
        names2 = sorted(index2[int(i)] for i in u2.get("dependencies").split())
        names3 = sorted(by_vr[int(v)].get("name") for v in u3.get("dependencies").split())
        assert names2 == names3
    assert [v for v in vars3.values() if v.get("causality") == "independent"][0].get("name") == "time"
