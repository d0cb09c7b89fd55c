//! An algebra's distances ([`DistanceAlgebra`]) against Euclidean geometry, and their rates
//! against central differences along random motions of both primitives.
//!
//! Each case draws two motors `M₁`, `M₂`, two generators `g₁`, `g₂` and the primitives' local
//! coordinates; the primitives move with `Mᵢ(τ) = exp(τ gᵢ) Mᵢ`, whose velocity at `τ = 0` is
//! `Wᵢ = (∂exp/∂g)(0) gᵢ`. The value of each distance at `τ = 0` is held to the Euclidean formula
//! on the moved positions, and its rate from [`DistanceAlgebra::point_rate`] and the other rate
//! functions to the central difference of the value in `τ`.

use crate::strategies::{motor, vec3};
use crate::{run_cases, within, Config, Failure};
use cdts_algebra::{CoefficientVector, DistanceAlgebra, Generator, LogConvention, MotorChart};
use nalgebra::Vector3;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// The velocity `W = Ṁ M̃` of `M(τ) = exp(τ g) M` at `τ = 0`.
fn velocity<A: DistanceAlgebra<Scalar = f64>>(g: &Generator<f64>) -> A {
    let (_, j) = A::exp_with_jacobian(&Generator::zeros(), LogConvention::Screw);
    A::from_coefficients(&(j * g))
}

/// `exp(τ g) M`.
fn moving<A: DistanceAlgebra<Scalar = f64>>(m: &A, g: &Generator<f64>, tau: f64) -> A {
    A::exp(&(g * tau), LogConvention::Screw).compose(m)
}

/// One case: two motions, two points, two unit directions, a plane's normal and offset.
#[derive(Clone, Debug)]
pub struct Case<A> {
    motors: (A, A),
    generators: (Generator<f64>, Generator<f64>),
    points: (Vector3<f64>, Vector3<f64>),
    directions: (Vector3<f64>, Vector3<f64>),
    offset: f64,
}

fn generator() -> impl Strategy<Value = Generator<f64>> {
    (vec3(), vec3()).prop_map(|(a, b)| Generator::from([a.x, a.y, a.z, b.x, b.y, b.z]))
}

fn direction() -> impl Strategy<Value = Vector3<f64>> {
    vec3().prop_filter("a direction", |v| v.norm() > 0.1).prop_map(|v| v.normalize())
}

fn case<A: DistanceAlgebra<Scalar = f64>>() -> impl Strategy<Value = Case<A>> {
    (motor::<A>(), motor::<A>(), generator(), generator(), vec3(), vec3(), direction(), direction(), -2.0..2.0)
        .prop_map(|(m1, m2, g1, g2, p1, p2, u1, u2, offset)| Case {
            motors: (m1, m2),
            generators: (g1, g2),
            points: (p1, p2),
            directions: (u1, u2),
            offset,
        })
}

/// `(value, rate)` of a distance between a primitive moved by `M₁(τ)` and one by `M₂(τ)`, and the
/// central difference of the value.
struct Measured {
    value: f64,
    rate: f64,
    difference: f64,
}

fn measure<A: DistanceAlgebra<Scalar = f64>>(
    c: &Case<A>,
    value: impl Fn(&A, &A) -> f64,
    rate: impl Fn(&A, &A, &A, &A) -> f64,
) -> Measured {
    let h = 1e-6;
    let at = |tau: f64| value(&moving(&c.motors.0, &c.generators.0, tau), &moving(&c.motors.1, &c.generators.1, tau));
    let (w1, w2) = (velocity::<A>(&c.generators.0), velocity::<A>(&c.generators.1));
    Measured {
        value: at(0.0),
        rate: rate(&c.motors.0, &w1, &c.motors.1, &w2),
        difference: (at(h) - at(-h)) / (2.0 * h),
    }
}

fn check(name: &str, m: &Measured, expected: f64) -> Result<(), TestCaseError> {
    within(&format!("{name}: value"), (m.value - expected).abs() / expected.abs().max(1.0), 1e-12)?;
    within(&format!("{name}: rate"), (m.rate - m.difference).abs() / m.difference.abs().max(1.0), 1e-6)
}

fn distances_at<A: DistanceAlgebra<Scalar = f64>>(c: &Case<A>) -> Result<(), TestCaseError> {
    let (p1, p2) = c.points;
    let (u1, u2) = c.directions;
    let world = |m: &A, x: &Vector3<f64>| m.transform_point(x);
    let (x1, x2) = (world(&c.motors.0, &p1), world(&c.motors.1, &p2));
    let (v1, v2) = (c.motors.0.rotate(&u1), c.motors.1.rotate(&u2));
    let err = |e: cdts_algebra::AlgebraError| TestCaseError::fail(e.to_string());
    let (l1, l2) = (A::line(&p1, &u1).map_err(err)?, A::line(&p2, &u2).map_err(err)?);
    let plane = A::plane(&u2, c.offset).map_err(err)?;
    let point = |x: &Vector3<f64>| A::point(x);

    let pp = measure(
        c,
        |a, b| A::point_point(&A::moved_point(&point(&p1), a), &A::moved_point(&point(&p2), b)),
        |a, wa, b, wb| {
            let (xa, xb) = (A::moved_point(&point(&p1), a), A::moved_point(&point(&p2), b));
            A::point_point_rate(&xa, &A::point_rate(&xa, wa), &xb, &A::point_rate(&xb, wb))
        },
    );
    check("point-point", &pp, (x1 - x2).norm_squared())?;
    within("position of a moved point", (A::position(&A::moved_point(&point(&p1), &c.motors.0)) - x1).amax(), 1e-13)?;

    let pl = measure(
        c,
        |a, b| A::point_plane(&A::moved_point(&point(&p1), a), &A::moved_plane(&plane, b)),
        |a, wa, b, wb| {
            let (x, p) = (A::moved_point(&point(&p1), a), A::moved_plane(&plane, b));
            A::point_plane_rate(&x, &A::point_rate(&x, wa), &p, &A::plane_rate(&p, wb))
        },
    );
    let normal = c.motors.1.rotate(&u2);
    check("point-plane", &pl, normal.dot(&x1) - (c.offset + normal.dot(&c.motors.1.translation())))?;

    let pline = measure(
        c,
        |a, b| A::point_line(&A::moved_point(&point(&p1), a), &A::moved_line(&l2, b)),
        |a, wa, b, wb| {
            let (x, l) = (A::moved_point(&point(&p1), a), A::moved_line(&l2, b));
            A::point_line_rate(&x, &A::point_rate(&x, wa), &l, &A::line_rate(&l, wb))
        },
    );
    check("point-line", &pline, (x1 - x2).cross(&v2).norm_squared())?;

    let ll = measure(
        c,
        |a, b| A::line_line(&A::moved_line(&l1, a), &A::moved_line(&l2, b)),
        |a, wa, b, wb| {
            let (la, lb) = (A::moved_line(&l1, a), A::moved_line(&l2, b));
            A::line_line_rate(&la, &A::line_rate(&la, wa), &lb, &A::line_rate(&lb, wb))
        },
    );
    let n = v1.cross(&v2);
    // Nearly parallel draws are the parallel check's (below); the general formula divides by |n|².
    if n.norm_squared() > 1e-4 {
        check("line-line", &ll, ((x2 - x1).dot(&n)).powi(2) / n.norm_squared())?;
    }
    parallel_lines::<A>(c, &l1)
}

/// Two parallel lines (the second is the first translated and possibly reversed): the parallel
/// branch, its value and its rate along a translation that keeps them parallel.
fn parallel_lines<A: DistanceAlgebra<Scalar = f64>>(c: &Case<A>, l1: &A::Line) -> Result<(), TestCaseError> {
    let (p1, p2) = c.points;
    let u = c.directions.0;
    let reversed = A::line(&p2, &(-u)).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let m = c.motors.0;
    let t = c.generators.1; // a pure translation keeps the lines parallel
    let shifted = A::GENERATOR_CHART.from_canonical(&Generator::from([0.0, 0.0, 0.0, t[3], t[4], t[5]]));
    let at = |tau: f64| A::line_line(&A::moved_line(l1, &m), &A::moved_line(&reversed, &moving(&m, &shifted, tau)));
    let (la, lb) = (A::moved_line(l1, &m), A::moved_line(&reversed, &m));
    let zero = A::from_coefficients(&<A::Coefficients as CoefficientVector<f64>>::zeros());
    let rate = A::line_line_rate(&la, &A::line_rate(&la, &zero), &lb, &A::line_rate(&lb, &velocity::<A>(&shifted)));
    let h = 1e-6;
    let measured = Measured { value: at(0.0), rate, difference: (at(h) - at(-h)) / (2.0 * h) };
    check("parallel lines", &measured, (p2 - p1).cross(&u).norm_squared())
}

/// The distances of [`DistanceAlgebra`] (point-point, point-plane, point-line, line-line, and
/// parallel lines) against Euclidean geometry, and their rates against central differences.
pub fn distances<A: DistanceAlgebra<Scalar = f64>>(config: &Config) -> Result<(), Failure> {
    run_cases::<A, _>("distances", config, case::<A>(), |c| distances_at(&c))
}
