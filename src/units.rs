//! Paper units → SI, once, and the unit definitions written to the XML.
//!
//! The papers use gravitational cgs units (kgf, cm, s). Everything inside the
//! models is SI; conversion happens only where parameters are defined.

#![forbid(unsafe_code)]

/// Standard gravity [m/s²]; 1 kgf = 9.80665 N.
pub const G0: f64 = 9.806_65;
/// 1 kgf in N.
pub const KGF: f64 = G0;
/// 1 kgf/cm² in Pa.
pub const KGF_PER_CM2: f64 = 98_066.5;
/// 1 cm in m.
pub const CM: f64 = 0.01;
/// 1 mm in m.
pub const MM: f64 = 1e-3;
/// 1 µm in m.
pub const UM: f64 = 1e-6;
/// 1 mA in A.
pub const MA: f64 = 1e-3;
/// 1 L/min in m³/s.
pub const L_PER_MIN: f64 = 1e-3 / 60.0;
/// 1 maxwell in Wb.
pub const MAXWELL: f64 = 1e-8;
/// Vacuum permeability [H/m].
pub const MU0: f64 = 4.0e-7 * std::f64::consts::PI;
/// Standard atmosphere [Pa]: gauge pressures cannot go below −1 atm.
pub const P_ATM: f64 = 101_325.0;
/// Absolute vacuum as a gauge pressure [Pa]: the floor of every pressure state.
pub const P_VACUUM: f64 = -P_ATM;

/// One SI unit: name, SI base exponents (kg, m, s, A) and display units.
pub struct UnitDef {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub rad: i32,
    /// (display unit name, factor): value_display = value_SI / factor.
    pub display: &'static [(&'static str, f64)],
}

/// Every unit any model may use. The XML writer emits the ones a model uses.
pub const UNITS: &[UnitDef] = &[
    UnitDef {
        name: "Pa",
        kg: 1,
        m: -1,
        s: -2,
        a: 0,
        rad: 0,
        display: &[("kgf/cm2", KGF_PER_CM2), ("bar", 1e5)],
    },
    UnitDef {
        name: "m",
        kg: 0,
        m: 1,
        s: 0,
        a: 0,
        rad: 0,
        display: &[("um", UM), ("mm", MM), ("cm", CM)],
    },
    UnitDef {
        name: "A",
        kg: 0,
        m: 0,
        s: 0,
        a: 1,
        rad: 0,
        display: &[("mA", MA)],
    },
    UnitDef {
        name: "m3/s",
        kg: 0,
        m: 3,
        s: -1,
        a: 0,
        rad: 0,
        display: &[("L/min", L_PER_MIN), ("cm3/s", 1e-6)],
    },
    UnitDef {
        name: "N",
        kg: 1,
        m: 1,
        s: -2,
        a: 0,
        rad: 0,
        display: &[("kgf", KGF)],
    },
    UnitDef {
        name: "Hz",
        kg: 0,
        m: 0,
        s: -1,
        a: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "s",
        kg: 0,
        m: 0,
        s: 1,
        a: 0,
        rad: 0,
        display: &[("ms", 1e-3)],
    },
    UnitDef {
        name: "kg",
        kg: 1,
        m: 0,
        s: 0,
        a: 0,
        rad: 0,
        display: &[("g", 1e-3)],
    },
    UnitDef {
        name: "kg/m3",
        kg: 1,
        m: -3,
        s: 0,
        a: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "m2",
        kg: 0,
        m: 2,
        s: 0,
        a: 0,
        rad: 0,
        display: &[("cm2", 1e-4), ("mm2", 1e-6)],
    },
    UnitDef {
        name: "m3",
        kg: 0,
        m: 3,
        s: 0,
        a: 0,
        rad: 0,
        display: &[("cm3", 1e-6)],
    },
    UnitDef {
        name: "m/s",
        kg: 0,
        m: 1,
        s: -1,
        a: 0,
        rad: 0,
        display: &[("mm/s", 1e-3)],
    },
    UnitDef {
        name: "N/m",
        kg: 1,
        m: 0,
        s: -2,
        a: 0,
        rad: 0,
        display: &[("kgf/cm", KGF / CM)],
    },
    UnitDef {
        name: "N.s/m",
        kg: 1,
        m: 0,
        s: -1,
        a: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "kg.m2",
        kg: 1,
        m: 2,
        s: 0,
        a: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "N.m/rad",
        kg: 1,
        m: 2,
        s: -2,
        a: 0,
        rad: -1,
        display: &[],
    },
    UnitDef {
        name: "N.m.s/rad",
        kg: 1,
        m: 2,
        s: -1,
        a: 0,
        rad: -1,
        display: &[],
    },
    UnitDef {
        name: "rad",
        kg: 0,
        m: 0,
        s: 0,
        a: 0,
        rad: 1,
        display: &[("deg", std::f64::consts::PI / 180.0)],
    },
    UnitDef {
        name: "rad/s",
        kg: 0,
        m: 0,
        s: -1,
        a: 0,
        rad: 1,
        display: &[],
    },
    UnitDef {
        name: "Wb",
        kg: 1,
        m: 2,
        s: -2,
        a: -1,
        rad: 0,
        display: &[("Mx", MAXWELL)],
    },
    UnitDef {
        name: "Pa.s",
        kg: 1,
        m: -1,
        s: -1,
        a: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "N/m3",
        kg: 1,
        m: -2,
        s: -2,
        a: 0,
        rad: 0,
        display: &[("kgf/cm3", KGF / (CM * CM * CM))],
    },
    UnitDef {
        name: "m/s2",
        kg: 0,
        m: 1,
        s: -2,
        a: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "Pa/m",
        kg: 1,
        m: -2,
        s: -2,
        a: 0,
        rad: 0,
        display: &[("kgf/cm2/cm", KGF_PER_CM2 / CM)],
    },
    UnitDef {
        name: "m3/(s.Pa)",
        kg: -1,
        m: 4,
        s: 1,
        a: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "m/A",
        kg: 0,
        m: 1,
        s: 0,
        a: -1,
        rad: 0,
        display: &[("um/mA", 1e-3)],
    },
    UnitDef {
        name: "s2",
        kg: 0,
        m: 0,
        s: 2,
        a: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "1/s",
        kg: 0,
        m: 0,
        s: -1,
        a: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "m/(s.A)",
        kg: 0,
        m: 1,
        s: -1,
        a: -1,
        rad: 0,
        display: &[("mm/s/mA", 1.0)],
    },
];

/// Look up a unit definition by name.
pub fn unit(name: &str) -> Option<&'static UnitDef> {
    UNITS.iter().find(|u| u.name == name)
}
