//! Output stage: the spool's rectangular ports (20), the pocketed pad's
//! viscous film (21), film continuity with the squeeze term (23)/(25), and the
//! table (31) with the measured lift effect (30).

use super::params::GuideParams;
use super::variables::{H_CONTACT, P_VACUUM};
use crate::autodiff::Real;
use crate::hydraulics::{node_pressure_in, smooth_opening, Drain};

/// Regularisation band of the √Δp law of the ports [Pa].
pub const DP_REG: f64 = 100.0;
/// Contact stiffness of the pad on the guide at touchdown [N/m].
pub const CONTACT_STIFFNESS: f64 = 1e10;

/// Port coefficient: Q3 = 2·α3·a·Y·√(2(Ps − P3)/ρ), eq. (20), per unit opening
/// (the paper prints P2 − P3 under the root but computes with Ps − P3).
pub fn port_coefficient<T: Real>(p: &GuideParams, opening: T) -> T {
    opening * (2.0 * p.alpha3 * p.a) * (2.0 / p.rho).sqrt()
}

/// Port opening Y0 + y, closed (a tiny leak) when the spool covers the port.
pub fn port_opening<T: Real>(p: &GuideParams, y: T) -> T {
    smooth_opening(y + p.y0, 0.05e-6)
}

/// Film conductance: Q4 = π·H³·P3 / (6η·ln(R40/R4i)), eq. (21).
pub fn film_conductance<T: Real>(p: &GuideParams, film: T) -> T {
    crate::hydraulics::radial_slit_conductance(film.max_c(0.0), p.eta, p.r40, p.r4i)
}

pub fn film_flow<T: Real>(p: &GuideParams, film: T, p3: T) -> T {
    film_conductance(p, film) * p3
}

/// Incompressible pocket pressure: Q3(P3) − Q4(P3) = A4·Ḣ, eqs. (23), (25).
pub fn pocket_pressure<T: Real>(p: &GuideParams, ps: T, y: T, film: T, film_rate: T) -> (T, bool) {
    node_pressure_in(
        port_coefficient(p, port_opening(p, y)),
        Drain::Laminar(film_conductance(p, film)),
        ps,
        T::cst(0.0),
        film_rate * p.a4(),
        DP_REG,
        P_VACUUM,
    )
}

/// Port flow Q3 at pocket pressure `p3`.
pub fn port_flow<T: Real>(p: &GuideParams, ps: T, y: T, p3: T) -> T {
    port_coefficient(p, port_opening(p, y)) * crate::hydraulics::signed_sqrt_reg(ps - p3, DP_REG)
}

/// Film force carrying the table: A4·κ·P3 (eq. (28)) times the measured loss
/// of load capacity with lift (eq. (30), Fig. 4): at fixed load the needed
/// pocket pressure is P30 + φ·(H − H0), so the effective κ falls as
/// κ·P30 / (P30 + φ·(H − H0)).
pub fn support_force<T: Real>(p: &GuideParams, film: T, p3: T) -> T {
    let lift = ((film - p.h0) * p.phi + p.p30).max_c(0.05 * p.p30);
    p3 * (p.a4() * p.kappa) * p.p30 / lift
}

/// Table acceleration, eq. (31): m·ḧ = F_support − m·g − F_ext + contact.
pub fn table_acceleration<T: Real>(p: &GuideParams, film: T, p3: T, v: T, f_ext: T) -> T {
    let mut f = support_force(p, film, p3) - p.weight - f_ext;
    let c = 2.0 * (CONTACT_STIFFNESS * p.mass).sqrt();
    let pen = T::cst(H_CONTACT) - film;
    if pen.re() > 0.0 {
        // touchdown: the pad rests on the guide
        f = f + (pen * CONTACT_STIFFNESS - v * c).max_c(0.0);
    }
    let lift = film - p.lift_stop;
    if lift.re() > 0.0 {
        // lift-off: the retaining gib holds the table down
        f = f + (lift * (-CONTACT_STIFFNESS) - v * c).min_c(0.0);
    }
    f / p.mass
}
