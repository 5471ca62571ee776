use hydroservo::model::Model;
use hydroservo::models::hydrostatic_guide::{HydrostaticGuide, G};
use hydroservo::simulation::Simulation;
use hydroservo::units::KGF;

fn sim(closed: bool, comp: bool) -> Simulation<HydrostaticGuide> {
    let mut s = Simulation::<HydrostaticGuide>::new();
    s.set_boolean(
        &[G::closed_loop as u32, G::compressible as u32],
        &[closed, comp],
    )
    .unwrap();
    s.setup_experiment(None, 0.0, None).unwrap();
    s.enter_initialization_mode().unwrap();
    s.exit_initialization_mode().unwrap();
    s
}
fn main() {
    for (closed, comp) in [(true, false), (false, false), (true, true)] {
        let mut s = sim(closed, comp);
        let t0 = std::time::Instant::now();
        let mut hs = vec![];
        for k in 0..2000 {
            if k == 100 {
                s.set_real(&[G::F_ext as u32], &[4.31 * KGF]).unwrap();
            }
            s.do_step(k as f64 * 1e-3, 1e-3).unwrap();
            hs.push(
                s.get_real(&[G::H_film as u32, G::y_spool as u32, G::P_pocket as u32])
                    .unwrap(),
            );
        }
        let st = s.model().unwrap().solver_stats();
        println!("closed {closed} comp {comp}: H end {:.4} um (dH {:.4} um), y {:.2} um, P3 {:.4}; wall {:?}, steps {} rej {} rhs {}",
            hs[1999][0]*1e6, (hs[1999][0]-hs[99][0])*1e6, hs[1999][1]*1e6, hs[1999][2]/98066.5, t0.elapsed(), st.accepted, st.rejected, st.rhs_evals);
        for k in [100, 101, 105, 110, 150, 200, 400, 1000] {
            print!("{:.3} ", (hs[k][0] - hs[99][0]) * 1e6);
        }
        println!();
    }
}
