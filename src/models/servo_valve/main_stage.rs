//! Main stage: a 4-way spool metering supply → A/B → tank with the √Δp law.

use super::params::{ValveParams, DP_REG};
use crate::autodiff::Real;
use crate::hydraulics::{orifice_flow, smooth_opening};

/// Flows of the main stage [m³/s].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PortFlows<T = f64> {
    /// Out of port A into the load.
    pub q_a: T,
    /// Out of port B into the load.
    pub q_b: T,
    /// Drawn from supply by the main stage.
    pub q_supply: T,
}

/// Metering-edge flows for spool `y`: P→A and B→T open for y > lap, P→B and A→T for y < −lap.
#[inline]
pub fn port_flows<T: Real>(p: &ValveParams, y: T, ps: T, pt: T, pa: T, pb: T) -> PortFlows<T> {
    let area_pos = smooth_opening(y - p.lap, p.clearance) * (p.cd * p.w);
    let area_neg = smooth_opening(-y - p.lap, p.clearance) * (p.cd * p.w);
    flows_through(p, area_pos, area_neg, ps, pt, pa, pb)
}

/// The flows through the metering areas (times C_d) of the edges opening
/// for y > lap (`area_pos`: P→A, B→T) and y < −lap (`area_neg`: P→B, A→T).
#[inline]
fn flows_through<T: Real>(
    p: &ValveParams,
    area_pos: T,
    area_neg: T,
    ps: T,
    pt: T,
    pa: T,
    pb: T,
) -> PortFlows<T> {
    let q_sa = orifice_flow(area_pos, ps - pa, p.rho, DP_REG);
    let q_at = orifice_flow(area_neg, pa - pt, p.rho, DP_REG);
    let q_sb = orifice_flow(area_neg, ps - pb, p.rho, DP_REG);
    let q_bt = orifice_flow(area_pos, pb - pt, p.rho, DP_REG);
    PortFlows {
        q_a: q_sa - q_at,
        q_b: q_sb - q_bt,
        q_supply: q_sa + q_sb,
    }
}

/// Points per dither period of the averaged flows (the flows have kinks at
/// the lap: the periodic trapezoid rule converges as 1/n² there).
pub const DITHER_POINTS: usize = 16;

/// The distinct |sin θ_k| at the averaging points θ_k = 2π (k + ½)/n, each
/// taken by 4 of the n points (twice with each sign: the points are
/// symmetric about π/2 and π): computed once, not n sines per evaluation.
fn dither_phases() -> &'static [f64; DITHER_POINTS / 4] {
    static PHASES: std::sync::OnceLock<[f64; DITHER_POINTS / 4]> = std::sync::OnceLock::new();
    PHASES.get_or_init(|| {
        let n = DITHER_POINTS as f64;
        std::array::from_fn(|k| (2.0 * std::f64::consts::PI * (k as f64 + 0.5) / n).sin())
    })
}

/// The flows averaged over one period of a spool dither of amplitude `a`
/// about `y` (the dither-averaged valve): ⟨Q(y + a·sin θ)⟩. The pressure
/// drops do not change over the period and each flow is linear in its
/// metering area, so this is the flow through the period's mean areas
/// (the same mean as averaging the flows, with 16 openings instead of 96
/// square roots).
pub fn dithered_port_flows<T: Real>(
    p: &ValveParams,
    y: T,
    a: f64,
    ps: T,
    pt: T,
    pa: T,
    pb: T,
) -> PortFlows<T> {
    let (mut pos, mut neg) = (T::cst(0.0), T::cst(0.0));
    for s in dither_phases() {
        // the points at +s and at −s (each twice): opening y + shift − lap
        // and −(y + shift) − lap
        let (up, down) = (y + a * s, y - a * s);
        pos = pos + smooth_opening(up - p.lap, p.clearance);
        pos = pos + smooth_opening(down - p.lap, p.clearance);
        neg = neg + smooth_opening(-up - p.lap, p.clearance);
        neg = neg + smooth_opening(-down - p.lap, p.clearance);
    }
    let k = p.cd * p.w / (DITHER_POINTS / 2) as f64;
    flows_through(p, pos * k, neg * k, ps, pt, pa, pb)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::servo_valve::VARIABLES;
    use crate::variables::Store;

    /// The flow through the mean areas at the distinct phases is the mean
    /// of the flows over the period's 16 points, wherever the spool and the
    /// load stand (past the lap, across it, far open).
    #[test]
    fn mean_area_flows_are_the_mean_flows() {
        let critical = ValveParams::from_store(&Store::new(VARIABLES));
        let lapped = ValveParams {
            lap: 5e-6,
            ..critical
        };
        let a = 3e-6;
        for (p, y) in [critical, lapped]
            .into_iter()
            .flat_map(|p| [-40e-6, -6e-6, -1e-6, 0.0, 2e-6, 5e-6, 40e-6].map(|y| (p, y)))
        {
            for (pa, pb) in [(0.0, 0.0), (2e6, 1e6), (6e6, 0.0), (-1e5, 7e6)] {
                let (ps, pt) = (7e6, 0.0);
                let m = dithered_port_flows(&p, y, a, ps, pt, pa, pb);
                let n = DITHER_POINTS as f64;
                let (mut qa, mut qb, mut qs) = (0.0, 0.0, 0.0);
                for k in 0..DITHER_POINTS {
                    let theta = 2.0 * std::f64::consts::PI * (k as f64 + 0.5) / n;
                    let q = port_flows(&p, y + a * theta.sin(), ps, pt, pa, pb);
                    (qa, qb, qs) = (qa + q.q_a / n, qb + q.q_b / n, qs + q.q_supply / n);
                }
                let scale = qs.abs().max(1e-9);
                for (got, want) in [(m.q_a, qa), (m.q_b, qb), (m.q_supply, qs)] {
                    assert!(
                        (got - want).abs() <= 1e-12 * scale,
                        "y = {y:e}, pA = {pa:e}, pB = {pb:e}: {got:e} vs {want:e}"
                    );
                }
            }
        }
    }
}
