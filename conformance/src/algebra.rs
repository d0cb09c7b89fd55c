//! The algebra's own operations: group laws, exp and log, and their Jacobians.

use crate::strategies::{motor, principal_generator};
use crate::{run_cases, within, Config, Failure};
use cdts_algebra::finite_difference::{central_jacobian, relative_error};
use cdts_algebra::{AlgebraError, Generator, LogConvention, MotorAlgebra, MotorChart};
use nalgebra::{DMatrix, DVector, SVector, Vector3};
use proptest::test_runner::TestCaseError;

fn dense<const N: usize>(v: &SVector<f64, N>) -> DVector<f64> {
    DVector::from_iterator(N, v.iter().copied())
}

/// `|a - b|` up to the double cover's sign.
fn pose_distance(a: &SVector<f64, 8>, b: &SVector<f64, 8>) -> f64 {
    (a - b).amax().min((a + b).amax())
}

fn group_laws_at<A: MotorAlgebra<Scalar = f64>>(a: A, b: A, c: A) -> Result<(), TestCaseError> {
    let ab = a.compose(&b);
    within("(ab)c - a(bc)", (ab.compose(&c).coefficients() - a.compose(&b.compose(&c)).coefficients()).amax(), 1e-13)?;
    within(
        "(ab)~ - b~a~",
        (ab.reverse().coefficients() - b.reverse().compose(&a.reverse()).coefficients()).amax(),
        1e-13,
    )?;
    within("a a~ - 1", (a.compose(&a.reverse()).coefficients() - A::identity().coefficients()).amax(), 1e-13)?;
    within("left matrix of a times b - ab", (a.left_matrix() * b.coefficients() - ab.coefficients()).amax(), 1e-13)?;
    within("right matrix of b times a - ab", (b.right_matrix() * a.coefficients() - ab.coefficients()).amax(), 1e-13)?;
    within(
        "reverse matrix times a - a~",
        (A::reverse_matrix() * a.coefficients() - a.reverse().coefficients()).amax(),
        1e-15,
    )?;
    // The product is the composition of poses.
    within("H(ab) - H(a) H(b)", (ab.to_homogeneous() - a.to_homogeneous() * b.to_homogeneous()).amax(), 1e-12)?;
    let (r, t) = a.to_rotation_translation();
    let back = A::from_rotation_translation(&nalgebra::UnitQuaternion::from_matrix(&r), &t);
    within("the pose of a, read back", (back.to_homogeneous() - a.to_homogeneous()).amax(), 1e-13)?;
    within("translation of a", (a.translation() - t).amax(), 1e-13)
}

/// Associativity, the reverse as an anti-automorphism and as the inverse, the product's matrices,
/// and the product as the composition of poses, at random unit motors.
pub fn group_laws<A: MotorAlgebra<Scalar = f64>>(config: &Config) -> Result<(), Failure> {
    run_cases::<A, _>("group_laws", config, (motor::<A>(), motor::<A>(), motor::<A>()), |(a, b, c)| {
        group_laws_at(a, b, c)
    })
}

/// The exp Jacobian's relative error against central differences.
pub fn exp_jacobian_error<A: MotorAlgebra<Scalar = f64>>(g: &Generator<f64>, c: LogConvention) -> f64 {
    let (_, j) = A::exp_with_jacobian(g, c);
    let f = |x: &DVector<f64>| dense(&A::exp(&Generator::from_iterator(x.iter().copied()), c).coefficients());
    let fd = central_jacobian(f, &dense(g), 1e-6 * (1.0 + g.norm()));
    relative_error(&DMatrix::from_iterator(8, 6, j.iter().copied()), &fd)
}

/// The log Jacobian's relative error against central differences (off the unit manifold, the
/// algebra's own extension of its formula).
pub fn log_jacobian_error<A: MotorAlgebra<Scalar = f64>>(m: &A, c: LogConvention) -> Result<f64, AlgebraError> {
    let (_, j) = m.log_with_jacobian(c)?;
    let f = |x: &DVector<f64>| {
        let m = A::from_coefficients(&SVector::<f64, 8>::from_iterator(x.iter().copied()));
        dense(&m.log_with_jacobian_unchecked(c).0)
    };
    let fd = central_jacobian(f, &dense(&m.coefficients()), 1e-7);
    Ok(relative_error(&DMatrix::from_iterator(6, 8, j.iter().copied()), &fd))
}

fn log_refused(e: AlgebraError) -> TestCaseError {
    TestCaseError::fail(format!("log refused a unit motor: {e}"))
}

fn exp_log_at<A: MotorAlgebra<Scalar = f64>>(m: A, g: Generator<f64>) -> Result<(), TestCaseError> {
    for c in LogConvention::ALL {
        let log = m.log(c).map_err(|e| TestCaseError::fail(format!("{c:?} log refused a unit motor: {e}")))?;
        within(
            &format!("{c:?} exp(log m) - m"),
            pose_distance(&A::exp(&log, c).coefficients(), &m.coefficients()),
            1e-13,
        )?;
        let back = A::exp(&g, c).log(c).map_err(|e| TestCaseError::fail(format!("{c:?} log of exp refused: {e}")))?;
        within(&format!("{c:?} log(exp g) - g"), (back - g).amax(), 1e-12)?;
        within(&format!("{c:?} exp Jacobian (relative, central differences)"), exp_jacobian_error::<A>(&g, c), 1e-7)?;
        within(
            &format!("{c:?} log Jacobian (relative, central differences)"),
            log_jacobian_error(&m, c).map_err(log_refused)?,
            1e-6,
        )?;
    }
    let half = m.sqrt(LogConvention::Screw).map_err(|e| TestCaseError::fail(format!("sqrt refused: {e}")))?;
    within("sqrt(m)² - m", (half.compose(&half).coefficients() - m.coefficients()).amax(), 1e-12)
}

/// exp/log round trips under both conventions, both Jacobians against central differences, and
/// the square root, at random motors and principal-range generators.
pub fn exp_log<A: MotorAlgebra<Scalar = f64>>(config: &Config) -> Result<(), Failure> {
    run_cases::<A, _>("exp_log", config, (motor::<A>(), principal_generator::<A>()), |(m, g)| exp_log_at(m, g))
}

/// Generators at every edge case: identity, pure translation, rotation angles from 1e-9 to 1e-3
/// (where the small-angle series take over), near and at π, and beyond π.
pub fn edge_generators<A: MotorAlgebra<Scalar = f64>>() -> Vec<Generator<f64>> {
    let axis = Vector3::new(0.3, -0.5, 0.8).normalize();
    let t = Vector3::new(0.4, -0.2, 0.7);
    let mut out = vec![Generator::zeros()];
    let pi = std::f64::consts::PI;
    for theta in [0.0, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 0.3, pi - 1e-7, pi, pi + 1e-4, 5.0] {
        let a = axis * (0.5 * theta);
        out.push(A::GENERATOR_CHART.from_canonical(&Generator::from([a.x, a.y, a.z, 0.5 * t.x, 0.5 * t.y, 0.5 * t.z])));
    }
    out
}

/// exp and log Jacobians against central differences, and `log(exp g) = g`, at
/// [`edge_generators`].
pub fn exp_log_edges<A: MotorAlgebra<Scalar = f64>>() -> Result<(), Failure> {
    let at = |c: LogConvention, g: &Generator<f64>| -> Result<(), TestCaseError> {
        within("exp Jacobian (relative, central differences)", exp_jacobian_error::<A>(g, c), 1e-7)?;
        let m = A::exp(g, c);
        within("log Jacobian (relative, central differences)", log_jacobian_error(&m, c).map_err(log_refused)?, 1e-7)?;
        let back = m.log(c).map_err(|e| TestCaseError::fail(format!("log refused exp(g): {e}")))?;
        within("log(exp g) - g", (back - g).amax(), 1e-14 * (1.0 + g.amax()))
    };
    for c in LogConvention::ALL {
        for g in edge_generators::<A>() {
            at(c, &g).map_err(|e| Failure {
                check: "exp_log_edges",
                algebra: A::NAME,
                message: format!("{c:?} {e}, at g = {:?}", g.as_slice()),
            })?;
        }
    }
    Ok(())
}
