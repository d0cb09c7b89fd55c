//! Distances in PGA's own terms: a point's separation as the ideal norm of a difference of
//! points, a point's distance from a plane as their incidence `p ∧ X`, from a line as the ideal
//! norm of the commutator `L × X` (the velocity of `X` about the unit line `L`: `d` times its
//! direction), and between two lines from their outer product `L₁ ∧ L₂ = d sin θ I` and their
//! commutator `L₁ × L₂` (Euclidean part `sin θ` times the common normal; for parallel lines, ideal
//! with norm `d`). Motion along a velocity bivector `W` is the commutator `Ẋ = 2 W × X`, one
//! generated kernel per grade.

use crate::generated::{bivector_cp_bivector, bivector_cp_trivector, bivector_cp_vector, bivector_op_bivector};
use crate::motor::Motor;
use crate::primitives::{Line, Plane, Point};
use cdts_algebra::distance::{line_line_from_products, line_line_rate_from_products};
use cdts_algebra::{lit, AlgebraError, DistanceAlgebra, ProjectiveAlgebra, Scalar};
use nalgebra::Vector3;

/// The bivector part of a motor-shaped velocity, in the bivector container
/// (`[1, e12, e13, e23, e01, e02, e03, e0123]` into `[e01, e02, e12, e03, e13, e23]`).
fn bivector<T: Scalar>(w: &Motor<T>) -> [T; 6] {
    let c = &w.c;
    [c[4], c[5], c[1], c[6], c[2], c[3]]
}

fn doubled<T: Scalar, const N: usize>(c: [T; N]) -> [T; N] {
    c.map(|x| x * lit::<T>(2.0))
}

/// `(Euclidean, ideal)` parts of a bivector: `[e12, e13, e23]` and `[e01, e02, e03]`.
fn parts<T: Scalar>(b: &[T; 6]) -> (Vector3<T>, Vector3<T>) {
    (Vector3::new(b[2], b[4], b[5]), Vector3::new(b[0], b[1], b[3]))
}

fn ideal<T: Scalar>(x: &[T; 4]) -> Vector3<T> {
    Vector3::new(x[0], x[1], x[2])
}

fn add<T: Scalar, const N: usize>(a: [T; N], b: [T; N]) -> [T; N] {
    core::array::from_fn(|i| a[i] + b[i])
}

impl<T: Scalar> DistanceAlgebra for Motor<T> {
    type Point = Point<T>;
    type Line = Line<T>;
    type Plane = Plane<T>;

    fn point(x: &Vector3<T>) -> Point<T> {
        Point::new(x)
    }

    fn line(point: &Vector3<T>, direction: &Vector3<T>) -> Result<Line<T>, AlgebraError> {
        Line::from_point_direction(point, direction)
    }

    fn plane(normal: &Vector3<T>, d: T) -> Result<Plane<T>, AlgebraError> {
        Plane::from_normal_distance(normal, d)
    }

    fn position(x: &Point<T>) -> Vector3<T> {
        Vector3::new(x.c[2], -x.c[1], x.c[0]) / x.c[3]
    }

    fn moved_point(x: &Point<T>, m: &Self) -> Point<T> {
        x.transform(m)
    }

    fn moved_line(l: &Line<T>, m: &Self) -> Line<T> {
        l.transform(m)
    }

    fn moved_plane(p: &Plane<T>, m: &Self) -> Plane<T> {
        p.transform(m)
    }

    fn point_rate(x: &Point<T>, w: &Self) -> Point<T> {
        Point { c: doubled(bivector_cp_trivector(&bivector(w), &x.c)) }
    }

    fn line_rate(l: &Line<T>, w: &Self) -> Line<T> {
        Line { c: doubled(bivector_cp_bivector(&bivector(w), &l.c)) }
    }

    fn plane_rate(p: &Plane<T>, w: &Self) -> Plane<T> {
        Plane { c: doubled(bivector_cp_vector(&bivector(w), &p.c)) }
    }

    /// `⟨X₁ - X₂, X₁ - X₂⟩∞`, the squared ideal norm of the difference.
    fn point_point(a: &Point<T>, b: &Point<T>) -> T {
        let d = Self::point_difference(a, b);
        Self::ideal_inner(&d, &d)
    }

    fn point_point_rate(a: &Point<T>, da: &Point<T>, b: &Point<T>, db: &Point<T>) -> T {
        let (d, dd) = (Self::point_difference(a, b), Self::point_difference(da, db));
        lit::<T>(2.0) * Self::ideal_inner(&d, &dd)
    }

    /// `p ∧ X` (the `e0123` coefficient), signed so that the normal's side is positive.
    fn point_plane(x: &Point<T>, p: &Plane<T>) -> T {
        -p.incidence(x)
    }

    fn point_plane_rate(x: &Point<T>, dx: &Point<T>, p: &Plane<T>, dp: &Plane<T>) -> T {
        -(dp.incidence(x) + p.incidence(dx))
    }

    /// `|L × X|²∞`: the squared ideal norm of the point's velocity about the unit line.
    fn point_line(x: &Point<T>, l: &Line<T>) -> T {
        ideal(&bivector_cp_trivector(&l.c, &x.c)).norm_squared()
    }

    fn point_line_rate(x: &Point<T>, dx: &Point<T>, l: &Line<T>, dl: &Line<T>) -> T {
        let v = ideal(&bivector_cp_trivector(&l.c, &x.c));
        let dv = add(bivector_cp_trivector(&dl.c, &x.c), bivector_cp_trivector(&l.c, &dx.c));
        lit::<T>(2.0) * v.dot(&ideal(&dv))
    }

    /// `(L₁ ∧ L₂)² / |L₁ × L₂|²_E`, and `|L₁ × L₂|²∞` for parallel lines.
    fn line_line(a: &Line<T>, b: &Line<T>) -> T {
        let (euclidean, ideal) = parts(&bivector_cp_bivector(&a.c, &b.c));
        line_line_from_products(bivector_op_bivector(&a.c, &b.c)[0], &euclidean, &ideal)
    }

    fn line_line_rate(a: &Line<T>, da: &Line<T>, b: &Line<T>, db: &Line<T>) -> T {
        let c = bivector_cp_bivector(&a.c, &b.c);
        let dc = add(bivector_cp_bivector(&da.c, &b.c), bivector_cp_bivector(&a.c, &db.c));
        let ((ce, ci), (dce, dci)) = (parts(&c), parts(&dc));
        let s = bivector_op_bivector(&a.c, &b.c)[0];
        let ds = bivector_op_bivector(&da.c, &b.c)[0] + bivector_op_bivector(&a.c, &db.c)[0];
        line_line_rate_from_products((s, ds), (&ce, &dce), (&ci, &dci))
    }
}
