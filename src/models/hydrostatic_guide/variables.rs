//! The HydrostaticGuide variable table (Takeshita, Katsuki & Komori, 1964).
//! Start values are Table 1 of the paper converted to SI once, here.

use crate::units::{CM, KGF, KGF_PER_CM2, P_ATM, UM};
use crate::variable_table;
use crate::variables::{Causality::*, Start, Variability::*};

/// kgf/cm²/cm (φ of Fig. 4) in Pa/m.
const KGF_CM2_PER_CM: f64 = KGF_PER_CM2 / CM;
/// kgf·s/cm² (η) in Pa·s.
const KGF_S_PER_CM2: f64 = KGF_PER_CM2;
/// kgf/cm³ (γ) in N/m³.
const KGF_PER_CM3: f64 = KGF / (CM * CM * CM);

const ALL_IN: &[&str] = &["z_ref", "w_guide", "F_ext", "x_cam", "p_S"];
const GAP_IN: &[&str] = &["z_ref", "x_cam"];
const FILM_IN: &[&str] = &["w_guide"];

variable_table! {
    /// Value references of the HydrostaticGuide.
    G, VARIABLES;
    // ---- inputs
    z_ref { name: "z_ref", causality: Input, variability: Continuous, start: Start::Real(0.0), unit: "m", display_unit: "um",
        min: Some(-1e-3), max: Some(1e-3),
        description: "Height of the standard straight surface (the closed-loop reference)", entity: "/guide/reference/z" },
    w_guide { name: "w_guide", causality: Input, variability: Continuous, start: Start::Real(0.0), unit: "m", display_unit: "um",
        min: Some(-1e-3), max: Some(1e-3),
        description: "Guide-surface height (waviness) under the pad: raises the guide, thins the film", entity: "/guide/guide/w" },
    F_ext { name: "F_ext", causality: Input, variability: Continuous, start: Start::Real(0.0), unit: "N", display_unit: "kgf",
        min: Some(-1e4), max: Some(1e5),
        description: "External downward load on the table (added to its weight)", entity: "/guide/table/F_ext" },
    x_cam { name: "x_cam", causality: Input, variability: Continuous, start: Start::Real(0.0), unit: "m", display_unit: "um",
        min: Some(-1e-3), max: Some(1e-3),
        description: "Open loop: flapper moved toward the nozzle by x (gap X = X0 - x), the paper's cam experiment (Fig. 5)", entity: "/guide/detector/x_cam" },
    p_S { name: "p_S", causality: Input, variability: Continuous, start: Start::Real(5.30 * KGF_PER_CM2), unit: "Pa", display_unit: "kgf/cm2",
        min: Some(0.0), max: Some(100.0 * KGF_PER_CM2),
        description: "Supply pressure Ps (gauge)", entity: "/guide/supply/p_S" },
    // ---- options
    closed_loop { name: "closed_loop", causality: Parameter, variability: Fixed, start: Start::Bool(true),
        description: "true: the nozzle senses the table against the standard straight surface (unity feedback, Fig. 2); false: the gap is driven by x_cam", entity: "/guide/options/closed_loop" },
    extrapolate_w_guide { name: "extrapolate_w_guide", causality: Parameter, variability: Fixed, start: Start::Bool(true),
        description: "When the host gives no input derivative (fmi2SetRealInputDerivatives), ramp w_guide over a step with the slope of its last two values, so the squeeze film sees the guide's motion; false = hold it", entity: "/guide/options/extrapolate_w_guide" },
    compressible { name: "compressible", causality: Parameter, variability: Fixed, start: Start::Bool(false),
        description: "Oil compressibility in the pocket and both spool chambers (false = the paper's assumption vi)", entity: "/guide/options/compressible" },
    rerun_recording { name: "rerun_recording", causality: Parameter, variability: Fixed, start: Start::Str(""),
        description: "Rerun recording of this instance: empty = off (or the HYDROSERVO_RERUN environment variable), a path ending in .rrd = write that file, rerun+http://host:port/proxy = stream to a running viewer", entity: "/guide/options/rerun_recording" },
    rel_tol { name: "rel_tol", causality: Parameter, variability: Fixed, start: Start::Real(1e-6), unit: "", min: Some(1e-12), max: Some(1e-1), positive: true,
        description: "Relative tolerance of the internal Rosenbrock (RODAS4) integrator", entity: "/guide/options/rel_tol" },
    // ---- Table 1
    gamma { name: "gamma", causality: Parameter, variability: Fixed, start: Start::Real(9.10e-4 * KGF_PER_CM3), unit: "N/m3", positive: true,
        description: "Specific weight of the oil (Table 1: 9.10e-4 kgf/cm3); rho = gamma/g", entity: "/guide/oil/gamma" },
    g_paper { name: "g_paper", causality: Parameter, variability: Fixed, start: Start::Real(9.80), unit: "m/s2", positive: true,
        description: "Gravity used for rho = gamma/g and the table mass m = mg/g (Table 1: 980 cm/s2)", entity: "/guide/oil/g" },
    eta { name: "eta", causality: Parameter, variability: Fixed, start: Start::Real(1.40e-7 * KGF_S_PER_CM2), unit: "Pa.s", positive: true,
        description: "Oil viscosity (Table 1: 1.40e-7 kgf.s/cm2)", entity: "/guide/oil/eta" },
    d1 { name: "d1", causality: Parameter, variability: Fixed, start: Start::Real(1.00e-1 * CM), unit: "m", display_unit: "mm", positive: true,
        description: "Fixed orifice 1 diameter, eq. (1)", entity: "/guide/detector/d1" },
    alpha_1 { name: "alpha_1", causality: Parameter, variability: Fixed, start: Start::Real(1.00), unit: "", positive: true, max: Some(1.5),
        description: "Flow coefficient of orifices 1 and 1' (Table 1: alpha1 = alpha2 = 1.00)", entity: "/guide/detector/alpha_1" },
    R20 { name: "R20", causality: Parameter, variability: Fixed, start: Start::Real(4.00e-1 * CM), unit: "m", display_unit: "mm", positive: true,
        description: "Outer radius of the nozzle land, eq. (2)", entity: "/guide/detector/R20" },
    R2i { name: "R2i", causality: Parameter, variability: Fixed, start: Start::Real(1.50e-1 * CM), unit: "m", display_unit: "mm", positive: true,
        description: "Inner radius of the nozzle land (d2/2), eq. (2)", entity: "/guide/detector/R2i" },
    X0 { name: "X0", causality: Parameter, variability: Fixed, start: Start::Real(9.00e-3 * CM), unit: "m", display_unit: "um", positive: true,
        description: "Nozzle-flapper gap at the operating point", entity: "/guide/detector/X0" },
    d1_prime { name: "d1_prime", causality: Parameter, variability: Fixed, start: Start::Real(7.00e-2 * CM), unit: "m", display_unit: "mm", positive: true,
        description: "Fixed orifice 1' diameter (opposite spool face), eq. (8)", entity: "/guide/detector/d1_prime" },
    d2_prime { name: "d2_prime", causality: Parameter, variability: Fixed, start: Start::Real(1.45e-1 * CM), unit: "m", display_unit: "mm", positive: true,
        description: "Fixed restrictor 2' diameter (orifice of width pi*d2'), eq. (9)", entity: "/guide/detector/d2_prime" },
    X_prime { name: "X_prime", causality: Parameter, variability: Fixed, start: Start::Real(9.2e-3 * CM), unit: "m", display_unit: "um", positive: true,
        description: "Gap of restrictor 2' (printed and used by the paper: 9.2e-3 cm; the balance at P20' = 3.38 would give 6.4e-3 cm)", entity: "/guide/detector/X_prime" },
    alpha_2 { name: "alpha_2", causality: Parameter, variability: Fixed, start: Start::Real(1.00), unit: "", positive: true, max: Some(1.5),
        description: "Flow coefficient of restrictor 2'", entity: "/guide/detector/alpha_2" },
    A1 { name: "A1", causality: Parameter, variability: Fixed, start: Start::Real(2.65 * CM * CM), unit: "m2", display_unit: "cm2", positive: true,
        description: "Spool face area (measured, Table 1), eqs. (10), (11)", entity: "/guide/spool/A1" },
    k_spring { name: "k_spring", causality: Parameter, variability: Fixed, start: Start::Real(1.11e1 * KGF / CM), unit: "N/m", display_unit: "kgf/cm", positive: true,
        description: "Stiffness k of each of the two centring springs, eq. (11)", entity: "/guide/spool/k" },
    m_spool { name: "m_spool", causality: Parameter, variability: Fixed, start: Start::Real(0.02), unit: "kg", display_unit: "g", positive: true,
        description: "Spool mass ms, eq. (11) (the paper neglects it, assumption i; 20 g keeps it far above the loop band)", entity: "/guide/spool/m" },
    spool_leakage { name: "spool_leakage", causality: Parameter, variability: Fixed, start: Start::Real(0.0), unit: "m3/(s.Pa)", min: Some(0.0),
        description: "Laminar leakage conductance between the two spool chambers (0 = the paper's assumption iii)", entity: "/guide/spool/leakage" },
    spool_stop { name: "spool_stop", causality: Parameter, variability: Fixed, start: Start::Real(1.0e-3), unit: "m", display_unit: "mm", positive: true,
        description: "Spool end stops at +-spool_stop from the operating point", entity: "/guide/spool/stop" },
    a_port { name: "a_port", causality: Parameter, variability: Fixed, start: Start::Real(6.00e-1 * CM), unit: "m", display_unit: "mm", positive: true,
        description: "Width a of each of the two rectangular ports, eq. (20)", entity: "/guide/port/a" },
    Y0 { name: "Y0", causality: Parameter, variability: Fixed, start: Start::Real(1.20e-2 * CM), unit: "m", display_unit: "um", positive: true,
        description: "Port opening at the operating point", entity: "/guide/port/Y0" },
    R40 { name: "R40", causality: Parameter, variability: Fixed, start: Start::Real(5.00 * CM), unit: "m", display_unit: "mm", positive: true,
        description: "Outer radius of the pad, eq. (21)", entity: "/guide/pad/R40" },
    R4i { name: "R4i", causality: Parameter, variability: Fixed, start: Start::Real(1.50 * CM), unit: "m", display_unit: "mm", positive: true,
        description: "Pocket radius of the pad, eq. (21)", entity: "/guide/pad/R4i" },
    H0 { name: "H0", causality: Parameter, variability: Fixed, start: Start::Real(1.00e-2 * CM), unit: "m", display_unit: "um", positive: true,
        description: "Film thickness (lift) at the operating point", entity: "/guide/pad/H0" },
    P30 { name: "P30", causality: Parameter, variability: Fixed, start: Start::Real(2.22 * KGF_PER_CM2), unit: "Pa", display_unit: "kgf/cm2", positive: true,
        description: "Measured pocket pressure at the operating point (load capacity (29) would give 1.45 kgf/cm2)", entity: "/guide/pad/P30" },
    weight_mg { name: "weight_mg", causality: Parameter, variability: Fixed, start: Start::Real(4.31e1 * KGF), unit: "N", display_unit: "kgf", positive: true,
        description: "Table weight mg (Table 1: 43.1 kgf)", entity: "/guide/table/weight" },
    phi_lift { name: "phi_lift", causality: Parameter, variability: Fixed, start: Start::Real(3.60e1 * KGF_CM2_PER_CM), unit: "Pa/m", min: Some(0.0),
        description: "Rise of the pocket pressure needed to carry the load per unit lift, eq. (30), Fig. 4 (36 kgf/cm2/cm)", entity: "/guide/pad/phi" },
    lift_stop { name: "lift_stop", causality: Parameter, variability: Fixed, start: Start::Real(0.5e-3), unit: "m", display_unit: "um", positive: true,
        description: "Film thickness at which the table's retaining gib stops it lifting further (lift-off limit)", entity: "/guide/table/lift_stop" },
    bulk_modulus { name: "bulk_modulus", causality: Parameter, variability: Fixed, start: Start::Real(1.4e9), unit: "Pa", display_unit: "bar", positive: true,
        description: "Oil bulk modulus (compressible = true)", entity: "/guide/oil/bulk_modulus" },
    V_pocket { name: "V_pocket", causality: Parameter, variability: Fixed, start: Start::Real(20e-6), unit: "m3", display_unit: "cm3", positive: true,
        description: "Oil volume of the pocket and its supply line (compressible = true)", entity: "/guide/pad/V_pocket" },
    V_spool { name: "V_spool", causality: Parameter, variability: Fixed, start: Start::Real(5e-6), unit: "m3", display_unit: "cm3", positive: true,
        description: "Oil volume of each spool-face chamber (compressible = true)", entity: "/guide/spool/V_chamber" },
    // ---- calibrated at initialisation
    P20 { name: "P20", causality: CalculatedParameter, variability: Fixed, unit: "Pa", display_unit: "kgf/cm2",
        description: "Left spool-face pressure at the operating point, from the balance Q1 = Q2 at X0 (the paper prints 3.38 kgf/cm2)", entity: "/guide/calibration/P20" },
    P20_prime { name: "P20_prime", causality: CalculatedParameter, variability: Fixed, unit: "Pa", display_unit: "kgf/cm2",
        description: "Right spool-face pressure at the operating point, from the balance Q1' = Q2'", entity: "/guide/calibration/P20_prime" },
    spool_preload { name: "spool_preload", causality: CalculatedParameter, variability: Fixed, unit: "N", display_unit: "kgf",
        description: "Spring preload A1*(P20 - P20') that centres the spool at the port opening Y0", entity: "/guide/calibration/preload" },
    alpha_3 { name: "alpha_3", causality: CalculatedParameter, variability: Fixed, unit: "",
        description: "Port flow coefficient making Q3(Y0, P30) = Q4(H0, P30) (the paper prints 0.184)", entity: "/guide/calibration/alpha_3" },
    kappa { name: "kappa", causality: CalculatedParameter, variability: Fixed, unit: "",
        description: "Mean-to-pocket pressure ratio Pm/P30 = mg/(A4*P30), eq. (28) (the paper prints 0.250)", entity: "/guide/calibration/kappa" },
    // ---- outputs
    h_table { name: "h_table", causality: Output, unit: "m", display_unit: "um",
        description: "Table height change from the operating point", entity: "/guide/table/h" },
    v_table { name: "v_table", causality: Output, unit: "m/s", display_unit: "mm/s",
        description: "Table vertical velocity", entity: "/guide/table/v" },
    H_film { name: "H_film", causality: Output, unit: "m", display_unit: "um",
        description: "Oil-film thickness under the pad H = H0 + h - w_guide", entity: "/guide/film/H", depends_on: FILM_IN },
    x_gap { name: "x_gap", causality: Output, unit: "m", display_unit: "um",
        description: "Nozzle-flapper gap X", entity: "/guide/detector/X", depends_on: GAP_IN },
    y_spool { name: "y_spool", causality: Output, unit: "m", display_unit: "um",
        description: "Spool displacement from the operating point (port opening Y0 + y)", entity: "/guide/spool/y" },
    P_2 { name: "P_2", causality: Output, unit: "Pa", display_unit: "kgf/cm2",
        description: "Nozzle-side spool face pressure P2, eqs. (1), (2)", entity: "/guide/detector/P2", depends_on: ALL_IN },
    P_2b { name: "P_2b", causality: Output, unit: "Pa", display_unit: "kgf/cm2",
        description: "Opposite spool face pressure P2', eqs. (8), (9)", entity: "/guide/detector/P2b", depends_on: ALL_IN },
    P_pocket { name: "P_pocket", causality: Output, unit: "Pa", display_unit: "kgf/cm2",
        description: "Pocket pressure P3, eqs. (20), (21), (23)", entity: "/guide/pocket/P", depends_on: ALL_IN },
    Q_supply { name: "Q_supply", causality: Output, unit: "m3/s", display_unit: "L/min",
        description: "Total supply flow (detector orifices 1, 1' and the ports)", entity: "/guide/supply/Q", depends_on: ALL_IN },
    Q_port { name: "Q_port", causality: Output, unit: "m3/s", display_unit: "L/min",
        description: "Flow through the spool ports into the pocket Q3, eq. (20)", entity: "/guide/port/Q3", depends_on: ALL_IN },
    Q_film { name: "Q_film", causality: Output, unit: "m3/s", display_unit: "L/min",
        description: "Flow out through the film Q4, eq. (21)", entity: "/guide/film/Q4", depends_on: ALL_IN },
    F_support { name: "F_support", causality: Output, unit: "N", display_unit: "kgf",
        description: "Film force carrying the table A4*kappa*P3 (with the lift correction of Fig. 4)", entity: "/guide/film/F", depends_on: ALL_IN },
    straightness_error { name: "straightness_error", causality: Output, unit: "m", display_unit: "um",
        description: "Table height minus the standard straight surface (h - z_ref)", entity: "/guide/table/straightness_error", depends_on: &["z_ref"] },
}

/// The pressure floor: absolute vacuum (gauge).
pub const P_VACUUM: f64 = -P_ATM;
/// Contact roughness of the film [m]: the pad touches the guide below this.
pub const H_CONTACT: f64 = 1.0 * UM;
