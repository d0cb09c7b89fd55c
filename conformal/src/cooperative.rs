//! The cooperative point pair `P_cdts = X1 ∧ X2` (paper eq. 11) and its Jacobian (eq. 12-14),
//! for algebras with conformal primitives only.
//!
//! A dual-quaternion instantiation cannot ask for it: [`PointPairState::evaluate`] requires
//! [`ConformalAlgebra`].
//!
//! ```compile_fail,E0277
//! use cdts_algebra::LogConvention;
//! use cdts_conformal::cooperative::PointPairState;
//! use cdts_core::workcell::{ready_configuration, two_pandas};
//! use cdts_dq::DualQuaternion;
//!
//! let arms = two_pandas::<DualQuaternion<f64>>("panda_hand_tcp", LogConvention::Decoupled).unwrap();
//! let mut s = arms.state();
//! arms.evaluate(&ready_configuration(), &mut s).unwrap();
//! let mut pair = PointPairState::new(7, 7);
//! pair.evaluate(&s); // DualQuaternion is not a ConformalAlgebra
//! ```

use cdts_algebra::Backend;
use cdts_cga::{ConformalAlgebra, Motor, Point, PointPair, Primitive};
use cdts_core::kinematics::AnalyticJacobian;
use cdts_core::space::CdtsState;
pub use cdts_core::tasks::{CoincidentEndEffectors, COINCIDENCE_DISTANCE};
use nalgebra::{Dyn, OMatrix, U10, U5};

/// A 5 x n Jacobian of a conformal point (rows `[e0, e1, e2, e3, ei]`).
pub type PointJacobian = OMatrix<f64, U5, Dyn>;
/// A 10 x n Jacobian of a point pair (rows in [`PointPair::basis`] order).
pub type PointPairJacobian = OMatrix<f64, U10, Dyn>;

/// The two end-effector points, the cooperative point pair and their Jacobians, derived from an
/// evaluated [`CdtsState`] without another kinematics pass. Reuse it across calls.
#[derive(Clone, Debug)]
pub struct PointPairState {
    /// `X1 = M1 e0 M̃1`.
    pub x1: Point<f64>,
    /// `X2 = M2 e0 M̃2`.
    pub x2: Point<f64>,
    /// `∂X1/∂q1` (5 x n1, eq. 13's `J1 e0 M̃1 + M1 e0 J̃1`).
    pub x1_jacobian: PointJacobian,
    /// `∂X2/∂q2` (5 x n2).
    pub x2_jacobian: PointJacobian,
    /// `P_cdts = X1 ∧ X2`.
    pub value: PointPair<f64>,
    /// `∂P_cdts/∂q` (10 x (n1 + n2), eq. 12-14).
    pub jacobian: PointPairJacobian,
    /// `|x1 - x2|` (`= sqrt(-2 X1·X2)`).
    pub distance: f64,
}

/// The derivative of a moved primitive `M X M̃` along the motor velocity `Ṁ = rate`, by
/// `backend`: the native backend evaluates eq. 13 as written, `Ṁ X M̃ + M X Ṁ~` (two generated
/// sandwiches); the canonical one the same derivative as `-2 X' × (Ṁ M̃)` from the moved
/// primitive `X'` (one commutator).
pub fn moved_derivative<X: Primitive<f64>>(
    backend: Backend,
    object: &X,
    moved: &X,
    m: &Motor<f64>,
    rate: &Motor<f64>,
) -> X {
    match backend {
        Backend::Native => {
            let mut sum = object.between(rate, m);
            let other = object.between(m, rate);
            sum.coefficients_mut().iter_mut().zip(other.coefficients()).for_each(|(a, b)| *a += b);
            sum
        }
        Backend::Canonical => X::moved_rate(moved, &m.velocity_bivector(rate)),
    }
}

/// `∂(M e0 M̃)/∂q` column by column ([`moved_derivative`]).
fn point_jacobian<A: ConformalAlgebra<Scalar = f64>>(
    backend: Backend,
    m: &Motor<f64>,
    x: &Point<f64>,
    j: &AnalyticJacobian<f64>,
    out: &mut PointJacobian,
) {
    let origin = Point::<f64>::origin();
    for k in 0..j.ncols() {
        let rate = A::from_coefficients(&j.fixed_view::<8, 1>(0, k).into_owned()).to_cga();
        let dx = moved_derivative(backend, &origin, x, m, &rate);
        out.set_column(k, &nalgebra::Vector5::from(dx.c));
    }
}

impl PointPairState {
    /// A state for arms with `n1` and `n2` joints.
    pub fn new(n1: usize, n2: usize) -> Self {
        PointPairState {
            x1: Point::origin(),
            x2: Point::origin(),
            x1_jacobian: PointJacobian::zeros(n1),
            x2_jacobian: PointJacobian::zeros(n2),
            value: PointPair { c: [0.0; 10] },
            jacobian: PointPairJacobian::zeros(n1 + n2),
            distance: 0.0,
        }
    }

    /// Fills the point pair and its Jacobian from an evaluated CDTS state.
    pub fn evaluate<A: ConformalAlgebra<Scalar = f64>>(&mut self, cdts: &CdtsState<A>) {
        let (m1, m2) = (cdts.arm1.ee.to_cga(), cdts.arm2.ee.to_cga());
        let origin = Point::<f64>::origin();
        self.x1 = origin.transform(&m1);
        self.x2 = origin.transform(&m2);
        point_jacobian::<A>(cdts.backend, &m1, &self.x1, &cdts.arm1.jacobian, &mut self.x1_jacobian);
        point_jacobian::<A>(cdts.backend, &m2, &self.x2, &cdts.arm2.jacobian, &mut self.x2_jacobian);
        self.value = self.x1.wedge(&self.x2);
        let n1 = self.x1_jacobian.ncols();
        let column = |j: &PointJacobian, k: usize| Point { c: j.fixed_view::<5, 1>(0, k).into_owned().into() };
        for k in 0..n1 {
            let c = column(&self.x1_jacobian, k).wedge(&self.x2).c;
            self.jacobian.set_column(k, &nalgebra::SVector::<f64, 10>::from(c));
        }
        for k in 0..self.x2_jacobian.ncols() {
            let c = self.x1.wedge(&column(&self.x2_jacobian, k)).c;
            self.jacobian.set_column(n1 + k, &nalgebra::SVector::<f64, 10>::from(c));
        }
        // From the positions: sqrt(-2 X1·X2) would lose half the digits near coincidence.
        self.distance = (cdts.arm1.ee.translation() - cdts.arm2.ee.translation()).norm();
    }

    /// An error if the end effectors are closer than [`COINCIDENCE_DISTANCE`] (or the state is
    /// not finite).
    pub fn check(&self) -> Result<(), CoincidentEndEffectors> {
        if self.distance >= COINCIDENCE_DISTANCE {
            Ok(())
        } else {
            Err(CoincidentEndEffectors { distance: self.distance })
        }
    }
}
