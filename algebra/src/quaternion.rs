//! The Hamilton product, once for the workspace: quaternions `[w, x, y, z]` and dual quaternions
//! `[r; d]` as plain arrays. The canonical chart's formulas, the dual-quaternion algebra and the
//! kinematics pass all multiply with these (a motor product in the canonical chart is three
//! quaternion products).

use crate::scalar::Scalar;

/// `a b` for quaternions `[w, x, y, z]`.
#[inline(always)]
pub fn hamilton<T: Scalar>(a: &[T; 4], b: &[T; 4]) -> [T; 4] {
    let v = hamilton_vector(a, b);
    [a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], v[0], v[1], v[2]]
}

/// The vector part `[x, y, z]` of `a b` alone.
#[inline(always)]
pub fn hamilton_vector<T: Scalar>(a: &[T; 4], b: &[T; 4]) -> [T; 3] {
    [
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

/// `(0, a) b`: the product of a pure quaternion with a quaternion (12 multiplications).
#[inline(always)]
pub fn pure_hamilton<T: Scalar>(a: &[T; 3], b: &[T; 4]) -> [T; 4] {
    [
        -(a[0] * b[1] + a[1] * b[2] + a[2] * b[3]),
        a[0] * b[0] + a[1] * b[3] - a[2] * b[2],
        -a[0] * b[3] + a[1] * b[0] + a[2] * b[1],
        a[0] * b[2] - a[1] * b[1] + a[2] * b[0],
    ]
}

/// `a × b`: the vector part of the product of two pure quaternions.
#[inline(always)]
pub fn cross<T: Scalar>(a: &[T; 3], b: &[T; 3]) -> [T; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// `v ↦ r v r*` for a unit quaternion `r = (w, u)`, as `v + 2w (u × v) + 2 u × (u × v)`.
#[inline(always)]
pub fn rotate<T: Scalar>(r: &[T; 4], v: &[T; 3]) -> [T; 3] {
    let (w, u) = (r[0], [r[1], r[2], r[3]]);
    let c = cross(&u, v);
    let cc = cross(&u, &c);
    let two = T::one() + T::one();
    [v[0] + two * (w * c[0] + cc[0]), v[1] + two * (w * c[1] + cc[1]), v[2] + two * (w * c[2] + cc[2])]
}

#[inline(always)]
fn halves<T: Scalar>(a: &[T; 8]) -> ([T; 4], [T; 4]) {
    ([a[0], a[1], a[2], a[3]], [a[4], a[5], a[6], a[7]])
}

/// `(a_r + ε a_d)(b_r + ε b_d) = a_r b_r + ε (a_r b_d + a_d b_r)`: three quaternion products.
#[inline(always)]
pub fn dual_hamilton<T: Scalar>(a: &[T; 8], b: &[T; 8]) -> [T; 8] {
    let ((ar, ad), (br, bd)) = (halves(a), halves(b));
    let (r, d1, d2) = (hamilton(&ar, &br), hamilton(&ar, &bd), hamilton(&ad, &br));
    [r[0], r[1], r[2], r[3], d1[0] + d2[0], d1[1] + d2[1], d1[2] + d2[2], d1[3] + d2[3]]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_units_multiply_as_hamilton_wrote() {
        let (one, i, j, k) = ([1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]);
        let neg = |q: [f64; 4]| q.map(|x| -x);
        assert_eq!(hamilton(&i, &j), k);
        assert_eq!(hamilton(&j, &k), i);
        assert_eq!(hamilton(&k, &i), j);
        assert_eq!(hamilton(&j, &i), neg(k));
        for u in [i, j, k] {
            assert_eq!(hamilton(&u, &u), neg(one));
        }
        // ε² = 0: the dual part of (ε i)(ε j) vanishes.
        let e = |q: [f64; 4]| [0.0, 0.0, 0.0, 0.0, q[0], q[1], q[2], q[3]];
        assert_eq!(dual_hamilton(&e(i), &e(j)), [0.0; 8]);
        // The specialisations are the product itself.
        let (a, q) = ([0.3, -1.2, 0.7], [0.9, 0.1, -0.4, 2.0]);
        assert_eq!(pure_hamilton(&a, &q), hamilton(&[0.0, a[0], a[1], a[2]], &q));
        let c = hamilton(&[0.0, a[0], a[1], a[2]], &[0.0, q[1], q[2], q[3]]);
        assert_eq!(cross(&a, &[q[1], q[2], q[3]]), [c[1], c[2], c[3]]);
        let r = [0.5f64, 0.5, -0.5, 0.5];
        let full = hamilton(&hamilton(&r, &[0.0, a[0], a[1], a[2]]), &[r[0], -r[1], -r[2], -r[3]]);
        let rotated = rotate(&r, &a);
        assert!((0..3).all(|k| (rotated[k] - full[k + 1]).abs() < 1e-15));
    }
}
