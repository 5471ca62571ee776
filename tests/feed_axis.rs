//! FeedAxis physics through the safe simulation API: the hydraulic natural
//! frequency, the following error of the position loop with and without
//! velocity feed-forward, the trapezoidal move, the end stops, cavitation and
//! current saturation. The servo valve is emulated here as an ideal flow
//! source Q_A = −Q_B = K_q·A·i_cmd (the i_cmd of the previous communication
//! point), so K_v is exactly the loop gain.

mod common;
use common::{get, set};
use hydroservo::model::Event;
use hydroservo::models::feed_axis::{FeedAxis, FA};
use hydroservo::simulation::Simulation;
use hydroservo::units::{G0, MA, P_ATM};
use std::f64::consts::PI;

type Sim = Simulation<FeedAxis>;

fn started(setup: impl FnOnce(&mut Sim)) -> Sim {
    common::started(setup)
}

/// One communication step of `h` with the flows held.
fn step(s: &mut Sim, h: f64, events: &mut Vec<Event>) {
    let t = s.time();
    events.extend(s.do_step(t, h).unwrap());
}

/// One step with the ideal valve: Q_A = K_q·A_A·i_cmd, Q_B = −Q_A.
fn step_ideal_valve(s: &mut Sim, h: f64, events: &mut Vec<Event>) {
    let q = get(s, FA::K_q) * get(s, FA::A_A) * get(s, FA::i_cmd);
    s.set_real(&[FA::Q_A as u32, FA::Q_B as u32], &[q, -q])
        .unwrap();
    step(s, h, events);
}

/// One step with a valve that is ideal until the chamber it feeds nears the
/// supply p_S or the chamber it drains nears tank (0 Pa): the flows fade
/// linearly over the last 5 % of p_S, as a real valve's would.
fn step_supply_limited_valve(s: &mut Sim, h: f64, p_s: f64, events: &mut Vec<Event>) {
    let q = get(s, FA::K_q) * get(s, FA::A_A) * get(s, FA::i_cmd);
    let (pa, pb) = (get(s, FA::p_A), get(s, FA::p_B));
    let fade = |dp: f64| (dp / (0.05 * p_s)).clamp(0.0, 1.0);
    let (qa, qb) = if q >= 0.0 {
        (q * fade(p_s - pa), -q * fade(pb))
    } else {
        (q * fade(pa), -q * fade(p_s - pb))
    };
    s.set_real(&[FA::Q_A as u32, FA::Q_B as u32], &[qa, qb])
        .unwrap();
    step(s, h, events);
}

fn has_event(events: &[Event], text: &str) -> bool {
    events.iter().any(|e| e.message.contains(text))
}

#[test]
fn hydraulic_natural_frequency_matches_the_oil_spring() {
    // loop open, valve blocked, piston at mid-stroke, no leakage: a cutting
    // force step rings at ω_h = √(4βA²/(V_t·M))
    let mut s = started(|s| {
        set(s, FA::K_v, 0.0);
        set(s, FA::C_i, 0.0);
        set(s, FA::x0, 0.25);
        set(s, FA::x_cmd, 0.25);
        s.set_boolean(&[FA::use_profile as u32], &[false]).unwrap();
    });
    let (beta, a, l, m) = (
        get(&mut s, FA::bulk_modulus),
        get(&mut s, FA::A_A),
        get(&mut s, FA::stroke),
        get(&mut s, FA::M),
    );
    let v_t = get(&mut s, FA::V_A0) + get(&mut s, FA::V_B0) + a * l;
    let w_theory = (4.0 * beta * a * a / (v_t * m)).sqrt();
    let k_h = w_theory * w_theory * m;
    let f_step = 200.0;
    set(&mut s, FA::F_cut, f_step);
    let h = 1e-4;
    let mut events = Vec::new();
    let (mut t_prev, mut v_prev) = (0.0, 0.0);
    let mut crossings = Vec::new();
    let mut x_sum = 0.0;
    let n = 4000;
    for _ in 0..n {
        step(&mut s, h, &mut events);
        let (t, v) = (s.time(), get(&mut s, FA::v_table));
        x_sum += get(&mut s, FA::x_table);
        if v_prev < 0.0 && v >= 0.0 {
            crossings.push(t_prev + (t - t_prev) * (-v_prev) / (v - v_prev));
        }
        (t_prev, v_prev) = (t, v);
    }
    assert!(crossings.len() >= 10, "{} crossings", crossings.len());
    let period = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    let w_meas = 2.0 * PI / period;
    println!(
        "omega_h measured {w_meas:.4} rad/s ({:.4} Hz), theory {w_theory:.4} rad/s (rel. {:+.2e}), model lin_f_h {:.4} Hz",
        w_meas / (2.0 * PI),
        w_meas / w_theory - 1.0,
        get(&mut s, FA::lin_f_h)
    );
    // the issue asks for 5 %; the model meets the oil-spring formula to ~1e-8
    assert!(
        (w_meas / w_theory - 1.0).abs() < 1e-3,
        "omega_h {w_meas} vs theory {w_theory}"
    );
    assert!((get(&mut s, FA::lin_f_h) * 2.0 * PI / w_theory - 1.0).abs() < 1e-9);
    // a positive F_cut pushes the table towards −x, onto the oil spring k_h
    let dx_mean = x_sum / n as f64 - 0.25;
    assert!(
        (dx_mean / (-f_step / k_h) - 1.0).abs() < 0.05,
        "mean deflection {dx_mean} vs -F/k_h {}",
        -f_step / k_h
    );
    assert!(events.is_empty(), "{events:?}");
}

/// The mean following error over t ∈ [2, 3] s of the default move
/// (cruise at 10 mm/s from 0.1 s to 5.0 s) with feed-forward `ff`.
fn cruise_following_error(ff: f64) -> (f64, f64, f64) {
    let mut s = started(|s| set(s, FA::velocity_feedforward, ff));
    let h = 1e-3;
    let mut events = Vec::new();
    let (mut sum, mut n) = (0.0, 0);
    while s.time() < 3.0 - 1e-9 {
        step_ideal_valve(&mut s, h, &mut events);
        if s.time() >= 2.0 - 1e-9 {
            sum += get(&mut s, FA::following_error);
            n += 1;
        }
    }
    assert!(events.is_empty(), "{events:?}");
    (
        sum / n as f64,
        get(&mut s, FA::feed_rate),
        get(&mut s, FA::K_v),
    )
}

#[test]
fn following_error_at_constant_feed_is_v_over_kv() {
    let (e, v, k_v) = cruise_following_error(0.0);
    let e_theory = v / k_v;
    println!(
        "following error at {:.1} mm/s: {:.2} um, v/K_v = {:.2} um",
        v * 1e3,
        e * 1e6,
        e_theory * 1e6
    );
    // the issue asks for 5 %; measured 2e-5 (the loop's settling after the ramp)
    assert!(
        (e / e_theory - 1.0).abs() < 1e-3,
        "e = {e} vs v/K_v = {e_theory}"
    );
    let (e_ff, _, _) = cruise_following_error(1.0);
    println!(
        "with velocity feed-forward: {:.4} um ({:.3} % of v/K_v)",
        e_ff * 1e6,
        100.0 * e_ff.abs() / e_theory
    );
    assert!(e_ff.abs() < 0.1 * e_theory, "e_ff = {e_ff}");
}

#[test]
fn trapezoidal_move_reaches_the_target_within_feed_and_accel() {
    for (x_target, move_start) in [(0.30, 0.0), (0.2495, 0.2), (0.10, 0.0)] {
        let mut s = started(|s| {
            set(s, FA::x_target, x_target);
            set(s, FA::move_start, move_start);
        });
        let (x0, feed, accel) = (
            get(&mut s, FA::x0),
            get(&mut s, FA::feed_rate),
            get(&mut s, FA::accel),
        );
        let d = (x_target - x0).abs();
        let v_peak_expected = feed.min((d * accel).sqrt());
        let t_end = move_start + d / v_peak_expected + v_peak_expected / accel;
        let h = 1e-3;
        let mut events = Vec::new();
        let (mut v_prev, mut v_max, mut dv_max) = (0.0, 0.0f64, 0.0f64);
        while s.time() < t_end + 0.5 {
            let t = s.time();
            if t < move_start - 1e-9 {
                assert_eq!(get(&mut s, FA::x_ref), x0, "moved before move_start");
            }
            step_ideal_valve(&mut s, h, &mut events);
            let v = get(&mut s, FA::v_ref);
            assert!(
                v * (x_target - x0) >= 0.0,
                "v_ref {v} against the move direction"
            );
            v_max = v_max.max(v.abs());
            dv_max = dv_max.max((v - v_prev).abs() / h);
            v_prev = v;
        }
        let x_ref = get(&mut s, FA::x_ref);
        let x = get(&mut s, FA::x_table);
        println!(
            "move {x0} -> {x_target} m: x_ref end {x_ref}, x {x}, peak v_ref {:.4} mm/s, max |dv_ref/dt| {dv_max:.4} m/s2",
            v_max * 1e3
        );
        assert_eq!(x_ref, x_target);
        // sampled every h: the triangle's tip may fall between two samples
        assert!(
            v_max <= v_peak_expected * (1.0 + 1e-12) && v_peak_expected - v_max <= accel * h,
            "peak {v_max} vs {v_peak_expected}"
        );
        if d >= feed * feed / accel {
            assert!((v_max / feed - 1.0).abs() < 1e-9, "peak {v_max} vs feed");
        }
        assert!(dv_max <= 1.01 * accel, "|dv/dt| = {dv_max}");
        // the table itself arrives (the loop settles in ~10/K_v)
        assert!((x - x_target).abs() < 2e-6, "table at {x}");
        assert_eq!(get(&mut s, FA::v_ref), 0.0);
        assert!(events.is_empty(), "{events:?}");
    }
}

#[test]
fn end_stop_holds_the_table_inside_the_stroke() {
    let mut s = started(|s| s.set_boolean(&[FA::use_profile as u32], &[false]).unwrap());
    let (l, m, k) = (
        get(&mut s, FA::stroke),
        get(&mut s, FA::M),
        get(&mut s, FA::stop_stiffness),
    );
    let p_s = 2.0 * get(&mut s, FA::p_init);
    // command past the B-end: the loop saturates and drives the table into the stop
    set(&mut s, FA::x_cmd, l + 0.02);
    let h = 1e-3;
    let mut events = Vec::new();
    let (mut x_max, mut v_impact) = (0.0f64, 0.0f64);
    while s.time() < 2.5 {
        step_supply_limited_valve(&mut s, h, p_s, &mut events);
        let x = get(&mut s, FA::x_table);
        if x < l {
            v_impact = get(&mut s, FA::v_table);
        }
        x_max = x_max.max(x);
        for v in [FA::x_table, FA::v_table, FA::p_A, FA::p_B, FA::i_cmd] {
            assert!(get(&mut s, v).is_finite(), "{v:?} not finite");
        }
    }
    assert!(has_event(&events, "table at the B-end stop"), "{events:?}");
    // energy bound: ½kδ² ≤ ½Mv² + F_hydraulic·δ, F_hydraulic ≤ p_S·A
    let f_h = p_s * get(&mut s, FA::A_A);
    let bound = f_h / k + ((f_h / k).powi(2) + m * v_impact * v_impact / k).sqrt();
    println!(
        "impact at {:.1} mm/s: max penetration {:.2} um (bound {:.2} um), resting force {:.0} N",
        v_impact * 1e3,
        (x_max - l) * 1e6,
        bound * 1e6,
        get(&mut s, FA::F_stop)
    );
    assert!(x_max > l && x_max - l <= bound, "x_max = {x_max}");
    assert!(x_max - l < 100e-6, "penetration {} m", x_max - l);
    // resting on the stop: the stop carries the hydraulic force
    let rest = get(&mut s, FA::x_table);
    assert!((l..l + 20e-6).contains(&rest), "resting at {rest}");
    assert!(get(&mut s, FA::F_stop) < -0.5 * f_h);
    // back inside: the table leaves the stop
    set(&mut s, FA::x_cmd, 0.4);
    while s.time() < 3.5 {
        step_supply_limited_valve(&mut s, h, p_s, &mut events);
    }
    assert!(
        has_event(&events, "table left the B-end stop"),
        "{events:?}"
    );
    assert!((get(&mut s, FA::x_table) - 0.4).abs() < 1e-5);
    assert_eq!(get(&mut s, FA::F_stop), 0.0);
}

#[test]
fn draining_a_blocked_cylinder_cavitates_at_absolute_vacuum() {
    let mut s = started(|s| {
        set(s, FA::K_v, 0.0);
        s.set_boolean(&[FA::use_profile as u32], &[false]).unwrap();
    });
    // chamber A blocked, oil drawn out of B: both chambers fall to vacuum
    s.set_real(&[FA::Q_A as u32, FA::Q_B as u32], &[0.0, -2e-5])
        .unwrap();
    let mut events = Vec::new();
    let mut p_min = f64::INFINITY;
    while s.time() < 1.0 {
        step(&mut s, 1e-3, &mut events);
        for v in [FA::p_A, FA::p_B] {
            let p = get(&mut s, v);
            assert!(p.is_finite() && p >= -P_ATM, "{v:?} = {p}");
            p_min = p_min.min(p);
        }
        assert!(get(&mut s, FA::x_table).is_finite());
    }
    assert!(has_event(&events, "absolute vacuum"), "{events:?}");
    assert_eq!(p_min, -P_ATM);
    // refill B: the pressures recover
    s.set_real(&[FA::Q_B as u32], &[2e-5]).unwrap();
    while s.time() < 3.0 {
        step(&mut s, 1e-3, &mut events);
    }
    assert!(has_event(&events, "cavitation ended"), "{events:?}");
}

#[test]
fn large_error_saturates_the_current_at_full_scale() {
    let mut s = started(|s| s.set_boolean(&[FA::use_profile as u32], &[false]).unwrap());
    let i_max = 20.0 * MA;
    assert_eq!(get(&mut s, FA::i_max), i_max);
    let h = 1e-3;
    let mut events = Vec::new();
    for (target, sign) in [(0.35, 1.0), (0.15, -1.0)] {
        set(&mut s, FA::x_cmd, target);
        assert_eq!(get(&mut s, FA::i_cmd), sign * i_max);
        let mut n_sat = 0;
        let t_end = s.time() + 2.0;
        while s.time() < t_end {
            step_ideal_valve(&mut s, h, &mut events);
            let i = get(&mut s, FA::i_cmd);
            assert!(i.abs() <= i_max, "i_cmd = {i}");
            if i == sign * i_max {
                n_sat += 1;
            }
        }
        // saturated the table runs at K_q·i_max = 10 L/min over 10 cm² ≈ 167 mm/s: ~0.6 s for 0.1 m
        assert!(n_sat > 400, "saturated for {n_sat} steps");
        assert!((get(&mut s, FA::x_table) - target).abs() < 1e-6);
    }
    assert!(has_event(&events, "saturated at +20.0 mA"), "{events:?}");
    assert!(has_event(&events, "saturated at -20.0 mA"), "{events:?}");
    assert!(has_event(&events, "back within"), "{events:?}");
}

#[test]
fn cutting_force_compliance_and_damping_match_the_leakage_theory() {
    // at rest in the closed loop the leakage C_i·F/A must come from the valve,
    // so the table yields e = C_i·F/(A²·K_v); the same leakage damps the oil spring
    let mut s = started(|s| s.set_boolean(&[FA::use_profile as u32], &[false]).unwrap());
    let (a, c_i, k_v) = (
        get(&mut s, FA::A_A),
        get(&mut s, FA::C_i),
        get(&mut s, FA::K_v),
    );
    let f = 1000.0;
    set(&mut s, FA::F_cut, f);
    let mut events = Vec::new();
    while s.time() < 1.5 {
        step_ideal_valve(&mut s, 1e-3, &mut events);
    }
    let e = get(&mut s, FA::following_error);
    let e_theory = c_i * f / (a * a * k_v);
    println!(
        "compliance under {f} N: e = {:.2} um, C_i F/(A^2 K_v) = {:.2} um",
        e * 1e6,
        e_theory * 1e6
    );
    assert!((e / e_theory - 1.0).abs() < 0.02, "e = {e}");
    let (beta, m, l) = (
        get(&mut s, FA::bulk_modulus),
        get(&mut s, FA::M),
        get(&mut s, FA::stroke),
    );
    let v_t = get(&mut s, FA::V_A0) + get(&mut s, FA::V_B0) + a * l;
    let b = get(&mut s, FA::eta) * get(&mut s, FA::A_film) / get(&mut s, FA::h_film);
    let zeta = c_i / a * (beta * m / v_t).sqrt() + b / (4.0 * a) * (v_t / (beta * m)).sqrt();
    let zeta_model = get(&mut s, FA::lin_zeta_h);
    assert!(
        (zeta_model / zeta - 1.0).abs() < 0.02,
        "zeta {zeta_model} vs {zeta}"
    );
    assert!(events.is_empty(), "{events:?}");
}

#[test]
fn guide_load_sign_convention_and_fmu_state() {
    let mut s = started(|s| {
        set(s, FA::F_normal_extra, 500.0);
        set(s, FA::cut_normal_ratio, 0.4);
    });
    set(&mut s, FA::F_cut, 1000.0);
    let m = get(&mut s, FA::M);
    assert!((get(&mut s, FA::F_normal) - (m * G0 + 500.0 + 400.0)).abs() < 1e-9);
    // a state snapshot replays bit for bit
    let mut events = Vec::new();
    for _ in 0..50 {
        step_ideal_valve(&mut s, 1e-3, &mut events);
    }
    let bytes = Sim::serialize_state(&s.get_state().unwrap()).unwrap();
    let run = |s: &mut Sim| {
        let mut ev = Vec::new();
        for _ in 0..100 {
            step_ideal_valve(s, 1e-3, &mut ev);
        }
        (get(s, FA::x_table), get(s, FA::p_A), get(s, FA::i_cmd))
    };
    let a = run(&mut s);
    let restored = Sim::deserialize_state(&bytes).unwrap();
    s.set_state(&restored).unwrap();
    assert_eq!(run(&mut s), a);
    // invalid parameters are rejected at initialisation, naming the variable
    let mut bad = Sim::new();
    set(&mut bad, FA::x0, 0.6);
    bad.setup_experiment(None, 0.0, None).unwrap();
    bad.enter_initialization_mode().unwrap();
    let err = bad.exit_initialization_mode().unwrap_err();
    assert!(err.message.contains("x0"), "{}", err.message);
}

/// The built-in cut (F_cut_step from t_cut_step) equals the same force set on
/// the input at that instant, and a switch inside a communication step is
/// integrated exactly: a 10 ms step across t_cut gives what 1 ms steps give.
#[test]
fn built_in_cut_switches_exactly_at_its_time() {
    #[derive(PartialEq, Clone, Copy)]
    enum Cut {
        Off,
        Input,
        BuiltIn,
    }
    let (f, t_cut) = (500.0, 0.0505);
    let run = |h: f64, cut: Cut| {
        let mut s = started(|s| {
            set(s, FA::K_v, 0.0);
            if cut == Cut::BuiltIn {
                set(s, FA::F_cut_step, f);
                set(s, FA::t_cut_step, t_cut);
            }
        });
        let mut ev = Vec::new();
        for k in 0..(0.2 / h).round() as usize {
            let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
            if cut == Cut::Input && t0 < t_cut && t_cut < t1 {
                // the input variant splits the step at t_cut and sets the force there
                step(&mut s, t_cut - t0, &mut ev);
                set(&mut s, FA::F_cut, f);
                step(&mut s, t1 - t_cut, &mut ev);
            } else {
                let dt = t1 - s.time();
                step(&mut s, dt, &mut ev);
            }
        }
        (
            get(&mut s, FA::x_table),
            get(&mut s, FA::F_normal),
            get(&mut s, FA::F_cut_total),
        )
    };
    let (x_off, fn_off, f_off) = run(1e-3, Cut::Off);
    let (x_in, fn_in, f_in) = run(1e-3, Cut::Input);
    assert_eq!((f_off, f_in), (0.0, f));
    // the cut pushes the blocked (K_v = 0) table back on the oil spring
    let moved = x_off - x_in;
    assert!(
        moved > 1e-7,
        "the cut must push the table towards -x: {moved}"
    );
    for h in [1e-3, 10e-3] {
        let (x, fnorm, f_total) = run(h, Cut::BuiltIn);
        assert_eq!(f_total, f, "F_cut_total reports the built-in cut");
        assert!(
            (x - x_in).abs() < 1e-3 * moved,
            "h = {h}: built-in cut x = {x} vs input cut {x_in} (moved {moved})"
        );
        assert!((fnorm - fn_in).abs() < 1e-9, "F_normal {fnorm} vs {fn_in}");
    }
    // the guide sees the cut's vertical share
    let ratio = get(&mut started(|_| {}), FA::cut_normal_ratio);
    assert!((fn_in - fn_off - ratio * f).abs() < 1e-9);
}
