//! fmi2Get/Set{Real,Integer,Boolean,String}: one generic getter and one
//! setter hold the call wrapper and the checked borrow of the host's
//! arrays; each export is its C signature (written out: cbindgen reads it
//! for the header, and does not expand macros) and what differs per type.

use super::call::{call, ok, opt_str, slice, slice_mut};
use super::instance::Instance;
use super::types::*;
use crate::simulation::CallError;
use libc::size_t;
use std::ffi::CString;

/// The shared half of every getter: the call wrapper and the checked
/// borrow of the host's arrays; `body` fills `out` for `vrs`.
///
/// # Safety
/// `vr` and `value` point to `nvr` elements each (NULL allowed with 0).
unsafe fn getter<T>(
    c: fmi2Component,
    fname: &'static str,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut T,
    body: impl FnOnce(&mut Instance, &[u32], &mut [T]) -> Result<fmi2Status, CallError>,
) -> fmi2Status {
    call(
        c,
        fname,
        || format!("nvr = {nvr}"),
        |inst| {
            // SAFETY: `nvr` value references by the caller's contract
            let vrs = unsafe { slice(vr, nvr, "vr") }?;
            // SAFETY: `nvr` writable values, not aliased during the call
            let out = unsafe { slice_mut(value, nvr, "value") }?;
            body(inst, vrs, out)
        },
    )
}

/// The shared half of every setter (see [`getter`]).
///
/// # Safety
/// `vr` and `value` point to `nvr` elements each (NULL allowed with 0).
unsafe fn setter<T>(
    c: fmi2Component,
    fname: &'static str,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const T,
    body: impl FnOnce(&mut Instance, &[u32], &[T]) -> Result<fmi2Status, CallError>,
) -> fmi2Status {
    call(
        c,
        fname,
        // SAFETY: as below (an unreadable list prints empty)
        || format!("vr = {:?}", unsafe { slice(vr, nvr, "vr") }.unwrap_or(&[])),
        |inst| {
            // SAFETY: `nvr` value references by the caller's contract
            let vrs = unsafe { slice(vr, nvr, "vr") }?;
            // SAFETY: `nvr` values by the caller's contract
            let values = unsafe { slice(value, nvr, "value") }?;
            body(inst, vrs, values)
        },
    )
}

/// The string getter's body (FMI 2.0 and 3.0): the strings stay valid
/// until the next call (FMI 2.0 §2.1.7).
pub(crate) fn get_strings(
    inst: &mut Instance,
    vrs: &[u32],
    out: &mut [fmi2String],
) -> Result<fmi2Status, CallError> {
    inst.string_buffer = inst
        .slave
        .get_string(vrs)?
        .into_iter()
        .map(|s| CString::new(s.replace('\0', " ")).unwrap_or_default())
        .collect();
    for (o, s) in out.iter_mut().zip(inst.string_buffer.iter()) {
        *o = s.as_ptr();
    }
    Ok(FMI2_OK)
}

/// The string setter's body (FMI 2.0 and 3.0): a NULL string is refused.
///
/// # Safety
/// Each pointer is NULL or a NUL-terminated string valid for the call.
pub(crate) unsafe fn set_strings(
    inst: &mut Instance,
    fname: &str,
    vrs: &[u32],
    values: &[fmi2String],
) -> Result<fmi2Status, CallError> {
    let mut vals = Vec::with_capacity(values.len());
    for p in values {
        // SAFETY: NULL or NUL-terminated by the caller's contract
        let s = unsafe { opt_str(*p) };
        vals.push(s.ok_or_else(|| CallError::new(format!("{fname}: a value is NULL")))?);
    }
    ok(inst.slave.set_string(vrs, &vals))
}

/// No model has Integer variables: any value reference is unknown.
fn no_integers(fname: &str, model: &str, vrs: &[u32]) -> Result<fmi2Status, CallError> {
    match vrs.first() {
        None => Ok(FMI2_OK),
        Some(v) => Err(CallError::new(format!(
            "{fname}: value reference {v}: {model} has no Integer variables"
        ))),
    }
}

/// # Safety
/// `vr` and `value` point to `nvr` elements each (NULL allowed with 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the caller's contract, passed on
    unsafe {
        getter(c, "fmi2GetReal", vr, nvr, value, |inst, vrs, out| {
            out.copy_from_slice(&inst.slave.get_real(vrs)?);
            Ok(FMI2_OK)
        })
    }
}

/// # Safety
/// `vr` and `value` point to `nvr` elements each (NULL allowed with 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: the caller's contract, passed on
    unsafe {
        getter(c, "fmi2GetInteger", vr, nvr, value, |inst, vrs, _out| {
            no_integers("fmi2GetInteger", inst.slave.model_name(), vrs)
        })
    }
}

/// # Safety
/// `vr` and `value` point to `nvr` elements each (NULL allowed with 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the caller's contract, passed on
    unsafe {
        getter(c, "fmi2GetBoolean", vr, nvr, value, |inst, vrs, out| {
            for (o, v) in out.iter_mut().zip(inst.slave.get_boolean(vrs)?) {
                *o = if v { FMI2_TRUE } else { FMI2_FALSE };
            }
            Ok(FMI2_OK)
        })
    }
}

/// # Safety
/// `vr` and `value` point to `nvr` elements each (NULL allowed with 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: the caller's contract, passed on
    unsafe { getter(c, "fmi2GetString", vr, nvr, value, get_strings) }
}

/// # Safety
/// `vr` and `value` point to `nvr` elements each (NULL allowed with 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: the caller's contract, passed on
    unsafe {
        setter(c, "fmi2SetReal", vr, nvr, value, |inst, vrs, values| {
            ok(set_reals_recorded(inst, "fmi2SetReal", vrs, values))
        })
    }
}

/// Set Real (Float64) values; with a recording, name what was set (the
/// call wrapper does not record the setter itself). fmi2SetReal and
/// fmi3SetFloat64 alike.
pub fn set_reals_recorded(
    inst: &mut Instance,
    fname: &str,
    vrs: &[u32],
    values: &[f64],
) -> Result<(), CallError> {
    let r = inst.slave.set_real(vrs, values);
    if inst.recorder.is_some() {
        let vars = inst.slave.variables();
        let items: Vec<String> = vrs
            .iter()
            .zip(values)
            .map(|(v, x)| {
                let name = crate::variables::var_of(vars, *v).map_or("?", |w| w.name);
                format!("{name} = {x}")
            })
            .collect();
        let (level, status) = if r.is_ok() {
            ("TRACE", "OK")
        } else {
            ("WARN", "Error")
        };
        let std = &fname[..4];
        inst.record_text(
            level,
            format!("{fname}({}) -> {std}{status}", items.join(", ")),
        );
    }
    r
}

/// # Safety
/// `vr` and `value` point to `nvr` elements each (NULL allowed with 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: the caller's contract, passed on
    unsafe {
        setter(c, "fmi2SetInteger", vr, nvr, value, |inst, vrs, _values| {
            no_integers("fmi2SetInteger", inst.slave.model_name(), vrs)
        })
    }
}

/// # Safety
/// `vr` and `value` point to `nvr` elements each (NULL allowed with 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the caller's contract, passed on
    unsafe {
        setter(c, "fmi2SetBoolean", vr, nvr, value, |inst, vrs, values| {
            let vals: Vec<bool> = values.iter().map(|b| *b != FMI2_FALSE).collect();
            ok(inst.slave.set_boolean(vrs, &vals))
        })
    }
}

/// # Safety
/// `vr` and `value` point to `nvr` elements each (NULL allowed with 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2String,
) -> fmi2Status {
    let body = |inst: &mut Instance, vrs: &[u32], values: &[fmi2String]| {
        // SAFETY: each a NUL-terminated string or NULL (refused), by the caller's contract
        unsafe { set_strings(inst, "fmi2SetString", vrs, values) }
    };
    // SAFETY: the caller's contract, passed on
    unsafe { setter(c, "fmi2SetString", vr, nvr, value, body) }
}
