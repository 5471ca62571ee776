//! ServoValve parameters, read once from the variable store (SI throughout).

use super::variables::V;
use crate::model::{ModelError, ParameterConflict, Relation};
use crate::variables::Store;
use serde::{Deserialize, Serialize};

/// The values of the `dither_model` option.
pub const DITHER_MODELS: &[&str] = &["resolved", "averaged"];

/// Physical parameters of the valve (fixed after initialisation).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ValveParams {
    pub compressible: bool,
    /// `dither_model = "averaged"` (checked at initialisation).
    pub dither_averaged: bool,
    pub rel_tol: f64,
    // torque motor
    pub phi_m: f64,
    pub xg0: f64,
    pub s_pole: f64,
    pub turns: f64,
    pub lg: f64,
    pub lf: f64,
    pub j: f64,
    pub bf: f64,
    pub kp: f64,
    pub i_coercive: f64,
    pub tau_eddy: f64,
    // pilot
    pub rho: f64,
    pub d1: f64,
    pub x0: f64,
    pub alpha1: f64,
    pub d0: f64,
    pub alpha0: f64,
    /// sin θ of the control orifice's cone angle θ (`cone_theta`): what eq. (26) uses.
    pub sin_theta: f64,
    pub y0: f64,
    pub a_face: f64,
    pub m: f64,
    pub b: f64,
    pub lock_friction: f64,
    pub kinetic_ratio: f64,
    pub v_stribeck: f64,
    pub y_stop: f64,
    pub beta: f64,
    pub v_chamber: f64,
    // main stage
    pub w: f64,
    pub lap: f64,
    pub clearance: f64,
    pub cd: f64,
}

/// Regularisation width of the √Δp laws [Pa] (0.01 kgf/cm²).
pub const DP_REG: f64 = 1.0e3;
/// Contact stiffness of the spool end stops and the nozzle faces [N/m].
pub const STOP_STIFFNESS: f64 = 2.0e8;

impl ValveParams {
    pub fn from_store(s: &Store) -> Self {
        let r = |v: V| s.real(v as u32);
        ValveParams {
            compressible: s.boolean(V::compressible as u32),
            dither_averaged: s.string(V::dither_model as u32) == "averaged",
            rel_tol: r(V::rel_tol),
            phi_m: r(V::phi_m),
            xg0: r(V::gap_Xg),
            s_pole: r(V::pole_area_S),
            turns: r(V::coil_turns_n),
            lg: r(V::arm_lg),
            lf: r(V::arm_lf),
            j: r(V::inertia_J),
            bf: r(V::damping_bf),
            kp: r(V::pin_stiffness_kP),
            i_coercive: r(V::i_coercive),
            tau_eddy: r(V::tau_eddy),
            rho: r(V::rho),
            d1: r(V::nozzle_d1),
            x0: r(V::nozzle_gap_X),
            alpha1: r(V::alpha_1),
            d0: r(V::orifice_d0),
            alpha0: r(V::alpha_0),
            sin_theta: r(V::cone_theta).sin(),
            y0: r(V::stroke_Y),
            a_face: r(V::face_area_A),
            m: r(V::spool_mass_m),
            b: r(V::spool_damping_b),
            lock_friction: r(V::lock_friction),
            kinetic_ratio: r(V::kinetic_ratio),
            v_stribeck: r(V::v_stribeck),
            y_stop: r(V::spool_stop),
            beta: r(V::bulk_modulus),
            v_chamber: r(V::chamber_volume),
            w: r(V::port_width_w),
            lap: r(V::lap),
            clearance: r(V::radial_clearance),
            cd: r(V::Cd_main),
        }
    }

    /// Cross-parameter consistency (checked at initialisation).
    pub fn validate(&self, s: &Store) -> Result<(), ModelError> {
        let model = s.string(V::dither_model as u32);
        if !DITHER_MODELS.contains(&model) {
            return Err(ModelError::UnknownChoice {
                variable: "dither_model",
                value: model.to_string(),
                allowed: DITHER_MODELS,
            });
        }
        if self.y_stop >= self.y0 {
            return Err(ParameterConflict {
                variable: "spool_stop",
                value: self.y_stop,
                unit: "m",
                relation: Relation::Below,
                against: "stroke_Y",
                bound: self.y0,
                label: "stroke_Y = ",
                note: " (the control orifice would close)",
            }
            .into());
        }
        if self.kp * self.xg0 <= 2.0 * self.k_phi() * self.phi_m.powi(2) * self.lg.powi(2) {
            return Err(ModelError::TorqueMotorUnstable {
                pin_stiffness: self.kp * self.xg0,
                magnetic_spring: 2.0 * self.k_phi() * self.phi_m.powi(2) * self.lg.powi(2),
            });
        }
        let derived = [
            self.k_phi(),
            self.magnetic_spring(),
            self.k_nozzle(),
            self.k_control(),
        ];
        if derived.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::NonFiniteCoefficients);
        }
        Ok(())
    }

    /// kφ of eq. (12) in SI: F = φ²/(2 μ0 S).
    pub fn k_phi(&self) -> f64 {
        1.0 / (2.0 * crate::units::MU0 * self.s_pole)
    }

    /// Magnetic negative spring about the pin [N·m/rad]: 2 kφ φm² lg² / Xg (eq. 24).
    pub fn magnetic_spring(&self) -> f64 {
        2.0 * self.k_phi() * self.phi_m.powi(2) * self.lg.powi(2) / self.xg0
    }

    /// Net torsional stiffness kP − magnetic spring.
    pub fn net_stiffness(&self) -> f64 {
        self.kp - self.magnetic_spring()
    }

    /// Nozzle coefficient α1·π·d1 (area per unit gap).
    pub fn k_nozzle(&self) -> f64 {
        self.alpha1 * std::f64::consts::PI * self.d1
    }

    /// Control-orifice coefficient α0·π·d0·sinθ (area per unit opening), eq. (26).
    pub fn k_control(&self) -> f64 {
        self.alpha0 * std::f64::consts::PI * self.d0 * self.sin_theta
    }
}
