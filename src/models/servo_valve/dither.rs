//! The dither-averaged valve (`dither_model = "averaged"`): the dither's
//! forcing replaced by its effect over one period (docs/dither_averaging.md).
//!
//! For one operating point (supply, tank, dither amplitude and frequency),
//! computed once and kept until one of them changes:
//! 1. the magnetisation under the dither alone: the armature iron's play
//!    (`torque_motor::hysteresis_rate`) integrated over periods until it is
//!    periodic, its first harmonic, and the play left on the mean current,
//!    `max(i_coercive − a, 0)`;
//! 2. the spool's dither velocity amplitude `a_v` from the valve's own
//!    linear response at the dither frequency about null (the exact
//!    Jacobian of the friction-free right-hand side), with the friction's
//!    describing function as an equivalent damping, solved self-consistently;
//!    the spool's ripple in the flows from the resolved model's own periodic
//!    motion at null (`resolved::spool_ripple`);
//! 3. the friction the slow spool motion `v̄` sees: the Stribeck law
//!    averaged over one period of `v̄ + a_v·sin θ`, tabulated in `v̄`.

use super::params::ValveParams;
use super::pilot::{breakaway_force, Friction};
use super::{back_pressures, rhs, Inputs, N};
use crate::autodiff::{Dual, Real};
use nalgebra::{Complex, Matrix4, Vector4};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on Pₙ).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let k = k as f64;
                    (p0, p1) = (p1, ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k);
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-15 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// ∫ f over [a, b] by `panels` Gauss–Legendre panels of the rule `gl`
/// (two integrands at once).
fn integrate2(
    gl: &[(f64, f64)],
    a: f64,
    b: f64,
    panels: usize,
    f: &dyn Fn(f64) -> (f64, f64),
) -> (f64, f64) {
    let w = (b - a) / panels as f64;
    let mut s = (0.0, 0.0);
    for k in 0..panels {
        let mid = a + (k as f64 + 0.5) * w;
        for &(x, wt) in gl {
            let (f0, f1) = f(mid + 0.5 * w * x);
            s.0 += 0.5 * w * wt * f0;
            s.1 += 0.5 * w * wt * f1;
        }
    }
    s
}

/// ∫ f over [a, b] by `panels` Gauss–Legendre panels of the rule `gl`.
fn integrate(gl: &[(f64, f64)], a: f64, b: f64, panels: usize, f: &dyn Fn(f64) -> f64) -> f64 {
    integrate2(gl, a, b, panels, &|t| (f(t), 0.0)).0
}

/// The Stribeck part of the averaged friction, `D(v̄)` and `dD/dv̄`:
/// `D = ⟨sgn(u)·(exp(−(u/v_s)²) − 1)⟩` over one period of
/// `u = v̄ + a·sin θ` (continuous where u changes sign, so it is smooth
/// enough to tabulate); the whole averaged friction is
/// `F_s·(C(v̄/a) + (1 − k)·D(v̄))` with `C(r) = (2/π)·asin r`.
fn stribeck_average(gl: &[(f64, f64)], v: f64, a: f64, vs: f64) -> (f64, f64) {
    let g = |th: f64| {
        let u = v + a * th.sin();
        let e = (-(u / vs).powi(2)).exp();
        (u.signum() * (e - 1.0), -2.0 * u.abs() / (vs * vs) * e)
    };
    let (value, slope): (f64, f64) = if v.abs() >= a {
        // one sign all period: the periodic trapezoid rule is spectral
        let m = 64;
        (0..m)
            .map(|k| g(2.0 * PI * k as f64 / m as f64))
            .fold((0.0, 0.0), |s, x| {
                (s.0 + x.0 / m as f64, s.1 + x.1 / m as f64)
            })
    } else {
        // split at the two sign changes: each arc is smooth
        let ts = (v / a).asin();
        let arcs = [(-ts, PI + ts), (PI + ts, 2.0 * PI - ts)];
        let mut s = (0.0, 0.0);
        for (lo, hi) in arcs {
            let (d, ds) = integrate2(gl, lo, hi, ARC_PANELS, &g);
            s.0 += d / (2.0 * PI);
            s.1 += ds / (2.0 * PI);
        }
        s
    };
    (value, slope)
}

/// `D(v̄)` on a uniform grid, evaluated by cubic Hermite interpolation
/// (values and slopes at the nodes: continuous slope for the integrator).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct StribeckTable {
    v_max: f64,
    dv: f64,
    nodes: Vec<(f64, f64)>,
}

/// Intervals of the table over [−v_max, v_max] (even: a node at 0).
const TABLE_INTERVALS: usize = 160;
/// Gauss–Legendre nodes per panel and panels per arc of the period average.
const GL_NODES: usize = 12;
const ARC_PANELS: usize = 4;

impl StribeckTable {
    fn new(a: f64, vs: f64) -> Self {
        // beyond a + 6 v_s the Stribeck term is below exp(−36): D = −sgn
        let v_max = a + 6.0 * vs;
        let dv = 2.0 * v_max / TABLE_INTERVALS as f64;
        let gl = gauss_legendre(GL_NODES);
        // D is odd in v̄ (and its slope even): the half from 0 up, mirrored
        let half: Vec<(f64, f64)> = (0..=TABLE_INTERVALS / 2)
            .map(|j| stribeck_average(&gl, j as f64 * dv, a, vs))
            .collect();
        let nodes = (0..=TABLE_INTERVALS)
            .map(|j| {
                let k = j as isize - (TABLE_INTERVALS / 2) as isize;
                let (d, ds) = half.get(k.unsigned_abs()).copied().unwrap_or((0.0, 0.0));
                if k < 0 {
                    (-d, ds)
                } else {
                    (d, ds)
                }
            })
            .collect();
        StribeckTable { v_max, dv, nodes }
    }

    fn eval<T: Real>(&self, v: T) -> T {
        let x = v.re();
        if x.abs() >= self.v_max {
            return T::cst(-x.signum());
        }
        let pos = (x + self.v_max) / self.dv;
        let j = (pos.floor() as usize).min(TABLE_INTERVALS - 1);
        let (Some(&(d0, s0)), Some(&(d1, s1))) = (self.nodes.get(j), self.nodes.get(j + 1)) else {
            return T::cst(-x.signum());
        };
        let s = (v + self.v_max) / self.dv - j as f64;
        let s2 = s * s;
        let s3 = s2 * s;
        let h00 = s3 * 2.0 - s2 * 3.0 + 1.0;
        let h10 = s3 - s2 * 2.0 + s;
        let h01 = s3 * (-2.0) + s2 * 3.0;
        let h11 = s3 - s2;
        h00 * d0 + h10 * (s0 * self.dv) + h01 * d1 + h11 * (s1 * self.dv)
    }
}

/// How far the supply or tank pressure may move, as a fraction of the
/// supply–tank difference, before the operating point is made again (a
/// pump-fed supply that moves every step would otherwise cost ≈ 1 ms a
/// step; the dither amplitudes move by about as little, far below the
/// averaging's own error).
pub const PRESSURE_TOLERANCE: f64 = 5e-3;

/// The averaged model at one operating point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DitherAverage {
    /// Supply, tank, dither amplitude and frequency it was computed for.
    key: [f64; 4],
    /// First-harmonic amplitude of the magnetising current [A].
    pub i_m_amplitude: f64,
    /// Half-width of the iron's play left on the mean current [A].
    pub play_half_width: f64,
    /// The spool's dither velocity amplitude [m/s]; 0 where the dither
    /// does not keep the spool sliding (the averaged model does not apply).
    pub v_amplitude: f64,
    /// The spool's dither displacement amplitude [m].
    pub y_amplitude: f64,
    table: StribeckTable,
}

impl DitherAverage {
    /// What the operating point of `u` is (the cache key).
    pub fn key(u: &Inputs) -> [f64; 4] {
        [u.ps, u.pt, u.dither_amplitude, u.dither_frequency]
    }

    /// Supply, tank, dither amplitude and frequency it was computed for.
    pub fn operating_point(&self) -> [f64; 4] {
        self.key
    }

    /// True when it serves the operating point of `u`: the same dither,
    /// and supply and tank pressures within [`PRESSURE_TOLERANCE`] of
    /// their difference from those it was computed for (the friction's
    /// scale follows the pressures exactly, `friction`).
    pub fn is_for(&self, u: &Inputs) -> bool {
        let [ps, pt, a, f] = self.key;
        let near = PRESSURE_TOLERANCE * (ps - pt).abs();
        a == u.dither_amplitude
            && f == u.dither_frequency
            && (u.ps - ps).abs() <= near
            && (u.pt - pt).abs() <= near
    }

    /// The averaged model of valve `p` for the inputs' supply, tank and dither.
    pub fn new(p: &ValveParams, u: &Inputs) -> Self {
        let a = u.dither_amplitude;
        let w = 2.0 * PI * u.dither_frequency;
        let (p_im, i_m_amplitude) = magnetisation(p, a, u.dither_frequency);
        let mut avg = DitherAverage {
            key: Self::key(u),
            i_m_amplitude,
            play_half_width: (p.i_coercive - a).max(0.0),
            v_amplitude: 0.0,
            y_amplitude: 0.0,
            table: StribeckTable::new(1.0, 1.0),
        };
        let f_s = breakaway_force(p, u.ps, u.pt);
        if !(w > 0.0 && a > 0.0 && p_im.norm() > 0.0) {
            return avg;
        }
        let (jac, b) = null_response(p, u);
        // spool velocity amplitude for an equivalent friction damping c
        let velocity = |c: f64| {
            let mut m = jac;
            m[(3, 3)] -= c / p.m;
            let z = Matrix4::<Complex<f64>>::from_fn(|r, k| {
                let d = if r == k {
                    Complex::new(0.0, w)
                } else {
                    Complex::new(0.0, 0.0)
                };
                d - Complex::new(m[(r, k)], 0.0)
            });
            let rhs = Vector4::from_fn(|r, _| Complex::new(b[r], 0.0) * p_im);
            z.lu().solve(&rhs).map_or(0.0, |y| w * y[2].norm())
        };
        let gl = gauss_legendre(24);
        let df = |av: f64| friction_describing_function(&gl, p, f_s, av);
        let hi = velocity(0.0);
        if f_s <= 0.0 {
            // no friction to average: the slow model differs only in the play
            avg.v_amplitude = hi;
            avg.y_amplitude = hi / w;
            avg.table = StribeckTable::new(hi.max(f64::MIN_POSITIVE), p.v_stribeck);
            return avg;
        }
        let mut lo = hi * 1e-9;
        // g(a) = response(a) − a; moving when it is positive at small a
        let g = |av: f64| velocity(df(av)) - av;
        if !(hi > 0.0 && g(lo) > 0.0) {
            return avg;
        }
        let mut up = hi;
        for _ in 0..200 {
            let mid = 0.5 * (lo + up);
            if g(mid) > 0.0 {
                lo = mid;
            } else {
                up = mid;
            }
            if up - lo <= 1e-10 * up {
                break;
            }
        }
        avg.v_amplitude = 0.5 * (lo + up);
        // the flows see the spool where it is: the resolved spool dwells at
        // each reversal, which the sliding spool's describing function
        // leaves out (+24 % at 3 mA), so its ripple is the resolved model's
        // own first harmonic (should that integration fail, the describing
        // function's); the friction average keeps the sliding amplitude
        avg.y_amplitude = super::resolved::spool_ripple(p, u).unwrap_or(avg.v_amplitude / w);
        avg.table = StribeckTable::new(avg.v_amplitude, p.v_stribeck);
        avg
    }

    /// True where the dither keeps the spool sliding.
    pub fn applies(&self) -> bool {
        self.v_amplitude > 0.0
    }

    /// The friction the slow spool velocity `v` sees: the Stribeck law
    /// averaged over one dither period of `v + a_v·sin θ`.
    pub fn friction<T: Real>(&self, p: &ValveParams, ps: T, pt: T, v: T) -> T {
        let a = self.v_amplitude;
        let r = v / a;
        let c = if r.re().abs() >= 1.0 {
            T::cst(r.re().signum())
        } else {
            // (2/π)·asin r, its tangent by the implicit-function theorem
            let th = r.re().asin();
            T::implicit(th, T::cst(th.sin()) - r, th.cos()) * (2.0 / PI)
        };
        breakaway_force(p, ps, pt) * (c + self.table.eval(v) * (1.0 - p.kinetic_ratio))
    }

    /// The parameters the slow model runs with: the play on the mean
    /// current narrowed by the dither.
    pub fn slow_params(&self, p: &ValveParams) -> ValveParams {
        ValveParams {
            i_coercive: self.play_half_width,
            ..*p
        }
    }

    /// The inputs the slow model sees: the mean current, no dither.
    pub fn slow_inputs(u: &Inputs) -> Inputs {
        Inputs {
            dither_amplitude: 0.0,
            ..*u
        }
    }
}

/// Equivalent damping of the sliding friction for a sinusoidal velocity of
/// amplitude `av` (its first harmonic over the velocity amplitude):
/// `(2 F_s/(π a_v))·(2k + (1 − k)·∫₀^π exp(−(a_v sin θ/v_s)²) sin θ dθ)`.
pub fn friction_describing_function(gl: &[(f64, f64)], p: &ValveParams, f_s: f64, av: f64) -> f64 {
    let k = p.kinetic_ratio;
    let vs = p.v_stribeck;
    let stribeck = integrate(gl, 0.0, PI, 2, &|t: f64| {
        (-(av * t.sin() / vs).powi(2)).exp() * t.sin()
    });
    2.0 * f_s / (PI * av) * (2.0 * k + (1.0 - k) * stribeck)
}

/// The magnetising current under the dither `a·sin(2πf t)` alone (the play
/// is shift-invariant, so the mean current does not matter): integrated
/// exactly per sub-step over periods until periodic. Returns its first
/// harmonic as a phasor against the dither's sine, and its amplitude.
fn magnetisation(p: &ValveParams, a: f64, f: f64) -> (Complex<f64>, f64) {
    if !(a > 0.0 && f > 0.0) {
        return (Complex::new(0.0, 0.0), 0.0);
    }
    const STEPS: usize = 1024;
    const PERIODS: usize = 4;
    let h = 1.0 / (f * STEPS as f64);
    let decay = (-h / p.tau_eddy).exp();
    // the dither's phase at mid-step and at the step's end, by rotation
    let half = Complex::from_polar(1.0, PI / STEPS as f64);
    let mut im: f64 = 0.0;
    let (mut s, mut c) = (0.0, 0.0);
    for period in 0..PERIODS {
        let mut at = Complex::new(1.0, 0.0);
        for _ in 0..STEPS {
            let mid = at * half;
            at = mid * half;
            let i = a * mid.im;
            let target = im.clamp(i - p.i_coercive, i + p.i_coercive);
            im = target + (im - target) * decay;
            if period == PERIODS - 1 {
                s += im * at.im * 2.0 / STEPS as f64;
                c += im * at.re * 2.0 / STEPS as f64;
            }
        }
    }
    let phasor = Complex::new(s, c);
    (phasor, phasor.norm())
}

/// The friction-free valve's Jacobian about null in (θ, ω, y, v), and its
/// column for the magnetising current (exact, by dual numbers).
fn null_response(p: &ValveParams, u: &Inputs) -> (Matrix4<f64>, [f64; 4]) {
    let free = ValveParams {
        lock_friction: 0.0,
        compressible: false,
        ..*p
    };
    let mut x0 = [0.0; N];
    let (p0, p1, _) = back_pressures(&free, u, &x0);
    x0[5] = p0;
    x0[6] = p1;
    let xd: [Dual<5>; N] = std::array::from_fn(|k| {
        if k < 5 {
            Dual::var(x0[k], k)
        } else {
            Dual::cst(x0[k])
        }
    });
    let c = |v: f64| Dual::<5>::cst(v);
    let ud = Inputs {
        i_diff: c(0.0),
        ps: c(u.ps),
        pt: c(u.pt),
        pa: c(u.pa),
        pb: c(u.pb),
        dither_amplitude: 0.0,
        dither_frequency: u.dither_frequency,
    };
    let dx = rhs(&free, &ud, Friction::Sliding(1.0).into(), c(0.0), &xd);
    let jac = Matrix4::from_fn(|r, k| dx[r].eps[k]);
    let b = std::array::from_fn(|r| dx[r].eps[4]);
    (jac, b)
}

#[cfg(test)]
#[path = "dither_tests.rs"]
mod tests;
