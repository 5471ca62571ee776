"""Bode plots of the HydrostaticGuide FMU against the paper's linear theory.

Open loop (the paper's cam experiment, Fig. 5/6): x_cam sine of 1 um, measured
y/x against G1 = K1/(T1 s + 1) and h/y against G2 = 1/(A s^2 + B s + C), with
the self-consistent coefficients at the FMU's own operating point (its
calculated parameters P20, P20_prime, alpha_3, kappa) and with the paper's
printed ones. Also the fidelity switches (compressibility, spool mass,
leakage) on the overall gain h/x, and the closed loop h/z_ref.

    .venv/bin/python scripts/guide_bode.py [target/fmu/HydrostaticGuide.fmu]

Writes docs/img/guide_bode_open_loop.png, guide_bode_closed_loop.png,
guide_fidelity.png and prints the measured points.
"""

import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[1]
IMG = REPO / "docs" / "img"


class Guide:
    def __init__(self, fmu):
        self.md = read_model_description(fmu)
        self.unzip = extract(fmu)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.start = {v.name: float(v.start) for v in self.md.modelVariables
                      if v.start is not None and v.type == "Real"}

    def run(self, params, drive, f, amp, periods, h):
        """Sine on `drive` at f; returns (t, outputs dict) sampled each step."""
        s = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzip,
                      modelIdentifier="HydrostaticGuide", instanceName="bode")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        for k, v in params.items():
            if isinstance(v, bool):
                s.setBoolean([self.vr[k]], [v])
            else:
                s.setReal([self.vr[k]], [v])
        s.enterInitializationMode()
        s.exitInitializationMode()
        n = int(round(periods / f / h))
        out_vr = [self.vr[k] for k in ("y_spool", "h_table")]
        t = np.arange(1, n + 1) * h
        rows = np.empty((n, 2))
        for k in range(n):
            # held over the step: sample mid-step
            s.setReal([self.vr[drive]], [amp * math.sin(2 * math.pi * f * (k + 0.5) * h)])
            s.doStep(k * h, h)
            rows[k] = s.getReal(out_vr)
        calc = dict(zip(["P20", "P20_prime", "alpha_3", "kappa"],
                        s.getReal([self.vr[k] for k in ("P20", "P20_prime", "alpha_3", "kappa")])))
        s.terminate()
        s.freeInstance()
        return t, {"y": rows[:, 0], "h": rows[:, 1]}, calc


def phasor(t, x, f, keep):
    """Complex amplitude of x at f over the last `keep` fraction of samples."""
    i0 = int(len(t) * (1 - keep))
    w = 2 * math.pi * f
    tt, xx = t[i0:], x[i0:] - np.mean(x[i0:])
    m = np.column_stack([np.sin(w * tt), np.cos(w * tt)])
    (a, b), *_ = np.linalg.lstsq(m, xx, rcond=None)
    return complex(a, b)  # a sin + b cos  ->  phasor a + j b relative to sin


def theory(st, calc, paper=False):
    """Coefficients of Paper B at an operating point (SI)."""
    g = st["g_paper"]
    rho = st["gamma"] / g
    m = st["weight_mg"] / g
    kgf = 98066.5
    ps = st["p_S"]
    p20 = 3.38 * kgf if paper else calc["P20"]
    p20p = 3.38 * kgf if paper else calc["P20_prime"]
    a3 = 0.184 if paper else calc["alpha_3"]
    kap = calc["kappa"]
    p30 = st["P30"]
    ln2 = math.log(st["R20"] / st["R2i"])
    ln4 = math.log(st["R40"] / st["R4i"])
    c1 = -st["alpha_1"] * math.pi / 4 * st["d1"] ** 2 / math.sqrt(2 * rho * (ps - p20))
    c2 = math.pi * st["X0"] ** 3 / (6 * st["eta"] * ln2)
    c3 = math.pi * st["X0"] ** 2 * p20 / (2 * st["eta"] * ln2)
    c1p = -st["alpha_1"] * math.pi / 4 * st["d1_prime"] ** 2 / math.sqrt(2 * rho * (ps - p20p))
    c2p = st["alpha_2"] * math.pi * st["d2_prime"] * st["X_prime"] / math.sqrt(2 * rho * p20p)
    c4 = 2 * a3 * st["a_port"] * math.sqrt(2 * (ps - p30) / rho)
    c5 = -2 * a3 * st["a_port"] * st["Y0"] / math.sqrt(2 * rho * (ps - p30))
    c6 = math.pi * st["H0"] ** 2 * p30 / (2 * st["eta"] * ln4)
    c7 = math.pi * st["H0"] ** 3 / (6 * st["eta"] * ln4) * (p30 / kgf if paper else 1.0)
    k2 = 2 * st["k_spring"]
    a4 = math.pi * st["R40"] ** 2
    t1 = st["A1"] ** 2 / k2 * (1 / (c2 - c1) + 1 / (c2p - c1p))
    k1 = st["A1"] * c3 / (k2 * (c2 - c1))
    A = m * (c7 - c5) / (c4 * a4 * kap)
    B = a4 / c4
    C = (c7 - c5) * st["phi_lift"] / c4 + c6 / c4
    return dict(K1=k1, T1=t1, A=A, B=B, C=C)


def g1(c, w):
    return c["K1"] / (1 + 1j * w * c["T1"])


def g2(c, w):
    return 1 / (c["C"] - c["A"] * w * w + 1j * c["B"] * w)


def sweep(guide, params, freqs, drive="x_cam", amp=1e-6):
    pts = []
    calc = None
    for f in freqs:
        h = min(1e-3, 1 / f / 200)
        periods = max(4, min(40, 3.0 * f))
        t, o, calc = guide.run(params, drive, f, amp, periods, h)
        # the input is held over a step: it is centred half a step late
        lag = np.exp(-1j * math.pi * f * h)
        y = phasor(t, o["y"], f, 0.5) / lag
        hh = phasor(t, o["h"], f, 0.5) / lag
        pts.append((f, y / amp, hh / y, hh / amp))
    return pts, calc


def db(z):
    return 20 * np.log10(np.abs(z))


def deg(z):
    return np.degrees(np.unwrap(np.angle(z)))


def main():
    fmu = sys.argv[1] if len(sys.argv) > 1 else str(REPO / "target" / "fmu" / "HydrostaticGuide.fmu")
    guide = Guide(fmu)
    IMG.mkdir(parents=True, exist_ok=True)
    freqs = [0.1, 0.2, 0.5, 1, 2, 3, 5, 8, 12, 20, 30, 50]
    base, calc = sweep(guide, {"closed_loop": False}, freqs)
    st = guide.start
    sc = theory(st, calc)
    pa = theory(st, calc, paper=True)
    print("self-consistent:", {k: f"{v:.4g}" for k, v in sc.items()})
    print("paper printed coefficients:", {k: f"{v:.4g}" for k, v in pa.items()})
    fl = np.logspace(-1, math.log10(60), 200)
    wl = 2 * math.pi * fl
    f = np.array([p[0] for p in base])
    w = 2 * math.pi * f
    meas_g1 = np.array([p[1] for p in base])
    meas_g2 = np.array([p[2] for p in base])
    print(" f [Hz]  |y/x| dB  theory  phase  theory | |h/y| dB  theory  phase  theory")
    for k in range(len(f)):
        print(f"{f[k]:7.2f} {db(meas_g1[k]):8.2f} {db(g1(sc, w[k])):7.2f} {np.degrees(np.angle(meas_g1[k])):6.1f} "
              f"{np.degrees(np.angle(g1(sc, w[k]))):6.1f} | {db(meas_g2[k]) + 120:8.2f} {db(g2(sc, w[k])) + 120:7.2f} "
              f"{np.degrees(np.angle(meas_g2[k])):6.1f} {np.degrees(np.angle(g2(sc, w[k]))):6.1f}")

    fig, ax = plt.subplots(2, 2, figsize=(12, 7), sharex=True)
    for col, (meas, fun, name) in enumerate([(meas_g1, g1, "G1 = y/x (detector + spool)"),
                                             (meas_g2, g2, "G2 = h/y (valve ports + pad + table) [m/m]")]):
        ax[0, col].semilogx(fl, db(fun(sc, wl)), "C0-", label="theory, self-consistent operating point")
        ax[0, col].semilogx(fl, db(fun(pa, wl)), "C1--", label="theory, paper's printed coefficients")
        ax[0, col].semilogx(f, db(meas), "ko", label="FMU (nonlinear), 1 um cam input")
        ax[1, col].semilogx(fl, np.degrees(np.angle(fun(sc, wl))), "C0-")
        ax[1, col].semilogx(fl, np.degrees(np.angle(fun(pa, wl))), "C1--")
        ax[1, col].semilogx(f, np.degrees(np.angle(meas)), "ko")
        ax[0, col].set_title(name)
        ax[0, col].set_ylabel("gain [dB]")
        ax[1, col].set_ylabel("phase [deg]")
        ax[1, col].set_xlabel("frequency [Hz]")
        ax[0, col].grid(True, which="both", alpha=0.3)
        ax[1, col].grid(True, which="both", alpha=0.3)
    ax[0, 0].legend(fontsize=8)
    fig.suptitle("HydrostaticGuide, open loop (Takeshita et al. 1964, Fig. 6 experiment)")
    fig.tight_layout()
    fig.savefig(IMG / "guide_bode_open_loop.png", dpi=110)

    # fidelity switches on the overall open-loop gain h/x
    variants = [("default (paper assumptions, 20 g spool)", {"closed_loop": False}),
                ("oil compressibility", {"closed_loop": False, "compressible": True}),
                ("compressible, entrained air (bulk modulus 1.5e8 Pa, 100 cm3 pocket line)",
                 {"closed_loop": False, "compressible": True, "bulk_modulus": 1.5e8, "V_pocket": 100e-6}),
                ("spool mass 1 kg", {"closed_loop": False, "m_spool": 1.0}),
                ("spool leakage 1e-11 m3/(s.Pa)", {"closed_loop": False, "spool_leakage": 1e-11})]
    ff = [1, 5, 10, 20, 30, 50]
    fig, ax = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    sc_hx = g1(sc, wl) * g2(sc, wl)
    ax[0].semilogx(fl, db(sc_hx), "C0-", label="theory G1*G2")
    ax[1].semilogx(fl, np.degrees(np.unwrap(np.angle(sc_hx))), "C0-")
    print("fidelity switches, overall h/x:")
    for k, (name, par) in enumerate(variants):
        pts, _ = sweep(guide, par, ff)
        hx = np.array([p[3] for p in pts])
        ax[0].semilogx(ff, db(hx), "o-", color=f"C{k + 1}", label=name)
        ax[1].semilogx(ff, deg(hx), "o-", color=f"C{k + 1}")
        print(f"  {name}: " + ", ".join(f"{fr} Hz {db(z):.2f} dB {np.degrees(np.angle(z)):.1f} deg" for fr, z in zip(ff, hx)))
    ax[0].set_ylabel("|h/x| [dB]")
    ax[1].set_ylabel("phase [deg]")
    ax[1].set_xlabel("frequency [Hz]")
    ax[0].legend(fontsize=8)
    for a in ax:
        a.grid(True, which="both", alpha=0.3)
    fig.suptitle("Beyond the paper's assumptions: overall open-loop response h/x")
    fig.tight_layout()
    fig.savefig(IMG / "guide_fidelity.png", dpi=110)

    # closed loop h/z_ref against K1/((T1 s+1)(A s^2+B s+C)+K1)
    fc = [0.2, 1, 3, 5, 8, 12, 20, 30]
    pts, _ = sweep(guide, {"closed_loop": True}, fc, drive="z_ref")
    hz = np.array([p[3] for p in pts])
    wl2 = 2 * math.pi * fl
    tcl = lambda c, w: g1(c, w) * g2(c, w) / (1 + g1(c, w) * g2(c, w))  # noqa: E731
    fig, ax = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    ax[0].semilogx(fl, db(tcl(sc, wl2)), "C0-", label="theory, self-consistent")
    ax[0].semilogx(fl, db(tcl(pa, wl2)), "C1--", label="theory, paper's coefficients")
    ax[0].semilogx(fc, db(hz), "ko", label="FMU, 1 um z_ref sine")
    ax[1].semilogx(fl, np.degrees(np.angle(tcl(sc, wl2))), "C0-")
    ax[1].semilogx(fl, np.degrees(np.angle(tcl(pa, wl2))), "C1--")
    ax[1].semilogx(fc, np.degrees(np.angle(hz)), "ko")
    ax[0].set_ylabel("|h/z_ref| [dB]")
    ax[1].set_ylabel("phase [deg]")
    ax[1].set_xlabel("frequency [Hz]")
    ax[0].legend(fontsize=8)
    for a in ax:
        a.grid(True, which="both", alpha=0.3)
    fig.suptitle("HydrostaticGuide, closed loop: the table follows the standard straight surface")
    fig.tight_layout()
    fig.savefig(IMG / "guide_bode_closed_loop.png", dpi=110)
    print("closed loop |h/z_ref|: " + ", ".join(f"{fr} Hz {db(z):.2f} dB (theory {db(tcl(sc, 2 * math.pi * fr)):.2f})" for fr, z in zip(fc, hz)))
    print("wrote", IMG)


if __name__ == "__main__":
    main()
