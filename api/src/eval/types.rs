//! The request and response types of `cdts eval` (their JSON Schemas derive from them).

use super::*;
use crate::batch::{self, finite, fixed, show, LENGTH_LIMIT};
use cdts_algebra::{Backend, LogConvention};
use cdts_core::robot::Pose;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A base pose as written in a request.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BaseSpec {
    /// `[x, y, z]` in metres, each at most [`LENGTH_LIMIT`] in magnitude.
    #[serde(default = "zero_translation")]
    pub translation: Vec<f64>,
    /// `[w, x, y, z]`, unit; `q` and `-q` are the same rotation and give the same results.
    #[serde(default = "identity_quaternion")]
    pub quaternion: Vec<f64>,
}

fn zero_translation() -> Vec<f64> {
    vec![0.0; 3]
}

fn identity_quaternion() -> Vec<f64> {
    vec![1.0, 0.0, 0.0, 0.0]
}

impl BaseSpec {
    /// The pose, refusing wrong lengths, translations beyond [`LENGTH_LIMIT`] and quaternions
    /// whose norm is not 1.
    pub fn pose(&self, arm: usize) -> Result<Pose, EvalError> {
        let bad = |what: &str| EvalError::Request(format!("bases[{arm}].{what}"));
        let [tx, ty, tz] = fixed::<3>("translation", &self.translation).map_err(|e| bad(&e))?;
        let [w, x, y, z] = fixed::<4>("quaternion", &self.quaternion).map_err(|e| bad(&e))?;
        if let Some(t) = self.translation.iter().find(|t| !batch::length_in_range(**t)) {
            return Err(bad(&format!(
                "translation: {} is outside the validity range of ±{} m",
                show(*t),
                show(LENGTH_LIMIT)
            )));
        }
        let norm = batch::norm(&self.quaternion);
        if !(norm - 1.0).abs().le(&QUATERNION_TOLERANCE) {
            return Err(bad(&format!("quaternion: norm {} is not 1 (tolerance {QUATERNION_TOLERANCE:e})", show(norm))));
        }
        let q = Quaternion::new(w, x, y, z);
        Ok(Pose { rotation: UnitQuaternion::new_normalize(q), translation: Vector3::new(tx, ty, tz) })
    }
}

/// The most bases a request may hold (N arms: N kinematics passes and an 8 x N n mean Jacobian
/// per configuration).
pub const MAX_BASES: usize = 16;

/// A `cdts eval` request.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Request {
    /// `"cga"` (default) or `"dq"`.
    #[serde(default)]
    pub algebra: Option<String>,
    /// `"decoupled"` (default) or `"screw"`.
    #[serde(default)]
    pub log: Option<String>,
    /// `"native"` (default: each algebra in its own sparse products, exp and log) or
    /// `"canonical"` (every algebra through the canonical chart, the cross-check).
    #[serde(default)]
    pub backend: Option<String>,
    /// `"panda"` (default) or a URDF path.
    #[serde(default)]
    pub robot: Option<String>,
    /// End-effector link (default `panda_hand_tcp` for the Panda; required for a URDF file).
    #[serde(default)]
    pub ee_frame: Option<String>,
    /// The world pose of each arm's root (1 or 2 entries; default: the built-in workcell).
    #[serde(default)]
    pub bases: Option<Vec<BaseSpec>>,
    /// Joint values, arm 1's then arm 2's.
    pub configurations: Vec<Vec<f64>>,
    /// Joint velocities, the same shape as `configurations` (one or two arms): the response then
    /// adds the time derivatives `J1_dot`, `J2_dot`, `Jr_dot`, `Ja_dot` (and
    /// `pointpair.jacobian_dot` in CGA) along them.
    #[serde(default)]
    pub velocities: Option<Vec<Vec<f64>>>,
    /// Each arm its own robot, end effector and base (1 to [`MAX_BASES`] entries), instead of
    /// one `"robot"`, `"ee_frame"` and `"bases"` for all: two different robots (a Panda and a
    /// UR5) in one task space.
    #[serde(default)]
    pub arms: Option<Vec<ArmSpec>>,
}

/// One arm of a request's `"arms"`.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ArmSpec {
    /// `"panda"` (default) or a URDF path.
    #[serde(default)]
    pub robot: Option<String>,
    /// End-effector link (default `panda_hand_tcp` for the Panda; required for a URDF file).
    #[serde(default)]
    pub ee_frame: Option<String>,
    /// The world pose of the arm's root (default: the identity).
    #[serde(default)]
    pub base: Option<BaseSpec>,
}

/// The results of one configuration; arm 2 and the cooperative quantities are absent for a
/// one-arm request.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq, JsonSchema)]
#[allow(non_snake_case)]
pub struct EvalResult {
    /// Arm 1's end-effector motor.
    pub M1: Vec<f64>,
    /// Arm 2's end-effector motor.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub M2: Option<Vec<f64>>,
    /// Relative motor `M̃2 M1`.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub Mr: Option<Vec<f64>>,
    /// Absolute motor `M2 exp(½ log Mr)`.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub Ma: Option<Vec<f64>>,
    /// `∂M1/∂q1`, 8 x n.
    pub J1: Vec<Vec<f64>>,
    /// `∂M2/∂q2`, 8 x n.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub J2: Option<Vec<Vec<f64>>>,
    /// `∂Mr/∂q`, 8 x 2n.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub Jr: Option<Vec<Vec<f64>>>,
    /// `∂Ma/∂q`, 8 x 2n.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub Ja: Option<Vec<Vec<f64>>>,
    /// `J̇1 = d(∂M1/∂q1)/dt` along the request's velocities, 8 x n.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub J1_dot: Option<Vec<Vec<f64>>>,
    /// `J̇2`, 8 x n.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub J2_dot: Option<Vec<Vec<f64>>>,
    /// `J̇r`, 8 x 2n.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub Jr_dot: Option<Vec<Vec<f64>>>,
    /// `J̇a`, 8 x 2n.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub Ja_dot: Option<Vec<Vec<f64>>>,
    /// Homogeneous matrix of M1.
    pub T1: Vec<Vec<f64>>,
    /// Homogeneous matrix of M2.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub T2: Option<Vec<Vec<f64>>>,
    /// Homogeneous matrix of Mr.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub Tr: Option<Vec<Vec<f64>>>,
    /// Homogeneous matrix of Ma.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub Ta: Option<Vec<Vec<f64>>>,
    /// The cooperative point pair `X1 ∧ X2` (CGA only, two arms).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub pointpair: Option<PointPairResult>,
    /// With three or more bases: every arm's motor, Jacobian and homogeneous matrix (`M1`, `J1`,
    /// `T1` repeat the first).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub arms: Option<Vec<MotorResult>>,
    /// With three or more bases: the mean motor `exp((1/N) Σ log M_i)`, its Jacobian (8 x N n)
    /// and homogeneous matrix.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub mean: Option<MotorResult>,
    /// With three or four bases in CGA: the cooperative circle or sphere `X1 ∧ … ∧ XN`.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub primitive: Option<PrimitiveResult>,
    /// With three or four bases in CGA: the cooperative similarity `V = T R D` mapping the unit
    /// circle (sphere) onto the primitive, as `log V` and its Jacobian.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub similarity: Option<SimilarityResult>,
    /// Why [`EvalResult::similarity`] is absent at this configuration (collinear, coplanar,
    /// concyclic or coincident end effectors).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub similarity_error: Option<String>,
    /// Indices (in the configuration) of the joints outside their URDF position limits: they
    /// are evaluated all the same, and this says so. Absent when every joint is inside.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub outside_limits: Option<Vec<usize>>,
}

impl EvalResult {
    /// `Ok` when every number is finite, else the first quantity that is not.
    pub fn check_finite(&self) -> Result<(), String> {
        finite("M1", &self.M1)?;
        for (name, m) in [("M2", &self.M2), ("Mr", &self.Mr), ("Ma", &self.Ma)] {
            finite(name, m.iter().flatten())?;
        }
        finite("J1", self.J1.iter().flatten())?;
        finite("T1", self.T1.iter().flatten())?;
        for (name, m) in [
            ("J2", &self.J2),
            ("Jr", &self.Jr),
            ("Ja", &self.Ja),
            ("T2", &self.T2),
            ("Tr", &self.Tr),
            ("Ta", &self.Ta),
            ("J1_dot", &self.J1_dot),
            ("J2_dot", &self.J2_dot),
            ("Jr_dot", &self.Jr_dot),
            ("Ja_dot", &self.Ja_dot),
        ] {
            finite(name, m.iter().flatten().flatten())?;
        }
        if let Some(v) = &self.similarity {
            finite("similarity.value", &v.value)?;
            finite("similarity.jacobian", v.jacobian.iter().flatten())?;
        }
        if let Some(p) = &self.pointpair {
            finite("pointpair.value", &p.value)?;
            finite("pointpair.jacobian", p.jacobian.iter().flatten())?;
            finite("pointpair.distance", [&p.distance])?;
            finite("pointpair.jacobian_dot", p.jacobian_dot.iter().flatten().flatten())?;
        }
        Ok(())
    }
}

/// The cooperative point pair in a response.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
pub struct PointPairResult {
    /// The 10 bivector blade names.
    pub basis: Vec<String>,
    /// `X1 ∧ X2`.
    pub value: Vec<f64>,
    /// `∂(X1 ∧ X2)/∂q`, 10 x 2n.
    pub jacobian: Vec<Vec<f64>>,
    /// Its time derivative along the request's velocities (when it has them).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub jacobian_dot: Option<Vec<Vec<f64>>>,
    /// The end-effector distance (metres).
    pub distance: f64,
    /// Whether the end effectors coincide (distance below
    /// [`cdts_conformal::point_pair::COINCIDENCE_DISTANCE`]): the point pair then vanishes.
    pub degenerate: bool,
}

/// A motor with its Jacobian and homogeneous matrix.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
#[allow(non_snake_case)]
pub struct MotorResult {
    /// The motor's 8 coefficients.
    pub M: Vec<f64>,
    /// Its analytic Jacobian (8 rows).
    pub J: Vec<Vec<f64>>,
    /// Its homogeneous matrix.
    pub T: Vec<Vec<f64>>,
}

/// The cooperative primitive of three or four end effectors.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
pub struct PrimitiveResult {
    /// The blade names of its grade.
    pub basis: Vec<String>,
    /// Its coefficients.
    pub value: Vec<f64>,
    /// Its Jacobian (blades x N n).
    pub jacobian: Vec<Vec<f64>>,
    /// Whether two end effectors coincide (the primitive then vanishes).
    pub degenerate: bool,
}

/// The cooperative similarity of three or four end effectors.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
pub struct SimilarityResult {
    /// The names of `log V`'s coordinates: the motor generator's, then `mu = ½ ln ρ`.
    pub basis: Vec<String>,
    /// `log V` (7), under the request's convention.
    pub value: Vec<f64>,
    /// Its Jacobian (7 x N n).
    pub jacobian: Vec<Vec<f64>>,
    /// The primitive's centre (m).
    pub center: Vec<f64>,
    /// Its radius (m).
    pub radius: f64,
}

/// A `cdts eval` response.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, JsonSchema)]
pub struct Response {
    /// The algebra used.
    pub algebra: String,
    /// The log convention used.
    pub log: String,
    /// The backend that answered (`"native"` or `"canonical"`).
    pub backend: String,
    /// Names of the 8 motor coefficients, in order.
    pub motor_basis: Vec<String>,
    /// One entry per configuration.
    pub results: Vec<EvalResult>,
    /// What the URDF reader noticed without refusing the file ([`cdts_core::robot::ArmModel::warnings`]);
    /// absent when there is nothing to say.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
}

/// Command-line overrides of the request's `algebra` and `log`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Overrides {
    /// `--algebra`.
    pub algebra: Option<AlgebraName>,
    /// `--log`.
    pub log: Option<LogConvention>,
    /// `--backend`.
    pub backend: Option<Backend>,
}
