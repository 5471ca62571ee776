//! The trait every model implements, independent of FMI.

#![forbid(unsafe_code)]

use crate::solver::SolverStats;
use crate::variables::{Store, Value, Var};
use serde::{de::DeserializeOwned, Serialize};

/// Severity of a model event reported to the host's logger.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    Info,
    Warning,
}

/// A physical or numerical event found during a step (end stop, clamp…).
#[derive(Clone, Debug, PartialEq)]
pub struct Event {
    pub severity: Severity,
    /// Log category: one of the model's declared categories.
    pub category: &'static str,
    pub message: String,
}

impl Event {
    pub fn warning(message: impl Into<String>) -> Self {
        Event {
            severity: Severity::Warning,
            category: "logEvents",
            message: message.into(),
        }
    }
    pub fn info(category: &'static str, message: impl Into<String>) -> Self {
        Event {
            severity: Severity::Info,
            category,
            message: message.into(),
        }
    }
}

/// A simulation model: a variable table, parameters read from the store at
/// initialisation, a state integrated by `do_step`, outputs written back.
pub trait Model: Sized + Clone + Serialize + DeserializeOwned + Send + 'static {
    /// FMI `modelIdentifier` and `modelName`.
    const NAME: &'static str;
    /// One line on what the model is.
    const DESCRIPTION: &'static str;
    /// The variable table (row index = value reference).
    const VARIABLES: &'static [Var];
    /// DefaultExperiment.
    const STOP_TIME: f64;
    const STEP_SIZE: f64;
    /// The inputs the model interpolates over a step with their first
    /// derivative (from fmi2SetRealInputDerivatives, else the slope since
    /// the last communication point). Empty = inputs held over a step:
    /// `canInterpolateInputs="false"` and derivatives are refused.
    const INTERPOLATED_INPUTS: &'static [u32] = &[];
    /// Physics and parameter notes for the generated documentation (HTML).
    const DOC_HTML: &'static str;

    /// Generated documentation (HTML) computed from the default parameters,
    /// e.g. reproduced paper coefficients.
    fn doc_generated() -> String {
        String::new()
    }

    /// Cross-checks of a proposed value beyond the table's bounds.
    fn check(_store: &Store, _vr: u32, _value: &Value) -> Result<(), String> {
        Ok(())
    }

    /// Build the model from the parameters in `store` and compute a consistent
    /// initial state for the current inputs at `start_time`.
    fn initialize(store: &Store, start_time: f64) -> Result<Self, String>;

    /// Integrate from `t` to `t + h` with the inputs in `store`.
    fn do_step(
        &mut self,
        store: &Store,
        t: f64,
        h: f64,
        events: &mut Vec<Event>,
    ) -> Result<(), String>;

    /// Write every output for the current state and the inputs in `store`.
    fn write_outputs(&self, store: &mut Store, t: f64);

    /// Integrator statistics so far.
    fn solver_stats(&self) -> SolverStats;
}
