//! The closed-chain part of `cdts dynamics`: two arms welded to one plate
//! ([`cdts_core::dynamics::ClosedChain`]).
//!
//! ```text
//! request:  "closed_chain": {"bases": [pose, pose],                  (default: the built-in workcell's)
//!                            "plate": {"mass": kg, "size": [a, b, c]} or {"mass": kg, "inertia": 3 x 3 rows},
//!                            "grasps": [pose, pose],                 (each hand's frame in the plate's)
//!                            "baumgarte": {"position": K_p, "velocity": K_d}}   (default: 0, 0)
//!           each sample: q, v, tau of both arms ([q1; q2]), and optionally
//!           "plate": {"translation", "quaternion", "velocity", "angular_velocity"}
//!                                          (default: where hand 1 holds it, moving with hand 1)
//! result:   "closed_chain": {"ddq", "plate_acceleration", "plate_angular_acceleration",
//!                            "weld_wrench": [[f; n], [f; n]], "weld_error": [e1, e2]}
//!           or "closed_chain_error": "why" (the welds' Schur complement singular at this sample)
//! ```
//!
//! A pose is `{"translation": [x, y, z], "quaternion": [w, x, y, z]}`; all vectors are in world
//! axes, wrenches at the weld points (the plate's on each hand).

use crate::batch::{finite, fixed, show, LENGTH_LIMIT};
use crate::eval::{BaseSpec, EvalError};
use cdts_cga::Motor;
use cdts_core::dynamics::{Baumgarte, ClosedChain, ClosedChainError, ClosedChainState, Plate, PlateState};
use cdts_core::kinematics::KinematicsBackend;
use cdts_core::robot::{ArmModel, Pose};
use cdts_core::workcell::default_bases;
use nalgebra::{Matrix3, Vector3};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The largest plate mass (kg) and Baumgarte gain a request may give: beyond them the answers
/// would leave double precision's useful range.
pub const MASS_LIMIT: f64 = 1e9;
/// The largest Baumgarte gain (1/s² or 1/s).
pub const GAIN_LIMIT: f64 = 1e9;

/// The plate's mass properties as written in a request: `size` (a uniform box) or `inertia`.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PlateSpec {
    /// Mass (kg), positive.
    pub mass: f64,
    /// Edge lengths (m) of a uniform box; exactly one of `size` and `inertia`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub size: Option<Vec<f64>>,
    /// Inertia about the centre of mass in the plate's axes (kg m², rows), symmetric positive
    /// definite.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<Vec<Vec<f64>>>,
}

/// Baumgarte's gains as written in a request.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BaumgarteSpec {
    /// `K_p` (1/s²), at least 0.
    #[serde(default)]
    pub position: f64,
    /// `K_d` (1/s), at least 0.
    #[serde(default)]
    pub velocity: f64,
}

/// A closed-chain request's setting.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ClosedChainSpec {
    /// The two arms' bases (default: the built-in workcell's, `y = ±0.4 m`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bases: Option<Vec<BaseSpec>>,
    /// The plate.
    pub plate: PlateSpec,
    /// Each hand's frame in the plate's frame (origin at its centre of mass).
    pub grasps: Vec<BaseSpec>,
    /// The welds' stabilisation (default: none, the exact constraint).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub baumgarte: Option<BaumgarteSpec>,
}

/// The plate's state in a sample.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PlateStateSpec {
    /// Centre of mass (m, world).
    pub translation: Vec<f64>,
    /// Orientation `[w, x, y, z]`, unit.
    pub quaternion: Vec<f64>,
    /// Velocity of the centre of mass (m/s, world; default zeros).
    #[serde(default)]
    pub velocity: Option<Vec<f64>>,
    /// Angular velocity (rad/s, world; default zeros).
    #[serde(default)]
    pub angular_velocity: Option<Vec<f64>>,
}

/// The closed chain's answer at one sample.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq, JsonSchema)]
pub struct ClosedChainResult {
    /// `q̈ = [q̈1; q̈2]` under the welds.
    pub ddq: Vec<f64>,
    /// The plate's centre-of-mass acceleration (m/s², world).
    pub plate_acceleration: [f64; 3],
    /// The plate's angular acceleration (rad/s², world).
    pub plate_angular_acceleration: [f64; 3],
    /// Per weld, `[f; n]`: the wrench (N, N m) the plate exerts on the hand at its weld point,
    /// world axes.
    pub weld_wrench: [[f64; 6]; 2],
    /// Per weld, the closure error `[p_hand - p_weld; rotation vector]` (m, rad) of the sample's
    /// state.
    pub weld_error: [[f64; 6]; 2],
}

fn request_error(message: String) -> EvalError {
    EvalError::Request(format!("\"closed_chain\": {message}"))
}

fn poses(name: &str, given: &[BaseSpec]) -> Result<[Pose; 2], EvalError> {
    match given {
        [a, b] => {
            let pose = |k: usize, p: &BaseSpec| p.pose(k).map_err(|e| request_error(format!("{name}: {e}")));
            Ok([pose(0, a)?, pose(1, b)?])
        }
        _ => Err(request_error(format!("\"{name}\" must hold 2 poses, found {}", given.len()))),
    }
}

impl PlateSpec {
    /// The mass properties, refusing non-positive or non-finite values, both or neither of
    /// `size` and `inertia`, and an inertia that is not symmetric positive definite.
    pub fn plate(&self) -> Result<Plate, EvalError> {
        let bad = |m: String| request_error(format!("plate.{m}"));
        if !(self.mass.is_finite() && self.mass > 0.0 && self.mass <= MASS_LIMIT) {
            return Err(bad(format!("mass: {} is not in (0, {}] kg", show(self.mass), show(MASS_LIMIT))));
        }
        match (&self.size, &self.inertia) {
            (Some(size), None) => {
                let size = fixed::<3>("size", size).map_err(bad)?;
                if let Some(x) = size.iter().find(|x| !(x.is_finite() && **x > 0.0 && **x <= LENGTH_LIMIT)) {
                    return Err(bad(format!("size: {} is not in (0, {}] m", show(*x), show(LENGTH_LIMIT))));
                }
                Ok(Plate::cuboid(self.mass, Vector3::from(size)))
            }
            (None, Some(rows)) => Ok(Plate { mass: self.mass, inertia: inertia(rows).map_err(bad)? }),
            _ => Err(bad("give exactly one of \"size\" and \"inertia\"".into())),
        }
    }
}

/// A 3 x 3 symmetric positive-definite inertia from its rows.
fn inertia(rows: &[Vec<f64>]) -> Result<Matrix3<f64>, String> {
    if rows.len() != 3 {
        return Err(format!("inertia: expected 3 rows, found {}", rows.len()));
    }
    let mut m = Matrix3::zeros();
    for (i, row) in rows.iter().enumerate() {
        let row = fixed::<3>(&format!("inertia[{i}]"), row)?;
        finite(&format!("inertia[{i}]"), &row)?;
        m.row_mut(i).copy_from_slice(&row);
    }
    let scale = m.amax().max(f64::MIN_POSITIVE);
    if (m - m.transpose()).amax() > 1e-9 * scale {
        return Err("inertia: not symmetric".into());
    }
    if m.amax() > MASS_LIMIT * LENGTH_LIMIT * LENGTH_LIMIT || m.cholesky().is_none() {
        return Err("inertia: not positive definite (or beyond the validity range)".into());
    }
    Ok(m)
}

impl BaumgarteSpec {
    /// The gains, refusing negative, non-finite and too large ones.
    pub fn gains(&self) -> Result<Baumgarte, EvalError> {
        for (name, x) in [("position", self.position), ("velocity", self.velocity)] {
            if !(x.is_finite() && (0.0..=GAIN_LIMIT).contains(&x)) {
                return Err(request_error(format!(
                    "baumgarte.{name}: {} is not in [0, {}]",
                    show(x),
                    show(GAIN_LIMIT)
                )));
            }
        }
        Ok(Baumgarte { position: self.position, velocity: self.velocity })
    }
}

impl ClosedChainSpec {
    /// The closed chain of `model` on the request's bases, plate, grasps and gains.
    pub(super) fn build<B: KinematicsBackend>(
        &self,
        model: &ArmModel,
        gravity: Vector3<f64>,
    ) -> Result<ClosedChain<Motor<f64>, B>, EvalError> {
        let bases = match &self.bases {
            None => default_bases(),
            Some(b) => poses("bases", b)?,
        };
        let grasps = poses("grasps", &self.grasps)?;
        let plate = self.plate.plate()?;
        let mut chain = ClosedChain::new([(model.clone(), bases[0]), (model.clone(), bases[1])], plate, grasps);
        chain.baumgarte = self.baumgarte.unwrap_or_default().gains()?;
        chain.set_gravity(gravity);
        Ok(chain)
    }

    /// The setting with its defaults written out (the response's echo).
    pub(super) fn resolved(&self) -> ClosedChainSpec {
        let base = |p: &Pose| BaseSpec {
            translation: p.translation.iter().copied().collect(),
            quaternion: {
                let q = p.rotation.quaternion();
                vec![q.w, q.i, q.j, q.k]
            },
        };
        ClosedChainSpec {
            bases: Some(self.bases.clone().unwrap_or_else(|| default_bases().iter().map(base).collect())),
            baumgarte: Some(self.baumgarte.unwrap_or_default()),
            ..self.clone()
        }
    }
}

impl PlateStateSpec {
    fn state(&self) -> Result<PlateState, String> {
        let pose = BaseSpec { translation: self.translation.clone(), quaternion: self.quaternion.clone() };
        let pose = pose.pose(0).map_err(|e| e.to_string().replace("bases[0]", "plate"))?;
        let vector = |name: &str, x: &Option<Vec<f64>>| -> Result<Vector3<f64>, String> {
            let x = x.as_deref().map_or(Ok([0.0; 3]), |x| fixed::<3>(&format!("plate.{name}"), x))?;
            finite(&format!("plate.{name}"), &x)?;
            Ok(Vector3::from(x))
        };
        Ok(PlateState {
            position: pose.translation,
            rotation: pose.rotation,
            velocity: vector("velocity", &self.velocity)?,
            angular_velocity: vector("angular_velocity", &self.angular_velocity)?,
        })
    }
}

/// The closed chain at one sample: its result, or (for a singular Schur complement or mass
/// matrix, a property of the state) the reason as the sample's `closed_chain_error`.
pub(super) fn evaluate<B: KinematicsBackend>(
    chain: &ClosedChain<Motor<f64>, B>,
    s: &mut ClosedChainState<Motor<f64>, B>,
    index: usize,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
    plate: Option<&PlateStateSpec>,
) -> Result<Result<ClosedChainResult, String>, EvalError> {
    let fail = |message: String| EvalError::Sample { index, message };
    let n1 = chain.arms()[0].dof();
    let plate = match plate {
        Some(p) => p.state().map_err(fail)?,
        None => chain.plate_state(0, &q[..n1], &v[..n1]).map_err(|e| fail(format!("plate: {e}")))?,
    };
    match chain.forward(q, v, tau, &plate, s) {
        Ok(()) => Ok(Ok(ClosedChainResult {
            ddq: s.ddq.clone(),
            plate_acceleration: s.plate_acceleration.into(),
            plate_angular_acceleration: s.plate_angular_acceleration.into(),
            weld_wrench: s.weld_wrench.map(Into::into),
            weld_error: s.weld_error.map(Into::into),
        })),
        Err(e @ ClosedChainError::Constraints { .. }) => Ok(Err(e.to_string())),
        Err(e @ ClosedChainError::Arm { error: cdts_core::dynamics::DynamicsError::MassMatrix { .. }, .. }) => {
            Ok(Err(e.to_string()))
        }
        Err(e) => Err(fail(format!("closed_chain: {e}"))),
    }
}

/// Refuses a lone sample's `"plate"` (only a closed-chain request has one).
pub(super) fn refuse_plate(index: usize, plate: Option<&PlateStateSpec>) -> Result<(), EvalError> {
    match plate {
        Some(_) => Err(EvalError::Sample { index, message: "\"plate\" needs a \"closed_chain\" request".into() }),
        None => Ok(()),
    }
}
