//! The HydrostaticGuide's linear theory (the paper's G1, G2 and what follows
//! from them), one copy for the reports and the scenarios.

use crate::measure::C;
use std::f64::consts::PI;

/// The paper's linear model, from the FMU's calculated parameters
/// (`lin_K1`, `lin_T1`, `lin_A`, `lin_B`, `lin_C`; the model's own
/// linearisation at its operating point).
#[derive(Clone, Copy, Debug)]
pub struct GuideLinear {
    pub k1: f64,
    pub t1: f64,
    pub a: f64,
    pub b: f64,
    pub c: f64,
}

impl GuideLinear {
    /// The model's coefficients (`lin_K1`, `lin_T1`, `lin_A`, `lin_B`,
    /// `lin_C`, calculated parameters) read from an initialised instance.
    pub fn read(inst: &mut crate::host::Instance) -> Result<Self, String> {
        Ok(GuideLinear {
            k1: inst.get("lin_K1")?,
            t1: inst.get("lin_T1")?,
            a: inst.get("lin_A")?,
            b: inst.get("lin_B")?,
            c: inst.get("lin_C")?,
        })
    }
    pub fn g1(&self, f: f64) -> C {
        C::new(self.k1, 0.0).div(C::new(1.0, 2.0 * PI * f * self.t1))
    }
    pub fn g2(&self, f: f64) -> C {
        let w = 2.0 * PI * f;
        C::new(1.0, 0.0).div(C::new(self.c - self.a * w * w, self.b * w))
    }
    /// Guide-error transmissibility h/w: (B s + C)/D with the spool held,
    /// (B s + C)/(D + L) closed loop (D = A s² + B s + C, L = K1/(T1 s + 1);
    /// the film terms act on h − w, the detector on h).
    pub fn transmissibility(&self, f: f64, closed: bool) -> C {
        let w = 2.0 * PI * f;
        let d = C::new(self.c - self.a * w * w, self.b * w);
        let film = C::new(self.c, self.b * w);
        let l = if closed { self.g1(f) } else { C::new(0.0, 0.0) };
        film.div(C::new(d.re + l.re, d.im + l.im))
    }
    /// The closed-loop step of z_ref: K1/((T1 s + 1)(A s² + B s + C) + K1),
    /// integrated (RK4, 20 µs) and sampled at `t`.
    pub fn z_step(&self, amp: f64, t: &[f64]) -> Vec<f64> {
        // (T1 s + 1)(A s² + B s + C) = a3 s³ + a2 s² + a1 s + a0
        let (a3, a2, a1, a0) = (
            self.t1 * self.a,
            self.t1 * self.b + self.a,
            self.t1 * self.c + self.b,
            self.c + self.k1,
        );
        let rhs = |x: [f64; 3]| {
            [
                x[1],
                x[2],
                (self.k1 * amp - a0 * x[0] - a1 * x[1] - a2 * x[2]) / a3,
            ]
        };
        let (mut x, mut tc, dt): ([f64; 3], f64, f64) = ([0.0; 3], 0.0, 2e-5);
        let mut out = Vec::with_capacity(t.len());
        for &ti in t {
            while tc < ti - 1e-12 {
                let h = dt.min(ti - tc);
                let add = |x: [f64; 3], k: [f64; 3], s: f64| {
                    [x[0] + s * k[0], x[1] + s * k[1], x[2] + s * k[2]]
                };
                let k1 = rhs(x);
                let k2 = rhs(add(x, k1, h / 2.0));
                let k3 = rhs(add(x, k2, h / 2.0));
                let k4 = rhs(add(x, k3, h));
                for i in 0..3 {
                    x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                }
                tc += h;
            }
            out.push(x[0]);
        }
        out
    }
}
