//! The dual quaternion `x = r + ε d`, with DQ Robotics' conventions.

use cdts_algebra::quaternion;
use cdts_algebra::BladeMatrices;
use cdts_algebra::{lit, AlgebraError, Chart, Coefficients, LogConvention, MotorAlgebra, RigidMotion, Scalar};
use nalgebra::{SMatrix, SVector, Vector3, Vector4};
use std::ops::{Add, Mul, Neg, Sub};

/// A dual quaternion `x = r + ε d` with `vec8 = [r_w, r_i, r_j, r_k, d_w, d_i, d_j, d_k]`
/// (DQ Robotics' order). A unit dual quaternion `r + ε ½ t r` is the rigid motion that rotates by
/// the unit quaternion `r` and then translates by `t`.
///
/// ```
/// use cdts_algebra::{LogConvention, MotorAlgebra, MotorChart, RigidMotion};
/// use cdts_dq::DualQuaternion;
/// use nalgebra::{UnitQuaternion, Vector3};
///
/// let x = DualQuaternion::from_rotation_translation(
///     &UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3),
///     &Vector3::new(1.0, 2.0, 3.0),
/// );
/// // Product with the conjugate is the identity.
/// assert!(((x * x.conj()).vec8() - DualQuaternion::identity().vec8()).norm() < 1e-15);
/// // The screw square root squares back; the decoupled one (DQ Robotics' pow) does not.
/// let half = x.sqrt(LogConvention::Screw).unwrap();
/// assert!(((half * half).vec8() - x.vec8()).norm() < 1e-14);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DualQuaternion<T: Scalar> {
    c: [T; 8],
}

/// A dual quaternion over `f64`.
pub type DQ = DualQuaternion<f64>;

/// The quaternion conjugate `[w, -x, -y, -z]`.
#[inline(always)]
fn conjugate<T: Scalar>(q: &[T; 4]) -> [T; 4] {
    [q[0], -q[1], -q[2], -q[3]]
}

impl<T: Scalar> DualQuaternion<T> {
    /// The primary part `[w, i, j, k]`.
    #[inline(always)]
    fn primary_array(&self) -> [T; 4] {
        [self.c[0], self.c[1], self.c[2], self.c[3]]
    }

    /// The dual part `[w, i, j, k]`.
    #[inline(always)]
    fn dual_array(&self) -> [T; 4] {
        [self.c[4], self.c[5], self.c[6], self.c[7]]
    }

    /// From `vec8 = [r_w, r_i, r_j, r_k, d_w, d_i, d_j, d_k]`.
    #[inline]
    pub fn from_vec8(c: [T; 8]) -> Self {
        DualQuaternion { c }
    }

    /// From primary and dual quaternions `[w, i, j, k]`.
    #[inline]
    pub fn from_parts(r: &Vector4<T>, d: &Vector4<T>) -> Self {
        DualQuaternion { c: [r[0], r[1], r[2], r[3], d[0], d[1], d[2], d[3]] }
    }

    /// A pure dual quaternion `ε`-free vector `v` (`i, j, k` parts) plus `ε w` (`εi, εj, εk`).
    #[inline]
    pub fn pure(primary: &Vector3<T>, dual: &Vector3<T>) -> Self {
        let z = T::zero();
        DualQuaternion { c: [z, primary.x, primary.y, primary.z, z, dual.x, dual.y, dual.z] }
    }

    /// The coefficients `vec8`.
    #[inline]
    pub fn vec8(&self) -> Coefficients<T> {
        Coefficients::from(self.c)
    }

    /// The primary part `P(x) = r` as `[w, i, j, k]`.
    #[inline]
    pub fn primary(&self) -> Vector4<T> {
        Vector4::new(self.c[0], self.c[1], self.c[2], self.c[3])
    }

    /// The dual part `D(x) = d` as `[w, i, j, k]`.
    #[inline]
    pub fn dual(&self) -> Vector4<T> {
        Vector4::new(self.c[4], self.c[5], self.c[6], self.c[7])
    }

    /// The conjugate `x* = r* + ε d*`.
    #[inline]
    pub fn conj(&self) -> Self {
        let c = &self.c;
        DualQuaternion { c: [c[0], -c[1], -c[2], -c[3], c[4], -c[5], -c[6], -c[7]] }
    }

    /// DQ Robotics' `sharp`: `x♯ = r - ε d`.
    #[inline]
    pub fn sharp(&self) -> Self {
        let c = &self.c;
        DualQuaternion { c: [c[0], c[1], c[2], c[3], -c[4], -c[5], -c[6], -c[7]] }
    }

    /// The norm `‖x‖ = sqrt(x* x)`, a dual number `|r| + ε (r·d)/|r|` returned as a dual
    /// quaternion (as DQ Robotics' `norm`).
    pub fn norm(&self) -> Self {
        let (r, d) = (self.primary(), self.dual());
        let n = r.norm();
        let z = T::zero();
        DualQuaternion { c: [n, z, z, z, r.dot(&d) / n, z, z, z] }
    }

    /// The inverse `x⁻¹ = x* (x x*)⁻¹`; a typed error when the primary part vanishes.
    pub fn inv(&self) -> Result<Self, AlgebraError> {
        let (r, d) = (self.primary(), self.dual());
        let n2 = r.norm_squared();
        if !self.c.iter().all(|x| x.is_finite()) {
            return Err(AlgebraError::NonFinite { operation: "inv" });
        }
        if n2 <= lit::<T>(f64::MIN_POSITIVE) {
            return Err(AlgebraError::Degenerate { what: "inv: the primary part is zero" });
        }
        // (x x*)⁻¹ = 1/|r|² - ε 2 (r·d)/|r|⁴, a real dual number.
        let a = T::one() / n2;
        let b = -lit::<T>(2.0) * r.dot(&d) / (n2 * n2);
        let cj = self.conj();
        let (p, q) = (cj.primary(), cj.dual());
        Ok(Self::from_parts(&(p * a), &(q * a + p * b)))
    }

    /// The translation `t = 2 d r*` of a unit dual quaternion, as a vector.
    #[inline]
    pub fn translation_vector(&self) -> Vector3<T> {
        RigidMotion::translation(self)
    }

    /// The rotation (primary part) as a dual quaternion with zero dual part.
    #[inline]
    pub fn rotation(&self) -> Self {
        let z = T::zero();
        DualQuaternion { c: [self.c[0], self.c[1], self.c[2], self.c[3], z, z, z, z] }
    }

    /// The rotation angle `θ = 2 atan2(|r_v|, r_w)` in `[0, 2π]` (not wrapped).
    pub fn rotation_angle(&self) -> T {
        let r = self.primary();
        lit::<T>(2.0) * cdts_algebra::scalar::norm(&Vector3::new(r[1], r[2], r[3])).atan2(r[0])
    }

    /// The unit rotation axis (`x` axis for the identity, a convention of ours).
    pub fn rotation_axis(&self) -> Vector3<T> {
        let r = self.primary();
        let v = Vector3::new(r[1], r[2], r[3]);
        let n = cdts_algebra::scalar::norm(&v);
        if n > T::zero() {
            v / n
        } else {
            Vector3::x()
        }
    }

    /// `H⁺8(x)`: `vec8(x y) = H⁺8(x) vec8(y)` (DQ Robotics' `hamiplus8`).
    #[inline]
    pub fn hamiplus8(&self) -> SMatrix<T, 8, 8> {
        self.left_matrix()
    }

    /// `H⁻8(x)`: `vec8(y x) = H⁻8(x) vec8(y)` (DQ Robotics' `haminus8`).
    #[inline]
    pub fn haminus8(&self) -> SMatrix<T, 8, 8> {
        self.right_matrix()
    }

    /// `exp` of a pure dual quaternion under `convention` (see [`RigidMotion::exp`]).
    pub fn exp_pure(g: &Self, convention: LogConvention) -> Self {
        let g6 = cdts_algebra::Generator::from([g.c[1], g.c[2], g.c[3], g.c[5], g.c[6], g.c[7]]);
        <Self as RigidMotion>::exp(&g6, convention)
    }

    /// `log` as a pure dual quaternion (DQ Robotics' `log` returns this form).
    pub fn log_pure(&self, convention: LogConvention) -> Result<Self, AlgebraError> {
        let g = RigidMotion::log(self, convention)?;
        Ok(Self::pure(&Vector3::new(g[0], g[1], g[2]), &Vector3::new(g[3], g[4], g[5])))
    }
}

/// Hamilton's rules for the units `1, i, j, k`: `UNITS[a][b] = (c, sign)`, `e_a e_b = sign e_c`
/// (`i² = j² = k² = ijk = -1`).
const UNITS: [[(u8, i8); 4]; 4] = [
    [(0, 1), (1, 1), (2, 1), (3, 1)],
    [(1, 1), (0, -1), (3, 1), (2, -1)],
    [(2, 1), (3, -1), (0, -1), (1, 1)],
    [(3, 1), (2, 1), (1, -1), (0, -1)],
];

/// The products of `vec8`'s units `[1, i, j, k, ε, εi, εj, εk]`: the quaternion units multiply
/// by Hamilton's rules, `ε` commutes with them and `ε² = 0`.
const HAMILTON_PRODUCTS: cdts_algebra::sparse::BladeProducts = {
    let mut table = [[(0u8, 0i8); 8]; 8];
    let mut a = 0;
    while a < 8 {
        let mut b = 0;
        while b < 8 {
            let (unit, sign) = UNITS[a % 4][b % 4];
            table[a][b] = match (a / 4) + (b / 4) {
                0 => (unit, sign),
                1 => (unit + 4, sign),
                _ => (0, 0),
            };
            b += 1;
        }
        a += 1;
    }
    table
};

impl<T: Scalar> RigidMotion for DualQuaternion<T> {
    type Scalar = T;
    type Coefficients = Coefficients<T>;
    const NAME: &'static str = "dq";
    const BASIS: &'static [&'static str] = &["1", "i", "j", "k", "E", "Ei", "Ej", "Ek"];
    const GENERATOR_BASIS: [&'static str; 6] = ["i", "j", "k", "Ei", "Ej", "Ek"];
    const GENERATOR_CHART: Chart<6> = Chart::identity();

    #[inline(always)]
    fn from_coefficients(c: &Coefficients<T>) -> Self {
        DualQuaternion { c: [c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]] }
    }

    #[inline(always)]
    fn coefficients(&self) -> Coefficients<T> {
        self.vec8()
    }

    /// `(r1 + ε d1)(r2 + ε d2) = r1 r2 + ε (r1 d2 + d1 r2)`: 48 multiplications.
    #[inline(always)]
    fn compose(&self, rhs: &Self) -> Self {
        DualQuaternion { c: cdts_algebra::quaternion::dual_hamilton(&self.c, &rhs.c) }
    }

    #[inline(always)]
    fn reverse(&self) -> Self {
        self.conj()
    }

    /// `t = 2 d r*` (DQ Robotics' `translation`), as a vector.
    #[inline]
    fn translation(&self) -> Vector3<T> {
        let t = quaternion::hamilton(&self.dual_array(), &conjugate(&self.primary_array()));
        Vector3::new(t[1], t[2], t[3]) * lit::<T>(2.0)
    }

    /// `ṫ = 2 (ḋ r* + d ṙ*)`, the derivative of [`RigidMotion::translation`].
    #[inline]
    fn translation_rate(&self, rate: &Self) -> Vector3<T> {
        let a = quaternion::hamilton(&rate.dual_array(), &conjugate(&self.primary_array()));
        let b = quaternion::hamilton(&self.dual_array(), &conjugate(&rate.primary_array()));
        Vector3::new(a[1] + b[1], a[2] + b[2], a[3] + b[3]) * lit::<T>(2.0)
    }

    /// The primary part is the rotation quaternion itself.
    #[inline]
    fn hemisphere(&self) -> T {
        cdts_algebra::own::hemisphere_of(self.c[0], self.c[1], self.c[2], self.c[3])
    }

    cdts_algebra::own_exp_log!(
        T,
        crate::exp_log::exp,
        crate::exp_log::exp_with_jacobian,
        crate::exp_log::log,
        crate::exp_log::log_with_jacobian
    );

    cdts_algebra::blade_motion!(T);
}

impl<T: Scalar> MotorAlgebra for DualQuaternion<T> {
    const CHART: Chart<8> = Chart::identity();
    /// Hamilton's rules with `ε² = 0` and `ε` central.
    const PRODUCTS: cdts_algebra::sparse::BladeProducts = HAMILTON_PRODUCTS;

    /// `ẋ x* = ½ (ω + ε v)`: the twist is twice its vector parts.
    #[inline]
    fn twist_of(line: &Self) -> SVector<T, 6> {
        let (x, two) = (&line.c, lit::<T>(2.0));
        SVector::<T, 6>::from([x[5], x[6], x[7], x[1], x[2], x[3]]) * two
    }
}

impl<T: Scalar> Mul for DualQuaternion<T> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, rhs: Self) -> Self {
        self.compose(&rhs)
    }
}

impl<T: Scalar> Mul<T> for DualQuaternion<T> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, s: T) -> Self {
        DualQuaternion { c: self.c.map(|x| x * s) }
    }
}

impl<T: Scalar> Add for DualQuaternion<T> {
    type Output = Self;
    #[inline(always)]
    fn add(self, rhs: Self) -> Self {
        DualQuaternion { c: core::array::from_fn(|i| self.c[i] + rhs.c[i]) }
    }
}

impl<T: Scalar> Sub for DualQuaternion<T> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, rhs: Self) -> Self {
        DualQuaternion { c: core::array::from_fn(|i| self.c[i] - rhs.c[i]) }
    }
}

impl<T: Scalar> Neg for DualQuaternion<T> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        DualQuaternion { c: self.c.map(|x| -x) }
    }
}

/// Time derivatives by dual numbers: the same dual quaternion over `a + ε b` scalars.
impl cdts_algebra::Differentiable for DualQuaternion<f64> {
    type Dual = DualQuaternion<cdts_algebra::Dual>;
    cdts_algebra::blade_rates!();
}
