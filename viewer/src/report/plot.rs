//! The reports' plots: x–y charts drawn by `plotters` into an SVG string
//! (inlined in the HTML; text is SVG `<text>`, so no font is needed here).

use plotters::coord::ranged1d::{AsRangedCoord, Ranged, ValueFormatter};
use plotters::prelude::*;

/// An axis range (from, to).
type Span = (f64, f64);

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Style {
    /// measured on the FMU
    Line,
    /// a reference: the paper, a theory, a limit
    Dashed,
    /// individual measured points
    Points,
}

/// One named series of (x, y) points.
#[derive(Clone, Debug)]
pub struct Series {
    /// the legend entry ("" = none)
    pub name: String,
    pub pts: Vec<(f64, f64)>,
    pub style: Style,
    /// palette index (default: the series' position)
    pub color: Option<usize>,
}

impl Series {
    pub fn new(name: impl Into<String>, pts: Vec<(f64, f64)>, style: Style) -> Series {
        Series {
            name: name.into(),
            pts,
            style,
            color: None,
        }
    }

    /// Draw in the palette's colour `k` (to pair a measurement with its theory).
    pub fn color(mut self, k: usize) -> Series {
        self.color = Some(k);
        self
    }
}

/// A chart: title, axis labels (with units), linear or logarithmic x.
#[derive(Clone, Debug, Default)]
pub struct Plot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub log_x: bool,
    pub series: Vec<Series>,
}

const COLORS: [RGBColor; 6] = [
    RGBColor(31, 100, 200),
    RGBColor(230, 120, 20),
    RGBColor(40, 160, 70),
    RGBColor(200, 40, 40),
    RGBColor(130, 80, 190),
    RGBColor(120, 120, 120),
];

impl Plot {
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Plot {
        Plot {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            ..Plot::default()
        }
    }

    pub fn log_x(mut self) -> Plot {
        self.log_x = true;
        self
    }

    pub fn with(mut self, s: Series) -> Plot {
        self.series.push(s);
        self
    }

    /// The data range over every finite point (x > 0 on a log axis), padded.
    fn ranges(&self) -> Result<(Span, Span), String> {
        let pts = || {
            self.series
                .iter()
                .flat_map(|s| s.pts.iter())
                .filter(|(x, y)| x.is_finite() && y.is_finite() && (!self.log_x || *x > 0.0))
        };
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for &(x, y) in pts() {
            (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
        }
        if x0 > x1 {
            return Err(format!("plot '{}': no finite points", self.title));
        }
        if x1 == x0 {
            (x0, x1) = (x0 - 0.5 * x0.abs().max(1.0), x1 + 0.5 * x1.abs().max(1.0));
        }
        if y1 == y0 {
            (y0, y1) = (
                y0 - 0.5 * y0.abs().max(1e-12),
                y1 + 0.5 * y1.abs().max(1e-12),
            );
        }
        let pad = 0.05 * (y1 - y0);
        let x = if self.log_x {
            (x0, x1)
        } else {
            let p = 0.02 * (x1 - x0);
            (x0 - p, x1 + p)
        };
        Ok((x, (y0 - pad, y1 + pad)))
    }

    /// The chart as an SVG document (`width` × `height` pixels).
    pub fn svg(&self, width: u32, height: u32) -> Result<String, String> {
        let ((x0, x1), (y0, y1)) = self.ranges()?;
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, (width, height)).into_drawing_area();
            root.fill(&WHITE).map_err(|e| e.to_string())?;
            if self.log_x {
                self.draw(&root, (x0..x1).log_scale(), y0..y1)?;
            } else {
                self.draw(&root, x0..x1, y0..y1)?;
            }
            root.present().map_err(|e| e.to_string())?;
        }
        Ok(out)
    }

    fn draw<X>(
        &self,
        root: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
        x: X,
        y: std::ops::Range<f64>,
    ) -> Result<(), String>
    where
        X: AsRangedCoord<Value = f64>,
        X::CoordDescType: Ranged<ValueType = f64> + ValueFormatter<f64>,
    {
        let err = |e: DrawingAreaErrorKind<_>| format!("plot '{}': {e}", self.title);
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, ("sans-serif", 17))
            .margin(12)
            .x_label_area_size(42)
            .y_label_area_size(64)
            .build_cartesian_2d(x, y)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .label_style(("sans-serif", 12))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(err)?;
        for (k, s) in self.series.iter().enumerate() {
            let c = COLORS[s.color.unwrap_or(k) % COLORS.len()];
            let pts = s
                .pts
                .iter()
                .copied()
                .filter(|(x, y)| x.is_finite() && y.is_finite() && (!self.log_x || *x > 0.0));
            let legend = move |(x, y): (i32, i32)| {
                PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
            };
            let anno = match s.style {
                Style::Line => chart.draw_series(LineSeries::new(pts, c.stroke_width(2))),
                Style::Dashed => {
                    chart.draw_series(DashedLineSeries::new(pts, 6, 4, c.stroke_width(2)))
                }
                Style::Points => chart.draw_series(pts.map(|p| Circle::new(p, 3, c.filled()))),
            }
            .map_err(err)?;
            if !s.name.is_empty() {
                anno.label(&s.name).legend(legend);
            }
        }
        chart
            .configure_series_labels()
            .label_font(("sans-serif", 12))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(180, 180, 180))
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(err)?;
        Ok(())
    }
}
