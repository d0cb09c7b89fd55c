//! Helpers shared by the cross-crate suites: random motors, reference data, finite differences
//! of the trait layer's maps in an algebra's own coordinates.
#![allow(dead_code)]

pub mod cli;
pub mod urdf;

/// A directory of this test process's own, removed when dropped.
pub struct TempDir(pub std::path::PathBuf);

impl TempDir {
    pub fn new(name: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("cdts-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        TempDir(dir)
    }

    /// Writes `text` to `file` in the directory and returns its path.
    pub fn write(&self, file: &str, text: &str) -> String {
        let path = self.0.join(file);
        std::fs::write(&path, text).expect("write temp file");
        path.to_str().expect("UTF-8 path").to_string()
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.0).ok();
    }
}

use cdts_algebra::{LogConvention, MotorAlgebra};
use cdts_core::space::{CdtsBackend, DualArm};
use nalgebra::{DMatrix, DVector};

/// A test's JSON reference file from `tests/data/`.
pub fn reference(name: &str) -> serde_json::Value {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// A JSON array of numbers.
pub fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array().expect("array").iter().map(|x| x.as_f64().expect("number")).collect()
}

/// A JSON matrix (list of rows).
pub fn matrix(v: &serde_json::Value) -> DMatrix<f64> {
    let rows: Vec<Vec<f64>> = v.as_array().expect("rows").iter().map(numbers).collect();
    DMatrix::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j])
}

// The suite's own draws (random motors up to ~3.5 rad and 2 m per axis, principal-range
// generators), shared with the exported suite.
#[allow(unused_imports)]
pub use cdts_conformance::strategies::{motor, principal_generator, vec3};

pub fn to_d<const N: usize>(v: &nalgebra::SVector<f64, N>) -> DVector<f64> {
    DVector::from_iterator(N, v.iter().copied())
}

/// Relative error of the trait's log Jacobian against central differences (the suite's).
pub fn log_jacobian_error<A: MotorAlgebra<Scalar = f64>>(m: &A, c: LogConvention) -> f64 {
    cdts_conformance::algebra::log_jacobian_error(m, c).expect("unit motor")
}

/// `|a - b|` up to the double-cover sign.
pub fn pose_distance(a: &nalgebra::SVector<f64, 8>, b: &nalgebra::SVector<f64, 8>) -> f64 {
    (a - b).amax().min((a + b).amax())
}

/// Relative errors of J1, J2 (padded to 8 x 2n), Jr and Ja against central differences at `q`
/// (the suite's).
pub fn cdts_fd_errors<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(arms: &DualArm<A, B>, q: &[f64]) -> [f64; 4] {
    let mut s = arms.state();
    arms.evaluate(q, &mut s).unwrap();
    cdts_conformance::kinematics::analytic_jacobian_errors(arms, &s, q)
}
