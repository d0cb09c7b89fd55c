//! The chart of `cdts compare --svg`: multiplications per kernel for each algebra, one panel per
//! backend, on a logarithmic axis (the kernels span four orders of magnitude), drawn by plotters
//! ([`cdts_experiments::bar_chart`]).

use super::{algebra_names, Report};
use cdts_algebra::Backend;
use cdts_experiments::bar_chart::{BarChart, BarPanel, BarSeries};
use cdts_experiments::chart::Drawing as _;

const COLORS: [&str; 6] = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"];

/// The chart of `report`: a panel per backend, a bar per kernel and algebra.
pub fn chart(report: &Report) -> BarChart {
    let kernels: Vec<&String> = report.keys().collect();
    let algebras = algebra_names(report);
    let counts =
        |k: &str, a: &str, b: &str| -> Option<f64> { report.get(k)?.get(a)?.as_ref()?.get(b).map(|e| e.mul as f64) };
    let panels = Backend::ALL
        .iter()
        .map(|backend| BarPanel {
            title: format!("{} backend", backend.name()),
            series: algebras
                .iter()
                .enumerate()
                .map(|(j, a)| BarSeries {
                    label: a.to_uppercase(),
                    color: COLORS[j % COLORS.len()].into(),
                    values: kernels.iter().map(|k| counts(k, a, backend.name())).collect(),
                })
                .collect(),
        })
        .collect();
    BarChart {
        title: "Multiplications per call, counted by running the code".into(),
        categories: kernels.iter().map(|k| k.to_string()).collect(),
        value_label: "multiplications per call (log scale)".into(),
        log: true,
        panels,
    }
}

/// The chart as an SVG document.
pub fn svg(report: &Report) -> String {
    chart(report).svg()
}
