//! ServoValve: the hydraulically balanced two-stage servo valve of
//! Oshima & Kanai (1958), nonlinear.
//!
//! State (7): armature angle θ, its rate ω, spool position y and velocity v,
//! effective magnetising current i_m (magnetic hysteresis), and the two nozzle
//! back pressures p0, p0′ (states only when `compressible`; otherwise they are
//! solved algebraically from continuity (28) at every evaluation).

pub mod dither;
mod held;
pub mod main_stage;
pub mod params;
pub mod pilot;
mod resolved;
pub mod torque_motor;
pub mod variables;

use crate::autodiff::{self, Real};
use crate::hydraulics::floored_rate;
use crate::model::StateVar;
use crate::model::{Event, Model, ModelError, Regime};
use crate::solver::{OdeSystem, Rodas4, SolverOptions, SolverStats};
use crate::units::{KGF_PER_CM2, MA, P_VACUUM, UM};
use crate::variables::Store;
use dither::DitherAverage;
use held::Ahead;
use nalgebra::SVector;
use params::ValveParams;
pub use pilot::Friction;
use resolved::Resolved;
use serde::{Deserialize, Serialize};
pub use variables::{V, VARIABLES};

/// Number of states.
pub const N: usize = 7;
type State = SVector<f64, N>;

/// The state vector, as Model Exchange exposes it; `nominal` is the scale of
/// each state for the absolute tolerance (abs_tol = rel_tol × nominal).
pub const STATES: [StateVar; N] = [
    StateVar {
        name: "state.theta",
        description: "Armature/flapper rotation angle θ (x_flapper = l_f θ)",
        unit: "rad",
        nominal: 1e-3,
        depends_on: &["state.omega"],
        initial_depends_on: &["i_diff"],
    },
    StateVar {
        name: "state.omega",
        description: "Armature angular velocity dθ/dt",
        unit: "rad/s",
        nominal: 1.0,
        depends_on: &["state.theta", "state.omega", "state.i_m"],
        initial_depends_on: &[],
    },
    StateVar {
        name: "state.y",
        description: "Spool displacement y",
        unit: "m",
        nominal: 1e-4,
        depends_on: &["state.v"],
        initial_depends_on: &["i_diff"],
    },
    StateVar {
        name: "state.v",
        description: "Spool velocity dy/dt",
        unit: "m/s",
        nominal: 1e-2,
        depends_on: &[
            "state.theta",
            "state.y",
            "state.v",
            "state.p_0",
            "state.p_0r",
            "p_S",
            "p_T",
        ],
        initial_depends_on: &[],
    },
    StateVar {
        name: "state.i_m",
        description: "Magnetising current after the iron's hysteresis",
        unit: "A",
        nominal: 1e-2,
        depends_on: &["state.i_m", "i_diff"],
        initial_depends_on: &["i_diff"],
    },
    StateVar {
        name: "state.p_0",
        description: "Left nozzle chamber pressure (a state only when compressible; else constant)",
        unit: "Pa",
        nominal: 1e6,
        depends_on: &[
            "state.theta",
            "state.y",
            "state.v",
            "state.p_0",
            "p_S",
            "p_T",
        ],
        initial_depends_on: &["i_diff", "p_S", "p_T"],
    },
    StateVar {
        name: "state.p_0r",
        description:
            "Right nozzle chamber pressure (a state only when compressible; else constant)",
        unit: "Pa",
        nominal: 1e6,
        depends_on: &[
            "state.theta",
            "state.y",
            "state.v",
            "state.p_0r",
            "p_S",
            "p_T",
        ],
        initial_depends_on: &["i_diff", "p_S", "p_T"],
    },
];
const STATE_SCALE: [f64; N] = crate::model::nominals(&STATES);

/// The solver's error scale of each state: its nominal, but the spool's
/// velocity judged by what an error in it does to the spool's position
/// within the valve's fastest motion, ω·(the position's nominal) with ω the
/// flapper's natural angular frequency (eq. (24): 2513 1/s, 0.25 m/s instead
/// of the nominal 10 mm/s). With its own nominal the error control resolved
/// the spool's velocity through the Stribeck drop far finer than its
/// position shows: 23 157 steps per simulated second with the 3 mA dither,
/// against 14 600 so, at the same or smaller error of every output
/// (docs/performance.md). The flapper's angular velocity keeps its nominal:
/// the nozzle pressures see it directly (scaled alike, their error at
/// rel_tol 1e-6 doubled for 1.5 % fewer steps).
pub fn error_scale(p: &ValveParams) -> [f64; N] {
    let w = (p.net_stiffness() / p.j).sqrt();
    let mut s = STATE_SCALE;
    if w.is_finite() && w > 0.0 {
        s[3] = s[2] * w;
    }
    s
}

/// Inputs held constant over a communication step (dither is added inside).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Inputs<T = f64> {
    pub i_diff: T,
    pub ps: T,
    pub pt: T,
    pub pa: T,
    pub pb: T,
    pub dither_amplitude: f64,
    pub dither_frequency: f64,
}

impl Inputs {
    pub fn from_store(s: &Store) -> Self {
        Self::read(s, &|vr| s.real(vr))
    }
}

impl<T: Real> Inputs<T> {
    /// The inputs `input(vr)` (values, or values with tangents) and the
    /// dither parameters from the store.
    pub fn read(s: &Store, input: &dyn Fn(u32) -> T) -> Self {
        let r = |v: V| input(v as u32);
        Inputs {
            i_diff: r(V::i_diff),
            ps: r(V::p_S),
            pt: r(V::p_T),
            pa: r(V::p_A),
            pb: r(V::p_B),
            dither_amplitude: s.real(V::dither_amplitude as u32),
            dither_frequency: s.real(V::dither_frequency as u32),
        }
    }

    /// Applied differential current including dither at time `t` [A].
    #[inline]
    pub fn current(&self, t: f64, t0: f64) -> T {
        if self.dither_amplitude > 0.0 {
            self.i_diff
                + self.dither_amplitude
                    * (2.0 * std::f64::consts::PI * self.dither_frequency * (t - t0)).sin()
        } else {
            self.i_diff
        }
    }
}

/// The friction law of the spool: the stick/slip switch of the resolved
/// model in its current state, or the dither-averaged friction.
#[derive(Clone, Copy, Debug)]
pub enum Law<'a> {
    Switched(Friction),
    Averaged(&'a DitherAverage),
}

impl From<Friction> for Law<'_> {
    fn from(f: Friction) -> Self {
        Law::Switched(f)
    }
}

/// The right-hand side for one communication step (or the part of it in
/// one friction state).
pub struct ValveOde<'a> {
    pub p: &'a ValveParams,
    pub u: Inputs,
    pub t0: f64,
    pub friction: Friction,
    /// The dither-averaged friction, which replaces the switched one.
    pub averaged: Option<&'a DitherAverage>,
    /// The applied current at the last time asked (the dither's sine is
    /// the same for every evaluation at one instant: the Jacobian's
    /// columns, a step's last stages and the next step's start).
    applied: std::cell::Cell<(f64, f64)>,
}

impl<'a> ValveOde<'a> {
    pub fn new(p: &'a ValveParams, u: Inputs, t0: f64, friction: Friction) -> Self {
        ValveOde {
            p,
            u,
            t0,
            friction,
            averaged: None,
            applied: std::cell::Cell::new((f64::NAN, 0.0)),
        }
    }

    /// The friction law this right-hand side runs with.
    pub fn law(&self) -> Law<'a> {
        match self.averaged {
            Some(avg) => Law::Averaged(avg),
            None => Law::Switched(self.friction),
        }
    }

    /// The applied current (with dither) at `t`.
    #[inline]
    fn applied_at(&self, t: f64) -> f64 {
        let (tc, i) = self.applied.get();
        if tc == t {
            return i;
        }
        let i = self.u.current(t, self.t0);
        self.applied.set((t, i));
        i
    }
}

/// Nozzle back pressures for state `x`: (p0, p0′, cavitating).
#[inline]
pub fn back_pressures<T: Real>(p: &ValveParams, u: &Inputs<T>, x: &[T; N]) -> (T, T, bool) {
    if p.compressible {
        let (a, b) = (x[5].max_c(P_VACUUM), x[6].max_c(P_VACUUM));
        return (a, b, x[5].re() <= P_VACUUM || x[6].re() <= P_VACUUM);
    }
    let (left, right) = pilot::side_areas(p, x[0] * p.lf, x[2]);
    let q_face = x[3] * p.a_face;
    let (p0, c0) = pilot::back_pressure(p, &left, u.ps, u.pt, q_face);
    let (p1, c1) = pilot::back_pressure(p, &right, u.ps, u.pt, -q_face);
    (p0, p1, c0 || c1)
}

/// The right-hand side for the applied current `i_applied` (the input with
/// its dither at the instant) under the friction law `law`, in any scalar.
#[inline]
pub fn rhs<T: Real>(p: &ValveParams, u: &Inputs<T>, law: Law, i_applied: T, x: &[T; N]) -> [T; N] {
    let (theta, omega, y, v, i_m) = (x[0], x[1], x[2], x[3], x[4]);
    let zero = T::cst(0.0);
    let mut dx = [zero; N];
    dx[0] = omega;
    dx[1] = torque_motor::flapper_acceleration(p, theta, omega, i_m);
    let (p0, p0r, _) = back_pressures(p, u, x);
    dx[2] = v;
    dx[3] = match law {
        Law::Switched(friction) => {
            pilot::spool_acceleration(p, friction, p0, p0r, u.ps, u.pt, y, v)
        }
        Law::Averaged(avg) => {
            (pilot::drive_force(p, p0, p0r, y, v) - avg.friction(p, u.ps, u.pt, v)) / p.m
        }
    };
    dx[4] = torque_motor::hysteresis_rate(p, i_applied, i_m);
    if p.compressible {
        let (left, right) = pilot::side_areas(p, theta * p.lf, y);
        let (q0, q1) = pilot::side_flows(p, &left, u.ps, u.pt, p0);
        let (q0r, q1r) = pilot::side_flows(p, &right, u.ps, u.pt, p0r);
        let k = p.beta / p.v_chamber;
        // continuity (28) with compressibility: V/β ṗ = Q0 − Q1 − A ẏ
        // a chamber at absolute vacuum cannot fall further
        dx[5] = floored_rate(x[5], (q0 - q1 - v * p.a_face) * k);
        dx[6] = floored_rate(x[6], (q0r - q1r + v * p.a_face) * k);
    }
    dx
}

/// Every output that depends on the state and the inputs, in any scalar.
pub fn outputs<T: Real>(
    p: &ValveParams,
    u: &Inputs<T>,
    law: Law,
    x: &[T; N],
    set: &mut dyn FnMut(V, T),
) {
    let (p0, p0r, _) = back_pressures(p, u, x);
    let (left, right) = pilot::side_areas(p, x[0] * p.lf, x[2]);
    let (q0, _) = pilot::side_flows(p, &left, u.ps, u.pt, p0);
    let (q0r, _) = pilot::side_flows(p, &right, u.ps, u.pt, p0r);
    let ports = match law {
        Law::Switched(_) => main_stage::port_flows(p, x[2], u.ps, u.pt, u.pa, u.pb),
        // the main stage sees the spool's dither: its flows averaged over it
        Law::Averaged(avg) => {
            main_stage::dithered_port_flows(p, x[2], avg.y_amplitude, u.ps, u.pt, u.pa, u.pb)
        }
    };
    let forces = torque_motor::pole_forces(p, x[0], x[4]);
    set(V::x_flapper, x[0] * p.lf);
    set(V::y_spool, x[2]);
    set(V::v_spool, x[3]);
    set(V::p_nozzle_left, p0);
    set(V::p_nozzle_right, p0r);
    set(V::Q_A, ports.q_a);
    set(V::Q_B, ports.q_b);
    set(V::Q_pilot, q0 + q0r);
    set(V::Q_supply, ports.q_supply + q0 + q0r);
    set(V::F_magnetic, forces.f1 - forces.f2);
    set(V::F_pole_1, forces.f1);
    set(V::F_pole_2, forces.f2);
    set(V::i_magnetic, x[4]);
    let drive = pilot::drive_force(p, p0, p0r, x[2], x[3]);
    let friction = match law {
        Law::Switched(f) => pilot::friction_force(p, f, u.ps, u.pt, drive, x[3]),
        Law::Averaged(avg) => avg.friction(p, u.ps, u.pt, x[3]),
    };
    set(V::F_friction, friction);
}

/// The stick/slip switching function: sliding in direction s, s·v (the
/// spool comes to rest where it turns negative); stuck, F_s − |F_drive|
/// (it breaks away there). `None` without friction.
pub fn friction_switch(
    p: &ValveParams,
    u: &Inputs,
    friction: Friction,
    x: &[f64; N],
) -> Option<f64> {
    if p.lock_friction <= 0.0 {
        return None;
    }
    Some(match friction {
        Friction::Sliding(s) => s * x[3],
        Friction::Stuck => {
            let (p0, p0r, _) = back_pressures(p, u, x);
            pilot::breakaway_force(p, u.ps, u.pt) - pilot::drive_force(p, p0, p0r, x[2], x[3]).abs()
        }
    })
}

/// The friction state at rest (v = 0) for the forces at `x`: stuck while
/// the drive force is within the breakaway force, else sliding its way.
pub fn friction_at_rest(p: &ValveParams, u: &Inputs, x: &[f64; N]) -> Friction {
    let (p0, p0r, _) = back_pressures(p, u, x);
    let drive = pilot::drive_force(p, p0, p0r, x[2], 0.0);
    if p.lock_friction > 0.0 && drive.abs() <= pilot::breakaway_force(p, u.ps, u.pt) {
        Friction::Stuck
    } else {
        Friction::Sliding(if drive < 0.0 { -1.0 } else { 1.0 })
    }
}

impl OdeSystem<N> for ValveOde<'_> {
    #[inline]
    fn rhs(&self, t: f64, x: &State) -> State {
        let i = self.applied_at(t);
        State::from(rhs(self.p, &self.u, self.law(), i, &(*x).into()))
    }

    fn switching(&self, _t: f64, x: &State) -> Option<f64> {
        if self.averaged.is_some() {
            return None;
        }
        friction_switch(self.p, &self.u, self.friction, &(*x).into())
    }

    /// The time enters only through the dither's current, and the current
    /// only the iron's magnetisation: `∂f/∂t = e_i_m · ∂(di_m/dt)/∂i · di/dt`.
    fn time_derivative(&self, t: f64, x: &State) -> Option<State> {
        let mut ft = State::zeros();
        let (a, f) = (self.u.dither_amplitude, self.u.dither_frequency);
        if a > 0.0 {
            let w = 2.0 * std::f64::consts::PI * f;
            let di_dt = a * w * (w * (t - self.t0)).cos();
            ft[4] = torque_motor::hysteresis_rate_slope(self.p, self.applied_at(t), x[4]) * di_dt;
        }
        Some(ft)
    }

    fn sparsity(&self) -> Option<[u32; N]> {
        // the nozzle-chamber pressures are states only when compressible
        let active = if self.p.compressible { 0x7f } else { 0x1f };
        Some(crate::model::sparsity(&STATES, active))
    }
}

/// A communication step with more stick/slip switches than this is an error
/// (chatter the law cannot resolve).
const MAX_SWITCHES_PER_STEP: usize = 10_000;

/// The friction state after a switch at `x`: coming to rest, the velocity
/// is set to exactly 0 and the forces decide between sticking and sliding
/// on (the other way); breaking away, sliding in the drive force's direction.
fn next_friction(p: &ValveParams, u: &Inputs, friction: Friction, x: &mut [f64; N]) -> Friction {
    match friction {
        Friction::Sliding(_) => {
            x[3] = 0.0;
            friction_at_rest(p, u, x)
        }
        Friction::Stuck => match friction_at_rest(p, u, x) {
            Friction::Stuck => friction,
            sliding => sliding,
        },
    }
}

impl ServoValve {
    /// Apply a pending stick/slip switch (Model Exchange's event update);
    /// true when the state changed (the velocity set to 0).
    fn switch_friction(&mut self, u: &Inputs) -> bool {
        let v = self.x[3];
        self.friction = next_friction(&self.params, u, self.friction, &mut self.x);
        self.x[3] != v
    }
}

/// Physical events reported once per transition.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct EventFlags {
    spool_at_stop: bool,
    flapper_at_nozzle: bool,
    cavitating: bool,
    spool_stuck: bool,
    /// `dither_model = averaged` asked for where it does not apply.
    dither_resolved: bool,
    /// The operating point of the averaged model last reported.
    average_at: Option<[f64; 4]>,
}

/// One ServoValve instance after initialisation.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ServoValve {
    pub params: ValveParams,
    x: [f64; N],
    solver: Rodas4,
    t0: f64,
    /// Stick/slip state of the spool (a discrete state of the model).
    friction: Friction,
    flags: EventFlags,
    /// Linear theory at the initial supply (calculated parameters, fixed).
    theory: [f64; 5],
    /// The dither-averaged model at the last operating point, made again
    /// where the inputs leave it (part of the FMU state: which point it
    /// was made at depends on the inputs' history).
    average: std::cell::RefCell<Option<DitherAverage>>,
    /// The averaged model's inputs at the last communication step.
    held: Option<Inputs>,
    /// The averaged model's last step, where it ran past the communication
    /// point (its inputs held): the next points are read off it.
    ahead: Option<Ahead>,
}

/// True when the averaged model is asked for and there is a dither.
fn wants_average(p: &ValveParams, u: &Inputs) -> bool {
    p.dither_averaged && u.dither_amplitude > 0.0
}

/// The averaged model kept in `slot`, made anew where the operating point changed.
fn refresh_average(slot: &mut Option<DitherAverage>, p: &ValveParams, u: &Inputs) {
    if !matches!(slot, Some(a) if a.is_for(u)) {
        *slot = Some(DitherAverage::new(p, u));
    }
}

impl ServoValve {
    /// `f` with the averaged model for the inputs `u`, where it is asked
    /// for and applies (`None`: the resolved model runs).
    fn with_average<R>(&self, u: &Inputs, f: impl FnOnce(Option<&DitherAverage>) -> R) -> R {
        if !wants_average(&self.params, u) {
            return f(None);
        }
        match self.average.try_borrow_mut() {
            Ok(mut slot) => {
                refresh_average(&mut slot, &self.params, u);
                f(slot.as_ref().filter(|a| a.applies()))
            }
            Err(_) => {
                let a = DitherAverage::new(&self.params, u);
                f(Some(&a).filter(|a| a.applies()))
            }
        }
    }

    /// The friction state after an averaged stretch, for the resolved model
    /// should it take over: sliding the spool's way, or at rest.
    fn friction_after_average(&mut self, u: &Inputs) {
        self.friction = if self.x[3] > 0.0 {
            Friction::Sliding(1.0)
        } else if self.x[3] < 0.0 {
            Friction::Sliding(-1.0)
        } else {
            friction_at_rest(&self.params, u, &self.x)
        };
    }
}

impl ServoValve {
    fn options(&self) -> SolverOptions<N> {
        SolverOptions::scaled(self.params.rel_tol, error_scale(&self.params), 1e-3)
    }

    /// Steady state for a constant current (no dither): static torque balance,
    /// the exact follow-up y = (Y/X)·x, and the balanced back pressures.
    fn steady_state(p: &ValveParams, u: &Inputs) -> [f64; N] {
        let i_m = u.i_diff;
        let theta = torque_motor::static_angle(p, i_m).clamp(-p.x0 / p.lf, p.x0 / p.lf);
        let xf = p.lf * theta;
        let y = (p.y0 / p.x0 * xf).clamp(-p.y_stop, p.y_stop);
        let mut x = [0.0; N];
        x[0] = theta;
        x[2] = y;
        x[4] = i_m;
        let pinc = ValveParams {
            compressible: false,
            ..*p
        };
        let (p0, p1, _) = back_pressures(&pinc, u, &x);
        x[5] = p0;
        x[6] = p1;
        x
    }
}

impl Model for ServoValve {
    const NAME: &'static str = "ServoValve";
    const DESCRIPTION: &'static str = "Hydraulically balanced two-stage electro-hydraulic servo valve (Oshima & Kanai, Hitachi Review 1958): torque motor, flapper-nozzle pilot with spool-modulated control orifices, 4-way main stage";
    const VARIABLES: &'static [crate::variables::Var] = VARIABLES;
    const STOP_TIME: f64 = 1.0;
    const STEP_SIZE: f64 = 1e-3;
    const DOC_HTML: &'static str = include_str!("doc.html");
    const EULER_STEP_MAX: f64 = 2.3e-5;

    fn initialize(store: &Store, start_time: f64) -> Result<Self, ModelError> {
        let params = ValveParams::from_store(store);
        params.validate(store)?;
        let u = Inputs::from_store(store);
        let x = Self::steady_state(&params, &u);
        Ok(ServoValve {
            friction: friction_at_rest(&params, &u, &x),
            params,
            x,
            solver: Rodas4::new(),
            t0: start_time,
            flags: EventFlags::default(),
            theory: linear_theory(&params, u.ps),
            average: Default::default(),
            held: None,
            ahead: None,
        })
    }

    const STATES: &'static [StateVar] = &STATES;

    fn continuous_states(&self) -> Vec<f64> {
        self.x.to_vec()
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.x.copy_from_slice(x);
    }

    fn derivatives_in<T: Real>(
        &self,
        store: &Store,
        t: f64,
        x: &[T],
        input: &dyn Fn(u32) -> T,
    ) -> Vec<T> {
        let u = Inputs::read(store, input);
        let x = autodiff::array(x);
        self.with_average(&Inputs::from_store(store), |avg| match avg {
            Some(avg) => {
                let slow = Inputs {
                    dither_amplitude: 0.0,
                    ..u
                };
                let p = avg.slow_params(&self.params);
                rhs(&p, &slow, Law::Averaged(avg), slow.i_diff, &x).to_vec()
            }
            None => {
                let i = u.current(t, self.t0);
                rhs(&self.params, &u, self.friction.into(), i, &x).to_vec()
            }
        })
    }

    fn outputs_in<T: Real>(
        &self,
        store: &Store,
        _t: f64,
        x: &[T],
        input: &dyn Fn(u32) -> T,
        out: &mut dyn FnMut(u32, T),
    ) {
        let u = Inputs::read(store, input);
        self.with_average(&Inputs::from_store(store), |avg| {
            let law = avg.map_or(Law::Switched(self.friction), Law::Averaged);
            outputs(
                &self.params,
                &u,
                law,
                &autodiff::array(x),
                &mut |v, value| out(v as u32, value),
            )
        });
    }

    fn integrator_step_completed(&mut self, store: &Store, t: f64, events: &mut Vec<Event>) {
        self.report_events(&Inputs::from_store(store), t, events);
    }

    const EVENT_INDICATORS: &'static [&'static str] = &[
        "y_stop - y (spool at its +stop below 0)",
        "y_stop + y (spool at its -stop below 0)",
        "X - x_flapper (flapper on the right nozzle below 0)",
        "X + x_flapper (flapper on the left nozzle below 0)",
        "p_0 - p_vacuum (left nozzle chamber cavitating below 0; compressible only)",
        "p_0r - p_vacuum (right nozzle chamber cavitating below 0; compressible only)",
        "stick/slip switch: sliding in direction s, s*v (comes to rest below 0); stuck, F_s - |F_drive| (breaks away below 0)",
    ];

    fn event_indicators(&self, _store: &Store, _t: f64) -> Vec<f64> {
        let p = &self.params;
        let x = &self.x;
        let xf = p.lf * x[0];
        vec![
            p.y_stop - x[2],
            p.y_stop + x[2],
            p.x0 - xf,
            p.x0 + xf,
            x[5] - P_VACUUM,
            x[6] - P_VACUUM,
            self.with_average(&Inputs::from_store(_store), |avg| match avg {
                Some(_) => None,
                None => friction_switch(p, &Inputs::from_store(_store), self.friction, x),
            })
            .unwrap_or(1.0),
        ]
    }

    fn update_discrete_states(&mut self, store: &Store, _t: f64) -> bool {
        let u = Inputs::from_store(store);
        if self.with_average(&u, |avg| avg.is_some()) {
            return false;
        }
        match friction_switch(&self.params, &u, self.friction, &self.x) {
            Some(g) if g < 0.0 => self.switch_friction(&u),
            _ => false,
        }
    }

    fn do_step(
        &mut self,
        store: &Store,
        t: f64,
        h: f64,
        events: &mut Vec<Event>,
    ) -> Result<(), ModelError> {
        let u = Inputs::from_store(store);
        if wants_average(&self.params, &u) && self.read_off_ahead(&u, t, h) {
            self.friction_after_average(&u);
            self.report_events(&u, t + h, events);
            return Ok(());
        }
        let opts = self.options();
        if wants_average(&self.params, &u) {
            let slot = self.average.get_mut();
            refresh_average(slot, &self.params, &u);
            if let Some(avg) = slot.as_ref().filter(|a| a.applies()) {
                // the slow model: mean current, averaged friction, no switches
                let p = avg.slow_params(&self.params);
                let mut ode =
                    ValveOde::new(&p, DitherAverage::slow_inputs(&u), self.t0, self.friction);
                ode.averaged = Some(avg);
                // inputs held since the last point: the averaged model steps
                // past the points (from the end of the step it stands in)
                let held = self.held == Some(u);
                let (ts, mut x) = match self.ahead.filter(|a| held && a.stands_at(t, h)) {
                    Some(a) => (a.step.t_end, a.step.x_end),
                    None => (t, self.x),
                };
                let t1 = t + h;
                self.ahead = if held {
                    let opts = SolverOptions {
                        h_max: held::H_MAX_AHEAD,
                        ..opts
                    };
                    let step = self.solver.advance_beyond(&ode, &opts, ts, t1, &mut x)?;
                    step.map(|step| Ahead { t: t1, step })
                } else {
                    self.solver.advance_to_switch(&ode, &opts, ts, t1, &mut x)?;
                    None
                };
                self.held = Some(u);
                self.x = x;
                self.friction_after_average(&u);
                self.report_events(&u, t1, events);
                return Ok(());
            }
        }
        (self.held, self.ahead) = (None, None);
        let run = Resolved {
            p: &self.params,
            u: &u,
            t0: self.t0,
            opts: &opts,
        };
        (self.x, self.friction) = run.step(&mut self.solver, t, t + h, self.x, self.friction)?;
        self.report_events(&u, t + h, events);
        Ok(())
    }

    fn write_outputs(&self, store: &mut Store, _t: f64) {
        let u = Inputs::from_store(store);
        self.with_average(&u, |avg| {
            let law = avg.map_or(Law::Switched(self.friction), Law::Averaged);
            outputs(&self.params, &u, law, &self.x, &mut |v, value| {
                store.set_real(v as u32, value)
            });
        });
        let mut set = |v: V, value: f64| store.set_real(v as u32, value);
        let lin = self.theory;
        set(V::lin_flapper_fn, lin[0]);
        set(V::lin_flapper_zeta, lin[1]);
        set(V::lin_spool_k, lin[2]);
        set(V::lin_spool_c, lin[3]);
        set(V::lin_gain_y_per_i, lin[4]);
    }

    fn solver_stats(&self) -> SolverStats {
        self.solver.stats
    }
}

/// The paper's linear theory for parameters `p` at supply `ps`: flapper natural
/// frequency [Hz] and damping ratio (eq. (24)), spool stiffness A·ps/Y and damping
/// (eq. (41)), and the static gain Δy/Δi of (24)·(25)·(41) [m/A].
pub fn linear_theory(p: &ValveParams, ps: f64) -> [f64; 5] {
    let k_net = p.net_stiffness();
    let fn_hz = (k_net / p.j).sqrt() / (2.0 * std::f64::consts::PI);
    let zeta = p.bf / (2.0 * (k_net * p.j).sqrt());
    let k_s = p.a_face * ps / p.y0;
    let c_s = p.b
        + p.a_face.powi(2) * (p.rho * ps).sqrt() / (std::f64::consts::PI * p.alpha1 * p.d1 * p.x0);
    let theta_per_i = torque_motor::static_angle(p, 1.0);
    let gain = theta_per_i * p.lf * p.y0 / p.x0;
    [fn_hz, zeta, k_s, c_s, gain]
}

impl ServoValve {
    fn report_events(&mut self, u: &Inputs, t: f64, events: &mut Vec<Event>) {
        // the point only, on every step; its message only when it is new
        let average = wants_average(&self.params, u).then(|| {
            self.with_average(u, |avg| {
                avg.map(|a| {
                    (
                        a.operating_point(),
                        a.y_amplitude,
                        a.v_amplitude,
                        a.play_half_width,
                    )
                })
            })
        });
        if let Some(Some((at, ripple, sliding, play))) = average {
            if self.flags.average_at != Some(at) {
                let [ps, pt, amplitude, frequency] = at;
                events.push(Event::info(
                    "logEvents",
                    format!(
                        "t = {t:.6} s: dither_model = averaged, operating point made at p_S = \
                         {:.3} kgf/cm2, p_T = {:.3} kgf/cm2, {:.3} mA at {frequency} Hz: the \
                         spool's ripple {:.3} um (the resolved spool's first harmonic), its \
                         sliding velocity amplitude {:.3} mm/s (describing function), the \
                         iron's play left {:.3} mA",
                        ps / KGF_PER_CM2,
                        pt / KGF_PER_CM2,
                        amplitude / MA,
                        ripple / UM,
                        sliding * 1e3,
                        play / MA
                    ),
                ));
                self.flags.average_at = Some(at);
            }
        }
        let resolved = matches!(average, Some(None));
        if resolved != self.flags.dither_resolved {
            events.push(if resolved {
                Event::warning(format!(
                    "t = {t:.6} s: dither_model = averaged does not apply: the dither \
                     ({:.3} mA at {} Hz) does not keep the spool sliding against its \
                     friction; the resolved model runs until it does",
                    u.dither_amplitude * 1e3,
                    u.dither_frequency
                ))
            } else {
                Event::info(
                    "logEvents",
                    format!("t = {t:.6} s: dither_model = averaged applies again"),
                )
            });
            self.flags.dither_resolved = resolved;
        }
        let p = &self.params;
        let x = self.x;
        let at_stop = x[2].abs() >= p.y_stop;
        if at_stop != self.flags.spool_at_stop {
            events.push(
                Event::warning(if at_stop {
                    format!(
                        "t = {t:.6} s: spool at its end stop (y = {:.1} um)",
                        x[2] * 1e6
                    )
                } else {
                    format!("t = {t:.6} s: spool left its end stop")
                })
                .regimes(&[(Regime::EndStop, at_stop)]),
            );
            self.flags.spool_at_stop = at_stop;
        }
        let at_nozzle = (p.lf * x[0]).abs() >= p.x0;
        if at_nozzle != self.flags.flapper_at_nozzle {
            events.push(
                Event::warning(if at_nozzle {
                    format!("t = {t:.6} s: flapper touches a nozzle")
                } else {
                    format!("t = {t:.6} s: flapper left the nozzle")
                })
                .regimes(&[(Regime::Touchdown, at_nozzle)]),
            );
            self.flags.flapper_at_nozzle = at_nozzle;
        }
        // dead band: the spool sticks (breakaway friction holds it) or slides
        let stuck = self.friction == Friction::Stuck && p.lock_friction > 0.0;
        if stuck != self.flags.spool_stuck {
            events.push(
                Event::info(
                    "logEvents",
                    if stuck {
                        format!(
                            "t = {t:.6} s: spool sticks (friction holds it at y = {:.2} um)",
                            x[2] * 1e6
                        )
                    } else {
                        format!("t = {t:.6} s: spool breaks away and slides")
                    },
                )
                .regimes(&[(Regime::Stick, stuck), (Regime::Slip, !stuck)]),
            );
            self.flags.spool_stuck = stuck;
        }
        let (_, _, cav) = back_pressures(p, u, &x);
        if cav != self.flags.cavitating {
            events.push(
                Event::warning(if cav {
                    format!(
                        "t = {t:.6} s: nozzle chamber pressure clamped at absolute vacuum (cavitation)"
                    )
                } else {
                    format!("t = {t:.6} s: cavitation ended")
                })
                .regimes(&[(Regime::Cavitation, cav)]),
            );
            self.flags.cavitating = cav;
        }
    }
}
