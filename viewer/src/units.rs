//! The paper and data-sheet units the viewer converts to and from SI, once.

/// 1 kgf in N (standard gravity).
pub const KGF: f64 = 9.80665;
/// 1 kgf/cm² in Pa.
pub const KGF_CM2: f64 = 98_066.5;
/// 1 bar in Pa.
pub const BAR: f64 = 1e5;
/// 1 mA in A.
pub const MA: f64 = 1e-3;
/// 1 L/min in m³/s.
pub const L_MIN: f64 = 1.0 / 60_000.0;
