//! The servo valve's static tests, after ISO 10770-1: rated flow, no-load
//! flow curve, threshold, blocked-port pressure gain and leakage,
//! pressure–flow family, supply-pressure sensitivity.

use super::conditions::{dither, hold_mean, ports, BAR, DP_RATED, I_RATED, KGF_CM2, L_MIN, MA};
use crate::host::Instance;
use crate::report::bench::Bench;
use crate::report::charact::{self, fit_line, within};
use crate::report::page::Page;
use crate::report::plot::{Plot, Series, Style};

/// What the static tests share: the rated flow measured first.
pub struct Rated {
    pub q_rated: f64,
}

/// The static tests, in the report's order.
pub fn report(b: &mut Bench, page: &mut Page) -> Result<(), String> {
    let rated = rated_flow(b, page)?;
    flow_curves(b, page, &rated)?;
    threshold(b, page, &rated)?;
    pressure_gain(b, page)?;
    pressure_flow(b, page)?;
    supply_sensitivity(b, page)?;
    Ok(())
}

fn rated_flow(b: &mut Bench, page: &mut Page) -> Result<Rated, String> {
    page.h2("1 Rated flow");
    page.conditions(
        "Supply 70 bar, tank 0, ports A and B at 35 bar each (no load: 35 bar drop per land, \
         70 bar valve pressure drop); ±20 mA (rated current) held 0.3 s from rest, flow \
         averaged over the last 0.1 s; dither off; 1 ms communication steps.",
    );
    let mut q = [0.0; 2];
    for (k, sign) in [1.0, -1.0].into_iter().enumerate() {
        let mut p = ports(DP_RATED, 0.0);
        p.push(dither(false));
        let mut inst = b.start(
            &format!("rated_{}", if k == 0 { "pos" } else { "neg" }),
            &p,
            1.0,
            false,
        )?;
        inst.set("i_diff", sign * I_RATED)?;
        hold_mean(&mut inst, "Q_A", 200, 1e-3)?;
        q[k] = hold_mean(&mut inst, "Q_A", 100, 1e-3)?;
        inst.finish()?;
    }
    let q_rated = 0.5 * (q[0] - q[1]);
    b.figure(
        "rated_flow",
        "rated flow at 20 mA, 70 bar valve drop",
        q_rated / L_MIN,
        "L/min",
    );
    page.table(
        &["current", "no-load flow Q_A", "note"],
        &[
            vec![
                "+20 mA".into(),
                format!("{:.3} L/min", q[0] / L_MIN),
                "A is the pressure port".into(),
            ],
            vec![
                "−20 mA".into(),
                format!("{:.3} L/min", q[1] / L_MIN),
                "flow into A".into(),
            ],
            vec![
                "rated flow (mean)".into(),
                format!("{:.3} L/min", q_rated / L_MIN),
                "the paper's design: ≈ 10 L/min at 70 kgf/cm²".into(),
            ],
        ],
    );
    Ok(Rated { q_rated })
}

/// A no-load run of a current profile: supply, dither, how long, from when
/// its averages count, recorded or not.
struct Profile {
    ps: f64,
    dither: bool,
    duration: f64,
    t_from: f64,
    record: bool,
}

/// The current `i(t)` (sampled at each step's middle) of `run`: (mean
/// current, mean Q_A) per dither period (20 steps) after `run.t_from`.
fn dither_period_means(
    b: &mut Bench,
    tag: &str,
    run: Profile,
    i: impl Fn(f64) -> f64,
) -> Result<Vec<(f64, f64)>, String> {
    let f_d = b.param("dither_frequency")?;
    let (h, per) = (0.05 / f_d, 20);
    let n = (run.duration / h).round() as usize;
    let mut p = ports(run.ps, 0.0);
    p.push(dither(run.dither));
    let mut inst = b.start(tag, &p, n as f64 * h + 1.0, run.record)?;
    let mut pts = Vec::with_capacity(n / per);
    let (mut si, mut sq) = (0.0, 0.0);
    for k in 0..n {
        let ik = i((k as f64 + 0.5) * h);
        inst.set("i_diff", ik)?;
        inst.step(h)?;
        si += ik;
        sq += inst.get("Q_A")?;
        if (k + 1) % per == 0 {
            if (k + 1) as f64 * h > run.t_from {
                pts.push((si / per as f64, sq / per as f64));
            }
            (si, sq) = (0.0, 0.0);
        }
    }
    inst.finish()?;
    Ok(pts)
}

/// A slow triangle 0 → +I → −I → +I (each full-scale ramp `ramp` s) at
/// supply `ps`, no load; (mean current, mean Q_A) per dither period after
/// the first ramp (the input's cycle from +I).
fn triangle(
    b: &mut Bench,
    tag: &str,
    ps: f64,
    dither_on: bool,
    ramp: f64,
    record: bool,
) -> Result<Vec<(f64, f64)>, String> {
    let tri = move |t: f64| {
        let u = t / ramp;
        I_RATED
            * if u < 1.0 {
                u
            } else if u < 3.0 {
                2.0 - u
            } else {
                u - 4.0
            }
    };
    let run = Profile {
        ps,
        dither: dither_on,
        duration: 5.0 * ramp,
        t_from: ramp,
        record,
    };
    dither_period_means(b, tag, run, tri)
}

/// The figures of one no-load flow curve (currents in A, flows in m³/s).
pub struct FlowCurve {
    pub mean: Vec<(f64, f64)>,
    pub gain: f64,
    pub gain_null: Option<f64>,
    pub linearity: f64,
    pub symmetry: f64,
    pub hysteresis: f64,
    pub null_bias: f64,
    pub dead_band: f64,
}

pub fn flow_curve(pts: &[(f64, f64)], q_rated: f64) -> Result<FlowCurve, String> {
    let branches = charact::split_branches(pts);
    let mean = branches.mean(401);
    let line = fit_line(&mean).ok_or("flow curve: too few points")?;
    let pos = fit_line(&within(&mean, 0.0, I_RATED)).ok_or("flow curve: no positive half")?;
    let neg = fit_line(&within(&mean, -I_RATED, 0.0)).ok_or("flow curve: no negative half")?;
    let (dead_band, null_bias) = charact::dead_band(&mean, 0.25 * I_RATED, 0.75 * I_RATED)
        .ok_or("flow curve: no outer range")?;
    let gain_null = fit_line(&within(
        &mean,
        null_bias - 0.05 * I_RATED,
        null_bias + 0.05 * I_RATED,
    ))
    .map(|l| l.slope);
    // hysteresis over 10–80 % of rated flow on both sides (inside the dead
    // band the branches do not cross the levels)
    let levels: Vec<f64> = (0..=28)
        .map(|k| {
            let f = 0.1 + 0.7 * (k % 15) as f64 / 14.0;
            if k < 15 {
                f * q_rated
            } else {
                -f * q_rated
            }
        })
        .collect();
    let hysteresis = branches
        .hysteresis(&levels)
        .ok_or("flow curve: branches do not reach 10–80 % of rated flow")?;
    Ok(FlowCurve {
        linearity: charact::linearity_error(&within(&mean, -I_RATED, I_RATED), &line),
        symmetry: charact::symmetry_error(pos.slope, neg.slope),
        gain: line.slope,
        gain_null,
        hysteresis,
        null_bias,
        dead_band,
        mean,
    })
}

fn to_plot(pts: &[(f64, f64)]) -> Vec<(f64, f64)> {
    pts.iter().map(|(i, q)| (i / MA, q / L_MIN)).collect()
}

fn flow_curves(b: &mut Bench, page: &mut Page, r: &Rated) -> Result<(), String> {
    page.h2("2 No-load flow curve");
    page.conditions(
        "Supply 70 bar, tank 0, A and B at 35 bar (no load). Slow triangle of the current \
         0 → +20 → −20 → +20 mA, 4 s per 40 mA ramp (10 mA/s, quasi-static: the valve's \
         −3 dB frequency is ≈ 100 Hz); the cycle from +20 mA is evaluated. Current and flow \
         are averaged over each dither period (10 ms), with and without the paper's \
         3 mA / 100 Hz dither. Rated current 20 mA.",
    );
    let mut rows = Vec::new();
    let mut plot = Plot::new(
        "no-load flow vs current",
        "current i_diff [mA]",
        "flow Q_A [L/min]",
    );
    for (dith, label, key) in [
        (false, "without dither", "plain"),
        (true, "with 3 mA / 100 Hz dither", "dither"),
    ] {
        let pts = triangle(b, &format!("flow_curve_{key}"), DP_RATED, dith, 2.0, true)?;
        let c = flow_curve(&pts, r.q_rated)?;
        plot = plot.with(Series::new(label, to_plot(&pts), Style::Line));
        let pct = |x: f64| 100.0 * x / I_RATED;
        let g = |x: f64| x * MA / L_MIN;
        rows.push(vec![
            label.to_string(),
            format!(
                "{:.4}",
                b.figure(
                    &format!("flow_gain_{key}"),
                    "normal flow gain",
                    g(c.gain),
                    "L/min/mA"
                )
            ),
            c.gain_null.map_or("—".into(), |k| {
                format!(
                    "{:.4}",
                    b.figure(
                        &format!("flow_gain_null_{key}"),
                        "flow gain at null (±5 %)",
                        g(k),
                        "L/min/mA"
                    )
                )
            }),
            format!(
                "{:.2}",
                b.figure(
                    &format!("linearity_{key}"),
                    "linearity error",
                    pct(c.linearity),
                    "% of rated current"
                )
            ),
            format!(
                "{:.2}",
                b.figure(
                    &format!("symmetry_{key}"),
                    "symmetry error",
                    100.0 * c.symmetry,
                    "%"
                )
            ),
            format!(
                "{:.2}",
                b.figure(
                    &format!("hysteresis_{key}"),
                    "flow hysteresis",
                    pct(c.hysteresis),
                    "% of rated current"
                )
            ),
            format!(
                "{:+.3}",
                b.figure(
                    &format!("null_bias_{key}"),
                    "null bias current",
                    c.null_bias / MA,
                    "mA"
                )
            ),
            format!(
                "±{:.2}",
                b.figure(
                    &format!("dead_band_{key}"),
                    "dead band (half width)",
                    0.5 * c.dead_band / MA,
                    "mA"
                )
            ),
        ]);
    }
    page.plots(&[("flow_curve", &plot)])?;
    page.table(
        &[
            "",
            "normal flow gain [L/min/mA]",
            "gain at null [L/min/mA]",
            "linearity [% rated i]",
            "symmetry [%]",
            "hysteresis [% rated i]",
            "null bias [mA]",
            "dead band [mA]",
        ],
        &rows,
    );
    page.p(
        "Normal flow gain: least-squares line through the mean of the two branches over ±100 %. \
         Gain at null: the same over ±5 % around the null bias. Linearity: the largest deviation \
         of the mean curve from the normal gain line, in current. Symmetry: the gains of the \
         positive and negative halves, |K+ − K−| / max. Hysteresis: the largest current \
         difference between the branches at equal flow (10–80 % of rated flow). Dead band: the \
         distance between the zero crossings of the lines fitted to the 25–75 % parts of each \
         half (0 for a valve without one); null bias: the middle of those crossings.",
    );
    Ok(())
}

fn threshold(b: &mut Bench, page: &mut Page, r: &Rated) -> Result<(), String> {
    page.h2("3 Threshold");
    page.conditions(
        "No load at 70 bar. The current rises slowly to +5 mA (25 %), then reverses and falls \
         at 1 mA/s for 5 s; flow and current averaged per 10 ms (0.01 mA apart). Threshold: the \
         current change after the reversal before the flow has changed by 0.05 % of rated flow \
         (what a linear valve of the same gain needs is ≈ 0.01 mA, the resolution).",
    );
    let mut rows = Vec::new();
    let mut plot = Plot::new(
        "after the reversal at +5 mA",
        "current change since the reversal [mA]",
        "flow change [L/min]",
    );
    for (dith, label, key) in [
        (false, "without dither", "plain"),
        (true, "with dither", "dither"),
    ] {
        let (t_up, t_down) = (1.0, 5.0);
        let run = Profile {
            ps: DP_RATED,
            dither: dith,
            duration: t_up + t_down,
            t_from: t_up,
            record: false,
        };
        let after = dither_period_means(b, &format!("threshold_{key}"), run, |t| {
            if t < t_up {
                5.0 * MA * t / t_up
            } else {
                5.0 * MA - 1.0 * MA * (t - t_up)
            }
        })?;
        let (i0, q0) = after.first().copied().ok_or("threshold: no samples")?;
        let th = charact::threshold(&after, 0.0005 * r.q_rated);
        plot = plot.with(Series::new(
            label,
            after
                .iter()
                .map(|(i, q)| ((i0 - i) / MA, (q - q0) / L_MIN))
                .collect(),
            Style::Line,
        ));
        rows.push(vec![
            label.to_string(),
            th.map_or("> 5 mA".into(), |x| {
                format!(
                    "{:.3} mA = {:.2} %",
                    x / MA,
                    b.figure(
                        &format!("threshold_{key}"),
                        "threshold",
                        100.0 * x / I_RATED,
                        "% of rated current"
                    )
                )
            }),
        ]);
    }
    page.plots(&[("threshold", &plot)])?;
    page.table(&["", "threshold"], &rows);
    Ok(())
}

/// Port pressure of a blocked volume after one step of implicit Euler:
/// the root of `g(p) = p − p_old − c·Q(p)` (c = h·β/V; Q = `flow` out of the
/// port into the volume, read back from the FMU at the end of the step after
/// setting `input` = p; it falls as p rises, so g rises), by the Illinois
/// method on a bracket around `p_old` widened to [lo, hi] when needed.
fn blocked_port(
    inst: &mut Instance,
    input: &str,
    flow: &str,
    p_old: f64,
    c: f64,
    (lo, hi): (f64, f64),
) -> Result<f64, String> {
    let mut g = |p: f64| -> Result<f64, String> {
        inst.set(input, p)?;
        Ok(p - p_old - c * inst.get(flow)?)
    };
    let d = 0.02 * (hi - lo);
    let (mut a, mut z) = ((p_old - d).max(lo), (p_old + d).min(hi));
    let (mut ga, mut gz) = (g(a)?, g(z)?);
    if ga > 0.0 {
        (a, ga) = (lo, g(lo)?);
    }
    if gz < 0.0 {
        (z, gz) = (hi, g(hi)?);
    }
    if ga > 0.0 || gz < 0.0 {
        return Err(format!(
            "blocked port {input}: no pressure in [{lo}, {hi}] Pa balances the flow"
        ));
    }
    for _ in 0..60 {
        if (z - a).abs() < 0.05 || ga == gz {
            break;
        }
        let m = (a * gz - z * ga) / (gz - ga);
        let gm = g(m)?;
        if gm == 0.0 {
            (a, z) = (m, m);
            break;
        }
        if gm * gz < 0.0 {
            (a, ga) = (z, gz);
        } else {
            ga *= 0.5;
        }
        (z, gz) = (m, gm);
    }
    let p = 0.5 * (a + z);
    g(p)?;
    Ok(p)
}

/// A current ramp `i(t)` with ports A and B blocked by volumes `v` each;
/// per dither period: (mean current, p_A − p_B, Q_supply, Q_pilot).
fn blocked_run(
    b: &mut Bench,
    tag: &str,
    dither_on: bool,
    duration: f64,
    i: impl Fn(f64) -> f64,
) -> Result<Vec<[f64; 4]>, String> {
    let f_d = b.param("dither_frequency")?;
    let (h, per) = (0.05 / f_d, 20);
    let (beta, v) = (b.param("bulk_modulus")?, 1e-6);
    let ps = DP_RATED;
    let mut p = ports(ps, 0.0);
    p.push(dither(dither_on));
    let mut inst = b.start(tag, &p, duration + 1.0, false)?;
    let (mut pa, mut pb) = (0.5 * ps, 0.5 * ps);
    let n = (duration / h).round() as usize;
    let mut out = Vec::new();
    let mut acc = [0.0; 4];
    for k in 0..n {
        let ik = i((k as f64 + 0.5) * h);
        inst.set("i_diff", ik)?;
        inst.step(h)?;
        let c = h * beta / v;
        pa = blocked_port(&mut inst, "p_A", "Q_A", pa, c, (0.0, ps))?;
        pb = blocked_port(&mut inst, "p_B", "Q_B", pb, c, (0.0, ps))?;
        let row = [ik, pa - pb, inst.get("Q_supply")?, inst.get("Q_pilot")?];
        for (a, x) in acc.iter_mut().zip(row) {
            *a += x / per as f64;
        }
        if (k + 1) % per == 0 {
            out.push(acc);
            acc = [0.0; 4];
        }
    }
    inst.finish()?;
    Ok(out)
}

fn pressure_gain(b: &mut Bench, page: &mut Page) -> Result<(), String> {
    page.h2("4 Pressure gain and internal leakage (control ports blocked)");
    page.conditions(
        "Supply 70 bar, tank 0; ports A and B each blocked by 1 cm³ of oil (the valve's bulk \
         modulus), integrated by the bench (implicit Euler, 0.5 ms steps, the port flow read \
         back from the FMU). Pressure gain: the current ramps −1 → +1 mA (±5 %) in 4 s, with \
         the 3 mA / 100 Hz dither (without it the spool's stiction holds it for ±2 mA: shown \
         for comparison). Leakage: −20 → +20 mA in 4 s with dither; tank flow = supply flow \
         with the ports blocked. Values averaged per dither period.",
    );
    let ramp = |a: f64, d: f64| move |t: f64| -a + 2.0 * a * (t / d).min(1.0);
    let mut pl_plot = Plot::new(
        "load pressure vs current, ports blocked",
        "current i_diff [% of rated]",
        "p_A − p_B [% of supply]",
    );
    let mut gain = None;
    for (dith, label) in [(true, "with dither"), (false, "without dither")] {
        let key = if dith { "dither" } else { "plain" };
        let rows = blocked_run(b, &format!("pressure_gain_{key}"), dith, 4.5, |t| {
            ramp(1.0 * MA, 4.0)((t - 0.5).max(0.0))
        })?;
        let pts: Vec<(f64, f64)> = rows
            .iter()
            .skip(50) // the first 0.5 s: the ports settle at −5 %
            .map(|r| (100.0 * r[0] / I_RATED, 100.0 * r[1] / DP_RATED))
            .collect();
        if dith {
            let mid: Vec<(f64, f64)> = pts.iter().copied().filter(|p| p.1.abs() < 40.0).collect();
            gain = fit_line(&mid).map(|l| l.slope);
        }
        pl_plot = pl_plot.with(Series::new(label, pts, Style::Line));
    }
    let leak = blocked_run(b, "leakage", true, 4.5, |t| {
        ramp(I_RATED, 4.0)((t - 0.5).max(0.0))
    })?;
    let leak_pts: Vec<(f64, f64)> = leak
        .iter()
        .skip(50)
        .map(|r| (r[0] / MA, r[2] / L_MIN))
        .collect();
    let pilot_pts: Vec<(f64, f64)> = leak
        .iter()
        .skip(50)
        .map(|r| (r[0] / MA, r[3] / L_MIN))
        .collect();
    let (i_peak, q_peak) = leak_pts
        .iter()
        .copied()
        .max_by(|a, c| a.1.total_cmp(&c.1))
        .ok_or("leakage: no samples")?;
    let q_pilot = pilot_pts.iter().map(|p| p.1).sum::<f64>() / pilot_pts.len().max(1) as f64;
    let leak_plot = Plot::new(
        "internal leakage, ports blocked",
        "current i_diff [mA]",
        "flow [L/min]",
    )
    .with(Series::new(
        "tank flow (internal leakage)",
        leak_pts,
        Style::Line,
    ))
    .with(Series::new("pilot stage flow", pilot_pts, Style::Line));
    page.plots(&[("pressure_gain", &pl_plot), ("leakage", &leak_plot)])?;
    let g = gain.map(|g| {
        b.figure(
            "pressure_gain",
            "pressure gain at null (dither)",
            g,
            "% p_S / % rated current",
        )
    });
    let qp = b.figure("leakage_peak", "peak internal leakage", q_peak, "L/min");
    let ip = b.figure(
        "leakage_peak_current",
        "current at the peak leakage",
        i_peak,
        "mA",
    );
    let qpi = b.figure("pilot_flow", "pilot stage flow (mean)", q_pilot, "L/min");
    page.table(
        &["quantity", "value"],
        &[
            vec![
                "pressure gain at null (|p_L| < 40 % p_S)".into(),
                g.map_or("steeper than the sampling resolves".into(), |g| {
                    format!("{g:.1} % p_S per % rated current")
                }),
            ],
            vec![
                "peak internal leakage (tank flow)".into(),
                format!("{qp:.3} L/min at {ip:+.2} mA"),
            ],
            vec!["pilot stage flow".into(), format!("{qpi:.3} L/min")],
        ],
    );
    Ok(())
}

fn pressure_flow(b: &mut Bench, page: &mut Page) -> Result<(), String> {
    page.h2("5 Pressure–flow characteristic");
    page.conditions(
        "Supply 70 bar, tank 0, dither off. At 25/50/75/100 % of rated current (held 0.3 s \
         from rest) the load pressure p_L = p_A − p_B is stepped 0 → 95 % of supply \
         (p_A + p_B = p_S), 10 ms per point; the load flow Q_A at the end of each point. The \
         dashed lines: an ideal critical-centre valve, Q_nl·√(1 − p_L/p_S).",
    );
    let mut plot = Plot::new(
        "load flow vs load pressure",
        "load pressure p_L [bar]",
        "load flow Q_A [L/min]",
    );
    let ps = DP_RATED;
    for (k, frac) in [0.25, 0.5, 0.75, 1.0].into_iter().enumerate() {
        let mut p = ports(ps, 0.0);
        p.push(dither(false));
        let mut inst = b.start(&format!("pq_{}", (frac * 100.0) as i32), &p, 2.0, false)?;
        inst.set("i_diff", frac * I_RATED)?;
        hold_mean(&mut inst, "Q_A", 300, 1e-3)?;
        let mut pts = Vec::new();
        for k in 0..=19 {
            let pl = ps * 0.95 * k as f64 / 19.0;
            inst.set("p_A", 0.5 * (ps + pl))?;
            inst.set("p_B", 0.5 * (ps - pl))?;
            for _ in 0..10 {
                inst.step(1e-3)?;
            }
            pts.push((pl / BAR, inst.get("Q_A")? / L_MIN));
        }
        inst.finish()?;
        let q0 = pts[0].1;
        let ideal: Vec<(f64, f64)> = pts
            .iter()
            .map(|(pl, _)| (*pl, q0 * (1.0 - pl * BAR / ps).max(0.0).sqrt()))
            .collect();
        let ideal_name = if k == 0 {
            "ideal: Q_nl·√(1 − p_L/p_S)"
        } else {
            ""
        };
        plot = plot
            .with(
                Series::new(
                    format!("{:.0} % rated current", frac * 100.0),
                    pts,
                    Style::Line,
                )
                .color(k),
            )
            .with(Series::new(ideal_name, ideal, Style::Dashed).color(k));
    }
    page.plots(&[("pressure_flow", &plot)])?;
    Ok(())
}

fn supply_sensitivity(b: &mut Bench, page: &mut Page) -> Result<(), String> {
    page.h2("6 Supply-pressure sensitivity (Fig. 10)");
    page.conditions(
        "No load (A, B at p_S/2), tank 0, 3 mA / 100 Hz dither; the flow cycle of test 2 \
         at 20 mA/s (2 s per 40 mA ramp) at 30, 50 and 70 kgf/cm² supply. Null shift: the null bias \
         relative to 70 kgf/cm². The paper's Fig. 10: straight, symmetric characteristics \
         whose flow scales with √p_S.",
    );
    let mut plot = Plot::new(
        "no-load flow at three supply pressures",
        "current i_diff [mA]",
        "flow Q_A [L/min]",
    );
    let mut res = Vec::new();
    for ps_k in [30.0, 50.0, 70.0] {
        let pts = triangle(
            b,
            &format!("supply_{ps_k:.0}"),
            ps_k * KGF_CM2,
            true,
            1.0,
            false,
        )?;
        let q_max = pts.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
        let c = flow_curve(&pts, q_max)?;
        plot = plot.with(Series::new(
            format!("{ps_k:.0} kgf/cm²"),
            to_plot(&c.mean),
            Style::Line,
        ));
        res.push((ps_k, c.gain, c.null_bias));
    }
    let (_, g70, n70) = *res.last().ok_or("no runs")?;
    let mut rows = Vec::new();
    let mut spread = (f64::MAX, f64::MIN);
    for (ps_k, g, nb) in &res {
        let norm = g / (ps_k / 70.0).sqrt() / g70;
        spread = (spread.0.min(norm), spread.1.max(norm));
        rows.push(vec![
            format!("{ps_k:.0} kgf/cm²"),
            format!(
                "{:.4}",
                b.figure(
                    &format!("flow_gain_ps{ps_k:.0}"),
                    "normal flow gain",
                    g * MA / L_MIN,
                    "L/min/mA"
                )
            ),
            format!("{:.4}", norm),
            format!(
                "{:+.3}",
                b.figure(
                    &format!("null_shift_ps{ps_k:.0}"),
                    "null shift vs 70 kgf/cm²",
                    (nb - n70) / MA,
                    "mA"
                )
            ),
        ]);
    }
    b.figure(
        "sqrt_ps_spread",
        "spread of gain/√p_S over 30–70 kgf/cm²",
        100.0 * (spread.1 - spread.0),
        "%",
    );
    page.plots(&[("supply_pressure", &plot)])?;
    page.table(
        &[
            "supply",
            "flow gain [L/min/mA]",
            "gain / √(p_S/70) relative to 70",
            "null shift [mA]",
        ],
        &rows,
    );
    Ok(())
}
