//! The test conditions the static and dynamic valve tests share: the
//! rated current and pressure drop, the dither, the port pressures, and the
//! mean of an output at constant inputs.

use crate::host::{Instance, Param};

pub use crate::units::{BAR, KGF_CM2, L_MIN, MA};
/// rated current (the paper's full scale, section 4)
pub const I_RATED: f64 = 20.0 * MA;
/// ISO 10770-1 rated valve pressure drop
pub const DP_RATED: f64 = 70.0 * BAR;
/// the paper's dither (section 5)
pub const DITHER: f64 = 3.0 * MA;

/// The valve's port pressures for supply `ps`, tank 0 and load pressure
/// `pl` = p_A − p_B (symmetric: p_A + p_B = p_S).
pub fn ports(ps: f64, pl: f64) -> Vec<(&'static str, Param)> {
    vec![
        ("p_S", Param::Real(ps)),
        ("p_T", Param::Real(0.0)),
        ("p_A", Param::Real(0.5 * (ps + pl))),
        ("p_B", Param::Real(0.5 * (ps - pl))),
    ]
}

pub fn dither(on: bool) -> (&'static str, Param) {
    (
        "dither_amplitude",
        Param::Real(if on { DITHER } else { 0.0 }),
    )
}

/// Mean of `what` over `n` steps of `h` at constant inputs.
pub fn hold_mean(inst: &mut Instance, what: &str, n: usize, h: f64) -> Result<f64, String> {
    let mut s = 0.0;
    for _ in 0..n {
        inst.step(h)?;
        s += inst.get(what)?;
    }
    Ok(s / n as f64)
}
