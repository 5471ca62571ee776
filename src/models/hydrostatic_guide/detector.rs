//! Detector: fixed orifice ① feeding the nozzle ② (eqs. (1), (2)), the
//! opposite face fed through ①′ and drained through ②′ (eqs. (8), (9)), and
//! the spool with its two centring springs (eqs. (10), (11)).

use super::params::GuideParams;
use super::variables::P_VACUUM;
use crate::autodiff::{Dual, Real};
use crate::hydraulics::{node_pressure_in, Drain};
use std::f64::consts::PI;

/// Regularisation band of the √Δp laws [Pa].
pub const DP_REG: f64 = 100.0;
/// Stiffness of the spool end stops [N/m].
pub const STOP_STIFFNESS: f64 = 1e8;

/// Orifice ① coefficient: Q1 = k·√(Ps − P2), k = α1·(π/4)·d1²·√(2/ρ), eq. (1).
pub fn k_orifice_1(p: &GuideParams) -> f64 {
    p.alpha1 * PI / 4.0 * p.d1 * p.d1 * (2.0 / p.rho).sqrt()
}

/// Orifice ①′ coefficient (diameter d1′).
pub fn k_orifice_1p(p: &GuideParams) -> f64 {
    p.alpha1 * PI / 4.0 * p.d1p * p.d1p * (2.0 / p.rho).sqrt()
}

/// Restrictor ②′: an orifice of width π·d2′ and gap X′, eq. (9).
pub fn k_restrictor_2p(p: &GuideParams) -> f64 {
    p.alpha2 * PI * p.d2p * p.xp * (2.0 / p.rho).sqrt()
}

/// Orifice ① flow Q1 = k·√(Ps − P2), eq. (1) (regularised near zero Δp).
pub fn q_orifice_1<T: Real>(p: &GuideParams, ps: T, p2: T) -> T {
    crate::hydraulics::signed_sqrt_reg(ps - p2, DP_REG) * k_orifice_1(p)
}

/// Orifice ①′ flow Q1′ = k′·√(Ps − P2′), eq. (8).
pub fn q_orifice_1p<T: Real>(p: &GuideParams, ps: T, p2b: T) -> T {
    crate::hydraulics::signed_sqrt_reg(ps - p2b, DP_REG) * k_orifice_1p(p)
}

/// Nozzle land conductance: Q2 = πX³·P2 / (6η·ln(R20/R2i)), eq. (2).
pub fn nozzle_conductance<T: Real>(p: &GuideParams, gap: T) -> T {
    crate::hydraulics::radial_slit_conductance(gap.max_c(0.0), p.eta, p.r20, p.r2i)
}

/// P2 for nozzle gap `gap` and face displacement flow `q_face` = A1·ẏ (eqs. (1), (2), (5), (10)).
pub fn left_pressure<T: Real>(p: &GuideParams, ps: T, gap: T, q_face: T) -> (T, bool) {
    node_pressure_in(
        T::cst(k_orifice_1(p)),
        Drain::Laminar(nozzle_conductance(p, gap)),
        ps,
        T::cst(0.0),
        q_face,
        DP_REG,
        P_VACUUM,
    )
}

/// P2′ for face displacement flow `q_face` = −A1·ẏ (eqs. (8), (9), (10)).
pub fn right_pressure<T: Real>(p: &GuideParams, ps: T, q_face: T) -> (T, bool) {
    node_pressure_in(
        T::cst(k_orifice_1p(p)),
        Drain::Turbulent(T::cst(k_restrictor_2p(p))),
        ps,
        T::cst(0.0),
        q_face,
        DP_REG,
        P_VACUUM,
    )
}

/// Incompressible face pressures (P2, P2′, cavitating) for spool velocity `v`,
/// including the optional laminar leakage q_l = G·(P2 − P2′) between the
/// chambers. The leak is the root of q_l − G·(P2(q_l) − P2′(q_l)), which is
/// strictly increasing in q_l (more leak lowers P2 and raises P2′): secant
/// steps inside a bracket.
pub fn face_pressures<T: Real>(p: &GuideParams, ps: T, gap: T, v: T) -> (T, T, bool) {
    let q = v * p.a1;
    if p.leakage <= 0.0 {
        return faces_with_leak(p, ps, gap, q, T::cst(0.0));
    }
    let ql = leak_flow(p, ps.re(), gap.re(), q.re());
    if !T::DIFFERENTIATES {
        return faces_with_leak(p, ps, gap, q, T::cst(ql));
    }
    // the leak's tangent by the implicit-function theorem on its residual
    let (a, b, _) = faces_with_leak(p, ps, gap, q, T::cst(ql));
    let residual = -(a - b) * p.leakage + ql;
    let (c, d) = (Dual::<1>::cst, Dual::<1>::var(ql, 0));
    let (da, db, _) = faces_with_leak(p, c(ps.re()), c(gap.re()), c(q.re()), d);
    let slope = 1.0 - p.leakage * (da.eps[0] - db.eps[0]);
    faces_with_leak(p, ps, gap, q, T::implicit(ql, residual, slope))
}

/// Face pressures (P2, P2′, cavitating) for face flow `q` = A1·ẏ and the
/// leak `ql` from P2 to P2′.
fn faces_with_leak<T: Real>(p: &GuideParams, ps: T, gap: T, q: T, ql: T) -> (T, T, bool) {
    let (p2, c2) = left_pressure(p, ps, gap, q + ql);
    let (p2b, c2b) = right_pressure(p, ps, -q - ql);
    (p2, p2b, c2 || c2b)
}

/// The leak flow solving ql = leakage·(P2(ql) − P2′(ql)) (secant, bracketed).
fn leak_flow(p: &GuideParams, ps: f64, gap: f64, q: f64) -> f64 {
    let eval = |ql: f64| faces_with_leak(p, ps, gap, q, ql);
    let resid = |ql: f64| {
        let (a, b, _) = eval(ql);
        ql - p.leakage * (a - b)
    };
    // the leak cannot exceed what the full supply span drives through it
    let bound = p.leakage * 2.0 * (ps.abs() + crate::units::P_ATM);
    let (mut lo, mut hi) = (-bound, bound);
    let (mut a, mut fa) = (0.0, resid(0.0));
    let mut b = p.leakage * (p.p20 - p.p20p);
    let mut fb = resid(b);
    for _ in 0..60 {
        if fb == 0.0 {
            break;
        }
        if fb > 0.0 {
            hi = hi.min(b);
        } else {
            lo = lo.max(b);
        }
        let mut c = if fb != fa {
            b - fb * (b - a) / (fb - fa)
        } else {
            0.5 * (lo + hi)
        };
        if !(c > lo && c < hi) {
            c = 0.5 * (lo + hi);
        }
        (a, fa) = (b, fb);
        b = c;
        fb = resid(b);
        if (b - a).abs() <= 1e-14 * bound.max(1e-30) {
            break;
        }
    }
    b
}

/// The force on the spool, eq. (11): A1·(P2 − P2′) − 2k·y − preload − stops.
pub fn spool_force<T: Real>(p: &GuideParams, p2: T, p2b: T, y: T, v: T) -> T {
    let stop = crate::hydraulics::end_stop_force(y, v, p.y_stop, STOP_STIFFNESS, p.ms);
    (p2 - p2b) * p.a1 - y * (2.0 * p.k) - p.preload + stop
}

/// Spool acceleration, eq. (11): ms·ÿ = A1·(P2 − P2′) − 2k·y − preload − stops.
pub fn spool_acceleration<T: Real>(p: &GuideParams, p2: T, p2b: T, y: T, v: T) -> T {
    spool_force(p, p2, p2b, y, v) / p.ms
}

/// The force on the spool at position `y` moving at `v`, the face pressures
/// following from the face flows A1·v (incompressible).
fn balance<T: Real>(p: &GuideParams, ps: T, gap: T, y: T, v: T) -> T {
    let (p2, p2b, _) = face_pressures(p, ps, gap, v);
    spool_force(p, p2, p2b, y, v)
}

/// The massless spool's velocity (assumption i, `massless_spool`): the root
/// of `spool_force(v) = 0`, which falls strictly with v (moving towards +y
/// draws oil from the nozzle-side face and feeds the other). Solved in f64
/// (bracketed secant, to 1e-15 of the bracket), its tangent from the
/// implicit-function theorem. The paper's eq. (10) with ms = 0.
pub fn massless_velocity<T: Real>(p: &GuideParams, ps: T, gap: T, y: T) -> T {
    let f = |v: f64| balance(p, ps.re(), gap.re(), y.re(), v);
    let (mut lo, mut hi) = (-1e-3, 1e-3);
    let (mut flo, mut fhi) = (f(lo), f(hi));
    // widen to a sign change (a spool at its stop can need a fast flow)
    while flo < 0.0 && lo > -10.0 {
        lo *= 10.0;
        flo = f(lo);
    }
    while fhi > 0.0 && hi < 10.0 {
        hi *= 10.0;
        fhi = f(hi);
    }
    let mut v = 0.0;
    if flo >= 0.0 && fhi <= 0.0 {
        for _ in 0..200 {
            let mut c = if flo != fhi {
                hi - fhi * (hi - lo) / (fhi - flo)
            } else {
                0.5 * (lo + hi)
            };
            if !(c > lo && c < hi) {
                c = 0.5 * (lo + hi);
            }
            let fc = f(c);
            v = c;
            if fc == 0.0 || hi - lo <= 1e-15 * hi.abs().max(lo.abs()).max(1e-12) {
                break;
            }
            // Illinois: halve the kept end's value so both ends move
            if fc > 0.0 {
                lo = c;
                flo = fc;
                fhi *= 0.5;
            } else {
                hi = c;
                fhi = fc;
                flo *= 0.5;
            }
        }
    } else {
        // no balance within ±10 m/s (a cavitating face): the nearer bound
        v = if flo < 0.0 { lo } else { hi };
    }
    if !T::DIFFERENTIATES {
        return T::cst(v);
    }
    let residual = balance(p, ps, gap, y, T::cst(v));
    let (c, d) = (Dual::<1>::cst, Dual::<1>::var(v, 0));
    let slope = balance(p, c(ps.re()), c(gap.re()), c(y.re()), d).eps[0];
    T::implicit(v, residual, slope)
}
