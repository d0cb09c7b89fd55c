//! `cdts dynamics`: rigid-body dynamics of one arm as a batch, like `cdts eval`.
//!
//! ```text
//! request:  {"robot": "panda" | "<URDF path>", "ee_frame": "...",   (panda default: panda_hand_tcp)
//!            "backend": "native" | "canonical",                       (default: native)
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
//! With `"closed_chain"` ([`closed_chain`]), the request models two arms welded to one plate:
//! each sample holds both arms' joints, the per-arm results are stacked (the mass matrix block
//! diagonal, `aba_ddq` the arms without the plate), and each result adds the closed chain's
//! accelerations and the two weld wrenches.
//!
//! The same bad-input rules as `cdts eval`: one message on stderr, nothing on stdout, a non-zero
//! exit, all or nothing, the results streamed ([`crate::batch`]), and the samples read one at a
//! time, so that memory stays flat in their number ([`run`]). One exception keeps a batch
//! whole: forward dynamics can fail at a sample where the rest is well defined (a mass matrix
//! singular to working precision, as where a chain ends in massless fingers); that sample then
//! carries `aba_error` with the reason instead of `aba_ddq`, and the batch goes on.

pub mod closed_chain;

use crate::batch::{self, fixed, ResultsWriter, REQUEST_LIMIT};
use crate::eval::{load_model, parse_backend, EvalError};
use cdts_algebra::Backend;
use cdts_cga::Motor;
use cdts_core::dynamics::{ClosedChain, ClosedChainState, DynamicsState};
use cdts_core::dynamics::{Dynamics, DynamicsError, GRAVITY};
use cdts_core::kinematics::KinematicsBackend;
use cdts_core::robot::Pose;
use closed_chain::{ClosedChainResult, ClosedChainSpec, PlateStateSpec};
use nalgebra::{DMatrix, Vector3};
use schemars::JsonSchema;
use serde::de::IgnoredAny;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::io::{Read, Write};

/// One sample of a request.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq, JsonSchema)]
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
    /// The plate's state, in a closed-chain request only (default: where hand 1 holds it,
    /// moving with hand 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plate: Option<PlateStateSpec>,
}

/// A `cdts dynamics` request.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq, JsonSchema)]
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
    /// The kinematics pass under the dynamics: `"native"` (default: each algebra in its own sparse
    /// products) or `"canonical"` (the canonical chart, the cross-check).
    #[serde(default)]
    pub backend: Option<String>,
    /// Two arms of `robot` welded to one plate ([`closed_chain`]); absent: one arm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub closed_chain: Option<ClosedChainSpec>,
    /// The samples.
    pub samples: Vec<Sample>,
}

/// One result.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq, JsonSchema)]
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
    /// In a closed-chain request: the accelerations under the welds and the weld wrenches.
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub closed_chain: Option<ClosedChainResult>,
    /// Why the closed chain has no answer at this sample (present exactly when a closed-chain
    /// request's `closed_chain` is not).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub closed_chain_error: Option<String>,
}

/// A `cdts dynamics` response.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq, JsonSchema)]
pub struct Response {
    /// The robot.
    pub robot: String,
    /// Number of joints (of both arms in a closed-chain request).
    pub dof: usize,
    /// Gravity used.
    pub gravity: [f64; 3],
    /// The backend that answered.
    pub backend: String,
    /// The closed chain's setting, its defaults written out (a closed-chain request only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub closed_chain: Option<ClosedChainSpec>,
    /// One per sample.
    pub results: Vec<SampleResult>,
    /// What the URDF reader noticed without refusing the file ([`cdts_core::robot::ArmModel::warnings`]);
    /// absent when there is nothing to say.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
}

/// A request's fields but its samples, which are read one at a time ([`run`]).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
struct Settings {
    #[serde(default)]
    robot: Option<String>,
    #[serde(default)]
    ee_frame: Option<String>,
    #[serde(default)]
    gravity: Option<Vec<f64>>,
    #[serde(default)]
    backend: Option<String>,
    #[serde(default)]
    closed_chain: Option<ClosedChainSpec>,
    /// Required, skipped here.
    #[allow(dead_code)]
    samples: IgnoredAny,
}

/// A validated request: the model, each arm's dynamics (one, or the closed chain's two) and
/// gravity.
struct Batch<B: KinematicsBackend> {
    robot: String,
    arms: Vec<Dynamics<Motor<f64>, B>>,
    gravity: [f64; 3],
    closed: Option<(ClosedChainSpec, ClosedChain<Motor<f64>, B>)>,
}

/// The backend a request names (`"canonical"` unless given), or the override.
fn backend_of(requested: Option<&str>, backend: Option<Backend>) -> Result<Backend, EvalError> {
    let requested = parse_backend(requested.unwrap_or("native"))?;
    Ok(backend.unwrap_or(requested))
}

fn prepare<B: KinematicsBackend>(
    robot: Option<&str>,
    ee_frame: Option<&str>,
    gravity: Option<&[f64]>,
    closed_chain: Option<&ClosedChainSpec>,
) -> Result<Batch<B>, EvalError> {
    let robot = robot.unwrap_or("panda").to_string();
    let gravity = match gravity {
        None => [GRAVITY.x, GRAVITY.y, GRAVITY.z],
        Some(g) => fixed::<3>("\"gravity\"", g).map_err(EvalError::Request)?,
    };
    let model = load_model(&robot, ee_frame)?;
    if let Some(spec) = closed_chain {
        let chain = spec.build::<B>(&model, Vector3::from(gravity))?;
        return Ok(Batch { robot, arms: chain.arms().to_vec(), gravity, closed: Some((spec.resolved(), chain)) });
    }
    let mut dynamics = Dynamics::<Motor<f64>, B>::new(model, &Pose::identity());
    dynamics.gravity = Vector3::from(gravity);
    Ok(Batch { robot, arms: vec![dynamics], gravity, closed: None })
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

/// The per-sample evaluation with its reused buffers.
struct SampleEvaluator<'a, B: KinematicsBackend> {
    batch: &'a Batch<B>,
    states: Vec<DynamicsState<Motor<f64>, B>>,
    closed: Option<ClosedChainState<Motor<f64>, B>>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    zeros: Vec<f64>,
    rnea: Vec<f64>,
    g: Vec<f64>,
    ddq: Vec<f64>,
    /// Each arm's mass matrix.
    arm_mass: Vec<DMatrix<f64>>,
}

impl<'a, B: KinematicsBackend> SampleEvaluator<'a, B> {
    fn new(batch: &'a Batch<B>) -> Self {
        let models = batch.arms.iter().map(|d| d.chain().model());
        let n: usize = batch.arms.iter().map(Dynamics::dof).sum();
        SampleEvaluator {
            batch,
            states: batch.arms.iter().map(Dynamics::state).collect(),
            closed: batch.closed.as_ref().map(|(_, chain)| chain.state()),
            lower: models.clone().flat_map(|m| m.lower_limits()).collect(),
            upper: models.flat_map(|m| m.upper_limits()).collect(),
            zeros: vec![0.0; n],
            rnea: vec![0.0; n],
            g: vec![0.0; n],
            ddq: vec![0.0; n],
            arm_mass: batch.arms.iter().map(|d| DMatrix::zeros(d.dof(), d.dof())).collect(),
        }
    }

    /// The result of sample `index`, or why it has none.
    fn evaluate(&mut self, index: usize, sample: &Sample) -> Result<SampleResult, EvalError> {
        let fail = |message: String| EvalError::Sample { index, message };
        let zeros = &self.zeros;
        let q = joint_field(index, "q", Some(&sample.q), zeros)?;
        let v = joint_field(index, "v", sample.v.as_ref(), zeros)?;
        let a = joint_field(index, "a", sample.a.as_ref(), zeros)?;
        let tau = joint_field(index, "tau", sample.tau.as_ref(), zeros)?;
        if self.batch.closed.is_none() {
            closed_chain::refuse_plate(index, sample.plate.as_ref())?;
        }
        // Overflow anywhere is a refusal naming the quantity; only a singular mass matrix, a
        // property of the robot at q, leaves the sample's other results standing.
        let named = |quantity: &'static str| move |e: DynamicsError| fail(format!("{quantity}: {e}"));
        let mut aba_error = None;
        let mut offset = 0;
        for (k, dynamics) in self.batch.arms.iter().enumerate() {
            let r = offset..offset + dynamics.dof();
            offset = r.end;
            let (q, v, a, tau) = (&q[r.clone()], &v[r.clone()], &a[r.clone()], &tau[r.clone()]);
            if let Some(message) = batch::prismatic_out_of_range(dynamics.chain().model(), q) {
                return Err(fail(format!("\"q\": {message}")));
            }
            let s = &mut self.states[k];
            dynamics.rnea(q, v, a, s, &mut self.rnea[r.clone()]).map_err(named("rnea_tau"))?;
            dynamics.gravity_torque(q, s, &mut self.g[r.clone()]).map_err(named("gravity_tau"))?;
            dynamics.mass_matrix(q, s, &mut self.arm_mass[k]).map_err(named("mass_matrix"))?;
            match dynamics.forward(q, v, tau, s, &mut self.ddq[r]) {
                Ok(()) => {}
                Err(e @ DynamicsError::MassMatrix { .. }) => aba_error = aba_error.or(Some(self.arm_error(k, e))),
                Err(e) => return Err(named("aba_ddq")(e)),
            }
        }
        let (closed_chain, closed_chain_error) = match (&self.batch.closed, &mut self.closed) {
            (Some((_, chain)), Some(state)) => {
                match closed_chain::evaluate(chain, state, index, q, v, tau, sample.plate.as_ref())? {
                    Ok(result) => (Some(result), None),
                    Err(why) => (None, Some(why)),
                }
            }
            _ => (None, None),
        };
        Ok(SampleResult {
            rnea_tau: self.rnea.clone(),
            mass_matrix: self.mass_matrix_rows(),
            gravity_tau: self.g.clone(),
            aba_ddq: Some(self.ddq.clone()).filter(|_| aba_error.is_none()),
            aba_error,
            outside_limits: Some(batch::outside_limits(q, &self.lower, &self.upper)).filter(|v| !v.is_empty()),
            closed_chain,
            closed_chain_error,
        })
    }

    /// A singular mass matrix's message, naming the arm when there are two.
    fn arm_error(&self, k: usize, e: DynamicsError) -> String {
        match self.batch.arms.len() {
            1 => e.to_string(),
            _ => format!("arm {}: {e}", k + 1),
        }
    }

    /// The arms' mass matrices as one block-diagonal matrix, by rows.
    fn mass_matrix_rows(&self) -> Vec<Vec<f64>> {
        let n = self.zeros.len();
        let mut rows = Vec::with_capacity(n);
        let mut offset = 0;
        for m in &self.arm_mass {
            for row in m.row_iter() {
                let mut full = vec![0.0; n];
                full[offset..offset + m.ncols()].iter_mut().zip(row.iter()).for_each(|(x, y)| *x = *y);
                rows.push(full);
            }
            offset += m.ncols();
        }
        rows
    }
}

/// Evaluates a parsed request into memory (a library convenience; the program streams with
/// [`run`]).
pub fn evaluate(request: &Request, backend: Option<Backend>) -> Result<Response, EvalError> {
    let backend = backend_of(request.backend.as_deref(), backend)?;
    crate::with_backend!(backend, B => {
        let batch = prepare::<B>(
            request.robot.as_deref(),
            request.ee_frame.as_deref(),
            request.gravity.as_deref(),
            request.closed_chain.as_ref(),
        )?;
        let mut evaluator = SampleEvaluator::new(&batch);
        let samples = request.samples.iter().enumerate();
        let results = samples.map(|(i, s)| evaluator.evaluate(i, s)).collect::<Result<Vec<_>, _>>()?;
        Ok(Response { results, ..header(&batch) })
    })
}

/// The response without its results.
fn header<B: KinematicsBackend>(batch: &Batch<B>) -> Response {
    let first = &batch.arms[0];
    Response {
        robot: batch.robot.clone(),
        dof: batch.arms.iter().map(Dynamics::dof).sum(),
        gravity: batch.gravity,
        backend: first.chain().backend().name().to_string(),
        closed_chain: batch.closed.as_ref().map(|(spec, _)| spec.clone()),
        results: vec![],
        warnings: first.chain().model().warnings.clone(),
    }
}

/// Reads a request from `input` (at most [`REQUEST_LIMIT`] bytes), checks every sample, then
/// writes the response to `output` one result at a time. On an error nothing is written.
/// `backend` overrides the request's.
///
/// Memory does not grow with the number of samples: the request is copied to an unnamed
/// temporary file and read from there three times, each sample held only while it
/// is evaluated: once for the other fields (which may stand before or after `"samples"`), once
/// to check every sample, once to write the results.
pub fn run(input: impl Read, output: impl Write, backend: Option<Backend>) -> Result<(), EvalError> {
    let mut spool = Spool::copy(input, REQUEST_LIMIT)?;
    let settings: Settings = batch::read_object(spool.reader()?, REQUEST_LIMIT)?;
    let backend = backend_of(settings.backend.as_deref(), backend)?;
    crate::with_backend!(backend, B => {
        let batch = prepare::<B>(
            settings.robot.as_deref(),
            settings.ee_frame.as_deref(),
            settings.gravity.as_deref(),
            settings.closed_chain.as_ref(),
        )?;
        let mut evaluator = SampleEvaluator::new(&batch);
        for_each_sample(spool.reader()?, |index, sample| evaluator.evaluate(index, &sample).map(drop))?;
        let mut writer = ResultsWriter::begin(output, &header(&batch))?;
        for_each_sample(spool.reader()?, |index, sample| {
            let result = evaluator.evaluate(index, &sample)?;
            writer.push(&result).map_err(EvalError::from)
        })?;
        writer.finish()?;
        Ok(())
    })
}

/// A request copied to a temporary file that has no name (removed as soon as it is open), read
/// again from its start as often as needed.
struct Spool {
    file: std::fs::File,
}

impl Spool {
    /// Copies at most `limit` bytes of `input`; a longer input is refused.
    fn copy(input: impl Read, limit: u64) -> Result<Self, EvalError> {
        let spool_error =
            |e: std::io::Error| EvalError::Json(format!("cannot keep the request in a temporary file: {e}"));
        let dir = std::env::temp_dir();
        let mut file = None;
        for attempt in 0..16u32 {
            let stamp = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos());
            let path = dir.join(format!(".cdts-request-{}-{stamp}-{attempt}", std::process::id()));
            match std::fs::OpenOptions::new().read(true).write(true).create_new(true).open(&path) {
                Ok(f) => {
                    let _ = std::fs::remove_file(&path);
                    file = Some(f);
                    break;
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => return Err(spool_error(e)),
            }
        }
        let mut file = file.ok_or_else(|| spool_error(std::io::ErrorKind::AlreadyExists.into()))?;
        // Not an object (`/dev/zero`, an array) is refused before anything is copied.
        let mut input = std::io::BufReader::with_capacity(1 << 16, input.take(limit + 1));
        let (skipped, first) = batch::skip_white_space(&mut input).map_err(|e| EvalError::Json(e.to_string()))?;
        batch::expect_object(first)?;
        let copied = skipped + std::io::copy(&mut input, &mut file).map_err(|e| EvalError::Json(e.to_string()))?;
        if copied > limit {
            return Err(EvalError::Json(format!("the request is larger than the limit of {limit} bytes")));
        }
        Ok(Spool { file })
    }

    /// A reader from the start.
    fn reader(&mut self) -> Result<&std::fs::File, EvalError> {
        use std::io::Seek;
        self.file.rewind().map_err(|e| EvalError::Json(format!("cannot read the request back: {e}")))?;
        Ok(&self.file)
    }
}

/// Hands each sample of the request's `"samples"` to `visit`, one at a time, as it is parsed
/// (every other field skipped); the first error of `visit` ends the reading and is returned.
fn for_each_sample(
    input: impl Read,
    visit: impl FnMut(usize, Sample) -> Result<(), EvalError>,
) -> Result<(), EvalError> {
    let mut stop = None;
    let seed = RequestSamples { visit, stop: &mut stop, index: 0 };
    let mut de = serde_json::Deserializer::from_reader(std::io::BufReader::with_capacity(1 << 16, input));
    let parsed = serde::de::DeserializeSeed::deserialize(seed, &mut de).and_then(|()| de.end());
    match (stop, parsed) {
        (Some(e), _) => Err(e),
        (None, Err(e)) => Err(EvalError::Json(e.to_string())),
        (None, Ok(())) => Ok(()),
    }
}

/// The request object, visited for its samples.
struct RequestSamples<'s, F> {
    visit: F,
    stop: &'s mut Option<EvalError>,
    index: usize,
}

impl<'de, F: FnMut(usize, Sample) -> Result<(), EvalError>> serde::de::DeserializeSeed<'de> for RequestSamples<'_, F> {
    type Value = ();
    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_map(self)
    }
}

impl<'de, F: FnMut(usize, Sample) -> Result<(), EvalError>> serde::de::Visitor<'de> for RequestSamples<'_, F> {
    type Value = ();
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a request object")
    }
    fn visit_map<M: serde::de::MapAccess<'de>>(mut self, mut map: M) -> Result<(), M::Error> {
        while let Some(key) = map.next_key::<std::borrow::Cow<'de, str>>()? {
            if key == "samples" {
                map.next_value_seed(SampleSeq(&mut self))?;
            } else {
                map.next_value::<IgnoredAny>()?;
            }
        }
        Ok(())
    }
}

/// The `"samples"` array, visited element by element.
struct SampleSeq<'a, 's, F>(&'a mut RequestSamples<'s, F>);

impl<'de, F: FnMut(usize, Sample) -> Result<(), EvalError>> serde::de::DeserializeSeed<'de> for SampleSeq<'_, '_, F> {
    type Value = ();
    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_seq(self)
    }
}

impl<'de, F: FnMut(usize, Sample) -> Result<(), EvalError>> serde::de::Visitor<'de> for SampleSeq<'_, '_, F> {
    type Value = ();
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("an array of samples")
    }
    fn visit_seq<S: serde::de::SeqAccess<'de>>(self, mut seq: S) -> Result<(), S::Error> {
        let r = self.0;
        while let Some(sample) = seq.next_element::<Sample>()? {
            if let Err(e) = (r.visit)(r.index, sample) {
                *r.stop = Some(e);
                return Err(serde::de::Error::custom("stopped"));
            }
            r.index += 1;
        }
        Ok(())
    }
}
