//! Native doStep loop of the HydrostaticGuide: a 2 s closed-loop run with a
//! +10 % load step (4.31 kgf) at t = 0.1 s, 1 ms communication steps,
//! rel_tol = 1e-6. Target (issue 3): ≥ 100× real time.

use criterion::{criterion_group, criterion_main, Criterion};
use hydroservo::model::Model;
use hydroservo::models::hydrostatic_guide::{HydrostaticGuide, G};
use hydroservo::simulation::Simulation;
use hydroservo::solver::SolverStats;
use hydroservo::units::KGF;
use std::hint::black_box;
use std::time::Instant;

fn load_step(compressible: bool, closed_loop: bool) -> (f64, SolverStats) {
    let mut s = Simulation::<HydrostaticGuide>::new();
    let _ = s.set_boolean(
        &[G::compressible as u32, G::closed_loop as u32],
        &[compressible, closed_loop],
    );
    let _ = s.setup_experiment(None, 0.0, Some(2.0));
    let _ = s.enter_initialization_mode();
    let _ = s.exit_initialization_mode();
    let mut h = 0.0;
    for k in 0..2000 {
        if k == 100 {
            let _ = s.set_real(&[G::F_ext as u32], &[4.31 * KGF]);
        }
        let _ = s.do_step(k as f64 * 1e-3, 1e-3);
        h = s
            .get_real(&[G::H_film as u32])
            .map(|v| v[0])
            .unwrap_or(f64::NAN);
    }
    (h, s.model().map(|m| m.solver_stats()).unwrap_or_default())
}

fn report() {
    for (name, comp, closed) in [
        ("closed loop, incompressible", false, true),
        ("closed loop, compressible", true, true),
        ("open loop, incompressible", false, false),
    ] {
        let n = 5;
        let t = Instant::now();
        let mut st = SolverStats::default();
        for _ in 0..n {
            st = load_step(comp, closed).1;
        }
        let wall = t.elapsed().as_secs_f64() / n as f64;
        println!(
            "HydrostaticGuide {name}: {:.2} ms per 2 s ({:.0}x real time), {:.0} RHS evaluations per simulated second, {} steps ({} rejected)",
            wall * 1e3,
            2.0 / wall,
            st.rhs_evals as f64 / 2.0,
            st.accepted,
            st.rejected
        );
    }
}

fn bench(c: &mut Criterion) {
    report();
    let mut g = c.benchmark_group("hydrostatic_guide_2s_load_step_1ms");
    g.sample_size(20);
    g.bench_function("closed_loop", |b| {
        b.iter(|| black_box(load_step(false, true)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
