//! `cdts eval`: the batch interface. One JSON request in, one JSON response out.
//!
//! ```text
//! request:  {"algebra": "cga"|"dq", "log": "decoupled"|"screw",          (defaults: cga, decoupled)
//!            "robot": "panda" | "<path to a URDF>", "ee_frame": "...",  (defaults: panda, panda_hand_tcp)
//!            "bases": [{"translation": [x,y,z], "quaternion": [w,x,y,z]}, ...],  (1 or 2 arms;
//!                                                    default: the built-in two-Panda workcell)
//!            "configurations": [[q_1 ... q_2n], ...]}
//! response: {"algebra", "log", "motor_basis": [8 names],
//!            "results": [{"M1","M2","Mr","Ma": [8], "J1","J2": 8 x n, "Jr","Ja": 8 x 2n,
//!                         "T1","T2","Tr","Ta": 4 x 4,          (matrices are lists of rows)
//!                         "pointpair": {"basis": [10], "value": [10], "jacobian": 10 x 2n,
//!                                       "distance", "degenerate"}}]}   (CGA only)
//! ```
//!
//! A request with one base returns `M1`, `J1`, `T1` only. Every error is an [`EvalError`]; the
//! batch is all or nothing.

use cdts_algebra::{LogConvention, MotorAlgebra};
use cdts_cga::{Motor, PointPair};
use cdts_core::cooperative::PointPairState;
use cdts_core::kinematics::{AnalyticJacobian, Chain, KinematicsError};
use cdts_core::robot::{panda, ArmModel, ModelError, Pose};
use cdts_core::space::{CdtsError, CdtsState, DualArm};
use cdts_core::workcell::{default_bases, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use nalgebra::{Matrix4, Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use std::fmt;

/// How far from 1 a base quaternion's norm may be before it is refused.
pub const QUATERNION_TOLERANCE: f64 = 1e-6;

/// Which algebra evaluates a request.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AlgebraName {
    /// Conformal geometric algebra motors.
    Cga,
    /// Dual quaternions.
    Dq,
}

impl AlgebraName {
    /// Parses `"cga"` or `"dq"`.
    pub fn parse(s: &str) -> Result<Self, EvalError> {
        match s {
            "cga" => Ok(AlgebraName::Cga),
            "dq" => Ok(AlgebraName::Dq),
            other => Err(EvalError::Request(format!("unknown algebra '{other}' (expected \"cga\" or \"dq\")"))),
        }
    }

    /// The name on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            AlgebraName::Cga => "cga",
            AlgebraName::Dq => "dq",
        }
    }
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
    /// Not JSON, or not a request.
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
    /// A configuration could not be evaluated.
    Configuration {
        /// Index in `configurations`.
        index: usize,
        /// Why.
        error: CdtsError,
    },
}

impl fmt::Display for EvalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EvalError::Json(e) => write!(f, "invalid request JSON: {e}"),
            EvalError::Request(e) => write!(f, "invalid request: {e}"),
            EvalError::Model(e) => write!(f, "robot: {e}"),
            EvalError::Configuration { index, error } => write!(f, "configuration {index}: {error}"),
            EvalError::Sample { index, message } => write!(f, "sample {index}: {message}"),
        }
    }
}

impl std::error::Error for EvalError {}

/// A base pose as written in a request.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BaseSpec {
    /// `[x, y, z]` in metres.
    #[serde(default)]
    pub translation: [f64; 3],
    /// `[w, x, y, z]`, unit.
    #[serde(default = "identity_quaternion")]
    pub quaternion: [f64; 4],
}

fn identity_quaternion() -> [f64; 4] {
    [1.0, 0.0, 0.0, 0.0]
}

impl BaseSpec {
    /// The pose, refusing non-finite numbers and quaternions whose norm is not 1.
    pub fn pose(&self, arm: usize) -> Result<Pose, EvalError> {
        let bad = |what: &str| EvalError::Request(format!("bases[{arm}]: {what}"));
        if self.translation.iter().chain(self.quaternion.iter()).any(|x| !x.is_finite()) {
            return Err(bad("non-finite number"));
        }
        let [w, x, y, z] = self.quaternion;
        let q = Quaternion::new(w, x, y, z);
        if (q.norm() - 1.0).abs() > QUATERNION_TOLERANCE {
            return Err(bad(&format!("quaternion norm {} is not 1 (tolerance {QUATERNION_TOLERANCE:e})", q.norm())));
        }
        let [tx, ty, tz] = self.translation;
        Ok(Pose { rotation: UnitQuaternion::new_normalize(q), translation: Vector3::new(tx, ty, tz) })
    }
}

/// A `cdts eval` request.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Request {
    /// `"cga"` (default) or `"dq"`.
    #[serde(default)]
    pub algebra: Option<String>,
    /// `"decoupled"` (default) or `"screw"`.
    #[serde(default)]
    pub log: Option<String>,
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
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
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
}

/// The cooperative point pair in a response.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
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
    /// [`cdts_core::cooperative::COINCIDENCE_DISTANCE`]): the point pair then vanishes.
    pub degenerate: bool,
}

fn point_pair_result(s: &CdtsState<Motor<f64>>, pair: &mut PointPairState) -> PointPairResult {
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
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Response {
    /// The algebra used.
    pub algebra: String,
    /// The log convention used.
    pub log: String,
    /// Names of the 8 motor coefficients, in order.
    pub motor_basis: Vec<String>,
    /// One entry per configuration.
    pub results: Vec<EvalResult>,
}

/// Command-line overrides of the request's `algebra` and `log`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Overrides {
    /// `--algebra`.
    pub algebra: Option<AlgebraName>,
    /// `--log`.
    pub log: Option<LogConvention>,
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
type Extras<A> = fn(&CdtsState<A>, &mut PointPairState) -> Option<PointPairResult>;

fn evaluate_with<A: MotorAlgebra<Scalar = f64>>(
    model: ArmModel,
    bases: &[Pose],
    convention: LogConvention,
    configurations: &[Vec<f64>],
    extras: Extras<A>,
) -> Result<Vec<EvalResult>, EvalError> {
    let n = model.dof();
    let expected = n * bases.len();
    for (index, q) in configurations.iter().enumerate() {
        if q.len() != expected {
            let error = CdtsError::Kinematics(KinematicsError::Dimension { expected, found: q.len() });
            return Err(EvalError::Configuration { index, error });
        }
    }
    let mut results = Vec::with_capacity(configurations.len());
    if let [base] = bases {
        let chain = Chain::<A>::new(model, base);
        let mut s = chain.state();
        for (index, q) in configurations.iter().enumerate() {
            chain
                .evaluate(q, &mut s)
                .map_err(|e| EvalError::Configuration { index, error: CdtsError::Kinematics(e) })?;
            results.push(EvalResult {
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
            });
        }
        return Ok(results);
    }
    let arms = DualArm::<A>::new(Chain::new(model.clone(), &bases[0]), Chain::new(model, &bases[1]), convention);
    let mut s = arms.state();
    let mut pair = PointPairState::new(arms.arm1.dof(), arms.arm2.dof());
    for (index, q) in configurations.iter().enumerate() {
        arms.evaluate(q, &mut s).map_err(|error| EvalError::Configuration { index, error })?;
        results.push(EvalResult {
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
            pointpair: extras(&s, &mut pair),
        });
    }
    Ok(results)
}

/// Evaluates a parsed request.
pub fn evaluate(request: &Request, overrides: Overrides) -> Result<Response, EvalError> {
    let algebra = match overrides.algebra {
        Some(a) => a,
        None => AlgebraName::parse(request.algebra.as_deref().unwrap_or("cga"))?,
    };
    let convention = match overrides.log {
        Some(c) => c,
        None => parse_convention(request.log.as_deref().unwrap_or("decoupled"))?,
    };
    let bases: Vec<Pose> = match &request.bases {
        None => default_bases().to_vec(),
        Some(specs) if specs.is_empty() || specs.len() > 2 => {
            return Err(EvalError::Request(format!("\"bases\" must hold 1 or 2 poses, found {}", specs.len())));
        }
        Some(specs) => specs.iter().enumerate().map(|(i, b)| b.pose(i)).collect::<Result<_, _>>()?,
    };
    let model = load_model(request.robot.as_deref().unwrap_or("panda"), request.ee_frame.as_deref())?;
    let (results, basis) = match algebra {
        AlgebraName::Cga => (
            evaluate_with::<Motor<f64>>(model, &bases, convention, &request.configurations, |s, pair| {
                Some(point_pair_result(s, pair))
            })?,
            Motor::<f64>::BASIS,
        ),
        AlgebraName::Dq => (
            evaluate_with::<DualQuaternion<f64>>(model, &bases, convention, &request.configurations, |_, _| None)?,
            DualQuaternion::<f64>::BASIS,
        ),
    };
    Ok(Response {
        algebra: algebra.name().to_string(),
        log: convention.name().to_string(),
        motor_basis: basis.iter().map(|s| s.to_string()).collect(),
        results,
    })
}

/// Parses the request text, evaluates it and returns the response text.
pub fn run(input: &str, overrides: Overrides) -> Result<String, EvalError> {
    let request: Request = serde_json::from_str(input).map_err(|e| EvalError::Json(e.to_string()))?;
    let response = evaluate(&request, overrides)?;
    serde_json::to_string(&response).map_err(|e| EvalError::Json(e.to_string()))
}
