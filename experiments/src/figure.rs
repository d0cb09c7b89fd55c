//! Figures in the spirit of the paper's: the arms drawn as chains of joint positions in their
//! initial (dashed) and final configurations, with the target primitives, in an oblique 3-D view
//! and a top view, both with axes in metres and a legend; drawn by plotters (as the time-series
//! charts, [`crate::chart`]), as SVG for the result and as PNG for papers.

use crate::chart::{color, titled, wrap, Drawing, FONT, TITLE_LINE};
use nalgebra::Vector3;
use plotters::coord::Shift;
use plotters::prelude::*;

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
    /// The scenes the SVG was drawn from, if the figure is one (its PNG on request).
    pub scenes: Option<SceneFigure>,
}

impl From<crate::chart::Chart> for Figure {
    fn from(chart: crate::chart::Chart) -> Self {
        Figure { svg: chart.svg(), chart: Some(chart), ..Figure::default() }
    }
}

impl Figure {
    /// The figure as a PNG file at `path`, when it was drawn by plotters (a chart or scenes).
    pub fn png(&self, path: &std::path::Path) -> Option<Result<(), String>> {
        match (&self.chart, &self.scenes) {
            (Some(chart), _) => Some(chart.png(path)),
            (None, Some(scenes)) => Some(scenes.png(path)),
            (None, None) => None,
        }
    }
}

/// The shapes of `scenes` that are not arms, as the 3-D page draws them, each labelled as its
/// scene's legend labels its colour.
fn targets(scenes: &[Scene]) -> Vec<cdts_view::Shape> {
    let p = |v: &Vector3<f64>| [v.x, v.y, v.z];
    let mut out: Vec<cdts_view::Shape> = Vec::new();
    for (scene, shape) in scenes.iter().flat_map(|s| s.shapes.iter().map(move |shape| (s, shape))) {
        let label = |color: &str| scene.legend.iter().find(|(c, _)| c == color).map_or("", |(_, l)| l.as_str());
        let view = match shape {
            Shape::Arm { .. } => continue,
            Shape::Point { at, color } => cdts_view::Shape::point(p(at), color).labelled(label(color)),
            Shape::Segment { from, to, color } => {
                cdts_view::Shape::segment(p(from), p(to), color).labelled(label(color))
            }
            Shape::Polygon { points, color, filled } => {
                cdts_view::Shape::polygon(points.iter().map(p).collect(), color, *filled).labelled(label(color))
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
    let figure = SceneFigure { title: title.into(), scenes: scenes.to_vec() };
    Figure { svg: figure.svg(), targets: targets(scenes), scenes: Some(figure), chart: None }
}

/// Scenes under a title, as plotters draws them.
#[derive(Clone, Debug, Default)]
pub struct SceneFigure {
    /// The title, wrapped to the width.
    pub title: String,
    /// The scenes, top to bottom.
    pub scenes: Vec<Scene>,
}

const WIDTH: u32 = 960;
const ROW_TITLE: u32 = 26;
const PANEL: u32 = 470;
const LEGEND_LINE: u32 = 20;

impl SceneFigure {
    fn row_height(scene: &Scene) -> u32 {
        ROW_TITLE + PANEL + LEGEND_LINE * (scene.legend.len().div_ceil(2) as u32) + 10
    }
}

impl Drawing for SceneFigure {
    fn size(&self) -> (u32, u32) {
        let rows: u32 = self.scenes.iter().map(Self::row_height).sum();
        (WIDTH, 16 + wrap(&self.title, 90).len() as u32 * TITLE_LINE + rows)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let mut top = titled(root, &self.title, (90, 19))?;
        for scene in &self.scenes {
            let height = Self::row_height(scene);
            let row = root.margin(top, 0, 0, 0).shrink((0, 0), (WIDTH, height));
            draw_row(&row, scene)?;
            top += height;
        }
        Ok(())
    }
}

/// One scene: its title, the oblique and the top view, the legend under them.
fn draw_row<DB: DrawingBackend>(
    row: &DrawingArea<DB, Shift>,
    scene: &Scene,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    row.draw(&Text::new(scene.title.as_str(), (12, 4), (FONT, 15).into_font().color(&BLACK)))?;
    let panels = row.margin(ROW_TITLE, 0, 0, 0);
    let (oblique, top) = panels.shrink((0, 0), (WIDTH, PANEL)).split_horizontally(WIDTH / 2);
    let cube = Cube::around(&scene.points());
    draw_oblique(&oblique, scene, &cube)?;
    draw_top(&top, scene, &cube)?;
    for (i, (css, label)) in scene.legend.iter().enumerate() {
        let x = 14 + (i % 2) as i32 * (WIDTH as i32 / 2);
        let y = (ROW_TITLE + PANEL + 4 + (i / 2) as u32 * LEGEND_LINE) as i32;
        let c = color(css);
        row.draw(&Rectangle::new([(x, y + 4), (x + 22, y + 10)], c.filled()))?;
        row.draw(&Text::new(label.as_str(), (x + 30, y), (FONT, 13).into_font().color(&BLACK)))?;
    }
    Ok(())
}

/// The smallest cube (equal spans, so that both views keep lengths) around the points, with a
/// margin.
struct Cube {
    center: Vector3<f64>,
    half: f64,
}

impl Cube {
    fn around(points: &[Vector3<f64>]) -> Cube {
        let finite: Vec<&Vector3<f64>> = points.iter().filter(|p| p.iter().all(|x| x.is_finite())).collect();
        if finite.is_empty() {
            return Cube { center: Vector3::new(0.0, 0.0, 0.5), half: 0.6 };
        }
        let lo = finite.iter().fold(Vector3::repeat(f64::MAX), |m, p| m.inf(p));
        let hi = finite.iter().fold(Vector3::repeat(f64::MIN), |m, p| m.sup(p));
        Cube { center: (lo + hi) * 0.5, half: 0.55 * (hi - lo).max().max(0.1) }
    }

    fn range(&self, axis: usize) -> std::ops::Range<f64> {
        (self.center[axis] - self.half)..(self.center[axis] + self.half)
    }
}

impl Scene {
    fn points(&self) -> Vec<Vector3<f64>> {
        self.shapes
            .iter()
            .flat_map(|s| match s {
                Shape::Arm { points, .. } | Shape::Polygon { points, .. } => points.clone(),
                Shape::Point { at, .. } => vec![*at],
                Shape::Segment { from, to, .. } => vec![*from, *to],
            })
            .collect()
    }
}

/// Draws `scene`'s shapes through `to`, which maps a world point to the chart's coordinates.
fn draw_shapes<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    scene: &Scene,
    to: impl Fn(&Vector3<f64>) -> CT::From,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>
where
    CT::From: Clone + 'static,
{
    for shape in &scene.shapes {
        match shape {
            Shape::Polygon { points, color: css, filled } => {
                let c = color(css);
                if *filled {
                    chart.draw_series(std::iter::once(Polygon::new(
                        points.iter().map(&to).collect::<Vec<_>>(),
                        c.mix(0.18),
                    )))?;
                }
                let mut ring: Vec<CT::From> = points.iter().map(&to).collect();
                ring.extend(ring.first().cloned());
                chart.draw_series(std::iter::once(PathElement::new(ring, c.stroke_width(2))))?;
            }
            Shape::Segment { from, to: end, color: css } => {
                chart.draw_series(std::iter::once(PathElement::new(
                    vec![to(from), to(end)],
                    color(css).stroke_width(2),
                )))?;
            }
            _ => {}
        }
    }
    for shape in &scene.shapes {
        match shape {
            Shape::Arm { points, color: css, dashed } => {
                let style = color(css).mix(0.9).stroke_width(4);
                let path: Vec<CT::From> = points.iter().map(&to).collect();
                if *dashed {
                    chart.draw_series(DashedLineSeries::new(path, 8, 5, style))?;
                } else {
                    chart.draw_series(std::iter::once(PathElement::new(path, style)))?;
                }
                let joints = points.iter().enumerate().map(|(i, p)| {
                    let r = if i + 1 == points.len() { 5 } else { 3 };
                    Circle::new(to(p), r, color(css).filled())
                });
                chart.draw_series(joints)?;
                if let Some(base) = points.first() {
                    chart.draw_series(std::iter::once(Circle::new(to(base), 7, RGBColor(68, 68, 68).filled())))?;
                }
            }
            Shape::Point { at, color: css } => {
                chart.draw_series(std::iter::once(Circle::new(to(at), 7, color(css).stroke_width(3))))?;
                chart.draw_series(std::iter::once(Circle::new(to(at), 2, color(css).filled())))?;
            }
            _ => {}
        }
    }
    Ok(())
}

/// A tick label in metres, to 0.1 m (never "-0.0").
fn metres(v: &f64) -> String {
    let tenths = (v * 10.0).round();
    format!("{:.1}", if tenths == 0.0 { 0.0 } else { tenths / 10.0 })
}

/// The oblique view: a 3-D chart with x, y and z axes in metres (plotters' vertical axis is its
/// second coordinate, so the world's (x, y, z) is drawn at (x, z, y)).
fn draw_oblique<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    scene: &Scene,
    cube: &Cube,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let mut chart = ChartBuilder::on(area).margin(14).caption("oblique view", (FONT, 13)).build_cartesian_3d(
        cube.range(0),
        cube.range(2),
        cube.range(1),
    )?;
    chart.with_projection(|mut p| {
        p.yaw = 0.85;
        p.pitch = 0.35;
        p.scale = 0.8;
        p.into_matrix()
    });
    let text = (FONT, 11).into_font();
    chart
        .configure_axes()
        .label_style(text.clone())
        .light_grid_style(RGBColor(232, 232, 232))
        .max_light_lines(4)
        .x_formatter(&metres)
        .y_formatter(&metres)
        .z_formatter(&metres)
        .draw()?;
    // Each axis named beside the middle of the edge that carries its ticks, outside the box.
    let (x, y, z) = (cube.range(0), cube.range(1), cube.range(2));
    let (mid, out) = (|r: &std::ops::Range<f64>| 0.5 * (r.start + r.end), 0.45 * cube.half);
    let name = |s: &'static str, at: (f64, f64, f64)| Text::new(s, at, (FONT, 13).into_font().color(&BLACK));
    chart.draw_series([
        name("x (m)", (mid(&x), z.start, y.end + out)),
        name("y (m)", (x.end + out, z.start, mid(&y))),
        name("z (m)", (x.end, z.end + 0.3 * out, y.start)),
    ])?;
    draw_shapes(&mut chart, scene, |p| (p.x, p.z, p.y))
}

/// The top view: looking down, the robots facing up the page (world x up, world y to the left),
/// both axes in metres at one scale.
fn draw_top<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    scene: &Scene,
    cube: &Cube,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    area.draw(&Text::new("top view (robots face up)", (WIDTH as i32 / 4 - 80, 6), (FONT, 13).into_font()))?;
    // One scale on both axes: the spans in proportion to the plotting area's sides.
    let (width, height) = area.dim_in_pixel();
    let (plot_w, plot_h) =
        (width.saturating_sub(2 * 14 + 48).max(1) as f64, height.saturating_sub(34 + 14 + 36).max(1) as f64);
    let (sx, sy) = (cube.half * (plot_w / plot_h).max(1.0), cube.half * (plot_h / plot_w).max(1.0));
    let (cx, cy) = (cube.center.x, cube.center.y);
    let mut chart = ChartBuilder::on(area)
        .margin(14)
        .margin_top(34)
        .x_label_area_size(36)
        .y_label_area_size(48)
        .build_cartesian_2d((cy + sx)..(cy - sx), (cx - sy)..(cx + sy))?;
    let text = (FONT, 12).into_font();
    chart
        .configure_mesh()
        .x_desc("y (m)")
        .y_desc("x (m)")
        .label_style(text.clone())
        .axis_desc_style(text)
        .light_line_style(RGBColor(240, 240, 240))
        .x_label_formatter(&metres)
        .y_label_formatter(&metres)
        .draw()?;
    draw_shapes(&mut chart, scene, |p| (p.y, p.x))
}
