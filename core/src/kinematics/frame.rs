//! The kinematics pass's arithmetic: rigid transforms in the canonical chart (rotation
//! quaternion `[w, x, y, z]` and translation), and a chain's constant transforms classified once
//! so that each product costs only what its zeros require.
//!
//! URDF placements are mostly rotations about one principal axis (`rpy` of `±π/2`, or none) and
//! translations along one axis, and joint axes are mostly `z`: a quaternion product with
//! `α + β e_a` is 8 multiplications instead of 16, `R(r) t_a e_a` is one column of the rotation
//! matrix instead of a full rotation, and the joint's `c + s e_b` is a signed permutation. The
//! classification tests exact zeros, so a sparse product returns the same numbers as the dense
//! one it replaces (the dropped terms are exact zeros).

use crate::robot::Pose;
use cdts_algebra::{lit, Coefficients, Scalar};

/// A rigid transform in the canonical chart: a joint frame of the canonical backend.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame<T> {
    /// The rotation quaternion `[w, x, y, z]`.
    pub r: [T; 4],
    /// The translation.
    pub t: [T; 3],
}

/// A unit dual quaternion `[r; d]` in the canonical chart (any motor algebra's coefficients map
/// onto it by a signed permutation, [`cdts_algebra::Chart`]).
pub(crate) type Canonical<T> = [T; 8];

// One Hamilton product for the workspace (cdts_algebra::quaternion), under the names this
// module's arithmetic reads best with.
pub(crate) use cdts_algebra::quaternion::{
    cross, dual_hamilton as dq_mul, hamilton as qmul, pure_hamilton as pure_mul, rotate,
};

/// The reverse (quaternion conjugate of both parts).
#[inline(always)]
pub(crate) fn dq_reverse<T: Scalar>(a: &Canonical<T>) -> Canonical<T> {
    [a[0], -a[1], -a[2], -a[3], a[4], -a[5], -a[6], -a[7]]
}

/// `q e_a` for the unit quaternion `e_a` (`a` = 1, 2, 3 for i, j, k): a signed permutation.
#[inline(always)]
fn times_unit<T: Scalar>(q: &[T; 4], a: Principal) -> [T; 4] {
    let [w, x, y, z] = *q;
    match a {
        Principal::X => [-x, w, z, -y],
        Principal::Y => [-y, -z, w, x],
        Principal::Z => [-z, y, -x, w],
    }
}

/// `½ R(r) e_a`: half a column of the rotation matrix of a unit quaternion.
#[inline(always)]
pub(crate) fn half_column<T: Scalar>(r: &[T; 4], a: Principal) -> [T; 3] {
    let [w, x, y, z] = *r;
    let half = lit::<T>(0.5);
    match a {
        Principal::X => [half - (y * y + z * z), x * y + w * z, x * z - w * y],
        Principal::Y => [x * y - w * z, half - (x * x + z * z), y * z + w * x],
        Principal::Z => [x * z + w * y, y * z - w * x, half - (x * x + y * y)],
    }
}

impl<T: Scalar> Frame<T> {
    pub fn of(pose: &Pose) -> Self {
        let q = pose.rotation.quaternion();
        let t = &pose.translation;
        Frame { r: [q.w, q.i, q.j, q.k].map(lit), t: [t.x, t.y, t.z].map(lit) }
    }

    #[inline(always)]
    pub fn compose(&self, other: &Frame<T>) -> Frame<T> {
        let rt = rotate(&self.r, &other.t);
        Frame { r: qmul(&self.r, &other.r), t: [self.t[0] + rt[0], self.t[1] + rt[1], self.t[2] + rt[2]] }
    }

    /// The canonical unit dual quaternion `r + ε ½ t r`.
    #[inline(always)]
    pub fn canonical(&self) -> Coefficients<T> {
        let d = pure_mul(&self.t, &self.r);
        let (r, h) = (&self.r, lit::<T>(0.5));
        Coefficients::from([r[0], r[1], r[2], r[3], h * d[0], h * d[1], h * d[2], h * d[3]])
    }
}

/// A principal axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Principal {
    X,
    Y,
    Z,
}

impl Principal {
    const ALL: [Principal; 3] = [Principal::X, Principal::Y, Principal::Z];

    fn index(self) -> usize {
        self as usize
    }
}

/// A constant rotation quaternion `r_P`, by its zeros.
#[derive(Clone, Copy, Debug)]
enum Rotation<T> {
    Identity,
    /// `α + β e_a`: about a principal axis.
    Principal {
        axis: Principal,
        alpha: T,
        beta: T,
    },
    General([T; 4]),
}

impl<T: Scalar> Rotation<T> {
    fn classify(r: &[T; 4]) -> Self {
        if r[1..] == [T::zero(); 3] && r[0] == T::one() {
            return Rotation::Identity;
        }
        for axis in Principal::ALL {
            let a = axis.index() + 1;
            if (1..4).all(|k| k == a || r[k] == T::zero()) {
                return Rotation::Principal { axis, alpha: r[0], beta: r[a] };
            }
        }
        Rotation::General(*r)
    }

    /// `q r_P`.
    #[inline(always)]
    fn right_of(&self, q: &[T; 4]) -> [T; 4] {
        match *self {
            Rotation::Identity => *q,
            Rotation::Principal { axis, alpha, beta } => {
                let e = times_unit(q, axis);
                core::array::from_fn(|k| alpha * q[k] + beta * e[k])
            }
            Rotation::General(r) => qmul(q, &r),
        }
    }
}

/// A constant translation `t_P`, by its zeros.
#[derive(Clone, Copy, Debug)]
enum Translation<T> {
    Zero,
    /// `t_a e_a`, stored as `2 t_a` (the rotation-matrix column is computed halved).
    Principal {
        axis: Principal,
        twice: T,
    },
    General([T; 3]),
}

impl<T: Scalar> Translation<T> {
    fn classify(t: &[T; 3]) -> Self {
        if *t == [T::zero(); 3] {
            return Translation::Zero;
        }
        for axis in Principal::ALL {
            let a = axis.index();
            if (0..3).all(|k| k == a || t[k] == T::zero()) {
                return Translation::Principal { axis, twice: t[a] + t[a] };
            }
        }
        Translation::General(*t)
    }

    /// `t + R(r) t_P`.
    #[inline(always)]
    fn moved(&self, r: &[T; 4], t: &[T; 3]) -> [T; 3] {
        match *self {
            Translation::Zero => *t,
            Translation::Principal { axis, twice } => {
                let c = half_column(r, axis);
                core::array::from_fn(|k| t[k] + twice * c[k])
            }
            Translation::General(v) => {
                let rv = rotate(r, &v);
                core::array::from_fn(|k| t[k] + rv[k])
            }
        }
    }
}

/// A constant transform `P` (a joint's placement, a chain's tip), classified.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Placement<T> {
    rotation: Rotation<T>,
    translation: Translation<T>,
}

impl<T: Scalar> Placement<T> {
    pub fn new(frame: &Frame<T>) -> Self {
        Placement { rotation: Rotation::classify(&frame.r), translation: Translation::classify(&frame.t) }
    }

    /// `F P`.
    #[inline(always)]
    pub fn after(&self, f: &Frame<T>) -> Frame<T> {
        Frame { r: self.rotation.right_of(&f.r), t: self.translation.moved(&f.r, &f.t) }
    }
}

/// A joint axis `a` (unit, in the joint frame), by its zeros.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Axis<T> {
    /// `σ e_b`, `σ = ±1`.
    Principal {
        axis: Principal,
        sign: T,
    },
    General([T; 3]),
}

impl<T: Scalar> Axis<T> {
    pub fn classify(a: &[T; 3]) -> Self {
        for axis in Principal::ALL {
            let b = axis.index();
            if (0..3).all(|k| k == b || a[k] == T::zero()) && a[b].abs() == T::one() {
                return Axis::Principal { axis, sign: a[b] };
            }
        }
        Axis::General(*a)
    }

    /// `q (c + s â)`: a frame's rotation turned about this axis by the half angle `(c, s)`.
    #[inline(always)]
    pub fn turned(&self, q: &[T; 4], c: T, s: T) -> [T; 4] {
        match *self {
            Axis::Principal { axis, sign } => {
                let e = times_unit(q, axis);
                let s = sign * s;
                core::array::from_fn(|k| c * q[k] + s * e[k])
            }
            Axis::General(a) => {
                let e = qmul(q, &[T::zero(), a[0], a[1], a[2]]);
                core::array::from_fn(|k| c * q[k] + s * e[k])
            }
        }
    }

    /// `½ R(r) a`: half the axis in the frame with rotation `r`.
    #[inline(always)]
    pub fn half_moved(&self, r: &[T; 4]) -> [T; 3] {
        match *self {
            Axis::Principal { axis, sign } => {
                let c = half_column(r, axis);
                [sign * c[0], sign * c[1], sign * c[2]]
            }
            Axis::General(a) => {
                let (u, h) = (rotate(r, &a), lit::<T>(0.5));
                [h * u[0], h * u[1], h * u[2]]
            }
        }
    }
}
