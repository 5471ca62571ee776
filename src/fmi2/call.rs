//! What every exported function shares: the handle lookup (registry first,
//! memory second), the call wrapper (state table, logging, recording,
//! panics caught, Fatal entered) and the checked conversions of C arguments.

use super::instance::{Instance, INSTANCE_MAGIC};
use super::live::{self, Kind};
use super::state_table;
use super::types::*;
use crate::simulation::{CallError, Phase};
use libc::size_t;
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The live instance behind `c`, or None for NULL / freed / foreign
/// pointers — decided by the registry of live handles before `c` is read.
///
/// # Safety
/// The returned reference must not outlive the instance (callers use it
/// within one exported call, and `fmi2FreeInstance` removes the handle from
/// the registry before it frees the memory).
pub unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    if !live::contains(Kind::Instance, c) {
        return None;
    }
    // SAFETY: `c` is in the registry, so it is a Box<Instance> this library
    // allocated in fmi2Instantiate and has not freed; the FMI 2.0 rule that
    // one instance is not called from two threads at once makes the
    // exclusive borrow sound.
    let inst = unsafe { &mut *(c as *mut Instance) };
    (inst.magic == INSTANCE_MAGIC).then_some(inst)
}

/// Common wrapper of every function taking an `fmi2Component`: resolve the
/// instance, refuse the call if the FMI 2.0 state table does not allow it
/// in the current state, log it, run it, report errors through the host's
/// logger, and turn a panic into fmi2Fatal (and the instance into Fatal).
pub fn call(
    c: fmi2Component,
    fname: &'static str,
    args: impl FnOnce() -> String,
    f: impl FnOnce(&mut Instance) -> Result<fmi2Status, CallError>,
) -> fmi2Status {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the reference lives for this call only (see `instance`)
        let Some(inst) = (unsafe { instance(c) }) else {
            return FMI2_ERROR;
        };
        let status = checked_call(inst, fname, args, f);
        if status == FMI2_ERROR && fname.starts_with("fmi3") {
            // FMI 3.0 §2.3.1: an fmi3Error leaves the instance Terminated
            inst.slave.mark_terminated_after_error();
        }
        status
    }));
    match result {
        Ok(s) => s,
        Err(payload) => {
            let why = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            let _ = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: as above; the panic unwound out of the borrow
                if let Some(inst) = unsafe { instance(c) } {
                    // its state may be half updated: nothing may use it again
                    inst.slave.mark_fatal();
                    inst.error(&CallError {
                        fatal: true,
                        message: format!("{fname}: internal error: {why}"),
                    });
                }
            }));
            FMI2_FATAL
        }
    }
}

/// [`call`] once the instance is resolved: interface and state checks,
/// logging, recording, the body, its error reported.
fn checked_call(
    inst: &mut Instance,
    fname: &'static str,
    args: impl FnOnce() -> String,
    f: impl FnOnce(&mut Instance) -> Result<fmi2Status, CallError>,
) -> fmi2Status {
    if let Some(kind) = state_table::interface(fname) {
        if kind != inst.slave.kind() {
            let why = format!(
                "{fname} is a {kind:?} function; this instance was instantiated for {:?}",
                inst.slave.kind()
            );
            return inst.error(&CallError::new(why));
        }
    }
    let phase = inst.slave.phase();
    if !state_table::allowed(fname, phase) {
        let why = if phase == Phase::Fatal {
            format!("{fname}: the instance is in the Fatal state (an earlier call returned fmi2Fatal); only fmi2FreeInstance is allowed")
        } else {
            format!(
                "{fname} is not allowed in state {} (FMI 2.0 co-simulation state table: allowed in {}); nothing was changed",
                state_table::phase_name(phase),
                state_table::allowed_names(fname)
            )
        };
        inst.record_text("ERROR", why.clone());
        return inst.error(&CallError::new(why));
    }
    let log_calls = inst.category_enabled("logCalls");
    // the host's calls go to the recording too (getters are noise; setters describe themselves)
    // (an FMI 3.0 function by its FMI 2.0 row: the same run records alike in both)
    let row = state_table::row(fname);
    let record = inst.recorder.is_some()
        && !(row.starts_with("fmi2Get") && row != "fmi2GetFMUstate")
        && row != "fmi2SetReal"
        && row != "fmi2DoStep";
    let text = (log_calls || record).then(|| format!("{fname}({})", args()));
    if let (true, Some(t)) = (log_calls, &text) {
        inst.log(FMI2_OK, "logCalls", t);
    }
    let status = match f(inst) {
        Ok(s) => s,
        Err(mut e) => {
            // an FMI 3.0 call answered by a shared body names itself
            if fname.starts_with("fmi3") {
                let two = state_table::row(fname);
                if let Some(rest) = e.message.strip_prefix(two) {
                    e.message = format!("{fname}{rest}");
                }
            }
            inst.record_text("ERROR", format!("{fname}: {}", e.message));
            if e.fatal {
                inst.slave.mark_fatal();
            }
            inst.error(&e)
        }
    };
    if let (true, Some(t)) = (record, text) {
        let level = if status == FMI2_OK { "TRACE" } else { "WARN" };
        inst.record_text(level, format!("{t} -> {}", status_name(status)));
    }
    status
}

pub fn status_name(s: fmi2Status) -> &'static str {
    match s {
        FMI2_OK => "fmi2OK",
        FMI2_WARNING => "fmi2Warning",
        FMI2_DISCARD => "fmi2Discard",
        FMI2_ERROR => "fmi2Error",
        FMI2_FATAL => "fmi2Fatal",
        _ => "fmi2Pending",
    }
}

/// A host string, or None for NULL.
///
/// # Safety
/// `s` is NULL or a NUL-terminated string valid for the call (FMI 2.0 §2.1.2).
pub unsafe fn opt_str(s: fmi2String) -> Option<String> {
    if s.is_null() {
        None
    } else {
        // SAFETY: non-NULL and NUL-terminated by the caller's contract
        Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
    }
}

/// Borrow a C array; NULL is only allowed when `n == 0`.
///
/// # Safety
/// A non-NULL `p` points to `n` valid elements for the call.
pub unsafe fn slice<'a, T>(p: *const T, n: size_t, what: &str) -> Result<&'a [T], CallError> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(CallError::new(format!("{what} is NULL with n = {n}")));
    }
    // SAFETY: non-NULL, `n` elements by the caller's contract
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// Borrow a writable C array; NULL is only allowed when `n == 0`.
///
/// # Safety
/// A non-NULL `p` points to `n` writable elements, not aliased during the call.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: size_t, what: &str) -> Result<&'a mut [T], CallError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(CallError::new(format!("{what} is NULL with n = {n}")));
    }
    // SAFETY: non-NULL, `n` writable elements by the caller's contract
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

pub fn ok(r: Result<(), CallError>) -> Result<fmi2Status, CallError> {
    r.map(|_| FMI2_OK)
}
