//! A safe, in-process host for this library's own FMUs: drives an instance
//! through exactly the exported fmi2 functions (state machine, logging,
//! recording included). Used by benchmarks and Rust tests.

use super::exports::*;
use super::types::*;
use std::ffi::CString;

/// One instance created through `fmi2Instantiate`, freed on drop.
pub struct LocalInstance {
    c: fmi2Component,
    vrs: Vec<(&'static str, u32)>,
}

fn check(status: fmi2Status, what: &str) -> Result<(), String> {
    if status == FMI2_OK || status == FMI2_WARNING {
        Ok(())
    } else {
        Err(format!("{what} returned status {status}"))
    }
}

/// `fmi2Instantiate` of model `model` (by name) as `name`, without a host
/// logger: the raw handle (also for the FMI layer's own unit tests).
pub(crate) fn instantiate(model: &str, name: &str) -> Result<fmi2Component, String> {
    instantiate_as(model, name, FMI2_COSIMULATION)
}

/// As [`instantiate`], for Model Exchange.
#[cfg(test)]
pub(crate) fn instantiate_me(model: &str, name: &str) -> Result<fmi2Component, String> {
    instantiate_as(model, name, FMI2_MODEL_EXCHANGE)
}

fn instantiate_as(model: &str, name: &str, kind: fmi2Type) -> Result<fmi2Component, String> {
    let entry = crate::registry::models()
        .into_iter()
        .find(|m| m.name == model)
        .ok_or_else(|| format!("no model {model}"))?;
    let guid = CString::new((entry.token)()).map_err(|e| e.to_string())?;
    let cname = CString::new(name).map_err(|e| e.to_string())?;
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    // SAFETY: all pointers are valid for the duration of the call; the
    // instance copies what it keeps.
    let c = unsafe {
        fmi2Instantiate(
            cname.as_ptr(),
            kind,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            FMI2_FALSE,
            FMI2_FALSE,
        )
    };
    if c.is_null() {
        return Err("fmi2Instantiate failed".into());
    }
    Ok(c)
}

impl LocalInstance {
    /// Instantiate model `model` (by name) as `name`, without a host logger.
    pub fn new(model: &str, name: &str) -> Result<Self, String> {
        let c = instantiate(model, name)?;
        let vrs = crate::registry::models()
            .into_iter()
            .find(|m| m.name == model)
            .map(|m| m.variables.iter().map(|v| (v.name, v.vr)).collect())
            .unwrap_or_default();
        Ok(LocalInstance { c, vrs })
    }

    fn vr(&self, name: &str) -> Result<u32, String> {
        self.vrs
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| *v)
            .ok_or_else(|| format!("no variable {name}"))
    }

    pub fn set_real(&mut self, name: &str, value: f64) -> Result<(), String> {
        let vr = self.vr(name)?;
        check(
            // SAFETY: `c` is a live instance; one-element arrays.
            unsafe { fmi2SetReal(self.c, &vr, 1, &value) },
            "fmi2SetReal",
        )
    }

    pub fn set_string(&mut self, name: &str, value: &str) -> Result<(), String> {
        let vr = self.vr(name)?;
        let s = CString::new(value).map_err(|e| e.to_string())?;
        let p = s.as_ptr();
        check(
            // SAFETY: as above; the string outlives the call.
            unsafe { fmi2SetString(self.c, &vr, 1, &p) },
            "fmi2SetString",
        )
    }

    pub fn get_real(&mut self, name: &str) -> Result<f64, String> {
        let vr = self.vr(name)?;
        let mut v = 0.0;
        check(
            // SAFETY: as above.
            unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) },
            "fmi2GetReal",
        )?;
        Ok(v)
    }

    /// Setup (start 0), enter and exit initialisation.
    pub fn initialize(&mut self) -> Result<(), String> {
        // SAFETY: `c` is a live instance.
        unsafe {
            check(
                fmi2SetupExperiment(self.c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
                "fmi2SetupExperiment",
            )?;
            check(
                fmi2EnterInitializationMode(self.c),
                "fmi2EnterInitializationMode",
            )?;
            check(
                fmi2ExitInitializationMode(self.c),
                "fmi2ExitInitializationMode",
            )
        }
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        // SAFETY: `c` is a live instance.
        check(unsafe { fmi2DoStep(self.c, t, h, FMI2_TRUE) }, "fmi2DoStep")
    }

    pub fn terminate(&mut self) -> Result<(), String> {
        // SAFETY: `c` is a live instance.
        check(unsafe { fmi2Terminate(self.c) }, "fmi2Terminate")
    }
}

impl Drop for LocalInstance {
    fn drop(&mut self) {
        // SAFETY: `c` came from fmi2Instantiate and is freed exactly once.
        unsafe { fmi2FreeInstance(self.c) }
    }
}
