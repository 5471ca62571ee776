//! The NC position loop: a proportional controller with optional velocity
//! feed-forward, current-limited, whose output drives the servo valve.
//!
//! With a valve whose flow is proportional to current (Q = K_q·A·i) the
//! table speed is v = K_q·i, so
//!
//! ```text
//! i_cmd = K_v·(x_ref − x)/K_q + ff·v_ref/K_q,   |i_cmd| ≤ i_max
//! ```
//!
//! makes K_v the true position loop gain [1/s]: v = K_v·e + ff·v_ref. At a
//! constant feed v the following error settles at e = (1 − ff)·v/K_v.

use super::params::AxisParams;
use super::variables::FA;
use crate::autodiff::Real;
use crate::variables::Store;

/// The loop gains, tunable during the run (read at every communication point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// Position loop gain K_v [1/s].
    pub k_v: f64,
    /// Velocity feed-forward fraction ff, 0..1.
    pub ff: f64,
}

impl Gains {
    pub fn from_store(s: &Store) -> Self {
        Gains {
            k_v: s.real(FA::K_v as u32),
            ff: s.real(FA::velocity_feedforward as u32),
        }
    }
}

/// The controller output: the current and whether it is limited.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command<T = f64> {
    /// Valve current [A], within ±i_max.
    pub i: T,
    /// The unlimited demand exceeded ±i_max.
    pub saturated: bool,
}

/// The current command for reference (x_ref, v_ref) and table position x.
#[inline]
pub fn current<T: Real>(p: &AxisParams, g: &Gains, x_ref: T, v_ref: f64, x: T) -> Command<T> {
    let demand = ((x_ref - x) * g.k_v + g.ff * v_ref) / p.k_q;
    Command {
        i: demand.clamp_c(-p.i_max, p.i_max),
        saturated: demand.re().abs() > p.i_max,
    }
}
