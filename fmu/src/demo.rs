//! The main-job demo: a 0 → 10 mA current step at t = 0.1 s on the
//! ServoValve at 70 kgf/cm², no load, 1 ms communication steps.

use hydroservo::model::Model;
use hydroservo::models::servo_valve::{ServoValve, V};
use hydroservo::simulation::Simulation;
use hydroservo::units::{L_PER_MIN, UM};

/// Run the step and print a short summary.
pub fn step_response_summary() -> Result<(), String> {
    let e = |c: hydroservo::simulation::CallError| c.message;
    let mut s = Simulation::<ServoValve>::new();
    s.setup_experiment(None, 0.0, Some(1.0)).map_err(e)?;
    s.enter_initialization_mode().map_err(e)?;
    s.exit_initialization_mode().map_err(e)?;
    let h = 1e-3;
    let (mut t, mut rows) = (0.0, Vec::new());
    let wall = std::time::Instant::now();
    for k in 0..1000 {
        if k == 100 {
            s.set_real(&[V::i_diff as u32], &[10e-3]).map_err(e)?;
        }
        s.do_step(t, h).map_err(e)?;
        t = (k + 1) as f64 * h;
        let r = s
            .get_real(&[V::x_flapper as u32, V::y_spool as u32, V::Q_A as u32])
            .map_err(e)?;
        rows.push((t, r[0], r[1], r[2]));
    }
    let wall = wall.elapsed();
    let last = rows.last().copied().unwrap_or_default();
    let q_end = last.3;
    let t63 = rows
        .iter()
        .find(|r| r.0 > 0.1 && r.3 >= 0.632 * q_end)
        .map(|r| (r.0 - 0.1) * 1e3);
    let peak = rows.iter().map(|r| r.3).fold(f64::MIN, f64::max);
    let stats = s.model().map(|m| m.solver_stats()).unwrap_or_default();
    println!("ServoValve step response: i_diff 0 -> 10 mA at t = 0.1 s, p_S = 70 kgf/cm2, no load");
    println!("  flapper x       {:8.3} um", last.1 / UM);
    println!("  spool y         {:8.3} um", last.2 / UM);
    println!("  no-load flow Q_A{:8.3} L/min", q_end / L_PER_MIN);
    match t63 {
        Some(t) => println!("  63 % flow after {t:8.1} ms"),
        None => println!("  63 % flow not reached"),
    }
    println!(
        "  overshoot       {:8.2} %",
        (peak / q_end - 1.0).max(0.0) * 100.0
    );
    println!(
        "  solver          {} steps ({} rejected), {} RHS evaluations, wall {:.2} ms ({:.0}x real time)",
        stats.accepted,
        stats.rejected,
        stats.rhs_evals,
        wall.as_secs_f64() * 1e3,
        1.0 / wall.as_secs_f64()
    );
    Ok(())
}

/// Closed-loop HydrostaticGuide: +10 % load at 0.1 s, against the same pad
/// with the spool held (open loop); prints the film changes and their ratio.
pub fn guide_load_step_summary() -> Result<(), String> {
    use hydroservo::models::hydrostatic_guide::{HydrostaticGuide, G};
    use hydroservo::units::KGF;
    let e = |c: hydroservo::simulation::CallError| c.message;
    let mut dh = [0.0; 2];
    let mut film0 = 0.0;
    let mut wall_closed = 0.0;
    for (k, closed) in [true, false].into_iter().enumerate() {
        let mut s = Simulation::<HydrostaticGuide>::new();
        s.set_boolean(&[G::closed_loop as u32], &[closed])
            .map_err(e)?;
        s.setup_experiment(None, 0.0, Some(2.0)).map_err(e)?;
        s.enter_initialization_mode().map_err(e)?;
        s.exit_initialization_mode().map_err(e)?;
        let h0 = s.get_real(&[G::H_film as u32]).map_err(e)?[0];
        film0 = h0;
        let wall = std::time::Instant::now();
        for n in 0..2000 {
            if n == 100 {
                s.set_real(&[G::F_ext as u32], &[4.31 * KGF]).map_err(e)?;
            }
            s.do_step(n as f64 * 1e-3, 1e-3).map_err(e)?;
        }
        if closed {
            wall_closed = wall.elapsed().as_secs_f64();
        }
        dh[k] = s.get_real(&[G::H_film as u32]).map_err(e)?[0] - h0;
    }
    println!(
        "HydrostaticGuide: +10 % load (4.31 kgf) at t = 0.1 s, film H0 = {:.1} um",
        film0 / UM
    );
    println!("  closed loop dH   {:8.3} um", dh[0] / UM);
    println!("  spool held dH    {:8.3} um", dh[1] / UM);
    let theory = hydroservo::models::hydrostatic_guide::params::GuideParams::from_store(
        &hydroservo::variables::Store::new(hydroservo::models::hydrostatic_guide::VARIABLES),
    )
    .map(|p| {
        use hydroservo::models::hydrostatic_guide::coefficients::{coefficients, OperatingPoint};
        let c = coefficients(&p, &OperatingPoint::model(&p));
        1.0 + c.k1 / c.c
    })?;
    println!(
        "  stiffening       {:8.1}x (linear theory 1 + K1/C = {theory:.1})",
        dh[1] / dh[0]
    );
    println!(
        "  wall {:.2} ms for 2 s ({:.0}x real time)",
        wall_closed * 1e3,
        2.0 / wall_closed
    );
    Ok(())
}
