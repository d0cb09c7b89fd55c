//! The representation's own operations: group laws, exp and log, the rates of the product, and
//! their Jacobians.

use crate::strategies::{motor, principal_generator};
use crate::{run_cases, within, Config, Failure};
use cdts_algebra::finite_difference::{central_jacobian, relative_error};
use cdts_algebra::{
    AlgebraError, BladeMatrices, CoefficientVector, Generator, LogConvention, MotorAlgebra, MotorChart, RigidMotion,
};
use nalgebra::{DMatrix, DVector, Vector3};
use proptest::test_runner::TestCaseError;

/// The coefficients of `m` as a dense vector.
pub fn dense<A: RigidMotion<Scalar = f64>>(m: &A) -> DVector<f64> {
    DVector::from_column_slice(m.coefficients().as_slice())
}

/// The element with these coefficients (a dense vector of the representation's length).
pub fn from_dense<A: RigidMotion<Scalar = f64>>(x: &DVector<f64>) -> A {
    let mut c = <A::Coefficients as CoefficientVector<f64>>::zeros();
    c.as_mut_slice().copy_from_slice(x.as_slice());
    A::from_coefficients(&c)
}

/// `|a - b|` over the coefficients.
fn difference<A: RigidMotion<Scalar = f64>>(a: &A, b: &A) -> f64 {
    (dense(a) - dense(b)).amax()
}

/// `|a - b|` up to the double cover.
fn pose_distance<A: RigidMotion<Scalar = f64>>(a: &A, b: &A) -> f64 {
    difference(a, b).min(difference(&a.antipode(), b))
}

fn group_laws_at<A: RigidMotion<Scalar = f64>>(a: A, b: A, c: A) -> Result<(), TestCaseError> {
    let ab = a.compose(&b);
    within("(ab)c - a(bc)", difference(&ab.compose(&c), &a.compose(&b.compose(&c))), 1e-13)?;
    within("(ab)~ - b~a~", difference(&ab.reverse(), &b.reverse().compose(&a.reverse())), 1e-13)?;
    within("a a~ - 1", difference(&a.compose(&a.reverse()), &A::identity()), 1e-13)?;
    within("a~ a - 1", difference(&a.reverse().compose(&a), &A::identity()), 1e-13)?;
    // The product is the composition of poses.
    within("H(ab) - H(a) H(b)", (ab.to_homogeneous() - a.to_homogeneous() * b.to_homogeneous()).amax(), 1e-12)?;
    within("H(a~) - H(a)⁻¹", (a.reverse().to_homogeneous() * a.to_homogeneous()).amax_diff_identity(), 1e-13)?;
    within("H(antipode a) - H(a)", (a.antipode().to_homogeneous() - a.to_homogeneous()).amax(), 1e-15)?;
    let (r, t) = a.to_rotation_translation();
    let back = A::from_rotation_translation(&nalgebra::UnitQuaternion::from_matrix(&r), &t);
    within("the pose of a, read back", (back.to_homogeneous() - a.to_homogeneous()).amax(), 1e-13)?;
    within("translation of a", (a.translation() - t).amax(), 1e-13)?;
    within("the canonical chart, there and back", pose_distance(&A::from_canonical(&a.to_canonical()), &a), 1e-15)
}

trait IdentityDistance {
    fn amax_diff_identity(&self) -> f64;
}

impl IdentityDistance for nalgebra::Matrix4<f64> {
    fn amax_diff_identity(&self) -> f64 {
        (self - nalgebra::Matrix4::identity()).amax()
    }
}

/// Associativity, the reverse as an anti-automorphism and as the inverse, the antipode as the
/// same pose, the chart there and back, and the product as the composition of poses, at random
/// unit elements.
pub fn group_laws<A: RigidMotion<Scalar = f64>>(config: &Config) -> Result<(), Failure> {
    run_cases::<A, _>("group_laws", config, (motor::<A>(), motor::<A>(), motor::<A>()), |(a, b, c)| {
        group_laws_at(a, b, c)
    })
}

/// The multiplication matrices of an 8-blade motor algebra against its product.
pub fn blade_matrices<A: MotorAlgebra<Scalar = f64>>(config: &Config) -> Result<(), Failure> {
    run_cases::<A, _>("blade_matrices", config, (motor::<A>(), motor::<A>()), |(a, b)| {
        let ab = a.compose(&b);
        within(
            "left matrix of a times b - ab",
            (a.left_matrix() * b.coefficients() - ab.coefficients()).amax(),
            1e-13,
        )?;
        within(
            "right matrix of b times a - ab",
            (b.right_matrix() * a.coefficients() - ab.coefficients()).amax(),
            1e-13,
        )?;
        within(
            "reverse matrix times a - a~",
            (A::reverse_matrix() * a.coefficients() - a.reverse().coefficients()).amax(),
            1e-15,
        )
    })
}

/// The exp Jacobian's relative error against central differences.
pub fn exp_jacobian_error<A: RigidMotion<Scalar = f64>>(g: &Generator<f64>, c: LogConvention) -> f64 {
    let (_, j) = A::exp_with_jacobian(g, c);
    let n = <A::Coefficients as CoefficientVector<f64>>::LEN;
    let analytic = DMatrix::from_fn(n, 6, |i, k| <A::Coefficients as CoefficientVector<f64>>::exp_column(&j, k)[i]);
    let f = |x: &DVector<f64>| dense(&A::exp(&Generator::from_iterator(x.iter().copied()), c));
    let fd = central_jacobian(f, &DVector::from_column_slice(g.as_slice()), 1e-6 * (1.0 + g.norm()));
    relative_error(&analytic, &fd)
}

/// A log Jacobian as a dense `6 x N` matrix.
pub fn dense_log_jacobian<A: RigidMotion<Scalar = f64>>(j: &cdts_algebra::LogJacobianOf<A>) -> DMatrix<f64> {
    let n = <A::Coefficients as CoefficientVector<f64>>::LEN;
    let mut out = DMatrix::zeros(6, n);
    for i in 0..n {
        let mut e = <A::Coefficients as CoefficientVector<f64>>::zeros();
        e[i] = 1.0;
        out.set_column(i, &<A::Coefficients as CoefficientVector<f64>>::log_apply(j, &e));
    }
    out
}

/// The log Jacobian's relative error against central differences (off the unit manifold, the
/// representation's own extension of its formula).
pub fn log_jacobian_error<A: RigidMotion<Scalar = f64>>(m: &A, c: LogConvention) -> Result<f64, AlgebraError> {
    let (_, j) = m.log_with_jacobian(c)?;
    let f =
        |x: &DVector<f64>| DVector::from_column_slice(from_dense::<A>(x).log_with_jacobian_unchecked(c).0.as_slice());
    let fd = central_jacobian(f, &dense(m), 1e-7);
    Ok(relative_error(&dense_log_jacobian::<A>(&j), &fd))
}

fn log_refused(e: AlgebraError) -> TestCaseError {
    TestCaseError::fail(format!("log refused a unit motor: {e}"))
}

fn exp_log_at<A: RigidMotion<Scalar = f64>>(m: A, g: Generator<f64>) -> Result<(), TestCaseError> {
    for c in LogConvention::ALL {
        let log = m.log(c).map_err(|e| TestCaseError::fail(format!("{c:?} log refused a unit motor: {e}")))?;
        within(&format!("{c:?} exp(log m) - m"), pose_distance(&A::exp(&log, c), &m), 1e-13)?;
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
    within("sqrt(m)² - m", difference(&half.compose(&half), &m), 1e-12)
}

/// exp/log round trips under both conventions, both Jacobians against central differences, and
/// the square root, at random motors and principal-range generators.
pub fn exp_log<A: RigidMotion<Scalar = f64>>(config: &Config) -> Result<(), Failure> {
    run_cases::<A, _>("exp_log", config, (motor::<A>(), principal_generator::<A>()), |(m, g)| exp_log_at(m, g))
}

/// Generators at every edge case: identity, pure translation, rotation angles from 1e-9 to 1e-3
/// (where the small-angle series take over), near and at π, and beyond π.
pub fn edge_generators<A: RigidMotion<Scalar = f64>>() -> Vec<Generator<f64>> {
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
pub fn exp_log_edges<A: RigidMotion<Scalar = f64>>() -> Result<(), Failure> {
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

/// The central difference `(f(h) - f(-h)) / 2h` of a coefficient-valued curve.
fn curve_rate(f: impl Fn(f64) -> DVector<f64>) -> DVector<f64> {
    let h = 1e-6;
    (f(h) - f(-h)) / (2.0 * h)
}

fn rates_at<A: RigidMotion<Scalar = f64>>(
    a: A,
    b: A,
    g: Generator<f64>,
    k: Generator<f64>,
) -> Result<(), TestCaseError> {
    // Two motions through a and b: a(s) = a exp(s g), b(s) = exp(s k) b.
    let c = LogConvention::Decoupled;
    let a_at = |s: f64| a.compose(&A::exp(&(g * s), c));
    let b_at = |s: f64| A::exp(&(k * s), c).compose(&b);
    let (da, db) =
        (from_dense::<A>(&curve_rate(|s| dense(&a_at(s)))), from_dense::<A>(&curve_rate(|s| dense(&b_at(s)))));
    let scale = 1.0 + dense(&da).amax().max(dense(&db).amax());
    let check = |what: &str, analytic: DVector<f64>, fd: DVector<f64>| {
        within(&format!("{what} (central differences)"), (analytic - fd).amax() / scale, 1e-7)
    };
    check(
        "the rate of a b, a moving",
        dense(&a.compose_moving_left(&da, &b)),
        curve_rate(|s| dense(&a_at(s).compose(&b))),
    )?;
    check(
        "the rate of a b, b moving",
        dense(&a.compose_moving_right(&b, &db)),
        curve_rate(|s| dense(&a.compose(&b_at(s)))),
    )?;
    check("the rate of a~", dense(&a.reverse_rate(&da)), curve_rate(|s| dense(&a_at(s).reverse())))?;
    check("the rate of the antipode", dense(&a.antipode_rate(&da)), curve_rate(|s| dense(&a_at(s).antipode())))?;
    let canonical = |x: nalgebra::SVector<f64, 8>| DVector::from_column_slice(x.as_slice());
    check(
        "the chart's differential",
        canonical(a.canonical_rate(&da)),
        curve_rate(|s| canonical(a_at(s).to_canonical())),
    )?;
    check("the inverse chart's differential", dense(&a.own_rate(&a.canonical_rate(&da))), dense(&da))?;
    let t = |x: Vector3<f64>| DVector::from_column_slice(x.as_slice());
    check("the translation's rate", t(a.translation_rate(&da)), curve_rate(|s| t(a_at(s).translation())))?;
    // The twists against the chart's reading of the same motion (2 Ẋ X̃ and 2 X̃ Ẋ).
    let six = |x: nalgebra::SVector<f64, 6>| DVector::from_column_slice(x.as_slice());
    check("the spatial twist", six(a.spatial_twist(&da)), six(cdts_algebra::own::chart_twist(&a, &da, true)))?;
    check("the body twist", six(a.body_twist(&da)), six(cdts_algebra::own::chart_twist(&a, &da, false)))
}

/// The rates of the product, the reverse, the antipode, the chart and the translation against
/// central differences along random motions, and the twists against the chart's reading.
pub fn rates<A: RigidMotion<Scalar = f64>>(config: &Config) -> Result<(), Failure> {
    let draws = (motor::<A>(), motor::<A>(), principal_generator::<A>(), principal_generator::<A>());
    run_cases::<A, _>("rates", config, draws, |(a, b, g, k)| rates_at(a, b, g, k))
}
