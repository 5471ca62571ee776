//! Torque motor and flapper: eqs. (1)-(25) of Oshima & Kanai (1958).

use super::params::ValveParams;
use crate::autodiff::{Dual, Real};
use crate::units::MU0;

/// Pole forces for armature angle `theta` and effective magnetising current `i_eff`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoleForces<T = f64> {
    /// F1 at the narrowing gaps (upper-left, lower-right), eq. (10) [N].
    pub f1: T,
    /// F2 at the widening gaps (upper-right, lower-left), eq. (11) [N].
    pub f2: T,
}

impl<T: Real> PoleForces<T> {
    /// Torque about the pin: 2·lg·(F1 − F2), eq. (22).
    pub fn torque(&self, p: &ValveParams) -> T {
        (self.f1 - self.f2) * (2.0 * p.lg)
    }
}

/// Coil flux φ′ = μ0·n·(i1 − i2)·S / (2 Xg), eq. (9) in SI (equal in both gaps).
#[inline]
pub fn coil_flux<T: Real>(p: &ValveParams, i_eff: T) -> T {
    i_eff * (MU0 * p.turns) * p.s_pole / (2.0 * p.xg0)
}

/// Magnet flux split between the parallel gaps, eqs. (7), (8): (φ1, φ2).
#[inline]
pub fn magnet_flux_split<T: Real>(p: &ValveParams, xg: T) -> (T, T) {
    let phi1 = (xg + p.xg0) * p.phi_m / (2.0 * p.xg0);
    let phi2 = (T::cst(p.xg0) - xg) * p.phi_m / (2.0 * p.xg0);
    (phi1, phi2)
}

/// Pole forces F = kφ·(gap flux)², eqs. (10)-(12), at armature angle `theta`.
#[inline]
pub fn pole_forces<T: Real>(p: &ValveParams, theta: T, i_eff: T) -> PoleForces<T> {
    let xg = theta * p.lg;
    let (phi1, phi2) = magnet_flux_split(p, xg);
    let phic = coil_flux(p, i_eff);
    let k = p.k_phi();
    PoleForces {
        f1: (phi1 + phic).powi(2) * k,
        f2: (phi2 - phic).powi(2) * k,
    }
}

/// Rate of the effective magnetising current: the armature iron's coercivity
/// is a play band of half-width `i_coercive` around the applied current; the
/// magnetisation relaxes to the nearest point of that band with the eddy-current
/// time constant. This is the physical hysteresis of Fig. 9.
#[inline]
pub fn hysteresis_rate<T: Real>(p: &ValveParams, i_applied: T, i_eff: T) -> T {
    let lo = i_applied - p.i_coercive;
    let hi = i_applied + p.i_coercive;
    let target = if i_eff.re() < lo.re() {
        lo
    } else if i_eff.re() > hi.re() {
        hi
    } else {
        i_eff
    };
    (target - i_eff) / p.tau_eddy
}

/// `∂ hysteresis_rate / ∂ i_applied`: 1/τ outside the play band (the
/// target moves with the current), 0 inside it — the tangent of
/// [`hysteresis_rate`] itself, so its branches are the same ones.
#[inline]
pub fn hysteresis_rate_slope(p: &ValveParams, i_applied: f64, i_eff: f64) -> f64 {
    let rate = hysteresis_rate(p, Dual::<1>::var(i_applied, 0), Dual::new(i_eff, [0.0]));
    rate.eps[0]
}

/// Angular acceleration of the armature, eq. (22): J θ̈ = 2 lg (F1 − F2) − bf θ̇ − kP θ − nozzle contact.
#[inline]
pub fn flapper_acceleration<T: Real>(p: &ValveParams, theta: T, omega: T, i_eff: T) -> T {
    let forces = pole_forces(p, theta, i_eff);
    let x = theta * p.lf;
    // the nozzles are the flapper's mechanical stops at |x| = X
    let pen = x.abs() - p.x0;
    let contact = if pen.re() > 0.0 {
        pen * (-x.signum() * p.lf * super::params::STOP_STIFFNESS)
            - omega * (p.lf * p.lf * contact_damping(p))
    } else {
        T::cst(0.0)
    };
    (forces.torque(p) - omega * p.bf - theta * p.kp + contact) / p.j
}

fn contact_damping(p: &ValveParams) -> f64 {
    // critically damped contact for the armature's equivalent mass at the nozzle
    let m_eq = p.j / (p.lf * p.lf);
    2.0 * (super::params::STOP_STIFFNESS * m_eq).sqrt()
}

/// Static armature angle for a steady effective current (no contact):
/// kP θ = 2 lg (F1 − F2) which is linear in this magnetic circuit.
pub fn static_angle(p: &ValveParams, i_eff: f64) -> f64 {
    // F1 − F2 = kφ φm (φm xg / Xg + 2 φ′) exactly (eqs. 7-11)
    let torque_i = 2.0 * p.lg * p.k_phi() * p.phi_m * 2.0 * coil_flux(p, i_eff);
    torque_i / p.net_stiffness()
}
