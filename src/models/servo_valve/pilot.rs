//! Pilot stage: control orifices (26), nozzles (27), continuity (28),
//! back-pressure forces (29) and the spool (30) of Oshima & Kanai (1958).

use super::params::{ValveParams, DP_REG, STOP_STIFFNESS};
use crate::autodiff::Real;
use crate::hydraulics::{node_pressure_in, signed_sqrt_reg, smooth_opening, Drain};
use crate::units::P_VACUUM;

/// Smallest geometric gap kept open by surface roughness [m].
const MIN_GAP: f64 = 1e-8;

/// Flow areas of one side of the pilot stage.
#[derive(Clone, Copy, Debug)]
pub struct SideAreas<T = f64> {
    /// Control-orifice area α0·π·d0·sinθ·(Y ∓ y), eq. (26) [m²].
    pub control: T,
    /// Nozzle curtain area α1·π·d1·(X ∓ x), eq. (27) [m²].
    pub nozzle: T,
}

/// Areas of the left (p0) and right (p0′) sides for flapper `x` and spool `y`.
#[inline]
pub fn side_areas<T: Real>(p: &ValveParams, x: T, y: T) -> (SideAreas<T>, SideAreas<T>) {
    let kc = p.k_control();
    let kn = p.k_nozzle();
    let left = SideAreas {
        control: smooth_opening(T::cst(p.y0) - y, MIN_GAP) * kc,
        nozzle: smooth_opening(T::cst(p.x0) - x, MIN_GAP) * kn,
    };
    let right = SideAreas {
        control: smooth_opening(y + p.y0, MIN_GAP) * kc,
        nozzle: smooth_opening(x + p.x0, MIN_GAP) * kn,
    };
    (left, right)
}

/// Flows of one side at back pressure `p0`: (Q0 through the control orifice, Q1 through the nozzle).
#[inline]
pub fn side_flows<T: Real>(p: &ValveParams, a: &SideAreas<T>, ps: T, pt: T, p0: T) -> (T, T) {
    let c = (2.0 / p.rho).sqrt();
    let q0 = a.control * c * signed_sqrt_reg(ps - p0, DP_REG);
    let q1 = a.nozzle * c * signed_sqrt_reg(p0 - pt, DP_REG);
    (q0, q1)
}

/// Incompressible back pressure of one side: solves continuity (28)
/// Q0(p0) = Q1(p0) + q_face, with q_face the face displacement flow (A·ẏ on
/// the left, −A·ẏ on the right). Below absolute vacuum the oil cavitates: the
/// pressure is clamped there (returns `true` as second value).
pub fn back_pressure<T: Real>(
    p: &ValveParams,
    a: &SideAreas<T>,
    ps: T,
    pt: T,
    q_face: T,
) -> (T, bool) {
    let c = (2.0 / p.rho).sqrt();
    node_pressure_in(
        a.control * c,
        Drain::Turbulent(a.nozzle * c),
        ps,
        pt,
        q_face,
        DP_REG,
        P_VACUUM,
    )
}

/// Hydraulic-lock friction on the spool with a Stribeck fall from breakaway
/// to kinetic level, regularised at rest:
/// F = F_s·(k + (1 − k)·exp(−(v/v_stribeck)²))·tanh(v/v_stick),
/// F_s = lock_friction·A·(p_S − p_T), k = kinetic_ratio.
#[inline]
pub fn friction_force<T: Real>(p: &ValveParams, ps: T, pt: T, v: T) -> T {
    let fs = (ps - pt).max_c(0.0) * (p.lock_friction * p.a_face);
    let z = v / p.v_stribeck;
    let level = (-z * z).exp() * (1.0 - p.kinetic_ratio) + p.kinetic_ratio;
    fs * level * (v / p.v_stick).tanh()
}

/// End-stop contact force on the spool (stiff spring plus critical damping when engaged).
#[inline]
pub fn stop_force<T: Real>(p: &ValveParams, y: T, v: T) -> T {
    crate::hydraulics::end_stop_force(y, v, p.y_stop, STOP_STIFFNESS, p.m)
}

/// Spool acceleration, eq. (30): m ÿ = A (p0 − p0′) − b ẏ − friction − stop.
#[inline]
pub fn spool_acceleration<T: Real>(p: &ValveParams, p0: T, p0r: T, ps: T, pt: T, y: T, v: T) -> T {
    ((p0 - p0r) * p.a_face - v * p.b - friction_force(p, ps, pt, v) + stop_force(p, y, v)) / p.m
}
