//! The dither-averaged valve (`dither_model = "averaged"`) against the
//! resolved one: the one-period moving average of the resolved run against
//! the averaged run (the same moving average applied to both), for a step,
//! a slow ramp through null, and sines (docs/dither_averaging.md).

mod common;
use common::{get, set};
use hydroservo::models::servo_valve::{ServoValve, V};
use hydroservo::simulation::Simulation;
use hydroservo::units::{L_PER_MIN, MA};

type Sim = Simulation<ServoValve>;

const F_DITHER: f64 = 100.0;
const DITHER: f64 = 3.0 * MA;
/// Samples per dither period at the communication step H.
const PER_PERIOD: usize = 20;
const H: f64 = 1.0 / (F_DITHER * PER_PERIOD as f64);

fn valve(averaged: bool, i0: f64) -> Sim {
    common::started(|s: &mut Sim| {
        if averaged {
            s.set_string(&[V::dither_model as u32], &["averaged".to_string()])
                .unwrap();
        }
        s.set_real(&[V::i_diff as u32], &[i0]).unwrap();
        set(s, V::dither_amplitude, DITHER);
        set(s, V::dither_frequency, F_DITHER);
    })
}

/// `outs` sampled every H for the current `i(t)` over `dur`.
fn run(s: &mut Sim, dur: f64, i: &dyn Fn(f64) -> f64, outs: &[V]) -> Vec<Vec<f64>> {
    let n = (dur / H).round() as usize;
    let mut rows = vec![Vec::with_capacity(n); outs.len()];
    for k in 0..n {
        let t = k as f64 * H;
        set(s, V::i_diff, i(t + 0.5 * H));
        s.do_step(t, H).unwrap();
        for (row, &v) in rows.iter_mut().zip(outs) {
            row.push(get(s, v));
        }
    }
    rows
}

/// The moving average over one dither period (the first period dropped).
fn period_mean(x: &[f64]) -> Vec<f64> {
    x.windows(PER_PERIOD)
        .map(|w| w.iter().sum::<f64>() / PER_PERIOD as f64)
        .collect()
}

/// Lead-in before the compared stretch: the dither's start-up (the spool
/// takes a few periods to settle into its oscillation) [samples].
const LEAD: usize = 5 * PER_PERIOD;

/// max |a − b| of the period means of two runs after the lead-in.
fn max_gap(resolved: &[f64], averaged: &[f64]) -> f64 {
    period_mean(resolved)
        .iter()
        .zip(period_mean(averaged))
        .skip(LEAD)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
}

/// Period-mean gaps of y_spool and Q_A between the two models for the
/// current `i(t)` (after the lead-in), as fractions of the resolved range.
fn gaps(i0: f64, dur: f64, i: &dyn Fn(f64) -> f64) -> (f64, f64) {
    let outs = [V::y_spool, V::Q_A];
    let r = run(&mut valve(false, i0), dur, i, &outs);
    let a = run(&mut valve(true, i0), dur, i, &outs);
    let range = |x: &[f64]| period_mean(x).iter().fold(0.0f64, |m, y| m.max(y.abs()));
    let (gy, gq) = (max_gap(&r[0], &a[0]), max_gap(&r[1], &a[1]));
    let (ry, rq) = (range(&r[0]), range(&r[1]));
    eprintln!(
        "y gap {:.3} um of {:.2} um, Q gap {:.4} of {:.3} L/min",
        gy * 1e6,
        ry * 1e6,
        gq / L_PER_MIN,
        rq / L_PER_MIN
    );
    (gy / ry, gq / rq)
}

const LEAD_S: f64 = LEAD as f64 * H;

#[test]
fn a_10_ma_step_follows_the_resolved_period_mean() {
    // measured 4.3 % at the fastest part of the rise (the spool sliding
    // faster than its dither velocity, where the averaged friction is the
    // kinetic level while the resolved spool still dwells), 0.1 % settled
    let (gy, gq) = gaps(0.0, LEAD_S + 0.1, &|t| {
        if t < LEAD_S {
            0.0
        } else {
            10.0 * MA
        }
    });
    assert!(gy < 0.06 && gq < 0.06, "{gy} {gq}");
}

#[test]
fn a_slow_ramp_through_null_has_no_dead_band_in_either_model() {
    // −4 → +4 mA in 2 s: the ±2 mA dead band of the undithered valve is
    // where a wrong friction average would show; measured 0.14 %
    let (gy, gq) = gaps(-4.0 * MA, LEAD_S + 2.0, &|t| {
        (-4.0 + 4.0 * (t - LEAD_S).max(0.0)) * MA
    });
    assert!(gy < 0.005 && gq < 0.005, "{gy} {gq}");
}

#[test]
fn sines_of_1_5_and_20_hz_follow_the_resolved_period_mean() {
    // 5 mA sines, measured 0.22 %, 0.86 %, 1.99 %: the averaging's error
    // grows as the signal nears the dither frequency
    for (f, tol) in [(1.0f64, 0.005), (5.0, 0.015), (20.0, 0.03)] {
        let (gy, gq) = gaps(0.0, LEAD_S + (3.0 / f).max(0.5), &|t| {
            5.0 * MA * (2.0 * std::f64::consts::PI * f * (t - LEAD_S).max(0.0)).sin()
        });
        assert!(gy < tol && gq < tol, "{f} Hz: {gy} {gq}");
    }
}

#[test]
fn the_ripple_in_the_flows_is_the_resolved_spools_and_the_describing_function_overestimates_it_at_small_dither(
) {
    // the spool's 100 Hz amplitude in the resolved model (first harmonic,
    // 0.1 ms steps, after 50 ms) against the averaged model's: its ripple
    // (what the flows see, from the resolved model's own periodic motion at
    // null, integrated at other steps and tolerance) measured within 0.2 %;
    // the describing function of a sliding spool (its velocity amplitude,
    // which the friction average keeps, over ω) +24 % at 3 mA (the
    // resolved spool dwells at each reversal, which it ignores), +5 % at
    // 5 mA, +0.4 % at 10 mA
    use hydroservo::models::servo_valve::dither::DitherAverage;
    use hydroservo::models::servo_valve::params::ValveParams;
    use hydroservo::models::servo_valve::Inputs;
    use hydroservo::variables::Store;
    let (mut ripple, mut df) = (vec![], vec![]);
    for amp in [3.0, 5.0, 10.0] {
        let mut s = common::started(|s: &mut Sim| set(s, V::dither_amplitude, amp * MA));
        let h = 1e-4;
        let (mut a, mut b) = (0.0, 0.0);
        for k in 0..1000 {
            s.do_step(k as f64 * h, h).unwrap();
            if k >= 500 {
                let th = 2.0 * std::f64::consts::PI * F_DITHER * (k + 1) as f64 * h;
                let y = get(&mut s, V::y_spool);
                a += y * th.sin() / 250.0;
                b += y * th.cos() / 250.0;
            }
        }
        let resolved = (a * a + b * b).sqrt();
        let mut store = Store::new(hydroservo::models::servo_valve::VARIABLES);
        store.set_real(V::dither_amplitude as u32, amp * MA);
        let avg = DitherAverage::new(
            &ValveParams::from_store(&store),
            &Inputs::from_store(&store),
        );
        ripple.push(avg.y_amplitude / resolved - 1.0);
        df.push(avg.v_amplitude / (2.0 * std::f64::consts::PI * F_DITHER) / resolved - 1.0);
    }
    eprintln!("ripple {ripple:?}, describing function {df:?}");
    assert!(ripple.iter().all(|e| e.abs() < 0.01), "{ripple:?}");
    assert!(df[0] > 0.15 && df[0] < 0.35, "{df:?}");
    assert!(df[1].abs() < 0.1 && df[2].abs() < 0.02, "{df:?}");
    assert!(df[2].abs() < df[1].abs() && df[1].abs() < df[0].abs());
}

/// The averaged valve's operating points made during `events` (its
/// `logEvents` message).
fn operating_points(events: &[hydroservo::model::Event]) -> usize {
    events
        .iter()
        .filter(|e| e.message.contains("operating point made"))
        .count()
}

/// `outs` every H for the current `i(t)` and supply `ps(t)` from `t0`
/// over `dur`, and the operating points the averaged model made.
fn run_supplied(
    s: &mut Sim,
    t0: f64,
    dur: f64,
    i: &dyn Fn(f64) -> f64,
    ps: &dyn Fn(f64) -> f64,
    outs: &[V],
) -> (Vec<Vec<f64>>, usize) {
    let n = (dur / H).round() as usize;
    let mut rows = vec![Vec::with_capacity(n); outs.len()];
    let mut made = 0;
    for k in 0..n {
        let t = t0 + k as f64 * H;
        set(s, V::i_diff, i(t + 0.5 * H));
        set(s, V::p_S, ps(t + 0.5 * H));
        made += operating_points(&s.do_step(t, H).unwrap());
        for (row, &v) in rows.iter_mut().zip(outs) {
            row.push(get(s, v));
        }
    }
    (rows, made)
}

const PS: f64 = 70.0 * hydroservo::units::KGF_PER_CM2;

#[test]
fn a_supply_that_moves_every_step_follows_the_resolved_valve_from_a_few_operating_points() {
    // a pump-fed supply: 70 kgf/cm2 +-5 % at 2 Hz under a 5 mA current at
    // 1 Hz. The averaged model makes its operating point again only where
    // the supply has moved 0.5 % of p_S - p_T from the last one (measured
    // 78 points in the 1.05 s, against 2 100 steps), the friction's scale
    // following p_S exactly, and its period means follow the resolved
    // valve's as at a constant supply (measured 0.22 % of the range)
    let ps = |t: f64| PS * (1.0 + 0.05 * (4.0 * std::f64::consts::PI * t).sin());
    let i = |t: f64| 5.0 * MA * (2.0 * std::f64::consts::PI * (t - LEAD_S).max(0.0)).sin();
    let outs = [V::y_spool, V::Q_A];
    let (r, _) = run_supplied(&mut valve(false, 0.0), 0.0, LEAD_S + 1.0, &i, &ps, &outs);
    let (a, made) = run_supplied(&mut valve(true, 0.0), 0.0, LEAD_S + 1.0, &i, &ps, &outs);
    let range = period_mean(&r[0])
        .iter()
        .fold(0.0f64, |m, y| m.max(y.abs()));
    let gap = max_gap(&r[0], &a[0]) / range;
    eprintln!(
        "{made} operating points, y gap {:.3} % of the range",
        gap * 100.0
    );
    // the supply travels 4 * 5 % * 2 Hz * 1.05 s = 42 %: 84 points at one
    // every 0.5 %
    assert!((20..=200).contains(&made), "{made} operating points");
    assert!(gap < 0.005, "{gap}");
}

#[test]
fn a_supply_that_wobbles_by_round_off_keeps_its_operating_point_and_a_state_restores_it() {
    // an input table interpolated by the host moves p_S by an ulp now and
    // then: that is not a new operating point (before, each such wobble
    // made it again: fmpy's simulate_fmu of the 1 s step, 62 ms instead of
    // 166-178 ms). A state saved after the supply has moved restores the
    // operating point it had, so the restored run is the same bit for bit
    let wobble = |t: f64| {
        PS * if ((t / H) as usize).is_multiple_of(2) {
            1.0
        } else {
            1.0 + 1e-15
        }
    };
    let mut s = valve(true, 0.0);
    let i = |_t: f64| 2.0 * MA;
    let (_, made) = run_supplied(&mut s, 0.0, 0.2, &i, &wobble, &[V::y_spool]);
    assert_eq!(made, 1, "round-off in p_S made new operating points");
    // now a real move, 2 %: a new operating point, kept in the state
    let moved = |_t: f64| PS * 1.02;
    let (_, made) = run_supplied(&mut s, 0.2, 0.05, &i, &moved, &[V::y_spool]);
    assert_eq!(made, 1);
    let saved = Sim::serialize_state(&s.get_state().unwrap()).unwrap();
    let t0 = 0.25;
    let cont = |s: &mut Sim| {
        let mut ys = vec![];
        for k in 0..200 {
            let t = t0 + k as f64 * H;
            // back within 0.5 % of the point it was made at: kept
            set(s, V::p_S, PS * 1.017);
            s.do_step(t, H).unwrap();
            ys.push(get(s, V::Q_A));
        }
        ys
    };
    let first = cont(&mut s);
    s.set_state(&Sim::deserialize_state(&saved).unwrap())
        .unwrap();
    assert_eq!(cont(&mut s), first);
}
