//! Paper B's printed coefficients recomputed from Table 1 with the paper's own
//! formulas and choices (≤ 2 %), and the model's numerical linearisation
//! against the self-consistent coefficients at its own operating point (≤ 1 %).

mod common;
use hydroservo::models::hydrostatic_guide::coefficients::{coefficients, OperatingPoint};
use hydroservo::models::hydrostatic_guide::params::GuideParams;
use hydroservo::models::hydrostatic_guide::{GuideOde, HydrostaticGuide, Inputs, G, N, VARIABLES};
use hydroservo::solver::OdeSystem;
use hydroservo::units::KGF_PER_CM2;
use hydroservo::variables::Store;
use nalgebra::SVector;

fn params(closed_loop: bool) -> (GuideParams, Inputs) {
    let mut s = Store::new(VARIABLES);
    s.set_boolean(G::closed_loop as u32, closed_loop);
    (
        GuideParams::from_store(&s).expect("calibration"),
        Inputs::from_store(&s),
    )
}

fn close(model: f64, printed: f64, tol: f64, what: &str) {
    let r = (model - printed).abs() / printed.abs();
    assert!(
        r <= tol,
        "{what}: computed {model:.5e}, reference {printed:.5e} ({:.2} %)",
        r * 100.0
    );
}

#[test]
fn printed_coefficients_are_reproduced_from_table_1() {
    let (p, _) = params(true);
    // ρ = γ/g and A4 = π R40², Pm = mg/A4, κ = Pm/P30 (paper units)
    close(p.rho / 9.80665e8, 9.28e-7, 0.02, "rho [kgf s2/cm4]");
    close(p.a4() * 1e4, 78.5, 0.02, "A4 [cm2]");
    let pm = p.weight / p.a4() / KGF_PER_CM2;
    close(pm, 0.550, 0.02, "Pm [kgf/cm2]");
    close(pm / (p.p30 / KGF_PER_CM2), 0.250, 0.02, "kappa");
    let c = coefficients(&p, &OperatingPoint::paper(&p)).in_paper_units();
    for (got, printed, name) in [
        (c.c1, -4.16, "C1"),
        (c.c2, 2.78, "C2"),
        (c.c3, 3.13e3, "C3"),
        (c.c4, 5.71e2, "C4"),
        (c.c5, -1.11, "C5"),
        (c.c6, 2.06e3, "C6"),
        (c.c7, 6.86, "C7 (with the paper's stray P30)"),
        (c.c1p, -2.03, "C1'"),
        (c.c2p, 1.68, "C2'"),
        (c.a, 3.16e-5, "A [s2]"),
        (c.b, 1.36e-1, "B [s]"),
        (c.c, 4.12, "C"),
        (c.k1, 54.6, "K1"),
        (c.t1, 0.132, "T1 [s]"),
    ] {
        close(got, printed, 0.02, name);
    }
    // the printed gain of G1: 20 log10 K1 = 34.7 dB, T1² = 0.0175 s²
    close(20.0 * c.k1.log10(), 34.7, 0.02, "g1 at DC [dB]");
    close(
        c.t1,
        0.0175f64.sqrt(),
        0.02,
        "T1 from the printed T1^2 = 0.0175 s2",
    );
}

#[test]
fn the_true_c7_and_the_x_prime_balance_differ_from_the_printed_ones() {
    // papers.md: the true ∂Q4/∂P3 is 3.11 (not 6.86), giving A ≈ 1.68e-5 s², C ≈ 3.90;
    // balancing ①′ against ②′ at P20′ = 3.38 would need X′ = 6.4e-3 cm (printed 9.2e-3)
    let (p, _) = params(true);
    let mut op = OperatingPoint::paper(&p);
    op.stray_c7 = false;
    let c = coefficients(&p, &op).in_paper_units();
    close(c.c7, 3.11, 0.02, "true C7");
    close(c.a, 1.68e-5, 0.02, "A with true C7");
    close(c.c, 3.90, 0.02, "C with true C7");
    let (ps, p20p) = (5.30f64, 3.38f64);
    let xp = p.d1p * p.d1p / (4.0 * p.d2p) * ((ps - p20p) / p20p).sqrt();
    close(xp / 0.01, 6.4e-3, 0.02, "X' balancing at P20' = 3.38");
}

#[test]
fn calibration_sits_at_the_papers_operating_point() {
    let (p, u) = params(true);
    let x = HydrostaticGuide::steady_state(&p, &u);
    assert!(
        x[0].abs() < 1e-9,
        "table off the operating point by {} m",
        x[0]
    );
    assert!(x[2].abs() < 1e-9, "spool off Y0 by {} m", x[2]);
    close(x[6], 2.22 * KGF_PER_CM2, 1e-6, "P30");
    // the self-consistent detector pressure with α1 = 1 (papers.md: ≈ 4.25)
    close(p.p20 / KGF_PER_CM2, 4.25, 0.01, "P20 (self-consistent)");
    close(p.p20p / KGF_PER_CM2, 2.42, 0.01, "P20' with the printed X'");
    close(p.alpha3, 0.184, 0.02, "alpha3 calibrated vs printed");
}

fn jacobian(ode: &GuideOde, x0: &SVector<f64, N>) -> nalgebra::SMatrix<f64, N, N> {
    let scale = [1e-6, 1e-4, 1e-6, 1e-4, 1e3, 1e3, 1e3];
    let mut j = nalgebra::SMatrix::<f64, N, N>::zeros();
    for c in 0..N {
        let e = 1e-3 * scale[c];
        let (mut xp, mut xm) = (*x0, *x0);
        xp[c] += e;
        xm[c] -= e;
        j.set_column(c, &((ode.rhs(0.0, &xp) - ode.rhs(0.0, &xm)) / (2.0 * e)));
    }
    j
}

#[test]
fn model_linearisation_matches_the_self_consistent_theory() {
    let (p, u) = params(false);
    let x0 = HydrostaticGuide::steady_state(&p, &u);
    let ode = GuideOde { p: &p, u };
    let j = jacobian(&ode, &x0);
    let th = coefficients(&p, &OperatingPoint::model(&p));
    // detector: ms ÿ + c_h ẏ + 2k y = 2k K1 x  →  T1 = c_h / 2k, K1 from the x_cam sensitivity
    let t1 = j[(3, 3)] / j[(3, 2)];
    let e = 1e-9;
    let mut up = u;
    up.x_cam += e;
    let ode_p = GuideOde { p: &p, u: up };
    let dacc = (ode_p.rhs(0.0, &x0)[3] - ode.rhs(0.0, &x0)[3]) / e;
    let k1 = dacc / -j[(3, 2)];
    close(t1, th.t1, 0.01, "T1");
    close(k1, th.k1, 0.01, "K1");
    // output: A ḧ + B ḣ + C h = y
    let a = 1.0 / j[(1, 2)];
    close(a, th.a, 0.01, "A");
    close(-j[(1, 1)] * a, th.b, 0.01, "B");
    close(-j[(1, 0)] * a, th.c, 0.01, "C");
    // and the bounds on the default model
    close(th.k1, 54.6, 0.10, "K1 vs printed");
    close(th.t1, 0.132, 0.15, "T1 vs printed");
    eprintln!(
        "model: K1 {:.2}, T1 {:.4} s, A {:.3e} s2, B {:.4} s, C {:.3}",
        th.k1, th.t1, th.a, th.b, th.c
    );
}

/// The built-in waviness looked up at x_table is the same guide surface as a
/// host-supplied w_guide: moving the pad at constant speed over
/// a·sin(2πx/λ) gives the film a host gets by feeding w_guide with its exact
/// derivative, within the integrator tolerance.
#[test]
fn built_in_waviness_equals_the_host_supplied_surface() {
    use hydroservo::simulation::Simulation;
    type Sim = Simulation<HydrostaticGuide>;
    let (a, lambda, v) = (5e-6, 0.02, 0.05);
    let start = |builtin: bool| -> Sim {
        common::started(|s| {
            if builtin {
                common::set(s, G::waviness_amplitude, a);
                common::set(s, G::waviness_wavelength, lambda);
            }
        })
    };
    let (mut b, mut w) = (start(true), start(false));
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    let mut swing: (f64, f64) = (f64::MAX, f64::MIN);
    for k in 0..600 {
        let t = k as f64 * h;
        let x = v * t;
        let k_x = 2.0 * std::f64::consts::PI / lambda;
        b.set_real(&[G::x_table as u32], &[x]).unwrap();
        b.set_real_input_derivatives(&[G::x_table as u32], &[1], &[v])
            .unwrap();
        w.set_real(&[G::w_guide as u32], &[a * (k_x * x).sin()])
            .unwrap();
        w.set_real_input_derivatives(&[G::w_guide as u32], &[1], &[a * k_x * v * (k_x * x).cos()])
            .unwrap();
        b.do_step(t, h).unwrap();
        w.do_step(t, h).unwrap();
        let hb = b
            .get_real(&[G::H_film as u32, G::w_surface as u32])
            .unwrap();
        let hw = w
            .get_real(&[G::H_film as u32, G::w_surface as u32])
            .unwrap();
        worst = worst.max((hb[0] - hw[0]).abs());
        swing = (swing.0.min(hb[0]), swing.1.max(hb[0]));
        assert!(
            (hb[1] - hw[1]).abs() < 1e-12,
            "w_surface {} vs {}",
            hb[1],
            hw[1]
        );
    }
    // the film swings with the waviness (2.5 Hz, inside the loop's band it is
    // mostly absorbed by the table following the straight surface: H ≈ H0 − w)
    assert!(swing.1 - swing.0 > 0.5 * 2.0 * a, "film swing {:?}", swing);
    assert!(
        worst < 1e-3 * a,
        "built-in vs host film differ by {worst} m"
    );
}
