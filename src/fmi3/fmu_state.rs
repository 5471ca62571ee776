//! FMI 3.0 FMU states: the same state objects and byte format as FMI 2.0
//! (a state of an FMI 2.0 instance of the same model and interface kind is
//! accepted too: it is the same simulation state).

use super::types::*;
use crate::fmi2::call::{call, ok, slice, slice_mut};
use crate::fmi2::fmu_state::{put_state, state_box};
use crate::fmi2::instance::StateBox;
use crate::fmi2::live::{self, Kind};
use crate::fmi2::types::FMI2_OK;
use crate::simulation::CallError;
use libc::size_t;

/// # Safety
/// `FMUState` is NULL (refused) or points to a writable state handle.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    call(instance, "fmi3GetFMUState", String::new, |inst| {
        if FMUState.is_null() {
            return Err(CallError::new("fmi3GetFMUState: FMUState is NULL"));
        }
        let data = inst.slave.get_state()?;
        // SAFETY: non-NULL, the host's slot
        unsafe { put_state(FMUState, inst.slave.model_name(), data) }?;
        Ok(FMI2_OK)
    })
}

/// # Safety
/// Any pointers (registry-checked).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    call(instance, "fmi3SetFMUState", String::new, |inst| {
        // SAFETY: registry-checked inside
        let b = unsafe { state_box(FMUState) }?;
        ok(inst.slave.set_state(b.data.as_ref()))
    })
}

/// # Safety
/// `FMUState` is NULL (refused) or points to a state handle.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    call(instance, "fmi3FreeFMUState", String::new, |_inst| {
        if FMUState.is_null() {
            return Err(CallError::new("fmi3FreeFMUState: FMUState is NULL"));
        }
        // SAFETY: non-NULL, the host's slot
        let s = unsafe { *FMUState };
        if s.is_null() {
            return Ok(FMI2_OK);
        }
        // SAFETY: registry-checked inside
        let b = unsafe { state_box(s) }?;
        b.magic = 0;
        live::remove(Kind::State, s);
        // SAFETY: a live Box<StateBox>, out of the registry now: freed once
        unsafe {
            drop(Box::from_raw(s as *mut StateBox));
            *FMUState = std::ptr::null_mut();
        }
        Ok(FMI2_OK)
    })
}

/// # Safety
/// `size` is NULL (refused) or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut size_t,
) -> fmi3Status {
    call(
        instance,
        "fmi3SerializedFMUStateSize",
        String::new,
        |inst| {
            if size.is_null() {
                return Err(CallError::new("fmi3SerializedFMUStateSize: size is NULL"));
            }
            // SAFETY: registry-checked inside
            let b = unsafe { state_box(FMUState) }?;
            let n = inst.slave.serialize_state(b.data.as_ref())?.len();
            // SAFETY: non-NULL and writable
            unsafe { *size = n };
            Ok(FMI2_OK)
        },
    )
}

/// # Safety
/// `serializedState` points to `size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: size_t,
) -> fmi3Status {
    call(
        instance,
        "fmi3SerializeFMUState",
        || format!("size = {size}"),
        |inst| {
            // SAFETY: registry-checked inside
            let b = unsafe { state_box(FMUState) }?;
            let bytes = inst.slave.serialize_state(b.data.as_ref())?;
            if bytes.len() > size {
                return Err(CallError::new(format!(
                    "fmi3SerializeFMUState: buffer of {size} bytes, state needs {}",
                    bytes.len()
                )));
            }
            // SAFETY: at least bytes.len() <= size writable bytes
            let out = unsafe { slice_mut(serializedState, bytes.len(), "serializedState") }?;
            out.copy_from_slice(&bytes);
            Ok(FMI2_OK)
        },
    )
}

/// # Safety
/// `serializedState` points to `size` bytes (untrusted: checked and
/// decoded with a limit); `FMUState` NULL (refused) or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: size_t,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    call(
        instance,
        "fmi3DeserializeFMUState",
        || format!("size = {size}"),
        |inst| {
            if FMUState.is_null() {
                return Err(CallError::new("fmi3DeserializeFMUState: FMUState is NULL"));
            }
            // SAFETY: `size` readable bytes
            let bytes = unsafe { slice(serializedState, size, "serializedState") }?;
            let data = inst.slave.deserialize_state(bytes)?;
            // SAFETY: non-NULL, the host's slot
            unsafe { put_state(FMUState, inst.slave.model_name(), data) }?;
            Ok(FMI2_OK)
        },
    )
}
