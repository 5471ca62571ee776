//! The nonlinear ServoValve linearised numerically about null, against the
//! paper's linear theory evaluated with the same parameters:
//! eq. (24) (flapper), eq. (37)/(40) (null pressure), eq. (41) (spool vs
//! flapper) and eq. (43) (spool vs current). The paper assumes no friction,
//! so the test switches the spool's Coulomb friction off; the hysteresis
//! state is used as the input current (its play band has no small-signal gain).

use hydroservo::models::servo_valve::params::ValveParams;
use hydroservo::models::servo_valve::{pilot, Friction, Inputs, ValveOde, N, V, VARIABLES};
use hydroservo::solver::OdeSystem;
use hydroservo::units::MU0;
use hydroservo::variables::Store;
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;

fn setup() -> (ValveParams, Inputs) {
    let mut store = Store::new(VARIABLES);
    store.set_real(V::lock_friction as u32, 0.0);
    (ValveParams::from_store(&store), Inputs::from_store(&store))
}

fn jacobian(ode: &ValveOde, x0: &SVector<f64, N>) -> SMatrix<f64, N, N> {
    let scale = [1e-3, 1.0, 1e-4, 1e-2, 1e-2, 1e6, 1e6];
    let mut j = SMatrix::<f64, N, N>::zeros();
    for c in 0..N {
        let e = 1e-6 * scale[c];
        let (mut xp, mut xm) = (*x0, *x0);
        xp[c] += e;
        xm[c] -= e;
        let d = (ode.rhs(0.0, &xp) - ode.rhs(0.0, &xm)) / (2.0 * e);
        j.set_column(c, &d);
    }
    j
}

/// The model's Jacobian (finite differences of the nonlinear equations at the
/// operating point) against the paper's linearised coefficients: equal to
/// the difference quotient's error, ~1e-8 (a percent-level slip in a force
/// law would fail).
const LIN: f64 = 1e-6;

fn within(a: f64, b: f64, tol: f64, what: &str) {
    let r = (a - b).abs() / b.abs();
    eprintln!("{what}: relative difference {r:.2e} (tolerance {tol:.0e})");
    assert!(
        r <= tol,
        "{what}: model {a:.6e} vs theory {b:.6e} ({:.3} %)",
        r * 100.0
    );
}

#[test]
fn null_pressure_is_half_supply_by_design_rule_40() {
    let (p, u) = setup();
    // eq. (37): pi = ps / (1 + (α1 d1 X / (α0 d0 Y sinθ))²)
    let ratio = p.alpha1 * p.d1 * p.x0 / (p.alpha0 * p.d0 * p.y0 * p.sin_theta);
    let pi = u.ps / (1.0 + ratio * ratio);
    within(pi, u.ps / 2.0, 1e-6, "eq. (37) with design rule (40)");
    let (left, _) = pilot::side_areas(&p, 0.0, 0.0);
    let (p0, cav) = pilot::back_pressure(&p, &left, u.ps, u.pt, 0.0);
    assert!(!cav);
    within(p0, pi, 1e-7, "nonlinear null back pressure vs eq. (37)");
}

#[test]
fn flapper_linearisation_matches_eq_24() {
    let (p, u) = setup();
    let ode = ValveOde::new(&p, u, 0.0, Friction::Sliding(1.0));
    let x0 = SVector::<f64, N>::zeros();
    let j = jacobian(&ode, &x0);
    let k_phi = 1.0 / (2.0 * MU0 * p.s_pole);
    // eq. (24) in SI, per unit of armature angle θ = xg / lg:
    // J θ̈ + bf θ̇ + (kP − 2 kφ φm² lg² / Xg) θ = 2 lg (2 kφ φm / Xg)(μ0 S n / 2) Δi
    let k_net = p.kp - 2.0 * k_phi * p.phi_m.powi(2) * p.lg.powi(2) / p.xg0;
    let gain = 2.0 * p.lg * (2.0 * k_phi * p.phi_m / p.xg0) * (MU0 * p.s_pole * p.turns / 2.0);
    within(-j[(1, 0)], k_net / p.j, LIN, "flapper ω_n² (eq. 24)");
    within(-j[(1, 1)], p.bf / p.j, LIN, "flapper damping (eq. 24)");
    within(j[(1, 4)], gain / p.j, LIN, "torque per ampere (eq. 24)");
    // the design target: 400 Hz natural frequency of the flapper
    let f_n = (-j[(1, 0)]).sqrt() / (2.0 * PI);
    assert!(
        (f_n - 400.0).abs() < 8.0,
        "flapper natural frequency {f_n:.1} Hz"
    );
    // negative magnetic spring: the net stiffness is below the pin's own
    assert!(k_net < p.kp && k_net > 0.0);
}

#[test]
fn spool_linearisation_matches_eq_41() {
    let (p, u) = setup();
    let ode = ValveOde::new(&p, u, 0.0, Friction::Sliding(1.0));
    let x0 = SVector::<f64, N>::zeros();
    let j = jacobian(&ode, &x0);
    let ps = u.ps;
    // eq. (41): {m s² + (b + A²√(ρ ps)/(π α1 d1 X)) s + A ps / Y} Δy = (A ps / X) Δx
    let stiff = p.a_face * ps / p.y0;
    let damp = p.b + p.a_face.powi(2) * (p.rho * ps).sqrt() / (PI * p.alpha1 * p.d1 * p.x0);
    let drive = p.a_face * ps / p.x0;
    within(
        -j[(3, 2)],
        stiff / p.m,
        LIN,
        "spool stiffness A ps / Y (eq. 41)",
    );
    within(-j[(3, 3)], damp / p.m, LIN, "spool damping (eq. 41)");
    // Δx = lf Δθ
    within(
        j[(3, 0)] / p.lf,
        drive / p.m,
        LIN,
        "spool drive A ps / X (eq. 41)",
    );
    // static follow-up Δy = (Y / X) Δx
    within(
        j[(3, 0)] / p.lf / -j[(3, 2)],
        p.y0 / p.x0,
        LIN,
        "follow-up gain Y/X",
    );
}

#[test]
fn current_to_spool_matches_eq_43_and_the_100_hz_break() {
    let (p, u) = setup();
    let ode = ValveOde::new(&p, u, 0.0, Friction::Sliding(1.0));
    let x0 = SVector::<f64, N>::zeros();
    let j = jacobian(&ode, &x0);
    let k_phi = 1.0 / (2.0 * MU0 * p.s_pole);
    // eq. (43) without flapper dynamics, in SI. As printed, (43) lacks the 1/X
    // that (24)·(25)·(41) give: the product is used (docs/servo_valve_parameters.md).
    let k_net_g = p.kp * p.xg0 - 2.0 * k_phi * p.phi_m.powi(2) * p.lg.powi(2);
    let rhs43 = 2.0 * k_phi * p.phi_m * MU0 * p.s_pole * p.turns * u.ps * p.a_face * p.lg * p.lf
        / (p.x0 * k_net_g);
    let dc_theory = rhs43 / (p.a_face * u.ps / p.y0);
    // model DC gain: solve J_sub · dx = −J[:, 4] for the 4 mechanical states
    let sub = j.fixed_view::<4, 4>(0, 0).into_owned();
    let b = j.fixed_view::<4, 1>(0, 4).into_owned();
    let dx = sub.lu().solve(&(-b)).expect("regular");
    within(dx[2], dc_theory, LIN, "DC gain Δy/Δi (eq. 43)");
    // the calculated parameters the FMU exposes carry the same theory
    let lin = hydroservo::models::servo_valve::linear_theory(&p, u.ps);
    within(lin[4], dc_theory, 1e-9, "lin_gain_y_per_i");
    within(
        lin[0],
        (-j[(1, 0)]).sqrt() / (2.0 * PI),
        LIN,
        "lin_flapper_fn",
    );
    // full linear model frequency response, −3 dB of y/i
    let resp = |f: f64| {
        let w = 2.0 * PI * f;
        let a = sub.map(nalgebra::Complex::from);
        let mut m = -a;
        for k in 0..4 {
            m[(k, k)] += nalgebra::Complex::new(0.0, w);
        }
        let bb = b.map(nalgebra::Complex::from);
        let x = m.lu().solve(&bb).expect("regular");
        x[2].norm() / dx[2]
    };
    let mut f3 = None;
    let mut f = 1.0;
    while f < 1000.0 {
        if resp(f) < 1.0 / 2f64.sqrt() {
            f3 = Some(f);
            break;
        }
        f *= 1.01;
    }
    let f3 = f3.expect("no −3 dB point below 1 kHz");
    eprintln!("linearised valve −3 dB at {f3:.1} Hz");
    assert!((80.0..=130.0).contains(&f3), "valve −3 dB at {f3:.1} Hz");
    // eq. (43)'s own second-order estimate (flapper statics only)
    let wn2 = p.a_face * u.ps / (p.y0 * p.m);
    let c = (p.b + p.a_face.powi(2) * (p.rho * u.ps).sqrt() / (PI * p.alpha1 * p.d1 * p.x0)) / p.m;
    let g43 = |f: f64| {
        let w: f64 = 2.0 * PI * f;
        wn2 / ((wn2 - w * w).powi(2) + (c * w).powi(2)).sqrt()
    };
    // the paper's (43) ignores the 400 Hz flapper: it agrees with the full model at low frequency
    for f in [5.0, 20.0, 50.0] {
        let (a, b) = (resp(f), g43(f));
        assert!(
            (a - b).abs() < 0.03 + 0.02 * f / 50.0,
            "{f} Hz: model {a:.3}, eq. (43) {b:.3}"
        );
    }
}

/// The analytic ∂f/∂t the integrator uses instead of differencing in t:
/// against a central difference of the right-hand side, with the 3 mA /
/// 100 Hz dither, the iron's magnetisation inside and outside its play band.
#[test]
fn the_time_derivative_is_the_right_hand_sides() {
    let (p, mut u) = setup();
    u.dither_amplitude = 3e-3;
    u.dither_frequency = 100.0;
    let ode = ValveOde::new(&p, u, 0.02, Friction::Sliding(1.0));
    let mut checked = (0, 0);
    for (k, t) in [0.0213, 0.0251, 0.0299, 0.0337].into_iter().enumerate() {
        let i = u.current(t, 0.02);
        // inside the band (i_m at the current) and below it (a lag behind)
        for i_m in [i, i - 3.0 * p.i_coercive] {
            let mut x = SVector::<f64, N>::zeros();
            x[0] = 1e-4 * (k as f64 - 1.5);
            x[2] = 2e-6;
            x[3] = 1e-3;
            x[4] = i_m;
            let ft = ode
                .time_derivative(t, &x)
                .expect("the valve knows its ∂f/∂t");
            let h = 1e-7;
            let fd = (ode.rhs(t + h, &x) - ode.rhs(t - h, &x)) / (2.0 * h);
            for r in 0..N {
                let scale = fd[r].abs().max(1.0);
                assert!(
                    (ft[r] - fd[r]).abs() <= 1e-5 * scale,
                    "t = {t}, i_m = {i_m}: ∂f{r}/∂t = {} analytic, {} differenced",
                    ft[r],
                    fd[r]
                );
            }
            if ft[4] != 0.0 {
                checked.0 += 1;
            } else {
                checked.1 += 1;
            }
        }
    }
    // both branches were met: the lag moving with the current, the play not
    assert!(checked.0 >= 4 && checked.1 >= 4, "{checked:?}");
}
