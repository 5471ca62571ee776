#![allow(dead_code)]
//! What both targets share: reading arguments out of the fuzzer's bytes and
//! instantiating a model through the exported fmi2Instantiate.

use hydroservo::fmi2::types::*;
use hydroservo::fmi2::*;
use std::ffi::CString;

/// The fuzzer's bytes as a stream of arguments (zeros when exhausted).
pub struct Bytes<'a>(pub &'a [u8]);

impl Bytes<'_> {
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
    pub fn u8(&mut self) -> u8 {
        match self.0.split_first() {
            Some((b, rest)) => {
                self.0 = rest;
                *b
            }
            None => 0,
        }
    }
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    pub fn f64_raw(&mut self) -> f64 {
        let mut b = [0u8; 8];
        for x in &mut b {
            *x = self.u8();
        }
        f64::from_le_bytes(b)
    }
    /// A value: interesting specials or arbitrary bits.
    pub fn f64(&mut self) -> f64 {
        match self.u8() % 12 {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => 0.0,
            4 => -0.0,
            5 => f64::MAX,
            6 => f64::MIN_POSITIVE,
            7 => 1e-3,
            8 => -1.0,
            9 => 1e30,
            _ => self.f64_raw(),
        }
    }
    pub fn bytes(&mut self, n: usize) -> &[u8] {
        let n = n.min(self.0.len());
        let (a, b) = self.0.split_at(n);
        self.0 = b;
        a
    }
}

/// Instantiate model `k` (mod the number of models) for co-simulation, or
/// for Model Exchange when bit 7 of `k` is set, through fmi3Instantiate…
/// when bit 6 is set; NULL if refused.
pub fn instantiate(k: u8, name: &str) -> fmi2Component {
    let models = hydroservo::registry::models();
    let entry = &models[(k & 0x3f) as usize % models.len()];
    let kind = if k & 0x80 != 0 { FMI2_MODEL_EXCHANGE } else { FMI2_COSIMULATION };
    let guid = CString::new((entry.token)()).unwrap_or_default();
    let cname = CString::new(name).unwrap_or_default();
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    if k & 0x40 != 0 {
        // SAFETY: valid strings for the duration of the call, no callbacks
        return unsafe {
            if k & 0x80 != 0 {
                hydroservo::fmi3::fmi3InstantiateModelExchange(
                    cname.as_ptr(),
                    guid.as_ptr(),
                    std::ptr::null(),
                    0,
                    0,
                    std::ptr::null_mut(),
                    None,
                )
            } else {
                hydroservo::fmi3::fmi3InstantiateCoSimulation(
                    cname.as_ptr(),
                    guid.as_ptr(),
                    std::ptr::null(),
                    0,
                    0,
                    0,
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null_mut(),
                    None,
                    None,
                )
            }
        };
    }
    // SAFETY: valid strings and callbacks for the duration of the call
    unsafe {
        fmi2Instantiate(
            cname.as_ptr(),
            kind,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            FMI2_FALSE,
            FMI2_FALSE,
        )
    }
}
