//! HydrostaticGuide parameters (Table 1 in SI); the operating-point
//! calibration of the free quantities is `calibration.rs`.

use super::variables::G;
use crate::variables::Store;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Parameters after calibration (fixed for a run).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GuideParams {
    pub closed_loop: bool,
    pub extrapolate_w: bool,
    /// Built-in waviness along the guide: (amplitude, wavelength) pairs [m].
    pub waviness: [(f64, f64); 2],
    pub lift_stop: f64,
    pub compressible: bool,
    /// The spool without inertia (assumption i): its velocity balances eq. (11).
    pub massless_spool: bool,
    pub rel_tol: f64,
    pub rho: f64,
    pub eta: f64,
    pub g: f64,
    pub d1: f64,
    pub alpha1: f64,
    pub r20: f64,
    pub r2i: f64,
    pub x0: f64,
    pub d1p: f64,
    pub d2p: f64,
    pub xp: f64,
    pub alpha2: f64,
    pub a1: f64,
    pub k: f64,
    pub ms: f64,
    pub leakage: f64,
    pub y_stop: f64,
    pub a: f64,
    pub y0: f64,
    pub r40: f64,
    pub r4i: f64,
    pub h0: f64,
    pub p30: f64,
    pub weight: f64,
    pub mass: f64,
    pub phi: f64,
    pub beta: f64,
    pub v_pocket: f64,
    pub v_spool: f64,
    /// Supply pressure the calibration was made at.
    pub ps_cal: f64,
    // calibrated
    pub p20: f64,
    pub p20p: f64,
    pub preload: f64,
    pub alpha3: f64,
    pub kappa: f64,
}

impl GuideParams {
    /// The built-in waviness profile and its slope at position `x`.
    pub fn waviness_at<T: crate::autodiff::Real>(&self, x: T) -> (T, T) {
        // (components with a = 0 add exactly nothing: skipped)
        self.waviness.iter().filter(|(a, _)| *a != 0.0).fold(
            (T::cst(0.0), T::cst(0.0)),
            |(w, dw), &(a, l)| {
                let k = 2.0 * PI / l;
                (w + (x * k).sin() * a, dw + (x * k).cos() * (a * k))
            },
        )
    }

    /// Table 1 from the store, the calibrated quantities still 0
    /// (`calibration.rs` fills them: `GuideParams::from_store`).
    pub(super) fn uncalibrated(s: &Store) -> Self {
        let r = |v: G| s.real(v as u32);
        let g = r(G::g_paper);
        GuideParams {
            closed_loop: s.boolean(G::closed_loop as u32),
            extrapolate_w: s.boolean(G::extrapolate_w_guide as u32),
            waviness: [
                (r(G::waviness_amplitude), r(G::waviness_wavelength)),
                (r(G::waviness_amplitude_2), r(G::waviness_wavelength_2)),
            ],
            lift_stop: r(G::lift_stop),
            compressible: s.boolean(G::compressible as u32),
            massless_spool: s.boolean(G::massless_spool as u32),
            rel_tol: r(G::rel_tol),
            rho: r(G::gamma) / g,
            eta: r(G::eta),
            g,
            d1: r(G::d1),
            alpha1: r(G::alpha_1),
            r20: r(G::R20),
            r2i: r(G::R2i),
            x0: r(G::X0),
            d1p: r(G::d1_prime),
            d2p: r(G::d2_prime),
            xp: r(G::X_prime),
            alpha2: r(G::alpha_2),
            a1: r(G::A1),
            k: r(G::k_spring),
            ms: r(G::m_spool),
            leakage: r(G::spool_leakage),
            y_stop: r(G::spool_stop),
            a: r(G::a_port),
            y0: r(G::Y0),
            r40: r(G::R40),
            r4i: r(G::R4i),
            h0: r(G::H0),
            p30: r(G::P30),
            weight: r(G::weight_mg),
            mass: r(G::weight_mg) / g,
            phi: r(G::phi_lift),
            beta: r(G::bulk_modulus),
            v_pocket: r(G::V_pocket),
            v_spool: r(G::V_spool),
            ps_cal: r(G::p_S),
            p20: 0.0,
            p20p: 0.0,
            preload: 0.0,
            alpha3: 0.0,
            kappa: 0.0,
        }
    }

    /// Pocket pad area A4 = π R40² (eq. (25)).
    pub fn a4(&self) -> f64 {
        PI * self.r40 * self.r40
    }
}
