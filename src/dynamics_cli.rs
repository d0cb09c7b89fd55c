//! `cdts dynamics`: rigid-body dynamics of one arm as a batch, like `cdts eval`.
//!
//! ```text
//! request:  {"robot": "panda" | "<URDF path>", "ee_frame": "...",   (panda default: panda_hand_tcp)
//!            "gravity": [0, 0, -9.81],                                (optional)
//!            "samples": [{"q": [...], "v": [...], "a": [...], "tau": [...]}, ...]}
//!                                                  (v, a, tau default to zeros)
//! response: {"robot", "dof", "gravity",
//!            "results": [{"rnea_tau": τ(q, v, a), "mass_matrix": n x n (rows),
//!                         "gravity_tau": g(q), "aba_ddq": q̈(q, v, tau)}]}
//! ```
//!
//! The same bad-input rules as `cdts eval`: one message on stderr, nothing on stdout, a non-zero
//! exit, all or nothing.

use crate::eval::{load_model, EvalError};
use cdts_cga::Motor;
use cdts_core::dynamics::{Dynamics, GRAVITY};
use cdts_core::robot::Pose;
use nalgebra::{DMatrix, Vector3};
use serde::{Deserialize, Serialize};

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
    pub gravity: Option<[f64; 3]>,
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
    /// `q̈ = M⁻¹ (τ - C v - g)`.
    pub aba_ddq: Vec<f64>,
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
    /// One per sample.
    pub results: Vec<SampleResult>,
}

/// Evaluates a parsed request.
pub fn evaluate(request: &Request) -> Result<Response, EvalError> {
    let robot = request.robot.clone().unwrap_or_else(|| "panda".into());
    let model = load_model(&robot, request.ee_frame.as_deref())?;
    let mut dynamics = Dynamics::<Motor<f64>>::new(model, &Pose::identity());
    let gravity = request.gravity.unwrap_or([GRAVITY.x, GRAVITY.y, GRAVITY.z]);
    if gravity.iter().any(|g| !g.is_finite()) {
        return Err(EvalError::Request("\"gravity\": non-finite number".into()));
    }
    dynamics.gravity = Vector3::from(gravity);
    let n = dynamics.dof();
    let mut s = dynamics.state();
    let mut results = Vec::with_capacity(request.samples.len());
    let zeros = vec![0.0; n];
    for (index, sample) in request.samples.iter().enumerate() {
        let fail = |message: String| EvalError::Sample { index, message };
        let field = |name: &str, x: &Option<Vec<f64>>| -> Result<Vec<f64>, EvalError> {
            let x = x.clone().unwrap_or_else(|| zeros.clone());
            if x.len() != n {
                return Err(fail(format!("\"{name}\": expected {n} values, found {}", x.len())));
            }
            Ok(x)
        };
        let (v, a, tau) = (field("v", &sample.v)?, field("a", &sample.a)?, field("tau", &sample.tau)?);
        let q = field("q", &Some(sample.q.clone()))?;
        let (mut rnea, mut g, mut ddq) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let mut m = DMatrix::zeros(n, n);
        dynamics.rnea(&q, &v, &a, &mut s, &mut rnea).map_err(|e| fail(e.to_string()))?;
        dynamics.gravity_torque(&q, &mut s, &mut g).map_err(|e| fail(e.to_string()))?;
        dynamics.mass_matrix(&q, &mut s, &mut m).map_err(|e| fail(e.to_string()))?;
        dynamics.forward(&q, &v, &tau, &mut s, &mut ddq).map_err(|e| fail(e.to_string()))?;
        results.push(SampleResult {
            rnea_tau: rnea,
            mass_matrix: m.row_iter().map(|r| r.iter().copied().collect()).collect(),
            gravity_tau: g,
            aba_ddq: ddq,
        });
    }
    Ok(Response { robot, dof: n, gravity, results })
}

/// Parses the request text, evaluates it and returns the response text.
pub fn run(input: &str) -> Result<String, EvalError> {
    let request: Request = serde_json::from_str(input).map_err(|e| EvalError::Json(e.to_string()))?;
    serde_json::to_string(&evaluate(&request)?).map_err(|e| EvalError::Json(e.to_string()))
}
