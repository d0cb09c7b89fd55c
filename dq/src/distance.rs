//! Distances in DQ Robotics' terms (Marinho, Adorno et al., "Dynamic active constraints for
//! surgical robots using vector-field inequalities", IEEE T-RO 2019, Section IV): points as pure
//! quaternions `t`, lines as Plücker lines `l + ε m`, planes as `n + ε d`.
//!
//! A motor velocity `W = ẋ x*` is the pure dual quaternion `½ (ω + ε v₀)` (DQ Robotics' twist
//! `ξ = 2 ẋ x*` halved: `ω` the angular velocity, `v₀ = ṫ - ω × t` the velocity of the point at
//! the origin), so that a point moves with `ṫ = v₀ + ω × t`, a line with `l̇ = ω × l`,
//! `ṁ = ω × m + v₀ × l`, and a plane with `ṅ = ω × n`, `ḋ = v₀·n`.

use crate::{DqPlane, DualQuaternion, PluckerLine};
use cdts_algebra::distance::PARALLEL_SIN2;
use cdts_algebra::{lit, AlgebraError, DistanceAlgebra, RigidMotion, Scalar};
use nalgebra::Vector3;

/// `(ω, v₀)` of the velocity `W = ½ (ω + ε v₀)`.
fn twist<T: Scalar>(w: &DualQuaternion<T>) -> (Vector3<T>, Vector3<T>) {
    let two = lit::<T>(2.0);
    let (p, d) = (w.primary(), w.dual());
    (Vector3::new(p[1], p[2], p[3]) * two, Vector3::new(d[1], d[2], d[3]) * two)
}

/// The sign that turns `b`'s direction to `a`'s sense (the parallel-line formula).
fn aligned<T: Scalar>(a: &PluckerLine<T>, b: &PluckerLine<T>) -> T {
    if a.direction.dot(&b.direction) < T::zero() {
        -T::one()
    } else {
        T::one()
    }
}

impl<T: Scalar> DistanceAlgebra for DualQuaternion<T> {
    type Point = Vector3<T>;
    type Line = PluckerLine<T>;
    type Plane = DqPlane<T>;

    fn point(x: &Vector3<T>) -> Vector3<T> {
        *x
    }

    fn line(point: &Vector3<T>, direction: &Vector3<T>) -> Result<PluckerLine<T>, AlgebraError> {
        PluckerLine::new(point, direction)
    }

    fn plane(normal: &Vector3<T>, d: T) -> Result<DqPlane<T>, AlgebraError> {
        DqPlane::new(normal, d)
    }

    fn position(x: &Vector3<T>) -> Vector3<T> {
        *x
    }

    /// `t' = r t r* + t_x`, the rotation by the quaternion product.
    fn moved_point(x: &Vector3<T>, m: &Self) -> Vector3<T> {
        let rotated = (*m * DualQuaternion::pure(x, &Vector3::zeros()) * m.conj()).primary();
        Vector3::new(rotated[1], rotated[2], rotated[3]) + m.translation()
    }

    fn moved_line(l: &PluckerLine<T>, m: &Self) -> PluckerLine<T> {
        l.transform(m)
    }

    fn moved_plane(p: &DqPlane<T>, m: &Self) -> DqPlane<T> {
        p.transform(m)
    }

    fn point_rate(x: &Vector3<T>, w: &Self) -> Vector3<T> {
        let (omega, v) = twist(w);
        v + omega.cross(x)
    }

    fn line_rate(l: &PluckerLine<T>, w: &Self) -> PluckerLine<T> {
        let (omega, v) = twist(w);
        PluckerLine { direction: omega.cross(&l.direction), moment: omega.cross(&l.moment) + v.cross(&l.direction) }
    }

    fn plane_rate(p: &DqPlane<T>, w: &Self) -> DqPlane<T> {
        let (omega, v) = twist(w);
        DqPlane { normal: omega.cross(&p.normal), distance: v.dot(&p.normal) }
    }

    /// DQ Robotics' `point_to_point_squared_distance`: `‖t₁ - t₂‖²`.
    fn point_point(a: &Vector3<T>, b: &Vector3<T>) -> T {
        (a - b).norm_squared()
    }

    fn point_point_rate(a: &Vector3<T>, da: &Vector3<T>, b: &Vector3<T>, db: &Vector3<T>) -> T {
        lit::<T>(2.0) * (a - b).dot(&(da - db))
    }

    /// DQ Robotics' `point_to_plane_distance`: `⟨t, n⟩ - d`.
    fn point_plane(x: &Vector3<T>, p: &DqPlane<T>) -> T {
        p.normal.dot(x) - p.distance
    }

    fn point_plane_rate(x: &Vector3<T>, dx: &Vector3<T>, p: &DqPlane<T>, dp: &DqPlane<T>) -> T {
        dp.normal.dot(x) + p.normal.dot(dx) - dp.distance
    }

    /// DQ Robotics' `point_to_line_squared_distance`: `‖t × l - m‖²`.
    fn point_line(x: &Vector3<T>, l: &PluckerLine<T>) -> T {
        (x.cross(&l.direction) - l.moment).norm_squared()
    }

    fn point_line_rate(x: &Vector3<T>, dx: &Vector3<T>, l: &PluckerLine<T>, dl: &PluckerLine<T>) -> T {
        let e = x.cross(&l.direction) - l.moment;
        lit::<T>(2.0) * e.dot(&(dx.cross(&l.direction) + x.cross(&dl.direction) - dl.moment))
    }

    /// DQ Robotics' `line_to_line_squared_distance`: `(l₁·m₂ + l₂·m₁)² / ‖l₁ × l₂‖²`, and
    /// `‖l₁ × (m₁ - m₂)‖²` for parallel lines (`l₂` turned to `l₁`'s sense).
    fn line_line(a: &PluckerLine<T>, b: &PluckerLine<T>) -> T {
        let c = a.direction.cross(&b.direction);
        if c.norm_squared() > lit::<T>(PARALLEL_SIN2) {
            let s = a.direction.dot(&b.moment) + b.direction.dot(&a.moment);
            s * s / c.norm_squared()
        } else {
            a.direction.cross(&(a.moment - b.moment * aligned(a, b))).norm_squared()
        }
    }

    fn line_line_rate(a: &PluckerLine<T>, da: &PluckerLine<T>, b: &PluckerLine<T>, db: &PluckerLine<T>) -> T {
        let two = lit::<T>(2.0);
        let c = a.direction.cross(&b.direction);
        let c2 = c.norm_squared();
        if c2 > lit::<T>(PARALLEL_SIN2) {
            let s = a.direction.dot(&b.moment) + b.direction.dot(&a.moment);
            let ds = da.direction.dot(&b.moment)
                + a.direction.dot(&db.moment)
                + db.direction.dot(&a.moment)
                + b.direction.dot(&da.moment);
            let dc2 = two * c.dot(&(da.direction.cross(&b.direction) + a.direction.cross(&db.direction)));
            two * s * ds / c2 - s * s * dc2 / (c2 * c2)
        } else {
            let sign = aligned(a, b);
            let dm = a.moment - b.moment * sign;
            let e = a.direction.cross(&dm);
            two * e.dot(&(da.direction.cross(&dm) + a.direction.cross(&(da.moment - db.moment * sign))))
        }
    }
}
