//! FMU states: get/set/free, serialisation, and the (unprovided)
//! directional derivatives. An `fmi2FMUstate` is a `Box<StateBox>` known to
//! the registry of live handles until fmi2FreeFMUstate.

use super::call::{call, ok, slice, slice_mut};
use super::instance::{Instance, StateBox, STATE_MAGIC};
use super::live::{self, Kind};
use super::types::*;
use crate::simulation::CallError;
use libc::size_t;
use std::any::Any;

/// The live state behind `s`, refused unless the registry knows it.
///
/// # Safety
/// The reference is used within one exported call; fmi2FreeFMUstate takes
/// the handle out of the registry before freeing it.
pub(crate) unsafe fn state_box<'a>(s: fmi2FMUstate) -> Result<&'a mut StateBox, CallError> {
    if s.is_null() {
        return Err(CallError::new("FMU state is NULL"));
    }
    if !live::contains(Kind::State, s) {
        return Err(CallError::new(
            "pointer is not a live FMU state of this library (freed, or never given out)",
        ));
    }
    // SAFETY: in the registry, so a Box<StateBox> this library allocated
    // and has not freed
    let b = unsafe { &mut *(s as *mut StateBox) };
    if b.magic != STATE_MAGIC {
        return Err(CallError::new(
            "pointer is not an FMU state of this library",
        ));
    }
    Ok(b)
}

/// Store `data` into `*slot`: a new state when `*slot` is NULL, else the
/// host's existing state is overwritten (FMI 2.0 §2.1.8).
///
/// # Safety
/// `slot` is non-NULL and writable.
pub(crate) unsafe fn put_state(
    slot: *mut fmi2FMUstate,
    model: &'static str,
    data: Box<dyn Any + Send>,
) -> Result<(), CallError> {
    // SAFETY: non-NULL and writable by the caller's contract
    let current = unsafe { *slot };
    if current.is_null() {
        let b = Box::new(StateBox {
            magic: STATE_MAGIC,
            model,
            data,
        });
        let p = Box::into_raw(b) as fmi2FMUstate;
        live::insert(Kind::State, p);
        // SAFETY: as above
        unsafe { *slot = p };
    } else {
        // SAFETY: registry-checked inside
        let b = unsafe { state_box(current) }?;
        b.model = model;
        b.data = data;
    }
    Ok(())
}

// The bodies, shared with the FMI 3.0 exports (`crate::fmi3::fmu_state`);
// `fname` names the exported function in messages.

/// # Safety
/// `slot` is NULL (refused) or points to a writable state handle.
pub(crate) unsafe fn get_fmu_state(
    inst: &mut Instance,
    fname: &str,
    slot: *mut fmi2FMUstate,
) -> Result<fmi2Status, CallError> {
    if slot.is_null() {
        return Err(CallError::new(format!("{fname}: FMUstate is NULL")));
    }
    let data = inst.slave.get_state()?;
    // SAFETY: non-NULL, the host's slot
    unsafe { put_state(slot, inst.slave.model_name(), data) }?;
    Ok(FMI2_OK)
}

/// # Safety
/// Any `state` (registry-checked).
pub(crate) unsafe fn set_fmu_state(
    inst: &mut Instance,
    state: fmi2FMUstate,
) -> Result<fmi2Status, CallError> {
    // SAFETY: registry-checked inside
    let b = unsafe { state_box(state) }?;
    ok(inst.slave.set_state(b.data.as_ref()))
}

/// # Safety
/// `slot` is NULL (refused) or points to a state handle.
pub(crate) unsafe fn free_fmu_state(
    fname: &str,
    slot: *mut fmi2FMUstate,
) -> Result<fmi2Status, CallError> {
    if slot.is_null() {
        return Err(CallError::new(format!("{fname}: FMUstate is NULL")));
    }
    // SAFETY: non-NULL, the host's slot
    let s = unsafe { *slot };
    if s.is_null() {
        return Ok(FMI2_OK);
    }
    // SAFETY: registry-checked inside
    let b = unsafe { state_box(s) }?;
    b.magic = 0;
    live::remove(Kind::State, s);
    // SAFETY: a live Box<StateBox> (checked above), out of the registry
    // now, so freed exactly once; the host's slot is cleared
    unsafe {
        drop(Box::from_raw(s as *mut StateBox));
        *slot = std::ptr::null_mut();
    }
    Ok(FMI2_OK)
}

/// # Safety
/// `size` is NULL (refused) or writable.
pub(crate) unsafe fn serialized_size(
    inst: &mut Instance,
    fname: &str,
    state: fmi2FMUstate,
    size: *mut size_t,
) -> Result<fmi2Status, CallError> {
    if size.is_null() {
        return Err(CallError::new(format!("{fname}: size is NULL")));
    }
    // SAFETY: registry-checked inside
    let b = unsafe { state_box(state) }?;
    let n = inst.slave.serialize_state(b.data.as_ref())?.len();
    // SAFETY: non-NULL and writable by the caller's contract
    unsafe { *size = n };
    Ok(FMI2_OK)
}

/// # Safety
/// `buffer` points to `size` writable bytes.
pub(crate) unsafe fn serialize(
    inst: &mut Instance,
    fname: &str,
    state: fmi2FMUstate,
    buffer: *mut u8,
    size: size_t,
) -> Result<fmi2Status, CallError> {
    // SAFETY: registry-checked inside
    let b = unsafe { state_box(state) }?;
    let bytes = inst.slave.serialize_state(b.data.as_ref())?;
    if bytes.len() > size {
        return Err(CallError::new(format!(
            "{fname}: buffer of {size} bytes, state needs {}",
            bytes.len()
        )));
    }
    // SAFETY: at least `bytes.len()` <= `size` writable bytes
    let out = unsafe { slice_mut(buffer, bytes.len(), "serializedState") }?;
    out.copy_from_slice(&bytes);
    Ok(FMI2_OK)
}

/// # Safety
/// `bytes` points to `size` bytes (untrusted: checked and decoded with a
/// limit); `slot` is NULL (refused) or writable.
pub(crate) unsafe fn deserialize(
    inst: &mut Instance,
    fname: &str,
    bytes: *const u8,
    size: size_t,
    slot: *mut fmi2FMUstate,
) -> Result<fmi2Status, CallError> {
    if slot.is_null() {
        return Err(CallError::new(format!("{fname}: FMUstate is NULL")));
    }
    // SAFETY: `size` readable bytes by the caller's contract
    let data = inst
        .slave
        .deserialize_state(unsafe { slice(bytes, size, "serializedState") }?)?;
    // SAFETY: non-NULL, the host's slot
    unsafe { put_state(slot, inst.slave.model_name(), data) }?;
    Ok(FMI2_OK)
}

/// # Safety
/// `FMUstate` is NULL (refused) or points to a writable `fmi2FMUstate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = "fmi2GetFMUstate";
    // SAFETY: the caller's contract, passed on
    call(c, f, String::new, |inst| unsafe {
        get_fmu_state(inst, f, FMUstate)
    })
}

/// # Safety
/// Any pointers (registry-checked).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    // SAFETY: registry-checked inside
    call(c, "fmi2SetFMUstate", String::new, |inst| unsafe {
        set_fmu_state(inst, FMUstate)
    })
}

/// # Safety
/// `FMUstate` is NULL (refused) or points to a writable `fmi2FMUstate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = "fmi2FreeFMUstate";
    // SAFETY: the caller's contract, passed on
    call(c, f, String::new, |_| unsafe {
        free_fmu_state(f, FMUstate)
    })
}

/// # Safety
/// `size` is NULL (refused) or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    let f = "fmi2SerializedFMUstateSize";
    // SAFETY: the caller's contract, passed on
    call(c, f, String::new, |inst| unsafe {
        serialized_size(inst, f, FMUstate, size)
    })
}

/// # Safety
/// `serializedState` points to `size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    let f = "fmi2SerializeFMUstate";
    let buf = serializedState as *mut u8;
    // SAFETY: the caller's contract, passed on
    call(
        c,
        f,
        || format!("size = {size}"),
        |inst| unsafe { serialize(inst, f, FMUstate, buf, size) },
    )
}

/// # Safety
/// `serializedState` points to `size` bytes; `FMUstate` is NULL (refused)
/// or points to a writable `fmi2FMUstate`. The bytes themselves are
/// untrusted: checked (magic, version, token, checksum) and decoded with a
/// size limit.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: size_t,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = "fmi2DeSerializeFMUstate";
    let bytes = serializedState as *const u8;
    // SAFETY: the caller's contract, passed on
    call(
        c,
        f,
        || format!("size = {size}"),
        |inst| unsafe { deserialize(inst, f, bytes, size, FMUstate) },
    )
}

/// # Safety
/// `vUnknown_ref` and `dvUnknown` point to `nUnknown` values, `vKnown_ref`
/// and `dvKnown` to `nKnown` (each may be NULL when its count is 0).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: size_t,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: size_t,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let f = "fmi2GetDirectionalDerivative";
    call(
        c,
        f,
        || format!("nUnknown = {nUnknown}, nKnown = {nKnown}"),
        |inst| {
            // SAFETY: the arrays and their lengths by the caller's contract
            let (unknowns, knowns, seed, out) = unsafe {
                (
                    slice(vUnknown_ref, nUnknown, "vUnknown_ref")?,
                    slice(vKnown_ref, nKnown, "vKnown_ref")?,
                    slice(dvKnown, nKnown, "dvKnown")?,
                    slice_mut(dvUnknown, nUnknown, "dvUnknown")?,
                )
            };
            let d = inst
                .slave
                .directional_derivative(f, unknowns, knowns, seed)?;
            out.copy_from_slice(&d);
            Ok(FMI2_OK)
        },
    )
}
