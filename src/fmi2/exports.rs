//! The exported fmi2 functions (FMI 2.0 common + co-simulation API).

use super::instance::{log_raw, Instance, StateBox, INSTANCE_MAGIC, STATE_MAGIC};
use super::live::{self, Kind};
use super::types::*;
use crate::registry;
use crate::simulation::{CallError, Phase};
use libc::size_t;
use std::ffi::{CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The live instance behind `c`, or None for NULL / freed / foreign
/// pointers — decided by the registry of live handles before `c` is read.
unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    if !live::contains(Kind::Instance, c) {
        return None;
    }
    // SAFETY: `c` is a live instance this library allocated (in the registry)
    let inst = &mut *(c as *mut Instance);
    (inst.magic == INSTANCE_MAGIC).then_some(inst)
}

/// Common wrapper: resolve the instance, log the call, run, report errors.
fn call(
    c: fmi2Component,
    fname: &str,
    args: impl FnOnce() -> String,
    f: impl FnOnce(&mut Instance) -> Result<fmi2Status, CallError>,
) -> fmi2Status {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let Some(inst) = (unsafe { instance(c) }) else {
            return FMI2_ERROR;
        };
        if inst.slave.phase() == Phase::Fatal {
            return inst.error(&CallError::new(format!(
                "{fname}: the instance is in the Fatal state (an earlier call returned fmi2Fatal); only fmi2FreeInstance is allowed"
            )));
        }
        let log_calls = inst.category_enabled("logCalls");
        // the host's calls go to the recording too (getters are noise; setters describe themselves)
        let record = inst.recorder.is_some()
            && !(fname.starts_with("fmi2Get") && fname != "fmi2GetFMUstate")
            && fname != "fmi2SetReal"
            && fname != "fmi2DoStep";
        let text = (log_calls || record).then(|| format!("{fname}({})", args()));
        if let (true, Some(t)) = (log_calls, &text) {
            inst.log(FMI2_OK, "logCalls", t);
        }
        let status = match f(inst) {
            Ok(s) => s,
            Err(e) => {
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

fn status_name(s: fmi2Status) -> &'static str {
    match s {
        FMI2_OK => "fmi2OK",
        FMI2_WARNING => "fmi2Warning",
        FMI2_DISCARD => "fmi2Discard",
        FMI2_ERROR => "fmi2Error",
        FMI2_FATAL => "fmi2Fatal",
        _ => "fmi2Pending",
    }
}

unsafe fn opt_str(s: fmi2String) -> Option<String> {
    if s.is_null() {
        None
    } else {
        Some(CStr::from_ptr(s).to_string_lossy().into_owned())
    }
}

/// Borrow a C array; NULL is only allowed when `n == 0`.
unsafe fn slice<'a, T>(p: *const T, n: size_t, what: &str) -> Result<&'a [T], CallError> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(CallError::new(format!("{what} is NULL with n = {n}")));
    }
    Ok(std::slice::from_raw_parts(p, n))
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: size_t, what: &str) -> Result<&'a mut [T], CallError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(CallError::new(format!("{what} is NULL with n = {n}")));
    }
    Ok(std::slice::from_raw_parts_mut(p, n))
}

fn ok(r: Result<(), CallError>) -> Result<fmi2Status, CallError> {
    r.map(|_| FMI2_OK)
}

// ---------------------------------------------------------------- inquiry

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const fmi2Char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const fmi2Char {
    c"2.0".as_ptr()
}

// ---------------------------------------------------------------- lifecycle

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = visible;
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let callbacks = *functions;
        let name = opt_str(instanceName).unwrap_or_default();
        let c_name = CString::new(name.clone()).unwrap_or_default();
        let fail = |msg: String| {
            log_raw(&callbacks, &c_name, FMI2_ERROR, "logStatusError", &msg);
            std::ptr::null_mut()
        };
        if name.is_empty() {
            return fail("fmi2Instantiate: instanceName is NULL or empty".into());
        }
        if fmuType != FMI2_COSIMULATION {
            return fail(format!(
                "fmi2Instantiate: fmuType = {fmuType}: this FMU supports co-simulation (1) only"
            ));
        }
        let Some(guid) = opt_str(fmuGUID) else {
            return fail("fmi2Instantiate: fmuGUID is NULL".into());
        };
        let Some(entry) = registry::by_token(&guid) else {
            let known: Vec<String> = registry::models()
                .iter()
                .map(|m| format!("{} {}", m.name, (m.token)()))
                .collect();
            return fail(format!(
                "fmi2Instantiate: instantiation token {guid} matches no model of this binary ({}); the modelDescription.xml and the binary are from different builds",
                known.join(", ")
            ));
        };
        let resource_location = opt_str(fmuResourceLocation).unwrap_or_default();
        if !resource_location.is_empty() && !resource_location.starts_with("file:") {
            return fail(format!(
                "fmi2Instantiate: fmuResourceLocation '{resource_location}' is not a file: URI"
            ));
        }
        let on = loggingOn != FMI2_FALSE;
        let categories = super::instance::categories_when(on);
        let inst = Box::new(Instance {
            magic: INSTANCE_MAGIC,
            name,
            c_name,
            resource_location,
            callbacks,
            logging_on: on,
            categories,
            slave: (entry.make)(),
            string_buffer: Vec::new(),
            recorder: None,
        });
        inst.log(
            FMI2_OK,
            "logCalls",
            &format!(
                "fmi2Instantiate: {} '{}' (token {guid}), resources at '{}'",
                inst.slave.model_name(),
                inst.name,
                inst.resource_location
            ),
        );
        let c = Box::into_raw(inst) as fmi2Component;
        live::insert(Kind::Instance, c);
        c
    }));
    r.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Some(inst) = instance(c) {
            inst.close_recorder();
            inst.magic = 0;
            live::remove(Kind::Instance, c);
            // SAFETY: allocated by fmi2Instantiate as a Box<Instance>, taken
            // out of the registry above, so freed exactly once
            drop(Box::from_raw(c as *mut Instance));
        }
    }));
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    call(
        c,
        "fmi2SetDebugLogging",
        || format!("{loggingOn}, {nCategories}"),
        |inst| {
            if inst.slave.phase() == Phase::Fatal {
                return Err(CallError::new("fmi2SetDebugLogging in state Fatal"));
            }
            let cats = slice(categories, nCategories, "categories")?;
            let mut names = Vec::with_capacity(cats.len());
            for p in cats {
                match opt_str(*p) {
                    Some(s) => names.push(s),
                    None => return Err(CallError::new("fmi2SetDebugLogging: a category is NULL")),
                }
            }
            ok(inst.set_debug_logging(loggingOn != FMI2_FALSE, &names))
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    call(
        c,
        "fmi2SetupExperiment",
        || format!("{toleranceDefined}, {tolerance}, {startTime}, {stopTimeDefined}, {stopTime}"),
        |inst| {
            let tol = (toleranceDefined != FMI2_FALSE).then_some(tolerance);
            let stop = (stopTimeDefined != FMI2_FALSE).then_some(stopTime);
            ok(inst.slave.setup_experiment(tol, startTime, stop))
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2EnterInitializationMode", String::new, |inst| {
        ok(inst.slave.enter_initialization_mode())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2ExitInitializationMode", String::new, |inst| {
        inst.slave.exit_initialization_mode()?;
        inst.open_recorder();
        Ok(FMI2_OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2Terminate", String::new, |inst| {
        let r = inst.slave.terminate();
        inst.close_recorder();
        if r.is_ok() {
            if let Some(s) = inst.slave.solver_stats() {
                inst.log(
                    FMI2_OK,
                    "logSolver",
                    &format!(
                        "solver totals: {} accepted, {} rejected steps, {} RHS evaluations, {} Jacobians",
                        s.accepted, s.rejected, s.rhs_evals, s.jacobian_evals
                    ),
                );
            }
        }
        ok(r)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2Reset", String::new, |inst| {
        let r = inst.slave.reset();
        if r.is_ok() {
            inst.close_recorder();
        }
        ok(r)
    })
}

// ---------------------------------------------------------------- get / set

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Real,
) -> fmi2Status {
    call(
        c,
        "fmi2GetReal",
        || format!("nvr = {nvr}"),
        |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let out = slice_mut(value, nvr, "value")?;
            let vals = inst.slave.get_real(vrs)?;
            out.copy_from_slice(&vals);
            Ok(FMI2_OK)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Integer,
) -> fmi2Status {
    call(
        c,
        "fmi2GetInteger",
        || format!("nvr = {nvr}"),
        |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let _ = slice_mut(value, nvr, "value")?;
            match vrs.first() {
                None => Ok(FMI2_OK),
                Some(v) => Err(CallError::new(format!(
                    "fmi2GetInteger: value reference {v}: {} has no Integer variables",
                    inst.slave.model_name()
                ))),
            }
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call(
        c,
        "fmi2GetBoolean",
        || format!("nvr = {nvr}"),
        |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let out = slice_mut(value, nvr, "value")?;
            let vals = inst.slave.get_boolean(vrs)?;
            for (o, v) in out.iter_mut().zip(vals) {
                *o = if v { FMI2_TRUE } else { FMI2_FALSE };
            }
            Ok(FMI2_OK)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2String,
) -> fmi2Status {
    call(
        c,
        "fmi2GetString",
        || format!("nvr = {nvr}"),
        |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let out = slice_mut(value, nvr, "value")?;
            let vals = inst.slave.get_string(vrs)?;
            inst.string_buffer = vals
                .into_iter()
                .map(|s| CString::new(s.replace('\0', " ")).unwrap_or_default())
                .collect();
            for (o, s) in out.iter_mut().zip(inst.string_buffer.iter()) {
                *o = s.as_ptr();
            }
            Ok(FMI2_OK)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Real,
) -> fmi2Status {
    call(
        c,
        "fmi2SetReal",
        || {
            let v = slice(vr, nvr, "vr").unwrap_or(&[]);
            let x = slice(value, nvr, "value").unwrap_or(&[]);
            format!("vr = {v:?}, value = {x:?}")
        },
        |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let vals = slice(value, nvr, "value")?;
            let r = inst.slave.set_real(vrs, vals);
            if inst.recorder.is_some() {
                let vars = inst.slave.variables();
                let mut text = String::from("fmi2SetReal(");
                for (k, (v, x)) in vrs.iter().zip(vals).enumerate() {
                    let name = vars.get(*v as usize).map_or("?", |w| w.name);
                    if k > 0 {
                        text.push_str(", ");
                    }
                    text.push_str(&format!("{name} = {x}"));
                }
                text.push_str(if r.is_ok() {
                    ") -> fmi2OK"
                } else {
                    ") -> fmi2Error"
                });
                inst.record_text(if r.is_ok() { "TRACE" } else { "WARN" }, text);
            }
            ok(r)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Integer,
) -> fmi2Status {
    call(
        c,
        "fmi2SetInteger",
        || format!("nvr = {nvr}"),
        |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let _ = slice(value, nvr, "value")?;
            match vrs.first() {
                None => Ok(FMI2_OK),
                Some(v) => Err(CallError::new(format!(
                    "fmi2SetInteger: value reference {v}: {} has no Integer variables",
                    inst.slave.model_name()
                ))),
            }
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Boolean,
) -> fmi2Status {
    call(
        c,
        "fmi2SetBoolean",
        || format!("nvr = {nvr}"),
        |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let vals: Vec<bool> = slice(value, nvr, "value")?
                .iter()
                .map(|b| *b != FMI2_FALSE)
                .collect();
            ok(inst.slave.set_boolean(vrs, &vals))
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2String,
) -> fmi2Status {
    call(
        c,
        "fmi2SetString",
        || format!("nvr = {nvr}"),
        |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let ptrs = slice(value, nvr, "value")?;
            let mut vals = Vec::with_capacity(ptrs.len());
            for p in ptrs {
                vals.push(
                    opt_str(*p).ok_or_else(|| CallError::new("fmi2SetString: a value is NULL"))?,
                );
            }
            ok(inst.slave.set_string(vrs, &vals))
        },
    )
}

// ---------------------------------------------------------------- FMU state

unsafe fn state_box<'a>(s: fmi2FMUstate) -> Result<&'a mut StateBox, CallError> {
    if s.is_null() {
        return Err(CallError::new("FMU state is NULL"));
    }
    if !live::contains(Kind::State, s) {
        return Err(CallError::new(
            "pointer is not a live FMU state of this library (freed, or never given out)",
        ));
    }
    // SAFETY: a live StateBox this library allocated (in the registry)
    let b = &mut *(s as *mut StateBox);
    if b.magic != STATE_MAGIC {
        return Err(CallError::new(
            "pointer is not an FMU state of this library",
        ));
    }
    Ok(b)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    call(c, "fmi2GetFMUstate", String::new, |inst| {
        if FMUstate.is_null() {
            return Err(CallError::new("fmi2GetFMUstate: FMUstate is NULL"));
        }
        let data = inst.slave.get_state()?;
        if (*FMUstate).is_null() {
            let b = Box::new(StateBox {
                magic: STATE_MAGIC,
                model: inst.slave.model_name(),
                data,
            });
            *FMUstate = Box::into_raw(b) as fmi2FMUstate;
            live::insert(Kind::State, *FMUstate);
        } else {
            // overwrite the state the host passes back in
            let b = state_box(*FMUstate)?;
            b.model = inst.slave.model_name();
            b.data = data;
        }
        Ok(FMI2_OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    call(c, "fmi2SetFMUstate", String::new, |inst| {
        let b = state_box(FMUstate)?;
        ok(inst.slave.set_state(b.data.as_ref()))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    call(c, "fmi2FreeFMUstate", String::new, |_inst| {
        if FMUstate.is_null() {
            return Err(CallError::new("fmi2FreeFMUstate: FMUstate is NULL"));
        }
        if (*FMUstate).is_null() {
            return Ok(FMI2_OK);
        }
        let b = state_box(*FMUstate)?;
        b.magic = 0;
        live::remove(Kind::State, *FMUstate);
        // SAFETY: a live StateBox (checked above), out of the registry now
        drop(Box::from_raw(*FMUstate as *mut StateBox));
        *FMUstate = std::ptr::null_mut();
        Ok(FMI2_OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    call(c, "fmi2SerializedFMUstateSize", String::new, |inst| {
        if size.is_null() {
            return Err(CallError::new("fmi2SerializedFMUstateSize: size is NULL"));
        }
        let b = state_box(FMUstate)?;
        *size = inst.slave.serialize_state(b.data.as_ref())?.len();
        Ok(FMI2_OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    call(
        c,
        "fmi2SerializeFMUstate",
        || format!("size = {size}"),
        |inst| {
            let b = state_box(FMUstate)?;
            let bytes = inst.slave.serialize_state(b.data.as_ref())?;
            if bytes.len() > size {
                return Err(CallError::new(format!(
                    "fmi2SerializeFMUstate: buffer of {size} bytes, state needs {}",
                    bytes.len()
                )));
            }
            let out = slice_mut(serializedState as *mut u8, bytes.len(), "serializedState")?;
            out.copy_from_slice(&bytes);
            Ok(FMI2_OK)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: size_t,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    call(
        c,
        "fmi2DeSerializeFMUstate",
        || format!("size = {size}"),
        |inst| {
            if FMUstate.is_null() {
                return Err(CallError::new("fmi2DeSerializeFMUstate: FMUstate is NULL"));
            }
            let bytes = slice(serializedState as *const u8, size, "serializedState")?;
            let data = inst.slave.deserialize_state(bytes)?;
            if (*FMUstate).is_null() {
                let b = Box::new(StateBox {
                    magic: STATE_MAGIC,
                    model: inst.slave.model_name(),
                    data,
                });
                *FMUstate = Box::into_raw(b) as fmi2FMUstate;
                live::insert(Kind::State, *FMUstate);
            } else {
                let b = state_box(*FMUstate)?;
                b.data = data;
            }
            Ok(FMI2_OK)
        },
    )
}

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
    let _ = (
        vUnknown_ref,
        nUnknown,
        vKnown_ref,
        nKnown,
        dvKnown,
        dvUnknown,
    );
    call(c, "fmi2GetDirectionalDerivative", String::new, |_| {
        Err(CallError::new(
            "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative = false)",
        ))
    })
}

// ---------------------------------------------------------------- co-simulation

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    call(
        c,
        "fmi2SetRealInputDerivatives",
        || format!("nvr = {nvr}"),
        |inst| {
            let vrs = slice(vr, nvr, "vr")?;
            let orders = slice(order, nvr, "order")?;
            let vals = slice(value, nvr, "value")?;
            ok(inst.slave.set_real_input_derivatives(vrs, orders, vals))
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let _ = (vr, order, value);
    call(
        c,
        "fmi2GetRealOutputDerivatives",
        || format!("nvr = {nvr}"),
        |_| {
            Err(CallError::new(
                "fmi2GetRealOutputDerivatives: not provided (maxOutputDerivativeOrder = 0)",
            ))
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    call(
        c,
        "fmi2DoStep",
        || format!("t = {currentCommunicationPoint:.6}, h = {communicationStepSize:e}"),
        |inst| {
            #[cfg(test)]
            if super::live::tests::PANIC_IN_STEP.swap(false, std::sync::atomic::Ordering::SeqCst) {
                panic!("injected fault in fmi2DoStep");
            }
            let before = inst.slave.solver_stats();
            let events = inst
                .slave
                .do_step(currentCommunicationPoint, communicationStepSize)?;
            inst.events(&events);
            if inst.recorder.is_some() {
                let t = inst.slave.time();
                if let Some(r) = inst.recorder.as_mut() {
                    r.do_step_call(currentCommunicationPoint, communicationStepSize, "fmi2OK");
                    for e in &events {
                        r.event(t, e.message.clone());
                    }
                }
                inst.record_step(before);
            }
            if inst.category_enabled("logSolver") {
                if let (Some(a), Some(b)) = (before, inst.slave.solver_stats()) {
                    let d = b.since(&a);
                    inst.log(
                        FMI2_OK,
                        "logSolver",
                        &format!(
                            "t = {}: {} steps accepted, {} rejected, {} RHS evaluations, last h = {:.3e} s",
                            inst.slave.time(),
                            d.accepted,
                            d.rejected,
                            d.rhs_evals,
                            d.last_h
                        ),
                    );
                }
            }
            Ok(FMI2_OK)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2CancelStep", String::new, |_| {
        Err(CallError::new(
            "fmi2CancelStep: steps are synchronous, there is no step in progress",
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    let _ = value;
    call(
        c,
        "fmi2GetStatus",
        || format!("{s}"),
        |_| {
            Err(CallError::new(format!(
            "fmi2GetStatus({s}): no asynchronous step is pending (fmi2DoStep never returns fmi2Pending)"
        )))
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    call(
        c,
        "fmi2GetRealStatus",
        || format!("{s}"),
        |inst| {
            if value.is_null() {
                return Err(CallError::new("fmi2GetRealStatus: value is NULL"));
            }
            if s != FMI2_LAST_SUCCESSFUL_TIME {
                return Err(CallError::new(format!(
                "fmi2GetRealStatus: status kind {s} is not a Real status (only fmi2LastSuccessfulTime)"
            )));
            }
            *value = inst.slave.time();
            Ok(FMI2_OK)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let _ = value;
    call(
        c,
        "fmi2GetIntegerStatus",
        || format!("{s}"),
        |_| {
            Err(CallError::new(format!(
                "fmi2GetIntegerStatus: status kind {s} has no Integer value"
            )))
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call(
        c,
        "fmi2GetBooleanStatus",
        || format!("{s}"),
        |_inst| {
            if value.is_null() {
                return Err(CallError::new("fmi2GetBooleanStatus: value is NULL"));
            }
            if s != FMI2_TERMINATED {
                return Err(CallError::new(format!(
                "fmi2GetBooleanStatus: status kind {s} is not a Boolean status (only fmi2Terminated)"
            )));
            }
            *value = FMI2_FALSE;
            Ok(FMI2_OK)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    let _ = value;
    call(
        c,
        "fmi2GetStringStatus",
        || format!("{s}"),
        |_| {
            Err(CallError::new(format!(
                "fmi2GetStringStatus({s}): no asynchronous step is pending"
            )))
        },
    )
}

// silence unused-constant warnings for the kinds only documented here
const _: [fmi2StatusKind; 2] = [FMI2_DO_STEP_STATUS, FMI2_PENDING_STATUS];
const _: fmi2Status = FMI2_DISCARD;
