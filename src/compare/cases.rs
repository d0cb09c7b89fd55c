//! The configurations the precision of every kernel is measured at: random ones in the joint
//! limits of the built-in workcell, and the hard cases of the exp/log formulas and the point pair.

use super::kernels::Workcell;
use crate::rng::SplitMix;
use cdts_core::robot::{panda, Pose};
use cdts_core::workcell::{default_bases, ready_configuration, DEFAULT_EE_FRAME};
use nalgebra::{UnitQuaternion, Vector3};
use std::rc::Rc;

/// A workcell and a configuration of both arms.
#[derive(Clone, Debug)]
pub struct Case {
    /// `random`, `small_rotation`, `rotation_near_pi`, `stretched`, `ee_1mm_apart`.
    pub name: &'static str,
    /// The workcell (shared by the cases that use the same one).
    pub cell: Rc<Workcell>,
    /// `[q1; q2]`.
    pub q: Vec<f64>,
}

/// Arm 2 at arm 1's configuration, its base moved by `base2` relative to arm 1's: then
/// `Mr = F̃ B̃2 B1 F` is `B̃2 B1` conjugated by the arm's own motor, with the same rotation angle.
fn mirrored(name: &'static str, q1: &[f64], base2: Pose, perturbation: f64) -> Result<Case, String> {
    let model = panda(DEFAULT_EE_FRAME).map_err(|e| e.to_string())?;
    let b1 = default_bases()[0];
    let b2 = Pose { rotation: b1.rotation * base2.rotation, translation: b1.translation + base2.translation };
    let mut q: Vec<f64> = q1.iter().chain(q1).copied().collect();
    let last = q.len() - 1;
    q[last] += perturbation;
    Ok(Case { name, cell: Rc::new(Workcell { model, bases: [b1, b2] }), q })
}

/// The cases of a comparison: `random` random configurations of the built-in workcell, made one
/// at a time as they are visited (memory does not grow with their number), then the hard cases:
/// - `small_rotation`: a relative rotation of 1e-6 rad (arm 2 a copy of arm 1, 0.3 m aside, its
///   last joint turned by 1e-6);
/// - `rotation_near_pi`: a relative rotation of π - 1e-6 (arm 2's base turned by that about z);
/// - `stretched`: both arms straight up (`q = 0`, a singular configuration);
/// - `ee_1mm_apart`: the end effectors 1 mm apart (arm 2 a copy of arm 1 shifted by 1 mm).
pub struct Cases {
    random: usize,
    default: Rc<Workcell>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    hard: Vec<Case>,
}

impl Cases {
    /// Every case, the random ones first (the same sequence on every call).
    pub fn iter(&self) -> impl Iterator<Item = Case> + '_ {
        let mut rng = SplitMix(2026);
        let random = (0..self.random).map(move |_| Case {
            name: "random",
            cell: self.default.clone(),
            q: rng.configuration(&self.lower, &self.upper),
        });
        random.chain(self.hard.iter().cloned())
    }
}

/// The cases with `random` random configurations ([`Cases`]).
pub fn cases(random: usize) -> Result<Cases, String> {
    let model = panda(DEFAULT_EE_FRAME).map_err(|e| e.to_string())?;
    let default = Rc::new(Workcell { model: model.clone(), bases: default_bases() });
    let (lower, upper): (Vec<f64>, Vec<f64>) = {
        let (l, u) = (model.lower_limits(), model.upper_limits());
        (l.iter().chain(&l).copied().collect(), u.iter().chain(&u).copied().collect())
    };
    let ready = ready_configuration();
    let q1 = &ready[..7];
    let shift = |v: Vector3<f64>| Pose { translation: v, ..Pose::identity() };
    let turned = Pose {
        rotation: UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI - 1e-6),
        translation: Vector3::new(0.0, -0.8, 0.0),
    };
    let hard = vec![
        mirrored("small_rotation", q1, shift(Vector3::new(0.0, 0.3, 0.0)), 1e-6)?,
        mirrored("rotation_near_pi", q1, turned, 0.0)?,
        Case { name: "stretched", cell: default.clone(), q: vec![0.0; 14] },
        mirrored("ee_1mm_apart", q1, shift(Vector3::new(0.0, 1e-3, 0.0)), 0.0)?,
    ];
    Ok(Cases { random, default, lower, upper, hard })
}

/// The case names, in order (`random` first).
pub const CASE_NAMES: [&str; 5] = ["random", "small_rotation", "rotation_near_pi", "stretched", "ee_1mm_apart"];
