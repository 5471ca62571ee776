"""Directional derivatives through the C ABI, as a host's solver uses them.

For each FMI 2.0 FMU (Model Exchange, fmpy's FMU2Model) at several operating
points: fmi2GetDirectionalDerivative of every state derivative and output
with respect to every state and input the ModelStructure declares it
depends on, against central differences (Richardson-extrapolated, the same
FMU's getDerivatives/getReal after setContinuousStates/setReal) within
1e-6 relative; a pair the ModelStructure does not declare is exactly 0.
FMI 3.0: fmi3GetDirectionalDerivative gives the FMI 2.0 numbers, and
fmi3GetAdjointDerivative is their transpose.
"""

import ctypes

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model
from fmpy.fmi3 import FMU3Model

from conftest import FMU_DIR

MA = 1e-3

# model -> list of (label, inputs set before the point, state offsets in nominals)
POINTS = {
    "ServoValve": [
        ("null", {"i_diff": 0.0}, 0.01),
        ("12 mA, load at A", {"i_diff": 12 * MA, "p_A": 2e6}, 0.02),
        ("-8 mA", {"i_diff": -8 * MA}, -0.015),
    ],
    "HydrostaticGuide": [
        ("rest", {}, 0.01),
        ("+60 N, guide +2 um", {"F_ext": 60.0, "w_guide": 2e-6}, -0.02),
    ],
    "FeedAxis": [
        ("cut", {"F_cut": 300.0, "Q_A": 2e-5, "Q_B": -2e-5}, 0.02),
    ],
}

UNIT_SCALE = {"A": 1e-3, "Pa": 1e5, "m": 1e-5, "N": 10.0, "m3/s": 1e-6, "m/s": 1e-3}


class Point:
    """An FMU2Model in continuous-time mode at a chosen state."""

    def __init__(self, model, inputs, offset, tmp_path):
        path = FMU_DIR / f"{model}.fmu"
        self.md = read_model_description(str(path))
        d = extract(str(path), str(tmp_path / model))
        self.m = FMU2Model(guid=self.md.guid, unzipDirectory=d,
                           modelIdentifier=self.md.modelExchange.modelIdentifier, instanceName="dd")
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.var = {v.valueReference: v for v in self.md.modelVariables}
        m = self.m
        m.instantiate()
        m.setupExperiment(startTime=0.0)
        m.enterInitializationMode()
        m.exitInitializationMode()
        m.newDiscreteStates()
        m.enterContinuousTimeMode()
        for name, value in inputs.items():
            m.setReal([self.vr[name]], [value])
        self.nx = self.md.numberOfContinuousStates
        x = (ctypes.c_double * self.nx)()
        m.getContinuousStates(x, self.nx)
        nom = (ctypes.c_double * self.nx)()
        m.getNominalsOfContinuousStates(nom, self.nx)
        self.nominal = np.array(nom[:])
        # a generic point: each state moved off equilibrium by a share of its nominal
        self.x0 = np.array(x[:]) + offset * self.nominal * np.linspace(1.0, -0.5, self.nx)
        self.ders = [u.variable.valueReference for u in self.md.derivatives]
        self.states = [u.variable.derivative.valueReference for u in self.md.derivatives]
        self.set_states(self.x0)

    def set_states(self, x):
        self.m.setContinuousStates((ctypes.c_double * self.nx)(*x), self.nx)

    def values(self, unknowns):
        dx = (ctypes.c_double * self.nx)()
        self.m.getDerivatives(dx, self.nx)
        by_vr = dict(zip(self.ders, dx[:]))
        plain = [u for u in unknowns if u not in by_vr]
        by_vr.update(zip(plain, self.m.getReal(plain)))
        return np.array([by_vr[u] for u in unknowns])

    def scale(self, known):
        if known in self.states:
            j = self.states.index(known)
            return max(self.nominal[j], abs(self.x0[j]))
        v = self.var[known]
        unit = v.declaredType.unit if v.unit is None and v.declaredType else v.unit
        return max(UNIT_SCALE.get(unit, 1.0), abs(self.m.getReal([known])[0]))

    def perturbed(self, unknowns, known, h):
        if known in self.states:
            x = self.x0.copy()
            x[self.states.index(known)] += h
            self.set_states(x)
            y = self.values(unknowns)
            self.set_states(self.x0)
            return y
        u0 = self.m.getReal([known])[0]
        self.m.setReal([known], [u0 + h])
        y = self.values(unknowns)
        self.m.setReal([known], [u0])
        return y

    def central(self, unknowns, known):
        h = 1e-6 * self.scale(known)
        d = [(self.perturbed(unknowns, known, s) - self.perturbed(unknowns, known, -s)) / (2 * s)
             for s in (h, h / 2)]
        return (4 * d[1] - d[0]) / 3


def unknowns_with_dependencies(md):
    """(unknown vr, declared dependency vrs) for every derivative and output."""
    return [(u.variable.valueReference, {d.valueReference for d in (u.dependencies or [])})
            for u in list(md.derivatives) + list(md.outputs)]


@pytest.mark.parametrize("model,label,inputs,offset",
                         [(m, *p) for m, pts in POINTS.items() for p in pts])
def test_fmi2_directional_derivatives_match_central_differences(model, label, inputs, offset, tmp_path):
    p = Point(model, inputs, offset, tmp_path)
    try:
        rows = unknowns_with_dependencies(p.md)
        unknowns = [u for u, _ in rows]
        inputs_vr = [v.valueReference for v in p.md.modelVariables
                     if v.causality == "input" and v.type == "Real"]
        knowns = p.states + inputs_vr
        exact = np.array([p.m.getDirectionalDerivative(unknowns, [k], [1.0]) for k in knowns]).T
        numeric = np.array([p.central(unknowns, k) for k in knowns]).T
        scales = np.array([p.scale(k) for k in knowns])
        checked = 0
        for i, (u, deps) in enumerate(rows):
            e, n = exact[i] * scales, numeric[i] * scales
            row_max = np.max(np.abs(n))
            for j, k in enumerate(knowns):
                name = f"{model} {label}: d {p.var[u].name} / d {p.var[k].name}"
                assert abs(e[j] - n[j]) <= 1e-6 * max(abs(e[j]), abs(n[j])) + 1e-9 * row_max, \
                    f"{name}: exact {exact[i, j]} vs central difference {numeric[i, j]}"
                if k not in deps:
                    assert exact[i, j] == 0.0, f"{name} is not declared but is {exact[i, j]}"
                checked += 1
        assert checked >= len(unknowns) * len(knowns)
        # a directional derivative is linear in its seed: J·(a e_j + b e_k)
        seed = np.linspace(0.5, -1.5, len(knowns)) / scales
        combined = p.m.getDirectionalDerivative(unknowns, knowns, list(seed))
        assert np.allclose(combined, exact @ seed, rtol=1e-12, atol=1e-12 * np.max(np.abs(exact @ seed)))
        p.m.terminate()
    finally:
        p.m.freeInstance()


@pytest.mark.parametrize("model", sorted(POINTS))
def test_fmi3_directional_and_adjoint_derivatives(model, tmp_path):
    label, inputs, offset = POINTS[model][-1]
    two = Point(model, inputs, offset, tmp_path)
    path = FMU_DIR / "fmi3" / f"{model}.fmu"
    md3 = read_model_description(str(path))
    d = extract(str(path), str(tmp_path / "fmi3"))
    m3 = FMU3Model(guid=md3.guid, unzipDirectory=d, modelIdentifier=md3.modelExchange.modelIdentifier,
                   instanceName="dd3")
    m3.instantiate()
    try:
        m3.enterInitializationMode(startTime=0.0)
        m3.exitInitializationMode()
        m3.updateDiscreteStates()
        m3.enterContinuousTimeMode()
        for name, value in inputs.items():
            m3.setFloat64([two.vr[name]], [value])
        m3.setContinuousStates((ctypes.c_double * two.nx)(*two.x0), two.nx)
        unknowns = [u for u, _ in unknowns_with_dependencies(two.md)]
        knowns = two.states + [v.valueReference for v in two.md.modelVariables
                               if v.causality == "input" and v.type == "Real"]
        j2 = np.array([two.m.getDirectionalDerivative(unknowns, [k], [1.0]) for k in knowns]).T
        j3 = np.array([m3.getDirectionalDerivative(unknowns, [k], [1.0]) for k in knowns]).T
        # the same code on the same point: the same numbers
        assert np.array_equal(j2, j3)
        seed = np.linspace(1.0, -2.0, len(unknowns))
        # (fmpy sizes the sensitivity by the unknowns unless told: one per known)
        adjoint = np.array(m3.getAdjointDerivative(unknowns, knowns, list(seed), nSensitivity=len(knowns)))
        expect = seed @ j3
        assert np.allclose(adjoint, expect, rtol=1e-12, atol=1e-12 * np.max(np.abs(expect)))
        m3.terminate()
    finally:
        m3.freeInstance()
        two.m.freeInstance()
