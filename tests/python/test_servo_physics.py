"""Physics of the ServoValve FMU against Oshima & Kanai (1958), driven through fmpy.

Every expectation is derived from the paper's design figures (docs/papers.md,
Paper A: 400 Hz flapper, ~100 Hz break frequency, ~5 % hysteresis, +-2 mA dead
band removed by a 100 Hz dither, linear and symmetric static flow at
30/50/70 kgf/cm2, 20 mA full scale, ~10 L/min rated) or from the paper's own
linearised equations evaluated with the FMU's parameter start values; none
is a number copied from a previous run.

Most tests drive a bare FMU2Slave (servo_sim.Servo: one setReal + doStep +
getReal per communication step) so that sine sweeps at fine steps stay fast.
"""

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from conftest import KGF_CM2, L_MIN, MA
from servo_sim import P_S_RATED, Servo, no_load_pressures, sine_fit, whole_period_mean

MU0 = 4e-7 * np.pi

I_FS = 20.0 * MA  # full-scale differential current (paper, section 4)
Q_RATED = 10.0 * L_MIN  # rated no-load flow at 70 kgf/cm2, 20 mA (design figure)
X_FS = 15e-6  # flapper travel at full scale (design figure)
Y_OVER_X = 10.0  # static follow-up ratio y/x = Y/X (eq. 41 at s = 0)
Y_PER_A = Y_OVER_X * X_FS / I_FS  # design static gain spool/current [m/A]
DITHER = {"dither_amplitude": 3.0 * MA, "dither_frequency": 100.0}  # section 5
F_DITHER = DITHER["dither_frequency"]


@pytest.fixture(scope="module")
def sim(servo_md, servo_unzipped, servo_vr):
    """Factory of initialised Servo instances (start values, boolean start values, outputs)."""

    def make(start=None, booleans=None, outputs=("y_spool",)):
        return Servo(servo_md, servo_unzipped, servo_vr, start=start, booleans=booleans,
                     outputs=outputs)

    return make


@pytest.fixture(scope="module")
def params(servo_md):
    """Start values of all real parameters, from the FMU's modelDescription.xml."""
    out = {}
    for v in servo_md.modelVariables:
        if v.type == "Real" and v.start is not None:
            out[v.name] = float(v.start)
    return out


def mean_no_load_flow(sim, i, ps=P_S_RATED, dither=True, t_from=0.2, t_end=0.6, h=5e-4):
    """Mean Q_A over whole dither periods in (t_from, t_end] after a step 0 -> i at t = 0.

    The valve is initialised at rest with i_diff = 0 and the no-load pressures
    p_A = p_B = p_S/2, so the spool has to travel (and cross its friction) to
    reach the operating point, as on a test bench.
    """
    start = no_load_pressures(ps)
    start.update(DITHER if dither else {"dither_amplitude": 0.0})
    with sim(start=start, outputs=("Q_A",)) as s:
        t, o = s.hold(i, t_end, h)
    return whole_period_mean(t, o[:, 0], F_DITHER, t_from)


def sine_response(sim, f, amp, output, start=None, h_max=5e-4, t_settle=0.05, t_meas=0.1,
                  n_settle=2, n_meas=3):
    """Amplitude |output| / amp of the fundamental at f for i_diff = amp·sin(2πft).

    The communication step is at most 1/40 of the period (and h_max); the sine
    is sampled at the middle of each step (the FMU holds the value over the
    step). Settling and measuring windows are whole periods; the fit is a
    least-squares sin/cos/offset fit at f over the measuring window only.
    """
    ppp = max(40, int(np.ceil(1.0 / (f * h_max))))  # points per period
    h = 1.0 / (f * ppp)
    n1 = int(np.ceil(max(t_settle * f, n_settle))) * ppp
    n2 = int(np.ceil(max(t_meas * f, n_meas))) * ppp
    tm = (np.arange(n1 + n2) + 0.5) * h
    with sim(start=start, outputs=(output,)) as s:
        t, o = s.run(amp * np.sin(2.0 * np.pi * f * tm), h)
    a, _, _ = sine_fit(t[n1:], o[n1:, 0], f)
    return a / amp


def minus_3db_frequency(freqs, gains, g_ref):
    """First frequency where 20·log10(g/g_ref) falls below -3 dB (interpolated in log f)."""
    db = 20.0 * np.log10(np.asarray(gains) / g_ref)
    below = np.flatnonzero(db < -3.0)
    assert below.size and below[0] > 0, f"no -3 dB crossing inside the sweep: {db}"
    k = below[0]
    lf = np.log(freqs[k - 1]) + (-3.0 - db[k - 1]) / (db[k] - db[k - 1]) * (
        np.log(freqs[k]) - np.log(freqs[k - 1]))
    return float(np.exp(lf)), db


# ---------------------------------------------------------------- 1


def test_validate_fmu_reports_no_problems(servo_fmu):
    problems = validate_fmu(servo_fmu)
    assert problems == []


# ---------------------------------------------------------------- 2


def test_no_load_flow_scales_with_sqrt_supply_pressure(sim):
    """Fig. 10 at 30/50/70 kgf/cm2: no-load flow Q = Cd·w·y·sqrt(p_S/ρ), so Q/sqrt(p_S) is
    independent of supply pressure (the pilot's follow-up y = (Y/X)·x does not depend
    on p_S either)."""
    for i in (10.0 * MA, 20.0 * MA):
        ratio = {}
        for p in (30.0, 50.0, 70.0):
            ps = p * KGF_CM2
            ratio[p] = mean_no_load_flow(sim, i, ps=ps) / np.sqrt(ps)
        vals = np.array(list(ratio.values()))
        assert np.all(vals > 0), ratio
        spread = (vals.max() - vals.min()) / vals.mean()
        assert spread <= 0.02, f"i = {i / MA} mA: Q/sqrt(p_S) = {ratio} (spread {spread:.2%})"
        # the flows must also be of the designed magnitude: Q ∝ i, 10 L/min at 20 mA, 70 kgf/cm2
        q70 = ratio[70.0] * np.sqrt(P_S_RATED)
        assert q70 == pytest.approx(Q_RATED * i / I_FS, rel=0.10)


# ---------------------------------------------------------------- 3 (and 6)


@pytest.fixture(scope="module")
def static_characteristic(sim):
    """Mean no-load flow with the 100 Hz, 3 mA dither at 70 kgf/cm2: {current: Q_A}."""
    currents = [s * k * MA for k in (5.0, 10.0, 15.0, 20.0) for s in (1.0, -1.0)]
    return {i: mean_no_load_flow(sim, i) for i in currents}


def test_static_flow_characteristic_is_linear_and_symmetric(static_characteristic):
    q = static_characteristic
    cur = np.array(sorted(q))
    flow = np.array([q[i] for i in cur])
    q_fs = 0.5 * (q[I_FS] - q[-I_FS])  # full-scale flow magnitude
    # rated flow: 10 L/min at 20 mA, 70 kgf/cm2, no load (design figure)
    assert q_fs == pytest.approx(Q_RATED, rel=0.10)
    # the flow goes the right way: +i opens supply to A
    assert q[I_FS] > 0 > q[-I_FS]
    # least-squares line through the origin
    k = np.sum(flow * cur) / np.sum(cur**2)
    dev = np.max(np.abs(flow - k * cur)) / q_fs
    assert dev <= 0.05, f"non-linearity {dev:.2%} of full scale; flows {flow / L_MIN} L/min"
    for i in (5.0 * MA, 10.0 * MA, 15.0 * MA, 20.0 * MA):
        asym = abs(q[i] + q[-i]) / q_fs
        assert asym <= 0.05, f"asymmetry at {i / MA} mA: {asym:.2%} of full scale"


# ---------------------------------------------------------------- 4


def test_flapper_resonance_near_400_hz(sim):
    """Torque motor + flapper, eq. (24): designed (and measured in the paper) natural
    frequency 400 c/s with damping ratio ~0.15. The amplitude of x/i peaks at
    fn·sqrt(1 - 2ζ²) ≈ 0.98·fn, i.e. inside 400 Hz ± 10 %; the peak over the
    quasi-static gain is 1/(2ζ·sqrt(1-ζ²)), 2.5..5 for ζ = 0.1..0.2.

    Amplitude 3 mA: six times the 0.5 mA coercive play band, so the hysteresis
    only scales the fundamental (equally at every frequency, it is rate
    independent). The spool does not act on the flapper in this model, so its
    friction does not matter here."""
    amp = 3.0 * MA
    freqs = np.array([200, 250, 300, 330, 360, 380, 400, 420, 440, 470, 500, 550, 600], float)
    kw = dict(h_max=1e-4, t_settle=0.03, t_meas=0.04)
    gains = np.array([sine_response(sim, f, amp, "x_flapper", **kw) for f in freqs])
    k = int(np.argmax(gains))
    assert 0 < k < len(freqs) - 1, f"peak at the edge of the sweep: {dict(zip(freqs, gains))}"
    # parabola through the three points around the maximum
    c2, c1, _ = np.polyfit(freqs[k - 1:k + 2], gains[k - 1:k + 2], 2)
    f_peak = -c1 / (2.0 * c2)
    assert 360.0 <= f_peak <= 440.0, f"|x/i| peaks at {f_peak:.0f} Hz"
    # resonance sharpness against the quasi-static gain (20 Hz, fine steps: no ringing)
    g_static = sine_response(sim, 20.0, amp, "x_flapper", h_max=1e-4, t_settle=0.1, t_meas=0.1)
    q_factor = gains.max() / g_static
    assert 2.5 <= q_factor <= 5.0, f"peak/static = {q_factor:.2f}"


# ---------------------------------------------------------------- 5


LOW_F = 2.0  # Hz, reference of the normalised amplitude ratio
SWEEP = np.array([LOW_F, 5, 20, 40, 60, 70, 80, 90, 100, 110, 120, 140, 170, 200], float)


def test_valve_minus_3db_frequency_near_100_hz(sim):
    """Break frequency required of the valve: ~100 c/s (section 4). Spool position
    over current, normalised by its 2 Hz value, crosses -3 dB in 80..130 Hz.

    Choice of the test signal. The spool's Coulomb (hydraulic-lock) friction is
    worth ~1.5 mA of drive (the +-2 mA dead band together with the 0.5 mA
    coercive band). At a 4 mA amplitude it removes ~40 % of the low-frequency
    gain: the dead band dominates, and what is measured is a describing function
    of the friction rather than the valve dynamics. A bias does not help
    (Coulomb friction depends on the sign of the velocity, not on position), and
    the paper's 100 Hz dither sits inside the measured band (it cannot be
    separated from a 100 Hz test signal). So the dither stays OFF and the
    amplitude is raised to 15 mA (75 % of full scale, still far from the spool
    stops and the nozzles), where friction and hysteresis are a small
    perturbation; this is checked first: the low-frequency gain must be within
    10 % of the design static gain (150 um / 20 mA)."""
    amp = 15.0 * MA
    gains = np.array([sine_response(sim, f, amp, "y_spool") for f in SWEEP])
    g_ref = gains[0]
    assert g_ref == pytest.approx(Y_PER_A, rel=0.10), (
        f"low-frequency gain {g_ref * MA * 1e6:.2f} um/mA vs design {Y_PER_A * MA * 1e6:.2f}: "
        "the dead band dominates the test signal")
    assert gains[1] == pytest.approx(g_ref, rel=0.02)  # 2 Hz is on the plateau
    f3, db = minus_3db_frequency(SWEEP, gains, g_ref)
    assert 80.0 <= f3 <= 130.0, f"-3 dB at {f3:.1f} Hz; dB = {dict(zip(SWEEP, np.round(db, 2)))}"


def linear_theory_minus_3db(params):
    """-3 dB frequency of eqs. (24)·(41) (flapper 2nd order times spool 2nd order),
    with the pilot-stage coefficients of (37), (39) from the parameter start values."""
    g = params
    ps, rho = g["p_S"], g["rho"]
    # torque motor, eqs. (9), (12), (21)-(24) in SI
    k_phi = 1.0 / (2.0 * MU0 * g["pole_area_S"])
    k_net = g["pin_stiffness_kP"] - 2.0 * k_phi * g["phi_m"] ** 2 * g["arm_lg"] ** 2 / g["gap_Xg"]
    assert k_net > 0.0
    # pilot, eqs. (26), (27), (37), (39)
    k_noz = g["alpha_1"] * np.pi * g["nozzle_d1"] * g["nozzle_gap_X"]
    k_ctl = g["alpha_0"] * np.pi * g["orifice_d0"] * g["stroke_Y"] * np.sin(g["cone_theta"])
    p_i = ps / (1.0 + (k_noz / k_ctl) ** 2)
    q_i = k_noz * np.sqrt(2.0 * p_i / rho)
    k_xy = 4.0 / (1.0 / p_i + 1.0 / (ps - p_i))
    k_sy = k_xy * g["face_area_A"] / q_i
    a = g["face_area_A"]
    m, c, k = g["spool_mass_m"], g["spool_damping_b"] + a * k_sy, a * k_xy / g["stroke_Y"]
    f = np.linspace(1.0, 400.0, 40001)
    s = 2j * np.pi * f
    h = 1.0 / ((g["inertia_J"] * s**2 + g["damping_bf"] * s + k_net) / k_net) / (
        (m * s**2 + c * s + k) / k)
    db = 20.0 * np.log10(np.abs(h))
    return float(f[np.argmax(db < -3.0)])


def test_valve_bandwidth_matches_linear_theory_without_friction(sim, params):
    """The paper's analysis assumes no spool friction (section 3). With the friction
    and the coercive band switched off (parameter start values), the simulated
    nonlinear valve at a 4 mA amplitude must reproduce the -3 dB frequency of the
    linearised eqs. (24)·(41) within 5 %, and its low-frequency gain must be the
    static follow-up (Y/X)·x/i of eqs. (24), (41) within 2 %."""
    start = {"lock_friction": 0.0, "i_coercive": 0.0}
    amp = 4.0 * MA
    gains = np.array([sine_response(sim, f, amp, "y_spool", start=start) for f in SWEEP])
    g = params
    k_phi = 1.0 / (2.0 * MU0 * g["pole_area_S"])
    k_net = g["pin_stiffness_kP"] - 2.0 * k_phi * g["phi_m"] ** 2 * g["arm_lg"] ** 2 / g["gap_Xg"]
    torque_per_a = 2.0 * g["arm_lg"] * k_phi * g["phi_m"] * MU0 * g["coil_turns_n"] * \
        g["pole_area_S"] / g["gap_Xg"]
    y_per_a = g["stroke_Y"] / g["nozzle_gap_X"] * g["arm_lf"] * torque_per_a / k_net
    assert gains[0] == pytest.approx(y_per_a, rel=0.02)
    f3, db = minus_3db_frequency(SWEEP, gains, gains[0])
    f3_theory = linear_theory_minus_3db(params)
    assert f3 == pytest.approx(f3_theory, rel=0.05), f"sim {f3:.1f} Hz, theory {f3_theory:.1f} Hz"
    assert 80.0 <= f3 <= 130.0


# ---------------------------------------------------------------- 6


def test_dead_band_and_dither(sim, static_characteristic):
    """Section 5: a dead band appears within +-2 mA and a 100 c/s dither removes it.
    A steady 1.5 mA (step from 0) gives almost no flow without dither, and about the
    linear flow (1.5/20 of the measured full-scale flow) with the 3 mA dither."""
    i = 1.5 * MA
    q_fs = 0.5 * (static_characteristic[I_FS] - static_characteristic[-I_FS])
    q_lin = i / I_FS * q_fs
    q_plain = mean_no_load_flow(sim, i, dither=False, t_from=0.5, t_end=1.0)
    q_dith = mean_no_load_flow(sim, i, dither=True, t_from=0.5, t_end=1.0)
    assert abs(q_plain) < 0.25 * q_lin, f"no dither: {q_plain / q_lin:.3f} of linear"
    assert q_dith > 0.5 * q_lin, f"with dither: {q_dith / q_lin:.3f} of linear"


# ---------------------------------------------------------------- 7


def test_torque_motor_hysteresis_loop_width(sim):
    """Fig. 9: hysteresis of flapper displacement vs differential current about 5 %
    of full scale. Slow triangle -20..+20 mA, period 2 s, 1 ms steps; the loop
    width is the horizontal gap (in current) between the rising and the falling
    branch at the same x, over the middle half of the travel."""
    h, period = 1e-3, 2.0
    tm = (np.arange(int(round(2.5 / h))) + 0.5) * h

    def tri(t):  # 0 -> +1 at T/4 -> -1 at 3T/4 -> 0 at T
        ph = (t / period) % 1.0
        return np.where(ph < 0.25, 4 * ph, np.where(ph < 0.75, 2 - 4 * ph, 4 * ph - 4))

    i = I_FS * tri(tm)
    with sim(outputs=("x_flapper",)) as s:
        _, o = s.run(i, h)
    x = o[:, 0]
    sel = tm > period / 4  # from the first +20 mA turning point: one full loop
    ii, xx = i[sel], x[sel]
    di = np.gradient(ii)
    rising, falling = di > 0, di < 0
    x_max = np.max(np.abs(xx))
    assert x_max == pytest.approx(X_FS, rel=0.10)  # "20 mA gives ~15 um (minus hysteresis)"
    levels = np.linspace(-0.5, 0.5, 41) * x_max

    def current_at(mask):
        order = np.argsort(xx[mask])
        return np.interp(levels, xx[mask][order], ii[mask][order])

    gap = current_at(rising) - current_at(falling)
    assert np.all(gap > 0), "rising branch must lie to the right of the falling branch"
    width = gap.max() / I_FS
    assert 0.03 <= width <= 0.07, f"loop width {width:.2%} of 20 mA"


# ---------------------------------------------------------------- 8


def test_compressible_option_same_static_position_not_faster(sim):
    """Oil compressibility in the nozzle chambers adds capacitance to the pilot: a
    10 mA step must settle to the same spool position as the incompressible
    (paper) model within 2 %, and can only lag it, never lead it (beyond 2 %)."""
    h = 2e-5
    t_pre, t_step = 0.005, 0.1
    runs = {}
    for comp in (False, True):
        with sim(booleans={"compressible": comp}, outputs=("y_spool",)) as s:
            s.hold(0.0, t_pre, h)
            t, o = s.hold(10.0 * MA, t_step, h)
        runs[comp] = (t - t_pre, o[:, 0])
    t, y_inc = runs[False]
    _, y_cmp = runs[True]
    tail = t > t_step - 0.01
    yf_inc, yf_cmp = y_inc[tail].mean(), y_cmp[tail].mean()
    # a real deflection in the right direction (design 75 um at 10 mA, less friction)
    assert yf_inc > 0.5 * Y_PER_A * 10.0 * MA
    assert yf_cmp == pytest.approx(yf_inc, rel=0.02)

    def crossing(y, frac, yf):
        k = int(np.argmax(y >= frac * yf))
        assert k > 0
        return t[k - 1] + (frac * yf - y[k - 1]) / (y[k] - y[k - 1]) * (t[k] - t[k - 1])

    for frac in (0.5, 0.9):
        t_inc, t_cmp = crossing(y_inc, frac, yf_inc), crossing(y_cmp, frac, yf_cmp)
        assert t_cmp >= 0.98 * t_inc, f"{frac:.0%} rise: compressible {t_cmp * 1e3:.3f} ms, " \
                                      f"incompressible {t_inc * 1e3:.3f} ms"
    lead = np.max(y_cmp - y_inc) / yf_inc
    assert lead <= 0.02, f"compressible response leads by {lead:.2%} of the final value"


# ---------------------------------------------------------------- 9


@pytest.mark.parametrize("i_ma", [-15.0, 0.0, 7.0, 20.0])
def test_no_load_continuity(servo_fmu, params, i_ma):
    """At no load (p_A = p_B = p_S/2) the main stage is symmetric: what leaves port A
    returns through port B (Q_A = -Q_B within 1 % of full scale), and the supply
    feeds both the load and the pilot (Q_supply - Q_pilot >= |Q_A|). In steady
    state the pilot obeys continuity (28) with ẏ = 0 on both sides: with the
    follow-up y = (Y/X)·x each side keeps its null area ratio, the back pressures
    return to p_i of eq. (37) and the pilot flow stays at its null value
    2·α1·π·d1·X·sqrt(2·p_i/ρ) at any current.

    Driven through fmpy.simulate_fmu with a current step at 0.05 s (duplicated
    time point in the input table)."""
    i = i_ma * MA
    p = no_load_pressures(P_S_RATED)
    names = ["i_diff", *p]
    rows = [(t, cur, *p.values()) for t, cur in ((0.0, 0.0), (0.05, 0.0), (0.05, i), (0.4, i))]
    sig = np.array(rows, dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    res = simulate_fmu(servo_fmu, fmi_type="CoSimulation", input=sig,
                       output=["Q_A", "Q_B", "Q_supply", "Q_pilot", "y_spool"],
                       stop_time=0.4, step_size=1e-3, output_interval=1e-3)
    end = res[-1]
    assert res["time"][-1] == pytest.approx(0.4)
    if i_ma != 0.0:  # the step has really been applied: the spool moved the right way
        assert np.sign(end["y_spool"]) == np.sign(i)
    assert abs(end["Q_A"] + end["Q_B"]) <= 0.01 * Q_RATED
    assert end["Q_supply"] >= abs(end["Q_A"])
    assert end["Q_supply"] - end["Q_pilot"] >= abs(end["Q_A"]) - 1e-4 * Q_RATED
    g = params
    k_noz = g["alpha_1"] * np.pi * g["nozzle_d1"] * g["nozzle_gap_X"]
    k_ctl = g["alpha_0"] * np.pi * g["orifice_d0"] * g["stroke_Y"] * np.sin(g["cone_theta"])
    p_i = P_S_RATED / (1.0 + (k_noz / k_ctl) ** 2)  # eq. (37); p_S/2 under rule (40)
    q_pilot = 2.0 * g["alpha_1"] * np.pi * g["nozzle_d1"] * g["nozzle_gap_X"] * \
        np.sqrt(2.0 * p_i / g["rho"])
    assert end["Q_pilot"] == pytest.approx(q_pilot, rel=0.01)
