//! `fmu --bench-logging`: the cost of the Rerun recording inside the FMU —
//! the ServoValve 1 s step response (1 ms communication steps) through the
//! exported fmi2 functions, recording off vs on (to an .rrd file).

use std::time::Instant;

/// The same step response through the exported fmi2 functions, with the
/// Rerun recording off or on (to a file): wall time per run.
fn through_abi(record: Option<&str>) -> (f64, f64) {
    use hydroservo::fmi2::local::LocalInstance;
    let total = Instant::now();
    let Ok(mut inst) = LocalInstance::new("ServoValve", "bench") else {
        return (f64::NAN, f64::NAN);
    };
    if let Some(path) = record {
        let _ = inst.set_string("rerun_recording", path);
    }
    let _ = inst.initialize();
    let t = Instant::now();
    for k in 0..1000 {
        if k == 100 {
            let _ = inst.set_real("i_diff", 10e-3);
        }
        let _ = inst.do_step(k as f64 * 1e-3, 1e-3);
        let _ = inst.get_real("y_spool");
    }
    let steps = t.elapsed().as_secs_f64();
    let _ = inst.terminate();
    drop(inst);
    (steps, total.elapsed().as_secs_f64())
}

/// Print the doStep-loop time with logging off and on, and their ratio.
pub fn logging_ratio() {
    let path = std::env::temp_dir().join("hydroservo_bench.rrd");
    let path = path.to_string_lossy().into_owned();
    let (mut off, mut on) = (
        (f64::INFINITY, f64::INFINITY),
        (f64::INFINITY, f64::INFINITY),
    );
    for _ in 0..7 {
        let a = through_abi(None);
        let b = through_abi(Some(&path));
        off = (off.0.min(a.0), off.1.min(a.1));
        on = (on.0.min(b.0), on.1.min(b.1));
    }
    let _ = std::fs::remove_file(&path);
    println!(
        "ServoValve through the FMI ABI, 1 s step at 1 ms: doStep loop logging off {:.2} ms, on (to .rrd) {:.2} ms, ratio {:.2} (target <= 1.2); whole run incl. opening and closing the recording {:.2} vs {:.2} ms",
        off.0 * 1e3,
        on.0 * 1e3,
        on.0 / off.0,
        off.1 * 1e3,
        on.1 * 1e3
    );
}
