//! The dither-averaged valve steps past communication points while its
//! inputs are held (docs/performance.md, "Steps past the communication
//! points"): the points are read off RODAS4's dense output of the step that
//! covers them. Checked here: as accurate as landing on every point, far
//! fewer steps, an input change inside a long step acts at its point, and a
//! saved FMU state inside one restores the run bit for bit.

mod common;
use common::{get, set};
use hydroservo::model::Model;
use hydroservo::models::servo_valve::{ServoValve, V};
use hydroservo::simulation::Simulation;
use hydroservo::units::MA;

type Sim = Simulation<ServoValve>;

const H: f64 = 1e-3;
const N: usize = 1000;
/// Full scale of the spool stroke [m] (the benches' error measure).
const FULL_SCALE: f64 = 150e-6;

fn averaged(rel_tol: f64) -> Sim {
    common::started(|s: &mut Sim| {
        s.set_string(&[V::dither_model as u32], &["averaged".to_string()])
            .unwrap();
        set(s, V::rel_tol, rel_tol);
        set(s, V::dither_amplitude, 3.0 * MA);
    })
}

/// y_spool on the 1 ms grid for the current `i(k)` set before step k. With
/// `land`, the current is moved by 1e-18 A every other step (nothing
/// physical: 1e-16 of the 10 mA), so the inputs are never held and every
/// point is landed on, as a host that changes its inputs every step sees.
fn run(s: &mut Sim, from: usize, to: usize, i: &dyn Fn(usize) -> f64, land: bool) -> Vec<f64> {
    (from..to)
        .map(|k| {
            let nudge = if land && k % 2 == 1 { 1e-18 } else { 0.0 };
            set(s, V::i_diff, i(k) + nudge);
            s.do_step(k as f64 * H, H).unwrap();
            get(s, V::y_spool)
        })
        .collect()
}

fn step_10ma(k: usize) -> f64 {
    if k >= 100 {
        10.0 * MA
    } else {
        0.0
    }
}

fn max_gap(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn steps(s: &Sim) -> u64 {
    s.model().map(|m| m.solver_stats().accepted).unwrap_or(0)
}

#[test]
fn held_inputs_are_read_off_longer_steps_as_accurately_as_landing_on_each_point() {
    let reference = run(&mut averaged(1e-10), 0, N, &step_10ma, true);
    let mut ahead = averaged(1e-6);
    let y_ahead = run(&mut ahead, 0, N, &step_10ma, false);
    let mut landed = averaged(1e-6);
    let y_landed = run(&mut landed, 0, N, &step_10ma, true);
    let (e_ahead, e_landed) = (
        max_gap(&y_ahead, &reference) / FULL_SCALE,
        max_gap(&y_landed, &reference) / FULL_SCALE,
    );
    let (n_ahead, n_landed) = (steps(&ahead), steps(&landed));
    eprintln!(
        "error vs 1e-10: stepping past {e_ahead:.2e} ({n_ahead} steps), \
         landing {e_landed:.2e} ({n_landed} steps)"
    );
    // the same accuracy class (rel_tol 1e-6: a few 1e-7 of full scale)
    assert!(e_ahead <= 2e-6, "stepping past the points: {e_ahead:e}");
    assert!(
        e_ahead <= 3.0 * e_landed.max(1e-7),
        "{e_ahead:e} vs {e_landed:e} landing"
    );
    // landing takes at least one step a point; the held stretches (the
    // first 100 ms at rest, the settled spool after the step) take few
    assert!(n_landed >= N as u64, "{n_landed}");
    assert!(
        2 * n_ahead < n_landed,
        "{n_ahead} steps past the points vs {n_landed} landing"
    );
    // and the steady state is the same one
    let (a, l) = (y_ahead[N - 1], y_landed[N - 1]);
    assert!((a - l).abs() <= 1e-6 * FULL_SCALE, "{a:e} vs {l:e}");
}

#[test]
fn an_input_change_inside_a_long_step_acts_at_its_point() {
    // held from 0.1 s: by 0.5 s the valve is settled and its steps are long
    let change = |k: usize| if k >= 500 { 5.0 * MA } else { step_10ma(k) };
    let mut with = averaged(1e-6);
    let y_with = run(&mut with, 0, 700, &change, false);
    let mut without = averaged(1e-6);
    let y_without = run(&mut without, 0, 700, &step_10ma, false);
    // up to the change the runs are the same, bit for bit
    assert_eq!(y_with[..500], y_without[..500]);
    // from it the spool moves towards the 5 mA position at once
    assert!(
        y_with[500] < y_without[500],
        "{} vs {}",
        y_with[500],
        y_without[500]
    );
    // and as accurately as a run landing on every point
    let reference = run(&mut averaged(1e-10), 0, 700, &change, true);
    let e = max_gap(&y_with, &reference) / FULL_SCALE;
    assert!(e <= 2e-6, "{e:e} of full scale");
}

#[test]
fn a_state_saved_inside_a_long_step_restores_the_run_bit_for_bit() {
    let mut s = averaged(1e-6);
    run(&mut s, 0, 400, &step_10ma, false);
    let saved = s.get_state().unwrap();
    let bytes = Sim::serialize_state(&saved).unwrap();
    let first = run(&mut s, 400, 600, &step_10ma, false);
    // restored from the state and from its serialised bytes
    s.set_state(&saved).unwrap();
    assert_eq!(run(&mut s, 400, 600, &step_10ma, false), first);
    s.set_state(&Sim::deserialize_state(&bytes).unwrap())
        .unwrap();
    assert_eq!(run(&mut s, 400, 600, &step_10ma, false), first);
}
