//! The FeedAxis variable table: the single source of value references,
//! modelDescription.xml, documentation and log entity paths.
//!
//! Start values are SI; why each was chosen is in `docs/feed_axis.md`.
//!
//! `K_v` [1/s] and `K_q` [m/(s·A)] carry no `unit` attribute: `units.rs`
//! defines neither `1/s` nor `m/(s.A)` yet (their descriptions name the unit).

use crate::units::{CM, KGF_PER_CM2, L_PER_MIN, MA, MM, UM};
use crate::variable_table;
use crate::variables::{Causality::*, Start, Variability::*};

/// Default piston area (both sides): 10 cm² (a 36 mm bore, symmetric rod).
const AREA: f64 = 10.0 * CM * CM;
/// The ServoValve's rated flow (10 L/min at 70 kgf/cm², no load) and its full-scale current.
const VALVE_RATED_FLOW: f64 = 10.0 * L_PER_MIN;
const VALVE_RATED_CURRENT: f64 = 20.0 * MA;
/// Velocity gain of the valve and cylinder: rated flow per ampere over the piston area [m/(s·A)].
const K_Q: f64 = VALVE_RATED_FLOW / VALVE_RATED_CURRENT / AREA;

const CMD_IN: &[&str] = &["x_cmd"];

variable_table! {
    /// Value references of the FeedAxis.
    FA, VARIABLES;
    // ---- inputs
    x_cmd { name: "x_cmd", causality: Input, variability: Continuous, start: Start::Real(0.25), unit: "m", display_unit: "mm",
        min: Some(-10.0), max: Some(10.0),
        description: "External position command from the NC (used when use_profile = false); velocity feed-forward takes its rate from fmi2SetRealInputDerivatives or the last two values", entity: "/axis/command/x_cmd" },
    Q_A { name: "Q_A", causality: Input, variability: Continuous, start: Start::Real(0.0), unit: "m3/s", display_unit: "L/min",
        min: Some(-1e-2), max: Some(1e-2),
        description: "Flow from the valve into chamber A (the chamber at x = 0; positive into the cylinder)", entity: "/axis/cylinder/Q_A" },
    Q_B { name: "Q_B", causality: Input, variability: Continuous, start: Start::Real(0.0), unit: "m3/s", display_unit: "L/min",
        min: Some(-1e-2), max: Some(1e-2),
        description: "Flow from the valve into chamber B (the chamber at x = stroke; positive into the cylinder)", entity: "/axis/cylinder/Q_B" },
    F_cut { name: "F_cut", causality: Input, variability: Continuous, start: Start::Real(0.0), unit: "N", display_unit: "kgf",
        min: Some(-1e5), max: Some(1e5),
        description: "Cutting force along the axis; positive opposes positive motion (acts on the table as -F_cut)", entity: "/axis/table/F_cut" },
    // ---- tunable parameters: the position loop
    K_v { name: "K_v", causality: Parameter, variability: Tunable, start: Start::Real(20.0), unit: "1/s",
        min: Some(0.0), max: Some(1000.0),
        description: "Position loop gain [1/s] (velocity per following error): i_cmd = (K_v*(x_ref - x) + velocity_feedforward*v_ref)/K_q; 0 opens the loop", entity: "/axis/controller/K_v" },
    velocity_feedforward { name: "velocity_feedforward", causality: Parameter, variability: Tunable, start: Start::Real(0.0), unit: "",
        min: Some(0.0), max: Some(1.0),
        description: "Fraction of the reference velocity fed forward (0 = pure P loop, following error v/K_v; 1 = full feed-forward)", entity: "/axis/controller/velocity_feedforward" },
    // ---- fixed parameters: options
    use_profile { name: "use_profile", causality: Parameter, variability: Fixed, start: Start::Bool(true),
        description: "true: the built-in trapezoidal move from x0 to x_target is the position reference; false: the input x_cmd is", entity: "/axis/options/use_profile" },
    @recording "/axis",
    rel_tol { name: "rel_tol", causality: Parameter, variability: Fixed, start: Start::Real(1e-6), unit: "",
        min: Some(1e-12), max: Some(1e-1), positive: true,
        description: "Relative tolerance of the internal Rosenbrock (RODAS4) integrator", entity: "/axis/options/rel_tol" },
    // ---- move generator
    x_target { name: "x_target", causality: Parameter, variability: Fixed, start: Start::Real(0.30), unit: "m", display_unit: "mm",
        min: Some(0.0), max: Some(10.0),
        description: "End point of the built-in move (within the stroke)", entity: "/axis/profile/x_target" },
    feed_rate { name: "feed_rate", causality: Parameter, variability: Fixed, start: Start::Real(10.0 * MM), unit: "m/s", display_unit: "mm/s",
        max: Some(2.0), positive: true,
        description: "Feed rate: the cruise speed of the trapezoidal move (a short move peaks below it)", entity: "/axis/profile/feed_rate" },
    accel { name: "accel", causality: Parameter, variability: Fixed, start: Start::Real(0.1), unit: "m/s2",
        max: Some(100.0), positive: true,
        description: "Acceleration and deceleration of the trapezoidal move", entity: "/axis/profile/accel" },
    move_start { name: "move_start", causality: Parameter, variability: Fixed, start: Start::Real(0.0), unit: "s",
        min: Some(0.0), max: Some(1e6),
        description: "Time the built-in move starts (the reference rests at x0 before)", entity: "/axis/profile/move_start" },
    // ---- controller and valve
    K_q { name: "K_q", causality: Parameter, variability: Fixed, start: Start::Real(K_Q), unit: "m/(s.A)",
        max: Some(1e4), positive: true,
        description: "Velocity gain of valve and cylinder [m/(s.A)], table speed per ampere: ServoValve rated flow 10 L/min at 20 mA over A_A = 10 cm2 (recompute when the areas change)", entity: "/axis/controller/K_q" },
    i_max { name: "i_max", causality: Parameter, variability: Fixed, start: Start::Real(VALVE_RATED_CURRENT), unit: "A", display_unit: "mA",
        max: Some(50.0 * MA), positive: true,
        description: "Saturation of the valve current command, +-i_max (the ServoValve's full scale)", entity: "/axis/controller/i_max" },
    // ---- cylinder
    A_A { name: "A_A", causality: Parameter, variability: Fixed, start: Start::Real(AREA), unit: "m2", display_unit: "cm2",
        max: Some(1.0), positive: true,
        description: "Piston area on the A side (pressure p_A pushes the table towards +x)", entity: "/axis/cylinder/A_A" },
    A_B { name: "A_B", causality: Parameter, variability: Fixed, start: Start::Real(AREA), unit: "m2", display_unit: "cm2",
        max: Some(1.0), positive: true,
        description: "Piston area on the B side (annulus; equal to A_A for the symmetric double-rod cylinder)", entity: "/axis/cylinder/A_B" },
    stroke { name: "stroke", causality: Parameter, variability: Fixed, start: Start::Real(0.5), unit: "m", display_unit: "mm",
        max: Some(10.0), positive: true,
        description: "Stroke L: end stops at x = 0 (A-end) and x = L (B-end)", entity: "/axis/cylinder/stroke" },
    V_A0 { name: "V_A0", causality: Parameter, variability: Fixed, start: Start::Real(0.1e-3), unit: "m3", display_unit: "cm3",
        max: Some(1.0), positive: true,
        description: "Dead volume of chamber A (at x = 0) including the line to the valve: V_A = V_A0 + A_A*x", entity: "/axis/cylinder/V_A0" },
    V_B0 { name: "V_B0", causality: Parameter, variability: Fixed, start: Start::Real(0.1e-3), unit: "m3", display_unit: "cm3",
        max: Some(1.0), positive: true,
        description: "Dead volume of chamber B (at x = L) including the line to the valve: V_B = V_B0 + A_B*(L - x)", entity: "/axis/cylinder/V_B0" },
    bulk_modulus { name: "bulk_modulus", causality: Parameter, variability: Fixed, start: Start::Real(1.4e9), unit: "Pa", display_unit: "bar",
        max: Some(1e11), positive: true,
        description: "Effective bulk modulus of the oil in the chambers and lines", entity: "/axis/oil/bulk_modulus" },
    C_i { name: "C_i", causality: Parameter, variability: Fixed, start: Start::Real(5e-12), unit: "m3/(s.Pa)",
        min: Some(0.0), max: Some(1e-6),
        description: "Internal (cross-piston) laminar leakage conductance, Q_Li = C_i*(p_A - p_B); the default gives the hydraulic damping ratio 0.1", entity: "/axis/cylinder/C_i" },
    C_e { name: "C_e", causality: Parameter, variability: Fixed, start: Start::Real(0.0), unit: "m3/(s.Pa)",
        min: Some(0.0), max: Some(1e-6),
        description: "External laminar leakage conductance of each chamber to tank (gauge 0), Q_Le = C_e*p", entity: "/axis/cylinder/C_e" },
    p_init { name: "p_init", causality: Parameter, variability: Fixed, start: Start::Real(35.0 * KGF_PER_CM2), unit: "Pa", display_unit: "kgf/cm2",
        min: Some(0.0), max: Some(1000.0 * KGF_PER_CM2),
        description: "Initial mean chamber pressure (half the ServoValve's 70 kgf/cm2 supply); p_A, p_B start at it, balanced against the initial F_cut", entity: "/axis/cylinder/p_init" },
    stop_stiffness { name: "stop_stiffness", causality: Parameter, variability: Fixed, start: Start::Real(1e9), unit: "N/m",
        max: Some(1e12), positive: true,
        description: "Contact stiffness of the end stops (critically damped against the moving mass)", entity: "/axis/cylinder/stop_stiffness" },
    x0 { name: "x0", causality: Parameter, variability: Fixed, start: Start::Real(0.25), unit: "m", display_unit: "mm",
        min: Some(0.0), max: Some(10.0),
        description: "Initial table (piston) position from the A-end (within the stroke); the move starts here", entity: "/axis/table/x0" },
    // ---- table on the hydrostatic guide
    M { name: "M", causality: Parameter, variability: Fixed, start: Start::Real(200.0), unit: "kg",
        max: Some(1e5), positive: true,
        description: "Moving mass: table, workpiece, piston and rod", entity: "/axis/table/M" },
    eta { name: "eta", causality: Parameter, variability: Fixed, start: Start::Real(1.40e-7 * KGF_PER_CM2), unit: "Pa.s",
        max: Some(10.0), positive: true,
        description: "Oil viscosity in the guide film (the HydrostaticGuide's Table 1: 1.40e-7 kgf.s/cm2)", entity: "/axis/guide/eta" },
    A_film { name: "A_film", causality: Parameter, variability: Fixed, start: Start::Real(300.0 * CM * CM), unit: "m2", display_unit: "cm2",
        max: Some(100.0), positive: true,
        description: "Sheared land area of the hydrostatic guide pads: film friction F = eta*A_film*v/h_film", entity: "/axis/guide/A_film" },
    h_film { name: "h_film", causality: Parameter, variability: Fixed, start: Start::Real(100.0 * UM), unit: "m", display_unit: "um",
        max: Some(1e-2), positive: true,
        description: "Guide film thickness (the HydrostaticGuide's H0)", entity: "/axis/guide/h_film" },
    F_coulomb { name: "F_coulomb", causality: Parameter, variability: Fixed, start: Start::Real(0.0), unit: "N", display_unit: "kgf",
        min: Some(0.0), max: Some(1e5),
        description: "Coulomb (sliding) friction of the cylinder seals; 0 = the hydrostatic ideal", entity: "/axis/table/F_coulomb" },
    F_stribeck { name: "F_stribeck", causality: Parameter, variability: Fixed, start: Start::Real(0.0), unit: "N", display_unit: "kgf",
        min: Some(0.0), max: Some(1e5),
        description: "Breakaway friction above F_coulomb, fading with speed: (F_coulomb + F_stribeck*exp(-(v/v_stribeck)^2))*tanh(v/v_creep)", entity: "/axis/table/F_stribeck" },
    v_stribeck { name: "v_stribeck", causality: Parameter, variability: Fixed, start: Start::Real(1.0 * MM), unit: "m/s", display_unit: "mm/s",
        max: Some(1.0), positive: true,
        description: "Stribeck velocity: the breakaway excess fades over this speed", entity: "/axis/table/v_stribeck" },
    v_creep { name: "v_creep", causality: Parameter, variability: Fixed, start: Start::Real(10.0 * UM), unit: "m/s", display_unit: "mm/s",
        max: Some(1.0), positive: true,
        description: "Regularisation speed of the Coulomb/Stribeck friction (creep speed when it holds the table)", entity: "/axis/table/v_creep" },
    F_normal_extra { name: "F_normal_extra", causality: Parameter, variability: Fixed, start: Start::Real(0.0), unit: "N", display_unit: "kgf",
        min: Some(-1e6), max: Some(1e6),
        description: "Vertical load on the guide besides the table weight (workpiece, clamping; negative subtracts, e.g. -weight_mg of a guide model that counts its own weight)", entity: "/axis/guide/F_normal_extra" },
    cut_normal_ratio { name: "cut_normal_ratio", causality: Parameter, variability: Fixed, start: Start::Real(0.3), unit: "",
        min: Some(-2.0), max: Some(2.0),
        description: "Vertical (guide) component of the cutting force per unit F_cut", entity: "/axis/guide/cut_normal_ratio" },
    F_cut_step { name: "F_cut_step", causality: Parameter, variability: Fixed, start: Start::Real(0.0), unit: "N", display_unit: "kgf",
        min: Some(-1e6), max: Some(1e6),
        description: "Built-in cut: this force is added to the input F_cut from t_cut_step on (for hosts without a signal source, e.g. an SSP run); 0 = off", entity: "/axis/table/F_cut_step" },
    t_cut_step { name: "t_cut_step", causality: Parameter, variability: Fixed, start: Start::Real(0.0), unit: "s",
        min: Some(0.0), max: Some(1e6),
        description: "Time at which F_cut_step starts (a step inside a communication step is integrated exactly)", entity: "/axis/table/t_cut_step" },
    // ---- linear theory at x0, computed at initialisation
    lin_f_h { name: "lin_f_h", causality: CalculatedParameter, variability: Fixed, unit: "Hz",
        description: "Hydraulic natural frequency at x0: sqrt(beta*(A_A^2/V_A + A_B^2/V_B)/M)/(2 pi) (= sqrt(4 beta A^2/(V_t M))/(2 pi) at mid-stroke, symmetric)", entity: "/axis/theory/f_h" },
    lin_zeta_h { name: "lin_zeta_h", causality: CalculatedParameter, variability: Fixed, unit: "",
        description: "Damping ratio of the hydraulic mode at x0 from leakage and film friction (valve blocked); an ideal-valve P loop is stable for K_v < 2 zeta omega_h", entity: "/axis/theory/zeta_h" },
    // ---- outputs
    i_cmd { name: "i_cmd", causality: Output, unit: "A", display_unit: "mA",
        description: "Valve current command (to the ServoValve's i_diff), saturated at +-i_max", entity: "/axis/controller/i_cmd", depends_on: CMD_IN },
    p_A { name: "p_A", causality: Output, unit: "Pa", display_unit: "kgf/cm2",
        description: "Chamber A pressure (gauge, not below absolute vacuum; to the valve's p_A)", entity: "/axis/cylinder/p_A" },
    p_B { name: "p_B", causality: Output, unit: "Pa", display_unit: "kgf/cm2",
        description: "Chamber B pressure (gauge, not below absolute vacuum; to the valve's p_B)", entity: "/axis/cylinder/p_B" },
    x_table { name: "x_table", causality: Output, unit: "m", display_unit: "mm",
        description: "Table (piston) position from the A-end", entity: "/axis/table/x" },
    v_table { name: "v_table", causality: Output, unit: "m/s", display_unit: "mm/s",
        description: "Table velocity", entity: "/axis/table/v" },
    following_error { name: "following_error", causality: Output, unit: "m", display_unit: "um",
        description: "Following error x_ref - x_table", entity: "/axis/controller/following_error", depends_on: CMD_IN },
    x_ref { name: "x_ref", causality: Output, unit: "m", display_unit: "mm",
        description: "Position reference: the trapezoidal move or x_cmd", entity: "/axis/profile/x_ref", depends_on: CMD_IN },
    v_ref { name: "v_ref", causality: Output, unit: "m/s", display_unit: "mm/s",
        description: "Reference velocity: of the trapezoidal move, or the rate of x_cmd", entity: "/axis/profile/v_ref", depends_on: CMD_IN },
    F_normal { name: "F_normal", causality: Output, unit: "N", display_unit: "kgf",
        description: "Vertical load handed to the guide: M*g + F_normal_extra + cut_normal_ratio*(F_cut + the built-in F_cut_step once on)", entity: "/axis/guide/F_normal", depends_on: &["F_cut"] },
    F_cut_total { name: "F_cut_total", causality: Output, unit: "N", display_unit: "kgf",
        description: "Cutting force acting on the table: the input F_cut plus the built-in F_cut_step once on", entity: "/axis/table/F_cut_total", depends_on: &["F_cut"] },
    F_friction { name: "F_friction", causality: Output, unit: "N", display_unit: "kgf",
        description: "Friction on the table, opposing v: guide film shear plus Coulomb/Stribeck", entity: "/axis/table/F_friction" },
    F_stop { name: "F_stop", causality: Output, unit: "N", display_unit: "kgf",
        description: "End-stop contact force on the piston (positive pushes towards +x; 0 off the stops)", entity: "/axis/cylinder/F_stop" },
}

pub use crate::units::P_VACUUM;
