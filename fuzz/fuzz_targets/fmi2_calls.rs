//! Random sequences of fmi2 calls with random arguments, through the
//! exported C functions, for every model: valid and invalid value
//! references, NaN/Inf/huge values, NULL arrays, random step sizes and
//! stop times, FMU states used after free, instances used after free,
//! every call in every order. Whatever the sequence: no crash, no
//! sanitizer report, no leak (libFuzzer's -detect_leaks), and the status
//! is one of the five the spec defines.
#![no_main]

#[path = "common.rs"]
mod common;

use common::{instantiate, Bytes};
use hydroservo::fmi2::types::*;
use hydroservo::fmi2::*;
use hydroservo::fmi3;
use libfuzzer_sys::fuzz_target;
use std::ffi::CString;

const MAX_OPS: usize = 64;
const CATEGORIES: &[&str] = &["logEvents", "logSolver", "logCalls", "logStatusError", "nonsense", ""];
const STRINGS: &[&str] = &["", "x", "rec.rrd", ";", "rerun+http://127.0.0.1:1/proxy", "\u{e9}\u{e8}"];

fn check(s: fmi2Status) {
    assert!(
        matches!(s, FMI2_OK | FMI2_WARNING | FMI2_DISCARD | FMI2_ERROR | FMI2_FATAL),
        "status {s}"
    );
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let mut inst: [fmi2Component; 2] = [instantiate(b.u8(), "fuzz0"), std::ptr::null_mut()];
    // FMU states given out (freed ones stay here, dangling, on purpose)
    let mut states: [fmi2FMUstate; 4] = [std::ptr::null_mut(); 4];
    let mut live_states: Vec<(usize, fmi2FMUstate)> = Vec::new();
    let _ = &mut live_states;
    let cats: Vec<CString> = CATEGORIES.iter().map(|c| CString::new(*c).unwrap_or_default()).collect();
    let strs: Vec<CString> = STRINGS.iter().map(|c| CString::new(*c).unwrap_or_default()).collect();
    let mut ops = 0;
    while !b.is_empty() && ops < MAX_OPS {
        ops += 1;
        let op = b.u8() % 30;
        let slot = (b.u8() & 1) as usize;
        let c = inst[slot];
        let n = (b.u8() % 4) as usize;
        let null_arrays = b.u8() % 8 == 0;
        let mut vrs = [0u32; 3];
        for v in vrs.iter_mut() {
            *v = b.u32() % 64;
        }
        let vr = if null_arrays { std::ptr::null() } else { vrs.as_ptr() };
        let nn = n.min(3);
        // SAFETY: every non-NULL array passed has at least `nn` elements;
        // the fuzzer keeps the host's side of the contract and attacks the
        // rest (order, values, handles, NULLs)
        unsafe {
            match op {
                0 => check(fmi2SetupExperiment(c, b.u8() as i32 % 2, b.f64(), b.f64(), b.u8() as i32 % 2, b.f64())),
                1 => check(fmi2EnterInitializationMode(c)),
                2 => check(fmi2ExitInitializationMode(c)),
                3 => {
                    let mut t = 0.0;
                    let tracked = b.u8() % 4 != 0;
                    if tracked {
                        let _ = fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t);
                    } else {
                        t = b.f64();
                    }
                    let h = match b.u8() % 7 {
                        0 => 1e-4,
                        1 => 1e-2,
                        2 => 0.0,
                        3 => -1e-3,
                        4 => f64::NAN,
                        5 => {
                            let r = b.f64_raw().abs();
                            if r.is_finite() { r % 0.02 } else { r }
                        }
                        _ => 1e-3,
                    };
                    check(fmi2DoStep(c, t, h, FMI2_TRUE));
                }
                4 => {
                    let vals = [b.f64(), b.f64(), b.f64()];
                    let p = if null_arrays { std::ptr::null() } else { vals.as_ptr() };
                    check(fmi2SetReal(c, vrs.as_ptr(), nn, p));
                }
                5 => {
                    let mut out = [0.0; 3];
                    check(fmi2GetReal(c, vr, nn, out.as_mut_ptr()));
                }
                6 => {
                    let mut vals = [b.u8() as i32 % 3, 1, 0];
                    if b.u8() % 2 == 0 {
                        check(fmi2SetBoolean(c, vr, nn, vals.as_ptr()));
                    } else {
                        check(fmi2GetBoolean(c, vr, nn, vals.as_mut_ptr()));
                    }
                }
                7 => {
                    let mut ptrs = [strs[b.u8() as usize % strs.len()].as_ptr(); 3];
                    if b.u8() % 4 == 0 {
                        ptrs[0] = std::ptr::null();
                    }
                    if b.u8() % 2 == 0 {
                        check(fmi2SetString(c, vr, nn, ptrs.as_ptr()));
                    } else {
                        let mut out = [std::ptr::null(); 3];
                        check(fmi2GetString(c, vr, nn, out.as_mut_ptr()));
                        for p in out.iter().take(nn) {
                            if !p.is_null() {
                                let _ = std::ffi::CStr::from_ptr(*p).to_bytes().len();
                            }
                        }
                    }
                }
                8 => {
                    let mut vals = [b.u32() as i32; 3];
                    check(fmi2SetInteger(c, vr, nn, vals.as_ptr()));
                    check(fmi2GetInteger(c, vr, nn, vals.as_mut_ptr()));
                }
                9 => {
                    let k = b.u8() as usize % states.len();
                    let before = states[k];
                    let s = fmi2GetFMUstate(c, &mut states[k]);
                    check(s);
                    if before.is_null() && s == FMI2_OK {
                        live_states.push((slot, states[k]));
                    }
                }
                10 => check(fmi2SetFMUstate(c, states[b.u8() as usize % states.len()])),
                11 => {
                    let k = b.u8() as usize % states.len();
                    let p = states[k];
                    let mut q = p;
                    if fmi2FreeFMUstate(c, &mut q) == FMI2_OK {
                        live_states.retain(|(_, s)| *s != p);
                        if b.u8() % 2 == 0 {
                            states[k] = q; // NULL; else the dangling pointer stays
                        }
                    }
                }
                12 => {
                    let s = states[b.u8() as usize % states.len()];
                    let mut size = 0usize;
                    if fmi2SerializedFMUstateSize(c, s, &mut size) == FMI2_OK {
                        let short = b.u8() % 4 == 0;
                        let mut buf = vec![0u8; size];
                        let len = if short { size / 2 } else { size };
                        check(fmi2SerializeFMUstate(c, s, buf.as_mut_ptr() as *mut fmi2Byte, len));
                        // flip a byte sometimes: the checksum must catch it
                        if !buf.is_empty() && b.u8() % 3 == 0 {
                            let i = b.u32() as usize % buf.len();
                            buf[i] ^= 1 << (b.u8() % 8);
                        }
                        let mut out: fmi2FMUstate = std::ptr::null_mut();
                        let r = fmi2DeSerializeFMUstate(c, buf.as_ptr() as *const fmi2Byte, buf.len(), &mut out);
                        check(r);
                        if !out.is_null() {
                            check(fmi2SetFMUstate(c, out));
                            check(fmi2FreeFMUstate(c, &mut out));
                        }
                    }
                }
                13 => {
                    let order = [b.u32() as i32 % 4; 3];
                    let vals = [b.f64(), b.f64(), b.f64()];
                    check(fmi2SetRealInputDerivatives(c, vr, nn, order.as_ptr(), vals.as_ptr()));
                }
                14 => check(fmi2Terminate(c)),
                15 => check(fmi2Reset(c)),
                16 => fmi2FreeInstance(c), // the handle stays in its slot, dangling
                17 => {
                    fmi2FreeInstance(c);
                    inst[slot] = instantiate(b.u8(), "fuzz");
                }
                18 => {
                    let k = (b.u8() as usize % (cats.len() + 1)).min(cats.len());
                    let ptrs: Vec<fmi2String> = cats.iter().take(k).map(|c| c.as_ptr()).collect();
                    check(fmi2SetDebugLogging(c, b.u8() as i32 % 2, ptrs.len(), ptrs.as_ptr()));
                }
                19 => {
                    let kind = b.u8() as i32 % 5;
                    let mut st = FMI2_OK;
                    let mut r = 0.0;
                    let mut i = 0;
                    let mut bo = 0;
                    let mut s = std::ptr::null();
                    check(fmi2GetStatus(c, kind, &mut st));
                    check(fmi2GetRealStatus(c, kind, &mut r));
                    check(fmi2GetIntegerStatus(c, kind, &mut i));
                    check(fmi2GetBooleanStatus(c, kind, &mut bo));
                    check(fmi2GetStringStatus(c, kind, &mut s));
                }
                20 => {
                    let mut out = [0.0; 3];
                    let order = [1; 3];
                    let seed = [1.0; 3];
                    check(fmi2GetDirectionalDerivative(c, vr, nn, vr, nn, seed.as_ptr(), out.as_mut_ptr()));
                    check(fmi2GetRealOutputDerivatives(c, vr, nn, order.as_ptr(), out.as_mut_ptr()));
                    check(fmi2CancelStep(c));
                }
                22 => {
                    check(fmi2SetTime(c, b.f64()));
                    let xs: Vec<f64> = (0..(b.u8() % 9)).map(|_| b.f64()).collect();
                    let p = if null_arrays { std::ptr::null() } else { xs.as_ptr() };
                    check(fmi2SetContinuousStates(c, p, xs.len()));
                }
                23 => {
                    let mut info = fmi2EventInfo::default();
                    check(fmi2EnterEventMode(c));
                    check(fmi2NewDiscreteStates(c, if null_arrays { std::ptr::null_mut() } else { &mut info }));
                    check(fmi2EnterContinuousTimeMode(c));
                }
                24 => {
                    let (mut enter, mut stop) = (0, 0);
                    check(fmi2CompletedIntegratorStep(c, FMI2_TRUE, &mut enter, &mut stop));
                }
                25 => {
                    let n = (b.u8() % 9) as usize;
                    let mut out = vec![0.0; n];
                    let p = if null_arrays { std::ptr::null_mut() } else { out.as_mut_ptr() };
                    check(fmi2GetContinuousStates(c, p, n));
                    check(fmi2GetDerivatives(c, p, n));
                    check(fmi2GetEventIndicators(c, p, n));
                    check(fmi2GetNominalsOfContinuousStates(c, p, n));
                }
                26 => {
                    let (mut a, mut b2, mut c2, mut t) = (0u8, 0u8, 0u8, 0.0);
                    let t0 = b.f64();
                    // a bad step size (NaN, negative, 0) or a small one: a huge one
                    // only costs time (the solver's step limit), as op 3 says
                    let h = match b.u8() % 4 {
                        0 => f64::NAN,
                        1 => -1e-3,
                        2 => b.f64_raw().abs() % 0.02,
                        _ => 1e-3,
                    };
                    check(fmi3::fmi3DoStep(c, t0, h, 1, &mut a, &mut b2, &mut c2, &mut t));
                    check(fmi3::fmi3DoStep(c, t, 1e-3, 1, &mut a, &mut b2, &mut c2, &mut t));
                }
                27 => {
                    let vs: Vec<u32> = (0..nn).map(|_| b.u32() % 96).collect();
                    let mut out = vec![0.0; nn];
                    let nv = if b.u8() % 4 == 0 { nn + 1 } else { nn };
                    let mut big = vec![0.0; nv];
                    check(fmi3::fmi3GetFloat64(c, vs.as_ptr(), nn, out.as_mut_ptr(), nn));
                    check(fmi3::fmi3GetFloat64(c, vs.as_ptr(), nn, big.as_mut_ptr(), nv));
                    let vals = [b.f64(), b.f64(), b.f64()];
                    check(fmi3::fmi3SetFloat64(c, vs.as_ptr(), nn, vals.as_ptr(), nn));
                }
                28 => {
                    check(fmi3::fmi3EnterInitializationMode(c, b.u8() % 2, b.f64(), b.f64(), b.u8() % 2, b.f64()));
                    check(fmi3::fmi3ExitInitializationMode(c));
                    let mut f = [0u8; 5];
                    let mut t = 0.0;
                    let [p0, p1, p2, p3, p4] = f.each_mut().map(|p| p as *mut u8);
                    check(fmi3::fmi3UpdateDiscreteStates(c, p0, p1, p2, p3, p4, &mut t));
                    check(fmi3::fmi3EnterContinuousTimeMode(c));
                }
                29 => {
                    let k = b.u8() as usize % states.len();
                    let before = states[k];
                    let s = fmi3::fmi3GetFMUState(c, &mut states[k]);
                    check(s);
                    if before.is_null() && s == FMI2_OK {
                        live_states.push((slot, states[k]));
                    }
                    check(fmi3::fmi3SetFMUState(c, states[b.u8() as usize % states.len()]));
                    check(fmi3::fmi3Terminate(c));
                    check(fmi3::fmi3Reset(c));
                }
                _ => {
                    // a foreign pointer as instance and as state
                    let mut junk = [0u64; 16];
                    let f = junk.as_mut_ptr() as fmi2Component;
                    check(fmi2DoStep(f, 0.0, 1e-3, FMI2_TRUE));
                    check(fmi2SetFMUstate(c, f));
                    fmi2FreeInstance(f);
                }
            }
        }
    }
    // free what is still live: the states through a fresh instance (any
    // instance of the library may free any state), then the instances
    // SAFETY: freeing through the exported functions; dead handles are refused
    unsafe {
        let cleanup = instantiate(0, "cleanup");
        for (_, s) in live_states {
            let mut s = s;
            let _ = fmi2FreeFMUstate(cleanup, &mut s);
        }
        fmi2FreeInstance(cleanup);
        fmi2FreeInstance(inst[0]);
        if inst[1] != inst[0] {
            fmi2FreeInstance(inst[1]);
        }
    }
});
