//! Forward-mode automatic differentiation: the physics is written once over a
//! [`Real`] scalar and runs either on `f64` (values, the solver's hot path)
//! or on [`Dual`] numbers, which carry `K` exact partial derivatives through
//! every operation (chain rule per operation, no finite differences).
//!
//! Parameters stay `f64`; a `Real` combines with an `f64` on its right
//! (`x * p.area`), so the `f64` instantiation is the same arithmetic, in the
//! same order, as hand-written `f64` code.
//!
//! Branches (end stops, clamps, regularisation blends) test the value
//! ([`Real::re`]) and differentiate the branch taken: the derivative of a
//! piecewise law is the one-sided derivative of the active piece.
//! Implicit algebraic solutions (a node pressure from continuity) are solved
//! in `f64` and given their tangent by the implicit-function theorem,
//! [`Real::implicit`].

#![forbid(unsafe_code)]

use std::ops::{Add, Div, Mul, Neg, Sub};

/// A real scalar the models compute in: `f64` or [`Dual`].
pub trait Real:
    Copy
    + std::fmt::Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// `false` for `f64`: code that only computes tangents is skipped.
    const DIFFERENTIATES: bool;
    /// A constant (zero derivative).
    fn cst(v: f64) -> Self;
    /// The value.
    fn re(self) -> f64;
    fn sqrt(self) -> Self;
    fn exp(self) -> Self;
    fn ln(self) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn tanh(self) -> Self;
    fn abs(self) -> Self;
    fn powi(self, n: i32) -> Self;
    /// `max(self, c)` with a constant: the derivative of the larger one.
    fn max_c(self, c: f64) -> Self;
    /// `min(self, c)` with a constant.
    fn min_c(self, c: f64) -> Self;
    /// `self` limited to `[lo, hi]`.
    fn clamp_c(self, lo: f64, hi: f64) -> Self {
        self.max_c(lo).min_c(hi)
    }
    /// The solution `value` of `F(value, inputs) = 0`, solved in `f64`, with
    /// the tangent of the implicit-function theorem: `−F'/(∂F/∂value)`,
    /// where `residual` is `F` evaluated in this scalar at `value` (its
    /// tangent holds `∂F/∂inputs · seed`) and `slope` is `∂F/∂value`.
    fn implicit(value: f64, residual: Self, slope: f64) -> Self;
    /// The sign of the value (as `f64::signum`).
    fn signum(self) -> f64 {
        self.re().signum()
    }
}

impl Real for f64 {
    const DIFFERENTIATES: bool = false;
    #[inline(always)]
    fn cst(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn re(self) -> f64 {
        self
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn exp(self) -> Self {
        f64::exp(self)
    }
    #[inline(always)]
    fn ln(self) -> Self {
        f64::ln(self)
    }
    #[inline(always)]
    fn sin(self) -> Self {
        f64::sin(self)
    }
    #[inline(always)]
    fn cos(self) -> Self {
        f64::cos(self)
    }
    #[inline(always)]
    fn tanh(self) -> Self {
        f64::tanh(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn powi(self, n: i32) -> Self {
        f64::powi(self, n)
    }
    #[inline(always)]
    fn max_c(self, c: f64) -> Self {
        f64::max(self, c)
    }
    #[inline(always)]
    fn min_c(self, c: f64) -> Self {
        f64::min(self, c)
    }
    #[inline(always)]
    fn clamp_c(self, lo: f64, hi: f64) -> Self {
        f64::clamp(self, lo, hi)
    }
    #[inline(always)]
    fn implicit(value: f64, _residual: Self, _slope: f64) -> Self {
        value
    }
}

/// The first `N` entries of `x` as an array (NaN where `x` is short).
pub fn array<T: Real, const N: usize>(x: &[T]) -> [T; N] {
    std::array::from_fn(|k| x.get(k).copied().unwrap_or(T::cst(f64::NAN)))
}

/// A value with `K` partial derivatives (tangents).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<const K: usize> {
    pub re: f64,
    pub eps: [f64; K],
}

impl<const K: usize> Dual<K> {
    /// The `k`-th independent variable at `value` (tangent = unit vector k).
    pub fn var(value: f64, k: usize) -> Self {
        let mut eps = [0.0; K];
        if let Some(e) = eps.get_mut(k) {
            *e = 1.0;
        }
        Dual { re: value, eps }
    }

    /// The value with the given tangents.
    pub fn new(re: f64, eps: [f64; K]) -> Self {
        Dual { re, eps }
    }

    /// The chain rule for a function with value `f` and slope `df` at `re`.
    #[inline]
    fn chain(self, f: f64, df: f64) -> Self {
        Dual {
            re: f,
            eps: self.eps.map(|e| df * e),
        }
    }
}

impl<const K: usize> Add for Dual<K> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        let mut eps = self.eps;
        for (e, b) in eps.iter_mut().zip(o.eps) {
            *e += b;
        }
        Dual {
            re: self.re + o.re,
            eps,
        }
    }
}

impl<const K: usize> Sub for Dual<K> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        let mut eps = self.eps;
        for (e, b) in eps.iter_mut().zip(o.eps) {
            *e -= b;
        }
        Dual {
            re: self.re - o.re,
            eps,
        }
    }
}

impl<const K: usize> Mul for Dual<K> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        let mut eps = self.eps;
        for (e, b) in eps.iter_mut().zip(o.eps) {
            *e = *e * o.re + self.re * b;
        }
        Dual {
            re: self.re * o.re,
            eps,
        }
    }
}

impl<const K: usize> Div for Dual<K> {
    type Output = Self;
    #[inline]
    fn div(self, o: Self) -> Self {
        let q = self.re / o.re;
        let mut eps = self.eps;
        for (e, b) in eps.iter_mut().zip(o.eps) {
            *e = (*e - q * b) / o.re;
        }
        Dual { re: q, eps }
    }
}

impl<const K: usize> Neg for Dual<K> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Dual {
            re: -self.re,
            eps: self.eps.map(|e| -e),
        }
    }
}

impl<const K: usize> Add<f64> for Dual<K> {
    type Output = Self;
    #[inline]
    fn add(self, c: f64) -> Self {
        Dual {
            re: self.re + c,
            eps: self.eps,
        }
    }
}

impl<const K: usize> Sub<f64> for Dual<K> {
    type Output = Self;
    #[inline]
    fn sub(self, c: f64) -> Self {
        Dual {
            re: self.re - c,
            eps: self.eps,
        }
    }
}

impl<const K: usize> Mul<f64> for Dual<K> {
    type Output = Self;
    #[inline]
    fn mul(self, c: f64) -> Self {
        Dual {
            re: self.re * c,
            eps: self.eps.map(|e| e * c),
        }
    }
}

impl<const K: usize> Div<f64> for Dual<K> {
    type Output = Self;
    #[inline]
    fn div(self, c: f64) -> Self {
        Dual {
            re: self.re / c,
            eps: self.eps.map(|e| e / c),
        }
    }
}

impl<const K: usize> Real for Dual<K> {
    const DIFFERENTIATES: bool = true;
    fn cst(v: f64) -> Self {
        Dual {
            re: v,
            eps: [0.0; K],
        }
    }
    fn re(self) -> f64 {
        self.re
    }
    fn sqrt(self) -> Self {
        let s = self.re.sqrt();
        self.chain(s, 0.5 / s)
    }
    fn exp(self) -> Self {
        let e = self.re.exp();
        self.chain(e, e)
    }
    fn ln(self) -> Self {
        self.chain(self.re.ln(), 1.0 / self.re)
    }
    fn sin(self) -> Self {
        self.chain(self.re.sin(), self.re.cos())
    }
    fn cos(self) -> Self {
        self.chain(self.re.cos(), -self.re.sin())
    }
    fn tanh(self) -> Self {
        let t = self.re.tanh();
        self.chain(t, 1.0 - t * t)
    }
    fn abs(self) -> Self {
        // the derivative at 0 is taken from the + side, as signum does
        let s = if self.re < 0.0 { -1.0 } else { 1.0 };
        self.chain(self.re.abs(), s)
    }
    fn powi(self, n: i32) -> Self {
        let d = if n == 0 {
            0.0
        } else {
            f64::from(n) * self.re.powi(n - 1)
        };
        self.chain(self.re.powi(n), d)
    }
    fn max_c(self, c: f64) -> Self {
        if self.re >= c {
            self
        } else {
            Self::cst(c)
        }
    }
    fn min_c(self, c: f64) -> Self {
        if self.re <= c {
            self
        } else {
            Self::cst(c)
        }
    }
    fn implicit(value: f64, residual: Self, slope: f64) -> Self {
        Dual {
            re: value,
            eps: residual.eps.map(|e| -e / slope),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Central difference of `f` at `x`.
    fn cd(f: impl Fn(f64) -> f64, x: f64) -> f64 {
        let h = 1e-6 * x.abs().max(1e-3);
        (f(x + h) - f(x - h)) / (2.0 * h)
    }

    fn check(f64f: impl Fn(f64) -> f64, df: impl Fn(Dual<1>) -> Dual<1>, xs: &[f64]) {
        for &x in xs {
            let d = df(Dual::var(x, 0));
            assert_eq!(d.re, f64f(x), "value at {x}");
            let n = cd(&f64f, x);
            assert!(
                (d.eps[0] - n).abs() <= 1e-7 * n.abs().max(1e-9),
                "at {x}: dual {} vs central difference {n}",
                d.eps[0]
            );
        }
    }

    #[test]
    fn elementary_functions_have_their_derivatives() {
        let xs = [0.3, 1.7, 4.2];
        check(|x| x.sqrt(), |x| x.sqrt(), &xs);
        check(|x| x.exp(), |x| x.exp(), &xs);
        check(|x| x.ln(), |x| x.ln(), &xs);
        check(|x| x.sin(), |x| x.sin(), &xs);
        check(|x| x.cos(), |x| x.cos(), &xs);
        check(|x| x.tanh(), |x| x.tanh(), &xs);
        check(|x| x.powi(3), |x| x.powi(3), &xs);
        check(|x| (-x).abs(), |x| (-x).abs(), &xs);
        // products, quotients, constants on the right
        check(
            |x| (x * x + 2.0) / (x - 5.0) * 3.0,
            |x| (x * x + 2.0) / (x - 5.0) * 3.0,
            &xs,
        );
    }

    #[test]
    fn several_tangents_carry_the_gradient() {
        // f(a, b) = a²·b + sin(b): ∂f/∂a = 2ab, ∂f/∂b = a² + cos b
        let (a, b) = (Dual::<2>::var(1.5, 0), Dual::<2>::var(0.7, 1));
        let f = a * a * b + b.sin();
        assert!((f.eps[0] - 2.0 * 1.5 * 0.7).abs() < 1e-15);
        assert!((f.eps[1] - (1.5f64 * 1.5 + 0.7f64.cos())).abs() < 1e-15);
    }

    #[test]
    fn implicit_tangent_is_the_implicit_function_theorem() {
        // F(p, q) = p³ + p − q = 0 → dp/dq = 1/(3p² + 1)
        let q = Dual::<1>::var(10.0, 0);
        let p = 2.0; // 8 + 2 = 10
        let residual = Dual::cst(p * p * p + p) - q;
        let sol = Dual::implicit(p, residual, 3.0 * p * p + 1.0);
        assert_eq!(sol.re, 2.0);
        assert!((sol.eps[0] - 1.0 / 13.0).abs() < 1e-15);
    }
}
