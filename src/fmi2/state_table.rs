//! The FMI 2.0 co-simulation state table (spec §4.2.4, "Calling sequence"):
//! in which states each function that takes an `fmi2Component` may be
//! called. It is the one place the ABI layer decides "not allowed in this
//! state"; a refused call returns fmi2Error, logs the reason and changes
//! nothing. `fmi2Instantiate`, `fmi2GetTypesPlatform` and `fmi2GetVersion`
//! take no instance and are allowed always.
//!
//! States of the spec this library never enters: `stepInProgress` and
//! `stepCanceled` (fmi2DoStep is synchronous, never fmi2Pending) and
//! `stepFailed` (fmi2DoStep never returns fmi2Discard: a failed solver step
//! returns fmi2Error and enters `error`, see `Simulation::do_step`).

use crate::simulation::Phase;

/// A set of [`Phase`]s as bits.
pub type Mask = u8;

pub const fn bit(p: Phase) -> Mask {
    1 << p as u8
}

const INSTANTIATED: Mask = bit(Phase::Instantiated);
const INIT: Mask = bit(Phase::InitializationMode);
const STEP_COMPLETE: Mask = bit(Phase::StepComplete);
const STEP_FAILED: Mask = bit(Phase::StepFailed);
const TERMINATED: Mask = bit(Phase::Terminated);
const ERROR: Mask = bit(Phase::Error);

/// Every state but Fatal (the spec's column for fmi2FreeInstance).
const LIVE: Mask = INSTANTIATED | INIT | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;
const GET: Mask = INIT | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;
const SET: Mask = INSTANTIATED | INIT | STEP_COMPLETE;
const STATUS: Mask = STEP_COMPLETE | STEP_FAILED | TERMINATED;

/// The spec's table, one row per exported function with an instance.
pub const TABLE: &[(&str, Mask)] = &[
    ("fmi2FreeInstance", LIVE),
    ("fmi2SetDebugLogging", LIVE),
    ("fmi2SetupExperiment", INSTANTIATED),
    ("fmi2EnterInitializationMode", INSTANTIATED),
    ("fmi2ExitInitializationMode", INIT),
    ("fmi2Terminate", STEP_COMPLETE | STEP_FAILED),
    ("fmi2Reset", LIVE),
    ("fmi2GetReal", GET),
    ("fmi2GetInteger", GET),
    ("fmi2GetBoolean", GET),
    ("fmi2GetString", GET),
    ("fmi2SetReal", SET),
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
    ("fmi2SetRealInputDerivatives", SET),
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
];

/// The states in which `fname` is allowed (none for a name not in the table).
pub fn mask(fname: &str) -> Mask {
    TABLE
        .iter()
        .find(|(n, _)| *n == fname)
        .map_or(0, |(_, m)| *m)
}

pub fn allowed(fname: &str, phase: Phase) -> bool {
    mask(fname) & bit(phase) != 0
}

pub const ALL_PHASES: [Phase; 7] = [
    Phase::Instantiated,
    Phase::InitializationMode,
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
