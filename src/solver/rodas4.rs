//! The RODAS4 Rosenbrock integrator (see the module documentation of
//! `solver` for the method, the error norm and the step control).

use nalgebra::{SMatrix, SVector};

use super::{serde_f64_array, OdeSystem, SolverError, SolverOptions, SolverStats};

// ---------------------------------------------------------------------------
// Method coefficients of RODAS4: E. Hairer & G. Wanner, "Solving Ordinary
// Differential Equations II", 2nd ed., Springer 1996, Sect. IV.7, as tabulated
// in Hairer's Fortran code rodas.f (subroutine ROCOE, METH = 1). The names
// follow rodas.f: A_ij stage weights, C_ij stage couplings (entering as
// C_ij / h), D_i coefficients of h·∂f/∂t, ALPHA_i stage times.
// ---------------------------------------------------------------------------

/// Diagonal coefficient γ.
const GAMMA: f64 = 0.25;

const ALPHA2: f64 = 0.386;
const ALPHA3: f64 = 0.21;
const ALPHA4: f64 = 0.63;

const D1: f64 = 0.25;
const D2: f64 = -0.1043;
const D3: f64 = 0.1035;
const D4: f64 = -0.362_000_000_000_002_3e-1;

const A21: f64 = 1.544;
const A31: f64 = 0.946_678_528_081_582_6;
const A32: f64 = 0.255_701_169_898_328_4;
const A41: f64 = 3.314_825_187_068_521;
const A42: f64 = 2.896_124_015_972_201;
const A43: f64 = 0.998_641_913_997_781_7;
const A51: f64 = 1.221_224_509_226_641;
const A52: f64 = 6.019_134_481_288_629;
const A53: f64 = 12.537_083_329_320_87;
const A54: f64 = -0.687_886_036_105_895;

const C21: f64 = -5.6688;
const C31: f64 = -2.430_093_356_833_875;
const C32: f64 = -0.206_359_915_709_191_5;
const C41: f64 = -0.107_352_905_815_137_5;
const C42: f64 = -9.594_562_251_023_355;
const C43: f64 = -20.470_286_148_096_16;
const C51: f64 = 7.496_443_313_967_647;
const C52: f64 = -10.246_804_314_643_52;
const C53: f64 = -33.999_903_528_199_05;
const C54: f64 = 11.708_908_932_061_6;
const C61: f64 = 8.083_246_795_921_522;
const C62: f64 = -7.981_132_988_064_893;
const C63: f64 = -31.521_594_328_743_71;
const C64: f64 = 16.319_305_431_231_36;
const C65: f64 = -6.058_818_238_834_054;

// Dense output (rodas.f ROCOE, METH = 1: D21…D25, D31…D35): with the stage
// increments U_1…U_5 of a step, c2 = Σ H2j U_j and c3 = Σ H3j U_j, and
// x(t + s·h) = (1 − s)·x_old + s·(x_new + (1 − s)·(c2 + s·c3)), of order 3.
const H2: [f64; 5] = [
    10.126_235_083_445_86,
    -7.487_995_877_610_167,
    -34.800_918_615_557_47,
    -7.992_771_707_568_823,
    1.025_137_723_295_662,
];
const H3: [f64; 5] = [
    -0.676_280_339_280_125_3,
    6.087_714_651_680_015,
    16.430_843_208_924_78,
    24.767_225_114_183_86,
    -6.594_389_125_716_872,
];

// ---------------------------------------------------------------------------
// Step-size control.
// ---------------------------------------------------------------------------

/// Safety factor of the step-size controller.
const SAFETY: f64 = 0.9;
/// Smallest step-size ratio after an error-controlled step.
const FAC_MIN: f64 = 0.2;
/// Largest step-size ratio after an accepted step.
const FAC_MAX: f64 = 6.0;
/// Step-size ratio after a trial step that produced non-finite values.
const FAC_NONFINITE: f64 = 0.25;
/// Step-size ratio after a singular iteration matrix.
const FAC_SINGULAR: f64 = 0.5;
/// A step proposal within this factor of the remaining interval is stretched
/// to land exactly on `t1` (avoids a sliver of a last step).
const STRETCH: f64 = 1.0001;

/// Integrator state carried between calls (step-size memory, statistics).
///
/// It is plain data (`Copy`, serde-serialisable) so it can be stored with the
/// FMU state and restored bit-exactly.
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize, PartialEq)]
pub struct Rodas4 {
    /// Step size to try first in the next call; `0` (or any non-positive or
    /// non-finite value) means "choose an initial step".
    pub h_next: f64,
    /// Work counters accumulated since construction or the last
    /// [`Rodas4::reset`].
    pub stats: SolverStats,
}

impl Default for Rodas4 {
    fn default() -> Self {
        Self::new()
    }
}

/// Sanitised tolerances and step limits.
#[derive(Clone, Copy)]
struct Tol<const N: usize> {
    rel: f64,
    abs: SVector<f64, N>,
    h_max: f64,
    h_min: f64,
}

impl<const N: usize> Tol<N> {
    #[inline]
    fn new(o: &SolverOptions<N>) -> Self {
        // `f64::max` returns the non-NaN operand, so NaN becomes 0 / ∞ here.
        let rel = o.rel_tol.max(0.0);
        let abs = SVector::<f64, N>::from_fn(|i, _| o.abs_tol[i].max(0.0));
        let h_max = if o.h_max > 0.0 {
            o.h_max
        } else {
            f64::INFINITY
        };
        let h_min = o.h_min.max(0.0);
        Self {
            rel,
            abs,
            h_max,
            h_min,
        }
    }

    /// Error weight of component `i`: `abs_i + rel · scale`, never 0.
    #[inline]
    fn weight(&self, i: usize, scale: f64) -> f64 {
        let w = self.abs[i] + self.rel * scale;
        if w > 0.0 {
            w
        } else {
            f64::MIN_POSITIVE
        }
    }

    /// Weighted RMS norm of the local error `err` of a step `x_old → x_new`.
    #[inline]
    fn error_norm(
        &self,
        err: &SVector<f64, N>,
        x_old: &SVector<f64, N>,
        x_new: &SVector<f64, N>,
    ) -> f64 {
        let mut sum = 0.0;
        for i in 0..N {
            let sc = self.weight(i, x_old[i].abs().max(x_new[i].abs()));
            let r = err[i] / sc;
            sum += r * r;
        }
        (sum / N.max(1) as f64).sqrt()
    }

    /// Weighted RMS norm of `v` with weights taken at the state `x`.
    #[inline]
    fn norm_at(&self, v: &SVector<f64, N>, x: &SVector<f64, N>) -> f64 {
        self.error_norm(v, x, x)
    }
}

/// `true` when every component is finite (`0·v_i` is `0` for finite `v_i`
/// and NaN otherwise, so the sum is `0` exactly when all are finite).
#[inline]
fn all_finite<const N: usize>(v: &SVector<f64, N>) -> bool {
    v.iter().fold(0.0, |s, &a| s + a * 0.0) == 0.0
}

/// In-place LU factorisation with partial pivoting of a fixed-size matrix.
///
/// Hand-rolled instead of `SMatrix::lu()`: nalgebra's LU needs the bound
/// `Const<N>: DimMin<Const<N>>`, which is not provable for a generic const
/// `N` and would leak into the public `integrate` signature. This version is
/// also leaner for the tiny sizes used here (the reciprocal pivots are stored).
#[derive(Clone, Copy)]
struct Lu<const N: usize> {
    /// Unit lower (strictly below the diagonal) and upper factors.
    a: SMatrix<f64, N, N>,
    /// Row interchanged with row `k` at elimination step `k`.
    perm: [usize; N],
    /// Reciprocals of the pivots `U_kk`.
    inv_diag: [f64; N],
}

impl<const N: usize> Lu<N> {
    /// Factorises `a`; `None` if a pivot is zero or not finite.
    #[inline]
    fn factor(mut a: SMatrix<f64, N, N>) -> Option<Self> {
        let mut perm = [0usize; N];
        let mut inv_diag = [0.0; N];
        for k in 0..N {
            let mut p = k;
            let mut pmax = a[(k, k)].abs();
            for i in k + 1..N {
                let v = a[(i, k)].abs();
                if v > pmax {
                    pmax = v;
                    p = i;
                }
            }
            if !(pmax > 0.0 && pmax.is_finite()) {
                return None;
            }
            perm[k] = p;
            if p != k {
                a.swap_rows(k, p);
            }
            let inv = 1.0 / a[(k, k)];
            if !inv.is_finite() {
                return None;
            }
            inv_diag[k] = inv;
            for i in k + 1..N {
                a[(i, k)] *= inv;
            }
            for j in k + 1..N {
                let akj = a[(k, j)];
                if akj != 0.0 {
                    for i in k + 1..N {
                        let lik = a[(i, k)];
                        a[(i, j)] -= lik * akj;
                    }
                }
            }
        }
        Some(Self { a, perm, inv_diag })
    }

    /// Overwrites `b` with the solution of `A·y = b`.
    #[inline]
    fn solve(&self, b: &mut SVector<f64, N>) {
        for k in 0..N {
            let p = self.perm[k];
            if p != k {
                b.swap_rows(k, p);
            }
        }
        for k in 0..N {
            let bk = b[k];
            if bk != 0.0 {
                for i in k + 1..N {
                    b[i] -= self.a[(i, k)] * bk;
                }
            }
        }
        for k in (0..N).rev() {
            let bk = b[k] * self.inv_diag[k];
            b[k] = bk;
            if bk != 0.0 {
                for i in 0..k {
                    b[i] -= self.a[(i, k)] * bk;
                }
            }
        }
    }
}

/// Local linearisation at the start of a step: `f(t, x)`, `∂f/∂x`, `∂f/∂t`.
#[derive(Clone, Copy)]
struct Linearisation<const N: usize> {
    f0: SVector<f64, N>,
    jac: SMatrix<f64, N, N>,
    ft: SVector<f64, N>,
}

/// Result of one trial step.
enum Trial<const N: usize> {
    /// The step produced finite values: new state and local error estimate.
    Done {
        x_new: SVector<f64, N>,
        err: SVector<f64, N>,
        /// The stage increments U_1…U_5 (for the dense output).
        stages: [SVector<f64, N>; 5],
    },
    /// The iteration matrix was singular.
    Singular,
    /// The RHS or the result was not finite.
    NonFinite,
}

/// The last accepted step of [`Rodas4::advance_beyond`], which ends past the
/// time asked for, with RODAS4's dense output over it: the state anywhere in
/// `[t_start, t_end]` to the method's order 3, from the step's own stages.
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize, PartialEq)]
pub struct Dense<const N: usize> {
    /// Start of the step.
    pub t_start: f64,
    /// End of the step (past the time asked for, or at it).
    pub t_end: f64,
    /// State at the start.
    #[serde(with = "serde_f64_array")]
    pub x_start: [f64; N],
    /// State at the end: where the integration goes on from.
    #[serde(with = "serde_f64_array")]
    pub x_end: [f64; N],
    #[serde(with = "serde_f64_array")]
    c2: [f64; N],
    #[serde(with = "serde_f64_array")]
    c3: [f64; N],
}

impl<const N: usize> Dense<N> {
    fn new(
        t_start: f64,
        t_end: f64,
        x_start: &SVector<f64, N>,
        x_end: &SVector<f64, N>,
        u: &[SVector<f64, N>; 5],
    ) -> Self {
        let comb = |w: &[f64; 5]| -> [f64; N] {
            let v = u[0] * w[0] + u[1] * w[1] + u[2] * w[2] + u[3] * w[3] + u[4] * w[4];
            v.into()
        };
        Dense {
            t_start,
            t_end,
            x_start: (*x_start).into(),
            x_end: (*x_end).into(),
            c2: comb(&H2),
            c3: comb(&H3),
        }
    }

    /// True when `t` lies in the step.
    pub fn covers(&self, t: f64) -> bool {
        t >= self.t_start && t <= self.t_end
    }

    /// The state at `t` (in the step; its ends exactly at its ends).
    pub fn at(&self, t: f64) -> [f64; N] {
        if t == self.t_end {
            return self.x_end;
        }
        if t == self.t_start {
            return self.x_start;
        }
        let s = (t - self.t_start) / (self.t_end - self.t_start);
        std::array::from_fn(|i| {
            (1.0 - s) * self.x_start[i]
                + s * (self.x_end[i] + (1.0 - s) * (self.c2[i] + s * self.c3[i]))
        })
    }
}

/// Where an integration is to end.
#[derive(Clone, Copy, PartialEq)]
enum Goal {
    /// Exactly at `t1`.
    Land,
    /// At `t1`, or just past the first switch of the system's law.
    Switch,
    /// At the end of the step that reaches or crosses `t1`, unshortened.
    Beyond,
}

/// Where an integration ended.
enum Reached<const N: usize> {
    /// At `t1`.
    End,
    /// Just past a switch, at this time.
    Switch(f64),
    /// Past `t1`: the last step.
    Beyond(Dense<N>),
}

impl Rodas4 {
    /// A fresh integrator: no step-size memory, zeroed statistics.
    pub fn new() -> Self {
        Self {
            h_next: 0.0,
            stats: SolverStats::default(),
        }
    }

    /// Forgets the step-size memory and clears the statistics (use after a
    /// discontinuity in the state or the model).
    pub fn reset(&mut self) {
        *self = Self::new();
    }

    /// Evaluates the RHS and counts the evaluation.
    #[inline]
    fn eval<const N: usize, S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        t: f64,
        x: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        self.stats.rhs_evals += 1;
        sys.rhs(t, x)
    }

    /// Forward-difference Jacobian and time derivative at `(t, x)`, given
    /// `f0 = f(t, x)`. A perturbation whose RHS is not finite is retried in
    /// the backward direction; `None` if that fails too.
    fn linearise<const N: usize, S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        tol: &Tol<N>,
        t: f64,
        x: &SVector<f64, N>,
        f0: SVector<f64, N>,
    ) -> Option<Linearisation<N>> {
        let sqrt_eps = f64::EPSILON.sqrt();
        // Typical magnitude of a component that is "zero": abs_tol / rel_tol,
        // bounded to a sane range.
        let rel = if tol.rel > 0.0 { tol.rel } else { 1.0 };
        let increment = |j: usize, xj: f64| {
            let floor = (tol.abs[j] / rel).clamp(1e-10, 1.0);
            sqrt_eps * xj.abs().max(floor)
        };
        let grouped = sys
            .sparsity()
            .and_then(|rows| self.grouped_jacobian(sys, t, x, &f0, &rows, increment));
        let mut jac = grouped.unwrap_or_else(SMatrix::<f64, N, N>::zeros);
        let mut xp = *x;
        for j in (0..N).filter(|_| grouped.is_none()) {
            let xj = x[j];
            let mut dx = increment(j, xj);
            // Use the increment that is exactly representable.
            xp[j] = xj + dx;
            dx = xp[j] - xj;
            let fp = self.eval(sys, t, &xp);
            let col = if all_finite(&fp) {
                (fp - f0) / dx
            } else {
                xp[j] = xj - dx;
                let dxm = xj - xp[j];
                let fm = self.eval(sys, t, &xp);
                (f0 - fm) / dxm
            };
            xp[j] = xj;
            if !all_finite(&col) {
                return None;
            }
            jac.set_column(j, &col);
        }
        // Time derivative: the system's own, else differenced (Hairer's
        // increment sqrt(eps · max(1e-5, |t|))).
        let ft = match sys.time_derivative(t, x) {
            Some(ft) => ft,
            None => {
                let mut dt = (f64::EPSILON * t.abs().max(1e-5)).sqrt();
                let tp = t + dt;
                dt = tp - t;
                let fp = self.eval(sys, tp, x);
                if all_finite(&fp) {
                    (fp - f0) / dt
                } else {
                    let tm = t - dt;
                    let fm = self.eval(sys, tm, x);
                    (f0 - fm) / (t - tm)
                }
            }
        };
        if !all_finite(&ft) {
            return None;
        }
        self.stats.jacobian_evals += 1;
        Some(Linearisation { f0, jac, ft })
    }

    /// The forward-difference Jacobian with structurally independent columns
    /// perturbed together (greedy Curtis–Powell–Reid grouping of the
    /// sparsity `rows`). Each column gets the increment and the quotient the
    /// dense loop gives it, and a row that does not depend on the other
    /// columns of its group evaluates exactly as if they were unperturbed,
    /// so the result is the dense one. `None` (the caller goes dense) when
    /// a perturbed evaluation is not finite.
    fn grouped_jacobian<const N: usize, S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        t: f64,
        x: &SVector<f64, N>,
        f0: &SVector<f64, N>,
        rows: &[u32; N],
        increment: impl Fn(usize, f64) -> f64,
    ) -> Option<SMatrix<f64, N, N>> {
        // rows each column reaches
        let cols: [u32; N] = std::array::from_fn(|j| {
            (0..N)
                .filter(|i| rows[*i] >> j & 1 == 1)
                .fold(0, |m, i| m | 1 << i)
        });
        let mut jac = SMatrix::<f64, N, N>::zeros();
        let mut done = 0u32;
        while done.count_ones() < N as u32 {
            // a group: columns whose rows do not overlap
            let (mut group, mut reach) = (0u32, 0u32);
            for (j, reaches) in cols.iter().enumerate() {
                if done >> j & 1 == 0 && reaches & reach == 0 {
                    group |= 1 << j;
                    reach |= reaches;
                }
            }
            let mut xp = *x;
            let mut dx = [0.0; N];
            for j in (0..N).filter(|j| group >> j & 1 == 1) {
                xp[j] = x[j] + increment(j, x[j]);
                dx[j] = xp[j] - x[j];
            }
            let fp = self.eval(sys, t, &xp);
            if !all_finite(&fp) {
                return None;
            }
            for j in (0..N).filter(|j| group >> j & 1 == 1) {
                for i in (0..N).filter(|i| cols[j] >> i & 1 == 1) {
                    jac[(i, j)] = (fp[i] - f0[i]) / dx[j];
                }
            }
            done |= group;
        }
        jac.iter().all(|v| v.is_finite()).then_some(jac)
    }

    /// Hairer's starting-step heuristic (as in `hinit` of his codes), for an
    /// error estimate of local order 4.
    fn initial_step<const N: usize, S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        tol: &Tol<N>,
        t: f64,
        x: &SVector<f64, N>,
        f0: &SVector<f64, N>,
    ) -> f64 {
        let d0 = tol.norm_at(x, x);
        let d1 = tol.norm_at(f0, x);
        let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(tol.h_max);
        let x1 = x + f0 * h0;
        let f1 = self.eval(sys, t + h0, &x1);
        if !all_finite(&f1) {
            return 0.01 * h0;
        }
        let d2 = tol.norm_at(&(f1 - f0), x) / h0;
        let dmax = d1.max(d2);
        let h1 = if dmax <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / dmax).powf(0.25)
        };
        let h = (100.0 * h0).min(h1);
        if h.is_finite() && h > 0.0 {
            h
        } else {
            h0
        }
    }

    /// One RODAS4 trial step of size `h` from `(t, x)`.
    #[inline]
    fn trial<const N: usize, S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        lin: &Linearisation<N>,
        t: f64,
        h: f64,
        x: &SVector<f64, N>,
    ) -> Trial<N> {
        let mut e = -lin.jac;
        let diag = 1.0 / (h * GAMMA);
        for i in 0..N {
            e[(i, i)] += diag;
        }
        let lu = match Lu::factor(e) {
            Some(lu) => lu,
            None => return Trial::Singular,
        };
        let inv_h = 1.0 / h;
        let ft = &lin.ft;

        // Stage 1.
        let mut u1 = lin.f0 + ft * (h * D1);
        lu.solve(&mut u1);

        // Stage 2.
        let y = x + u1 * A21;
        let f = self.eval(sys, t + ALPHA2 * h, &y);
        if !all_finite(&f) {
            return Trial::NonFinite;
        }
        let mut u2 = f + ft * (h * D2) + u1 * (C21 * inv_h);
        lu.solve(&mut u2);

        // Stage 3.
        let y = x + u1 * A31 + u2 * A32;
        let f = self.eval(sys, t + ALPHA3 * h, &y);
        if !all_finite(&f) {
            return Trial::NonFinite;
        }
        let mut u3 = f + ft * (h * D3) + (u1 * C31 + u2 * C32) * inv_h;
        lu.solve(&mut u3);

        // Stage 4.
        let y = x + u1 * A41 + u2 * A42 + u3 * A43;
        let f = self.eval(sys, t + ALPHA4 * h, &y);
        if !all_finite(&f) {
            return Trial::NonFinite;
        }
        let mut u4 = f + ft * (h * D4) + (u1 * C41 + u2 * C42 + u3 * C43) * inv_h;
        lu.solve(&mut u4);

        // Stage 5 (its argument is the stage-5 point at t + h).
        let y5 = x + u1 * A51 + u2 * A52 + u3 * A53 + u4 * A54;
        let f = self.eval(sys, t + h, &y5);
        if !all_finite(&f) {
            return Trial::NonFinite;
        }
        let mut u5 = f + (u1 * C51 + u2 * C52 + u3 * C53 + u4 * C54) * inv_h;
        lu.solve(&mut u5);

        // Stage 6 at the embedded (order-3) solution.
        let y6 = y5 + u5;
        let f = self.eval(sys, t + h, &y6);
        if !all_finite(&f) {
            return Trial::NonFinite;
        }
        let mut u6 = f + (u1 * C61 + u2 * C62 + u3 * C63 + u4 * C64 + u5 * C65) * inv_h;
        lu.solve(&mut u6);

        let x_new = y6 + u6;
        if !all_finite(&x_new) || !all_finite(&u6) {
            return Trial::NonFinite;
        }
        Trial::Done {
            x_new,
            err: u6,
            stages: [u1, u2, u3, u4, u5],
        }
    }

    /// One trial step of exactly `h` from `(t, x)`, without error control
    /// (forms its own linearisation). Returns the new state, the local
    /// error estimate and the step's dense output; for order tests.
    #[cfg(test)]
    pub(crate) fn fixed_step<const N: usize, S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        opts: &SolverOptions<N>,
        t: f64,
        h: f64,
        x: &SVector<f64, N>,
    ) -> Option<(SVector<f64, N>, SVector<f64, N>, Dense<N>)> {
        let tol = Tol::new(opts);
        let f0 = self.eval(sys, t, x);
        let lin = self.linearise(sys, &tol, t, x, f0)?;
        match self.trial(sys, &lin, t, h, x) {
            Trial::Done { x_new, err, stages } => {
                Some((x_new, err, Dense::new(t, t + h, x, &x_new, &stages)))
            }
            _ => None,
        }
    }

    /// [`integrate`](Self::integrate) on a model's plain state array: `x` is
    /// advanced from `t0` to `t1` in place, and left untouched on failure (so
    /// a failed communication step loses nothing).
    pub fn advance<const N: usize, S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        opts: &SolverOptions<N>,
        t0: f64,
        t1: f64,
        x: &mut [f64; N],
    ) -> Result<(), SolverError> {
        let mut v = SVector::<f64, N>::from_column_slice(x);
        self.integrate(sys, opts, t0, t1, &mut v)?;
        x.copy_from_slice(v.as_slice());
        Ok(())
    }

    /// Integrate from t0 to t1 (t1 > t0) in place; lands exactly on t1 (last
    /// step shortened, but remember the un-shortened proposal in h_next so
    /// the next call does not restart small). Returns Ok or an error leaving
    /// x at the last accepted state.
    ///
    /// A call with `t1 <= t0` does nothing and returns `Ok(())`. Non-finite
    /// `t0`, `t1` or initial state give [`SolverError::NonFinite`].
    pub fn integrate<const N: usize, S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        opts: &SolverOptions<N>,
        t0: f64,
        t1: f64,
        x: &mut SVector<f64, N>,
    ) -> Result<(), SolverError> {
        self.run(sys, opts, t0, t1, x, Goal::Land).map(|_| ())
    }

    /// [`advance`](Self::advance) whose last step is not shortened to land
    /// on `t1`: it ends where the step size control puts it, at or past
    /// `t1`, and is returned with its dense output; `x` is left at `t1`,
    /// interpolated (untouched on failure). For a caller whose system stays
    /// the same past `t1` (inputs held), so that the next interval can be
    /// read off the same step and the integration go on from its end.
    /// `None` (with `x` at `t1`) where no step was taken past `t1`: an empty
    /// interval, or one below the resolution of `t`.
    pub fn advance_beyond<const N: usize, S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        opts: &SolverOptions<N>,
        t0: f64,
        t1: f64,
        x: &mut [f64; N],
    ) -> Result<Option<Dense<N>>, SolverError> {
        let mut v = SVector::<f64, N>::from_column_slice(x);
        match self.run(sys, opts, t0, t1, &mut v, Goal::Beyond)? {
            Reached::Beyond(dense) => {
                *x = dense.at(t1);
                Ok(Some(dense))
            }
            _ => {
                x.copy_from_slice(v.as_slice());
                Ok(None)
            }
        }
    }

    /// [`advance`](Self::advance) that stops where the system's
    /// [`switching`](OdeSystem::switching) function turns negative: returns
    /// `Some(t_switch)` with `x` the state just past the switch, or `None`
    /// at `t1`. The instant is located on the accepted step by Illinois
    /// regula falsi over trial steps of the same Rosenbrock method from the
    /// step's start (each a state the method reaches, not an
    /// interpolation), to 1e-9 of the step.
    pub fn advance_to_switch<const N: usize, S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        opts: &SolverOptions<N>,
        t0: f64,
        t1: f64,
        x: &mut [f64; N],
    ) -> Result<Option<f64>, SolverError> {
        let mut v = SVector::<f64, N>::from_column_slice(x);
        let r = self.run(sys, opts, t0, t1, &mut v, Goal::Switch)?;
        x.copy_from_slice(v.as_slice());
        Ok(match r {
            Reached::Switch(ts) => Some(ts),
            _ => None,
        })
    }

    /// The switching instant inside the accepted step `(t, x) → (t + h, x_end)`
    /// where `g` went from ≥ 0 to `g_end` < 0: the earliest trial length
    /// found with g < 0 and its state.
    #[allow(clippy::too_many_arguments)]
    fn locate_switch<const N: usize, S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        lin: &Linearisation<N>,
        t: f64,
        x: &SVector<f64, N>,
        g0: f64,
        h: f64,
        x_end: SVector<f64, N>,
        g_end: f64,
    ) -> (f64, SVector<f64, N>) {
        let (mut lo, mut g_lo) = (0.0, g0.max(0.0));
        let (mut hi, mut g_hi, mut x_hi) = (h, g_end, x_end);
        let mut side = 0i8;
        let tol = 1e-9 * h;
        for _ in 0..60 {
            if hi - lo <= tol {
                break;
            }
            // Illinois: a regula-falsi point, the stale end's value halved
            let mut theta = if g_lo - g_hi > 0.0 {
                hi - g_hi * (hi - lo) / (g_hi - g_lo)
            } else {
                0.5 * (lo + hi)
            };
            if !(theta > lo && theta < hi) {
                theta = 0.5 * (lo + hi);
            }
            let Trial::Done { x_new, .. } = self.trial(sys, lin, t, theta, x) else {
                break;
            };
            let g = sys.switching(t + theta, &x_new).unwrap_or(1.0);
            if g < 0.0 {
                (hi, g_hi, x_hi) = (theta, g, x_new);
                if side == -1 {
                    g_lo *= 0.5;
                }
                side = -1;
            } else {
                (lo, g_lo) = (theta, g);
                if side == 1 {
                    g_hi *= 0.5;
                }
                side = 1;
            }
        }
        (hi, x_hi)
    }

    fn run<const N: usize, S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        opts: &SolverOptions<N>,
        t0: f64,
        t1: f64,
        x: &mut SVector<f64, N>,
        goal: Goal,
    ) -> Result<Reached<N>, SolverError> {
        if !(t0.is_finite() && t1.is_finite() && all_finite(x)) {
            return Err(SolverError::NonFinite { t: t0 });
        }
        if t1 <= t0 {
            return Ok(Reached::End);
        }
        let tol = Tol::new(opts);
        let mut t = t0;

        let f0 = self.eval(sys, t, x);
        if !all_finite(&f0) {
            self.h_next = 0.0;
            return Err(SolverError::NonFinite { t });
        }
        let mut h = if self.h_next.is_finite() && self.h_next > 0.0 {
            self.h_next
        } else {
            self.initial_step(sys, &tol, t, x, &f0)
        };
        h = h.min(tol.h_max).max(tol.h_min);

        let mut lin = match self.linearise(sys, &tol, t, x, f0) {
            Some(l) => l,
            None => {
                self.h_next = 0.0;
                return Err(SolverError::NonFinite { t });
            }
        };

        let mut attempts: u32 = 0;
        let mut after_reject = false;
        loop {
            if attempts >= opts.max_steps_per_call {
                self.h_next = h;
                return Err(SolverError::TooManySteps { t });
            }
            attempts += 1;

            let remaining = t1 - t;
            let last = h * STRETCH >= remaining;
            let h_step = match (last, goal) {
                (false, _) => h,
                (true, Goal::Beyond) => h.max(remaining),
                (true, _) => remaining,
            };
            if t + h_step == t {
                if last {
                    // The rest of the interval is below the resolution of t.
                    self.h_next = h;
                    return Ok(Reached::End);
                }
                self.h_next = 0.0;
                return Err(SolverError::StepTooSmall { t, h: h_step });
            }

            let ratio = match self.trial(sys, &lin, t, h_step, x) {
                Trial::Singular => {
                    self.stats.lu_failures += 1;
                    FAC_SINGULAR
                }
                Trial::NonFinite => {
                    self.stats.rejected += 1;
                    FAC_NONFINITE
                }
                Trial::Done { x_new, err, stages } => {
                    let en = tol.error_norm(&err, x, &x_new);
                    if en <= 1.0 {
                        if goal == Goal::Switch {
                            let g0 = sys.switching(t, x);
                            let g1 = sys.switching(t + h_step, &x_new);
                            if let (Some(g0), Some(g1)) = (g0, g1) {
                                if g1 < 0.0 {
                                    let (theta, x_s) =
                                        self.locate_switch(sys, &lin, t, x, g0, h_step, x_new, g1);
                                    *x = x_s;
                                    self.stats.accepted += 1;
                                    self.stats.last_h = theta;
                                    // the step after the switch starts as this one did
                                    self.h_next = h_step;
                                    let ts = if last && theta >= h_step {
                                        t1
                                    } else {
                                        t + theta
                                    };
                                    return Ok(Reached::Switch(ts));
                                }
                            }
                        }
                        // Accept.
                        let mut fac = if en > 0.0 {
                            (SAFETY / en.sqrt().sqrt()).clamp(FAC_MIN, FAC_MAX)
                        } else {
                            FAC_MAX
                        };
                        if after_reject {
                            fac = fac.min(1.0);
                        }
                        let mut h_new = (h_step * fac).min(tol.h_max);
                        if last && h_step < h {
                            // Shortened to land on t1: keep the natural proposal.
                            h_new = h_new.max(h);
                        }
                        self.stats.accepted += 1;
                        self.stats.last_h = h_step;
                        h = h_new.max(tol.h_min);
                        after_reject = false;
                        if last && goal == Goal::Beyond {
                            let t_end = if h_step == remaining { t1 } else { t + h_step };
                            let dense = Dense::new(t, t_end, x, &x_new, &stages);
                            *x = x_new;
                            self.h_next = h;
                            return Ok(Reached::Beyond(dense));
                        }
                        *x = x_new;
                        t = if last { t1 } else { t + h_step };
                        if last {
                            self.h_next = h;
                            return Ok(Reached::End);
                        }
                        let f0 = self.eval(sys, t, x);
                        if !all_finite(&f0) {
                            self.h_next = 0.0;
                            return Err(SolverError::NonFinite { t });
                        }
                        lin = match self.linearise(sys, &tol, t, x, f0) {
                            Some(l) => l,
                            None => {
                                self.h_next = 0.0;
                                return Err(SolverError::NonFinite { t });
                            }
                        };
                        continue;
                    } else if en.is_finite() {
                        self.stats.rejected += 1;
                        (SAFETY / en.sqrt().sqrt()).clamp(FAC_MIN, 1.0)
                    } else {
                        self.stats.rejected += 1;
                        FAC_NONFINITE
                    }
                }
            };
            // Rejected or singular: retry from the same point with a smaller
            // step (the linearisation at (t, x) stays valid).
            after_reject = true;
            h = h_step * ratio;
            if h < tol.h_min || h.is_nan() || h <= 0.0 {
                self.h_next = 0.0;
                return Err(SolverError::StepTooSmall { t, h });
            }
        }
    }
}
