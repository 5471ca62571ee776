//! The averaged valve's steps past the communication points: while its
//! inputs are held (the same values at two points running) it has no
//! switch and nothing that changes at a point, so RODAS4 takes the steps
//! its error control allows, across the points, and each point is read off
//! the dense output of the step that covers it (docs/performance.md).
//! The step is kept with the model (and its FMU state); a changed input, or
//! a point it does not stand at, starts again from the state at the point.

use super::{Inputs, ServoValve, N};
use crate::solver::Dense;
use serde::{Deserialize, Serialize};

/// The longest step the averaged model takes past communication points
/// while its inputs are held [s].
pub const H_MAX_AHEAD: f64 = 0.1;

/// A step of the averaged model that ran past the communication point,
/// integrated with the inputs the model holds (`ServoValve::held`: the two
/// are set together, and the step dropped wherever the inputs change).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Ahead {
    /// The communication point the valve stands at, inside the step.
    pub t: f64,
    pub step: Dense<N>,
}

impl Ahead {
    /// True when standing at the point `t` (the host's `t` may differ from
    /// the last `t + h` in its last bits, as the simulation's own check of
    /// the communication point allows).
    pub fn stands_at(&self, t: f64, h: f64) -> bool {
        (self.t - t).abs() <= 1e-9 * h
    }
}

impl ServoValve {
    /// The point `t + h` read off the step the valve stands in, where the
    /// inputs are held and the step covers it; false: integrate.
    pub(super) fn read_off_ahead(&mut self, u: &Inputs, t: f64, h: f64) -> bool {
        let t1 = t + h;
        let held = self.held == Some(*u);
        match self.ahead.as_mut() {
            Some(a) if held && a.stands_at(t, h) && a.step.covers(t1) => {
                self.x = a.step.at(t1);
                a.t = t1;
                true
            }
            _ => false,
        }
    }
}
