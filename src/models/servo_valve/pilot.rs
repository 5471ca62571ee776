//! Pilot stage: control orifices (26), nozzles (27), continuity (28),
//! back-pressure forces (29) and the spool (30) of Oshima & Kanai (1958).

use super::params::{ValveParams, DP_REG, STOP_STIFFNESS};
use crate::hydraulics::{node_pressure, signed_sqrt_reg, smooth_opening, Drain};
use crate::units::P_VACUUM;

/// Smallest geometric gap kept open by surface roughness [m].
const MIN_GAP: f64 = 1e-8;

/// Flow areas of one side of the pilot stage.
#[derive(Clone, Copy, Debug)]
pub struct SideAreas {
    /// Control-orifice area α0·π·d0·sinθ·(Y ∓ y), eq. (26) [m²].
    pub control: f64,
    /// Nozzle curtain area α1·π·d1·(X ∓ x), eq. (27) [m²].
    pub nozzle: f64,
}

/// Areas of the left (p0) and right (p0′) sides for flapper `x` and spool `y`.
#[inline]
pub fn side_areas(p: &ValveParams, x: f64, y: f64) -> (SideAreas, SideAreas) {
    let kc = p.k_control();
    let kn = p.k_nozzle();
    let left = SideAreas {
        control: kc * smooth_opening(p.y0 - y, MIN_GAP),
        nozzle: kn * smooth_opening(p.x0 - x, MIN_GAP),
    };
    let right = SideAreas {
        control: kc * smooth_opening(p.y0 + y, MIN_GAP),
        nozzle: kn * smooth_opening(p.x0 + x, MIN_GAP),
    };
    (left, right)
}

/// Flows of one side at back pressure `p0`: (Q0 through the control orifice, Q1 through the nozzle).
#[inline]
pub fn side_flows(p: &ValveParams, a: &SideAreas, ps: f64, pt: f64, p0: f64) -> (f64, f64) {
    let c = (2.0 / p.rho).sqrt();
    let q0 = a.control * c * signed_sqrt_reg(ps - p0, DP_REG);
    let q1 = a.nozzle * c * signed_sqrt_reg(p0 - pt, DP_REG);
    (q0, q1)
}

/// Incompressible back pressure of one side: solves continuity (28)
/// Q0(p0) = Q1(p0) + q_face, with q_face the face displacement flow (A·ẏ on
/// the left, −A·ẏ on the right). Below absolute vacuum the oil cavitates: the
/// pressure is clamped there (returns `true` as second value).
pub fn back_pressure(p: &ValveParams, a: &SideAreas, ps: f64, pt: f64, q_face: f64) -> (f64, bool) {
    let c = (2.0 / p.rho).sqrt();
    node_pressure(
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
pub fn friction_force(p: &ValveParams, ps: f64, pt: f64, v: f64) -> f64 {
    let fs = p.lock_friction * p.a_face * (ps - pt).max(0.0);
    let z = v / p.v_stribeck;
    let level = p.kinetic_ratio + (1.0 - p.kinetic_ratio) * (-z * z).exp();
    fs * level * (v / p.v_stick).tanh()
}

/// End-stop contact force on the spool (stiff spring plus critical damping when engaged).
#[inline]
pub fn stop_force(p: &ValveParams, y: f64, v: f64) -> f64 {
    crate::hydraulics::end_stop_force(y, v, p.y_stop, STOP_STIFFNESS, p.m)
}

/// Spool acceleration, eq. (30): m ÿ = A (p0 − p0′) − b ẏ − friction − stop.
#[inline]
pub fn spool_acceleration(
    p: &ValveParams,
    p0: f64,
    p0r: f64,
    ps: f64,
    pt: f64,
    y: f64,
    v: f64,
) -> f64 {
    (p.a_face * (p0 - p0r) - p.b * v - friction_force(p, ps, pt, v) + stop_force(p, y, v)) / p.m
}
