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

/// The spool's friction state (a stick/slip switch after Karnopp): held by
/// the static (hydraulic-lock) friction, or sliding in a direction (±1).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Friction {
    Stuck,
    Sliding(f64),
}

/// Breakaway (static) friction F_s = lock_friction·A·(p_S − p_T).
#[inline]
pub fn breakaway_force<T: Real>(p: &ValveParams, ps: T, pt: T) -> T {
    (ps - pt).max_c(0.0) * (p.lock_friction * p.a_face)
}

/// Sliding friction in direction `s` with a Stribeck fall from breakaway to
/// the kinetic level: F = s·F_s·(k + (1 − k)·exp(−(v/v_stribeck)²)),
/// k = kinetic_ratio (F_s at rest: continuous with the static friction).
#[inline]
pub fn sliding_friction<T: Real>(p: &ValveParams, ps: T, pt: T, v: T, s: f64) -> T {
    let z = v / p.v_stribeck;
    let level = (-z * z).exp() * (1.0 - p.kinetic_ratio) + p.kinetic_ratio;
    breakaway_force(p, ps, pt) * level * s
}

/// Every force on the spool but friction, eq. (30): A (p0 − p0′) − b ẏ + stop.
#[inline]
pub fn drive_force<T: Real>(p: &ValveParams, p0: T, p0r: T, y: T, v: T) -> T {
    (p0 - p0r) * p.a_face - v * p.b + stop_force(p, y, v)
}

/// The friction force: sliding, the Stribeck law; stuck, whatever holds
/// the spool (the drive force, which is within ±F_s while stuck).
#[inline]
pub fn friction_force<T: Real>(p: &ValveParams, mode: Friction, ps: T, pt: T, drive: T, v: T) -> T {
    match mode {
        Friction::Stuck => drive,
        Friction::Sliding(s) => sliding_friction(p, ps, pt, v, s),
    }
}

/// End-stop contact force on the spool (stiff spring plus critical damping when engaged).
#[inline]
pub fn stop_force<T: Real>(p: &ValveParams, y: T, v: T) -> T {
    crate::hydraulics::end_stop_force(y, v, p.y_stop, STOP_STIFFNESS, p.m)
}

/// Spool acceleration, eq. (30): m ÿ = A (p0 − p0′) − b ẏ − friction + stop;
/// 0 while stuck.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn spool_acceleration<T: Real>(
    p: &ValveParams,
    mode: Friction,
    p0: T,
    p0r: T,
    ps: T,
    pt: T,
    y: T,
    v: T,
) -> T {
    match mode {
        Friction::Stuck => T::cst(0.0),
        Friction::Sliding(s) => {
            (drive_force(p, p0, p0r, y, v) - sliding_friction(p, ps, pt, v, s)) / p.m
        }
    }
}
