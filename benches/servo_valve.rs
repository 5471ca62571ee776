//! Native doStep loop of the ServoValve: a 1 s step response (0 → 10 mA at
//! t = 0.1 s), 1 ms communication steps, rel_tol = 1e-6.
//! Target (issue 2): ≤ 10 ms wall per simulated second (≥ 100× real time).

use criterion::{criterion_group, criterion_main, Criterion};
use hydroservo::model::Model;
use hydroservo::models::servo_valve::{ServoValve, V};
use hydroservo::simulation::Simulation;
use hydroservo::solver::SolverStats;
use std::hint::black_box;
use std::time::Instant;

fn step_response(
    compressible: bool,
    dither: f64,
    averaged: bool,
    rel_tol: f64,
) -> (Vec<f64>, SolverStats) {
    step_response_with(compressible, dither, averaged, rel_tol, &[])
}

/// The step response with further parameters set first.
fn step_response_with(
    compressible: bool,
    dither: f64,
    averaged: bool,
    rel_tol: f64,
    params: &[(V, f64)],
) -> (Vec<f64>, SolverStats) {
    let mut s = Simulation::<ServoValve>::new();
    for (v, x) in params {
        let _ = s.set_real(&[*v as u32], &[*x]);
    }
    let _ = s.set_boolean(&[V::compressible as u32], &[compressible]);
    if averaged {
        let _ = s.set_string(&[V::dither_model as u32], &["averaged".to_string()]);
    }
    let _ = s.set_real(
        &[V::rel_tol as u32, V::dither_amplitude as u32],
        &[rel_tol, dither],
    );
    let _ = s.setup_experiment(None, 0.0, Some(1.0));
    let _ = s.enter_initialization_mode();
    let _ = s.exit_initialization_mode();
    let mut ys = Vec::with_capacity(1000);
    for k in 0..1000 {
        if k == 100 {
            let _ = s.set_real(&[V::i_diff as u32], &[10e-3]);
        }
        let _ = s.do_step(k as f64 * 1e-3, 1e-3);
        ys.push(
            s.get_real(&[V::y_spool as u32])
                .map(|v| v[0])
                .unwrap_or(f64::NAN),
        );
    }
    let stats = s.model().map(|m| m.solver_stats()).unwrap_or_default();
    (ys, stats)
}

fn report() {
    for (name, comp, dither, averaged) in [
        ("incompressible", false, 0.0, false),
        ("compressible", true, 0.0, false),
        ("incompressible + 3 mA dither", false, 3e-3, false),
        ("incompressible + 3 mA dither, averaged", false, 3e-3, true),
    ] {
        let t = Instant::now();
        let n = 5;
        let mut last = None;
        for _ in 0..n {
            last = Some(step_response(comp, dither, averaged, 1e-6));
        }
        let wall = t.elapsed().as_secs_f64() / n as f64;
        let (ys, st) = last.unwrap_or_default();
        let (yr, _) = step_response(comp, dither, averaged, 1e-10);
        let err = ys
            .iter()
            .zip(&yr)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        println!(
            "ServoValve {name}: {:.2} ms per simulated second ({:.0}x real time), {} RHS evaluations/s, {} steps ({} rejected), max |y - y_ref(1e-10)| = {:.2e} m ({:.1e} of full scale)",
            wall * 1e3,
            1.0 / wall,
            st.rhs_evals,
            st.accepted,
            st.rejected,
            err,
            err / 150e-6
        );
    }
}

/// A configuration: its name, rel_tol and the parameters it sets.
type Row = (&'static str, f64, &'static [(V, f64)]);

/// Where the dithered valve's steps go: the same 3 mA / 100 Hz case with
/// one physical effect taken out at a time (README, "Where the dithered
/// valve's steps go").
fn steps_table() {
    let rows: [Row; 8] = [
        (
            "default: stick/slip friction and iron hysteresis",
            1e-6,
            &[],
        ),
        (
            "no spool friction (lock_friction = 0)",
            1e-6,
            &[(V::lock_friction, 0.0)],
        ),
        (
            "no iron hysteresis (i_coercive = 0)",
            1e-6,
            &[(V::i_coercive, 0.0)],
        ),
        (
            "neither: the smooth flapper/spool dynamics alone",
            1e-6,
            &[(V::lock_friction, 0.0), (V::i_coercive, 0.0)],
        ),
        ("default at rel_tol 1e-5", 1e-5, &[]),
        (
            "Coulomb friction only: no Stribeck drop (kinetic_ratio = 0.999)",
            1e-6,
            &[(V::kinetic_ratio, 0.999)],
        ),
        (
            "Stribeck velocity 20 mm/s (v_stribeck)",
            1e-6,
            &[(V::v_stribeck, 20e-3)],
        ),
        ("Stribeck velocity 1 mm/s", 1e-6, &[(V::v_stribeck, 1e-3)]),
    ];
    println!(
        "| configuration (3 mA / 100 Hz dither) | steps | rejected | RHS evaluations | wall ms |"
    );
    println!("|---|---|---|---|---|");
    for (name, rel_tol, params) in rows {
        let t = Instant::now();
        let (_, st) = step_response_with(false, 3e-3, false, rel_tol, params);
        let wall = t.elapsed().as_secs_f64();
        println!(
            "| {name} | {} | {} | {} | {:.1} |",
            st.accepted,
            st.rejected,
            st.rhs_evals,
            wall * 1e3
        );
    }
}

fn bench(c: &mut Criterion) {
    report();
    steps_table();
    let mut g = c.benchmark_group("servo_valve_1s_step_1ms");
    g.sample_size(20);
    g.bench_function("incompressible", |b| {
        b.iter(|| black_box(step_response(false, 0.0, false, 1e-6)))
    });
    g.bench_function("compressible", |b| {
        b.iter(|| black_box(step_response(true, 0.0, false, 1e-6)))
    });
    g.bench_function("dither_averaged", |b| {
        b.iter(|| black_box(step_response(false, 3e-3, true, 1e-6)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
