//! # cdts-view: a self-contained 3-D page for a cdts result
//!
//! A [`View`] is what a page shows: one or more [`ViewScene`]s (a solve, a time series), each a
//! list of [`Frame`]s (the arms' joint positions at an iteration or an instant, and the shapes that
//! move with them) over static [`Shape`]s (the targets) with [`Marker`]s on the time axis (the
//! pushes). [`page`] writes it as one HTML file that opens offline from disk: the scene as JSON,
//! three.js (its npm release, bundled once by `view/js/build.sh` into `three.bundle.js`, MIT
//! licence in `three.LICENSE`) and this crate's `page.js`. With WebGL the page draws each robot
//! from its meshes ([`RobotShape`], placed from the frames' joint values) with a depth buffer,
//! a ground grid with its scale, world axes and a legend; without WebGL it falls back to its own
//! canvas drawing (capsules along the links, depth-sorted painting). Both orbit, zoom, play and
//! have a slider. `?scene=N&frame=M` in the page's address opens scene `N` (0-based, as the
//! selector lists them) at frame `M`.
//!
//! Result files of `cdts experiments` carry their view in a `"view"` field; `cdts view` and the
//! Python package's `cdts.view_page` turn any such file into its page.
//!
//! ```
//! use cdts_view::{page, Frame, Shape, View, ViewScene};
//!
//! let arm = vec![[0.0, 0.0, 0.0], [0.0, 0.0, 0.333], [0.1, 0.0, 0.6]];
//! let scene = ViewScene {
//!     name: "solve".into(),
//!     axis: "iteration".into(),
//!     frames: vec![Frame { at: 0.0, arms: vec![arm], ..Frame::default() }],
//!     shapes: vec![Shape::point([0.3, 0.0, 0.4], "#d62728").labelled("target")],
//!     ..ViewScene::default()
//! };
//! let html = page(&View { title: "example".into(), scenes: vec![scene], ..View::default() });
//! assert!(html.starts_with("<!DOCTYPE html>") && html.contains("\"example\""));
//! ```

use serde::{Deserialize, Serialize};

mod robot;
pub use robot::{built_in_meshes, check_pose, pose_array, robot_shape};
pub use robot::{ArmPlacement, JointShape, Mesh, MeshPart, PoseArray, RobotShape, IDENTITY};

/// Everything a page shows.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct View {
    /// The page's title.
    pub title: String,
    /// The scenes a selector switches between.
    pub scenes: Vec<ViewScene>,
    /// The robots the scenes' arms are ([`ViewScene::arms`]); none: the arms are drawn as
    /// capsules through their frames' points.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub robots: Vec<RobotShape>,
    /// The meshes the robots' parts name, each once: read when the page is written
    /// ([`View::with_meshes`]), absent from result files.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub meshes: Vec<Mesh>,
}

/// One animated scene: a solve over its iterations, or a time series.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct ViewScene {
    /// Shown in the selector.
    pub name: String,
    /// What a frame's `at` counts: `"iteration"` or `"time"` (seconds).
    pub axis: String,
    /// The frames, in order.
    pub frames: Vec<Frame>,
    /// Shapes shown in every frame (targets).
    pub shapes: Vec<Shape>,
    /// Marks on the time axis (pushes).
    pub markers: Vec<Marker>,
    /// Which robot each arm is and where it stands, when the frames carry joint values
    /// ([`Frame::q`]); empty: capsules through the frames' points.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub arms: Vec<ArmPlacement>,
}

/// One instant.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Frame {
    /// The iteration or the time.
    pub at: f64,
    /// Each arm's points from its base through its joints to the end effector (m).
    pub arms: Vec<Vec<[f64; 3]>>,
    /// Shapes of this frame only (a plate, a cooperative primitive, a push).
    pub shapes: Vec<Shape>,
    /// Each arm's joint values (rad, m), when the scene places robots ([`ViewScene::arms`]).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub q: Vec<Vec<f64>>,
}

/// A mark on the time axis.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Marker {
    /// Where (same unit as the frames' `at`).
    pub at: f64,
    /// What happens there.
    pub label: String,
}

/// A geometric shape in world coordinates (m).
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Shape {
    /// `"point"`, `"segment"`, `"polyline"` (open), `"polygon"` (closed), `"sphere"` or `"arrow"`.
    pub kind: String,
    /// The points (one for a point or sphere, two for a segment or arrow).
    pub points: Vec<[f64; 3]>,
    /// A sphere's radius.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub radius: f64,
    /// CSS colour.
    pub color: String,
    /// A polygon filled (translucent) rather than outlined.
    #[serde(default, skip_serializing_if = "is_false")]
    pub filled: bool,
    /// What it is, for the legend (shapes of one colour and label share a line).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub label: String,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

fn is_false(x: &bool) -> bool {
    !*x
}

/// A coordinate rounded to 0.1 mm (the pages' resolution; it keeps them small).
pub fn round(p: [f64; 3]) -> [f64; 3] {
    p.map(|x| (x * 1e4).round() / 1e4)
}

impl Shape {
    fn new(kind: &str, points: Vec<[f64; 3]>, color: &str) -> Self {
        Shape {
            kind: kind.into(),
            points: points.into_iter().map(round).collect(),
            color: color.into(),
            ..Shape::default()
        }
    }

    /// A marked point.
    pub fn point(at: [f64; 3], color: &str) -> Self {
        Shape::new("point", vec![at], color)
    }

    /// A segment.
    pub fn segment(from: [f64; 3], to: [f64; 3], color: &str) -> Self {
        Shape::new("segment", vec![from, to], color)
    }

    /// An arrow (a push) from `from` to `to`.
    pub fn arrow(from: [f64; 3], to: [f64; 3], color: &str) -> Self {
        Shape::new("arrow", vec![from, to], color)
    }

    /// A closed polygon, outlined or filled.
    pub fn polygon(points: Vec<[f64; 3]>, color: &str, filled: bool) -> Self {
        Shape { filled, ..Shape::new("polygon", points, color) }
    }

    /// A sphere.
    pub fn sphere(center: [f64; 3], radius: f64, color: &str) -> Self {
        Shape { radius, ..Shape::new("sphere", vec![center], color) }
    }

    /// This shape with a legend label.
    pub fn labelled(self, label: &str) -> Self {
        Shape { label: label.into(), ..self }
    }

    /// The circle of `center`, unit `normal` and `radius` as a closed 64-gon.
    pub fn circle(center: [f64; 3], normal: [f64; 3], radius: f64, color: &str) -> Self {
        let (u, v) = orthonormal(normal);
        let points = (0..64)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 64.0;
                let (c, s) = (a.cos() * radius, a.sin() * radius);
                [0, 1, 2].map(|i| center[i] + c * u[i] + s * v[i])
            })
            .collect();
        Shape::polygon(points, color, false)
    }
}

/// Two unit vectors orthogonal to `n` and to each other.
fn orthonormal(n: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let norm = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt().max(f64::MIN_POSITIVE);
    let n = n.map(|x| x / norm);
    let helper = if n[0].abs() < 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 1.0, 0.0] };
    let cross =
        |a: [f64; 3], b: [f64; 3]| [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let u = cross(n, helper);
    let l = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
    let u = u.map(|x| x / l);
    (u, cross(n, u))
}

impl ViewScene {
    /// Keeps at most `max` frames, evenly spread, the first and the last among them.
    pub fn thinned(mut self, max: usize) -> Self {
        let n = self.frames.len();
        if n > max && max >= 2 {
            // Frame k·(n-1)/(max-1) for k = 0..max: strictly increasing, as n > max.
            let mut next = 0;
            let frames = std::mem::take(&mut self.frames);
            self.frames = frames
                .into_iter()
                .enumerate()
                .filter(|(i, _)| {
                    let keep = next < max && *i == next * (n - 1) / (max - 1);
                    next += usize::from(keep);
                    keep
                })
                .map(|(_, f)| f)
                .collect();
        }
        self
    }
}

/// Rounds every arm point of `frame` to [`round`]'s resolution, and its joint values to 1e-5
/// (at a metre's reach, 0.01 mm).
pub fn rounded(mut frame: Frame) -> Frame {
    frame.arms.iter_mut().for_each(|a| a.iter_mut().for_each(|p| *p = round(*p)));
    frame.q.iter_mut().flatten().for_each(|x| *x = (*x * 1e5).round() / 1e5);
    frame
}

/// Frames a page keeps per scene: any result is thinned to this many (evenly spread, both ends
/// kept), so that a page stays small whatever the file holds.
pub const MAX_FRAMES: usize = 400;

impl Shape {
    /// Why this shape cannot be drawn, if it cannot: an unknown kind, the wrong number of points
    /// for its kind, a non-finite coordinate, or a negative or non-finite radius.
    pub fn check(&self) -> Result<(), String> {
        let n = self.points.len();
        let counts_ok = match self.kind.as_str() {
            "point" | "sphere" => n == 1,
            "segment" | "arrow" => n == 2,
            "polyline" => n >= 2,
            "polygon" => n >= 3,
            other => return Err(format!("unknown shape kind {other:?}")),
        };
        if !counts_ok {
            return Err(format!("a {} with {n} points", self.kind));
        }
        if !self.points.iter().flatten().all(|x| x.is_finite()) {
            return Err(format!("a {} with a non-finite coordinate", self.kind));
        }
        if !(self.radius.is_finite() && self.radius >= 0.0) {
            return Err(format!("a {} of radius {} (must be finite and not negative)", self.kind, self.radius));
        }
        Ok(())
    }
}

impl View {
    /// Why this view cannot be drawn, if it cannot: no frames, or a frame, arm point or shape
    /// that [`Shape::check`] or finiteness refuses. The message names the scene and frame.
    pub fn check(&self) -> Result<(), String> {
        if self.scenes.iter().all(|s| s.frames.is_empty()) {
            return Err("its \"view\" has no frames".into());
        }
        for m in &self.meshes {
            m.check()?;
        }
        for (k, r) in self.robots.iter().enumerate() {
            r.check().map_err(|e| format!("robot {k} ({:?}), {e}", r.name))?;
        }
        for (i, scene) in self.scenes.iter().enumerate() {
            let at = |what: &str, e: String| format!("scene {i} ({:?}), {what}: {e}", scene.name);
            self.check_arms(scene).map_err(|e| at("arms", e))?;
            for (k, s) in scene.shapes.iter().enumerate() {
                s.check().map_err(|e| at(&format!("shape {k}"), e))?;
            }
            if let Some(m) = scene.markers.iter().position(|m| !m.at.is_finite()) {
                return Err(at(&format!("marker {m}"), "a non-finite position".into()));
            }
            for (f, frame) in scene.frames.iter().enumerate() {
                if !frame.at.is_finite() || !frame.arms.iter().flatten().flatten().all(|x| x.is_finite()) {
                    return Err(at(&format!("frame {f}"), "a non-finite number".into()));
                }
                for (k, s) in frame.shapes.iter().enumerate() {
                    s.check().map_err(|e| at(&format!("frame {f}, shape {k}"), e))?;
                }
            }
        }
        Ok(())
    }

    /// Why the robots of `scene` cannot be placed, if they cannot: a missing robot, a bad base,
    /// a frame whose joint values do not fit the arms.
    fn check_arms(&self, scene: &ViewScene) -> Result<(), String> {
        let mut dofs = Vec::with_capacity(scene.arms.len());
        for a in &scene.arms {
            let robot = self.robots.get(a.robot).ok_or(format!("robot {} does not exist", a.robot))?;
            check_pose(&a.base)?;
            dofs.push(robot.joints.len());
        }
        for (f, frame) in scene.frames.iter().enumerate() {
            let fits = frame.q.len() == dofs.len() && frame.q.iter().zip(&dofs).all(|(q, n)| q.len() == *n);
            if !scene.arms.is_empty() && !fits {
                return Err(format!("frame {f}: joint values do not fit arms of {dofs:?} joints"));
            }
            if !frame.q.iter().flatten().all(|x| x.is_finite()) {
                return Err(format!("frame {f}: a non-finite joint value"));
            }
        }
        Ok(())
    }

    /// This view with the meshes its robots' parts name, each read once by `read` (a file name
    /// to STL bytes; e.g. `cdts_core::robot::built_in_mesh` for the built-in Panda). A mesh that
    /// `read` does not know or that is not STL is left out, and the page draws its part not.
    pub fn with_meshes(mut self, read: &dyn Fn(&str) -> Option<Vec<u8>>) -> Self {
        for part in self.robots.iter().flat_map(|r| &r.parts) {
            if !self.meshes.iter().any(|m| m.name == part.mesh) {
                if let Some(mesh) = read(&part.mesh).and_then(|bytes| Mesh::from_stl(&part.mesh, &bytes)) {
                    self.meshes.push(mesh);
                }
            }
        }
        self
    }

    /// This view with every scene [thinned](ViewScene::thinned) to [`MAX_FRAMES`].
    pub fn thinned(mut self) -> Self {
        self.scenes = self.scenes.into_iter().map(|s| s.thinned(MAX_FRAMES)).collect();
        self
    }
}

/// A result file as far as a page needs it: its `"view"` (every other field is skipped).
#[derive(Clone, Debug, Default, Deserialize)]
pub struct ResultFile {
    /// The view, if the result has one.
    #[serde(default)]
    pub view: Option<View>,
}

/// A mesh source that knows no mesh: the pages draw capsules.
pub fn no_meshes(_: &str) -> Option<Vec<u8>> {
    None
}

/// The page of a result file's text (its `"view"` field), or why there is none: not JSON, no
/// view, or a view of the wrong shape ([`View::check`]). Scenes are thinned to [`MAX_FRAMES`];
/// the robots' meshes are read by `meshes` ([`View::with_meshes`]).
pub fn page_of_result(json: &str, meshes: &dyn Fn(&str) -> Option<Vec<u8>>) -> Result<String, String> {
    let result: ResultFile = serde_json::from_str(json).map_err(|e| {
        if e.is_data() && serde_json::from_str::<serde::de::IgnoredAny>(json).is_ok() {
            format!("its \"view\" is malformed: {e}")
        } else {
            format!("not a JSON result: {e}")
        }
    })?;
    page_of_view(result.view, meshes)
}

/// The page of a result's view ([`page_of_result`] after parsing).
pub fn page_of_view(view: Option<View>, meshes: &dyn Fn(&str) -> Option<Vec<u8>>) -> Result<String, String> {
    let view = view.ok_or(
        "the result has no \"view\" (written by `cdts experiments` and python/examples/balance_plate_mujoco.py)",
    )?;
    view.check()?;
    Ok(page(&view.thinned().with_meshes(meshes)))
}

/// The page of `view`: one self-contained HTML file. Every string of the view reaches the page
/// escaped for where it lands: the title as HTML text, the rest inside the embedded JSON, where
/// `<`, `>` and `&` are written `\u003c`, `\u003e`, `\u0026` (so no `</script>`, `<!--` or
/// `<script` can end or hide the data element); the script reads them with `textContent`.
pub fn page(view: &View) -> String {
    let json = serde_json::to_string(view).unwrap_or_else(|_| "{}".into());
    let title = html_text(&view.title);
    let data = script_json(&json);
    let values = [("TITLE", &*title), ("STYLE", STYLE), ("THREE", THREE), ("SCRIPT", SCRIPT), ("DATA", &data)];
    fill(TEMPLATE, &values)
}

/// `text` as HTML character data: `&`, `<`, `>`, `"` and `'` as references.
fn html_text(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// JSON text safe inside a `<script>` element: JSON has `<`, `>` and `&` only inside strings,
/// where their `\u` escapes mean the same.
fn script_json(json: &str) -> String {
    json.replace('<', "\\u003c").replace('>', "\\u003e").replace('&', "\\u0026")
}

/// `template` with each `{{NAME}}` replaced by its value, in one pass: a value is never scanned
/// again, so a value holding `{{DATA}}` stays as it is. Unknown names are kept literally.
fn fill(template: &str, values: &[(&str, &str)]) -> String {
    let mut out = String::with_capacity(template.len() + values.iter().map(|(_, v)| v.len()).sum::<usize>());
    let mut rest = template;
    while let Some(start) = rest.find("{{") {
        out.push_str(&rest[..start]);
        let after = &rest[start + 2..];
        let field = after.find("}}").and_then(|end| {
            let name = &after[..end];
            values.iter().find(|(n, _)| *n == name).map(|(_, v)| (*v, end))
        });
        match field {
            Some((value, end)) => {
                out.push_str(value);
                rest = &after[end + 2..];
            }
            None => {
                out.push_str("{{");
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

const TEMPLATE: &str = include_str!("page.html");
const STYLE: &str = include_str!("page.css");
const SCRIPT: &str = include_str!("page.js");
/// three.js, bundled once (`view/js/build.sh`); the page's WebGL drawing.
const THREE: &str = include_str!("three.bundle.js");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_keeps_evenly_spread_frames_with_both_ends() {
        let scene = ViewScene {
            frames: (0..10).map(|k| Frame { at: k as f64, ..Frame::default() }).collect(),
            ..ViewScene::default()
        };
        let at: Vec<f64> = scene.clone().thinned(4).frames.iter().map(|f| f.at).collect();
        assert_eq!(at, [0.0, 3.0, 6.0, 9.0]);
        assert_eq!(scene.clone().thinned(10).frames.len(), 10);
        assert_eq!(scene.thinned(1).frames.len(), 10);
    }

    #[test]
    fn filling_is_one_pass_and_strings_are_escaped() {
        assert_eq!(fill("a{{X}}b{{Y}}c{{Z}}", &[("X", "{{Y}}"), ("Y", "<")]), "a{{Y}}b<c{{Z}}");
        let hostile = "</script><!--<script>{{DATA}}<img src=x onerror=alert(1)>&";
        let view = View { title: hostile.into(), ..View::default() };
        let html = page(&view);
        let data_start = html.find("id=\"view-data\">").unwrap();
        let data = &html[data_start + 15..html[data_start..].find("</script>").unwrap() + data_start];
        assert!(!data.contains('<') && !data.contains('>') && !data.contains('&'), "{data}");
        assert_eq!(html.matches("<script").count(), 3, "only the page's own three script elements");
        assert!(html.contains("<title>&lt;/script&gt;&lt;!--&lt;script&gt;{{DATA}}&lt;img"));
        let parsed: View = serde_json::from_str(data).unwrap();
        assert_eq!(parsed.title, hostile);
    }

    #[test]
    fn meshes_are_read_once_each_and_unknown_ones_left_out() {
        let model = cdts_core::robot::panda("panda_hand_tcp").unwrap();
        let mut robot = robot_shape("Panda", &model);
        robot.parts.push(MeshPart { mesh: "meshes/elsewhere.stl".into(), ..robot.parts[0].clone() });
        let view = View { robots: vec![robot], ..View::default() }.with_meshes(&built_in_meshes);
        // Ten built-in meshes (the finger serves both fingers); the unknown one is left out.
        assert_eq!(view.meshes.len(), 10);
        assert_eq!(view.meshes.iter().map(Mesh::triangle_count).sum::<usize>(), 8550);
        assert!(view.meshes.iter().all(|m| m.check().is_ok()));
        assert!(view.robots[0].check().is_ok());
    }

    #[test]
    fn shapes_that_cannot_be_drawn_are_refused() {
        let bad = [
            Shape::sphere([0.0; 3], -1.0, "red"),
            Shape::sphere([0.0; 3], f64::INFINITY, "red"),
            Shape::point([f64::NAN, 0.0, 0.0], "red"),
            Shape { kind: "segment".into(), points: vec![[0.0; 3]], ..Shape::default() },
            Shape { kind: "blob".into(), points: vec![[0.0; 3]], ..Shape::default() },
        ];
        for s in bad {
            assert!(s.check().is_err(), "{s:?}");
        }
        assert!(Shape::sphere([0.0; 3], 0.5, "red").check().is_ok());
    }
}
