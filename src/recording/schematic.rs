//! Animated 2D schematics drawn from a model's current values, as neutral
//! shapes (the sink turns them into Rerun primitives). Canvas units are mm;
//! displacements are exaggerated by the stated scales.

/// A filled rectangle.
#[derive(Clone, Debug, PartialEq)]
pub struct Rect {
    pub center: [f32; 2],
    pub half: [f32; 2],
    pub color: [u8; 4],
    pub label: String,
}

/// A polyline.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    pub points: Vec<[f32; 2]>,
    pub color: [u8; 4],
}

/// A flow arrow.
#[derive(Clone, Debug, PartialEq)]
pub struct Arrow {
    pub origin: [f32; 2],
    pub vector: [f32; 2],
    pub color: [u8; 4],
    pub label: String,
}

/// A free-standing text (drawn centred under `at`).
#[derive(Clone, Debug, PartialEq)]
pub struct Note {
    pub at: [f32; 2],
    pub text: String,
}

/// One frame of a schematic.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    pub rects: Vec<Rect>,
    pub lines: Vec<Line>,
    pub arrows: Vec<Arrow>,
    pub notes: Vec<Note>,
}

/// Static legend text shown with the schematic (the exaggeration scales).
pub fn legend(model: &str) -> &'static str {
    match model {
        "ServoValve" => "ServoValve schematic (mm). Flapper displacement ×300, armature rotation ×300, spool displacement ×30; nozzle colour = back pressure (blue 0 → red p_S); arrows = port flows (10 mm = 10 L/min).",
        "HydrostaticGuide" => "HydrostaticGuide schematic (mm). Heights and waviness ×200 (100 µm film = 20 mm), spool ×20; arrows = port and film flows (10 mm = 10 cm³/s); the red line is the standard straight surface under the nozzle.",
        "FeedAxis" => "FeedAxis schematic (mm). Positions ×0.4 (the 0.5 m stroke = 200 mm); chamber colour = pressure (blue 0 → red 70 kgf/cm²); arrows = valve flows (10 mm = 10 L/min).",
        _ => "",
    }
}

/// Where the short scale note sits in each schematic (inside its ready
/// layout's visual bounds, top left) [mm].
pub fn legend_anchor(model: &str) -> [f32; 2] {
    // the note is centred on its anchor: near the middle, so it is not cut
    match model {
        "FeedAxis" => [-60.0, -66.0],
        "HydrostaticGuide" => [15.0, -64.0],
        _ => [-10.0, -60.0],
    }
}

const GREY: [u8; 4] = [150, 150, 150, 255];
const DARK: [u8; 4] = [70, 70, 80, 255];
const STEEL: [u8; 4] = [120, 140, 170, 255];
const OIL: [u8; 4] = [230, 180, 60, 200];
const FLOW: [u8; 4] = [40, 160, 80, 255];

/// Blue (0) → red (1) for a pressure fraction.
fn pressure_color(fraction: f64) -> [u8; 4] {
    let f = fraction.clamp(0.0, 1.0);
    [(40.0 + 215.0 * f) as u8, 60, (255.0 - 215.0 * f) as u8, 255]
}

fn rect(c: [f64; 2], h: [f64; 2], color: [u8; 4], label: impl Into<String>) -> Rect {
    Rect {
        center: [c[0] as f32, c[1] as f32],
        half: [h[0] as f32, h[1] as f32],
        color,
        label: label.into(),
    }
}

fn line(points: &[[f64; 2]], color: [u8; 4]) -> Line {
    Line {
        points: points.iter().map(|p| [p[0] as f32, p[1] as f32]).collect(),
        color,
    }
}

fn note(at: [f64; 2], text: impl Into<String>) -> Note {
    Note {
        at: [at[0] as f32, at[1] as f32],
        text: text.into(),
    }
}

fn arrow(o: [f64; 2], v: [f64; 2], label: impl Into<String>) -> Arrow {
    Arrow {
        origin: [o[0] as f32, o[1] as f32],
        vector: [v[0] as f32, v[1] as f32],
        color: FLOW,
        label: label.into(),
    }
}

/// ServoValve: torque motor armature, flapper between its nozzles, spool in its bore, port flows.
pub fn valve(v: &dyn Fn(&str) -> f64) -> Scene {
    let (x, y, ps) = (v("x_flapper"), v("y_spool"), v("p_S").max(1.0));
    let gap = v("nozzle_gap_X");
    let lf = v("arm_lf").max(1e-6);
    let xs = x * 3e5; // ×300, m → mm
    let theta_s = x / lf * 300.0;
    let mut s = Scene::default();
    // torque motor: poles and the armature rotating about the pin at (0, 40)
    for (cx, cy) in [(-18.0, 46.0), (18.0, 46.0), (-18.0, 34.0), (18.0, 34.0)] {
        s.rects.push(rect([cx, cy], [4.0, 2.0], DARK, ""));
    }
    let (c, sn) = (theta_s.cos(), theta_s.sin());
    s.lines.push(line(
        &[[-16.0 * c, 40.0 - 16.0 * sn], [16.0 * c, 40.0 + 16.0 * sn]],
        STEEL,
    ));
    // flapper from the pin down to the nozzles
    s.lines.push(line(&[[0.0, 40.0], [xs, 10.0]], STEEL));
    // nozzles at ±(X·300) from the null flapper position
    let g = gap * 3e5;
    let (pl, pr) = (v("p_nozzle_left") / ps, v("p_nozzle_right") / ps);
    s.rects.push(rect(
        [-g - 3.0, 10.0],
        [3.0, 1.2],
        pressure_color(pl),
        format!("p0 {:.1} bar", pl * ps / 1e5),
    ));
    s.rects.push(rect(
        [g + 3.0, 10.0],
        [3.0, 1.2],
        pressure_color(pr),
        format!("p0' {:.1} bar", pr * ps / 1e5),
    ));
    // spool in its bore (y ×30)
    let ys = y * 3e4;
    s.rects.push(rect([0.0, -20.0], [34.0, 6.0], GREY, ""));
    s.rects.push(rect([ys, -20.0], [28.0, 4.5], STEEL, "spool"));
    // the value beside the bore, clear of the port flows under it
    s.notes.push(note(
        [-70.0, -20.0],
        format!("spool y {:.1} um", y * 1e6 + 0.0),
    ));
    for lx in [-22.0, 0.0, 22.0] {
        s.rects.push(rect([ys + lx, -20.0], [3.0, 5.5], DARK, ""));
    }
    // end faces carrying the nozzle back pressures
    s.rects
        .push(rect([-36.0, -20.0], [2.0, 6.0], pressure_color(pl), ""));
    s.rects
        .push(rect([36.0, -20.0], [2.0, 6.0], pressure_color(pr), ""));
    // ports and flows (10 mm per 10 L/min)
    let scale = 1.0 / (1e-3 / 60.0);
    let (qa, qb) = (v("Q_A") * scale, v("Q_B") * scale);
    s.rects.push(rect([-11.0, -29.0], [3.0, 2.0], OIL, "A"));
    s.rects.push(rect([11.0, -29.0], [3.0, 2.0], OIL, "B"));
    s.rects.push(rect([0.0, -11.0], [3.0, 2.0], OIL, "P"));
    s.arrows.push(arrow([-11.0, -31.0], [0.0, -qa], ""));
    s.arrows.push(arrow([11.0, -31.0], [0.0, -qb], ""));
    // the flows' numbers apart from each other (two labels at ±11 mm overlap)
    s.notes
        .push(note([-40.0, -34.0], format!("Q_A {:.2} L/min", qa)));
    s.notes
        .push(note([40.0, -34.0], format!("Q_B {:.2} L/min", qb)));
    s
}

/// HydrostaticGuide: the table on its film over the (wavy) guide, the nozzle over
/// the standard straight surface, the spool valve and the flows.
pub fn guide(v: &dyn Fn(&str) -> f64) -> Scene {
    let k = 2e5; // ×200, m → mm
    let (w, hf, z) = (v("w_surface"), v("H_film"), v("z_ref"));
    let p30 = v("P30").max(1.0);
    let guide_y = w * k;
    let table_bottom = guide_y + hf * k;
    let mut s = Scene::default();
    // guide and film
    s.rects.push(rect(
        [0.0, guide_y - 5.0],
        [70.0, 5.0],
        DARK,
        format!("guide w {:.2} um", w * 1e6),
    ));
    s.rects.push(rect(
        [0.0, guide_y + hf * k / 2.0],
        [50.0, (hf * k / 2.0).max(0.05)],
        OIL,
        format!("film H {:.2} um", hf * 1e6),
    ));
    // table with its pocket
    let p3 = v("P_pocket") / p30;
    s.rects.push(rect(
        [0.0, table_bottom + 12.0],
        [60.0, 12.0],
        STEEL,
        format!(
            "table h {:.2} um, P3 {:.3} kgf/cm2",
            v("h_table") * 1e6,
            v("P_pocket") / 98066.5
        ),
    ));
    s.rects.push(rect(
        [0.0, table_bottom + 2.0],
        [15.0, 2.0],
        pressure_color(p3 / 2.0),
        "",
    ));
    // standard straight surface below a bracket on the table, the nozzle gap X between
    let gap = v("x_gap") * k;
    let ref_y = table_bottom - 4.0 - gap;
    let ref_shift = z * k;
    s.lines
        .push(line(&[[66.0, ref_y], [96.0, ref_y]], [200, 60, 60, 255]));
    s.rects
        .push(rect([80.0, table_bottom + 6.0], [3.0, 6.0], STEEL, ""));
    s.rects
        .push(rect([80.0, table_bottom - 2.0], [2.0, 2.0], DARK, ""));
    // the gap's numbers beside the nozzle (a label in its 4 mm box is clipped)
    s.notes.push(note(
        [120.0, table_bottom + 2.0],
        format!("gap X {:.1} um", v("x_gap") * 1e6),
    ));
    s.notes.push(note(
        [120.0, ref_y - 4.0],
        format!("z_ref {:.2} um ({:.1} mm)", z * 1e6, ref_shift),
    ));
    // spool valve beside the table (opening Y0 + y, ×20)
    let y = v("y_spool") * 2e4;
    // above the pocket's port, so its label stays clear of the Q3 arrow
    s.rects
        .push(rect([-90.0, table_bottom + 30.0], [14.0, 4.0], GREY, ""));
    s.rects.push(rect(
        [-90.0 + y, table_bottom + 30.0],
        [10.0, 3.0],
        STEEL,
        "spool",
    ));
    s.notes.push(note(
        [-92.0, table_bottom + 20.0],
        // + 0.0: no "-0.0"
        format!("spool y {:.1} um", v("y_spool") * 1e6 + 0.0),
    ));
    // flows: 10 mm per 10 cm³/s
    let q = 1e6;
    s.arrows.push(arrow(
        [-76.0, table_bottom + 4.0],
        [v("Q_port") * q, 0.0],
        format!("Q3 {:.2} cm3/s", v("Q_port") * 1e6),
    ));
    let qf = v("Q_film") * q / 2.0;
    s.arrows
        .push(arrow([-50.0, guide_y + hf * k / 2.0], [-qf, 0.0], ""));
    s.arrows.push(arrow(
        [50.0, guide_y + hf * k / 2.0],
        [qf, 0.0],
        format!("Q4 {:.2} cm3/s", v("Q_film") * 1e6),
    ));
    s
}

/// FeedAxis: the cylinder with its piston and chambers, the table it drives, the flows.
pub fn axis(v: &dyn Fn(&str) -> f64) -> Scene {
    let k = 400.0; // m → mm ×0.4
    let stroke = v("stroke").max(1e-3) * k;
    let x = v("x_table") * k;
    let full = 70.0 * 98066.5;
    let mut s = Scene::default();
    let left = -stroke / 2.0 - 10.0;
    // barrel and chambers either side of the piston
    s.rects
        .push(rect([0.0, 0.0], [stroke / 2.0 + 12.0, 12.0], GREY, ""));
    let pa = v("p_A");
    let pb = v("p_B");
    let piston = left + 10.0 + x;
    s.rects.push(rect(
        [(left + piston) / 2.0, 0.0],
        [((piston - left) / 2.0).max(0.1), 10.0],
        pressure_color(pa / full),
        format!("p_A {:.1} bar", pa / 1e5),
    ));
    let right = stroke / 2.0 + 10.0;
    s.rects.push(rect(
        [(piston + right) / 2.0, 0.0],
        [((right - piston) / 2.0).max(0.1), 10.0],
        pressure_color(pb / full),
        format!("p_B {:.1} bar", pb / 1e5),
    ));
    s.rects.push(rect([piston, 0.0], [2.5, 10.0], STEEL, ""));
    // rod and table
    s.lines.push(line(&[[piston, 0.0], [piston, 22.0]], STEEL));
    s.rects.push(rect([piston, 30.0], [40.0, 8.0], STEEL, ""));
    // the table's state above it (a label under the box would cover the cylinder)
    s.notes.push(note(
        [piston, 50.0],
        format!(
            "x {:.2} mm  v {:.2} mm/s  error {:.1} um",
            v("x_table") * 1e3,
            v("v_table") * 1e3,
            v("following_error") * 1e6
        ),
    ));
    // guide under the table
    s.rects
        .push(rect([0.0, 20.0], [stroke / 2.0 + 50.0, 1.0], DARK, ""));
    // valve flows at the ports
    let q = 1.0 / (1e-3 / 60.0);
    s.arrows.push(arrow(
        [left, -16.0],
        [0.0, v("Q_A") * q],
        format!("Q_A {:.2} L/min", v("Q_A") * q),
    ));
    s.arrows.push(arrow(
        [right, -16.0],
        [0.0, v("Q_B") * q],
        format!("Q_B {:.2} L/min", v("Q_B") * q),
    ));
    s
}

/// Draws a scene from a lookup of the model's values by name.
pub type Draw = fn(&dyn Fn(&str) -> f64) -> Scene;

/// The schematic of a model, if it has one.
pub fn for_model(model: &str) -> Option<Draw> {
    match model {
        "ServoValve" => Some(valve),
        "HydrostaticGuide" => Some(guide),
        "FeedAxis" => Some(axis),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A schematic reads its values by name, and a name the model does not
    /// have would read 0.0 silently (a rename would leave a frozen drawing).
    /// Every name each drawing asks for must be a Real variable of its model.
    #[test]
    fn every_name_a_schematic_reads_is_a_real_variable_of_its_model() {
        use crate::variables::VarType;
        for entry in crate::registry::models() {
            let Some(draw) = for_model(entry.name) else {
                continue;
            };
            let asked = std::cell::RefCell::new(Vec::new());
            draw(&|n: &str| {
                asked.borrow_mut().push(n.to_string());
                1.0
            });
            let asked = asked.into_inner();
            assert!(asked.len() > 3, "{}: {asked:?}", entry.name);
            for n in &asked {
                assert!(
                    entry
                        .variables
                        .iter()
                        .any(|v| v.name == n && v.var_type() == VarType::Real),
                    "{} schematic reads '{n}', which is not a Real variable of the model",
                    entry.name
                );
            }
        }
    }

    #[test]
    fn valve_schematic_moves_with_the_state() {
        let at = |x: f64, y: f64| {
            move |n: &str| match n {
                "x_flapper" => x,
                "y_spool" => y,
                "p_S" => 7e6,
                "nozzle_gap_X" => 40e-6,
                "arm_lf" => 0.015,
                "p_nozzle_left" | "p_nozzle_right" => 3.5e6,
                _ => 0.0,
            }
        };
        let a = valve(&at(0.0, 0.0));
        let b = valve(&at(10e-6, 100e-6));
        // flapper tip ×300: 10 µm → 3 mm; spool ×30: 100 µm → 3 mm
        assert!((b.lines[1].points[1][0] - 3.0).abs() < 1e-4);
        let spool = |s: &Scene| {
            s.rects
                .iter()
                .find(|r| r.label.starts_with("spool"))
                .map(|r| r.center[0])
        };
        assert_eq!(spool(&a), Some(0.0));
        assert!((spool(&b).unwrap_or(0.0) - 3.0).abs() < 1e-4);
    }

    #[test]
    fn axis_schematic_moves_the_table_at_its_scale_and_colours_pressure() {
        let at = |x: f64, pa: f64| {
            move |n: &str| match n {
                "stroke" => 0.5,
                "x_table" => x,
                "p_A" => pa,
                "p_B" => 35.0 * 98066.5,
                "Q_A" => 1e-3 / 60.0,
                _ => 0.0,
            }
        };
        let table = |s: &Scene| s.rects[4].center[0];
        let (a, b) = (axis(&at(0.25, 0.0)), axis(&at(0.30, 70.0 * 98066.5)));
        // ×0.4: a 50 mm move is 20 mm on the canvas, and the note follows it
        assert!((table(&b) - table(&a) - 20.0).abs() < 1e-3);
        assert!((b.notes[0].at[0] - a.notes[0].at[0] - 20.0).abs() < 1e-3);
        assert!(b.notes[0].text.starts_with("x 300.00 mm"));
        // chamber A: blue at 0, red at 70 kgf/cm²
        let (ca, cb) = (a.rects[1].color, b.rects[1].color);
        assert!(ca[2] > ca[0] && cb[0] > cb[2], "{ca:?} {cb:?}");
        // 1 L/min into A: a 1 mm arrow
        assert!((a.arrows[0].vector[1] - 1.0).abs() < 1e-4);
    }
}
