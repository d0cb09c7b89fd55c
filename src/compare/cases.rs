//! The configurations the precision of every kernel is measured at: random ones in the joint
//! limits of the built-in workcell, and the hard cases of the exp/log formulas and the point pair.

use super::kernels::Workcell;
use crate::rng::SplitMix;
use cdts_core::robot::{panda, Pose};
use cdts_core::workcell::{default_bases, ready_configuration, DEFAULT_EE_FRAME};
use nalgebra::{UnitQuaternion, Vector3};

/// A workcell and a configuration of both arms.
#[derive(Clone, Debug)]
pub struct Case {
    /// `random`, `small_rotation`, `rotation_near_pi`, `stretched`, `ee_1mm_apart`.
    pub name: &'static str,
    /// The workcell.
    pub cell: Workcell,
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
    Ok(Case { name, cell: Workcell { model, bases: [b1, b2] }, q })
}

/// `random` random configurations, then the hard cases:
/// - `small_rotation`: a relative rotation of 1e-6 rad (arm 2 a copy of arm 1, 0.3 m aside, its
///   last joint turned by 1e-6);
/// - `rotation_near_pi`: a relative rotation of π - 1e-6 (arm 2's base turned by that about z);
/// - `stretched`: both arms straight up (`q = 0`, a singular configuration);
/// - `ee_1mm_apart`: the end effectors 1 mm apart (arm 2 a copy of arm 1 shifted by 1 mm).
pub fn cases(random: usize) -> Result<Vec<Case>, String> {
    let model = panda(DEFAULT_EE_FRAME).map_err(|e| e.to_string())?;
    let default = Workcell { model: model.clone(), bases: default_bases() };
    let (lower, upper): (Vec<f64>, Vec<f64>) = {
        let (l, u) = (model.lower_limits(), model.upper_limits());
        (l.iter().chain(&l).copied().collect(), u.iter().chain(&u).copied().collect())
    };
    let mut rng = SplitMix(2026);
    let mut out: Vec<Case> = (0..random)
        .map(|_| Case { name: "random", cell: default.clone(), q: rng.configuration(&lower, &upper) })
        .collect();
    let ready = ready_configuration();
    let q1 = &ready[..7];
    let shift = |v: Vector3<f64>| Pose { translation: v, ..Pose::identity() };
    out.push(mirrored("small_rotation", q1, shift(Vector3::new(0.0, 0.3, 0.0)), 1e-6)?);
    let turned = Pose {
        rotation: UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI - 1e-6),
        translation: Vector3::new(0.0, -0.8, 0.0),
    };
    out.push(mirrored("rotation_near_pi", q1, turned, 0.0)?);
    out.push(Case { name: "stretched", cell: default, q: vec![0.0; 14] });
    out.push(mirrored("ee_1mm_apart", q1, shift(Vector3::new(0.0, 1e-3, 0.0)), 0.0)?);
    Ok(out)
}

/// The case names, in order (`random` first).
pub const CASE_NAMES: [&str; 5] = ["random", "small_rotation", "rotation_near_pi", "stretched", "ee_1mm_apart"];
