//! Host-supplied bytes as an FMU state (fmi2DeSerializeFMUstate), two ways:
//! raw (magic, version, token and checksum must refuse them), and as the
//! body of a correctly framed state — a valid header and checksum around
//! the fuzzer's bytes, so the bounded decode itself is attacked (forged
//! length prefixes must not allocate, a decoded state must be usable or
//! refused). A state that decodes is set and stepped.
#![no_main]

#[path = "common.rs"]
mod common;

use common::{instantiate, Bytes};
use hydroservo::fmi2::types::*;
use hydroservo::fmi2::*;
use hydroservo::variables::fnv1a;
use libfuzzer_sys::fuzz_target;

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// A valid serialised state of instance `c` (after a step), to take the header from.
unsafe fn valid_state(c: fmi2Component) -> Vec<u8> {
    // SAFETY: c is live; buffers sized by the FMU
    unsafe {
        let _ = fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        let _ = fmi2EnterInitializationMode(c);
        let _ = fmi2ExitInitializationMode(c);
        let _ = fmi2DoStep(c, 0.0, 1e-3, FMI2_TRUE);
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let mut size = 0usize;
        let mut buf = Vec::new();
        if fmi2GetFMUstate(c, &mut s) == FMI2_OK && fmi2SerializedFMUstateSize(c, s, &mut size) == FMI2_OK {
            buf = vec![0u8; size];
            let _ = fmi2SerializeFMUstate(c, s, buf.as_mut_ptr() as *mut fmi2Byte, size);
        }
        let _ = fmi2FreeFMUstate(c, &mut s);
        buf
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    let model = b.u8();
    let framed = b.u8() % 2 == 0;
    let c = instantiate(model, "fuzz");
    // SAFETY: c is live until fmi2FreeInstance; every buffer has the length passed
    unsafe {
        let bytes = if framed {
            let valid = valid_state(c);
            if valid.len() < 8 {
                fmi2FreeInstance(c);
                return;
            }
            let tlen = u16::from_le_bytes([valid[6], valid[7]]) as usize;
            let header = &valid[..8 + tlen];
            let body = b.bytes(usize::MAX);
            let mut out = header.to_vec();
            out.extend_from_slice(&fnv1a(body, FNV_OFFSET).to_le_bytes());
            out.extend_from_slice(body);
            out
        } else {
            b.bytes(usize::MAX).to_vec()
        };
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let r = fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s);
        assert!(r == FMI2_OK || r == FMI2_ERROR, "status {r}");
        assert_eq!(r == FMI2_OK, !s.is_null());
        if r == FMI2_OK {
            // a state that decodes is one the FMU can take and go on from (or refuse)
            let _ = fmi2SetFMUstate(c, s);
            let mut t = 0.0;
            if fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) == FMI2_OK {
                let _ = fmi2DoStep(c, t, 1e-3, FMI2_TRUE);
            }
            let mut out = [0.0; 4];
            let vr = [1u32, 2, 3, 4]; // the first four rows (value references from 1)
            let _ = fmi2GetReal(c, vr.as_ptr(), 4, out.as_mut_ptr());
            let _ = fmi2FreeFMUstate(c, &mut s);
        }
        fmi2FreeInstance(c);
    }
});
