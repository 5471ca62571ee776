//! The FMI 2.0 state tables (co-simulation §4.2.4, Model Exchange §3.2.3),
//! merged: in which states each function that takes an `fmi2Component` may
//! be called (a co-simulation instance never enters the ME states and vice
//! versa; a function of the other interface is refused by the call wrapper,
//! see [`interface`]). It is the one place the ABI layer decides "not allowed in this
//! state"; a refused call returns fmi2Error, logs the reason and changes
//! nothing. `fmi2Instantiate`, `fmi2GetTypesPlatform` and `fmi2GetVersion`
//! take no instance and are allowed always.
//!
//! States of the spec this library never enters: `stepInProgress` and
//! `stepCanceled` (fmi2DoStep is synchronous, never fmi2Pending) and
//! `stepFailed` (fmi2DoStep never returns fmi2Discard: a failed solver step
//! returns fmi2Error and enters `error`, see `Simulation::do_step`).

use crate::simulation::{Kind, Phase};

/// A set of [`Phase`]s as bits.
pub type Mask = u16;

pub const fn bit(p: Phase) -> Mask {
    1 << p as u8
}

const INSTANTIATED: Mask = bit(Phase::Instantiated);
const INIT: Mask = bit(Phase::InitializationMode);
const STEP_COMPLETE: Mask = bit(Phase::StepComplete);
const STEP_FAILED: Mask = bit(Phase::StepFailed);
const TERMINATED: Mask = bit(Phase::Terminated);
const ERROR: Mask = bit(Phase::Error);
const EVENT: Mask = bit(Phase::EventMode);
const CONTINUOUS: Mask = bit(Phase::ContinuousTimeMode);

/// Every state but Fatal (the spec's column for fmi2FreeInstance).
const LIVE: Mask =
    INSTANTIATED | INIT | EVENT | CONTINUOUS | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;
const GET: Mask = INIT | EVENT | CONTINUOUS | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;
const SET_REAL: Mask = INSTANTIATED | INIT | EVENT | CONTINUOUS | STEP_COMPLETE;
const SET: Mask = INSTANTIATED | INIT | EVENT | STEP_COMPLETE;
const ME_READ: Mask = INIT | EVENT | CONTINUOUS | TERMINATED | ERROR;
const STATUS: Mask = STEP_COMPLETE | STEP_FAILED | TERMINATED;

/// The spec's table, one row per exported function with an instance.
pub const TABLE: &[(&str, Mask)] = &[
    ("fmi2FreeInstance", LIVE),
    ("fmi2SetDebugLogging", LIVE),
    ("fmi2SetupExperiment", INSTANTIATED),
    ("fmi2EnterInitializationMode", INSTANTIATED),
    ("fmi2ExitInitializationMode", INIT),
    (
        "fmi2Terminate",
        EVENT | CONTINUOUS | STEP_COMPLETE | STEP_FAILED,
    ),
    ("fmi2Reset", LIVE),
    ("fmi2GetReal", GET),
    ("fmi2GetInteger", GET),
    ("fmi2GetBoolean", GET),
    ("fmi2GetString", GET),
    ("fmi2SetReal", SET_REAL),
    ("fmi2SetInteger", SET),
    ("fmi2SetBoolean", SET),
    ("fmi2SetString", SET),
    ("fmi2GetFMUstate", LIVE),
    ("fmi2SetFMUstate", LIVE),
    ("fmi2FreeFMUstate", LIVE),
    ("fmi2SerializedFMUstateSize", LIVE),
    ("fmi2SerializeFMUstate", LIVE),
    ("fmi2DeSerializeFMUstate", LIVE),
    ("fmi2GetDirectionalDerivative", GET),
    // co-simulation
    (
        "fmi2SetRealInputDerivatives",
        INSTANTIATED | INIT | STEP_COMPLETE,
    ),
    (
        "fmi2GetRealOutputDerivatives",
        STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR,
    ),
    ("fmi2DoStep", STEP_COMPLETE),
    // only while an asynchronous step is in progress, which never happens here
    ("fmi2CancelStep", 0),
    ("fmi2GetStatus", STATUS),
    ("fmi2GetRealStatus", STATUS),
    ("fmi2GetIntegerStatus", STATUS),
    ("fmi2GetBooleanStatus", STATUS),
    ("fmi2GetStringStatus", STATUS),
    // Model Exchange
    ("fmi2EnterEventMode", EVENT | CONTINUOUS),
    ("fmi2NewDiscreteStates", EVENT),
    ("fmi2EnterContinuousTimeMode", EVENT),
    ("fmi2CompletedIntegratorStep", CONTINUOUS),
    ("fmi2SetTime", EVENT | CONTINUOUS),
    ("fmi2SetContinuousStates", CONTINUOUS),
    ("fmi2GetEventIndicators", ME_READ),
    ("fmi2GetContinuousStates", ME_READ),
    ("fmi2GetDerivatives", ME_READ),
    (
        "fmi2GetNominalsOfContinuousStates",
        INSTANTIATED | EVENT | CONTINUOUS | TERMINATED | ERROR,
    ),
];

/// The functions of one interface only; every other row is common.
const CO_SIMULATION_ONLY: &[&str] = &[
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];
const MODEL_EXCHANGE_ONLY: &[&str] = &[
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetNominalsOfContinuousStates",
];

/// The interface `fname` belongs to, None for the common functions.
/// FMI 3.0 functions whose rule differs from their FMI 2.0 row: the
/// co-simulation Event Mode (`eventModeUsed`, FMI 3.0 §4.2) is entered from
/// Step Mode, updated and left with fmi3EnterStepMode; the mask and the
/// interface (None = both) replace the mapped row's.
const FMI3_ROWS: &[(&str, Mask, Option<Kind>)] = &[
    (
        "fmi3EnterEventMode",
        EVENT | CONTINUOUS | STEP_COMPLETE,
        None,
    ),
    ("fmi3UpdateDiscreteStates", EVENT, None),
    ("fmi3EnterStepMode", EVENT, Some(Kind::CoSimulation)),
];

/// The FMI 2.0 rows of the value getters: their FMI 3.0 counterparts
/// (`fmi3Get{VariableType}`) also read start values in Instantiated
/// (FMI 3.0 §2.3.2).
const VALUE_GETTERS: [&str; 4] = [
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
];

fn fmi3_row(fname: &str) -> Option<&'static (&'static str, Mask, Option<Kind>)> {
    FMI3_ROWS.iter().find(|(n, _, _)| *n == fname)
}

pub fn interface(fname: &str) -> Option<Kind> {
    if let Some((_, _, kind)) = fmi3_row(fname) {
        return *kind;
    }
    let fname = row(fname);
    if CO_SIMULATION_ONLY.contains(&fname) {
        Some(Kind::CoSimulation)
    } else if MODEL_EXCHANGE_ONLY.contains(&fname) {
        Some(Kind::ModelExchange)
    } else {
        None
    }
}

/// The row of the table that decides for `fname`: its own for an FMI 2.0
/// function; for an FMI 3.0 one the row of its FMI 2.0 counterpart (FMI
/// 3.0 keeps the states this FMU enters: step mode is `stepComplete`);
/// FMI 3.0 functions without one (inquiries, the clock and interval
/// functions this FMU refuses in their bodies) take the `fmi2FreeInstance`
/// row: every state but Fatal.
pub fn row(fname: &str) -> &str {
    let Some(rest) = fname.strip_prefix("fmi3") else {
        return fname;
    };
    let same = match rest {
        "GetFloat64" | "GetFloat32" => "GetReal",
        "SetFloat64" | "SetFloat32" => "SetReal",
        "GetInt8" | "GetUInt8" | "GetInt16" | "GetUInt16" | "GetInt32" | "GetUInt32"
        | "GetInt64" | "GetUInt64" => "GetInteger",
        "SetInt8" | "SetUInt8" | "SetInt16" | "SetUInt16" | "SetInt32" | "SetUInt32"
        | "SetInt64" | "SetUInt64" => "SetInteger",
        "GetBinary" => "GetString",
        "SetBinary" => "SetString",
        "GetFMUState" => "GetFMUstate",
        "SetFMUState" => "SetFMUstate",
        "FreeFMUState" => "FreeFMUstate",
        "SerializedFMUStateSize" => "SerializedFMUstateSize",
        "SerializeFMUState" => "SerializeFMUstate",
        "DeserializeFMUState" => "DeSerializeFMUstate",
        "GetAdjointDerivative" => "GetDirectionalDerivative",
        "UpdateDiscreteStates" => "NewDiscreteStates",
        "GetContinuousStateDerivatives" => "GetDerivatives",
        "GetOutputDerivatives" => "GetRealOutputDerivatives",
        "EnterStepMode" => "DoStep",
        other => other,
    };
    // the table's own name (no allocation on the call path)
    TABLE
        .iter()
        .map(|(n, _)| *n)
        .find(|n| n.strip_prefix("fmi2") == Some(same))
        .unwrap_or("fmi2FreeInstance")
}

/// The states in which `fname` is allowed (none for a name not in the table).
pub fn mask(fname: &str) -> Mask {
    if let Some((_, m, _)) = fmi3_row(fname) {
        return *m;
    }
    let r = row(fname);
    let m = TABLE.iter().find(|(n, _)| *n == r).map_or(0, |(_, m)| *m);
    if fname.starts_with("fmi3") && VALUE_GETTERS.contains(&r) {
        m | INSTANTIATED
    } else {
        m
    }
}

pub fn allowed(fname: &str, phase: Phase) -> bool {
    mask(fname) & bit(phase) != 0
}

pub const ALL_PHASES: [Phase; 9] = [
    Phase::Instantiated,
    Phase::InitializationMode,
    Phase::EventMode,
    Phase::ContinuousTimeMode,
    Phase::StepComplete,
    Phase::StepFailed,
    Phase::Terminated,
    Phase::Error,
    Phase::Fatal,
];

/// The spec's name of a state.
pub fn phase_name(p: Phase) -> &'static str {
    match p {
        Phase::Instantiated => "instantiated",
        Phase::InitializationMode => "initializationMode",
        Phase::StepComplete => "stepComplete",
        Phase::StepFailed => "stepFailed",
        Phase::Terminated => "terminated",
        Phase::Error => "error",
        Phase::Fatal => "fatal",
        Phase::EventMode => "eventMode",
        Phase::ContinuousTimeMode => "continuousTimeMode",
    }
}

/// The allowed states of `fname`, for messages.
pub fn allowed_names(fname: &str) -> String {
    let names: Vec<&str> = ALL_PHASES
        .iter()
        .filter(|p| allowed(fname, **p))
        .map(|p| phase_name(*p))
        .collect();
    if names.is_empty() {
        "no state this FMU enters (stepInProgress: steps are synchronous)".into()
    } else {
        names.join(", ")
    }
}
