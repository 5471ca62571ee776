//! Output stage: the spool's rectangular ports (20), the pocketed pad's
//! viscous film (21), film continuity with the squeeze term (23)/(25), and the
//! table (31) with the measured lift effect (30).

use super::params::GuideParams;
use super::variables::{H_CONTACT, P_VACUUM};
use crate::hydraulics::{node_pressure, smooth_opening, Drain};

/// Regularisation band of the √Δp law of the ports [Pa].
pub const DP_REG: f64 = 100.0;
/// Contact stiffness of the pad on the guide at touchdown [N/m].
pub const CONTACT_STIFFNESS: f64 = 1e10;

/// Port coefficient: Q3 = 2·α3·a·Y·√(2(Ps − P3)/ρ), eq. (20), per unit opening
/// (the paper prints P2 − P3 under the root but computes with Ps − P3).
pub fn port_coefficient(p: &GuideParams, opening: f64) -> f64 {
    2.0 * p.alpha3 * p.a * opening * (2.0 / p.rho).sqrt()
}

/// Port opening Y0 + y, closed (a tiny leak) when the spool covers the port.
pub fn port_opening(p: &GuideParams, y: f64) -> f64 {
    smooth_opening(p.y0 + y, 0.05e-6)
}

/// Film conductance: Q4 = π·H³·P3 / (6η·ln(R40/R4i)), eq. (21).
pub fn film_conductance(p: &GuideParams, film: f64) -> f64 {
    crate::hydraulics::radial_slit_conductance(film.max(0.0), p.eta, p.r40, p.r4i)
}

pub fn film_flow(p: &GuideParams, film: f64, p3: f64) -> f64 {
    film_conductance(p, film) * p3
}

/// Incompressible pocket pressure: Q3(P3) − Q4(P3) = A4·Ḣ, eqs. (23), (25).
pub fn pocket_pressure(p: &GuideParams, ps: f64, y: f64, film: f64, film_rate: f64) -> (f64, bool) {
    node_pressure(
        port_coefficient(p, port_opening(p, y)),
        Drain::Laminar(film_conductance(p, film)),
        ps,
        0.0,
        p.a4() * film_rate,
        DP_REG,
        P_VACUUM,
    )
}

/// Port flow Q3 at pocket pressure `p3`.
pub fn port_flow(p: &GuideParams, ps: f64, y: f64, p3: f64) -> f64 {
    port_coefficient(p, port_opening(p, y)) * crate::hydraulics::signed_sqrt_reg(ps - p3, DP_REG)
}

/// Film force carrying the table: A4·κ·P3 (eq. (28)) times the measured loss
/// of load capacity with lift (eq. (30), Fig. 4): at fixed load the needed
/// pocket pressure is P30 + φ·(H − H0), so the effective κ falls as
/// κ·P30 / (P30 + φ·(H − H0)).
pub fn support_force(p: &GuideParams, film: f64, p3: f64) -> f64 {
    let lift = (p.p30 + p.phi * (film - p.h0)).max(0.05 * p.p30);
    p.a4() * p.kappa * p3 * p.p30 / lift
}

/// Table acceleration, eq. (31): m·ḧ = F_support − m·g − F_ext + contact.
pub fn table_acceleration(p: &GuideParams, film: f64, p3: f64, v: f64, f_ext: f64) -> f64 {
    let mut f = support_force(p, film, p3) - p.weight - f_ext;
    let c = 2.0 * (CONTACT_STIFFNESS * p.mass).sqrt();
    let pen = H_CONTACT - film;
    if pen > 0.0 {
        // touchdown: the pad rests on the guide
        f += (CONTACT_STIFFNESS * pen - c * v).max(0.0);
    }
    let lift = film - p.lift_stop;
    if lift > 0.0 {
        // lift-off: the retaining gib holds the table down
        f += (-CONTACT_STIFFNESS * lift - c * v).min(0.0);
    }
    f / p.mass
}
