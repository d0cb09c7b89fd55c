//! Joint-space residuals: stay near a configuration, stay inside the joint limits.

use super::generic::check_dim;
use super::{CdtsView, Residual, Rows, ScalarOf, TaskError};
use cdts_algebra::lit;

/// `E = q - q0`: a pull toward a reference configuration (regularisation, or the paper's "stay
/// close to the initial configuration").
#[derive(Clone, Debug)]
pub struct JointTarget {
    /// The reference configuration `[q1; q2]`.
    pub reference: Vec<f64>,
}

impl<S: CdtsView> Residual<S> for JointTarget {
    fn name(&self) -> String {
        "q - q0".into()
    }
    fn dim(&self) -> usize {
        self.reference.len()
    }
    fn basis(&self) -> Vec<String> {
        (0..self.reference.len()).map(|i| format!("q{i}")).collect()
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let q = &state.cdts().configuration;
        check_dim("q - q0", q.len(), self.reference.len())?;
        let (zero, one) = (lit::<ScalarOf<S>>(0.0), lit::<ScalarOf<S>>(1.0));
        for (i, (v, (&qi, &ri))) in value.iter_mut().zip(q.iter().zip(&self.reference)).enumerate() {
            *v = qi - lit(ri);
            jacobian.row_mut(i).fill(zero);
            jacobian[(i, i)] = one;
        }
        Ok(())
    }
}

/// Joint limits as a residual: `E_i = q_i - clamp(q_i, lower_i, upper_i)`, zero inside the limits
/// (for solvers without bounds; the solvers also take the limits as bounds).
#[derive(Clone, Debug)]
pub struct JointLimits {
    /// Lower limits.
    pub lower: Vec<f64>,
    /// Upper limits.
    pub upper: Vec<f64>,
}

impl<S: CdtsView> Residual<S> for JointLimits {
    fn name(&self) -> String {
        "q - clamp(q)".into()
    }
    fn dim(&self) -> usize {
        self.lower.len()
    }
    fn basis(&self) -> Vec<String> {
        (0..self.lower.len()).map(|i| format!("q{i}")).collect()
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let q = &state.cdts().configuration;
        check_dim("joint limits", q.len(), self.lower.len())?;
        check_dim("joint limits", q.len(), self.upper.len())?;
        let (zero, one) = (lit::<ScalarOf<S>>(0.0), lit::<ScalarOf<S>>(1.0));
        for i in 0..q.len() {
            let (lower, upper) = (lit(self.lower[i]), lit(self.upper[i].max(self.lower[i])));
            let clamped = nalgebra::RealField::clamp(q[i], lower, upper);
            value[i] = q[i] - clamped;
            jacobian.row_mut(i).fill(zero);
            jacobian[(i, i)] = if value[i] != zero { one } else { zero };
        }
        Ok(())
    }
}
