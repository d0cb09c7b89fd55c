//! The states conformal tasks read: the CDTS with the cooperative point pair, and the evaluator
//! that fills both from one kinematics pass per arm.

use crate::point_pair::{ConformalBackend, PointPairState};
use cdts_algebra::{ConformalAlgebra, Native};
use cdts_core::space::{CdtsState, DualArm};
use cdts_core::tasks::{CdtsView, Evaluator, TaskError};

/// What conformal tasks read in addition to the CDTS: the cooperative point pair. Only states of a
/// [`ConformalAlgebra`] provide it.
pub trait ConformalView: CdtsView<Algebra: ConformalAlgebra, Backend: ConformalBackend> {
    /// The cooperative point pair, its points and Jacobians.
    fn point_pair(&self) -> &PointPairState<Self::Algebra>;
}

/// The CDTS state with the cooperative point pair (for conformal tasks).
#[derive(Clone, Debug)]
pub struct ConformalState<A: ConformalAlgebra, B: ConformalBackend = Native> {
    /// The CDTS quantities.
    pub cdts: CdtsState<A, B>,
    /// The point pair.
    pub point_pair: PointPairState<A>,
}

impl<A: ConformalAlgebra, B: ConformalBackend> CdtsView for ConformalState<A, B> {
    type Algebra = A;
    type Backend = B;
    fn cdts(&self) -> &CdtsState<A, B> {
        &self.cdts
    }
}

impl<A: ConformalAlgebra, B: ConformalBackend> ConformalView for ConformalState<A, B> {
    fn point_pair(&self) -> &PointPairState<A> {
        &self.point_pair
    }
}

/// Two arms of a conformal algebra: the CDTS and the cooperative point pair per evaluation.
#[derive(Clone, Debug)]
pub struct ConformalDualArm<A: ConformalAlgebra, B: ConformalBackend = Native>(pub DualArm<A, B>);

impl<A: ConformalAlgebra, B: ConformalBackend> Evaluator for ConformalDualArm<A, B> {
    type State = ConformalState<A, B>;
    fn dof(&self) -> usize {
        self.0.dof()
    }
    fn new_state(&self) -> ConformalState<A, B> {
        ConformalState { cdts: self.0.state(), point_pair: PointPairState::new(self.0.arm1.dof(), self.0.arm2.dof()) }
    }
    fn evaluate(&self, q: &[A::Scalar], state: &mut ConformalState<A, B>) -> Result<(), TaskError> {
        self.0.evaluate(q, &mut state.cdts)?;
        state.point_pair.evaluate(&state.cdts);
        Ok(())
    }
    fn lower_limits(&self) -> Vec<f64> {
        self.0.lower_limits()
    }
    fn upper_limits(&self) -> Vec<f64> {
        self.0.upper_limits()
    }
    fn base_poses(&self) -> [cdts_core::robot::Pose; 2] {
        self.0.base_poses()
    }
}
