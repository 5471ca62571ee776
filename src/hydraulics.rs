//! The shared laws of oil hydraulics, SI units.

/// Signed square root with a finite slope at zero:
/// `sgn(dp)·√|dp|` for |dp| ≫ `delta`, linear (slope 1/√delta) near zero.
/// Used for every turbulent (√Δp) orifice so reverse flow is continuous
/// and the solver's Jacobian stays finite at Δp = 0.
#[inline]
pub fn signed_sqrt_reg(dp: f64, delta: f64) -> f64 {
    dp / (dp * dp + delta * delta).sqrt().sqrt()
}

/// Derivative of [`signed_sqrt_reg`] with respect to `dp`.
#[inline]
pub fn signed_sqrt_reg_deriv(dp: f64, delta: f64) -> f64 {
    let r2 = dp * dp + delta * delta;
    let r = r2.sqrt();
    // d/dp [dp · r^(-1/2)] = r^(-1/2) - dp² r^(-5/2)/2
    1.0 / r.sqrt() - 0.5 * dp * dp / (r2 * r.sqrt())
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
            assert!((r - 1.0).abs() < 1e-4, "dp {dp}: ratio {r}");
            assert_eq!(signed_sqrt_reg(-dp, d), -signed_sqrt_reg(dp, d));
        }
        // finite slope 1/√δ at zero
        let s = signed_sqrt_reg(1e-3, d) / 1e-3;
        assert!((s - 1.0 / d.sqrt()).abs() / s < 1e-6);
    }

    #[test]
    fn regularised_sqrt_derivative_matches_finite_difference() {
        let d = 1e3;
        for dp in [-5e4, -10.0, 0.0, 300.0, 2e5] {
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
