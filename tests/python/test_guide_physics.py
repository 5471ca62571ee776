"""Physics of the HydrostaticGuide FMU against Takeshita, Katsuki & Komori (1964),
driven through fmpy.

Every expectation comes from the paper's equations (docs/papers.md, Paper B)
evaluated in Python (guide_sim.linear_theory, extended_response,
static_film_change) with the FMU's declared start values and the
operating-point quantities it reports after initialisation (P20, P20′, α3,
κ), or from the paper's printed figures (K1 = 54.6, T1 = 0.132 s); none is a
number copied from a previous run.

The tests drive a bare FMU2Slave (guide_sim.Guide: one setReal + doStep +
getReal per communication step). Run with ``pytest -s`` to see the measured
tables (Bode errors, load ratios, ...).
"""

import math

import numpy as np
import pytest
from fmpy.fmi2 import fmi2Warning
from fmpy.validation import validate_fmu
from scipy import signal

from conftest import KGF_CM2, fmu_file
from guide_sim import (
    CALCULATED,
    KGF,
    UM,
    Guide,
    db,
    extended_response,
    g1,
    g2,
    linear_theory,
    open_loop_response,
    phase_deg,
    sine_fit,
    static_film_change,
    step_metrics,
    wrap_deg,
)

PAPER_K1 = 54.6  # printed (3.2)
PAPER_T1 = 0.132  # s, printed (3.2)
PAPER_P30 = 2.22 * KGF_CM2  # measured pocket pressure at Y0, H0


@pytest.fixture(scope="module")
def fmu(guide_fmu):
    return guide_fmu


@pytest.fixture(scope="module")
def par(fmu):
    """Start values from modelDescription.xml plus the calculated operating-point
    parameters the FMU reports after a default initialisation."""
    p = dict(fmu.start)
    with Guide(fmu) as g:
        for name in CALCULATED:
            p[name] = g.get(name)
    return p


@pytest.fixture(scope="module")
def lt(par):
    """The self-consistent linear theory (model operating point, true C7)."""
    return linear_theory(par)


def events(log, instance, word):
    return [r for r in log.select(instance=instance, category="logEvents") if word in r[3]]


# ---------------------------------------------------------------- 1


def test_validate_fmu_reports_no_problems():
    assert validate_fmu(str(fmu_file("HydrostaticGuide"))) == []


# ---------------------------------------------------------------- 2


@pytest.mark.parametrize("closed_loop", [True, False], ids=["closed", "open"])
def test_operating_point_after_initialisation(fmu, par, closed_loop):
    """At the default inputs the model sits at the paper's operating point X0, Y0, H0,
    P30 at rest, and the calculated parameters satisfy the balances they are defined by
    (recomputed here from eqs. (1), (2), (8), (9), (20), (21), (28))."""
    with Guide(fmu, booleans={"closed_loop": closed_loop}, outputs=fmu.outputs) as g:
        o = dict(zip(fmu.outputs, g.get(*fmu.outputs)))
        calc = dict(zip(CALCULATED, g.get(*CALCULATED)))
    H0, X0, Y0, P30 = par["H0"], par["X0"], par["Y0"], par["P30"]
    assert P30 == pytest.approx(PAPER_P30, rel=1e-12)
    assert abs(o["h_table"]) < 1e-3 * H0
    assert abs(o["v_table"]) < 1e-9
    assert o["H_film"] == pytest.approx(H0, rel=1e-3)
    assert o["x_gap"] == pytest.approx(X0, rel=1e-3)
    assert abs(o["y_spool"]) < 1e-3 * Y0
    assert o["P_pocket"] == pytest.approx(P30, rel=1e-3)
    assert o["Q_port"] == pytest.approx(o["Q_film"], rel=1e-6)
    assert o["F_support"] == pytest.approx(par["weight_mg"], rel=1e-6)
    assert o["P_2"] == pytest.approx(calc["P20"], rel=1e-6)
    assert o["P_2b"] == pytest.approx(calc["P20_prime"], rel=1e-6)
    assert abs(o["straightness_error"]) < 1e-3 * H0

    # the calibration, recomputed: Q1 = Q2 at X0 (eqs. 1, 2), Q1' = Q2' (eqs. 8, 9)
    rho = par["gamma"] / par["g_paper"]
    ps = par["p_S"]
    k1 = par["alpha_1"] * math.pi / 4 * par["d1"] ** 2 * math.sqrt(2 / rho)
    p20 = calc["P20"]
    q1 = k1 * math.sqrt(ps - p20)
    q2 = math.pi * X0 ** 3 * p20 / (6 * par["eta"] * math.log(par["R20"] / par["R2i"]))
    assert q1 == pytest.approx(q2, rel=1e-6)
    p20p = calc["P20_prime"]
    q1p = par["alpha_1"] * math.pi / 4 * par["d1_prime"] ** 2 * math.sqrt(2 * (ps - p20p) / rho)
    q2p = par["alpha_2"] * math.pi * par["d2_prime"] * par["X_prime"] * math.sqrt(2 * p20p / rho)
    assert q1p == pytest.approx(q2p, rel=1e-6)
    assert calc["spool_preload"] == pytest.approx(par["A1"] * (p20 - p20p), rel=1e-9)
    # Q3(Y0, P30) = Q4(H0, P30) (eqs. 20, 21), κ = mg/(A4·P30)
    q4 = math.pi * H0 ** 3 * P30 / (6 * par["eta"] * math.log(par["R40"] / par["R4i"]))
    q3 = 2 * calc["alpha_3"] * par["a_port"] * Y0 * math.sqrt(2 * (ps - P30) / rho)
    assert q3 == pytest.approx(q4, rel=1e-9)
    assert o["Q_port"] == pytest.approx(q4, rel=1e-3)
    assert calc["kappa"] == pytest.approx(
        par["weight_mg"] / (math.pi * par["R40"] ** 2 * P30), rel=1e-9)
    # and they are close to what the paper prints (docs/papers.md, "Known inconsistencies")
    assert calc["alpha_3"] == pytest.approx(0.184, rel=0.03)
    assert calc["kappa"] == pytest.approx(0.250, rel=0.03)
    assert p20 / KGF_CM2 == pytest.approx(4.25, rel=0.03)


# ---------------------------------------------------------------- 3

BODE_F = [0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0]
BODE_AMP = 1e-6  # m, ~1 % of the 90 um gap


def test_open_loop_bode_matches_linear_theory(fmu, lt):
    """Fig. 6 / eqs. (16), (34): detector y/x and output h/y against the self-consistent
    G1 = K1/(T1 s + 1) and G2 = 1/(A s² + B s + C), within 1 dB and 5°."""
    rows, fails = [], []
    meas = {}
    for f in BODE_F:
        w = 2 * math.pi * f
        r, h = open_loop_response(fmu, f, amp=BODE_AMP)
        G1m = r["y_spool"]
        G2m = r["h_table"] / r["y_spool"]
        meas[f] = G1m
        e1 = db(G1m) - db(g1(lt, w))
        p1 = wrap_deg(phase_deg(G1m) - phase_deg(g1(lt, w)))
        e2 = db(G2m) - db(g2(lt, w))
        p2 = wrap_deg(phase_deg(G2m) - phase_deg(g2(lt, w)))
        rows.append(f"{f:6.2f} Hz h={h * 1e3:.2f} ms | y/x {abs(G1m):7.3f} {phase_deg(G1m):7.2f}° "
                    f"err {e1:+.3f} dB {p1:+.2f}° | h/y {abs(G2m):.4f} {phase_deg(G2m):7.2f}° "
                    f"err {e2:+.3f} dB {p2:+.2f}°")
        if abs(e1) > 1 or abs(p1) > 5 or abs(e2) > 1 or abs(p2) > 5:
            fails.append(rows[-1])
    table = "\n".join(rows)
    print(f"\nopen-loop Bode vs self-consistent theory (K1 = {lt['K1']:.2f}, "
          f"T1 = {lt['T1']:.4f} s, A = {lt['A']:.3e}, B = {lt['B']:.4f}, C = {lt['C']:.3f}):\n"
          + table)
    assert not fails, "outside 1 dB / 5°:\n" + "\n".join(fails)

    # the paper's printed figures from the measured detector response
    f_lo = BODE_F[0]
    th = math.radians(phase_deg(meas[f_lo]))
    k1_meas = abs(meas[f_lo]) / math.cos(th)  # |G1|·sqrt(1 + tan²θ), first order
    assert k1_meas == pytest.approx(PAPER_K1, rel=0.10), k1_meas
    f_mid = 1.0
    t1_meas = -math.tan(math.radians(phase_deg(meas[f_mid]))) / (2 * math.pi * f_mid)
    assert t1_meas == pytest.approx(PAPER_T1, rel=0.15), t1_meas
    print(f"K1 (0.1 Hz) = {k1_meas:.2f} (paper 54.6), T1 (1 Hz phase) = {t1_meas:.4f} s "
          f"(paper 0.132)")


# ---------------------------------------------------------------- 4


def test_large_cam_input_closes_the_port(fmu, par, lt, log):
    """The paper's static input range x = ±11 µm at 0.5 Hz is far outside the linear
    range of the output stage: with |G1| ≈ 52 the spool travel (±570 µm) exceeds the
    port opening Y0 = 120 µm, so on the closing half-wave the ports are covered (Q3 = 0,
    the table sinks only as fast as the film drains, Q4 ∝ H³) while on the opening
    half-wave Q3 rises to several times Q30: the port flow is clipped on one side only.
    The detector itself stays nearly linear (the gap changes by ±12 %).

    An amplitude sweep shows where the response departs from the linear theory; the
    port must close at the amplitude the linear detector predicts, x = Y0/|G1(jω)|."""
    f = 0.5
    w = 2 * math.pi * f
    h = 1e-3
    n = int(round(3 / f / h))
    tm = (np.arange(n) + 0.5) * h
    G1l = g1(lt, w)
    Gl = G1l * g2(lt, w)
    Y0 = par["Y0"]
    q30 = None
    rows, sweep = [], {}
    for amp_um in (0.25, 1.0, 2.0, 2.5, 3.0, 4.0, 6.0, 11.0):
        amp = amp_um * UM
        name = f"cam{amp_um:g}"
        with Guide(fmu, booleans={"closed_loop": False}, name=name, logger=log.callbacks,
                   log_categories=["logEvents"],
                   outputs=("y_spool", "h_table", "Q_port", "H_film")) as g:
            if q30 is None:
                q30 = g.get("Q_port")
            t, o = g.run(n, h, {"x_cam": amp * np.sin(w * tm)})
        sel = t > 1 / f
        x_ph = amp * np.sinc(f * h)
        Y, _ = sine_fit(t[sel], o["y_spool"][sel], f)
        Hh, _ = sine_fit(t[sel], o["h_table"][sel], f)
        s = dict(
            y_err=db(Y / x_ph) - db(G1l),
            h_err=db(Hh / x_ph) - db(Gl),
            y_min=o["y_spool"][sel].min(), y_max=o["y_spool"][sel].max(),
            q_min=o["Q_port"][sel].min() / q30, q_max=o["Q_port"][sel].max() / q30,
            h_min=o["h_table"][sel].min(), h_max=o["h_table"][sel].max(),
            H_min=o["H_film"].min(),
            closed=bool(events(log, name, "closed the ports")),
        )
        assert all(np.isfinite(v).all() for v in o.values())
        sweep[amp_um] = s
        rows.append(
            f"x = ±{amp_um:5.2f} um | y/x {s['y_err']:+.3f} dB, h/x {s['h_err']:+.3f} dB vs linear | "
            f"y {s['y_min'] / UM:7.1f}..{s['y_max'] / UM:6.1f} um | Q3/Q30 {s['q_min']:.3f}.."
            f"{s['q_max']:.3f} | h {s['h_min'] / UM:6.1f}..{s['h_max'] / UM:5.1f} um | "
            f"port closed: {s['closed']}")
    # amplitude at which the spool reaches -Y0 (interpolated in the sweep)
    amps = np.array(list(sweep))
    reach = np.array([-sweep[a]["y_min"] / Y0 for a in amps])
    x_close = float(np.interp(1.0, reach, amps))
    x_close_lin = Y0 / abs(G1l) / UM
    h_dep = [a for a in amps if abs(sweep[a]["h_err"]) > 1.0]
    msg = ("\n".join(rows) + f"\nport closes at x = {x_close:.2f} um (linear detector: "
           f"{x_close_lin:.2f} um); h departs from linear by > 1 dB from x = "
           f"{h_dep[0] if h_dep else None} um")
    print("\nlarge-signal sweep at 0.5 Hz, open loop:\n" + msg)

    small, big = sweep[0.25], sweep[11.0]
    # linear regime
    assert abs(small["y_err"]) < 0.2 and abs(small["h_err"]) < 0.2, msg
    assert small["q_min"] > 0.5 and not small["closed"], msg
    # at ±11 um: the ports close (opening Y0 + y <= 0, no flow, a warning) on one half-wave
    assert Y0 + big["y_min"] < 0.0, msg
    assert big["q_min"] < 0.01, msg
    assert big["closed"], msg
    # ... while on the other half-wave the flow rises far above Q30: clipped on one side
    assert big["q_max"] - 1.0 > 3.0 * (1.0 - big["q_min"]), msg
    # the detector is still nearly linear (gap ±12 %), the table response is not
    assert abs(big["y_err"]) < 1.0, msg
    assert big["h_err"] < -3.0, msg
    # the table sinks no further than the film can drain in a half period: no touchdown
    assert big["H_min"] > 2 * UM, msg
    # the port closes where the linear detector says the spool travel reaches Y0
    assert x_close == pytest.approx(x_close_lin, rel=0.10), msg
    # the film's cubic law makes h non-linear before the port closes
    assert h_dep and h_dep[0] <= x_close, msg


# ---------------------------------------------------------------- 5


def _film_change_under_load(fmu, closed_loop, f_ext, h=1e-3):
    """ΔH_film (settled) for a load step f_ext applied at t = 0.2 s; also checks settling."""
    with Guide(fmu, booleans={"closed_loop": closed_loop}, outputs=("H_film", "y_spool")) as g:
        _, o = g.hold(0.2, h)
        H_before = o["H_film"][-1]
        _, o = g.hold(1.5, h, F_ext=f_ext)
    dH = o["H_film"] - H_before
    drift = abs(dH[-1] - dH[-200])
    assert drift < 1e-3 * abs(dH[-1]), f"not settled: drift {drift} of {dH[-1]}"
    return float(dH[-1])


def test_closed_loop_load_stiffness(fmu, par, lt):
    """Closed loop the detector senses the table sinking and opens the ports: the film
    change under a load step is 1 + K1/C times smaller than in open loop (where the gap,
    and so the spool, stay put). At larger loads the ratio falls:

    * open loop, ΔH grows less than linearly with load: Q4 ∝ H³·P3, so a given flow
      deficit needs a smaller film change the thinner the film, and
    * closed loop, ΔH grows more than linearly: the port gain C4 ∝ √(Ps − P3) falls as
      the pocket pressure climbs towards the supply (P3 ≈ 2 × P30 at +100 %), so the
      spool must open further, i.e. the table must sink further, per unit load.

    Both ΔH are also checked against the paper's static nonlinear equations solved in
    Python (guide_sim.static_film_change). The paper gives eq. (30) only as a linear
    fit at the rated load (p3' = φ·h); how the lift effect scales with load is not
    stated (scaling it with the load changes P3 by φ·ΔH·F/mg, ≈ 3 % of P3 and ≈ 5 % of
    ΔH at +100 % open loop), so that check allows 10 %.
    """
    W = par["weight_mg"]
    assert W == pytest.approx(43.1 * KGF, rel=1e-12)
    res, rows = {}, []
    for frac in (0.10, 0.50, 1.00):
        F = frac * W
        dH_cl = _film_change_under_load(fmu, True, F)
        dH_ol = _film_change_under_load(fmu, False, F)
        ref_cl = static_film_change(par, F, True)
        ref_ol = static_film_change(par, F, False)
        res[frac] = (dH_cl, dH_ol, dH_ol / dH_cl)
        rows.append(f"+{frac * 100:3.0f} % load: dH closed {dH_cl / UM:+8.4f} um "
                    f"(static eqs {ref_cl / UM:+8.4f}), open {dH_ol / UM:+8.3f} um "
                    f"(static eqs {ref_ol / UM:+8.3f}), ratio {dH_ol / dH_cl:6.2f}")
        assert dH_cl < 0 and dH_ol < 0, rows[-1]
        assert dH_cl == pytest.approx(ref_cl, rel=0.10), rows[-1]
        assert dH_ol == pytest.approx(ref_ol, rel=0.10), rows[-1]
    lin_ratio = 1 + lt["K1"] / lt["C"]
    msg = "\n".join(rows) + f"\nlinear ratio 1 + K1/C = {lin_ratio:.2f}"
    print("\nload steps:\n" + msg)
    r10, r50, r100 = (res[k][2] for k in (0.10, 0.50, 1.00))
    assert r10 >= 10.0, msg
    assert r10 == pytest.approx(lin_ratio, rel=0.20), msg
    assert r10 > r50 > r100 > 1.0, msg
    dcl = {k: abs(v[0]) for k, v in res.items()}
    dol = {k: abs(v[1]) for k, v in res.items()}
    assert dol[1.0] < 10 * dol[0.1] and dol[0.5] < 5 * dol[0.1], msg  # sublinear (H³)
    assert dcl[1.0] > 10 * dcl[0.1] and dcl[0.5] > 5 * dcl[0.1], msg  # superlinear (√(Ps−P3))


# ---------------------------------------------------------------- 6


def _waviness_run(fmu, closed_loop, f, amp, h, periods):
    n = int(round(periods / f / h))
    tm = (np.arange(n) + 0.5) * h
    with Guide(fmu, booleans={"closed_loop": closed_loop},
               outputs=("h_table", "straightness_error", "H_film")) as g:
        t, o = g.run(n, h, {"w_guide": amp * np.sin(2 * np.pi * f * tm)})
    return t, o


def test_waviness_rejected_in_closed_loop(fmu, lt):
    """The table follows the standard straight surface, not the guide: a 10 µm guide
    waviness at 0.5 Hz leaves < 1 µm straightness error closed loop (the detector sees
    the table move and the spool corrects the film), while open loop the table rides
    the waviness (the film thickness stays nearly constant)."""
    f, amp, h = 0.5, 10 * UM, 1e-3
    s = 2j * math.pi * f
    D = lt["A"] * s * s + lt["B"] * s + lt["C"]
    L = lt["K1"] / (lt["T1"] * s + 1)
    # linearised with H = H0 + h − w: the film terms (B s + C) act on h − w, the table
    # inertia A s² on h, the detector on h − z_ref: (D + L)·h = (B s + C)·w closed loop,
    # D·h = (B s + C)·w open loop (see test_waviness_squeezes_the_film).
    lin_cl = abs((lt["B"] * s + lt["C"]) / (D + L))
    lin_ol = abs((lt["B"] * s + lt["C"]) / D)

    t, o = _waviness_run(fmu, True, f, amp, h, 3)
    sel = t > 1 / f
    e = o["straightness_error"][sel]
    e_amp = (e.max() - e.min()) / 2
    ph, _ = sine_fit(t[sel], e, f)
    att_cl = abs(ph) / (amp * np.sinc(f * h))

    t, o = _waviness_run(fmu, False, f, amp, h, 3)
    sel = t > 1 / f
    hh = o["h_table"][sel]
    h_amp = (hh.max() - hh.min()) / 2
    ph, _ = sine_fit(t[sel], hh, f)
    att_ol = abs(ph) / (amp * np.sinc(f * h))
    msg = (f"closed loop: error amplitude {e_amp / UM:.3f} um (|e/w| = {att_cl:.4f}, linear "
           f"{lin_cl:.4f}); open loop: h amplitude {h_amp / UM:.3f} um (|h/w| = {att_ol:.4f}, "
           f"linear {lin_ol:.4f})")
    print("\nwaviness 10 um at 0.5 Hz: " + msg)
    assert e_amp <= 1.0 * UM, msg
    assert att_cl == pytest.approx(lin_cl, rel=0.10), msg
    assert h_amp == pytest.approx(amp, rel=0.10), msg
    assert e_amp < 0.2 * h_amp, msg


def test_waviness_squeezes_the_film(fmu, lt):
    """A guide bump rising under the pad squeezes the oil out of the pocket: film
    continuity (23)/(25) is Q3 − Q4 = A4·dH/dt with H = H0 + h − w, i.e. the squeeze
    term acts on the film rate dh/dt − dw/dt, not on the table velocity alone. Open loop
    (y = 0) the linearised pad then gives (A s² + B s + C)·h = (B s + C)·w: the table
    rides a 5 Hz waviness almost rigidly, |h/w| ≈ 1.00. A squeeze term on dh/dt only
    would give C/(A s² + B s + C), a 4.5 Hz low-pass (|h/w| ≈ 0.67)."""
    f, amp, h = 5.0, 2 * UM, 1e-3
    s = 2j * math.pi * f
    D = lt["A"] * s * s + lt["B"] * s + lt["C"]
    lin = abs((lt["B"] * s + lt["C"]) / D)
    wrong = abs(lt["C"] / D)
    t, o = _waviness_run(fmu, False, f, amp, h, 8)
    sel = t > 1.0
    ph, _ = sine_fit(t[sel], o["h_table"][sel], f)
    att = abs(ph) / (amp * np.sinc(f * h))
    msg = (f"open loop, 5 Hz waviness: |h/w| = {att:.4f}; film-rate squeeze theory "
           f"{lin:.4f}, table-velocity-only squeeze {wrong:.4f}")
    print("\n" + msg)
    assert att == pytest.approx(lin, rel=0.10), msg


# ---------------------------------------------------------------- 7


def test_reference_step_follows_closed_loop_theory(fmu, lt):
    """A +2 µm step of the straight surface z_ref: the table follows with the closed-loop
    dynamics T(s) = K1/((T1 s + 1)(A s² + B s + C) + K1) (Fig. 2, unity feedback)."""
    amp, h, t_end = 2 * UM, 5e-4, 1.2
    n = int(round(t_end / h))
    with Guide(fmu, outputs=("h_table", "straightness_error")) as g:
        t, o = g.run(n, h, {"z_ref": amp})
    y = o["h_table"]
    assert np.allclose(o["straightness_error"], y - amp, atol=1e-15)
    K1, T1, A, B, C = (lt[k] for k in ("K1", "T1", "A", "B", "C"))
    den = np.polymul([T1, 1.0], [A, B, C])
    den[-1] += K1
    _, yl = signal.step(signal.lti([K1], den), T=np.concatenate([[0.0], t]))
    yl = yl[1:] * amp
    dc = K1 / (C + K1) * amp
    m_fmu = step_metrics(t, y, y[-1])
    m_lin = step_metrics(t, yl, dc)
    msg = (f"final {y[-1] / amp:.4f} (linear DC gain {dc / amp:.4f}); overshoot "
           f"{m_fmu['overshoot'] * 100:.1f} % vs {m_lin['overshoot'] * 100:.1f} %; 2 % settling "
           f"{m_fmu['t_settle'] * 1e3:.1f} ms vs {m_lin['t_settle'] * 1e3:.1f} ms; 10-90 % rise "
           f"{m_fmu['t_rise'] * 1e3:.2f} ms vs {m_lin['t_rise'] * 1e3:.2f} ms; closed-loop poles "
           f"{np.roots(den)}")
    print("\nz_ref step +2 um: " + msg)
    assert abs(y[-1] - y[-int(0.1 / h)]) < 1e-3 * amp, "not settled"
    assert y[-1] == pytest.approx(dc, rel=0.02), msg
    if m_lin["overshoot"] > 0.02:
        assert m_fmu["overshoot"] == pytest.approx(m_lin["overshoot"], rel=0.20), msg
    else:
        assert m_fmu["t_rise"] == pytest.approx(m_lin["t_rise"], rel=0.20), msg
    assert m_fmu["t_settle"] == pytest.approx(m_lin["t_settle"], rel=0.20), msg


# ---------------------------------------------------------------- 8


def _limit_run(fmu, log, name, closed_loop, inputs, t_hold=1.0, h=1e-3):
    with Guide(fmu, booleans={"closed_loop": closed_loop}, outputs=fmu.outputs, name=name,
               logger=log.callbacks, log_categories=["logEvents"]) as g:
        g.hold(0.1, h)
        t, o = g.hold(t_hold, h, **inputs)
    for k, v in o.items():
        assert np.isfinite(v).all(), f"{name}: {k} not finite"
    assert not log.errors(name), log.dump()
    return o


def test_touchdown_under_huge_load(fmu, par, log):
    """20 × the weight cannot be carried (P3 ≤ Ps gives at most Ps·A4·κ ≈ 2.4 × mg, about
    2.9 × mg with the lift effect of eq. (30) at H → 0): the pad lands on the guide and
    rests on its roughness (contact at 1 µm)."""
    W = par["weight_mg"]
    o = _limit_run(fmu, log, "touchdown", True, {"F_ext": 20 * W})
    assert o["H_film"].min() >= 0.0
    assert o["H_film"][-1] <= 2 * UM
    assert abs(o["v_table"][-1]) < 1e-4
    # the closed loop opens the ports as far as it can: spool at its stop, P3 → Ps
    assert o["y_spool"][-1] == pytest.approx(par["spool_stop"], rel=0.01)
    assert o["P_pocket"][-1] == pytest.approx(par["p_S"], rel=0.01)
    hits = events(log, "touchdown", "touchdown")
    assert hits and hits[0][1] == fmi2Warning, log.dump()


def test_lift_off_under_upward_pull(fmu, par, log):
    """An upward pull of 3 × the weight exceeds what the film can hold down (at most
    absolute vacuum in the pocket, ≈ 0.5 × mg of suction): the table lifts off until
    its retaining gib (at a film of `lift_stop`) holds it."""
    W = par["weight_mg"]
    o = _limit_run(fmu, log, "liftoff", True, {"F_ext": -3 * W})
    assert o["H_film"][-1] == pytest.approx(par["lift_stop"], rel=0.01)
    assert o["H_film"].max() <= par["lift_stop"] * 1.01
    assert o["P_pocket"].min() >= -101325.0 * (1 + 1e-9)
    hits = events(log, "liftoff", "lift-off")
    assert hits and hits[0][1] == fmi2Warning, log.dump()


@pytest.mark.parametrize("x_cam", [60 * UM, -60 * UM], ids=["closing", "opening"])
def test_large_cam_drives_spool_to_stop_or_closes_port(fmu, par, log, x_cam):
    """Open loop, the cam closing the nozzle gap by 60 µm raises P2 far above P20: the
    spool runs to its end stop; opening it by 60 µm drops P2: the spool covers the
    ports (and then reaches its other stop). Both are reported, nothing goes NaN."""
    name = "cam_close" if x_cam > 0 else "cam_open"
    o = _limit_run(fmu, log, name, False, {"x_cam": x_cam})
    stop = par["spool_stop"]
    assert np.abs(o["y_spool"]).max() <= stop * 1.01
    if x_cam > 0:
        assert o["y_spool"][-1] == pytest.approx(stop, rel=0.01)
        assert events(log, name, "end stop"), log.dump()
        assert o["H_film"][-1] > par["H0"]
    else:
        assert par["Y0"] + o["y_spool"][-1] < 0
        assert events(log, name, "closed the ports"), log.dump()
        q30 = math.pi * par["H0"] ** 3 * par["P30"] / (
            6 * par["eta"] * math.log(par["R40"] / par["R4i"]))
        assert o["Q_port"][-1] < 0.01 * q30
        assert o["H_film"][-1] < par["H0"]


# ---------------------------------------------------------------- 9

SWITCH_F = (20.0, 50.0)
SWITCHES = {
    # name: (start values, booleans, extended_response kwargs)
    "compressible": ({}, {"compressible": True}, {"compressible": True}),
    "compressible_soft_oil": ({"bulk_modulus": 1e8}, {"compressible": True}, {"compressible": True}),
    "spool_mass_1kg": ({"m_spool": 1.0}, {}, {"m_spool": 1.0}),
    "spool_leakage": ({"spool_leakage": 1e-11}, {}, {"leakage": 1e-11}),
}


@pytest.fixture(scope="module")
def default_hf(fmu):
    return {f: open_loop_response(fmu, f)[0] for f in SWITCH_F}


@pytest.mark.parametrize("case", list(SWITCHES))
def test_fidelity_switch_high_frequency_effect(case, fmu, par, default_hf):
    """Section 4: the measured overall gain is lower and the phase later than theory at
    high frequency, blamed on assumptions (i)-(vii). Switching an effect back on must
    change |h/x| and the phase at 20-50 Hz as the small-signal model with that effect
    (guide_sim.extended_response) predicts, in the direction that model gives:

    * spool mass (i): G1 = K1/(1 + T1 s + (ms/2k) s²), an extra pole near
      2k·T1/ms ≈ 2700 rad/s for 1 kg → more lag (≈ ωms/(2k·T1)); the gain is
      essentially unchanged at 20 Hz (−ms ω²/2k first cancels part of the 1) and
      lower at 50 Hz.
    * compressibility (vi): the spool-chamber capacitance (V_spool/β) shunts the two
      face restrictors; since C2′ − C1′ < C2 − C1 it shunts the right face relatively
      more, which *reduces* the detector lag (phase lead) at 20-50 Hz; the pocket
      capacitance only matters near the oil-spring resonance (hundreds of Hz). So with
      this circuit compressibility does not explain the paper's extra lag.
    * leakage (iii): a conductance L between the chambers divides K1 and T1 by
      1 + L·(1/(C2 − C1) + 1/(C2′ − C1′)): gain slightly lower, phase *less* lag.
      The operating point must stay at Y0, H0 (the calibration centres the spool).
    """
    start, booleans, kw = SWITCHES[case]
    p = dict(par)
    p.update(start)
    rows, fails = [], []
    with Guide(fmu, start=start, booleans=dict(booleans, closed_loop=False),
               outputs=("y_spool", "H_film")) as g:
        # the operating point this variant calibrated itself to
        for name in CALCULATED:
            p[name] = g.get(name)
        y0, H0 = g.get("y_spool", "H_film")
    op = f"operating point: y = {y0 / UM:+.2f} um, H = {H0 / UM:.2f} um"
    rows.append(op)
    if abs(y0) > 0.01 * par["Y0"] or abs(H0 - par["H0"]) > 1e-3 * par["H0"]:
        fails.append(op + " (the calibration must keep y = 0, H = H0)")
    for f in SWITCH_F:
        s = 2j * math.pi * f
        r, _ = open_loop_response(fmu, f, start=start, booleans=booleans)
        G = r["h_table"]
        G0 = default_hf[f]["h_table"]
        _, _, Gl = extended_response(p, s, **kw)
        _, _, Gl0 = extended_response(par, s)
        d_db, d_ph = db(G) - db(G0), wrap_deg(phase_deg(G) - phase_deg(G0))
        l_db, l_ph = db(Gl) - db(Gl0), wrap_deg(phase_deg(Gl) - phase_deg(Gl0))
        row = (f"{f:4.0f} Hz: |h/x| {db(G):7.3f} dB, {phase_deg(G):8.2f}° | change vs default "
               f"{d_db:+.3f} dB {d_ph:+.2f}° | model with the effect {l_db:+.3f} dB {l_ph:+.2f}°")
        rows.append(row)
        if abs(d_db - l_db) > 0.2 * abs(l_db) + 0.02 or abs(d_ph - l_ph) > 0.2 * abs(l_ph) + 0.1:
            fails.append(row)
        # the direction (from the small-signal model with the effect, see docstring)
        if case == "spool_mass_1kg":
            if not (d_ph < -1.0 and d_db < 0.1 and (f < 40 or d_db < 0)):
                fails.append(row + " (expected more lag, gain not higher)")
        elif case.startswith("compressible"):
            if not (d_ph > 0.0):
                fails.append(row + " (expected phase lead)")
        elif case == "spool_leakage":
            if not (d_ph > 0.0 and d_db <= 0.01):
                fails.append(row + " (expected less lag, gain not higher)")
    msg = f"{case}:\n  " + "\n  ".join(rows)
    print("\n" + msg)
    assert not fails, msg + "\nfailed:\n  " + "\n  ".join(fails)


def _ride_5hz(fmu, extrapolate, host_derivative):
    """Open loop, 2 um guide waviness at 5 Hz, sampled at the communication points."""
    f, amp, h = 5.0, 2 * UM, 1e-3
    n = int(round(8 / f / h))
    with Guide(fmu, booleans={"closed_loop": False, "extrapolate_w_guide": extrapolate},
               outputs=("h_table",)) as g:
        vr = g.vr["w_guide"]
        hs = np.empty(n)
        for k in range(n):
            t = k * h
            w = 2 * math.pi * f
            g.slave.setReal([vr], [amp * math.sin(w * t)])
            if host_derivative:
                g.slave.setRealInputDerivatives([vr], [1], [amp * w * math.cos(w * t)])
            g.slave.doStep(t, h)
            hs[k] = g.slave.getReal([g.vr["h_table"]])[0]
    t = (np.arange(n) + 1) * h
    sel = t > 1.0
    ph, _ = sine_fit(t[sel], hs[sel], f)
    return abs(ph) / amp


def test_squeeze_needs_the_guide_motion_within_a_step(fmu, lt):
    """Inputs are values at communication points; the squeeze film needs dw/dt inside
    the step. With the host's derivative (fmi2SetRealInputDerivatives,
    canInterpolateInputs) or the FMU's own extrapolation the table rides a 5 Hz
    waviness as (B s + C)/(A s² + B s + C) says; holding w over the step loses the
    squeeze coupling and the table lags behind as the low-pass C/(A s² + B s + C)."""
    s = 2j * math.pi * 5.0
    D = lt["A"] * s * s + lt["B"] * s + lt["C"]
    ride = abs((lt["B"] * s + lt["C"]) / D)
    lowpass = abs(lt["C"] / D)
    host = _ride_5hz(fmu, extrapolate=False, host_derivative=True)
    own = _ride_5hz(fmu, extrapolate=True, host_derivative=False)
    held = _ride_5hz(fmu, extrapolate=False, host_derivative=False)
    msg = f"|h/w| host derivative {host:.3f}, extrapolated {own:.3f}, held {held:.3f}; theory {ride:.3f}, low-pass {lowpass:.3f}"
    assert host == pytest.approx(ride, rel=0.03), msg
    assert own == pytest.approx(ride, rel=0.03), msg
    assert held < 0.5 * (ride + lowpass), msg


def test_input_derivative_rules(fmu):
    """Only first derivatives of inputs are accepted; others are errors that change nothing."""
    from fmi_checks import assert_refused

    def one_step(derivative, refused_first=False):
        with Guide(fmu, outputs=("h_table",)) as g:
            vr = g.vr
            if refused_first:
                assert_refused(lambda: g.slave.setRealInputDerivatives([vr["w_guide"]], [2], [1.0]))
                assert_refused(lambda: g.slave.setRealInputDerivatives([vr["H0"]], [1], [1.0]))
                assert_refused(lambda: g.slave.setRealInputDerivatives(
                    [vr["w_guide"], vr["w_guide"]], [1, 1], [1e-4, float("nan")]))
            if derivative is not None:
                g.slave.setRealInputDerivatives([vr["w_guide"]], [1], [derivative])
            g.slave.doStep(0.0, 1e-3)
            return g.get("h_table")

    held = one_step(None)
    rising = one_step(1e-4)
    # refused calls (even one whose first entry was valid) left nothing behind
    assert one_step(1e-4, refused_first=True) == rising
    assert one_step(None, refused_first=True) == held
    # the guide rose 0.1 um during the step: the squeezed film lifts the table
    assert rising - held > 1e-10, (rising, held)
