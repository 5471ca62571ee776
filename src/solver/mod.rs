//! Stiff ODE integration for the small, fixed-size models of this crate.
//!
//! # Method
//!
//! [`Rodas4`] is the linearly-implicit Rosenbrock method RODAS4 of Hairer &
//! Wanner (E. Hairer, G. Wanner, *Solving Ordinary Differential Equations II,
//! Stiff and Differential-Algebraic Problems*, 2nd ed., Springer 1996,
//! Sect. IV.7, and the accompanying Fortran code `rodas.f`, coefficient set
//! `METH = 1`). It has six stages, order 4 with an embedded order-3 solution,
//! is L-stable and stiffly accurate, so it damps infinitely stiff modes
//! completely (the Prothero–Robinson test in `tests.rs` checks this).
//!
//! Each step solves, with `E = I/(h·γ) − J`, `γ = 1/4`, one LU factorisation
//! and six back-substitutions:
//!
//! ```text
//! E·U_i = f(t + α_i h, x + Σ_j a_ij U_j) + Σ_j (c_ij / h) U_j + d_i h ∂f/∂t
//! x̂     = x + Σ_{j<5} a_5j U_j + U_5          (embedded, order 3)
//! x_new = x̂ + U_6                             (solution,  order 4)
//! ```
//!
//! so `U_6` is the local error estimate. The Jacobian `J = ∂f/∂x` and the time
//! derivative `∂f/∂t` are formed by forward finite differences once per
//! accepted step (a rejected step re-uses them, since the point `(t, x)` is
//! unchanged). The coefficients are the published ones (transcribed from the
//! tables of `rodas.f`); they are verified by the convergence-order tests in
//! `tests.rs`, not taken on trust.
//!
//! # Error norm and step control
//!
//! With `sc_i = abs_tol_i + rel_tol · max(|x_old_i|, |x_new_i|)` the error is
//! the RMS norm `err = sqrt(1/N Σ (U_6,i / sc_i)²)`; a step is accepted when
//! `err ≤ 1`. The next step is `h · clamp(0.9 · err^(-1/4), 0.2, 6)`, with the
//! growth factor capped at 1 right after a rejection. A step whose RHS or
//! result is not finite is rejected with `h /= 4`; a singular iteration
//! matrix halves `h`. A step size falling below `h_min` ends the call with
//! [`SolverError::StepTooSmall`].
//!
//! The first step of a fresh integrator (`h_next == 0`) is chosen by Hairer's
//! starting-step heuristic (one extra RHS evaluation). The step proposal is
//! kept in [`Rodas4::h_next`] between calls, so integrating over many short
//! communication intervals costs barely more than one long call.
//!
//! Everything lives on the stack (`nalgebra` fixed-size types); the step loop
//! performs no heap allocation.

#![forbid(unsafe_code)]

mod rodas4;

#[cfg(test)]
mod tests;

pub use rodas4::{Dense, Rodas4};

use nalgebra::SVector;

/// A first-order ODE system `dx/dt = f(t, x)` of fixed size `N`.
pub trait OdeSystem<const N: usize> {
    /// Evaluates the right-hand side `f(t, x)`.
    ///
    /// Returning non-finite values (NaN or ±∞) is allowed: the integrator
    /// treats the trial step as failed and retries with a smaller step.
    fn rhs(&self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N>;

    /// A switching function of a piecewise law (stick/slip): while it is
    /// ≥ 0 the law in `rhs` holds; [`Rodas4::advance_to_switch`] stops the
    /// integration just past the instant it turns negative, so the caller
    /// can switch the law there. `None`: no switch (the default).
    fn switching(&self, _t: f64, _x: &SVector<f64, N>) -> Option<f64> {
        None
    }

    /// The Jacobian's sparsity: bit `j` of row `i` set when `f_i` may
    /// depend on `x_j` (N ≤ 32). The finite-difference Jacobian then
    /// perturbs structurally independent columns together (Curtis–Powell–
    /// Reid grouping): fewer evaluations, the same numbers. `None`: dense.
    fn sparsity(&self) -> Option<[u32; N]> {
        None
    }

    /// `∂f/∂t` at `(t, x)`, exactly, where the system knows it (an autonomous
    /// system: zero): RODAS4 needs it once per step, and differencing it
    /// costs a right-hand side. `None` (the default): differenced.
    fn time_derivative(&self, _t: f64, _x: &SVector<f64, N>) -> Option<SVector<f64, N>> {
        None
    }
}

/// Tolerances and step-size limits for [`Rodas4::integrate`].
///
/// Invalid values are sanitised rather than rejected: negative or NaN
/// tolerances count as 0 (a weight that would be 0 is replaced by the
/// smallest positive `f64`), an `h_max` that is not positive means "no
/// limit", and a negative or NaN `h_min` means 0.
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize, PartialEq)]
pub struct SolverOptions<const N: usize> {
    /// Relative tolerance, applied to `max(|x_old_i|, |x_new_i|)`.
    pub rel_tol: f64,
    /// Absolute tolerance of each state component.
    #[serde(with = "serde_f64_array")]
    pub abs_tol: [f64; N],
    /// Largest step size allowed.
    pub h_max: f64,
    /// Smallest step size allowed before the integrator gives up with
    /// [`SolverError::StepTooSmall`]. The last step of an interval may be
    /// shorter than this (it only closes the gap to `t1`).
    pub h_min: f64,
    /// Largest number of step attempts (accepted, rejected and failed
    /// factorisations together) in one call of [`Rodas4::integrate`].
    pub max_steps_per_call: u32,
}

impl<const N: usize> SolverOptions<N> {
    /// Options for a model whose state `i` has the typical magnitude
    /// `scale[i]`: abs_tol_i = rel_tol · scale_i, steps up to `h_max`.
    pub fn scaled(rel_tol: f64, scale: [f64; N], h_max: f64) -> Self {
        let mut abs_tol = [0.0; N];
        for (a, s) in abs_tol.iter_mut().zip(scale) {
            *a = rel_tol * s;
        }
        SolverOptions {
            rel_tol,
            abs_tol,
            h_max,
            h_min: 1e-14,
            max_steps_per_call: 2_000_000,
        }
    }

    /// Options with one absolute tolerance for every component, no step-size
    /// limits (`h_max = ∞`, `h_min = 0`) and at most 100 000 step attempts
    /// per call.
    pub fn uniform(rel_tol: f64, abs_tol: f64) -> Self {
        Self {
            rel_tol,
            abs_tol: [abs_tol; N],
            h_max: f64::INFINITY,
            h_min: 0.0,
            max_steps_per_call: 100_000,
        }
    }
}

/// Work counters of an integrator, accumulated over all calls since the last
/// [`Rodas4::reset`].
#[derive(Clone, Copy, Debug, Default, serde::Serialize, serde::Deserialize, PartialEq)]
pub struct SolverStats {
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps (error too large, or a non-finite trial step).
    pub rejected: u64,
    /// Evaluations of [`OdeSystem::rhs`], including those for the
    /// finite-difference Jacobian and the starting-step estimate.
    pub rhs_evals: u64,
    /// Finite-difference Jacobians formed.
    pub jacobian_evals: u64,
    /// LU factorisations that failed because the iteration matrix was
    /// singular (each one halves the step).
    pub lu_failures: u64,
    /// Size of the last accepted step.
    pub last_h: f64,
}

impl SolverStats {
    /// The work done since `before` (counters differenced; `last_h` as now).
    pub fn since(&self, before: &SolverStats) -> SolverStats {
        SolverStats {
            accepted: self.accepted.saturating_sub(before.accepted),
            rejected: self.rejected.saturating_sub(before.rejected),
            rhs_evals: self.rhs_evals.saturating_sub(before.rhs_evals),
            jacobian_evals: self.jacobian_evals.saturating_sub(before.jacobian_evals),
            lu_failures: self.lu_failures.saturating_sub(before.lu_failures),
            last_h: self.last_h,
        }
    }
}

/// Why [`Rodas4::integrate`] stopped before reaching `t1`.
///
/// In every case the state passed in holds the last accepted (finite) state.
#[derive(Debug, Clone, PartialEq)]
pub enum SolverError {
    /// The step size fell below `h_min` (or below the resolution of `t`).
    StepTooSmall {
        /// Time of the last accepted state.
        t: f64,
        /// The step size that was too small.
        h: f64,
    },
    /// `max_steps_per_call` step attempts did not reach `t1`.
    TooManySteps {
        /// Time of the last accepted state.
        t: f64,
    },
    /// The initial state, the time interval, the RHS at an accepted state, or
    /// its finite-difference Jacobian is not finite.
    NonFinite {
        /// Time at which the non-finite value appeared.
        t: f64,
    },
}

impl std::fmt::Display for SolverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolverError::StepTooSmall { t, h } => {
                write!(f, "step size {h:e} too small at t = {t}")
            }
            SolverError::TooManySteps { t } => {
                write!(f, "too many steps in one call, stopped at t = {t}")
            }
            SolverError::NonFinite { t } => write!(f, "non-finite value at t = {t}"),
        }
    }
}

impl std::error::Error for SolverError {}

/// Serde support for `[f64; N]` with a const-generic `N` (serde itself only
/// implements arrays up to length 32). Serialised as a tuple of `N` floats,
/// the same layout serde uses for fixed-size arrays.
mod serde_f64_array {
    use serde::de::{Error, SeqAccess, Visitor};
    use serde::ser::SerializeTuple;
    use serde::{Deserializer, Serializer};

    pub fn serialize<S: Serializer, const N: usize>(a: &[f64; N], s: S) -> Result<S::Ok, S::Error> {
        let mut tup = s.serialize_tuple(N)?;
        for v in a {
            tup.serialize_element(v)?;
        }
        tup.end()
    }

    struct ArrayVisitor<const N: usize>;

    impl<'de, const N: usize> Visitor<'de> for ArrayVisitor<N> {
        type Value = [f64; N];

        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            write!(f, "an array of {N} floats")
        }

        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
            let mut out = [0.0; N];
            for (i, slot) in out.iter_mut().enumerate() {
                *slot = seq
                    .next_element()?
                    .ok_or_else(|| A::Error::invalid_length(i, &self))?;
            }
            Ok(out)
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>, const N: usize>(
        d: D,
    ) -> Result<[f64; N], D::Error> {
        d.deserialize_tuple(N, ArrayVisitor::<N>)
    }
}
