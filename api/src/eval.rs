//! `cdts eval`: the batch interface. One JSON request in, one JSON response out.
//!
//! ```text
//! request:  {"algebra": "cga"|"dq"|"pga", "log": "decoupled"|"screw",    (defaults: cga, decoupled)
//!            "backend": "native"|"canonical",                           (default: canonical)
//!            "robot": "panda" | "<path to a URDF>", "ee_frame": "...",  (defaults: panda, panda_hand_tcp)
//!            "bases": [{"translation": [x,y,z], "quaternion": [w,x,y,z]}, ...],  (1 or 2 arms;
//!                                                    default: the built-in two-Panda workcell)
//!            "configurations": [[q_1 ... q_2n], ...]}
//! response: {"algebra", "log", "backend", "motor_basis": [8 names],
//!            "results": [{"M1","M2","Mr","Ma": [8], "J1","J2": 8 x n, "Jr","Ja": 8 x 2n,
//!                         "T1","T2","Tr","Ta": 4 x 4,          (matrices are lists of rows)
//!                         "pointpair": {"basis": [10], "value": [10], "jacobian": 10 x 2n,
//!                                       "distance", "degenerate"},   (CGA only)
//!                         "outside_limits": [joint indices]}]}      (only when some are)
//! ```
//!
//! A request with one base returns `M1`, `J1`, `T1` only. Every error is an [`EvalError`]; the
//! batch is all or nothing: every configuration is evaluated and checked (finite, in range)
//! before the first result is written, then the results are written as they are computed again
//! ([`crate::batch`]), so that memory does not grow with the batch.

use crate::batch::{self, finite, fixed, show, BatchError, ResultsWriter, LENGTH_LIMIT, REQUEST_LIMIT};
use cdts_algebra::MotorChart;
use cdts_algebra::{Backend, LogConvention, MotorAlgebra};
use cdts_cga::{Motor, PointPair};
use cdts_conformal::point_pair::PointPairState;
use cdts_conformal::similarity::{log_basis, CooperativeSimilarityState, SimilarityError};
use cdts_core::kinematics::{AnalyticJacobian, Chain, KinematicsError};
use cdts_core::multi_arm::{CooperativeState, CooperativeTaskSpace};
use cdts_core::robot::{panda, ArmModel, ModelError, Pose};
use cdts_core::space::{CdtsError, CdtsState, DualArm};
use cdts_core::workcell::{default_bases, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use nalgebra::{Matrix4, Quaternion, UnitQuaternion, Vector3};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::io::{Read, Write};

/// How far from 1 a base quaternion's norm may be before it is refused.
pub const QUATERNION_TOLERANCE: f64 = 1e-6;

/// Which algebra evaluates a request: the program's one list of algebras.
pub use crate::registry::Algebra as AlgebraName;

/// Parses a request's `"algebra"`.
fn parse_algebra(s: &str) -> Result<AlgebraName, EvalError> {
    AlgebraName::parse(s).map_err(EvalError::Request)
}

/// Parses `"native"` or `"canonical"`.
pub fn parse_backend(s: &str) -> Result<Backend, EvalError> {
    s.parse().map_err(EvalError::Request)
}

/// Parses `"decoupled"` or `"screw"`.
pub fn parse_convention(s: &str) -> Result<LogConvention, EvalError> {
    LogConvention::ALL.into_iter().find(|c| c.name() == s).ok_or_else(|| {
        EvalError::Request(format!("unknown log convention '{s}' (expected \"decoupled\" or \"screw\")"))
    })
}

/// Why a request was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum EvalError {
    /// Not JSON, not a request, or larger than [`REQUEST_LIMIT`].
    Json(String),
    /// A field with a wrong value or length.
    Request(String),
    /// The robot could not be loaded.
    Model(ModelError),
    /// A sample of a `cdts dynamics` request could not be evaluated.
    Sample {
        /// Index in `samples`.
        index: usize,
        /// Why.
        message: String,
    },
    /// A configuration was refused by the kinematics or the CDTS.
    Configuration {
        /// Index in `configurations`.
        index: usize,
        /// Why.
        error: CdtsError,
    },
    /// A configuration outside the validity range, or whose results would not be finite.
    Unanswerable {
        /// Index in `configurations`.
        index: usize,
        /// Which value or quantity, and why.
        message: String,
    },
    /// The response could not be written.
    Output(String),
}

impl fmt::Display for EvalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EvalError::Json(e) => write!(f, "invalid request JSON: {e}"),
            EvalError::Request(e) => write!(f, "invalid request: {e}"),
            EvalError::Model(e) => write!(f, "robot: {e}"),
            EvalError::Configuration { index, error } => write!(f, "configuration {index}: {error}"),
            EvalError::Unanswerable { index, message } => write!(f, "configuration {index}: {message}"),
            EvalError::Sample { index, message } => write!(f, "sample {index}: {message}"),
            EvalError::Output(e) => write!(f, "cannot write the response: {e}"),
        }
    }
}

impl From<BatchError> for EvalError {
    fn from(e: BatchError) -> Self {
        match e {
            BatchError::Json(e) | BatchError::Shape(e) => EvalError::Json(e),
            BatchError::Output(e) => EvalError::Output(e),
        }
    }
}

impl std::error::Error for EvalError {}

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
    /// `"canonical"` (default: the fast chart kernel) or `"native"` (each algebra in its own
    /// products, exp and log).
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
        for (name, m) in
            [("J2", &self.J2), ("Jr", &self.Jr), ("Ja", &self.Ja), ("T2", &self.T2), ("Tr", &self.Tr), ("Ta", &self.Ta)]
        {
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

fn motor_result<A: MotorAlgebra<Scalar = f64>>(m: &A, j: &AnalyticJacobian<f64>) -> MotorResult {
    MotorResult { M: motor_row(m), J: rows(j), T: homogeneous(m) }
}

/// What an algebra adds to an N-arm result (CGA's cooperative primitive and similarity).
#[derive(Default)]
struct MultiExtra {
    primitive: Option<PrimitiveResult>,
    similarity: Option<SimilarityResult>,
    similarity_error: Option<String>,
}

type MultiExtras<'a, A> = &'a mut dyn FnMut(&CooperativeState<A>) -> MultiExtra;

/// The cooperative primitive and similarity into `workspace` (made at the first configuration,
/// reused after).
fn conformal_result(
    s: &CooperativeState<Motor<f64>>,
    convention: LogConvention,
    workspace: &mut Option<CooperativeSimilarityState<Motor<f64>>>,
) -> MultiExtra {
    if workspace.is_none() {
        let dofs: Vec<usize> = s.chains.iter().map(|c| c.dof()).collect();
        *workspace = CooperativeSimilarityState::new(&dofs, convention).ok();
    }
    let Some(v) = workspace.as_mut() else { return MultiExtra::default() };
    // Every error but the count comes after the primitive is evaluated: it stands as it is.
    let similarity = v.evaluate(s);
    if let Err(SimilarityError::Count(_)) = similarity {
        return MultiExtra::default();
    }
    let x = &v.primitive;
    let table = |j: &nalgebra::DMatrix<f64>| j.row_iter().map(|r| r.iter().copied().collect()).collect();
    let primitive = Some(PrimitiveResult {
        basis: x.basis(),
        value: x.value.clone(),
        jacobian: table(&x.jacobian),
        degenerate: x.check().is_err(),
    });
    match similarity {
        Ok(()) => MultiExtra {
            primitive,
            similarity: Some(SimilarityResult {
                basis: log_basis::<Motor<f64>>(),
                value: v.value.iter().copied().collect(),
                jacobian: table(&v.jacobian),
                center: v.center.iter().copied().collect(),
                radius: v.radius,
            }),
            similarity_error: None,
        },
        Err(e) => MultiExtra { primitive, similarity: None, similarity_error: Some(e.to_string()) },
    }
}

/// Three or more bases: every arm, the mean motor, and what the algebra adds.
fn evaluate_many<A: MotorAlgebra<Scalar = f64>>(
    batch: &Batch<'_>,
    extras: MultiExtras<'_, A>,
    sink: &mut dyn FnMut(EvalResult) -> Result<(), EvalError>,
    checked: &dyn Fn(usize, EvalResult) -> Result<EvalResult, EvalError>,
    limits: &dyn Fn(&[f64]) -> Option<Vec<usize>>,
) -> Result<(), EvalError> {
    let chains = batch.bases.iter().map(|b| Chain::<A>::new(batch.model.clone(), b)).collect();
    let space = CooperativeTaskSpace::new(chains, batch.convention)
        .map_err(|e| EvalError::Request(e.to_string()))?
        .with_backend(batch.backend);
    let mut s = space.state();
    for (index, q) in batch.configurations.iter().enumerate() {
        space.evaluate(q, &mut s).map_err(|error| EvalError::Configuration { index, error })?;
        let arms: Vec<MotorResult> = s.chains.iter().map(|c| motor_result(&c.ee, &c.jacobian)).collect();
        let extra = extras(&s);
        let first = &s.chains[0];
        sink(checked(
            index,
            EvalResult {
                M1: motor_row(&first.ee),
                J1: rows(&first.jacobian),
                T1: homogeneous(&first.ee),
                arms: Some(arms),
                mean: Some(motor_result(&s.mean, &s.mean_jacobian)),
                primitive: extra.primitive,
                similarity: extra.similarity,
                similarity_error: extra.similarity_error,
                outside_limits: limits(q),
                ..EvalResult::default()
            },
        )?)?;
    }
    Ok(())
}

fn point_pair_result(s: &CdtsState<Motor<f64>>, pair: &mut PointPairState<Motor<f64>>) -> PointPairResult {
    pair.evaluate(s);
    PointPairResult {
        basis: PointPair::<f64>::basis().iter().map(|b| b.to_string()).collect(),
        value: pair.value.c.to_vec(),
        jacobian: pair.jacobian.row_iter().map(|r| r.iter().copied().collect()).collect(),
        distance: pair.distance,
        degenerate: pair.check().is_err(),
    }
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

fn motor_row<A: MotorAlgebra<Scalar = f64>>(m: &A) -> Vec<f64> {
    m.coefficients().iter().copied().collect()
}

fn rows(j: &AnalyticJacobian<f64>) -> Vec<Vec<f64>> {
    j.row_iter().map(|r| r.iter().copied().collect()).collect()
}

fn homogeneous<A: MotorAlgebra<Scalar = f64>>(m: &A) -> Vec<Vec<f64>> {
    let t: Matrix4<f64> = m.to_homogeneous();
    t.row_iter().map(|r| r.iter().copied().collect()).collect()
}

/// The built-in Panda or a URDF file's chain to `ee_frame`.
pub fn load_model(robot: &str, ee_frame: Option<&str>) -> Result<ArmModel, EvalError> {
    if robot == "panda" {
        return panda(ee_frame.unwrap_or(DEFAULT_EE_FRAME)).map_err(EvalError::Model);
    }
    let frame = ee_frame
        .ok_or_else(|| EvalError::Request(format!("\"ee_frame\" is required with a URDF file (robot \"{robot}\")")))?;
    ArmModel::from_urdf_file(std::path::Path::new(robot), frame).map_err(EvalError::Model)
}

/// What an algebra adds to a two-arm result (the CGA point pair).
type Extras<'a, A> = &'a mut dyn FnMut(&CdtsState<A>) -> Option<PointPairResult>;

/// A validated request: the robot, the arms' bases, and how to evaluate.
struct Batch<'a> {
    model: ArmModel,
    bases: Vec<Pose>,
    convention: LogConvention,
    backend: Backend,
    configurations: &'a [Vec<f64>],
}

/// Evaluates every configuration of `batch` in order and hands each result to `sink`.
fn evaluate_with<A: MotorAlgebra<Scalar = f64>>(
    batch: &Batch<'_>,
    extras: Extras<'_, A>,
    multi_extras: MultiExtras<'_, A>,
    sink: &mut dyn FnMut(EvalResult) -> Result<(), EvalError>,
) -> Result<(), EvalError> {
    let model = &batch.model;
    let n = model.dof();
    let (lower, upper) =
        (model.lower_limits().repeat(batch.bases.len()), model.upper_limits().repeat(batch.bases.len()));
    let expected = n * batch.bases.len();
    for (index, q) in batch.configurations.iter().enumerate() {
        if q.len() != expected {
            let error = CdtsError::Kinematics(KinematicsError::Dimension { expected, found: q.len() });
            return Err(EvalError::Configuration { index, error });
        }
        if let Some(message) = batch::prismatic_out_of_range(model, q) {
            return Err(EvalError::Unanswerable { index, message });
        }
    }
    let limits = |q: &[f64]| Some(batch::outside_limits(q, &lower, &upper)).filter(|v| !v.is_empty());
    let checked = |index: usize, r: EvalResult| {
        r.check_finite().map(|()| r).map_err(|message| EvalError::Unanswerable { index, message })
    };
    if batch.bases.len() >= 3 {
        return evaluate_many(batch, multi_extras, sink, &checked, &limits);
    }
    if let [base] = batch.bases[..] {
        let chain = Chain::<A>::new(model.clone(), &base).with_backend(batch.backend);
        let mut s = chain.state();
        for (index, q) in batch.configurations.iter().enumerate() {
            chain
                .evaluate(q, &mut s)
                .map_err(|e| EvalError::Configuration { index, error: CdtsError::Kinematics(e) })?;
            sink(checked(
                index,
                EvalResult {
                    M1: motor_row(&s.ee),
                    M2: None,
                    Mr: None,
                    Ma: None,
                    J1: rows(&s.jacobian),
                    J2: None,
                    Jr: None,
                    Ja: None,
                    T1: homogeneous(&s.ee),
                    T2: None,
                    Tr: None,
                    Ta: None,
                    pointpair: None,
                    outside_limits: limits(q),
                    ..EvalResult::default()
                },
            )?)?;
        }
        return Ok(());
    }
    let arms = DualArm::<A>::new(
        Chain::new(model.clone(), &batch.bases[0]),
        Chain::new(model.clone(), &batch.bases[1]),
        batch.convention,
    )
    .with_backend(batch.backend);
    let mut s = arms.state();
    for (index, q) in batch.configurations.iter().enumerate() {
        arms.evaluate(q, &mut s).map_err(|error| EvalError::Configuration { index, error })?;
        sink(checked(
            index,
            EvalResult {
                M1: motor_row(&s.arm1.ee),
                M2: Some(motor_row(&s.arm2.ee)),
                Mr: Some(motor_row(&s.relative)),
                Ma: Some(motor_row(&s.absolute)),
                J1: rows(&s.arm1.jacobian),
                J2: Some(rows(&s.arm2.jacobian)),
                Jr: Some(rows(&s.relative_jacobian)),
                Ja: Some(rows(&s.absolute_jacobian)),
                T1: homogeneous(&s.arm1.ee),
                T2: Some(homogeneous(&s.arm2.ee)),
                Tr: Some(homogeneous(&s.relative)),
                Ta: Some(homogeneous(&s.absolute)),
                pointpair: extras(&s),
                outside_limits: limits(q),
                ..EvalResult::default()
            },
        )?)?;
    }
    Ok(())
}

/// The algebra, the convention and the batch of a request; every field is checked, including
/// those a command-line override replaces.
fn prepare<'a>(request: &'a Request, overrides: Overrides) -> Result<(AlgebraName, Batch<'a>), EvalError> {
    let requested_algebra = parse_algebra(request.algebra.as_deref().unwrap_or("cga"))?;
    let requested_convention = parse_convention(request.log.as_deref().unwrap_or("decoupled"))?;
    let requested_backend = parse_backend(request.backend.as_deref().unwrap_or("canonical"))?;
    let algebra = overrides.algebra.unwrap_or(requested_algebra);
    let convention = overrides.log.unwrap_or(requested_convention);
    let backend = overrides.backend.unwrap_or(requested_backend);
    let bases: Vec<Pose> = match &request.bases {
        None => default_bases().to_vec(),
        Some(specs) if specs.is_empty() || specs.len() > MAX_BASES => {
            return Err(EvalError::Request(format!(
                "\"bases\" must hold 1 to {MAX_BASES} poses, found {}",
                specs.len()
            )));
        }
        Some(specs) => specs.iter().enumerate().map(|(i, b)| b.pose(i)).collect::<Result<_, _>>()?,
    };
    let model = load_model(request.robot.as_deref().unwrap_or("panda"), request.ee_frame.as_deref())?;
    Ok((algebra, Batch { model, bases, convention, backend, configurations: &request.configurations }))
}

/// Runs `batch` in `algebra`, handing each result to `sink`.
fn dispatch(
    algebra: AlgebraName,
    batch: &Batch<'_>,
    sink: &mut dyn FnMut(EvalResult) -> Result<(), EvalError>,
) -> Result<(), EvalError> {
    match algebra {
        AlgebraName::Cga => {
            let n = batch.model.dof();
            let (mut pair, mut primitive) = (PointPairState::new(n, n), None);
            evaluate_with::<Motor<f64>>(
                batch,
                &mut |s| Some(point_pair_result(s, &mut pair)),
                &mut |s| conformal_result(s, batch.convention, &mut primitive),
                sink,
            )
        }
        AlgebraName::Dq => {
            evaluate_with::<DualQuaternion<f64>>(batch, &mut |_| None, &mut |_| MultiExtra::default(), sink)
        }
        AlgebraName::Pga => {
            evaluate_with::<cdts_pga::Motor<f64>>(batch, &mut |_| None, &mut |_| MultiExtra::default(), sink)
        }
    }
}

/// The response without its results: what answered, and how.
fn header(algebra: AlgebraName, batch: &Batch<'_>) -> Response {
    let basis = algebra.motor_basis();
    Response {
        algebra: algebra.name().to_string(),
        log: batch.convention.name().to_string(),
        backend: batch.backend.name().to_string(),
        motor_basis: basis.iter().map(|s| s.to_string()).collect(),
        results: vec![],
        warnings: batch.model.warnings.clone(),
    }
}

/// Evaluates a parsed request into memory (a library convenience; the program streams with
/// [`run`]).
pub fn evaluate(request: &Request, overrides: Overrides) -> Result<Response, EvalError> {
    let (algebra, batch) = prepare(request, overrides)?;
    let mut results = Vec::with_capacity(batch.configurations.len());
    dispatch(algebra, &batch, &mut |r| {
        results.push(r);
        Ok(())
    })?;
    Ok(Response { results, ..header(algebra, &batch) })
}

/// Reads a request from `input` (at most [`REQUEST_LIMIT`] bytes), checks every configuration,
/// then writes the response to `output` one result at a time. On an error nothing is written.
pub fn run(input: impl Read, output: impl Write, overrides: Overrides) -> Result<(), EvalError> {
    let request: Request = batch::read_object(input, REQUEST_LIMIT)?;
    let (algebra, batch) = prepare(&request, overrides)?;
    // Pass 1: the whole batch is answerable (all or nothing), without keeping any result.
    dispatch(algebra, &batch, &mut |_| Ok(()))?;
    // Pass 2: write as we go.
    let mut writer = ResultsWriter::begin(output, &header(algebra, &batch))?;
    dispatch(algebra, &batch, &mut |r| writer.push(&r).map_err(EvalError::from))?;
    writer.finish()?;
    Ok(())
}
