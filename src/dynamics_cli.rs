//! `cdts dynamics`: rigid-body dynamics of one arm as a batch, like `cdts eval`.
//!
//! ```text
//! request:  {"robot": "panda" | "<URDF path>", "ee_frame": "...",   (panda default: panda_hand_tcp)
//!            "backend": "native" | "canonical",                       (default: canonical)
//!            "gravity": [0, 0, -9.81],                                (optional)
//!            "samples": [{"q": [...], "v": [...], "a": [...], "tau": [...]}, ...]}
//!                                                  (v, a, tau default to zeros)
//! response: {"robot", "dof", "gravity", "backend",
//!            "results": [{"rnea_tau": τ(q, v, a), "mass_matrix": n x n (rows),
//!                         "gravity_tau": g(q),
//!                         "aba_ddq": q̈(q, v, tau)  or  "aba_error": "why",
//!                         "outside_limits": [joint indices]}]}   (only when some are)
//! ```
//!
//! The same bad-input rules as `cdts eval`: one message on stderr, nothing on stdout, a non-zero
//! exit, all or nothing, the results streamed ([`crate::batch`]). One exception keeps a batch
//! whole: forward dynamics can fail at a sample where the rest is well defined (a mass matrix
//! singular to working precision, as where a chain ends in massless fingers); that sample then
//! carries `aba_error` with the reason instead of `aba_ddq`, and the batch goes on.

use crate::batch::{self, fixed, ResultsWriter, REQUEST_LIMIT};
use crate::eval::{load_model, parse_backend, EvalError};
use cdts_algebra::Backend;
use cdts_cga::Motor;
use cdts_core::dynamics::{Dynamics, DynamicsError, GRAVITY};
use cdts_core::robot::Pose;
use nalgebra::{DMatrix, Vector3};
use serde::{Deserialize, Serialize};
use std::io::{Read, Write};

/// One sample of a request.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Sample {
    /// Joint positions.
    pub q: Vec<f64>,
    /// Joint velocities (default zeros).
    #[serde(default)]
    pub v: Option<Vec<f64>>,
    /// Joint accelerations for RNEA (default zeros).
    #[serde(default)]
    pub a: Option<Vec<f64>>,
    /// Joint torques for forward dynamics (default zeros).
    #[serde(default)]
    pub tau: Option<Vec<f64>>,
}

/// A `cdts dynamics` request.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Request {
    /// `"panda"` (default) or a URDF path.
    #[serde(default)]
    pub robot: Option<String>,
    /// The chain's last link (default `panda_hand_tcp` for the Panda; required for a URDF file).
    #[serde(default)]
    pub ee_frame: Option<String>,
    /// Gravity in the base frame (default `[0, 0, -9.81]`).
    #[serde(default)]
    pub gravity: Option<Vec<f64>>,
    /// The kinematics pass under the dynamics: `"canonical"` (default) or `"native"` (CGA
    /// motors composed by their own product).
    #[serde(default)]
    pub backend: Option<String>,
    /// The samples.
    pub samples: Vec<Sample>,
}

/// One result.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
pub struct SampleResult {
    /// `τ = M a + C v + g`.
    pub rnea_tau: Vec<f64>,
    /// `M(q)`, rows.
    pub mass_matrix: Vec<Vec<f64>>,
    /// `g(q)`.
    pub gravity_tau: Vec<f64>,
    /// `q̈ = M⁻¹ (τ - C v - g)`, absent where forward dynamics has no finite answer.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub aba_ddq: Option<Vec<f64>>,
    /// Why forward dynamics has no answer at this sample (present exactly when `aba_ddq` is not).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub aba_error: Option<String>,
    /// Indices of the joints of `q` outside their URDF position limits (evaluated all the same).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub outside_limits: Option<Vec<usize>>,
}

/// A `cdts dynamics` response.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
pub struct Response {
    /// The robot.
    pub robot: String,
    /// Number of joints.
    pub dof: usize,
    /// Gravity used.
    pub gravity: [f64; 3],
    /// The backend that answered.
    pub backend: String,
    /// One per sample.
    pub results: Vec<SampleResult>,
    /// What the URDF reader noticed without refusing the file ([`cdts_core::robot::ArmModel::warnings`]);
    /// absent when there is nothing to say.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
}

/// A validated request.
struct Batch<'a> {
    robot: String,
    dynamics: Dynamics<Motor<f64>>,
    gravity: [f64; 3],
    samples: &'a [Sample],
}

fn prepare(request: &Request, backend: Option<Backend>) -> Result<Batch<'_>, EvalError> {
    let requested = parse_backend(request.backend.as_deref().unwrap_or("canonical"))?;
    let backend = backend.unwrap_or(requested);
    let robot = request.robot.clone().unwrap_or_else(|| "panda".into());
    let gravity = match &request.gravity {
        None => [GRAVITY.x, GRAVITY.y, GRAVITY.z],
        Some(g) => fixed::<3>("\"gravity\"", g).map_err(EvalError::Request)?,
    };
    let model = load_model(&robot, request.ee_frame.as_deref())?;
    let mut dynamics = Dynamics::<Motor<f64>>::new(model, &Pose::identity()).with_backend(backend);
    dynamics.gravity = Vector3::from(gravity);
    Ok(Batch { robot, dynamics, gravity, samples: &request.samples })
}

/// A sample's joint vector (`zeros` where the field is absent), of length `n`.
fn joint_field<'a>(
    index: usize,
    name: &str,
    given: Option<&'a Vec<f64>>,
    zeros: &'a [f64],
) -> Result<&'a [f64], EvalError> {
    let x = given.map_or(zeros, |x| &x[..]);
    if x.len() != zeros.len() {
        let message = format!("\"{name}\": expected {} values, found {}", zeros.len(), x.len());
        return Err(EvalError::Sample { index, message });
    }
    Ok(x)
}

/// Evaluates every sample in order and hands each result to `sink`.
fn evaluate_samples(
    batch: &Batch<'_>,
    sink: &mut dyn FnMut(SampleResult) -> Result<(), EvalError>,
) -> Result<(), EvalError> {
    let dynamics = &batch.dynamics;
    let model = dynamics.chain().model();
    let n = dynamics.dof();
    let (lower, upper) = (model.lower_limits(), model.upper_limits());
    let mut s = dynamics.state();
    let zeros = vec![0.0; n];
    let (mut rnea, mut g, mut ddq) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut m = DMatrix::zeros(n, n);
    for (index, sample) in batch.samples.iter().enumerate() {
        let fail = |message: String| EvalError::Sample { index, message };
        let q = joint_field(index, "q", Some(&sample.q), &zeros)?;
        let v = joint_field(index, "v", sample.v.as_ref(), &zeros)?;
        let a = joint_field(index, "a", sample.a.as_ref(), &zeros)?;
        let tau = joint_field(index, "tau", sample.tau.as_ref(), &zeros)?;
        if let Some(message) = batch::prismatic_out_of_range(model, q) {
            return Err(fail(format!("\"q\": {message}")));
        }
        // Overflow anywhere is a refusal naming the quantity; only a singular mass matrix, a
        // property of the robot at q, leaves the sample's other results standing.
        let named = |quantity: &'static str| move |e: DynamicsError| fail(format!("{quantity}: {e}"));
        dynamics.rnea(q, v, a, &mut s, &mut rnea).map_err(named("rnea_tau"))?;
        dynamics.gravity_torque(q, &mut s, &mut g).map_err(named("gravity_tau"))?;
        dynamics.mass_matrix(q, &mut s, &mut m).map_err(named("mass_matrix"))?;
        let (aba_ddq, aba_error) = match dynamics.forward(q, v, tau, &mut s, &mut ddq) {
            Ok(()) => (Some(ddq.clone()), None),
            Err(e @ DynamicsError::MassMatrix { .. }) => (None, Some(e.to_string())),
            Err(e) => return Err(named("aba_ddq")(e)),
        };
        sink(SampleResult {
            rnea_tau: rnea.clone(),
            mass_matrix: m.row_iter().map(|r| r.iter().copied().collect()).collect(),
            gravity_tau: g.clone(),
            aba_ddq,
            aba_error,
            outside_limits: Some(batch::outside_limits(q, &lower, &upper)).filter(|v| !v.is_empty()),
        })?;
    }
    Ok(())
}

/// Evaluates a parsed request into memory (a library convenience; the program streams with
/// [`run`]).
pub fn evaluate(request: &Request, backend: Option<Backend>) -> Result<Response, EvalError> {
    let batch = prepare(request, backend)?;
    let mut results = Vec::with_capacity(batch.samples.len());
    evaluate_samples(&batch, &mut |r| {
        results.push(r);
        Ok(())
    })?;
    Ok(Response { results, ..header(&batch) })
}

/// The response without its results.
fn header(batch: &Batch<'_>) -> Response {
    Response {
        robot: batch.robot.clone(),
        dof: batch.dynamics.dof(),
        gravity: batch.gravity,
        backend: batch.dynamics.chain().backend().name().to_string(),
        results: vec![],
        warnings: batch.dynamics.chain().model().warnings.clone(),
    }
}

/// Reads a request from `input` (at most [`REQUEST_LIMIT`] bytes), checks every sample, then
/// writes the response to `output` one result at a time. On an error nothing is written.
/// `backend` overrides the request's.
pub fn run(input: impl Read, output: impl Write, backend: Option<Backend>) -> Result<(), EvalError> {
    let request: Request = batch::read_json(input, REQUEST_LIMIT)?;
    let batch = prepare(&request, backend)?;
    evaluate_samples(&batch, &mut |_| Ok(()))?;
    let mut writer = ResultsWriter::begin(output, &header(&batch))?;
    evaluate_samples(&batch, &mut |r| writer.push(&r).map_err(EvalError::from))?;
    writer.finish()?;
    Ok(())
}
