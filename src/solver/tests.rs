//! Tests of the RODAS4 integrator: convergence order (verifies the
//! coefficients), stiff accuracy / L-stability, a chemical-kinetics benchmark,
//! step-size memory across calls, and robustness against non-finite RHS.

use super::*;
use nalgebra::SVector;
use std::f64::consts::PI;

// ---------------------------------------------------------------------------
// Test problems.
// ---------------------------------------------------------------------------

/// Non-stiff, non-autonomous, partly nonlinear and coupled 4-state system with
/// a known solution:
/// * `y' = -y + sin t`, `y(0) = 1`: `y = (sin t − cos t)/2 + 1.5 e^(−t)`;
/// * `w' = cos(t)·w`, `w(0) = 1`: `w = exp(sin t)`;
/// * `u' = (u1² + u2²)·(−u2, u1)`, `u(0) = (1, 0)`: `u = (cos t, sin t)`.
struct Mixed;

impl OdeSystem<4> for Mixed {
    fn rhs(&self, t: f64, x: &SVector<f64, 4>) -> SVector<f64, 4> {
        let r2 = x[2] * x[2] + x[3] * x[3];
        SVector::<f64, 4>::new(-x[0] + t.sin(), t.cos() * x[1], -r2 * x[3], r2 * x[2])
    }
}

fn mixed_exact(t: f64) -> SVector<f64, 4> {
    SVector::<f64, 4>::new(
        0.5 * (t.sin() - t.cos()) + 1.5 * (-t).exp(),
        t.sin().exp(),
        t.cos(),
        t.sin(),
    )
}

fn mixed_x0() -> SVector<f64, 4> {
    SVector::<f64, 4>::new(1.0, 1.0, 1.0, 0.0)
}

/// Prothero–Robinson: `y' = −λ (y − cos t) − sin t`, exact `y = cos t`.
struct ProtheroRobinson {
    lambda: f64,
}

impl OdeSystem<1> for ProtheroRobinson {
    fn rhs(&self, t: f64, x: &SVector<f64, 1>) -> SVector<f64, 1> {
        SVector::<f64, 1>::new(-self.lambda * (x[0] - t.cos()) - t.sin())
    }
}

/// Robertson's chemical kinetics.
struct Robertson;

impl OdeSystem<3> for Robertson {
    fn rhs(&self, _t: f64, y: &SVector<f64, 3>) -> SVector<f64, 3> {
        let r1 = 0.04 * y[0];
        let r2 = 1e4 * y[1] * y[2];
        let r3 = 3e7 * y[1] * y[1];
        SVector::<f64, 3>::new(-r1 + r2, r1 - r2 - r3, r3)
    }
}

/// Damped oscillator `x'' + 2ζω x' + ω² x = 0` as `(x, v)`.
struct Oscillator {
    omega: f64,
    zeta: f64,
}

impl OdeSystem<2> for Oscillator {
    fn rhs(&self, _t: f64, x: &SVector<f64, 2>) -> SVector<f64, 2> {
        SVector::<f64, 2>::new(
            x[1],
            -2.0 * self.zeta * self.omega * x[1] - self.omega * self.omega * x[0],
        )
    }
}

impl Oscillator {
    fn servo() -> Self {
        Self {
            omega: 2.0 * PI * 400.0,
            zeta: 0.15,
        }
    }

    /// Displacement for `x(0) = 1`, `v(0) = 0`.
    fn exact(&self, t: f64) -> f64 {
        let s = self.zeta * self.omega;
        let wd = self.omega * (1.0 - self.zeta * self.zeta).sqrt();
        (-s * t).exp() * ((wd * t).cos() + s / wd * (wd * t).sin())
    }
}

/// `x' = 1` whose RHS is NaN once `x > 1` (e.g. a model leaving its domain).
struct NanBeyondOne;

impl OdeSystem<1> for NanBeyondOne {
    fn rhs(&self, _t: f64, x: &SVector<f64, 1>) -> SVector<f64, 1> {
        if x[0] > 1.0 {
            SVector::<f64, 1>::new(f64::NAN)
        } else {
            SVector::<f64, 1>::new(1.0)
        }
    }
}

fn max_abs<const N: usize>(v: &SVector<f64, N>) -> f64 {
    v.iter().fold(0.0_f64, |m, a| m.max(a.abs()))
}

// ---------------------------------------------------------------------------
// 1. Order of convergence.
// ---------------------------------------------------------------------------

/// Fixed-step global errors at t = 2 for h = 0.1, 0.05, 0.025, 0.0125 must
/// shrink like h^4 (observed order between 3.5 and 4.5; measured 4.06, 3.77,
/// 3.92). This pins the coefficients: a typo in any of them drops the order
/// to 3 or less. (Much smaller h is not useful: there the O(h·δJ) error of
/// the finite-difference Jacobian, ~1e-10 here, takes over.)
#[test]
fn fixed_step_global_order_is_four() {
    let opts = SolverOptions::<4>::uniform(1e-6, 1e-6);
    let t_end = 2.0;
    let mut errs = Vec::new();
    for n in [20usize, 40, 80, 160] {
        let h = t_end / n as f64;
        let mut solver = Rodas4::new();
        let mut x = mixed_x0();
        for k in 0..n {
            let (x_new, _, _) = solver
                .fixed_step(&Mixed, &opts, k as f64 * h, h, &x)
                .expect("finite step");
            x = x_new;
        }
        errs.push(max_abs(&(x - mixed_exact(t_end))));
    }
    for w in errs.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!(
            (3.5..4.5).contains(&order),
            "observed order {order} (errors {errs:?})"
        );
    }
}

/// The local error estimate `U_6` (difference between the order-4 and the
/// embedded order-3 solution) must scale like h^4, and the one-step error
/// of the order-4 solution like h^5.
#[test]
fn local_error_and_estimate_orders() {
    let opts = SolverOptions::<4>::uniform(1e-6, 1e-6);
    let t0 = 0.3;
    let x0 = mixed_exact(t0);
    let mut est = Vec::new();
    let mut loc = Vec::new();
    for h in [0.1, 0.05, 0.025] {
        let mut solver = Rodas4::new();
        let (x1, err, _) = solver
            .fixed_step(&Mixed, &opts, t0, h, &x0)
            .expect("finite step");
        est.push(max_abs(&err));
        loc.push(max_abs(&(x1 - mixed_exact(t0 + h))));
    }
    for w in est.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!(
            (3.6..4.6).contains(&order),
            "estimate order {order} {est:?}"
        );
    }
    for w in loc.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!((4.5..5.6).contains(&order), "local order {order} {loc:?}");
    }
}

/// Adaptive runs: the error decreases monotonically with the tolerance and
/// the tightest run is within 1e-7 (relative to the solution's size).
#[test]
fn adaptive_error_decreases_with_tolerance() {
    let t_end = 5.0;
    let exact = mixed_exact(t_end);
    let mut errs = Vec::new();
    for tol in [1e-4, 1e-6, 1e-8] {
        let opts = SolverOptions::<4>::uniform(tol, tol);
        let mut solver = Rodas4::new();
        let mut x = mixed_x0();
        solver
            .integrate(&Mixed, &opts, 0.0, t_end, &mut x)
            .expect("integration succeeds");
        errs.push(max_abs(&(x - exact)) / max_abs(&exact));
    }
    assert!(errs[0] > errs[1] && errs[1] > errs[2], "errors {errs:?}");
    assert!(errs[2] < 1e-7, "errors {errs:?}");
}

// ---------------------------------------------------------------------------
// 2. Stiffness / L-stability.
// ---------------------------------------------------------------------------

#[test]
fn prothero_robinson_stiff() {
    let sys = ProtheroRobinson { lambda: 1e6 };
    let mut opts = SolverOptions::<1>::uniform(1e-6, 1e-8);
    opts.max_steps_per_call = 1_000_000;
    let mut solver = Rodas4::new();
    let mut x = SVector::<f64, 1>::new(1.0);
    solver
        .integrate(&sys, &opts, 0.0, 10.0, &mut x)
        .expect("integration succeeds");
    let err = (x[0] - 10.0_f64.cos()).abs();
    assert!(err < 1e-5, "error {err}");
    assert!(
        solver.stats.accepted < 2000,
        "accepted steps {}",
        solver.stats.accepted
    );
}

/// L-stability: one huge step on `y' = −λ y` with `hλ = 1e12` must damp the
/// solution essentially to zero (stability function R(∞) = 0).
#[test]
fn l_stable_single_step() {
    let sys = ProtheroRobinson { lambda: 1e12 };
    let opts = SolverOptions::<1>::uniform(1e-6, 1e-8);
    // y − cos t starts at 1, so the exact deviation after the step is ~0.
    let mut solver = Rodas4::new();
    let x0 = SVector::<f64, 1>::new(2.0);
    let (x1, _, _) = solver
        .fixed_step(&sys, &opts, 0.0, 1.0, &x0)
        .expect("finite step");
    let dev = (x1[0] - 1.0_f64.cos()).abs();
    assert!(dev < 1e-6, "deviation {dev}");
}

// ---------------------------------------------------------------------------
// 3. Robertson.
// ---------------------------------------------------------------------------

#[test]
fn robertson_reference_and_mass_conservation() {
    let mut opts = SolverOptions::<3>::uniform(1e-6, 1e-10);
    opts.max_steps_per_call = 1_000_000;
    let mut solver = Rodas4::new();
    let mut y = SVector::<f64, 3>::new(1.0, 0.0, 0.0);
    solver
        .integrate(&Robertson, &opts, 0.0, 40.0, &mut y)
        .expect("integration succeeds");
    let reference = [0.715_827_068_7, 9.185_534_764e-6, 0.284_163_745_8];
    for i in 0..3 {
        let rel = (y[i] - reference[i]).abs() / reference[i];
        assert!(rel < 1e-5, "component {i}: {} vs {}", y[i], reference[i]);
    }
    let mass = y.sum();
    assert!((mass - 1.0).abs() < 1e-9, "mass {mass}");
}

// ---------------------------------------------------------------------------
// 4. Damped oscillator, single call versus 1 ms chunks.
// ---------------------------------------------------------------------------

fn oscillator_opts(osc: &Oscillator) -> SolverOptions<2> {
    let mut opts = SolverOptions::<2>::uniform(1e-7, 1e-10);
    opts.abs_tol[1] = 1e-10 * osc.omega;
    opts
}

#[test]
fn damped_oscillator_single_and_chunked() {
    let osc = Oscillator::servo();
    let opts = oscillator_opts(&osc);
    let t_end = 0.02;

    let mut single = Rodas4::new();
    let mut xs = SVector::<f64, 2>::new(1.0, 0.0);
    single
        .integrate(&osc, &opts, 0.0, t_end, &mut xs)
        .expect("integration succeeds");
    let err = (xs[0] - osc.exact(t_end)).abs();
    assert!(err < 1e-5, "single-call error {err}");

    let mut chunked = Rodas4::new();
    let mut xc = SVector::<f64, 2>::new(1.0, 0.0);
    for k in 0..20 {
        let (a, b) = (k as f64 * 1e-3, (k + 1) as f64 * 1e-3);
        chunked
            .integrate(&osc, &opts, a, b, &mut xc)
            .expect("integration succeeds");
        let err = (xc[0] - osc.exact(b)).abs();
        assert!(err < 1e-5, "chunked error {err} at t = {b}");
    }
    assert!(
        (xc[0] - xs[0]).abs() < 1e-5 && (xc[1] - xs[1]).abs() < 1e-5 * osc.omega,
        "chunked {xc:?} vs single {xs:?}"
    );
    let n_single = single.stats.accepted + single.stats.rejected;
    let n_chunked = chunked.stats.accepted + chunked.stats.rejected;
    assert!(
        n_chunked as f64 <= 1.5 * n_single as f64,
        "chunked {n_chunked} steps vs single {n_single}"
    );
}

/// The dense output is of order 3: its error at mid-step falls as h⁴ (local),
/// so a wrong coefficient (which leaves it of order 1 or 2) is caught.
#[test]
fn dense_output_order_three() {
    let opts = SolverOptions::<4>::uniform(1e-6, 1e-6);
    let mut solver = Rodas4::new();
    let t = 0.3;
    let x0 = mixed_exact(t);
    let err = |h: f64, s: f64| {
        let mut solver = solver;
        let (_, _, d) = solver
            .fixed_step(&Mixed, &opts, t, h, &x0)
            .expect("finite step");
        max_abs(&(SVector::from(d.at(t + s * h)) - mixed_exact(t + s * h)))
    };
    for s in [0.3, 0.5, 0.8] {
        let (e1, e2) = (err(0.08, s), err(0.04, s));
        let order = (e1 / e2).log2();
        assert!(
            (3.5..=4.7).contains(&order),
            "local dense-output error slope {order} at s = {s} ({e1:e}, {e2:e})"
        );
    }
    // at its ends it is the step's own states
    let (x1, _, d) = solver.fixed_step(&Mixed, &opts, t, 0.05, &x0).unwrap();
    assert_eq!(SVector::from(d.x_end), x1);
    assert_eq!(d.at(t), d.x_start);
    assert_eq!(d.at(t + 0.05), d.x_end);
}

/// Stepping past the communication points: the states read off the dense
/// output at every 1 ms point are within the tolerance, and once the
/// oscillation has died away the steps outgrow the grid (landing on each
/// point would take 200 steps for 200 points).
#[test]
fn advance_beyond_reads_the_grid_off_longer_steps() {
    let osc = Oscillator::servo();
    let mut opts = oscillator_opts(&osc);
    opts.h_max = 0.05;
    let mut solver = Rodas4::new();
    let mut x = [1.0, 0.0];
    let mut dense = None::<super::rodas4::Dense<2>>;
    let (mut worst, mut steps_at_half) = (0.0f64, 0);
    for k in 1..=400 {
        if k == 201 {
            steps_at_half = solver.stats.accepted;
        }
        let t1 = k as f64 * 1e-3;
        x = match dense {
            Some(d) if d.covers(t1) => d.at(t1),
            _ => {
                let (ts, mut xs) = dense.map_or((0.0, x), |d| (d.t_end, d.x_end));
                let d = solver
                    .advance_beyond(&osc, &opts, ts, t1, &mut xs)
                    .expect("integration succeeds")
                    .expect("a step past t1");
                assert!(d.covers(t1) && d.t_start >= ts);
                dense = Some(d);
                xs
            }
        };
        worst = worst.max((x[0] - osc.exact(t1)).abs());
    }
    assert!(worst < 1e-6, "worst error on the grid {worst:e}");
    // decayed below its tolerance by 0.2 s: the steps grow to h_max
    let late = solver.stats.accepted - steps_at_half;
    assert!(late <= 10, "{late} steps for the 200 points after 0.2 s");
    // an empty interval takes no step and gives none
    let before = x;
    let none = solver
        .advance_beyond(&osc, &opts, 0.4, 0.4, &mut x)
        .unwrap();
    assert!(none.is_none() && x == before);
}

/// Landing exactly on `t1` and remembering the un-shortened step.
#[test]
fn lands_on_t1_and_remembers_step() {
    let osc = Oscillator::servo();
    let opts = oscillator_opts(&osc);
    let mut solver = Rodas4::new();
    let mut x = SVector::<f64, 2>::new(1.0, 0.0);
    solver.integrate(&osc, &opts, 0.0, 1e-3, &mut x).unwrap();
    let h_natural = solver.h_next;
    // The natural step here is ~2e-5 s; 0 would mean "no memory".
    assert!(h_natural > 1e-6, "h_next {h_natural}");
    // A tiny interval forces a tiny last step; the memory must survive.
    solver
        .integrate(&osc, &opts, 1e-3, 1e-3 + 1e-9, &mut x)
        .unwrap();
    assert!(solver.stats.last_h <= 1e-9 * 1.000_001);
    assert!(
        solver.h_next >= 0.5 * h_natural,
        "h_next {} vs {h_natural}",
        solver.h_next
    );
}

// ---------------------------------------------------------------------------
// 5. Non-finite RHS.
// ---------------------------------------------------------------------------

#[test]
fn nan_rhs_gives_error_not_panic() {
    for h_min in [1e-10, 0.0] {
        let mut opts = SolverOptions::<1>::uniform(1e-6, 1e-8);
        opts.h_min = h_min;
        let mut solver = Rodas4::new();
        let mut x = SVector::<f64, 1>::new(0.0);
        let r = solver.integrate(&NanBeyondOne, &opts, 0.0, 2.0, &mut x);
        assert!(r.is_err(), "h_min {h_min}: expected an error, got {r:?}");
        assert!(x[0].is_finite() && x[0] <= 1.0, "x = {}", x[0]);
        assert!(x[0] > 0.99, "x = {} (should get close to 1)", x[0]);
    }
}

#[test]
fn nonfinite_inputs_are_errors() {
    let opts = SolverOptions::<1>::uniform(1e-6, 1e-8);
    let mut solver = Rodas4::new();
    let mut x = SVector::<f64, 1>::new(f64::NAN);
    assert!(matches!(
        solver.integrate(&NanBeyondOne, &opts, 0.0, 1.0, &mut x),
        Err(SolverError::NonFinite { .. })
    ));
    let mut x = SVector::<f64, 1>::new(2.0); // RHS is NaN right away
    assert!(matches!(
        solver.integrate(&NanBeyondOne, &opts, 0.0, 1.0, &mut x),
        Err(SolverError::NonFinite { .. })
    ));
    assert_eq!(x[0], 2.0);
}

#[test]
fn too_many_steps() {
    let osc = Oscillator::servo();
    let mut opts = oscillator_opts(&osc);
    opts.max_steps_per_call = 5;
    let mut solver = Rodas4::new();
    let mut x = SVector::<f64, 2>::new(1.0, 0.0);
    let r = solver.integrate(&osc, &opts, 0.0, 0.02, &mut x);
    assert!(matches!(r, Err(SolverError::TooManySteps { .. })), "{r:?}");
    assert!(x[0].is_finite() && x[1].is_finite());
}

/// A singular iteration matrix must not panic: `x' = 32 x` with a first step
/// of 0.125 makes `I/(hγ) − J` exactly singular.
#[test]
fn singular_matrix_halves_step() {
    struct Linear(f64);
    impl OdeSystem<1> for Linear {
        fn rhs(&self, _t: f64, x: &SVector<f64, 1>) -> SVector<f64, 1> {
            SVector::<f64, 1>::new(self.0 * x[0])
        }
    }
    // J = 4 / h0 with h0 = 0.125 makes 1/(h0·γ) − J = 32 − 32 = 0.
    let sys = Linear(32.0);
    let mut opts = SolverOptions::<1>::uniform(1e-6, 1e-8);
    opts.h_max = 0.125;
    let mut solver = Rodas4 {
        h_next: 0.125,
        stats: SolverStats::default(),
    };
    let mut x = SVector::<f64, 1>::new(1e-3);
    // The FD Jacobian of this linear RHS is exact (powers of two), so the
    // first trial hits an exactly singular matrix: it must be counted, the
    // step halved, and the result still be correct.
    solver
        .integrate(&sys, &opts, 0.0, 0.25, &mut x)
        .expect("integration succeeds");
    let exact = 1e-3 * (32.0_f64 * 0.25).exp();
    assert!((x[0] - exact).abs() / exact < 1e-4, "{} vs {exact}", x[0]);
    assert_eq!(solver.stats.lu_failures, 1, "{:?}", solver.stats);
}

#[test]
fn serde_round_trip() {
    let osc = Oscillator::servo();
    let opts = oscillator_opts(&osc);
    let mut solver = Rodas4::new();
    let mut x = SVector::<f64, 2>::new(1.0, 0.0);
    solver.integrate(&osc, &opts, 0.0, 1e-3, &mut x).unwrap();
    let bytes = bincode::serialize(&solver).unwrap();
    let back: Rodas4 = bincode::deserialize(&bytes).unwrap();
    assert_eq!(back, solver);
    let bytes = bincode::serialize(&opts).unwrap();
    let back: SolverOptions<2> = bincode::deserialize(&bytes).unwrap();
    assert_eq!(back, opts);
}

#[test]
fn reset_and_noop_interval() {
    let osc = Oscillator::servo();
    let opts = oscillator_opts(&osc);
    let mut solver = Rodas4::default();
    let mut x = SVector::<f64, 2>::new(1.0, 0.0);
    solver.integrate(&osc, &opts, 0.0, 1e-3, &mut x).unwrap();
    assert!(solver.h_next > 0.0 && solver.stats.accepted > 0);
    let before = (solver, x);
    solver.integrate(&osc, &opts, 1e-3, 1e-3, &mut x).unwrap();
    assert_eq!((solver, x), before);
    solver.reset();
    assert_eq!(solver, Rodas4::new());
}

// ---------------------------------------------------------------------------
// Switching and the grouped Jacobian.
// ---------------------------------------------------------------------------

/// A ball under gravity: x = (height, velocity), switching at height 0.
struct Falling;

impl OdeSystem<2> for Falling {
    fn rhs(&self, _t: f64, x: &SVector<f64, 2>) -> SVector<f64, 2> {
        SVector::<f64, 2>::new(x[1], -9.81)
    }
    fn switching(&self, _t: f64, x: &SVector<f64, 2>) -> Option<f64> {
        Some(x[0])
    }
}

#[test]
fn integration_stops_just_past_the_switch() {
    // from 1 m at rest the ball reaches 0 at t = sqrt(2/g)
    let mut s = Rodas4::new();
    let opts = SolverOptions::<2>::scaled(1e-8, [1.0, 1.0], 1.0);
    let mut x = [1.0, 0.0];
    let ts = s
        .advance_to_switch(&Falling, &opts, 0.0, 2.0, &mut x)
        .expect("integrates")
        .expect("the switch is inside the interval");
    let exact = (2.0f64 / 9.81).sqrt();
    assert!((ts - exact).abs() < 1e-7, "{ts} vs {exact}");
    assert!(x[0] < 0.0 && x[0] > -1e-6, "just past the switch: {}", x[0]);
    // with nothing to switch, the same call integrates to its end
    let mut y = [5.0, 0.0];
    let end = s
        .advance_to_switch(&Falling, &opts, 0.0, 0.5, &mut y)
        .expect("integrates");
    assert!(end.is_none() && (y[0] - (5.0 - 0.5 * 9.81 * 0.25)).abs() < 1e-7);
}

/// The same system without its sparsity: the dense Jacobian.
struct Dense<'a, S>(&'a S);

impl<const N: usize, S: OdeSystem<N>> OdeSystem<N> for Dense<'_, S> {
    fn rhs(&self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N> {
        self.0.rhs(t, x)
    }
    fn switching(&self, t: f64, x: &SVector<f64, N>) -> Option<f64> {
        self.0.switching(t, x)
    }
}

fn grouped_matches_dense<const N: usize, S: OdeSystem<N>>(
    sys: &S,
    opts: &SolverOptions<N>,
    x0: [f64; N],
    t1: f64,
) {
    let (mut a, mut b) = (Rodas4::new(), Rodas4::new());
    let (mut xa, mut xb) = (x0, x0);
    let mut t = 0.0;
    while t < t1 {
        let ta = a
            .advance_to_switch(sys, opts, t, t1, &mut xa)
            .expect("grouped");
        let tb = b
            .advance_to_switch(&Dense(sys), opts, t, t1, &mut xb)
            .expect("dense");
        assert_eq!(ta, tb);
        t = ta.unwrap_or(t1);
        if ta.is_some() {
            break;
        }
    }
    // the grouped columns are the dense ones bit for bit: the same steps
    assert_eq!(xa.map(f64::to_bits), xb.map(f64::to_bits));
    assert_eq!(a.stats.accepted, b.stats.accepted);
    assert!(
        a.stats.rhs_evals < b.stats.rhs_evals,
        "fewer evaluations: {} vs {}",
        a.stats.rhs_evals,
        b.stats.rhs_evals
    );
}

#[test]
fn grouped_jacobian_is_the_dense_one_with_fewer_evaluations() {
    use crate::models::hydrostatic_guide::{self as guide, GuideOde};
    use crate::models::servo_valve::{self as valve, Friction, ValveOde};
    use crate::variables::Store;
    for compressible in [false, true] {
        let mut store = Store::new(valve::VARIABLES);
        store.set_boolean(valve::V::compressible as u32, compressible);
        store.set_real(valve::V::i_diff as u32, 0.012);
        let p = valve::params::ValveParams::from_store(&store);
        let u = valve::Inputs::from_store(&store);
        let ode = ValveOde::new(&p, u, 0.0, Friction::Sliding(1.0));
        // from null, the 12 mA current pulls the spool open
        let x0 = [0.0, 0.0, 0.0, 0.0, 0.0, 3.4e6, 3.4e6];
        let opts = SolverOptions::scaled(1e-6, valve::STATES.map(|s| s.nominal), 1e-3);
        grouped_matches_dense(&ode, &opts, x0, 2e-3);

        let mut store = Store::new(guide::VARIABLES);
        store.set_boolean(guide::G::compressible as u32, compressible);
        store.set_real(guide::G::F_ext as u32, 60.0);
        let p = guide::params::GuideParams::from_store(&store).expect("calibrates");
        let u = guide::Inputs::from_store(&store);
        let x0: [f64; 7] = guide::HydrostaticGuide::steady_state(&p, &u).into();
        let ode = GuideOde { p: &p, u };
        let opts = SolverOptions::scaled(1e-6, guide::STATES.map(|s| s.nominal), 1e-2);
        grouped_matches_dense(&ode, &opts, x0, 5e-3);
    }
}
