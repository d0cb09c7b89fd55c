//! Time derivatives of the cooperative dual-task space along a motion: `J̇1`, `J̇2`, `J̇r`
//! and `J̇a` (eq. 5-10 differentiated), and of the relative and absolute twist Jacobians.
//!
//! As for one chain ([`crate::kinematics::ChainRates`]), the CDTS is the same generic code run
//! over dual numbers at `q + ε q̇`: each backend's own products, exp and log (so `J̇a` carries the
//! rates of the exp and log Jacobians in either convention), exact to rounding. Anything
//! computed from a [`CdtsState`] (the cooperative point pair, a task's residual and Jacobian)
//! gets its time derivative the same way, from [`CdtsRateState::dual`].

use super::{CdtsBackend, CdtsError, CdtsState, DualArm};
use crate::kinematics::{split_dual, twist_jacobian_into, zero_jacobian, AnalyticJacobian, KinematicsError};
use crate::kinematics::{Rates, TwistFrame};
use cdts_algebra::dual::{along_into, Dual};
use cdts_algebra::Native;
use nalgebra::Matrix6xX;

/// Two arms evaluated along a motion: the CDTS over dual numbers ([`DualArm::rates`]).
#[derive(Clone, Debug)]
pub struct CdtsRates<A: Rates, B: CdtsBackend = Native> {
    arms: DualArm<A::Dual, B>,
}

/// What [`CdtsRates::evaluate`] computes: every motor and Jacobian of the CDTS with its time
/// derivative. Reuse it across calls (no allocation).
#[derive(Clone, Debug)]
pub struct CdtsRateState<A: Rates, B: CdtsBackend = Native> {
    /// The CDTS over dual numbers: every quantity `x + ε ẋ`. Evaluate anything written over a
    /// [`CdtsState`] on it for that quantity's time derivative.
    pub dual: CdtsState<A::Dual, B>,
    q: Vec<Dual>,
    /// `J1` and `J̇1`.
    pub arm1: (AnalyticJacobian<f64>, AnalyticJacobian<f64>),
    /// `J2` and `J̇2`.
    pub arm2: (AnalyticJacobian<f64>, AnalyticJacobian<f64>),
    /// `Jr` and `J̇r`.
    pub relative: (AnalyticJacobian<f64>, AnalyticJacobian<f64>),
    /// `Ja` and `J̇a`.
    pub absolute: (AnalyticJacobian<f64>, AnalyticJacobian<f64>),
    twist: Matrix6xX<Dual>,
}

impl<A: Rates, B: CdtsBackend> DualArm<A, B> {
    /// The same arms, backend and convention over dual numbers, for time derivatives.
    pub fn rates(&self) -> CdtsRates<A, B> {
        CdtsRates {
            arms: DualArm::new(self.arm1.rates().chain().clone(), self.arm2.rates().chain().clone(), self.convention),
        }
    }
}

fn pair<A: Rates>(n: usize) -> (AnalyticJacobian<f64>, AnalyticJacobian<f64>) {
    (zero_jacobian::<A>(n), zero_jacobian::<A>(n))
}

impl<A: Rates, B: CdtsBackend> CdtsRates<A, B> {
    /// Total number of joints.
    pub fn dof(&self) -> usize {
        self.arms.dof()
    }

    /// The arms over dual numbers.
    pub fn arms(&self) -> &DualArm<A::Dual, B> {
        &self.arms
    }

    /// A state buffer sized for these arms.
    pub fn state(&self) -> CdtsRateState<A, B> {
        let (n1, n2, n) = (self.arms.arm1.dof(), self.arms.arm2.dof(), self.dof());
        CdtsRateState {
            dual: self.arms.state(),
            q: vec![Dual::from(0.0); n],
            arm1: pair::<A>(n1),
            arm2: pair::<A>(n2),
            relative: pair::<A>(n),
            absolute: pair::<A>(n),
            twist: Matrix6xX::zeros(n),
        }
    }

    /// The CDTS at `q = [q1; q2]` moving at `dq = [q̇1; q̇2]`: every Jacobian and its time
    /// derivative into `state`.
    pub fn evaluate(&self, q: &[f64], dq: &[f64], state: &mut CdtsRateState<A, B>) -> Result<(), CdtsError> {
        crate::kinematics::rates::check_velocity(dq, self.dof())?;
        if q.len() != self.dof() {
            return Err(KinematicsError::Dimension { expected: self.dof(), found: q.len() }.into());
        }
        along_into(q, dq, &mut state.q);
        self.arms.evaluate(&state.q, &mut state.dual)?;
        let d = &state.dual;
        split_dual(&d.arm1.jacobian, &mut state.arm1.0, &mut state.arm1.1);
        split_dual(&d.arm2.jacobian, &mut state.arm2.0, &mut state.arm2.1);
        split_dual(&d.relative_jacobian, &mut state.relative.0, &mut state.relative.1);
        split_dual(&d.absolute_jacobian, &mut state.absolute.0, &mut state.absolute.1);
        Ok(())
    }
}

impl<A: Rates, B: CdtsBackend> CdtsRateState<A, B> {
    /// `Mr`.
    pub fn relative_motor(&self) -> A {
        A::value_of(&self.dual.relative)
    }

    /// `Ṁr = Jr q̇`.
    pub fn relative_rate(&self) -> A {
        A::rate_of(&self.dual.relative)
    }

    /// `Ma`.
    pub fn absolute_motor(&self) -> A {
        A::value_of(&self.dual.absolute)
    }

    /// `Ṁa = Ja q̇`.
    pub fn absolute_rate(&self) -> A {
        A::rate_of(&self.dual.absolute)
    }

    /// The time derivative of the relative twist Jacobian in `frame` (end effector 2 the
    /// reference, as [`CdtsState::relative_twist_jacobian_into`]).
    pub fn relative_twist_jacobian_derivative_into(&mut self, frame: TwistFrame, out: &mut Matrix6xX<f64>) {
        twist_jacobian_into(&self.dual.relative, &self.dual.relative_jacobian, frame, &mut self.twist);
        copy_rates(&self.twist, out);
    }

    /// The time derivative of the absolute twist Jacobian in `frame` (in the world).
    pub fn absolute_twist_jacobian_derivative_into(&mut self, frame: TwistFrame, out: &mut Matrix6xX<f64>) {
        twist_jacobian_into(&self.dual.absolute, &self.dual.absolute_jacobian, frame, &mut self.twist);
        copy_rates(&self.twist, out);
    }
}

fn copy_rates(dual: &Matrix6xX<Dual>, out: &mut Matrix6xX<f64>) {
    if out.ncols() != dual.ncols() {
        *out = Matrix6xX::zeros(dual.ncols());
    }
    for (o, d) in out.iter_mut().zip(dual.iter()) {
        *o = d.eps;
    }
}
