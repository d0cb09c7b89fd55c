//! Horizontal bar charts, drawn by plotters as the time-series charts are ([`crate::chart`]):
//! panels side by side over one labelled value axis (linear or logarithmic), categories down the
//! side, one bar per series in each category, a legend of the series. `cdts compare` draws its
//! operation counts with it.

use crate::chart::{color, titled, wrap, Drawing, FONT, TITLE_LINE};
use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

/// One series: a bar in every category where it has a value.
#[derive(Clone, Debug)]
pub struct BarSeries {
    /// Legend label.
    pub label: String,
    /// CSS colour, `#rrggbb`.
    pub color: String,
    /// One value per category (`None`: no bar).
    pub values: Vec<Option<f64>>,
}

/// One panel: a title and its series over the chart's categories.
#[derive(Clone, Debug)]
pub struct BarPanel {
    /// Panel title.
    pub title: String,
    /// The series, drawn top to bottom within a category.
    pub series: Vec<BarSeries>,
}

/// A bar chart: a title, the categories, the value axis's label, the panels.
#[derive(Clone, Debug, Default)]
pub struct BarChart {
    /// The title, wrapped to the width.
    pub title: String,
    /// The categories, top to bottom.
    pub categories: Vec<String>,
    /// The value axis's label, with the unit.
    pub value_label: String,
    /// A logarithmic value axis (values spanning decades; values below 1 are drawn at 1).
    pub log: bool,
    /// The panels, left to right.
    pub panels: Vec<BarPanel>,
}

const PANEL_WIDTH: u32 = 560;
const ROW: u32 = 24;

impl BarChart {
    fn max_value(&self) -> f64 {
        let values = self.panels.iter().flat_map(|p| p.series.iter().flat_map(|s| s.values.iter().flatten()));
        values.copied().filter(|v| v.is_finite()).fold(1.0, f64::max)
    }
    fn draw_panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        panel: &BarPanel,
        top: f64,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let n = self.categories.len().max(1);
        let mut builder = ChartBuilder::on(area);
        builder.margin(10).caption(panel.title.as_str(), (FONT, 14)).x_label_area_size(40).y_label_area_size(150);
        if self.log {
            let mut chart = builder.build_cartesian_2d((1.0..top).log_scale(), 0.0..n as f64)?;
            self.axes(&mut chart, &|v: &f64| format!("{v:.0e}"))?;
            bars(&mut chart, panel, 1.0)
        } else {
            let mut chart = builder.build_cartesian_2d(0.0..top, 0.0..n as f64)?;
            self.axes(&mut chart, &|v: &f64| format!("{v}"))?;
            bars(&mut chart, panel, 0.0)
        }
    }

    /// The value axis labelled, the categories down the side (each at its row's centre: the
    /// axis puts a label every half row, the formatter names the centres).
    fn axes<'a, DB: DrawingBackend + 'a, X: Ranged<ValueType = f64> + ValueFormatter<f64>>(
        &self,
        chart: &mut ChartContext<'a, DB, Cartesian2d<X, RangedCoordf64>>,
        values: &dyn Fn(&f64) -> String,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let text = (FONT, 12).into_font();
        let names = |y: &f64| label_of(&self.categories, *y);
        chart
            .configure_mesh()
            .x_desc(self.value_label.as_str())
            .x_label_formatter(values)
            .y_labels(2 * self.categories.len() + 1)
            .y_label_formatter(&names)
            .label_style(text.clone())
            .axis_desc_style(text)
            .disable_y_mesh()
            .draw()
    }
}

impl Drawing for BarChart {
    fn size(&self) -> (u32, u32) {
        let lines = wrap(&self.title, 110).len() as u32;
        let width = PANEL_WIDTH * self.panels.len().max(1) as u32;
        (width, 16 + lines * TITLE_LINE + self.categories.len().max(1) as u32 * ROW + 130)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let title = titled(root, &self.title, (110, 17))?;
        let areas = root.margin(title, 0, 0, 0).split_evenly((1, self.panels.len().max(1)));
        let top = if self.log { 10f64.powf(self.max_value().log10().ceil().max(2.0)) } else { self.max_value() * 1.08 };
        for (panel, area) in self.panels.iter().zip(&areas) {
            self.draw_panel(area, panel, top)?;
        }
        Ok(())
    }
}

/// The panel's bars, from `bottom` (the axis's start), and the legend of its series.
fn bars<'a, DB: DrawingBackend + 'a, X: Ranged<ValueType = f64>>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, RangedCoordf64>>,
    panel: &BarPanel,
    bottom: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let k = panel.series.len().max(1) as f64;
    let n = panel.series.iter().map(|s| s.values.len()).max().unwrap_or(0);
    for (j, s) in panel.series.iter().enumerate() {
        let c = color(&s.color);
        // Category i is row n - 1 - i (top to bottom); the series share the row's middle 80 %.
        let (lo, hi) = (0.1 + 0.8 * j as f64 / k, 0.1 + 0.8 * (j + 1) as f64 / k);
        let rects = s.values.iter().enumerate().filter_map(|(i, v)| {
            let v = v.filter(|v| v.is_finite())?.max(bottom);
            let row = (n - 1 - i) as f64;
            Some(Rectangle::new([(bottom, row + 1.0 - hi), (v, row + 1.0 - lo)], c.filled()))
        });
        chart
            .draw_series(rects)?
            .label(s.label.as_str())
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], c.filled()));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .label_font((FONT, 12))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(150, 150, 150))
        .draw()
}

/// The category whose row holds `y` (rows top to bottom), for the axis labels.
fn label_of(categories: &[String], y: f64) -> String {
    let n = categories.len();
    let row = y.floor();
    if row < 0.0 || (y - row - 0.5).abs() > 0.26 {
        return String::new();
    }
    categories.get(n.saturating_sub(1 + row as usize)).cloned().unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bars_are_drawn_with_their_categories_axis_and_legend() {
        let series = |label: &str, color: &str, v: f64| BarSeries {
            label: label.into(),
            color: color.into(),
            values: vec![Some(v), None, Some(10.0 * v)],
        };
        let chart = BarChart {
            title: "multiplications per call".into(),
            categories: vec!["compose".into(), "log".into(), "jacobian".into()],
            value_label: "multiplications (log scale)".into(),
            log: true,
            panels: vec![BarPanel {
                title: "native backend".into(),
                series: vec![series("DQ", "#1f77b4", 48.0), series("CGA", "#d62728", 180.0)],
            }],
        };
        let svg = chart.svg();
        for text in ["compose", "jacobian", "multiplications (log scale)", "native backend", "\nDQ\n", "\nCGA\n", "1e3"]
        {
            assert!(svg.contains(text), "no '{text}' in the bar chart");
        }
        assert_eq!(label_of(&chart.categories, 2.5), "compose");
        assert_eq!(label_of(&chart.categories, 0.5), "jacobian");
        assert_eq!(label_of(&chart.categories, 1.0), "");
        assert_eq!(svg, chart.svg(), "two drawings differ");
    }
}
