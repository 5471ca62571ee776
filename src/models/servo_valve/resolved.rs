//! The resolved model (the dither in the current, the spool's stick/slip
//! switched) stepped through its switches, and its periodic motion under
//! the dither at null, which gives the averaged model its spool ripple
//! (docs/dither_averaging.md).

use super::{error_scale, Friction, MAX_SWITCHES_PER_STEP};
use super::{friction_at_rest, next_friction, Inputs, ServoValve, ValveOde, ValveParams, N};
use crate::model::ModelError;
use crate::solver::{Rodas4, SolverOptions};
use std::f64::consts::PI;

/// The resolved model (the dither in the current, stick/slip switched)
/// over one stretch of time.
pub(crate) struct Resolved<'a> {
    pub p: &'a ValveParams,
    pub u: &'a Inputs,
    /// When the dither's phase is 0.
    pub t0: f64,
    pub opts: &'a SolverOptions<N>,
}

impl Resolved<'_> {
    /// The state and friction at `t_end` from `(x, friction)` at `t`:
    /// integrated on a copy (a failure leaves the caller's state as it
    /// was), stopping at every stick/slip switch to change the friction
    /// law there.
    pub fn step(
        &self,
        solver: &mut Rodas4,
        t: f64,
        t_end: f64,
        mut x: [f64; N],
        mut friction: Friction,
    ) -> Result<([f64; N], Friction), ModelError> {
        let mut t0 = t;
        for _ in 0..MAX_SWITCHES_PER_STEP {
            let ode = ValveOde::new(self.p, *self.u, self.t0, friction);
            match solver.advance_to_switch(&ode, self.opts, t0, t_end, &mut x)? {
                None => return Ok((x, friction)),
                Some(ts) => {
                    friction = next_friction(self.p, self.u, friction, &mut x);
                    t0 = ts;
                }
            }
        }
        Err(ModelError::TooManySwitches {
            limit: MAX_SWITCHES_PER_STEP,
            t,
            t_end,
        })
    }
}

/// How long the motion is integrated before the ripple is read (at least
/// one period): the flapper's transient and the spool's first reversals
/// [s]; 5 periods of the paper's 100 Hz dither.
const SETTLE: f64 = 0.05;
/// Periods the first harmonic is read over.
const MEASURED_PERIODS: usize = 2;
/// Samples per period (the integration's points and the DFT's).
const SAMPLES: usize = 16;
/// The integration's tolerance (the first harmonic within 0.2 % of a run
/// at 1e-8 with 64 samples over 10 periods after 30, at 3, 5 and 10 mA).
const RIPPLE_TOL: f64 = 1e-5;

/// The spool's ripple [m]: the first harmonic, at the dither frequency, of
/// the resolved valve's periodic motion at null (no mean current) under
/// the dither of `u` at its supply and tank pressures: integrated from the
/// null equilibrium with its stick/slip friction and the iron's play, the
/// spool dwelling at each reversal as it does (which the describing
/// function of a sliding spool leaves out). The port pressures do not act
/// on the spool.
pub fn spool_ripple(p: &ValveParams, u: &Inputs) -> Result<f64, ModelError> {
    let u0 = Inputs { i_diff: 0.0, ..*u };
    let mut x = ServoValve::steady_state(p, &u0);
    let mut friction = friction_at_rest(p, &u0, &x);
    let opts = SolverOptions::scaled(RIPPLE_TOL, error_scale(p), 1e-3);
    let run = Resolved {
        p,
        u: &u0,
        t0: 0.0,
        opts: &opts,
    };
    let mut solver = Rodas4::new();
    let h = 1.0 / (u.dither_frequency * SAMPLES as f64);
    let settle = ((SETTLE * u.dither_frequency).ceil() as usize).max(1);
    let mut y = [0.0; 2];
    for k in 0..(settle + MEASURED_PERIODS) * SAMPLES {
        let t = k as f64 * h;
        (x, friction) = run.step(&mut solver, t, t + h, x, friction)?;
        if k >= settle * SAMPLES {
            let th = 2.0 * PI * ((k + 1) % SAMPLES) as f64 / SAMPLES as f64;
            let (s, c) = th.sin_cos();
            y = [y[0] + x[2] * s, y[1] + x[2] * c];
        }
    }
    Ok(y[0].hypot(y[1]) / (0.5 * (MEASURED_PERIODS * SAMPLES) as f64))
}
