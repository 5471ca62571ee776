//! The main job's demo: the NC feed axis of `target/fmu/NCAxis.ssp` —
//! ServoValve → FeedAxis → HydrostaticGuide — run through the FMI ABI with a
//! fixed-step Gauss-Seidel master in the SSD's component order. Couplings,
//! parameters and the default experiment come from the SSP, the file the fmpy
//! and libcosim runs load; every FMU instance records itself and the demo
//! adds an overview recording and prints a summary.

use crate::host::{fmu_dir, Param};
use crate::master::Master;
use crate::out::Output;
use crate::ssp;
use rerun::blueprint::{Blueprint, Grid, TimePanel, TimeSeriesView};
use std::path::Path;

/// The overview's series: (entity, model, variable, display factor).
/// The stretch at the run's end over which the table's rest position is
/// averaged [s]: ten periods of the paper's 100 Hz dither.
const REST_WINDOW: f64 = 0.1;

const SERIES: [(&str, &str, &str, f64); 7] = [
    ("x_table", "FeedAxis", "x_table", 1e3),
    ("x_ref", "FeedAxis", "x_ref", 1e3),
    ("following_error", "FeedAxis", "following_error", 1e6),
    ("i_cmd", "FeedAxis", "i_cmd", 1e3),
    ("H_film", "HydrostaticGuide", "H_film", 1e6),
    (
        "straightness_error",
        "HydrostaticGuide",
        "straightness_error",
        1e6,
    ),
    ("F_cut", "FeedAxis", "F_cut_total", 1.0),
];

fn overview() -> Blueprint {
    Blueprint::new(
        Grid::new([
            TimeSeriesView::new("position [mm]")
                .with_contents(["/demo/x_table", "/demo/x_ref"])
                .into(),
            TimeSeriesView::new("following error [um]")
                .with_origin("/demo/following_error")
                .into(),
            TimeSeriesView::new("valve current [mA]")
                .with_origin("/demo/i_cmd")
                .into(),
            TimeSeriesView::new("film thickness [um]")
                .with_origin("/demo/H_film")
                .into(),
            TimeSeriesView::new("straightness error [um]")
                .with_origin("/demo/straightness_error")
                .into(),
            TimeSeriesView::new("cutting force [N]")
                .with_origin("/demo/F_cut")
                .into(),
        ])
        .with_grid_columns(2),
    )
    .with_time_panel(TimePanel::new().with_timeline("sim_time"))
}

/// The demo on the system of `ssp` (default: the packaged NCAxis.ssp). The
/// summary reads the components by their FMU's model (FeedAxis,
/// HydrostaticGuide), whatever the SSD calls them.
pub fn run(out: &mut Output, ssp: Option<&Path>, sets: &[String]) -> Result<String, String> {
    // switching to one FMU's recording in the viewer shows its ready layout
    for model in ["ServoValve", "FeedAxis", "HydrostaticGuide"] {
        out.layout(model);
    }
    let ssp_path = ssp.map_or_else(|| fmu_dir().join("NCAxis.ssp"), Path::to_path_buf);
    if !ssp_path.exists() {
        return Err(format!("{}: no such SSP archive", ssp_path.display()));
    }
    let (sys, fmus) = ssp::load_with_fmus(&ssp_path)?;
    let recording = out.fmu_recording;
    let sets = crate::sets::ComponentSets::parse(&sys, &fmus, sets)?;
    let mut m = Master::start(&sys, &fmus, |name| {
        let mut params = if recording {
            vec![("rerun_recording".to_string(), Param::Str(out.part(name)))]
        } else {
            Vec::new()
        };
        params.extend(sets.of(name));
        params
    })?;
    let by_model = |model: &str| {
        fmus.iter().position(|f| f.md.model_name == model).ok_or_else(|| {
            format!(
                "{}: no component of model {model}: the demo's summary reads the feed axis and the guide",
                ssp_path.display()
            )
        })
    };
    let (axis, guide) = (by_model("FeedAxis")?, by_model("HydrostaticGuide")?);
    let own = out.viewer_stream("hydroservo-demo", Some(overview()))?;

    let h = m.h;
    let n = ((sys.stop - sys.start) / h).round() as usize;
    let p = |m: &mut Master, ci: usize, name: &str| m.insts[ci].get(name);
    let (x0, target, feed) = (
        p(&mut m, axis, "x0")?,
        p(&mut m, axis, "x_target")?,
        p(&mut m, axis, "feed_rate")?,
    );
    let (f_cut, t_cut) = (
        p(&mut m, axis, "F_cut_step")?,
        p(&mut m, axis, "t_cut_step")?,
    );
    let waviness = p(&mut m, guide, "waviness_amplitude")?;
    let v_ref = fmus[axis].vr("v_ref")?;
    let probes: Vec<(usize, u32)> = SERIES
        .iter()
        .map(|(_, model, v, _)| {
            let ci = by_model(model)?;
            Ok((ci, fmus[ci].vr(v)?))
        })
        .collect::<Result<_, String>>()?;

    let wall = std::time::Instant::now();
    let (mut e_cruise, mut n_cruise) = (0.0, 0);
    let (mut h_min, mut h_max) = (f64::MAX, f64::MIN);
    let (mut straight_cruise, mut straight, mut t_straight): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let mut x_max = f64::MIN;
    let mut times = Vec::with_capacity(n);
    let mut rows: Vec<[f64; 7]> = Vec::with_capacity(n);
    let mut cutting = false;
    for k in 0..n {
        let t = sys.start + k as f64 * h;
        m.step()?;
        let mut row = [0.0; 7];
        for (j, &(ci, vr)) in probes.iter().enumerate() {
            row[j] = m.insts[ci].get_vr(vr)?;
        }
        let [x, _, e, _, hf, se, f] = row;
        x_max = x_max.max(x);
        // the cut counts from the step in which it starts
        cutting |= f != 0.0;
        if (m.insts[axis].get_vr(v_ref)? - feed).abs() < 1e-9 && !cutting {
            e_cruise += e;
            n_cruise += 1;
        }
        if t > 0.5 {
            h_min = h_min.min(hf);
            h_max = h_max.max(hf);
            if !cutting {
                // waviness alone (the table moves over it), before the cut
                straight_cruise = straight_cruise.max(se.abs());
            } else if se.abs() > straight {
                straight = se.abs();
                t_straight = t + h;
            }
        }
        times.push(t + h);
        rows.push(row);
    }
    let wall = wall.elapsed().as_secs_f64();
    for (j, (entity, _, _, factor)) in SERIES.iter().enumerate() {
        let tc = rerun::TimeColumn::new_duration_secs("sim_time", times.iter().copied());
        let cols = rerun::Scalars::new(rows.iter().map(|r| r[j] * factor))
            .columns_of_unit_batches()
            .map_err(|e| e.to_string())?;
        own.send_columns(format!("/demo/{entity}"), [tc], cols)
            .map_err(|e| e.to_string())?;
    }
    own.flush_blocking().map_err(|e| e.to_string())?;
    m.finish()?;
    // where the table rests: the mean over the run's last REST_WINDOW (the
    // resolved valve's dither moves it by a few um at 100 Hz; a sample of
    // that ripple would depend on the dither's phase at the last step)
    let t_end = times.last().copied().unwrap_or(sys.start);
    let last: Vec<f64> = times
        .iter()
        .zip(&rows)
        .filter(|(t, _)| **t > t_end - REST_WINDOW)
        .map(|(_, r)| r[0])
        .collect();
    let final_x = last.iter().sum::<f64>() / last.len().max(1) as f64;
    let ripple =
        last.iter().fold(f64::MIN, |a, x| a.max(*x)) - last.iter().fold(f64::MAX, |a, x| a.min(*x));

    let mut s = format!(
        "NC positioning move {x0:.2} m -> {target:.2} m at {:.0} mm/s, {f_cut:.0} N cutting force from t = {t_cut} s ({})\n",
        feed * 1e3,
        ssp_path.file_name().and_then(|f| f.to_str()).unwrap_or("")
    );
    // positioning time: from the move's start until the table stays within 10 um
    // of where it comes to rest (under the cut that is short of the target: the
    // P loop needs a following error to hold the cutting force against leakage)
    let settled = rows
        .iter()
        .rposition(|r| (r[0] - final_x).abs() > 10e-6)
        .map_or(sys.start, |k| times[k]);
    s += &format!(
        "  positioning time {settled:.3} s (stays within 10 um of its rest position {:.4} mm)\n",
        final_x * 1e3
    );
    s += &format!(
        "  overshoot {:.2} um; final position error {:.2} um (mean over the last {:.1} s; the table's ripple there {:.2} um peak to peak)\n",
        (x_max - target).max(0.0) * 1e6,
        (target - final_x) * 1e6,
        REST_WINDOW,
        ripple.max(0.0) * 1e6
    );
    if n_cruise > 0 {
        s += &format!(
            "  steady following error {:.1} um (cruise, before the cut)\n",
            e_cruise / n_cruise as f64 * 1e6
        );
    }
    s += &format!(
        "  film thickness {:.2} .. {:.2} um\n",
        h_min * 1e6,
        h_max * 1e6
    );
    s += &format!(
        "  table straightness error over the {:.0} um guide waviness {:.2} um; peak {:.2} um at t = {t_straight:.3} s after the cut's vertical load step",
        waviness * 1e6,
        straight_cruise * 1e6,
        straight * 1e6
    );
    s += &format!(
        "\n  wall time {wall:.2} s for {:.0} s simulated ({:.3} s per simulated second, {})",
        n as f64 * h,
        wall / (n as f64 * h),
        if recording {
            "three FMUs recording"
        } else {
            "FMU recordings off"
        }
    );
    Ok(s)
}
