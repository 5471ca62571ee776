//! The shared laws of oil hydraulics, SI units.

#![forbid(unsafe_code)]

use crate::autodiff::Real;

/// Signed square root with a finite slope at zero: exactly `sgn(dp)·√|dp|`
/// for |dp| ≥ `delta`, and the odd cubic √δ·(5z − z³)/4 (z = dp/δ) inside,
/// which matches value and slope at |dp| = δ (C¹) and has the finite slope
/// 5/(4√δ) at zero. Used for every turbulent (√Δp) orifice so reverse flow is
/// continuous and the solver's Jacobian stays finite at Δp = 0, while the law
/// is the paper's exact √Δp in every normal operating condition.
#[inline]
pub fn signed_sqrt_reg<T: Real>(dp: T, delta: f64) -> T {
    let a = dp.abs();
    if a.re() >= delta {
        a.sqrt() * dp.signum()
    } else {
        let z = dp / delta;
        (z * 5.0 - z * z * z) * delta.sqrt() * 0.25
    }
}

/// Derivative of [`signed_sqrt_reg`] with respect to `dp`.
#[inline]
pub fn signed_sqrt_reg_deriv(dp: f64, delta: f64) -> f64 {
    let a = dp.abs();
    if a >= delta {
        0.5 / a.sqrt()
    } else {
        let z = dp / delta;
        (5.0 - 3.0 * z * z) * 0.25 / delta.sqrt()
    }
}

/// Turbulent orifice: Q = cd·area·√(2Δp/ρ), sign of Δp, regularised.
#[inline]
pub fn orifice_flow<T: Real>(cd_area: T, dp: T, rho: f64, delta: f64) -> T {
    cd_area * (2.0 / rho).sqrt() * signed_sqrt_reg(dp, delta)
}

/// Smooth positive part: ½(u + √(u² + c²)); → max(u, 0) for |u| ≫ c, c/2 at u = 0.
/// Models a metering edge whose radial clearance `c` leaves a leakage path when closed.
#[inline]
pub fn smooth_opening<T: Real>(u: T, c: f64) -> T {
    (u + (u * u + c * c).sqrt()) * 0.5
}

/// Conductance of viscous radial flow between parallel discs (annular land,
/// outer radius `r_out`, inner `r_in`, gap `h`, viscosity `eta`):
/// Q = G·Δp, G = π h³ / (6 η ln(r_out/r_in)).
#[inline]
pub fn radial_slit_conductance<T: Real>(h: T, eta: f64, r_out: f64, r_in: f64) -> T {
    h * std::f64::consts::PI * h * h / (6.0 * eta * (r_out / r_in).ln())
}

/// Rate of a pressure state at or below the vacuum floor: it cannot fall further.
#[inline]
pub fn floored_rate<T: Real>(state: T, rate: T) -> T {
    if state.re() <= crate::units::P_VACUUM && rate.re() < 0.0 {
        T::cst(0.0)
    } else {
        rate
    }
}

/// One-sided end stop beyond ±`y_stop`: spring `k` plus critical damping for
/// mass `m`; a contact can push, never pull. 0 off the stops.
#[inline]
pub fn end_stop_force<T: Real>(y: T, v: T, y_stop: f64, k: f64, m: f64) -> T {
    let pen = y.abs() - y_stop;
    if pen.re() <= 0.0 {
        return T::cst(0.0);
    }
    let c = 2.0 * (k * m).sqrt();
    let f = pen * (-y.signum() * k) - v * c;
    if y.re() > 0.0 {
        f.min_c(0.0)
    } else {
        f.max_c(0.0)
    }
}

/// Pressure build-up in a chamber: dp/dt = β/V · (net inflow).
#[inline]
pub fn chamber_pressure_rate<T: Real>(bulk_modulus: f64, volume: T, net_inflow: T) -> T {
    T::cst(bulk_modulus) / volume * net_inflow
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regularised_sqrt_matches_sqrt_away_from_zero_and_is_odd() {
        let d = 1e3;
        for dp in [1e5, 3.4e6, 7e6] {
            let r = signed_sqrt_reg(dp, d) / dp.sqrt();
            assert!((r - 1.0).abs() < 1e-15, "dp {dp}: ratio {r}");
            assert_eq!(signed_sqrt_reg(-dp, d), -signed_sqrt_reg(dp, d));
        }
        // finite slope 5/(4√δ) at zero
        let s = signed_sqrt_reg(1e-3, d) / 1e-3;
        assert!((s - 1.25 / d.sqrt()).abs() / s < 1e-6);
        // continuous value and slope at the blend point
        let (lo, hi) = (
            signed_sqrt_reg(d * (1.0 - 1e-9), d),
            signed_sqrt_reg(d * (1.0 + 1e-9), d),
        );
        assert!((hi - lo).abs() < 1e-7 * d.sqrt());
        let (dlo, dhi) = (
            signed_sqrt_reg_deriv(d * (1.0 - 1e-9), d),
            signed_sqrt_reg_deriv(d * (1.0 + 1e-9), d),
        );
        assert!((dhi - dlo).abs() < 1e-6 * dhi);
    }

    #[test]
    fn regularised_sqrt_derivative_matches_finite_difference() {
        let d = 1e3;
        for dp in [-5e4, -10.0, 0.0, 300.0, 999.0, 2e5] {
            let e = 1e-3;
            let fd = (signed_sqrt_reg(dp + e, d) - signed_sqrt_reg(dp - e, d)) / (2.0 * e);
            let an = signed_sqrt_reg_deriv(dp, d);
            assert!(
                (fd - an).abs() <= 1e-6 * an.abs().max(1e-12),
                "{dp}: {fd} vs {an}"
            );
        }
    }

    #[test]
    fn orifice_flow_is_the_turbulent_law() {
        // Q = cd·A·√(2Δp/ρ): 0.6 × 1 mm² at 10 bar, ρ 870 → 0.6e-6·√(2e6/870)
        let q = orifice_flow(0.6e-6, 1e6, 870.0, 1.0);
        let expect = 0.6e-6 * (2.0e6f64 / 870.0).sqrt();
        assert!((q - expect).abs() / expect < 1e-6);
    }

    #[test]
    fn radial_slit_flow_is_cubic_in_gap() {
        let q1 = radial_slit_conductance(50e-6, 0.014, 4e-3, 1.5e-3) * 1e5;
        let q2 = radial_slit_conductance(100e-6, 0.014, 4e-3, 1.5e-3) * 1e5;
        assert!((q2 / q1 - 8.0).abs() < 1e-12);
        let expect =
            std::f64::consts::PI * (50e-6f64).powi(3) * 1e5 / (6.0 * 0.014 * (4.0f64 / 1.5).ln());
        assert!((q1 - expect).abs() / expect < 1e-12);
    }

    #[test]
    fn smooth_opening_limits() {
        assert!((smooth_opening(1e-4, 1e-6) - 1e-4).abs() < 1e-8);
        assert!(smooth_opening(-1e-4, 1e-6) < 1e-8);
        assert!((smooth_opening(0.0, 2e-6) - 1e-6).abs() < 1e-18);
    }
}

/// A node fed from `ps` through a turbulent restriction (`ka`·√(2Δp/ρ)
/// factor already in `ka`: Q = ka·S(ps − p)) and drained to `pt` through
/// either a turbulent (`Law::Turbulent(kb)`: kb·S(p − pt)) or a laminar
/// (`Law::Laminar(g)`: g·(p − pt)) restriction, with `q_out` leaving the node
/// by displacement (incompressible continuity: inflow − drain = q_out).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Drain<T = f64> {
    Turbulent(T),
    Laminar(T),
}

impl<T: Real> Drain<T> {
    /// The law with the value of its coefficient.
    pub fn re(self) -> Drain {
        match self {
            Drain::Turbulent(k) => Drain::Turbulent(k.re()),
            Drain::Laminar(g) => Drain::Laminar(g.re()),
        }
    }
}

/// Pressure of such a node, and whether it was clamped at `p_floor`
/// (cavitation). The residual is strictly decreasing in p, so the root is
/// unique: closed form in the normal regime (both Δp ≥ δ), safeguarded
/// Newton otherwise.
pub fn node_pressure(
    ka: f64,
    drain: Drain,
    ps: f64,
    pt: f64,
    q_out: f64,
    delta: f64,
    p_floor: f64,
) -> (f64, bool) {
    let span = (ps - pt).max(0.0);
    // closed form for the exact √ law, s = √(ps − p)
    let guess = match drain {
        Drain::Turbulent(kb) => {
            // ka·w = kb·u + q, u² + w² = span, u = √(p − pt)
            let den = ka * ka + kb * kb;
            let disc = den * span - q_out * q_out;
            if den > 0.0 && disc >= 0.0 {
                let u = (-kb * q_out + ka * disc.sqrt()) / den;
                (u >= 0.0).then_some(pt + u * u)
            } else {
                None
            }
        }
        Drain::Laminar(g) => {
            // ka·s − g·(span − s²) = q  →  g s² + ka s − (g·span + q) = 0
            let s = if g > 0.0 {
                let disc = ka * ka + 4.0 * g * (g * span + q_out);
                (disc >= 0.0).then(|| (-ka + disc.sqrt()) / (2.0 * g))
            } else if ka > 0.0 {
                Some(q_out / ka)
            } else {
                None
            };
            s.filter(|s| *s >= 0.0).map(|s| ps - s * s)
        }
    };
    let drain_flow = |p: f64| match drain {
        Drain::Turbulent(kb) => kb * signed_sqrt_reg(p - pt, delta),
        Drain::Laminar(g) => g * (p - pt),
    };
    let drain_slope = |p: f64| match drain {
        Drain::Turbulent(kb) => kb * signed_sqrt_reg_deriv(p - pt, delta),
        Drain::Laminar(g) => g,
    };
    if let Some(p) = guess {
        let laminar = matches!(drain, Drain::Laminar(_));
        if ps - p >= delta && (laminar || p - pt >= delta) {
            return if p < p_floor {
                (p_floor, true)
            } else {
                (p, false)
            };
        }
    }
    let f = |p: f64| ka * signed_sqrt_reg(ps - p, delta) - drain_flow(p) - q_out;
    let (mut lo, mut hi) = (
        pt.min(ps) - 10.0 * span - 1e6,
        ps.max(pt) + 10.0 * span + 1e6,
    );
    let mut p = guess.unwrap_or(0.5 * (ps + pt)).clamp(lo, hi);
    let mut r = f(p);
    for _ in 0..100 {
        if r > 0.0 {
            lo = p;
        } else {
            hi = p;
        }
        let d = -ka * signed_sqrt_reg_deriv(ps - p, delta) - drain_slope(p);
        let mut next = if d < 0.0 { p - r / d } else { 0.5 * (lo + hi) };
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        let mut r_next = f(next);
        // Newton that does not halve the residual (the √ kink at Δp = 0) → bisect
        if r_next.abs() > 0.5 * r.abs() {
            next = 0.5 * (lo + hi);
            r_next = f(next);
        }
        let done = (next - p).abs() <= 1e-13 * span.max(1.0) + 1e-10 || r_next == 0.0;
        p = next;
        r = r_next;
        if done {
            break;
        }
    }
    if p < p_floor {
        (p_floor, true)
    } else {
        (p, false)
    }
}

/// [`node_pressure`] in any scalar: solved in `f64`, the tangent from the
/// implicit-function theorem on the continuity residual (exact for the
/// unclamped root; a clamped node is at the constant floor).
#[inline]
pub fn node_pressure_in<T: Real>(
    ka: T,
    drain: Drain<T>,
    ps: T,
    pt: T,
    q_out: T,
    delta: f64,
    p_floor: f64,
) -> (T, bool) {
    let (p, clamped) = node_pressure(
        ka.re(),
        drain.re(),
        ps.re(),
        pt.re(),
        q_out.re(),
        delta,
        p_floor,
    );
    if !T::DIFFERENTIATES || clamped {
        return (T::cst(p), clamped);
    }
    let pc = T::cst(p);
    let (drain_q, drain_slope) = match drain {
        Drain::Turbulent(kb) => (
            kb * signed_sqrt_reg(pc - pt, delta),
            kb.re() * signed_sqrt_reg_deriv(p - pt.re(), delta),
        ),
        Drain::Laminar(g) => (g * (pc - pt), g.re()),
    };
    let residual = ka * signed_sqrt_reg(ps - pc, delta) - drain_q - q_out;
    let slope = -ka.re() * signed_sqrt_reg_deriv(ps.re() - p, delta) - drain_slope;
    (T::implicit(p, residual, slope), false)
}

#[cfg(test)]
mod node_tests {
    use super::*;

    #[test]
    fn node_pressure_satisfies_continuity_in_every_regime() {
        let (ps, pt, d) = (5e5, 0.0, 1e3);
        for drain in [Drain::Turbulent(2e-6), Drain::Laminar(3e-11)] {
            for q in [-2e-4, -1e-5, 0.0, 1e-6, 5e-6] {
                let (p, clamped) = node_pressure(1e-8 * 300.0, drain, ps, pt, q, d, -1.01325e5);
                let drain_q = match drain {
                    Drain::Turbulent(kb) => kb * signed_sqrt_reg(p - pt, d),
                    Drain::Laminar(g) => g * (p - pt),
                };
                let res = 3e-6 * signed_sqrt_reg(ps - p, d) - drain_q - q;
                if !clamped {
                    assert!(res.abs() < 1e-12, "{drain:?} q {q}: residual {res}, p {p}");
                } else {
                    assert!(
                        res < 0.0,
                        "a clamp means the demand exceeds what the node can give"
                    );
                }
            }
        }
    }
}
