//! The states conformal tasks read: the CDTS with the cooperative point pair, and the evaluator
//! that fills both from one kinematics pass per arm.

use crate::point_pair::PointPairState;
use cdts_algebra::ConformalAlgebra;
use cdts_core::space::{CdtsState, DualArm};
use cdts_core::tasks::{CdtsView, Evaluator, TaskError};

/// What conformal tasks read in addition to the CDTS: the cooperative point pair. Only states of a
/// [`ConformalAlgebra`] provide it.
pub trait ConformalView: CdtsView<Algebra: ConformalAlgebra> {
    /// The cooperative point pair, its points and Jacobians.
    fn point_pair(&self) -> &PointPairState<Self::Algebra>;
}

/// The CDTS state with the cooperative point pair (for conformal tasks).
#[derive(Clone, Debug)]
pub struct ConformalState<A: ConformalAlgebra> {
    /// The CDTS quantities.
    pub cdts: CdtsState<A>,
    /// The point pair.
    pub point_pair: PointPairState<A>,
}

impl<A: ConformalAlgebra> CdtsView for ConformalState<A> {
    type Algebra = A;
    fn cdts(&self) -> &CdtsState<A> {
        &self.cdts
    }
}

impl<A: ConformalAlgebra> ConformalView for ConformalState<A> {
    fn point_pair(&self) -> &PointPairState<A> {
        &self.point_pair
    }
}

/// Two arms of a conformal algebra: the CDTS and the cooperative point pair per evaluation.
#[derive(Clone, Debug)]
pub struct ConformalDualArm<A: ConformalAlgebra>(pub DualArm<A>);

impl<A: ConformalAlgebra> Evaluator for ConformalDualArm<A> {
    type State = ConformalState<A>;
    fn dof(&self) -> usize {
        self.0.dof()
    }
    fn new_state(&self) -> ConformalState<A> {
        ConformalState { cdts: self.0.state(), point_pair: PointPairState::new(self.0.arm1.dof(), self.0.arm2.dof()) }
    }
    fn evaluate(&self, q: &[A::Scalar], state: &mut ConformalState<A>) -> Result<(), TaskError> {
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
}
