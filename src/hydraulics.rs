//! The shared laws of oil hydraulics, SI units.

/// Signed square root with a finite slope at zero: exactly `sgn(dp)·√|dp|`
/// for |dp| ≥ `delta`, and the odd cubic √δ·(5z − z³)/4 (z = dp/δ) inside,
/// which matches value and slope at |dp| = δ (C¹) and has the finite slope
/// 5/(4√δ) at zero. Used for every turbulent (√Δp) orifice so reverse flow is
/// continuous and the solver's Jacobian stays finite at Δp = 0, while the law
/// is the paper's exact √Δp in every normal operating condition.
#[inline]
pub fn signed_sqrt_reg(dp: f64, delta: f64) -> f64 {
    let a = dp.abs();
    if a >= delta {
        dp.signum() * a.sqrt()
    } else {
        let z = dp / delta;
        delta.sqrt() * (5.0 * z - z * z * z) * 0.25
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
pub fn orifice_flow(cd_area: f64, dp: f64, rho: f64, delta: f64) -> f64 {
    cd_area * (2.0 / rho).sqrt() * signed_sqrt_reg(dp, delta)
}

/// Smooth positive part: ½(u + √(u² + c²)); → max(u, 0) for |u| ≫ c, c/2 at u = 0.
/// Models a metering edge whose radial clearance `c` leaves a leakage path when closed.
#[inline]
pub fn smooth_opening(u: f64, c: f64) -> f64 {
    0.5 * (u + (u * u + c * c).sqrt())
}

/// Viscous radial flow between parallel discs (annular land, outer radius
/// `r_out`, inner `r_in`, gap `h`, viscosity `eta`): Q = π h³ Δp / (6 η ln(r_out/r_in)).
#[inline]
pub fn radial_slit_flow(h: f64, dp: f64, eta: f64, r_out: f64, r_in: f64) -> f64 {
    std::f64::consts::PI * h * h * h * dp / (6.0 * eta * (r_out / r_in).ln())
}

/// Pressure build-up in a chamber: dp/dt = β/V · (net inflow).
#[inline]
pub fn chamber_pressure_rate(bulk_modulus: f64, volume: f64, net_inflow: f64) -> f64 {
    bulk_modulus / volume * net_inflow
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
        let q1 = radial_slit_flow(50e-6, 1e5, 0.014, 4e-3, 1.5e-3);
        let q2 = radial_slit_flow(100e-6, 1e5, 0.014, 4e-3, 1.5e-3);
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
