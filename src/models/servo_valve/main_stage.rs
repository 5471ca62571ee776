//! Main stage: a 4-way spool metering supply → A/B → tank with the √Δp law.

use super::params::{ValveParams, DP_REG};
use crate::hydraulics::{orifice_flow, smooth_opening};

/// Flows of the main stage [m³/s].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PortFlows {
    /// Out of port A into the load.
    pub q_a: f64,
    /// Out of port B into the load.
    pub q_b: f64,
    /// Drawn from supply by the main stage.
    pub q_supply: f64,
}

/// Metering-edge flows for spool `y`: P→A and B→T open for y > lap, P→B and A→T for y < −lap.
#[inline]
pub fn port_flows(p: &ValveParams, y: f64, ps: f64, pt: f64, pa: f64, pb: f64) -> PortFlows {
    let area_pos = p.cd * p.w * smooth_opening(y - p.lap, p.clearance);
    let area_neg = p.cd * p.w * smooth_opening(-y - p.lap, p.clearance);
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
