"""Simulation helpers and the paper's linear theory for the HydrostaticGuide tests.

`Guide.run()` drives one FMU2Slave instance with per-step input sequences:
``inputs[name][k]`` is set (one fmi2SetReal for all driven inputs) before the
step [t_k, t_k + h] and the requested outputs are read (one fmi2GetReal) at
t_k + h. The FMU holds its inputs constant over a communication step
(canInterpolateInputs = false), so this is exactly the zero-order hold the
FMU sees.

`linear_theory()` evaluates the linearised coefficients of Takeshita, Katsuki
& Komori (1964), eqs. (6), (9), (14), (15), (24), (33) (docs/papers.md,
Paper B) in Python from the FMU's own start values and its calculated
operating-point parameters, independently of the Rust implementation, with
the true dQ4/dP3 for C7 (no stray P30).
"""

import math

import numpy as np

from conftest import fmu_file, new_slave

KGF = 9.80665  # N
UM = 1e-6  # m

CALCULATED = ("P20", "P20_prime", "spool_preload", "alpha_3", "kappa")


# ---------------------------------------------------------------- FMU access


class GuideFMU:
    """The HydrostaticGuide FMU extracted once: model description, value references,
    declared start values."""

    def __init__(self, unzipdir):
        from fmpy import read_model_description

        self.path = str(fmu_file("HydrostaticGuide"))
        self.unzipdir = unzipdir
        self.md = read_model_description(self.path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.start = {}
        self.causality = {}
        for v in self.md.modelVariables:
            self.causality[v.name] = v.causality
            if v.start is None:
                continue
            if v.type == "Real":
                self.start[v.name] = float(v.start)
            elif v.type == "Boolean":
                self.start[v.name] = str(v.start).lower() in ("true", "1")
        self.outputs = [v.name for v in self.md.modelVariables if v.causality == "output"]

    def slave(self, name="guide", logger=None):
        return new_slave(self.md, self.unzipdir, name=name, logger=logger)


class Guide:
    """One initialised HydrostaticGuide co-simulation instance (start time 0)."""

    def __init__(self, fmu, start=None, booleans=None, outputs=("h_table",), name="guide",
                 logger=None, log_categories=None):
        self.fmu = fmu
        self.vr = fmu.vr
        self.slave = fmu.slave(name=name, logger=logger)
        if log_categories is not None:
            self.slave.setDebugLogging(True, log_categories)
        self.slave.setupExperiment(startTime=0.0)
        if booleans:
            self.slave.setBoolean([self.vr[k] for k in booleans],
                                  [bool(v) for v in booleans.values()])
        if start:
            self.slave.setReal([self.vr[k] for k in start], [float(v) for v in start.values()])
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()
        self.t = 0.0
        self.outputs = list(outputs)
        self._out_vrs = [self.vr[k] for k in self.outputs]

    def get(self, *names):
        vals = self.slave.getReal([self.vr[n] for n in names])
        return vals[0] if len(names) == 1 else vals

    def set(self, **values):
        self.slave.setReal([self.vr[k] for k in values], [float(v) for v in values.values()])

    def col(self, name):
        return self.outputs.index(name)

    def run(self, n, h, inputs=None):
        """n steps of size h; inputs = {name: array of n values (ZOH) or scalar}.

        Returns (t at end of each step, {output name: array})."""
        inputs = inputs or {}
        names = list(inputs)
        seqs = []
        for k in names:
            v = np.asarray(inputs[k], dtype=float)
            seqs.append(np.full(n, float(v)) if v.ndim == 0 else v)
        vr_in = [self.vr[k] for k in names]
        table = np.column_stack(seqs).tolist() if names else None
        out = np.empty((n, len(self._out_vrs)))
        t_end = np.empty(n)
        set_real, get_real, do_step = self.slave.setReal, self.slave.getReal, self.slave.doStep
        vr_o = self._out_vrs
        t0 = self.t
        t = t0
        for k in range(n):
            if names:
                set_real(vr_in, table[k])
            do_step(currentCommunicationPoint=t, communicationStepSize=h)
            t = t0 + (k + 1) * h
            out[k] = get_real(vr_o)
            t_end[k] = t
        self.t = t
        return t_end, {name: out[:, i] for i, name in enumerate(self.outputs)}

    def hold(self, duration, h, **inputs):
        """Constant inputs for `duration` (rounded to whole steps)."""
        return self.run(int(round(duration / h)), h, inputs)

    def close(self):
        try:
            self.slave.terminate()
        finally:
            self.slave.freeInstance()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


# ---------------------------------------------------------------- signal analysis


def sine_fit(t, x, f):
    """Least-squares fit x ≈ c + d·t + a·sin(ωt) + b·cos(ωt) (d absorbs a slow drift).

    Returns (P, c) with the phasor P = a + j·b, so that the sinusoidal part is
    Im(P·e^{jωt}) = |P|·sin(ωt + arg P): |P| is the amplitude, arg P the phase."""
    w = 2.0 * np.pi * f
    t = np.asarray(t, dtype=float)
    tc = t - t.mean()
    m = np.column_stack([np.ones_like(t), tc, np.sin(w * t), np.cos(w * t)])
    (c, _d, a, b), *_ = np.linalg.lstsq(m, np.asarray(x, dtype=float), rcond=None)
    # a·sin + b·cos = Im((a + j b)·e^{jωt})
    return complex(a, b), float(c)


def db(z):
    return 20.0 * math.log10(abs(z))


def phase_deg(z):
    return math.degrees(math.atan2(z.imag, z.real))


def wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


# ---------------------------------------------------------------- linear theory


def linear_theory(par, ps=None):
    """Eqs. (6), (9), (14), (15), (24), (33) in SI from parameter dict `par`.

    `par` holds the FMU start values and its calculated parameters P20,
    P20_prime, alpha_3, kappa. Returns a dict of C1..C7, C1', C2', K1, T1, A, B, C.
    """
    ps = par["p_S"] if ps is None else ps
    rho = par["gamma"] / par["g_paper"]
    eta = par["eta"]
    m = par["weight_mg"] / par["g_paper"]
    ln2 = math.log(par["R20"] / par["R2i"])
    ln4 = math.log(par["R40"] / par["R4i"])
    p20, p20p, p30 = par["P20"], par["P20_prime"], par["P30"]
    a1, k = par["A1"], par["k_spring"]
    a3, kap = par["alpha_3"], par["kappa"]
    x0, h0, y0, a = par["X0"], par["H0"], par["Y0"], par["a_port"]
    c1 = -par["alpha_1"] * math.pi / 4 * par["d1"] ** 2 / math.sqrt(2 * rho * (ps - p20))
    c2 = math.pi * x0 ** 3 / (6 * eta * ln2)
    c3 = math.pi * x0 ** 2 * p20 / (2 * eta * ln2)
    c1p = -par["alpha_1"] * math.pi / 4 * par["d1_prime"] ** 2 / math.sqrt(2 * rho * (ps - p20p))
    c2p = par["alpha_2"] * math.pi * par["d2_prime"] * par["X_prime"] / math.sqrt(2 * rho * p20p)
    c4 = 2 * a3 * a * math.sqrt(2 * (ps - p30) / rho)
    c5 = -2 * a3 * a * y0 / math.sqrt(2 * rho * (ps - p30))
    c6 = math.pi * h0 ** 2 * p30 / (2 * eta * ln4)
    c7 = math.pi * h0 ** 3 / (6 * eta * ln4)
    a4 = math.pi * par["R40"] ** 2
    t1 = a1 ** 2 / (2 * k) * (1 / (c2 - c1) + 1 / (c2p - c1p))
    k1 = a1 * c3 / (2 * k * (c2 - c1))
    A = m * (c7 - c5) / (c4 * a4 * kap)
    B = a4 / c4
    C = (c7 - c5) * par["phi_lift"] / c4 + c6 / c4
    return dict(C1=c1, C2=c2, C3=c3, C4=c4, C5=c5, C6=c6, C7=c7, C1p=c1p, C2p=c2p,
                K1=k1, T1=t1, A=A, B=B, C=C, A4=a4, m=m, rho=rho)


def g1(lt, w):
    """Eq. (16): y/x = K1/(T1 jω + 1)."""
    return lt["K1"] / complex(1.0, lt["T1"] * w)


def g2(lt, w):
    """Eq. (34): h/y = 1/(A (jω)² + B jω + C)."""
    return 1.0 / complex(lt["C"] - lt["A"] * w * w, lt["B"] * w)


def extended_response(par, s, m_spool=None, leakage=0.0, compressible=False):
    """Small-signal open-loop response (y/x, h/y, h/x) at complex frequency s of the
    paper's linearised circuit with the effects it neglects added back.

    Unknowns p2, p2', y, p3, h for a unit cam input x (gap X = X0 − x):
      left face   (C1 − C2 − cs·s)·p2 + C3·x − A1·s·y − L·(p2 − p2') = 0   eqs. (5)-(7), (10)
      right face  (C1' − C2' − cs·s)·p2' + A1·s·y + L·(p2 − p2') = 0       eqs. (8)-(10)
      spool       A1·(p2 − p2') = (2k + ms·s²)·y                           eq. (11)
      pocket      C4·y + (C5 − C7 − cp·s)·p3 − C6·h − A4·s·h = 0           eqs. (23)-(25)
      table       m·s²·h = A4·κ·(p3 − φ·h)                                 eqs. (28)-(31)
    with L the laminar leakage conductance between the spool chambers (assumption iii),
    cs = V_spool/β and cp = V_pocket/β the chamber capacitances (assumption vi), and ms
    the spool mass (assumption i). With ms = L = cs = cp = 0 this reduces to G1, G2.
    """
    lt = linear_theory(par)
    ms = par["m_spool"] if m_spool is None else m_spool
    a = lt["C2"] - lt["C1"]
    b = lt["C2p"] - lt["C1p"]
    cs = par["V_spool"] / par["bulk_modulus"] if compressible else 0.0
    cp = par["V_pocket"] / par["bulk_modulus"] if compressible else 0.0
    a1, k, a4 = par["A1"], par["k_spring"], lt["A4"]
    kap, phi, m = par["kappa"], par["phi_lift"], lt["m"]
    mat = np.array(
        [
            [-(a + cs * s) - leakage, leakage, -a1 * s, 0, 0],
            [leakage, -(b + cs * s) - leakage, a1 * s, 0, 0],
            [a1, -a1, -(2 * k + ms * s * s), 0, 0],
            [0, 0, lt["C4"], lt["C5"] - lt["C7"] - cp * s, -lt["C6"] - a4 * s],
            [0, 0, 0, a4 * kap, -a4 * kap * phi - m * s * s],
        ],
        dtype=complex,
    )
    rhs = np.array([-lt["C3"], 0, 0, 0, 0], dtype=complex)
    _p2, _p2b, y, _p3, h = np.linalg.solve(mat, rhs)
    return complex(y), complex(h / y), complex(h)


def static_film_change(par, f_ext, closed_loop):
    """Steady film change ΔH [m] under an extra load f_ext from the paper's nonlinear
    static equations, solved in Python (scipy brentq):

    detector (1), (2): α1(π/4)d1²·√(2(Ps − P2)/ρ) = πX³P2/(6η ln(R20/R2i)), X = X0 + ΔH
    (closed loop; the gap is fixed in open loop), spool (11) at rest:
    y = A1·(P2 − P20)/(2k) (P2′ does not depend on the gap), ports (20) and film (21):
    2α3·a·(Y0 + y)·√(2(Ps − P3)/ρ) = πH³P3/(6η ln(R40/R4i)), and the load (28)-(30) with
    the literal eq. (30): P3 = (mg + F)/(A4·κ) + φ·ΔH.
    """
    from scipy.optimize import brentq

    rho = par["gamma"] / par["g_paper"]
    eta, ps = par["eta"], par["p_S"]
    ln2 = math.log(par["R20"] / par["R2i"])
    ln4 = math.log(par["R40"] / par["R4i"])
    a4 = math.pi * par["R40"] ** 2
    k_or = par["alpha_1"] * math.pi / 4 * par["d1"] ** 2 * math.sqrt(2 / rho)

    def p2_of(gap):
        g = math.pi * gap ** 3 / (6 * eta * ln2)
        return brentq(lambda p: k_or * math.sqrt(ps - p) - g * p, 0.0, ps)

    def y_of(dh):
        if not closed_loop:
            return 0.0
        return par["A1"] * (p2_of(par["X0"] + dh) - par["P20"]) / (2 * par["k_spring"])

    def resid(dh):
        p3 = (par["weight_mg"] + f_ext) / (a4 * par["kappa"]) + par["phi_lift"] * dh
        q3 = (2 * par["alpha_3"] * par["a_port"] * (par["Y0"] + y_of(dh))
              * math.sqrt(2 * (ps - p3) / rho))
        q4 = math.pi * (par["H0"] + dh) ** 3 * p3 / (6 * eta * ln4)
        return q3 - q4

    lo, hi = (-0.6 * par["H0"], 0.0) if f_ext >= 0 else (0.0, 0.6 * par["H0"])
    return brentq(resid, lo, hi, xtol=1e-14)


# ---------------------------------------------------------------- open-loop sine response


def open_loop_response(fmu, f, amp=1e-6, start=None, booleans=None, h_max=1e-3,
                       t_settle=1.0, n_meas=2, ppp=50, outputs=("y_spool", "h_table")):
    """Fitted phasors of the outputs per unit cam input for x_cam = amp·sin(2πft), open loop.

    The communication step is at most period/ppp and h_max. The cam value of each step
    is the sine at the middle of the step: a centred zero-order hold whose fundamental is
    amp·sinc(f·h) with no phase shift, so the phasors are referred to that. Settling
    (≥ t_settle and ≥ one period) and measuring windows are whole periods.
    Returns {output: complex phasor / input phasor}, h.
    """
    ppp = max(ppp, int(math.ceil(1.0 / (f * h_max))))
    h = 1.0 / (f * ppp)
    n1 = int(math.ceil(max(t_settle * f, 1.0))) * ppp
    n2 = n_meas * ppp
    tm = (np.arange(n1 + n2) + 0.5) * h
    b = {"closed_loop": False}
    b.update(booleans or {})
    with Guide(fmu, start=start, booleans=b, outputs=outputs) as g:
        t, o = g.run(n1 + n2, h, {"x_cam": amp * np.sin(2 * np.pi * f * tm)})
    x_ph = amp * np.sinc(f * h)
    res = {}
    for name in outputs:
        ph, _ = sine_fit(t[n1:], o[name][n1:], f)
        res[name] = ph / x_ph
    return res, h


def step_metrics(t, y, y_final):
    """Overshoot (fraction), 2 % settling time, 10-90 % rise time, of a step response
    sampled at times t (response starting at t = 0 from 0)."""
    t = np.asarray(t)
    y = np.asarray(y)
    overshoot = (y.max() - y_final) / y_final
    outside = np.flatnonzero(np.abs(y - y_final) > 0.02 * abs(y_final))
    t_settle = t[outside[-1] + 1] if outside.size else t[0]

    def crossing(level):
        k = int(np.argmax(y >= level * y_final))
        if k == 0:
            return t[0] * level / max(y[0] / y_final, 1e-300)
        return t[k - 1] + (level * y_final - y[k - 1]) / (y[k] - y[k - 1]) * (t[k] - t[k - 1])

    return dict(overshoot=float(overshoot), t_settle=float(t_settle),
                t_rise=float(crossing(0.9) - crossing(0.1)))

