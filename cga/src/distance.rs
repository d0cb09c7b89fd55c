//! Distances in CGA's own terms: the inner product of conformal points (`X₁·X₂ = -½ d²`), the
//! outer product of a point with a plane (`X ∧ Π`, the signed distance times the pseudoscalar),
//! and dual lines `L* = L I` (bivectors): a point's velocity about a unit line is the vector
//! `X × L*` whose square is the squared distance; two lines meet in `L₁* ∧ L₂*` (their reciprocal
//! moment `d sin θ` on `e123∞`) and `L₁* × L₂*` (Euclidean part `sin θ` times the common normal;
//! for parallel lines, on the `e_k∞` blades with norm `d`). Motion along a velocity bivector `Ξ`
//! is the commutator `Ẋ = Ξ X - X Ξ` ([`Primitive::moved_rate`]).

use crate::generated::{
    bivector_cp_bivector, bivector_op_bivector, trivector_gp_pseudoscalar, vector_cp_bivector, vector_ip_vector,
    vector_op_quadvector,
};
use crate::motor::Motor;
use crate::primitives::{Line, Plane, Point, PointPair, Primitive};
use cdts_algebra::distance::{line_line_from_products, line_line_rate_from_products};
use cdts_algebra::{lit, AlgebraError, DistanceAlgebra, Scalar};
use nalgebra::Vector3;

/// The velocity bivector `Ξ = W` of a motor-shaped velocity, in the bivector container
/// (motor order `[1, e12, e13, e23, e1i, e2i, e3i, e123i]`).
fn velocity<T: Scalar>(w: &Motor<T>) -> PointPair<T> {
    let (z, c) = (T::zero(), &w.c);
    PointPair { c: [z, z, c[1], z, c[2], c[3], z, c[4], c[5], c[6]] }
}

/// `L* = L I`, the dual line (a bivector).
fn dual<T: Scalar>(l: &Line<T>) -> [T; 10] {
    trivector_gp_pseudoscalar(&l.c, &[T::one()])
}

/// `(Euclidean [e12, e13, e23], ideal [e1∞, e2∞, e3∞])` parts of a bivector.
fn parts<T: Scalar>(b: &[T; 10]) -> (Vector3<T>, Vector3<T>) {
    (Vector3::new(b[2], b[4], b[5]), Vector3::new(b[7], b[8], b[9]))
}

/// The `e123∞` coefficient of `a ∧ b` for two bivectors.
fn moment<T: Scalar>(a: &[T; 10], b: &[T; 10]) -> T {
    bivector_op_bivector(a, b)[4]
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

    /// `X ∧ (X + u) ∧ ∞` for the unit direction `u`.
    fn line(point: &Vector3<T>, direction: &Vector3<T>) -> Result<Line<T>, AlgebraError> {
        let n = direction.norm();
        if !(n.is_finite() && n > lit::<T>(1e-300)) {
            return Err(AlgebraError::Degenerate { what: "line: zero or non-finite direction" });
        }
        Line::from_point_direction(point, &(direction / n))
    }

    fn plane(normal: &Vector3<T>, d: T) -> Result<Plane<T>, AlgebraError> {
        Plane::from_normal_distance(normal, d)
    }

    fn position(x: &Point<T>) -> Vector3<T> {
        x.position()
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
        Primitive::moved_rate(x, &velocity(w))
    }

    fn line_rate(l: &Line<T>, w: &Self) -> Line<T> {
        Primitive::moved_rate(l, &velocity(w))
    }

    fn plane_rate(p: &Plane<T>, w: &Self) -> Plane<T> {
        Primitive::moved_rate(p, &velocity(w))
    }

    /// `-2 X₁·X₂`.
    fn point_point(a: &Point<T>, b: &Point<T>) -> T {
        -lit::<T>(2.0) * a.inner(b)
    }

    fn point_point_rate(a: &Point<T>, da: &Point<T>, b: &Point<T>, db: &Point<T>) -> T {
        -lit::<T>(2.0) * (da.inner(b) + a.inner(db))
    }

    /// `X ∧ Π` on the pseudoscalar.
    fn point_plane(x: &Point<T>, p: &Plane<T>) -> T {
        vector_op_quadvector(&x.c, &p.c)[0]
    }

    fn point_plane_rate(x: &Point<T>, dx: &Point<T>, p: &Plane<T>, dp: &Plane<T>) -> T {
        vector_op_quadvector(&dx.c, &p.c)[0] + vector_op_quadvector(&x.c, &dp.c)[0]
    }

    /// `(X × L*)²`, the square of the point's velocity about the unit line.
    fn point_line(x: &Point<T>, l: &Line<T>) -> T {
        let v = vector_cp_bivector(&x.c, &dual(l));
        vector_ip_vector(&v, &v)[0]
    }

    fn point_line_rate(x: &Point<T>, dx: &Point<T>, l: &Line<T>, dl: &Line<T>) -> T {
        let b = dual(l);
        let v = vector_cp_bivector(&x.c, &b);
        let dv = add(vector_cp_bivector(&dx.c, &b), vector_cp_bivector(&x.c, &dual(dl)));
        lit::<T>(2.0) * vector_ip_vector(&v, &dv)[0]
    }

    /// `(L₁* ∧ L₂*)² / |L₁* × L₂*|²_E`, and `|L₁* × L₂*|²∞` for parallel lines.
    fn line_line(a: &Line<T>, b: &Line<T>) -> T {
        let (a, b) = (dual(a), dual(b));
        let (euclidean, ideal) = parts(&bivector_cp_bivector(&a, &b));
        line_line_from_products(moment(&a, &b), &euclidean, &ideal)
    }

    fn line_line_rate(a: &Line<T>, da: &Line<T>, b: &Line<T>, db: &Line<T>) -> T {
        let (a, da, b, db) = (dual(a), dual(da), dual(b), dual(db));
        let c = bivector_cp_bivector(&a, &b);
        let dc = add(bivector_cp_bivector(&da, &b), bivector_cp_bivector(&a, &db));
        let ((ce, ci), (dce, dci)) = (parts(&c), parts(&dc));
        let ds = moment(&da, &b) + moment(&a, &db);
        line_line_rate_from_products((moment(&a, &b), ds), (&ce, &dce), (&ci, &dci))
    }
}
