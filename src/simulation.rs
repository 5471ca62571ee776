//! FMI semantics in safe Rust, co-simulation and Model Exchange: the
//! per-instance state machine, the set/get rules of each state,
//! communication-time checks and FMU state snapshots. The `fmi2` and `fmi3`
//! modules only convert C arguments and forward here, so tests and Rust
//! hosts get the same behaviour as C hosts.

#![forbid(unsafe_code)]

#[cfg(test)]
mod derivative_tests;
mod derivatives;

use crate::fmi::function::{Function, Standard};
pub use crate::fmi::function::{Kind, Phase};
use crate::model::{Event, Model};
use crate::variables::fnv1a;
use crate::variables::{interface_token, Causality, Store, Value, VarType, Variability};
use Function as F;

const ME_READ: [Phase; 5] = [
    Phase::InitializationMode,
    Phase::EventMode,
    Phase::ContinuousTimeMode,
    Phase::Terminated,
    Phase::Error,
];
use bincode::Options;
use serde::{Deserialize, Serialize};

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// What check_type answers for a continuous state or derivative variable.
static STATE_VAR: crate::variables::Var = crate::variables::Var {
    name: "continuous state",
    ..crate::variables::Var::DEFAULT
};

/// The one bincode configuration used for FMU states (fixed-width integers).
fn bincode_options() -> impl Options {
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_little_endian()
}

/// fmi2NewDiscreteStates' answer.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    pub next_event_time: Option<f64>,
    /// The update changed the continuous states (a stick/slip switch set
    /// the spool velocity to 0): the host re-reads them.
    pub values_changed: bool,
}

/// Why a call was refused; `fatal` asks the host to stop using the instance.
#[derive(Clone, Debug, PartialEq)]
pub struct CallError {
    pub fatal: bool,
    /// The reason; with [`CallError::function`] set, the text after the
    /// function's name (`": stepSize = 0 must be > 0"`), which the call
    /// wrapper names in the standard the call came through.
    pub message: String,
    /// The function refused, when the reason starts with its name.
    pub function: Option<Function>,
}

impl CallError {
    pub fn new(message: impl Into<String>) -> Self {
        CallError {
            fatal: false,
            message: message.into(),
            function: None,
        }
    }

    /// An error of `f` whose text goes on from its name with `rest`
    /// (`": …"` or `" is not allowed …"`).
    pub fn of(f: Function, rest: impl Into<String>) -> Self {
        CallError {
            fatal: false,
            message: rest.into(),
            function: Some(f),
        }
    }

    /// The error with its function named as in `std`.
    pub fn named(self, std: Standard) -> Self {
        match self.function {
            Some(f) => CallError {
                fatal: self.fatal,
                message: format!("{}{}", f.called(std), self.message),
                function: None,
            },
            None => self,
        }
    }
}

impl std::fmt::Display for CallError {
    /// In FMI 2.0 names (the safe layer's own tests and tools).
    fn fmt(&self, out: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self.function {
            Some(f) => write!(out, "{}{}", f.called(Standard::Fmi2), self.message),
            None => out.write_str(&self.message),
        }
    }
}

pub type CallResult<T> = Result<T, CallError>;

/// One model instance with its FMI state.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
pub struct Simulation<M: Model> {
    phase: Phase,
    kind: Kind,
    store: Store,
    model: Option<M>,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
    outputs_dirty: bool,
}

/// Whether some event indicator changed sign between `a` and `b` (the
/// state-event test of early return and of co-simulation Event Mode).
pub fn crossed(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).any(|(x, y)| (*x > 0.0) != (*y > 0.0))
}

/// Magic and version of serialised FMU states (3: the valve's stick/slip
/// state; 4: the guide's massless_spool row and option; 6: the averaged
/// valve's operating point; a state of an earlier build is refused by its
/// version).
const STATE_MAGIC: &[u8; 4] = b"HSv1";
const STATE_VERSION: u16 = 6;

impl<M: Model> Default for Simulation<M> {
    fn default() -> Self {
        Self::new()
    }
}

impl<M: Model> Simulation<M> {
    /// A freshly instantiated model (state `Instantiated`, start values).
    pub fn new() -> Self {
        Self::new_kind(Kind::CoSimulation)
    }

    /// A freshly instantiated model for interface `kind`.
    pub fn new_kind(kind: Kind) -> Self {
        Simulation {
            phase: Phase::Instantiated,
            kind,
            store: Store::new(M::VARIABLES),
            model: None,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            outputs_dirty: false,
        }
    }

    /// The instantiation token (`guid`) of the model.
    pub fn token() -> String {
        let states: Vec<&str> = M::STATES.iter().map(|s| s.name).collect();
        interface_token(&format!("{}|{}", M::NAME, states.join(",")), M::VARIABLES)
    }

    pub fn kind(&self) -> Kind {
        self.kind
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The Fatal state (FMI 2.0 §2.1.3): nothing but fmi2FreeInstance is
    /// allowed any more, and no state leaves it (not even fmi2Reset).
    pub fn mark_fatal(&mut self) {
        self.phase = Phase::Fatal;
    }

    /// FMI 3.0 §2.3.1: a function called in the super state "FMU State
    /// Settable" that returns fmi3Error puts the instance in Terminated
    /// (from there: getters, fmi3SetFMUState, fmi3Reset, fmi3FreeInstance).
    /// FMI 2.0 keeps a refused call that changed nothing usable.
    pub fn mark_terminated_after_error(&mut self) {
        if self.phase != Phase::Fatal {
            self.phase = Phase::Terminated;
        }
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn model(&self) -> Option<&M> {
        self.model.as_ref()
    }

    pub fn store(&self) -> &Store {
        &self.store
    }

    fn require(&self, fname: Function, allowed: &[Phase]) -> CallResult<()> {
        if allowed.contains(&self.phase) {
            Ok(())
        } else {
            Err(CallError::of(
                fname,
                format!(
                    " is not allowed in state {:?} (allowed: {allowed:?})",
                    self.phase
                ),
            ))
        }
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> CallResult<()> {
        self.require(F::SetupExperiment, &[Phase::Instantiated])?;
        if !start_time.is_finite() {
            return Err(CallError::new(format!(
                "startTime = {start_time} is not finite"
            )));
        }
        if let Some(t) = tolerance {
            if !(t.is_finite() && t > 0.0) {
                return Err(CallError::new(format!(
                    "tolerance = {t} must be finite and > 0"
                )));
            }
        }
        if let Some(s) = stop_time {
            if !(s.is_finite() && s >= start_time) {
                return Err(CallError::new(format!(
                    "stopTime = {s} must be finite and not before startTime {start_time}"
                )));
            }
        }
        self.tolerance = tolerance;
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        Ok(())
    }

    /// The tolerance the host passed in fmi2SetupExperiment, if any.
    pub fn host_tolerance(&self) -> Option<f64> {
        self.tolerance
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult<()> {
        self.require(F::EnterInitializationMode, &[Phase::Instantiated])?;
        self.phase = Phase::InitializationMode;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult<()> {
        self.require(F::ExitInitializationMode, &[Phase::InitializationMode])?;
        match M::initialize(&self.store, self.start_time) {
            Ok(m) => {
                m.write_outputs(&mut self.store, self.start_time);
                self.model = Some(m);
                self.time = self.start_time;
                self.outputs_dirty = false;
                self.phase = match self.kind {
                    Kind::CoSimulation => Phase::StepComplete,
                    Kind::ModelExchange => Phase::EventMode,
                };
                Ok(())
            }
            Err(e) => Err(CallError::new(format!("initialisation failed: {e}"))),
        }
    }

    /// Which variables may be set in the current state (FMI 2.0 §2.2.7, §4.2.4).
    fn check_settable(&self, vr: u32, fname: Function) -> CallResult<()> {
        let var = crate::variables::var_of(M::VARIABLES, vr).ok_or_else(|| {
            if Self::me_variable(vr).is_some() {
                CallError::of(fname, format!(": value reference {vr} is a continuous state or its derivative: set states with fmi2SetContinuousStates"
                ))
            } else {
                CallError::of(fname, format!(": unknown value reference {vr}"))
            }
        })?;
        let ok = match self.phase {
            Phase::Instantiated | Phase::InitializationMode => {
                var.variability != Variability::Constant && var.has_start()
            }
            Phase::StepComplete | Phase::EventMode => {
                var.causality == Causality::Input
                    || (var.causality == Causality::Parameter
                        && var.variability == Variability::Tunable)
            }
            // ME between events: continuous inputs only (§3.2.3)
            Phase::ContinuousTimeMode => {
                var.causality == Causality::Input && var.variability == Variability::Continuous
            }
            _ => false,
        };
        if ok {
            Ok(())
        } else {
            Err(CallError::of(
                fname,
                format!(
                    ": {} ({:?}, {:?}) cannot be set in state {:?}",
                    var.name, var.causality, var.variability, self.phase
                ),
            ))
        }
    }

    /// A value reference after the table: (state index, is derivative).
    pub fn me_variable(vr: u32) -> Option<(usize, bool)> {
        let (n, k) = (M::VARIABLES.len(), M::STATES.len());
        let i = crate::variables::row(vr)?.checked_sub(n)?;
        (i < 2 * k).then(|| (i % k, i >= k))
    }

    fn check_type(
        vr: u32,
        ty: VarType,
        fname: Function,
    ) -> CallResult<&'static crate::variables::Var> {
        if Self::me_variable(vr).is_some() {
            return if ty == VarType::Real {
                Ok(&STATE_VAR)
            } else {
                Err(CallError::of(fname, format!(": value reference {vr} is a Real (a continuous state or derivative), not a {ty:?}"
                )))
            };
        }
        let var = crate::variables::var_of(M::VARIABLES, vr)
            .ok_or_else(|| CallError::of(fname, format!(": unknown value reference {vr}")))?;
        if var.var_type() != ty {
            return Err(CallError::of(
                fname,
                format!(
                    ": value reference {vr} ({}) is a {:?}, not a {ty:?}",
                    var.name,
                    var.var_type()
                ),
            ));
        }
        Ok(var)
    }

    /// Validate a whole set call first, then apply it: a rejected call changes nothing.
    fn set_values(
        &mut self,
        fname: Function,
        ty: VarType,
        vrs: &[u32],
        values: Vec<Value>,
    ) -> CallResult<()> {
        self.require(
            fname,
            &[
                Phase::Instantiated,
                Phase::InitializationMode,
                Phase::StepComplete,
                Phase::EventMode,
                Phase::ContinuousTimeMode,
            ],
        )?;
        if vrs.len() != values.len() {
            return Err(CallError::of(fname, ": nvr does not match the values"));
        }
        // every entry is checked before any is applied: a refused call changes nothing
        for (vr, v) in vrs.iter().zip(values.iter()) {
            let var = Self::check_type(*vr, ty, fname)?;
            self.check_settable(*vr, fname)?;
            if let Value::Real(x) = v {
                var.check_real(*x)
                    .map_err(|e| CallError::of(fname, format!(": {e}")))?;
            }
        }
        // applied in place (no copy of the whole store per call); what was
        // there is kept until the cross-variable checks have passed
        let saved: Vec<_> = vrs.iter().filter_map(|vr| self.store.saved(*vr)).collect();
        for (vr, v) in vrs.iter().zip(values.iter()) {
            match v {
                Value::Real(x) => {
                    self.store.set_real(*vr, *x);
                    // a new value without a derivative is held over the step
                    self.store.set_derivative(*vr, None);
                }
                Value::Bool(b) => self.store.set_boolean(*vr, *b),
                Value::Str(s) => self.store.set_string(*vr, s),
            }
        }
        for (vr, v) in vrs.iter().zip(values.iter()) {
            if let Err(e) = M::check(&self.store, *vr, v) {
                // put back in reverse order (a row listed twice ends as before)
                for (vr, old) in vrs.iter().zip(saved).rev() {
                    self.store.restore(*vr, old);
                }
                return Err(CallError::of(fname, format!(": {e}")));
            }
        }
        self.outputs_dirty = true;
        Ok(())
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult<()> {
        let v = values.iter().map(|x| Value::Real(*x)).collect();
        self.set_values(F::SetFloat64, VarType::Real, vrs, v)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> CallResult<()> {
        let v = values.iter().map(|x| Value::Bool(*x)).collect();
        self.set_values(F::SetBoolean, VarType::Boolean, vrs, v)
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[String]) -> CallResult<()> {
        let v = values.iter().map(|x| Value::Str(x.clone())).collect();
        self.set_values(F::SetString, VarType::String, vrs, v)
    }

    /// fmi2SetRealInputDerivatives: first derivatives (order 1) of real
    /// inputs for the next step; the model interpolates where it uses them.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult<()> {
        let fname = F::SetRealInputDerivatives;
        if self.kind != Kind::CoSimulation {
            return Err(CallError::of(
                fname,
                ": a co-simulation function; this instance is Model Exchange",
            ));
        }
        self.require(
            fname,
            &[
                Phase::Instantiated,
                Phase::InitializationMode,
                Phase::StepComplete,
            ],
        )?;
        if vrs.len() != orders.len() || vrs.len() != values.len() {
            return Err(CallError::of(fname, ": array lengths differ"));
        }
        for ((vr, order), v) in vrs.iter().zip(orders).zip(values) {
            let var = Self::check_type(*vr, VarType::Real, fname)?;
            if var.causality != Causality::Input {
                return Err(CallError::of(
                    fname,
                    format!(": {} is not an input", var.name),
                ));
            }
            if !M::INTERPOLATED_INPUTS.contains(vr) {
                let interpolated: Vec<&str> = M::INTERPOLATED_INPUTS
                    .iter()
                    .filter_map(|r| crate::variables::var_of(M::VARIABLES, *r))
                    .map(|v| v.name)
                    .collect();
                return Err(CallError::of(fname, format!(": {} holds {} over a step, so its derivative would be ignored (interpolated inputs: {})",
                    M::NAME,
                    var.name,
                    if interpolated.is_empty() {
                        "none, canInterpolateInputs=\"false\"".to_string()
                    } else {
                        interpolated.join(", ")
                    }
                )));
            }
            if *order != 1 {
                return Err(CallError::of(fname, format!(": {}: derivative order {order} not supported (only first derivatives are used)",
                    var.name
                )));
            }
            if !v.is_finite() {
                return Err(CallError::of(
                    fname,
                    format!(": d{}/dt = {v} is not finite", var.name),
                ));
            }
        }
        // all checked: now set
        for (vr, v) in vrs.iter().zip(values) {
            self.store.set_derivative(*vr, Some(*v));
        }
        Ok(())
    }

    /// Where values can be read (Instantiated: the start values, FMI 3.0
    /// §2.3.2; the FMI 2.0 state table keeps fmi2Get* out of it).
    const GET_PHASES: [Phase; 8] = [
        Phase::Instantiated,
        Phase::InitializationMode,
        Phase::StepComplete,
        Phase::StepFailed,
        Phase::Terminated,
        Phase::Error,
        Phase::EventMode,
        Phase::ContinuousTimeMode,
    ];

    /// Recompute outputs that depend on inputs set since the last step.
    fn refresh_outputs(&mut self) {
        if !self.outputs_dirty {
            return;
        }
        match (&self.model, self.phase) {
            (Some(m), Phase::StepComplete | Phase::EventMode | Phase::ContinuousTimeMode) => {
                m.write_outputs(&mut self.store, self.time)
            }
            (_, Phase::InitializationMode) => {
                // outputs at the initial point for the current parameters and inputs
                if let Ok(m) = M::initialize(&self.store, self.start_time) {
                    m.write_outputs(&mut self.store, self.start_time);
                }
            }
            _ => {}
        }
        self.outputs_dirty = false;
    }

    pub fn get_real(&mut self, vrs: &[u32]) -> CallResult<Vec<f64>> {
        self.require(F::GetFloat64, &Self::GET_PHASES)?;
        for vr in vrs {
            Self::check_type(*vr, VarType::Real, F::GetFloat64)?;
        }
        self.refresh_outputs();
        // the state vector and the derivatives once per call, only if asked for
        let me: Vec<(usize, bool)> = vrs.iter().filter_map(|v| Self::me_variable(*v)).collect();
        // in Initialization Mode the states and derivatives are initial
        // unknowns: those of the initial point for the current parameters
        // and inputs (what fmi2ExitInitializationMode will start from)
        let initial;
        let model = match (&self.model, self.phase) {
            (None, Phase::InitializationMode) if !me.is_empty() => {
                initial = M::initialize(&self.store, self.start_time).ok();
                initial.as_ref()
            }
            (m, _) => m.as_ref(),
        };
        let t = match self.phase {
            Phase::InitializationMode => self.start_time,
            _ => self.time,
        };
        let states = match (model, me.iter().any(|(_, d)| !d)) {
            (Some(m), true) => m.continuous_states(),
            _ => Vec::new(),
        };
        let derivatives = match (model, me.iter().any(|(_, d)| *d)) {
            (Some(m), true) => m.derivatives(&self.store, t),
            _ => Vec::new(),
        };
        // an initialisation that fails reads 0 (fmi2ExitInitializationMode reports why)
        Ok(vrs
            .iter()
            .map(|vr| match Self::me_variable(*vr) {
                None => self.store.real(*vr),
                Some((k, false)) => states.get(k).copied().unwrap_or(0.0),
                Some((k, true)) => derivatives.get(k).copied().unwrap_or(0.0),
            })
            .collect())
    }

    pub fn get_boolean(&mut self, vrs: &[u32]) -> CallResult<Vec<bool>> {
        self.require(F::GetBoolean, &Self::GET_PHASES)?;
        for vr in vrs {
            Self::check_type(*vr, VarType::Boolean, F::GetBoolean)?;
        }
        Ok(vrs.iter().map(|vr| self.store.boolean(*vr)).collect())
    }

    pub fn get_string(&mut self, vrs: &[u32]) -> CallResult<Vec<String>> {
        self.require(F::GetString, &Self::GET_PHASES)?;
        for vr in vrs {
            Self::check_type(*vr, VarType::String, F::GetString)?;
        }
        Ok(vrs
            .iter()
            .map(|vr| self.store.string(*vr).to_string())
            .collect())
    }

    /// fmi2DoStep: `t` must be the current communication point, `h > 0`.
    /// A solver failure moves the instance to `Error` (recover with
    /// fmi2SetFMUstate or fmi2Reset); a bad argument changes nothing.
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult<Vec<Event>> {
        self.require(F::DoStep, &[Phase::StepComplete])?;
        if self.kind != Kind::CoSimulation {
            return Err(CallError::of(
                F::DoStep,
                ": this instance was instantiated for Model Exchange",
            ));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(CallError::of(
                F::DoStep,
                format!(": communicationStepSize = {h} must be finite and > 0"),
            ));
        }
        let tol = 1e-9 * self.time.abs().max(h).max(1e-3);
        if !t.is_finite() || (t - self.time).abs() > tol {
            return Err(CallError::of(
                F::DoStep,
                format!(
                    ": currentCommunicationPoint = {t} but the FMU is at t = {}",
                    self.time
                ),
            ));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + tol {
                return Err(CallError::of(
                    F::DoStep,
                    format!(
                        ": t + h = {} is past stopTime = {stop} set in fmi2SetupExperiment",
                        t + h
                    ),
                ));
            }
        }
        let Some(model) = self.model.as_mut() else {
            return Err(CallError::of(F::DoStep, ": model not initialised"));
        };
        let mut events = Vec::new();
        #[cfg(test)]
        let result = if fault::FAIL_IN_STEP.replace(false) {
            Err(crate::model::ModelError::Injected)
        } else {
            model.do_step(&self.store, self.time, h, &mut events)
        };
        #[cfg(not(test))]
        let result = model.do_step(&self.store, self.time, h, &mut events);
        match result {
            Ok(()) => {
                self.time = t + h;
                model.write_outputs(&mut self.store, self.time);
                self.outputs_dirty = false;
                Ok(events)
            }
            Err(e) => {
                self.phase = Phase::Error;
                Err(CallError::of(
                    F::DoStep,
                    format!(" at t = {t}, h = {h}: {e}"),
                ))
            }
        }
    }

    /// fmi3DoStep with early return allowed: as [`Self::do_step`], but when
    /// an event indicator changes sign inside the step (a stop reached, a
    /// contact, cavitation) the step ends just past that instant, located
    /// by bisection on the step length to 1e-9 of the step (each trial
    /// integrates from the step's start, so the result is a state the
    /// solver reached, not an interpolation). Returns the events and the
    /// early end time, if the step ended early.
    pub fn do_step_to_event(&mut self, t: f64, h: f64) -> CallResult<(Vec<Event>, Option<f64>)> {
        let Some(m0) = self.model.clone() else {
            return self.do_step(t, h).map(|e| (e, None));
        };
        // a time event inside the step (the axis's built-in cut): the step
        // ends exactly there (unless a state event comes first)
        if let Some(te) = m0.next_time_event(&self.store, t) {
            let margin = 4.0 * f64::EPSILON * t.abs().max(h);
            if te > t + margin && te < t + h - margin {
                let (events, early) = self.do_step_to_event(t, te - t)?;
                return Ok((events, Some(early.unwrap_or(self.time))));
            }
        }
        let full = self.do_step(t, h)?;
        let z0 = m0.event_indicators(&self.store, t);
        let z1 = self.indicator_values();
        if !crossed(&z0, &z1) {
            return Ok((full, None));
        }
        let (mut lo, mut hi) = (0.0, h);
        let mut best: Option<(M, Vec<Event>)> = None;
        let eps = (1e-9 * h).max(4.0 * f64::EPSILON * t.abs().max(h));
        while hi - lo > eps {
            let mid = 0.5 * (lo + hi);
            let mut m = m0.clone();
            let mut events = Vec::new();
            if let Err(e) = m.do_step(&self.store, t, mid, &mut events) {
                self.phase = Phase::Error;
                return Err(CallError::new(format!(
                    "fmi3DoStep at t = {t}: locating the event inside the step: {e}"
                )));
            }
            if crossed(&z0, &m.event_indicators(&self.store, t + mid)) {
                hi = mid;
                best = Some((m, events));
            } else {
                lo = mid;
            }
        }
        let Some((m, events)) = best else {
            // the crossing is within eps of the step's end: the full step stands
            return Ok((full, None));
        };
        self.time = t + hi;
        m.write_outputs(&mut self.store, self.time);
        self.model = Some(m);
        self.outputs_dirty = false;
        Ok((events, Some(self.time)))
    }

    // ------------------------------------------------------------ Model Exchange

    fn require_me(&self, fname: Function) -> CallResult<()> {
        if self.kind == Kind::ModelExchange {
            Ok(())
        } else {
            Err(CallError::of(fname, ": this instance was instantiated for co-simulation; Model Exchange functions need fmuType = fmi2ModelExchange"))
        }
    }

    fn model_or_err(&self, fname: Function) -> CallResult<&M> {
        self.model
            .as_ref()
            .ok_or_else(|| CallError::of(fname, ": the model is not initialised yet"))
    }

    /// The ME read functions' common checks: kind, state, array length.
    fn me_read(&self, fname: Function, n: usize, what: &str) -> CallResult<()> {
        self.require_me(fname)?;
        self.require(fname, &ME_READ)?;
        if n != M::STATES.len() && what != "event indicators" {
            return Err(CallError::of(
                fname,
                format!(
                    ": {what} has {n} elements, the model has {} continuous states",
                    M::STATES.len()
                ),
            ));
        }
        Ok(())
    }

    /// fmi2SetTime.
    pub fn set_time(&mut self, t: f64) -> CallResult<()> {
        self.require_me(F::SetTime)?;
        self.require(F::SetTime, &[Phase::EventMode, Phase::ContinuousTimeMode])?;
        if !t.is_finite() {
            return Err(CallError::of(
                F::SetTime,
                format!(": time = {t} is not finite"),
            ));
        }
        // FMI 3.0 §3.2.1 (and the sense of FMI 2.0 §3.2): time runs from the start time
        if t < self.start_time {
            return Err(CallError::of(F::SetTime, format!(": time = {t} s is before the start time {} s of this run; time must be >= startTime",
                self.start_time
            )));
        }
        self.time = t;
        self.outputs_dirty = true;
        Ok(())
    }

    /// fmi2SetContinuousStates: all of them, finite.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult<()> {
        let f = F::SetContinuousStates;
        self.require_me(f)?;
        self.require(f, &[Phase::ContinuousTimeMode])?;
        if x.len() != M::STATES.len() {
            return Err(CallError::of(
                f,
                format!(
                    ": nx = {}, the model has {} continuous states",
                    x.len(),
                    M::STATES.len()
                ),
            ));
        }
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return Err(CallError::of(
                f,
                format!(": {} = {} is not finite", M::STATES[k].name, x[k]),
            ));
        }
        let Some(m) = self.model.as_mut() else {
            return Err(CallError::of(f, ": the model is not initialised yet"));
        };
        m.set_continuous_states(x);
        self.outputs_dirty = true;
        Ok(())
    }

    pub fn get_continuous_states(&self, n: usize) -> CallResult<Vec<f64>> {
        let f = F::GetContinuousStates;
        self.me_read(f, n, "x")?;
        if self.phase == Phase::InitializationMode && self.model.is_none() {
            // the initial state for the current parameters and inputs
            return M::initialize(&self.store, self.start_time)
                .map(|m| m.continuous_states())
                .map_err(|e| CallError::of(f, format!(": {e}")));
        }
        Ok(self.model_or_err(f)?.continuous_states())
    }

    pub fn get_derivatives(&self, n: usize) -> CallResult<Vec<f64>> {
        let f = F::GetContinuousStateDerivatives;
        self.me_read(f, n, "derivatives")?;
        if self.phase == Phase::InitializationMode && self.model.is_none() {
            return M::initialize(&self.store, self.start_time)
                .map(|m| m.derivatives(&self.store, self.start_time))
                .map_err(|e| CallError::of(f, format!(": {e}")));
        }
        let d = self.model_or_err(f)?.derivatives(&self.store, self.time);
        if let Some(k) = d.iter().position(|v| !v.is_finite()) {
            return Err(CallError::of(
                f,
                format!(
                    ": der({}) = {} at t = {} (the state is outside the model's physical range)",
                    M::STATES[k].name,
                    d[k],
                    self.time
                ),
            ));
        }
        Ok(d)
    }

    /// fmi2GetEventIndicators: one per switch of the model's laws.
    pub fn get_event_indicators(&self, n: usize) -> CallResult<Vec<f64>> {
        let f = F::GetEventIndicators;
        self.me_read(f, n, "event indicators")?;
        let k = M::EVENT_INDICATORS.len();
        if n != k {
            return Err(CallError::of(
                f,
                format!(": ni = {n}, the model has {k} event indicators"),
            ));
        }
        if self.phase == Phase::InitializationMode && self.model.is_none() {
            return M::initialize(&self.store, self.start_time)
                .map(|m| m.event_indicators(&self.store, self.start_time))
                .map_err(|e| CallError::of(f, format!(": {e}")));
        }
        Ok(self
            .model_or_err(f)?
            .event_indicators(&self.store, self.time))
    }

    /// The event indicators at the current time (zeros before initialisation).
    pub fn indicator_values(&self) -> Vec<f64> {
        match &self.model {
            Some(m) => m.event_indicators(&self.store, self.time),
            None => vec![0.0; M::EVENT_INDICATORS.len()],
        }
    }

    pub fn get_nominals(&self, n: usize) -> CallResult<Vec<f64>> {
        let f = F::GetNominalsOfContinuousStates;
        self.require_me(f)?;
        self.require(
            f,
            &[
                Phase::Instantiated,
                Phase::EventMode,
                Phase::ContinuousTimeMode,
                Phase::Terminated,
                Phase::Error,
            ],
        )?;
        if n != M::STATES.len() {
            return Err(CallError::of(
                f,
                format!(
                    ": nx = {n}, the model has {} continuous states",
                    M::STATES.len()
                ),
            ));
        }
        Ok(M::STATES.iter().map(|s| s.nominal).collect())
    }

    /// fmi2EnterEventMode (Model Exchange), or fmi3EnterEventMode of an
    /// FMI 3.0 co-simulation instantiated with `eventModeUsed` (the caller
    /// checks that flag): from Step Mode (StepComplete) into Event Mode.
    pub fn enter_event_mode(&mut self) -> CallResult<()> {
        let f = F::EnterEventMode;
        match self.kind {
            Kind::ModelExchange => {
                self.require(f, &[Phase::EventMode, Phase::ContinuousTimeMode])?
            }
            Kind::CoSimulation => self.require(f, &[Phase::StepComplete])?,
        }
        self.phase = Phase::EventMode;
        Ok(())
    }

    /// fmi3EnterStepMode: co-simulation from Event Mode back to Step Mode.
    pub fn enter_step_mode(&mut self) -> CallResult<()> {
        let f = F::EnterStepMode;
        if self.kind != Kind::CoSimulation {
            return Err(CallError::of(
                f,
                ": a co-simulation function; this instance is Model Exchange",
            ));
        }
        self.require(f, &[Phase::EventMode])?;
        self.phase = Phase::StepComplete;
        Ok(())
    }

    /// The model's next time event after the current time, if any.
    pub fn next_time_event(&self) -> Option<f64> {
        self.model
            .as_ref()
            .and_then(|m| m.next_time_event(&self.store, self.time))
    }

    /// fmi2NewDiscreteStates: no discrete states; the next time event.
    pub fn new_discrete_states(&mut self) -> CallResult<EventInfo> {
        let f = F::UpdateDiscreteStates;
        // (Event Mode of either interface: co-simulation enters it only
        // with FMI 3.0's eventModeUsed)
        self.require(f, &[Phase::EventMode])?;
        let time = self.time;
        let Some(m) = self.model.as_mut() else {
            return Err(CallError::of(f, ": the model is not initialised yet"));
        };
        let values_changed = m.update_discrete_states(&self.store, time);
        if values_changed {
            self.outputs_dirty = true;
        }
        Ok(EventInfo {
            next_event_time: m.next_time_event(&self.store, time),
            values_changed,
        })
    }

    pub fn enter_continuous_time_mode(&mut self) -> CallResult<()> {
        self.require_me(F::EnterContinuousTimeMode)?;
        self.require(F::EnterContinuousTimeMode, &[Phase::EventMode])?;
        self.phase = Phase::ContinuousTimeMode;
        Ok(())
    }

    /// fmi2CompletedIntegratorStep: the physical events since the last one.
    pub fn completed_integrator_step(&mut self) -> CallResult<Vec<Event>> {
        let f = F::CompletedIntegratorStep;
        self.require_me(f)?;
        self.require(f, &[Phase::ContinuousTimeMode])?;
        let t = self.time;
        let Some(m) = self.model.as_mut() else {
            return Err(CallError::of(f, ": the model is not initialised yet"));
        };
        let mut events = Vec::new();
        m.integrator_step_completed(&self.store, t, &mut events);
        Ok(events)
    }

    pub fn terminate(&mut self) -> CallResult<()> {
        self.require(
            F::Terminate,
            &[
                Phase::StepComplete,
                Phase::StepFailed,
                Phase::EventMode,
                Phase::ContinuousTimeMode,
            ],
        )?;
        self.phase = Phase::Terminated;
        Ok(())
    }

    /// fmi2Reset: back to the state right after fmi2Instantiate.
    pub fn reset(&mut self) -> CallResult<()> {
        self.require(
            F::Reset,
            &[
                Phase::Instantiated,
                Phase::InitializationMode,
                Phase::StepComplete,
                Phase::StepFailed,
                Phase::Terminated,
                Phase::Error,
                Phase::EventMode,
                Phase::ContinuousTimeMode,
            ],
        )?;
        *self = Self::new_kind(self.kind);
        Ok(())
    }

    const STATE_PHASES: [Phase; 8] = [
        Phase::Instantiated,
        Phase::InitializationMode,
        Phase::StepComplete,
        Phase::StepFailed,
        Phase::Terminated,
        Phase::Error,
        Phase::EventMode,
        Phase::ContinuousTimeMode,
    ];

    /// fmi2GetFMUstate: a full copy of the instance.
    pub fn get_state(&self) -> CallResult<Self> {
        self.require(F::GetFMUState, &Self::STATE_PHASES)?;
        Ok(self.clone())
    }

    /// fmi2SetFMUstate (a state of the other interface kind is refused).
    pub fn set_state(&mut self, state: &Self) -> CallResult<()> {
        self.require(F::SetFMUState, &Self::STATE_PHASES)?;
        if state.kind != self.kind {
            return Err(CallError::of(
                F::SetFMUState,
                format!(
                    ": the state is of a {:?} instance, this one is {:?}",
                    state.kind, self.kind
                ),
            ));
        }
        *self = state.clone();
        Ok(())
    }

    /// fmi2SerializeFMUstate: magic, version, instantiation token, bincode body.
    pub fn serialize_state(state: &Self) -> CallResult<Vec<u8>> {
        let body = bincode_options()
            .serialize(state)
            .map_err(|e| CallError::new(format!("cannot serialise FMU state: {e}")))?;
        let token = Self::token();
        let mut out = Vec::with_capacity(body.len() + 64);
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&STATE_VERSION.to_le_bytes());
        out.extend_from_slice(&(token.len() as u16).to_le_bytes());
        out.extend_from_slice(token.as_bytes());
        out.extend_from_slice(&fnv1a(&body, FNV_OFFSET).to_le_bytes());
        out.extend_from_slice(&body);
        Ok(out)
    }

    /// fmi2DeSerializeFMUstate: rejects foreign, truncated or corrupt bytes.
    pub fn deserialize_state(bytes: &[u8]) -> CallResult<Self> {
        let bad = |why: &str| CallError::of(F::DeserializeFMUState, format!(": {why}"));
        if bytes.len() < 8 || &bytes[..4] != STATE_MAGIC {
            return Err(bad("not a hydroservo FMU state (bad magic)"));
        }
        let version = u16::from_le_bytes([bytes[4], bytes[5]]);
        if version != STATE_VERSION {
            return Err(bad(&format!(
                "state version {version}, this FMU reads {STATE_VERSION}"
            )));
        }
        let tlen = u16::from_le_bytes([bytes[6], bytes[7]]) as usize;
        let token = Self::token();
        if bytes.len() < 8 + tlen || &bytes[8..8 + tlen] != token.as_bytes() {
            return Err(bad(&format!(
                "state belongs to another model or interface (expected {token})"
            )));
        }
        let rest = &bytes[8 + tlen..];
        if rest.len() < 8 {
            return Err(bad("truncated state"));
        }
        let (sum, body) = rest.split_at(8);
        let mut sum8 = [0u8; 8];
        sum8.copy_from_slice(sum);
        if u64::from_le_bytes(sum8) != fnv1a(body, FNV_OFFSET) {
            return Err(bad("checksum mismatch (corrupt state)"));
        }
        let state: Self = bincode_options()
            .with_limit(body.len() as u64)
            .deserialize(body)
            .map_err(|e| bad(&format!("corrupt state: {e}")))?;
        if state.store.len() != M::VARIABLES.len() {
            return Err(bad("variable count mismatch"));
        }
        Ok(state)
    }
}

/// Fault injection for tests of the failure paths.
#[cfg(test)]
pub mod fault {
    use std::cell::Cell;

    thread_local! {
        /// This thread's next fmi2DoStep fails as a solver failure would.
        pub static FAIL_IN_STEP: Cell<bool> = const { Cell::new(false) };
    }
}

#[cfg(test)]
mod state_bytes_tests {
    use super::*;
    use crate::models::servo_valve::ServoValve;

    type Sim = Simulation<ServoValve>;

    /// Bytes with a valid header and checksum around `body`: only the bounded
    /// decode stands between them and the allocator.
    fn framed(body: &[u8]) -> Vec<u8> {
        let token = Sim::token();
        let mut out = Vec::new();
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&STATE_VERSION.to_le_bytes());
        out.extend_from_slice(&(token.len() as u16).to_le_bytes());
        out.extend_from_slice(token.as_bytes());
        out.extend_from_slice(&fnv1a(body, FNV_OFFSET).to_le_bytes());
        out.extend_from_slice(body);
        out
    }

    #[test]
    fn forged_lengths_and_cut_off_states_are_errors_not_allocations() {
        let good = Sim::serialize_state(&Sim::new()).expect("serialise");
        assert!(Sim::deserialize_state(&good).is_ok());
        // the body follows magic, version, token length, token and checksum
        let tlen = u16::from_le_bytes([good[6], good[7]]) as usize;
        let body = &good[8 + tlen + 8..];
        // every length prefix a forger could write: 0xFF.. (2^64 - 1 elements)
        for at in (0..body.len().min(256)).step_by(8) {
            let mut forged = body.to_vec();
            let end = (at + 8).min(forged.len());
            forged[at..end].fill(0xFF);
            let r = Sim::deserialize_state(&framed(&forged));
            // either refused, or (if that field held no length) a state
            if let Ok(s) = r {
                assert_eq!(s.store.len(), ServoValve::VARIABLES.len());
            }
        }
        // a body of nothing but huge prefixes, and every cut-off length
        assert!(Sim::deserialize_state(&framed(&[0xFF; 64])).is_err());
        for n in [0, 1, 7, 8, 9, good.len() / 2, good.len() - 1] {
            assert!(Sim::deserialize_state(&good[..n]).is_err(), "cut at {n}");
        }
        // a flipped byte in the body: the checksum says so
        let mut flipped = good.clone();
        let last = flipped.len() - 1;
        flipped[last] ^= 1;
        let e = Sim::deserialize_state(&flipped).unwrap_err();
        assert!(e.message.contains("checksum"), "{}", e.message);
    }
}

#[cfg(test)]
mod input_derivative_tests {
    use super::*;
    use crate::models::hydrostatic_guide::HydrostaticGuide;
    use crate::models::servo_valve::ServoValve;

    fn vr<M: Model>(name: &str) -> u32 {
        M::VARIABLES
            .iter()
            .find(|v| v.name == name)
            .expect("variable")
            .vr
    }

    #[test]
    fn only_interpolated_inputs_take_derivatives() {
        let mut valve = Simulation::<ServoValve>::new();
        let e = valve
            .set_real_input_derivatives(&[vr::<ServoValve>("i_diff")], &[1], &[1.0])
            .unwrap_err();
        assert!(
            e.message.contains("holds i_diff over a step"),
            "{}",
            e.message
        );
        assert!(e.message.contains("canInterpolateInputs=\"false\""));
        let mut guide = Simulation::<HydrostaticGuide>::new();
        let w = vr::<HydrostaticGuide>("w_guide");
        assert!(guide
            .set_real_input_derivatives(&[w], &[1], &[1e-3])
            .is_ok());
        let e = guide
            .set_real_input_derivatives(&[vr::<HydrostaticGuide>("F_ext")], &[1], &[1.0])
            .unwrap_err();
        assert!(
            e.message.contains("interpolated inputs: w_guide, x_table"),
            "{}",
            e.message
        );
        // what the XML declares follows the same table: model_description.rs
    }
}

#[cfg(test)]
mod early_return_tests {
    use super::*;
    use crate::models::servo_valve::{ServoValve, V};

    fn valve(current: f64) -> Simulation<ServoValve> {
        let mut s = Simulation::<ServoValve>::new();
        s.setup_experiment(None, 0.0, None).expect("setup");
        s.enter_initialization_mode().expect("init");
        s.exit_initialization_mode().expect("exit");
        s.set_real(&[V::i_diff as u32], &[current])
            .expect("current");
        s
    }

    #[test]
    fn a_step_ends_where_the_spool_reaches_its_stop() {
        // a coil-rating current drives the spool onto its stop within 50 ms
        let mut s = valve(50e-3);
        let (_, early) = s.do_step_to_event(0.0, 0.05).expect("step");
        let te = early.expect("the spool reaches its stop inside the step");
        assert!(te > 1e-4 && te < 0.05, "{te}");
        assert_eq!(s.time(), te);
        let z = s.indicator_values();
        // just past the crossing: the spool indicator is the one that turned
        assert!(z[0] <= 0.0 && z[0] > -1e-9, "y_stop - y = {}", z[0]);
        // the same instant reached by an ordinary step from the start agrees
        let mut r = valve(50e-3);
        r.do_step(0.0, te).expect("reference");
        let y = |s: &mut Simulation<ServoValve>| s.get_real(&[V::y_spool as u32]).expect("y")[0];
        assert!(
            (y(&mut s) - y(&mut r)).abs() < 1e-12,
            "{} {}",
            y(&mut s),
            y(&mut r)
        );
        // and the next step goes on from there to the full communication point
        let (_, again) = s.do_step_to_event(te, 0.05 - te).expect("rest");
        assert!(again.is_none() || again.is_some_and(|t| t > te));
    }

    #[test]
    fn without_an_event_the_step_is_the_ordinary_one() {
        let mut a = valve(5e-3);
        let mut b = valve(5e-3);
        let (_, early) = a.do_step_to_event(0.0, 0.02).expect("step");
        assert!(early.is_none());
        b.do_step(0.0, 0.02).expect("step");
        let y = |s: &mut Simulation<ServoValve>| s.get_real(&[V::y_spool as u32]).expect("y")[0];
        assert_eq!(y(&mut a).to_bits(), y(&mut b).to_bits());
    }
}
