//! Time-series charts, drawn by plotters: panels stacked over one time axis, each with its
//! labelled y-axis (quantity and unit), a legend of its curves (every algebra that ran), its bound
//! line labelled, and the events (the lift's end, the pushes) marked and named. The same chart is
//! written as SVG (the result's figure) or as PNG (`cdts experiments --png`, for papers).
//!
//! Text is measured and, in PNGs, rasterised with DejaVu Sans embedded in the program (the
//! `dejavu` crate), never with the system's fonts: a chart is the same bytes on every machine.

use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};
use std::sync::Once;

/// One curve of a time-series chart.
#[derive(Clone, Debug)]
pub struct Curve {
    /// Legend label.
    pub label: String,
    /// CSS colour, `#rrggbb`.
    pub color: String,
    /// Dashed stroke.
    pub dashed: bool,
    /// `(t, y)` samples.
    pub points: Vec<(f64, f64)>,
}

/// A horizontal line at a bound, with what it bounds.
#[derive(Clone, Debug)]
pub struct Bound {
    /// Where (the panel's unit).
    pub value: f64,
    /// Its label in the legend ("limit 1 deg").
    pub label: String,
}

/// One panel: its y-axis label (quantity and unit), curves, an optional bound.
#[derive(Clone, Debug)]
pub struct Panel {
    /// Y-axis label, with the unit.
    pub label: String,
    /// Curves.
    pub curves: Vec<Curve>,
    /// A bound, drawn dotted and named in the legend.
    pub bound: Option<Bound>,
    /// A logarithmic y-axis (positive data spanning decades).
    pub log: bool,
}

/// A chart: a title, panels over a shared time axis (s), and vertical markers `(t, label)`.
#[derive(Clone, Debug, Default)]
pub struct Chart {
    /// The title, wrapped to the width.
    pub title: String,
    /// The panels, top to bottom.
    pub panels: Vec<Panel>,
    /// Events on the time axis.
    pub markers: Vec<(f64, String)>,
}

const WIDTH: u32 = 960;
const PANEL_HEIGHT: u32 = 230;
pub(crate) const TITLE_LINE: u32 = 24;
pub(crate) const FONT: &str = "sans-serif";

/// Registers the embedded font once per process (plotters' `ab_glyph` text).
pub(crate) fn embedded_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The only failure is a font that does not parse: the embedded one does.
        let _ = register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
    });
}

/// `#rrggbb` as a colour (black if malformed).
pub(crate) fn color(css: &str) -> RGBColor {
    let hex = css.trim_start_matches('#');
    let byte = |i: usize| hex.get(i..i + 2).and_then(|h| u8::from_str_radix(h, 16).ok()).unwrap_or(0);
    RGBColor(byte(0), byte(2), byte(4))
}

/// The title's lines, at most `width` characters each, broken at spaces.
pub(crate) fn wrap(title: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in title.split_whitespace() {
        match lines.last_mut() {
            Some(line) if line.chars().count() + 1 + word.chars().count() <= width => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    if lines.is_empty() {
        lines.push(String::new());
    }
    lines
}

/// A figure plotters draws: its size, and how it draws itself on any backend; written as SVG
/// (the result's figure) or as PNG (for papers).
pub trait Drawing {
    /// Width and height in pixels.
    fn size(&self) -> (u32, u32);

    /// Draws the figure on `root`.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>;

    /// The figure as an SVG document.
    fn svg(&self) -> String {
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, self.size()).into_drawing_area();
            // Drawing into a string fails only on a malformed figure; what was drawn stays.
            let _ = self.draw(&root).and_then(|()| root.present());
        }
        out
    }

    /// The figure as a PNG file at `path`.
    fn png(&self, path: &std::path::Path) -> Result<(), String> {
        let root = BitMapBackend::new(path, self.size()).into_drawing_area();
        self.draw(&root).and_then(|()| root.present()).map_err(|e| format!("{}: {e}", path.display()))
    }
}

/// Fills `root` white and writes `title` on it, wrapped at `width` characters in `size` points;
/// the height the title takes.
pub(crate) fn titled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    (width, size): (usize, u32),
) -> Result<u32, DrawingAreaErrorKind<DB::ErrorType>> {
    embedded_font();
    root.fill(&WHITE)?;
    let lines = wrap(title, width);
    for (k, line) in lines.iter().enumerate() {
        let y = 8 + k as i32 * TITLE_LINE as i32;
        root.draw(&Text::new(line.as_str(), (12, y), (FONT, size).into_font().color(&BLACK)))?;
    }
    Ok(16 + lines.len() as u32 * TITLE_LINE)
}

impl Chart {
    fn t_max(&self) -> f64 {
        let times = self.panels.iter().flat_map(|p| p.curves.iter().flat_map(|c| c.points.iter().map(|q| q.0)));
        times.filter(|t| t.is_finite()).fold(1e-9_f64, f64::max)
    }
}

impl Drawing for Chart {
    fn size(&self) -> (u32, u32) {
        let lines = wrap(&self.title, 90).len() as u32;
        (WIDTH, 16 + lines * TITLE_LINE + self.panels.len().max(1) as u32 * PANEL_HEIGHT + 40)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let top = titled(root, &self.title, (90, 19))?;
        let body = root.margin(top, 0, 0, 0);
        let areas = body.split_evenly((self.panels.len().max(1), 1));
        let t_max = self.t_max();
        for (k, (panel, area)) in self.panels.iter().zip(&areas).enumerate() {
            let last = k + 1 == self.panels.len();
            draw_panel(area, panel, (t_max, last), if k == 0 { &self.markers } else { &[] }, &self.markers)?;
        }
        Ok(())
    }
}

/// The panel's value range: its curves' finite values and its bound, zero included on a linear
/// axis, a little headroom.
fn range(panel: &Panel) -> (f64, f64) {
    let values =
        panel.curves.iter().flat_map(|c| c.points.iter().map(|p| p.1)).chain(panel.bound.as_ref().map(|b| b.value));
    let usable = |y: &f64| y.is_finite() && (!panel.log || *y > 0.0);
    let (lo, hi) = values.filter(usable).fold((f64::MAX, f64::MIN), |(lo, hi), y| (lo.min(y), hi.max(y)));
    if lo > hi {
        return if panel.log { (1e-3, 1.0) } else { (0.0, 1.0) };
    }
    if panel.log {
        (lo / 2.0, hi * 2.0)
    } else {
        let (lo, hi) = (lo.min(0.0), hi.max(lo.min(0.0) + 1e-12));
        (lo, hi + 0.08 * (hi - lo))
    }
}

/// One panel: axes, curves, the bound and the markers (named in the first panel).
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    (t_max, last): (f64, bool),
    named: &[(f64, String)],
    markers: &[(f64, String)],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (lo, hi) = range(panel);
    let mut builder = ChartBuilder::on(area);
    builder
        .margin_left(8)
        .margin_right(16)
        .margin_top(6)
        .x_label_area_size(if last { 40 } else { 22 })
        .y_label_area_size(78);
    if panel.log {
        let mut chart = builder.build_cartesian_2d(0.0..t_max, (lo..hi).log_scale())?;
        axes(&mut chart, panel, last)?;
        series(&mut chart, panel, (lo, hi), named, markers, t_max)
    } else {
        let mut chart = builder.build_cartesian_2d(0.0..t_max, lo..hi)?;
        axes(&mut chart, panel, last)?;
        series(&mut chart, panel, (lo, hi), named, markers, t_max)
    }
}

/// The grid and the axes, the y-axis named by the panel, the time axis under the last panel;
/// a logarithmic axis labelled by decades.
fn axes<'a, DB: DrawingBackend + 'a, Y: Ranged<ValueType = f64> + ValueFormatter<f64>>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<plotters::coord::types::RangedCoordf64, Y>>,
    panel: &Panel,
    last: bool,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let text = (FONT, 13).into_font();
    let decade = |v: &f64| format!("{v:.0e}");
    let mut mesh = chart.configure_mesh();
    mesh.y_desc(panel.label.as_str()).label_style(text.clone()).axis_desc_style(text).light_line_style(WHITE);
    if panel.log {
        mesh.y_label_formatter(&decade);
    }
    if last {
        mesh.x_desc("time (s)");
    }
    mesh.draw()
}

/// The curves, the bound, the markers and the legend of one panel.
fn series<'a, DB: DrawingBackend + 'a, Y: Ranged<ValueType = f64>>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<plotters::coord::types::RangedCoordf64, Y>>,
    panel: &Panel,
    (lo, hi): (f64, f64),
    named: &[(f64, String)],
    markers: &[(f64, String)],
    t_max: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let marker = RGBColor(214, 39, 40);
    for (t, _) in markers {
        chart.draw_series(DashedLineSeries::new([(*t, lo), (*t, hi)], 5, 4, marker.stroke_width(1)))?;
    }
    for (t, label) in named {
        let style = (FONT, 12).into_font().color(&marker);
        chart.draw_series(std::iter::once(Text::new(label.clone(), (*t + 0.02 * t_max, hi), style)))?;
    }
    // Earlier curves are drawn wider, so that curves that agree (the algebras do) all show.
    let n = panel.curves.len().max(1) as u32;
    for (i, curve) in panel.curves.iter().enumerate() {
        let width = 1 + (3 * (n - i as u32)).div_ceil(n);
        let style = color(&curve.color).stroke_width(width);
        let points =
            curve.points.iter().copied().filter(|p| p.0.is_finite() && p.1.is_finite() && (!panel.log || p.1 > 0.0));
        let drawn = if curve.dashed {
            chart.draw_series(DashedLineSeries::new(points, 7, 4, style))?
        } else {
            chart.draw_series(LineSeries::new(points, style))?
        };
        drawn.label(curve.label.as_str()).legend(move |(x, y)| PathElement::new([(x, y), (x + 22, y)], style));
    }
    if let Some(bound) = &panel.bound {
        let style = RGBColor(44, 160, 44).stroke_width(1);
        chart
            .draw_series(DashedLineSeries::new([(0.0, bound.value), (t_max, bound.value)], 2, 3, style))?
            .label(bound.label.as_str())
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 22, y)], style));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 12))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(150, 150, 150))
        .draw()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chart() -> Chart {
        let curve = |label: &str, color: &str, dashed| Curve {
            label: label.into(),
            color: color.into(),
            dashed,
            points: (0..50).map(|k| (k as f64 * 0.1, 1.0 + (k as f64 * 0.3).sin())).collect(),
        };
        Chart {
            title: "a chart whose title is long enough to be wrapped onto a second line rather than cut with an ellipsis at the edge".into(),
            panels: vec![
                Panel {
                    label: "tilt (deg)".into(),
                    curves: vec![curve("CGA", "#3a6fd8", false), curve("DQ", "#e08a1e", true)],
                    bound: Some(Bound { value: 1.5, label: "limit 1.5 deg".into() }),
                    log: false,
                },
                Panel { label: "error (mm, log)".into(), curves: vec![curve("PGA", "#2ca02c", true)], bound: None, log: true },
            ],
            markers: vec![(2.0, "push on the plate".into())],
        }
    }

    #[test]
    fn the_svg_has_the_axes_the_legend_the_bound_and_the_markers() {
        let svg = chart().svg();
        assert!(svg.starts_with("<svg"), "{}", &svg[..100]);
        for text in [
            "time (s)",
            "tilt (deg)",
            "error (mm, log)",
            "CGA",
            "DQ",
            "PGA",
            "limit 1.5 deg",
            "push on the plate",
            "wrapped",
            "ellipsis",
        ] {
            assert!(svg.contains(text), "no '{text}' in the chart");
        }
        assert!(!svg.contains('…'), "a title was cut");
        assert_eq!(svg, chart().svg(), "two drawings differ");
    }

    #[test]
    fn the_png_is_written_and_the_same_every_time() {
        let dir = std::env::temp_dir().join(format!("cdts-chart-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let (a, b) = (dir.join("a.png"), dir.join("b.png"));
        chart().png(&a).unwrap();
        chart().png(&b).unwrap();
        let (a, b) = (std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
        assert_eq!(&a[1..4], b"PNG");
        assert!(a == b, "two renderings differ");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn wrapping_keeps_every_word() {
        let lines = wrap("one two three four five six", 9);
        assert_eq!(lines, ["one two", "three", "four five", "six"]);
        assert!(chart().size().1 > 2 * PANEL_HEIGHT);
    }
}
