//! Joint-space residuals: stay near a configuration, stay inside the joint limits.

use super::generic::check_dim;
use super::{CdtsView, JacobianBlock, Residual, TaskError};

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
    fn write(&self, state: &S, value: &mut [f64], mut jacobian: JacobianBlock<'_>) -> Result<(), TaskError> {
        let q = &state.cdts().configuration;
        check_dim("q - q0", q.len(), self.reference.len())?;
        for (i, (v, (qi, ri))) in value.iter_mut().zip(q.iter().zip(&self.reference)).enumerate() {
            *v = qi - ri;
            jacobian.row_mut(i).fill(0.0);
            jacobian[(i, i)] = 1.0;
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
    fn write(&self, state: &S, value: &mut [f64], mut jacobian: JacobianBlock<'_>) -> Result<(), TaskError> {
        let q = &state.cdts().configuration;
        check_dim("joint limits", q.len(), self.lower.len())?;
        check_dim("joint limits", q.len(), self.upper.len())?;
        for i in 0..q.len() {
            let clamped = q[i].clamp(self.lower[i], self.upper[i].max(self.lower[i]));
            value[i] = q[i] - clamped;
            jacobian.row_mut(i).fill(0.0);
            jacobian[(i, i)] = if value[i] != 0.0 { 1.0 } else { 0.0 };
        }
        Ok(())
    }
}
