//! SVG figures in the spirit of the paper's: both arms drawn as chains of joint positions in
//! their initial (grey) and final configurations, with the target primitives, in an oblique and
//! a top view. Plain SVG text, no dependency.

use nalgebra::Vector3;
use std::fmt::Write as _;

/// Something drawn in a scene.
#[derive(Clone, Debug)]
pub enum Shape {
    /// A chain of points (an arm: base, joints, end effector).
    Arm {
        /// Positions from the base to the end effector.
        points: Vec<Vector3<f64>>,
        /// CSS colour.
        color: String,
        /// Dashed stroke.
        dashed: bool,
    },
    /// A marked point.
    Point {
        /// Position.
        at: Vector3<f64>,
        /// CSS colour.
        color: String,
    },
    /// A closed polyline (a circle, a plane patch).
    Polygon {
        /// Vertices.
        points: Vec<Vector3<f64>>,
        /// CSS colour.
        color: String,
        /// Filled (translucent) or outline only.
        filled: bool,
    },
    /// A segment (an axis, a line).
    Segment {
        /// Start.
        from: Vector3<f64>,
        /// End.
        to: Vector3<f64>,
        /// CSS colour.
        color: String,
    },
}

/// A titled scene with a legend.
#[derive(Clone, Debug, Default)]
pub struct Scene {
    /// Panel title.
    pub title: String,
    /// What is drawn.
    pub shapes: Vec<Shape>,
    /// Legend entries `(colour, label)`.
    pub legend: Vec<(String, String)>,
}

impl Scene {
    /// A scene with a title.
    pub fn new(title: impl Into<String>) -> Self {
        Scene { title: title.into(), ..Scene::default() }
    }

    /// Adds an arm.
    pub fn arm(&mut self, points: Vec<Vector3<f64>>, color: &str, dashed: bool) {
        self.shapes.push(Shape::Arm { points, color: color.into(), dashed });
    }

    /// Adds a legend entry.
    pub fn label(&mut self, color: &str, text: impl Into<String>) {
        self.legend.push((color.into(), text.into()));
    }

    /// Adds a circle as a polygon.
    pub fn circle(&mut self, center: &Vector3<f64>, normal: &Vector3<f64>, radius: f64, color: &str) {
        let (u, v) = basis(normal);
        let points = (0..72)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 72.0;
                center + (u * a.cos() + v * a.sin()) * radius
            })
            .collect();
        self.shapes.push(Shape::Polygon { points, color: color.into(), filled: false });
    }

    /// Adds a square patch of a plane, of side `size`, centred at `center`.
    pub fn plane(&mut self, center: &Vector3<f64>, normal: &Vector3<f64>, size: f64, color: &str) {
        let (u, v) = basis(normal);
        let h = size * 0.5;
        let points = [(-h, -h), (h, -h), (h, h), (-h, h)].iter().map(|(a, b)| center + u * *a + v * *b).collect();
        self.shapes.push(Shape::Polygon { points, color: color.into(), filled: true });
    }
}

/// Two unit vectors orthogonal to `normal`.
fn basis(normal: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let n = normal.try_normalize(1e-12).unwrap_or_else(Vector3::z);
    let helper = if n.x.abs() < 0.9 { Vector3::x() } else { Vector3::y() };
    let u = helper.cross(&n).normalize();
    (u, n.cross(&u))
}

/// A projection to the screen (u right, v up).
#[derive(Clone, Copy)]
enum View {
    /// From behind the robots, to their right and above (orthographic): the left arm on the left.
    Oblique,
    /// From above, the robots facing up the page: the left arm on the left.
    Top,
}

impl View {
    fn project(self, p: &Vector3<f64>) -> (f64, f64) {
        match self {
            View::Oblique => {
                // Looking along (1.6, 1.1, -0.9): from behind-right, above.
                let d = Vector3::new(1.6, 1.1, -0.9).normalize();
                let right = d.cross(&Vector3::z()).normalize();
                let up = right.cross(&d);
                (p.dot(&right), p.dot(&up))
            }
            View::Top => (-p.y, p.x),
        }
    }

    fn name(self) -> &'static str {
        match self {
            View::Oblique => "oblique view",
            View::Top => "top view (robots face up)",
        }
    }
}

fn all_points(scene: &Scene) -> Vec<Vector3<f64>> {
    scene
        .shapes
        .iter()
        .flat_map(|s| match s {
            Shape::Arm { points, .. } | Shape::Polygon { points, .. } => points.clone(),
            Shape::Point { at, .. } => vec![*at],
            Shape::Segment { from, to, .. } => vec![*from, *to],
        })
        .collect()
}

const PANEL: f64 = 420.0;
const MARGIN: f64 = 30.0;

fn draw_view(out: &mut String, scene: &Scene, view: View, x0: f64, y0: f64) {
    let pts: Vec<(f64, f64)> = all_points(scene).iter().map(|p| view.project(p)).collect();
    let (mut umin, mut umax, mut vmin, mut vmax) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (u, v) in &pts {
        umin = umin.min(*u);
        umax = umax.max(*u);
        vmin = vmin.min(*v);
        vmax = vmax.max(*v);
    }
    let span = (umax - umin).max(vmax - vmin).max(1e-6);
    let scale = (PANEL - 2.0 * MARGIN) / span;
    let (uc, vc) = (0.5 * (umin + umax), 0.5 * (vmin + vmax));
    let to_screen = |p: &Vector3<f64>| {
        let (u, v) = view.project(p);
        (x0 + PANEL * 0.5 + (u - uc) * scale, y0 + PANEL * 0.5 - (v - vc) * scale)
    };
    let _ = writeln!(
        out,
        "<rect x='{x0:.1}' y='{y0:.1}' width='{PANEL}' height='{PANEL}' fill='white' stroke='#ccc'/>\
         <text x='{:.1}' y='{:.1}' font-size='12' fill='#555'>{}</text>",
        x0 + 8.0,
        y0 + 16.0,
        view.name()
    );
    let path = |points: &[Vector3<f64>]| {
        points
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let (x, y) = to_screen(p);
                format!("{}{x:.1},{y:.1}", if i == 0 { "M" } else { " L" })
            })
            .collect::<String>()
    };
    for shape in &scene.shapes {
        match shape {
            Shape::Polygon { points, color, filled } => {
                let fill = if *filled { format!("fill='{color}' fill-opacity='0.18'") } else { "fill='none'".into() };
                let _ = writeln!(out, "<path d='{} Z' {fill} stroke='{color}' stroke-width='1.5'/>", path(points));
            }
            Shape::Segment { from, to, color } => {
                let _ = writeln!(out, "<path d='{}' stroke='{color}' stroke-width='2'/>", path(&[*from, *to]));
            }
            _ => {}
        }
    }
    for shape in &scene.shapes {
        match shape {
            Shape::Arm { points, color, dashed } => {
                let dash = if *dashed { " stroke-dasharray='6,4'" } else { "" };
                let _ = writeln!(
                    out,
                    "<path d='{}' fill='none' stroke='{color}' stroke-width='4' stroke-linejoin='round' stroke-linecap='round' opacity='0.85'{dash}/>",
                    path(points)
                );
                for (i, p) in points.iter().enumerate() {
                    let (x, y) = to_screen(p);
                    let r = if i + 1 == points.len() { 4.5 } else { 2.5 };
                    let _ = writeln!(out, "<circle cx='{x:.1}' cy='{y:.1}' r='{r}' fill='{color}'/>");
                }
                if let Some(base) = points.first() {
                    let (x, y) = to_screen(base);
                    let _ = writeln!(out, "<rect x='{:.1}' y='{:.1}' width='12' height='6' fill='#444'/>", x - 6.0, y);
                }
            }
            Shape::Point { at, color } => {
                let (x, y) = to_screen(at);
                let _ = writeln!(
                    out,
                    "<circle cx='{x:.1}' cy='{y:.1}' r='6' fill='none' stroke='{color}' stroke-width='2.5'/>"
                );
                let _ = writeln!(out, "<circle cx='{x:.1}' cy='{y:.1}' r='2' fill='{color}'/>");
            }
            _ => {}
        }
    }
}

/// An experiment's figure: the SVG, and the shapes of its scenes that are not arms (the targets,
/// which the 3-D page shows too).
#[derive(Clone, Debug, Default)]
pub struct Figure {
    /// The SVG document.
    pub svg: String,
    /// Points, polygons and segments of every scene, deduplicated.
    pub targets: Vec<cdts_view::Shape>,
    /// The time-series chart the SVG was drawn from, if the figure is one (its PNG on request).
    pub chart: Option<crate::chart::Chart>,
}

impl From<String> for Figure {
    fn from(svg: String) -> Self {
        Figure { svg, targets: Vec::new(), chart: None }
    }
}

impl From<crate::chart::Chart> for Figure {
    fn from(chart: crate::chart::Chart) -> Self {
        Figure { svg: chart.svg(), targets: Vec::new(), chart: Some(chart) }
    }
}

/// The shapes of `scenes` that are not arms, as the 3-D page draws them.
fn targets(scenes: &[Scene]) -> Vec<cdts_view::Shape> {
    let p = |v: &Vector3<f64>| [v.x, v.y, v.z];
    let mut out: Vec<cdts_view::Shape> = Vec::new();
    for shape in scenes.iter().flat_map(|s| &s.shapes) {
        let view = match shape {
            Shape::Arm { .. } => continue,
            Shape::Point { at, color } => cdts_view::Shape::point(p(at), color),
            Shape::Segment { from, to, color } => cdts_view::Shape::segment(p(from), p(to), color),
            Shape::Polygon { points, color, filled } => {
                cdts_view::Shape::polygon(points.iter().map(p).collect(), color, *filled)
            }
        };
        if !out.contains(&view) {
            out.push(view);
        }
    }
    out
}

/// The figure of scenes stacked vertically, each with an oblique and a top view side by side.
pub fn render(title: &str, scenes: &[Scene]) -> Figure {
    Figure { svg: render_svg(title, scenes), targets: targets(scenes), chart: None }
}

fn render_svg(title: &str, scenes: &[Scene]) -> String {
    let legend_height = 22.0;
    let panel_height = PANEL + 30.0 + legend_height * 3.0;
    let width = 2.0 * PANEL + 30.0;
    let height = 40.0 + panel_height * scenes.len() as f64;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "<svg xmlns='http://www.w3.org/2000/svg' width='{width}' height='{height}' viewBox='0 0 {width} {height}' font-family='sans-serif'>\
         <rect width='100%' height='100%' fill='#fafafa'/>\
         <text x='10' y='26' font-size='18' font-weight='bold'>{title}</text>"
    );
    for (k, scene) in scenes.iter().enumerate() {
        let y = 40.0 + k as f64 * panel_height;
        let _ = writeln!(out, "<text x='10' y='{:.1}' font-size='14'>{}</text>", y + 18.0, scene.title);
        draw_view(&mut out, scene, View::Oblique, 10.0, y + 26.0);
        draw_view(&mut out, scene, View::Top, 20.0 + PANEL, y + 26.0);
        for (i, (color, label)) in scene.legend.iter().enumerate() {
            let (lx, ly) =
                (10.0 + (i % 2) as f64 * (PANEL + 10.0), y + 26.0 + PANEL + 20.0 + (i / 2) as f64 * legend_height);
            let _ = writeln!(
                out,
                "<rect x='{lx:.1}' y='{:.1}' width='22' height='6' fill='{color}'/><text x='{:.1}' y='{ly:.1}' font-size='12'>{label}</text>",
                ly - 7.0,
                lx + 30.0
            );
        }
    }
    out.push_str("</svg>\n");
    out
}
