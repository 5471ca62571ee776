use hydroservo::model::Model;
use hydroservo::models::servo_valve::{ServoValve, V};
use hydroservo::simulation::Simulation;

fn run(i_ma: f64, t_end: f64, h: f64, dither: f64, comp: bool) -> Vec<(f64, f64, f64, f64)> {
    let mut s = Simulation::<ServoValve>::new();
    s.set_boolean(&[V::compressible as u32], &[comp]).unwrap();
    s.set_real(&[V::dither_amplitude as u32], &[dither * 1e-3])
        .unwrap();
    s.setup_experiment(None, 0.0, None).unwrap();
    s.enter_initialization_mode().unwrap();
    s.exit_initialization_mode().unwrap();
    let mut out = vec![];
    let mut t = 0.0;
    let n = (t_end / h).round() as usize;
    for k in 0..n {
        if t >= 0.1 - 1e-12 {
            s.set_real(&[V::i_diff as u32], &[i_ma * 1e-3]).unwrap();
        }
        s.do_step(t, h).unwrap();
        t = (k + 1) as f64 * h;
        let r = s
            .get_real(&[V::x_flapper as u32, V::y_spool as u32, V::Q_A as u32])
            .unwrap();
        out.push((t, r[0], r[1], r[2]));
    }
    let st = s.model().unwrap().solver_stats();
    eprintln!("stats {:?}", st);
    out
}

fn main() {
    let t0 = std::time::Instant::now();
    let o = run(10.0, 1.0, 1e-3, 0.0, false);
    eprintln!("wall {:?}", t0.elapsed());
    for k in [99usize, 100, 101, 102, 103, 105, 110, 120, 150, 999] {
        let (t, x, y, q) = o[k];
        println!(
            "t={t:.3} x={:.3}um y={:.3}um Q={:.4} L/min",
            x * 1e6,
            y * 1e6,
            q * 6e4
        );
    }
    let t0 = std::time::Instant::now();
    let o = run(10.0, 1.0, 1e-3, 0.0, true);
    eprintln!(
        "compressible wall {:?} final y {:.3}",
        t0.elapsed(),
        o[999].2 * 1e6
    );
    for (i, d) in [(1.5, 0.0), (1.5, 3.0), (20.0, 0.0), (20.0, 3.0)] {
        let t0 = std::time::Instant::now();
        let o = run(i, 1.1, 1e-3, d, false);
        let mean: f64 = o[600..].iter().map(|r| r.3).sum::<f64>() / (o.len() - 600) as f64;
        eprintln!(
            "i={i} dither={d}: mean Q {:.4} L/min, y {:.2} um wall {:?}",
            mean * 6e4,
            o[o.len() - 1].2 * 1e6,
            t0.elapsed()
        );
    }
}
