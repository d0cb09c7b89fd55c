//! The 3-D page's view of an experiment ([`cdts_view::View`]): one scene per solve, animated over
//! its iterations, or per time series, animated over time with the plate between the hands and
//! the pushes marked; the figure's targets in every frame.

use super::balance::{pushes, PushedBody, PUSH_DURATION};
use super::{bases, chains, Experiment};
use crate::error::ExperimentError;
use cdts_algebra::LogConvention;
use cdts_algebra::RigidMotion as _;
use cdts_core::robot::{panda, Pose};
use cdts_core::tasks::Evaluator as _;
use cdts_core::workcell::{two_pandas, DEFAULT_EE_FRAME};
use cdts_view::{pose_array, robot_shape, rounded, ArmPlacement, Frame, Marker, Shape};
use cdts_view::{View, ViewScene};
use nalgebra::Vector3;

/// Frames a page keeps per scene (the pages stay well under 2 MB).
pub use cdts_view::MAX_FRAMES;

type Dq = cdts_dq::DualQuaternion<f64>;

/// A point as the page takes it.
pub fn point(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// Arms' joint positions as a frame at `at`, with `shapes`; `q`, all arms' joint values one arm
/// after the other, places their meshes (empty: no meshes).
pub fn frame(at: f64, arms: &[Vec<Vector3<f64>>], q: &[f64], shapes: Vec<Shape>) -> Frame {
    let per_arm = q.len() / arms.len().max(1);
    let q = if per_arm == 0 { Vec::new() } else { q.chunks(per_arm).map(<[f64]>::to_vec).collect() };
    rounded(Frame { at, arms: arms.iter().map(|a| a.iter().map(point).collect()).collect(), shapes, q })
}

/// A scene's arms: Pandas (the view's robot 0) at `bases`.
pub fn pandas_at(bases: &[Pose]) -> Vec<ArmPlacement> {
    bases.iter().map(|b| ArmPlacement { robot: 0, base: pose_array(b) }).collect()
}

/// The view of `scenes` under `title`, with the Panda's shape for the scenes that place arms.
pub fn panda_view(title: String, scenes: Vec<ViewScene>) -> Result<View, ExperimentError> {
    let panda = panda(DEFAULT_EE_FRAME)?;
    Ok(View { title, scenes, robots: vec![robot_shape("Panda", &panda)], meshes: Vec::new() })
}

/// The view of `e`: its solves' iterations, or its time series.
pub fn of_experiment(e: &Experiment) -> Option<View> {
    let base_poses = cdts_core::workcell::default_bases();
    let mut scenes: Vec<ViewScene> = e
        .solves
        .iter()
        .filter(|s| !s.frames.is_empty())
        .map(|s| {
            // CGA's solves show their cooperative point pair X1 ∧ X2: the two end effectors.
            let pair = |arms: &[Vec<Vector3<f64>>; 2]| match (s.algebra.as_str(), arms[0].last(), arms[1].last()) {
                ("cga", Some(a), Some(b)) => {
                    vec![Shape::segment(point(a), point(b), "#17becf").labelled("cooperative point pair X1 ∧ X2")]
                }
                _ => Vec::new(),
            };
            let q = |k: usize| s.iterates.get(k).map_or(&[][..], Vec::as_slice);
            let frames = s.frames.iter().enumerate().map(|(k, arms)| frame(k as f64, arms, q(k), pair(arms))).collect();
            ViewScene {
                name: format!("{} ({})", s.variant, s.algebra),
                axis: "iteration".into(),
                frames,
                shapes: e.figure.targets.clone(),
                markers: Vec::new(),
                arms: pandas_at(&base_poses),
            }
            .thinned(MAX_FRAMES)
        })
        .collect();
    for s in &e.series {
        scenes.push(series_scene(s).ok()?.thinned(MAX_FRAMES));
    }
    if scenes.is_empty() {
        return None;
    }
    panda_view(format!("{}: {}", e.name, e.description), scenes).ok()
}

/// A `balance-plate` series: the arms at each step, the plate between the hands, the pushes.
fn series_scene(s: &super::balance::TimeSeries) -> Result<ViewScene, ExperimentError> {
    let arm = two_pandas::<Dq>(DEFAULT_EE_FRAME, LogConvention::Decoupled)?;
    let mut state = arm.state();
    let pushes = pushes();
    let mut frames = Vec::with_capacity(s.q.len());
    for (t, q) in s.time.iter().zip(&s.q) {
        arm.evaluate(q, &mut state)?;
        let arms = chains(&state, bases(&arm));
        let (p1, p2) = (state.arm1.ee.translation(), state.arm2.ee.translation());
        let mut shapes = vec![plate(&p1, &p2)];
        for p in pushes.iter().filter(|p| p.time <= *t && *t < p.time + PUSH_DURATION) {
            let at = match p.target {
                PushedBody::Link { arm: k, link } => {
                    let chain = if k == 0 { &arm.arm1 } else { &arm.arm2 };
                    let com = chain.model().joints[link - 1].inertial.map_or(Vector3::zeros(), |i| i.com);
                    let frame = if k == 0 { &state.arm1 } else { &state.arm2 }.frame(link - 1);
                    let (rotation, origin) = cdts_algebra::MotorChart::to_rotation_translation(&frame);
                    origin + rotation * com
                }
                PushedBody::Plate => (p1 + p2) * 0.5,
            };
            // An arrow 1 cm per newton, ending where the force acts.
            let force = Vector3::from(p.force) * 0.01;
            shapes.push(Shape::arrow(point(&(at - force)), point(&at), "#d62728").labelled("push (1 cm per N)"));
        }
        frames.push(frame(*t, &arms, q, shapes));
    }
    let markers = pushes.iter().map(|p| Marker { at: p.time, label: format!("push on {}", p.body) }).collect();
    Ok(ViewScene {
        name: format!("{} plant ({})", s.plant, s.algebra),
        axis: "time".into(),
        frames,
        shapes: Vec::new(),
        markers,
        arms: pandas_at(&arm.base_poses()),
    })
}

/// The plate held between the hands: 0.2 m wide, level across the grasp line.
pub fn plate(p1: &Vector3<f64>, p2: &Vector3<f64>) -> Shape {
    let along = p2 - p1;
    let across = along.cross(&Vector3::z()).try_normalize(1e-12).unwrap_or_else(Vector3::x) * 0.1;
    let corners = [p1 + across, p2 + across, p2 - across, p1 - across];
    Shape::polygon(corners.iter().map(point).collect(), "#8c6d31", true).labelled("plate")
}
