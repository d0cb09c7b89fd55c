//! The SVG chart of `cdts compare --svg`: multiplications per kernel for each algebra, one panel
//! per backend, on a logarithmic axis (the kernels span four orders of magnitude). Plain SVG text.

use super::{algebra_names, Report};
use cdts_algebra::Backend;
use std::fmt::Write as _;

const COLORS: [&str; 6] = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"];
const ROW: f64 = 22.0;
const LEFT: f64 = 150.0;
const WIDTH: f64 = 420.0;

fn log_position(x: f64, decades: (f64, f64)) -> f64 {
    let (lo, hi) = decades;
    ((x.max(1.0).log10() - lo) / (hi - lo)).clamp(0.0, 1.0) * WIDTH
}

/// The chart as an SVG document.
pub fn svg(report: &Report) -> String {
    let kernels: Vec<&String> = report.keys().collect();
    let algebras = algebra_names(report);
    // The algebras' bars share a row: 6 px each for three.
    let bar = 18.0 / algebras.len().max(1) as f64;
    let counts = |k: &str, a: &str, b: &str| -> Option<u64> { report.get(k)?.get(a)?.as_ref()?.get(b).map(|e| e.mul) };
    let max = kernels
        .iter()
        .flat_map(|k| algebras.iter().flat_map(move |a| Backend::ALL.map(|b| counts(k, a, b.name()))))
        .flatten()
        .max()
        .unwrap_or(10) as f64;
    let decades = (1.0, max.log10().ceil().max(2.0));
    let panel_height = kernels.len() as f64 * ROW + 40.0;
    let (width, height) = (2.0 * (LEFT + WIDTH + 30.0), panel_height + 70.0);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="11">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{}" y="18" font-size="14" text-anchor="middle">Multiplications per call, counted by running the code (log scale)</text>"#,
        width / 2.0
    );
    for (p, backend) in Backend::ALL.iter().enumerate() {
        let x0 = p as f64 * (LEFT + WIDTH + 30.0) + LEFT;
        let y0 = 50.0;
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" font-size="13" text-anchor="middle">{} backend</text>"#,
            x0 + WIDTH / 2.0,
            y0 - 12.0,
            backend.name()
        );
        for d in (decades.0 as i32)..=(decades.1 as i32) {
            let x = x0 + log_position(10f64.powi(d), decades);
            let _ = writeln!(
                s,
                r##"<line x1="{x:.1}" y1="{y0}" x2="{x:.1}" y2="{:.1}" stroke="#ddd"/>"##,
                y0 + panel_height - 40.0
            );
            let _ = writeln!(
                s,
                r#"<text x="{x:.1}" y="{:.1}" text-anchor="middle">1e{d}</text>"#,
                y0 + panel_height - 26.0
            );
        }
        for (i, k) in kernels.iter().enumerate() {
            let y = y0 + i as f64 * ROW;
            let _ = writeln!(s, r#"<text x="{:.1}" y="{:.1}" text-anchor="end">{k}</text>"#, x0 - 6.0, y + 14.0);
            for (j, a) in algebras.iter().enumerate() {
                if let Some(n) = counts(k, a, backend.name()) {
                    let w = log_position(n as f64, decades);
                    let _ = writeln!(
                        s,
                        r#"<rect x="{x0:.1}" y="{:.1}" width="{w:.1}" height="{bar}" fill="{}"><title>{k} {a} {}: {n}</title></rect>"#,
                        y + 3.0 + j as f64 * bar,
                        COLORS[j % COLORS.len()],
                        backend.name()
                    );
                }
            }
        }
    }
    for (j, a) in algebras.iter().enumerate() {
        let x = LEFT + j as f64 * 90.0;
        let y = height - 14.0;
        let _ = writeln!(
            s,
            r#"<rect x="{x}" y="{}" width="12" height="12" fill="{}"/>"#,
            y - 10.0,
            COLORS[j % COLORS.len()]
        );
        let _ = writeln!(s, r#"<text x="{}" y="{y}">{}</text>"#, x + 16.0, a.to_uppercase());
    }
    s.push_str("</svg>\n");
    s
}
