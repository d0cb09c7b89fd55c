//! The cooperative point pair `P_cdts = X1 ∧ X2` (paper eq. 11) and its Jacobian (eq. 12-14),
//! for any [`ConformalAlgebra`], in its own primitive types.
//!
//! ```
//! use cdts_algebra::LogConvention;
//! use cdts_cga::Motor;
//! use cdts_conformal::point_pair::PointPairState;
//! use cdts_core::workcell::{ready_configuration, two_pandas};
//!
//! let arms = two_pandas::<Motor<f64>>("panda_hand_tcp", LogConvention::Decoupled).unwrap();
//! let mut s = arms.state();
//! arms.evaluate(&ready_configuration(), &mut s).unwrap();
//! let mut pair = PointPairState::new(7, 7);
//! pair.evaluate(&s);
//! assert!(pair.check().is_ok() && pair.jacobian.shape() == (10, 14));
//! ```
//!
//! The same with dual quaternions does not compile: they are not a [`ConformalAlgebra`].
//!
//! ```compile_fail
//! use cdts_algebra::LogConvention;
//! use cdts_conformal::point_pair::PointPairState;
//! use cdts_core::workcell::{ready_configuration, two_pandas};
//! use cdts_dq::DualQuaternion;
//!
//! let arms = two_pandas::<DualQuaternion<f64>>("panda_hand_tcp", LogConvention::Decoupled).unwrap();
//! let mut s = arms.state();
//! arms.evaluate(&ready_configuration(), &mut s).unwrap();
//! let mut pair = PointPairState::new(7, 7);
//! pair.evaluate(&s);
//! ```

use cdts_algebra::{lit, Canonical, ConformalAlgebra, ConformalPrimitive, Native};
use cdts_core::kinematics::AnalyticJacobian;
use cdts_core::space::{CdtsBackend, CdtsState};
pub use cdts_core::tasks::{CoincidentEndEffectors, COINCIDENCE_DISTANCE};
use nalgebra::{DMatrix, Vector3};

/// A Jacobian of a conformal point: one row per point coefficient, one column per joint.
pub type PointJacobian<T = f64> = DMatrix<T>;
/// A Jacobian of a point pair: one row per point-pair coefficient, one column per joint.
pub type PointPairJacobian<T = f64> = DMatrix<T>;

/// The two end-effector points, the cooperative point pair and their Jacobians, derived from an
/// evaluated [`CdtsState`] without another kinematics pass. Reuse it across calls.
#[derive(Clone, Debug)]
pub struct PointPairState<A: ConformalAlgebra> {
    /// `X1 = M1 e0 M̃1`.
    pub x1: A::Point,
    /// `X2 = M2 e0 M̃2`.
    pub x2: A::Point,
    /// `∂X1/∂q1` (5 x n1, eq. 13's `J1 e0 M̃1 + M1 e0 J̃1`).
    pub x1_jacobian: PointJacobian<A::Scalar>,
    /// `∂X2/∂q2` (5 x n2).
    pub x2_jacobian: PointJacobian<A::Scalar>,
    /// `P_cdts = X1 ∧ X2`.
    pub value: A::PointPair,
    /// `∂P_cdts/∂q` (10 x (n1 + n2), eq. 12-14).
    pub jacobian: PointPairJacobian<A::Scalar>,
    /// `|x1 - x2|` (`= sqrt(-2 X1·X2)`).
    pub distance: A::Scalar,
}

/// How a backend differentiates a moved primitive `M X M̃` along the motor velocity `Ṁ = rate`.
/// Both backends take the algebra's own commutator, `-2 X' × (Ṁ M̃)` from the moved primitive
/// `X'` ([`ConformalAlgebra::moved_rate`]): eq. 13's two sandwiches `Ṁ X M̃ + M X Ṁ~` in one
/// product, since `M Ṁ~ = -(Ṁ M̃)` (the tests hold the two forms equal).
pub trait ConformalBackend: CdtsBackend {
    /// `d(M X M̃)` for the motor velocity `rate`, with `moved = M X M̃`.
    #[inline]
    fn moved_derivative<A: ConformalAlgebra, X: ConformalPrimitive<A>>(_object: &X, moved: &X, m: &A, rate: &A) -> X {
        A::moved_rate(moved, m, rate)
    }
}

impl ConformalBackend for Native {}

impl ConformalBackend for Canonical {}

/// eq. 13 as written, `Ṁ X M̃ + M X Ṁ~`: two sandwiches (the cross-check of
/// [`ConformalBackend::moved_derivative`]).
pub fn moved_derivative_by_sandwiches<A: ConformalAlgebra, X: ConformalPrimitive<A>>(object: &X, m: &A, rate: &A) -> X {
    let mut sum = object.between(rate, m);
    let other = object.between(m, rate);
    sum.coefficients_mut().iter_mut().zip(other.coefficients()).for_each(|(a, b)| *a += *b);
    sum
}

/// `∂(M e0 M̃)/∂q` column by column ([`ConformalBackend::moved_derivative`]).
pub(crate) fn point_jacobian<A: ConformalAlgebra, B: ConformalBackend>(
    m: &A,
    x: &A::Point,
    j: &AnalyticJacobian<A::Scalar>,
    out: &mut PointJacobian<A::Scalar>,
) {
    let origin = A::point(&Vector3::zeros());
    for k in 0..j.ncols() {
        let rate = cdts_core::tasks::rate::<A>(j, k);
        let dx = B::moved_derivative(&origin, x, m, &rate);
        out.column_mut(k).copy_from_slice(dx.coefficients());
    }
}

/// Column `k` of a primitive's Jacobian as a primitive.
fn column<A: ConformalAlgebra, X: ConformalPrimitive<A>>(j: &DMatrix<A::Scalar>, k: usize) -> X {
    let mut x = X::zero();
    x.coefficients_mut().copy_from_slice(j.column(k).as_slice());
    x
}

impl<A: ConformalAlgebra> PointPairState<A> {
    /// A state for arms with `n1` and `n2` joints.
    pub fn new(n1: usize, n2: usize) -> Self {
        let origin = A::point(&Vector3::zeros());
        let (point_rows, pair_rows) = (origin.coefficients().len(), A::PointPair::zero().coefficients().len());
        PointPairState {
            x1: origin,
            x2: origin,
            x1_jacobian: PointJacobian::zeros(point_rows, n1),
            x2_jacobian: PointJacobian::zeros(point_rows, n2),
            value: A::PointPair::zero(),
            jacobian: PointPairJacobian::zeros(pair_rows, n1 + n2),
            distance: nalgebra::zero(),
        }
    }

    /// Fills the point pair and its Jacobian from an evaluated CDTS state.
    pub fn evaluate<B: ConformalBackend>(&mut self, cdts: &CdtsState<A, B>) {
        let (m1, m2) = (&cdts.arm1.ee, &cdts.arm2.ee);
        let origin = A::point(&Vector3::zeros());
        self.x1 = origin.transform(m1);
        self.x2 = origin.transform(m2);
        point_jacobian::<A, B>(m1, &self.x1, &cdts.arm1.jacobian, &mut self.x1_jacobian);
        point_jacobian::<A, B>(m2, &self.x2, &cdts.arm2.jacobian, &mut self.x2_jacobian);
        self.value = A::wedge(&self.x1, &self.x2);
        let n1 = self.x1_jacobian.ncols();
        for k in 0..n1 {
            let c = A::wedge(&column::<A, A::Point>(&self.x1_jacobian, k), &self.x2);
            self.jacobian.column_mut(k).copy_from_slice(c.coefficients());
        }
        for k in 0..self.x2_jacobian.ncols() {
            let c = A::wedge(&self.x1, &column::<A, A::Point>(&self.x2_jacobian, k));
            self.jacobian.column_mut(n1 + k).copy_from_slice(c.coefficients());
        }
        // From the positions: sqrt(-2 X1·X2) would lose half the digits near coincidence.
        self.distance = (cdts.arm1.ee.translation() - cdts.arm2.ee.translation()).norm();
    }

    /// Column `k` of the point pair's Jacobian, as a point pair.
    pub fn jacobian_column(&self, k: usize) -> A::PointPair {
        column::<A, A::PointPair>(&self.jacobian, k)
    }

    /// Column `k` of `∂X1/∂q1` (arm 1) or `∂X2/∂q2` (arm 2), as a point.
    pub fn point_rate(&self, arm2: bool, k: usize) -> A::Point {
        column::<A, A::Point>(if arm2 { &self.x2_jacobian } else { &self.x1_jacobian }, k)
    }

    /// An error if the end effectors are closer than [`COINCIDENCE_DISTANCE`] (or the state is
    /// not finite).
    pub fn check(&self) -> Result<(), CoincidentEndEffectors> {
        if self.distance >= lit(COINCIDENCE_DISTANCE) {
            Ok(())
        } else {
            Err(CoincidentEndEffectors { distance: cdts_algebra::to_f64(self.distance) })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cdts_algebra::{Coefficients, Generator, LogConvention, MotorAlgebra, RigidMotion};
    use cdts_cga::Motor;

    /// Pseudo-random numbers in [-1, 1] (a fixed sequence: the identity is linear in `X`).
    fn numbers(seed: u64, n: usize) -> Vec<f64> {
        let mut x = seed;
        (0..n)
            .map(|_| {
                x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
            })
            .collect()
    }

    fn max_difference<X: ConformalPrimitive<Motor<f64>>>(seed: u64) -> f64 {
        let g = numbers(seed, 6);
        let m = Motor::<f64>::exp(&Generator::from_column_slice(&g), LogConvention::Decoupled);
        // Ṁ = M ξ for a line ξ: the motor's velocity.
        let line = cdts_algebra::sparse::line_slots(&Motor::<f64>::PRODUCTS);
        let xi: Vec<f64> =
            numbers(seed + 1, 8).iter().enumerate().map(|(k, &v)| if line & (1 << k) != 0 { v } else { 0.0 }).collect();
        let rate = m.compose(&Motor::from_coefficients(&Coefficients::from_column_slice(&xi)));
        let object = X::from_coefficients(&numbers(seed + 2, X::zero().coefficients().len())).unwrap();
        let moved = object.transform(&m);
        let fast = Native::moved_derivative(&object, &moved, &m, &rate);
        let literal = moved_derivative_by_sandwiches(&object, &m, &rate);
        fast.coefficients().iter().zip(literal.coefficients()).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max)
    }

    #[test]
    fn the_commutator_is_eq_13s_two_sandwiches_for_every_primitive() {
        type C = Motor<f64>;
        for seed in 0..32 {
            let worst = [
                max_difference::<<C as ConformalAlgebra>::Point>(seed),
                max_difference::<<C as ConformalAlgebra>::PointPair>(seed),
                max_difference::<<C as ConformalAlgebra>::Line>(seed),
                max_difference::<<C as ConformalAlgebra>::Circle>(seed),
                max_difference::<<C as ConformalAlgebra>::Plane>(seed),
                max_difference::<<C as ConformalAlgebra>::Sphere>(seed),
            ];
            assert!(worst.iter().all(|&d| d < 1e-12), "seed {seed}: {worst:?}");
        }
    }
}
