//! Instances share nothing: 8 instances of each model stepped concurrently
//! in 8 threads, each with its own input, give bit for bit the results of
//! the same 8 runs one after another. (Run under ThreadSanitizer by hand:
//! docs/reliability.md.)

use super::exports::*;
use super::types::*;
use crate::models::feed_axis::FA;
use crate::models::hydrostatic_guide::G;
use crate::models::servo_valve::V;
use crate::registry;

const THREADS: usize = 8;
const STEPS: usize = 150;

/// The input each run sets (value reference, value for run `k`).
fn input(model: &str, k: usize) -> (u32, f64) {
    let k = (k + 1) as f64;
    match model {
        "ServoValve" => (V::i_diff as u32, k * 1e-3),
        "HydrostaticGuide" => (G::F_ext as u32, k * 20.0),
        "FeedAxis" => (FA::x_cmd as u32, 0.25 + k * 1e-3),
        other => panic!("no input chosen for {other}"),
    }
}

/// One run through the exported functions: every Real variable after every
/// step, as bits.
fn run(model: &'static str, k: usize) -> Vec<u64> {
    let entry = registry::models()
        .into_iter()
        .find(|m| m.name == model)
        .expect("model");
    let reals: Vec<u32> = entry
        .variables
        .iter()
        .filter(|v| v.var_type() == crate::variables::VarType::Real)
        .map(|v| v.vr)
        .collect();
    let (vr, value) = input(model, k);
    let mut values = vec![0.0; reals.len()];
    let mut bits = Vec::with_capacity(STEPS * reals.len());
    // SAFETY: all pointers are live for each call; c is freed once at the end
    unsafe {
        let c = super::local::instantiate(model, &format!("{model}{k}")).expect("instantiate");
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), FMI2_OK);
        assert_eq!(fmi2EnterInitializationMode(c), FMI2_OK);
        assert_eq!(fmi2ExitInitializationMode(c), FMI2_OK);
        assert_eq!(fmi2SetReal(c, &vr, 1, &value), FMI2_OK);
        for s in 0..STEPS {
            assert_eq!(fmi2DoStep(c, s as f64 * 1e-3, 1e-3, FMI2_TRUE), FMI2_OK);
            assert_eq!(
                fmi2GetReal(c, reals.as_ptr(), reals.len(), values.as_mut_ptr()),
                FMI2_OK
            );
            bits.extend(values.iter().map(|x| x.to_bits()));
        }
        assert_eq!(fmi2Terminate(c), FMI2_OK);
        fmi2FreeInstance(c);
    }
    bits
}

#[test]
fn eight_instances_in_eight_threads_match_sequential_runs_bit_for_bit() {
    for entry in registry::models() {
        let model = entry.name;
        let sequential: Vec<Vec<u64>> = (0..THREADS).map(|k| run(model, k)).collect();
        // the runs differ from each other: a mix-up between threads would show
        assert!(sequential.windows(2).all(|w| w[0] != w[1]), "{model}");
        let barrier = std::sync::Arc::new(std::sync::Barrier::new(THREADS));
        let threads: Vec<_> = (0..THREADS)
            .map(|k| {
                let b = barrier.clone();
                std::thread::spawn(move || {
                    b.wait();
                    run(model, k)
                })
            })
            .collect();
        for (k, t) in threads.into_iter().enumerate() {
            let concurrent = t.join().expect("thread");
            assert!(
                concurrent == sequential[k],
                "{model}: run {k} differs when concurrent"
            );
        }
    }
}
