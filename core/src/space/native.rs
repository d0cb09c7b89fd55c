//! eq. 6-10 in the algebra's own terms: its product, reverse, exp and log and their Jacobians.

use super::{CdtsBackend, CdtsError, CdtsState, DualArm};
use cdts_algebra::sparse::ExpLogChain;
use cdts_algebra::{lit, Coefficients, MotorAlgebra, Native};

impl CdtsBackend for Native {
    fn relative_absolute<A: MotorAlgebra>(
        arms: &DualArm<A, Self>,
        state: &mut CdtsState<A, Self>,
    ) -> Result<(), CdtsError> {
        let n1 = arms.arm1.dof();
        let (m1, m2) = (state.arm1.ee, state.arm2.ee);
        // The hemisphere rule of the canonical path, on the algebra's own product.
        let m2_rev = m2.reverse();
        let relative = m2_rev.compose(&m1);
        let sign = relative.hemisphere();
        let scaled = |m: &A| A::from_coefficients(&(m.coefficients() * sign));
        let (relative, m2_rev, m1) = (scaled(&relative), scaled(&m2_rev), scaled(&m1));
        state.relative = relative;
        relative.check_loggable("log").map_err(CdtsError::relative)?;
        let (log, log_jacobian) = relative.log_with_jacobian_unchecked(arms.convention);
        let one_half = lit::<A::Scalar>(0.5);
        let (half, exp_jacobian) = A::exp_with_jacobian(&(log * one_half), arms.convention);
        state.half_relative = half;
        state.absolute = m2.compose(&half);
        // δMa = M2 · ½ J_exp J_log · δMr for arm 1's motion and arm 2's through Mr.
        let chain = ExpLogChain::new::<A>(&m2.coefficients().into(), &exp_jacobian, &log_jacobian);
        for k in 0..arms.dof() {
            let (jr, tail) = if k < n1 {
                let j1 = A::from_coefficients(&state.arm1.jacobian.fixed_view::<8, 1>(0, k).into_owned());
                (m2_rev.compose(&j1), None)
            } else {
                let j2 = A::from_coefficients(&state.arm2.jacobian.fixed_view::<8, 1>(0, k - n1).into_owned());
                (j2.reverse().compose(&m1), Some(j2.compose(&half)))
            };
            let jr = jr.coefficients();
            let mut ja = Coefficients::from(chain.apply::<A>(&jr.into()));
            if let Some(tail) = tail {
                ja += tail.coefficients();
            }
            state.relative_jacobian.fixed_view_mut::<8, 1>(0, k).copy_from(&jr);
            state.absolute_jacobian.fixed_view_mut::<8, 1>(0, k).copy_from(&ja);
        }
        Ok(())
    }
}
