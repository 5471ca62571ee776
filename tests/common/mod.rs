//! Helpers shared by the Rust integration tests: an instance initialised
//! through the FMI state machine, and real get/set by table row.

#![allow(dead_code)] // each test crate uses its own subset

use hydroservo::model::Model;
use hydroservo::simulation::Simulation;

/// A new instance, `setup` applied while instantiated, initialised at t = 0.
pub fn started<M: Model>(setup: impl FnOnce(&mut Simulation<M>)) -> Simulation<M> {
    let mut s = Simulation::<M>::new();
    setup(&mut s);
    s.setup_experiment(None, 0.0, None).unwrap();
    s.enter_initialization_mode().unwrap();
    s.exit_initialization_mode().unwrap();
    s
}

pub fn set<M: Model>(s: &mut Simulation<M>, v: impl Into<u32>, x: f64) {
    s.set_real(&[v.into()], &[x]).unwrap();
}

pub fn get<M: Model>(s: &mut Simulation<M>, v: impl Into<u32>) -> f64 {
    s.get_real(&[v.into()]).unwrap()[0]
}
