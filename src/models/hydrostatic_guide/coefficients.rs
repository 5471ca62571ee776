//! The paper's linear theory: coefficients C1…C7, C1′, C2′ (eqs. (6), (9),
//! (24)), the detector lag K1/(T1 s + 1) (eqs. (14)-(16)) and the output
//! A s² + B s + C (eqs. (32)-(33)), computed from parameters at a chosen
//! operating point. All values SI; [`Coefficients::in_paper_units`] converts.

use super::params::GuideParams;
use crate::units::KGF_PER_CM2;
use std::f64::consts::PI;

/// An operating point of the linear theory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OperatingPoint {
    pub ps: f64,
    pub p20: f64,
    pub p20p: f64,
    pub p30: f64,
    pub alpha3: f64,
    pub kappa: f64,
    /// The paper's C7 carries a stray factor P30 (its printed 6.86 uses it).
    pub stray_c7: bool,
}

impl OperatingPoint {
    /// The paper's own choices: P20 = P20′ = 3.38 kgf/cm², printed α3 = 0.184,
    /// κ = Pm/P30 with the measured P30, and the C7 with its stray factor.
    pub fn paper(p: &GuideParams) -> Self {
        OperatingPoint {
            ps: 5.30 * KGF_PER_CM2,
            p20: 3.38 * KGF_PER_CM2,
            p20p: 3.38 * KGF_PER_CM2,
            p30: p.p30,
            alpha3: 0.184,
            kappa: p.weight / (p.a4() * p.p30),
            stray_c7: true,
        }
    }

    /// The model's own, self-consistent operating point (the calibration).
    pub fn model(p: &GuideParams) -> Self {
        OperatingPoint {
            ps: p.ps_cal,
            p20: p.p20,
            p20p: p.p20p,
            p30: p.p30,
            alpha3: p.alpha3,
            kappa: p.kappa,
            stray_c7: false,
        }
    }
}

/// The linear coefficients, SI.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Coefficients {
    pub c1: f64,
    pub c2: f64,
    pub c3: f64,
    pub c4: f64,
    pub c5: f64,
    pub c6: f64,
    pub c7: f64,
    pub c1p: f64,
    pub c2p: f64,
    pub k1: f64,
    pub t1: f64,
    pub a: f64,
    pub b: f64,
    pub c: f64,
}

/// Evaluate eqs. (6), (9), (14), (15), (24), (33) at `op`.
pub fn coefficients(p: &GuideParams, op: &OperatingPoint) -> Coefficients {
    let rho = p.rho;
    let ln2 = (p.r20 / p.r2i).ln();
    let ln4 = (p.r40 / p.r4i).ln();
    let c1 = -p.alpha1 * PI / 4.0 * p.d1 * p.d1 / (2.0 * rho * (op.ps - op.p20)).sqrt();
    let c2 = PI * p.x0.powi(3) / (6.0 * p.eta * ln2);
    let c3 = PI * p.x0 * p.x0 * op.p20 / (2.0 * p.eta * ln2);
    let c1p = -p.alpha1 * PI / 4.0 * p.d1p * p.d1p / (2.0 * rho * (op.ps - op.p20p)).sqrt();
    let c2p = p.alpha2 * PI * p.d2p * p.xp / (2.0 * rho * op.p20p).sqrt();
    let c4 = 2.0 * op.alpha3 * p.a * (2.0 * (op.ps - op.p30) / rho).sqrt();
    let c5 = -2.0 * op.alpha3 * p.a * p.y0 / (2.0 * rho * (op.ps - op.p30)).sqrt();
    let c6 = PI * p.h0 * p.h0 * op.p30 / (2.0 * p.eta * ln4);
    let mut c7 = PI * p.h0.powi(3) / (6.0 * p.eta * ln4);
    if op.stray_c7 {
        // the paper's number multiplies by P30 expressed in kgf/cm²
        c7 *= op.p30 / KGF_PER_CM2;
    }
    let two_k = 2.0 * p.k;
    let t1 = p.a1 * p.a1 / two_k * (1.0 / (c2 - c1) + 1.0 / (c2p - c1p));
    let k1 = p.a1 * c3 / (two_k * (c2 - c1));
    let a4 = p.a4();
    let a = p.mass * (c7 - c5) / (c4 * a4 * op.kappa);
    let b = a4 / c4;
    let c = (c7 - c5) * p.phi / c4 + c6 / c4;
    Coefficients {
        c1,
        c2,
        c3,
        c4,
        c5,
        c6,
        c7,
        c1p,
        c2p,
        k1,
        t1,
        a,
        b,
        c,
    }
}

impl Coefficients {
    /// The same numbers in the paper's units (cm, kgf, s), for comparison with
    /// its printed values. The stray-P30 C7 is reported as printed (cm⁵/(kgf·s)).
    pub fn in_paper_units(&self) -> Coefficients {
        let q_per_p = 1e6 * KGF_PER_CM2; // m³/(s·Pa) → cm³/(s·kgf/cm²)
        let q_per_l = 1e4; // m²/s → cm²/s
        Coefficients {
            c1: self.c1 * q_per_p,
            c2: self.c2 * q_per_p,
            c3: self.c3 * q_per_l,
            c4: self.c4 * q_per_l,
            c5: self.c5 * q_per_p,
            c6: self.c6 * q_per_l,
            c7: self.c7 * q_per_p,
            c1p: self.c1p * q_per_p,
            c2p: self.c2p * q_per_p,
            ..*self
        }
    }
}

/// HTML table: the printed coefficients, their recomputation with the paper's
/// own choices, and the self-consistent values at the model's operating point.
pub fn comparison_html(p: &GuideParams) -> String {
    let paper = coefficients(p, &OperatingPoint::paper(p)).in_paper_units();
    let model = coefficients(p, &OperatingPoint::model(p)).in_paper_units();
    let rows: [(&str, f64, f64, f64, &str); 14] = [
        ("C1", -4.16, paper.c1, model.c1, "cm³/s/(kgf/cm²)"),
        ("C2", 2.78, paper.c2, model.c2, "cm³/s/(kgf/cm²)"),
        ("C3", 3.13e3, paper.c3, model.c3, "cm²/s"),
        ("C4", 5.71e2, paper.c4, model.c4, "cm²/s"),
        ("C5", -1.11, paper.c5, model.c5, "cm³/s/(kgf/cm²)"),
        ("C6", 2.06e3, paper.c6, model.c6, "cm²/s"),
        (
            "C7",
            6.86,
            paper.c7,
            model.c7,
            "cm³/s/(kgf/cm²) — printed value has a stray ×P30; the model uses the true ∂Q4/∂P3",
        ),
        ("C1′", -2.03, paper.c1p, model.c1p, "cm³/s/(kgf/cm²)"),
        ("C2′", 1.68, paper.c2p, model.c2p, "cm³/s/(kgf/cm²)"),
        ("K1", 54.6, paper.k1, model.k1, "–"),
        ("T1", 0.132, paper.t1, model.t1, "s"),
        ("A", 3.16e-5, paper.a, model.a, "s²"),
        ("B", 1.36e-1, paper.b, model.b, "s"),
        ("C", 4.12, paper.c, model.c, "–"),
    ];
    let kgf = crate::units::KGF_PER_CM2;
    let mut s = String::from(
        "<h2>Linear coefficients: printed, recomputed, self-consistent</h2>\n<table>\n<tr><th>coefficient</th><th>printed</th><th>recomputed with the paper's choices (P20 = P20′ = 3.38, α3 = 0.184, stray-P30 C7)</th><th>model operating point</th><th>unit</th></tr>\n",
    );
    for (name, printed, re, mo, unit) in rows {
        s.push_str(&format!(
            "<tr><td>{name}</td><td>{}</td><td>{} ({:+.1} %)</td><td>{}</td><td>{unit}</td></tr>\n",
            sig(printed),
            sig(re),
            (re / printed - 1.0) * 100.0,
            sig(mo)
        ));
    }
    s.push_str("</table>\n");
    s.push_str(&format!(
        "<p>Model operating point (calibrated): P20 = {:.3} kgf/cm² (printed 3.38), P20′ = {:.3} kgf/cm² (printed 3.38), α3 = {:.4} (printed 0.184), κ = {:.4} (printed 0.250), spring preload {:.3} kgf; closed-loop load stiffening 1 + K1/C = {:.1}.</p>\n",
        p.p20 / kgf,
        p.p20p / kgf,
        p.alpha3,
        p.kappa,
        p.preload / crate::units::KGF,
        1.0 + model.k1 / model.c
    ));
    s
}

/// Four significant digits, scientific notation for very small or large values.
fn sig(x: f64) -> String {
    if x != 0.0 && (x.abs() < 0.01 || x.abs() >= 1e4) {
        format!("{x:.3e}")
    } else {
        let decimals = (3 - x.abs().max(1e-300).log10().floor() as i32).max(0) as usize;
        format!("{x:.decimals$}")
    }
}
