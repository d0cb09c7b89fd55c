//! Time derivatives of the cooperative dual-task space along a motion: `J̇1`, `J̇2`, `J̇r`
//! and `J̇a` (eq. 5-10 differentiated), and of the relative and absolute twist Jacobians.
//!
//! As for one chain ([`crate::kinematics::ChainRates`]), two ways: the backend's own rates where
//! it has them ([`CdtsBackend::relative_absolute_rates`]: the native backend of an 8-blade motor
//! algebra, `blade_rates.rs`), and the same generic CDTS run over dual numbers at `q + ε q̇`
//! ([`CdtsRates::evaluate_dual`]: each backend's own products, exp and log, so that `J̇a`
//! carries the rates of the exp and log Jacobians in either convention), exact to rounding.
//! Anything computed from a [`CdtsState`] (the cooperative point pair, a task's residual and
//! Jacobian) gets its time derivative from the dual pass's [`CdtsRateState::dual`].

use super::{CdtsBackend, CdtsError, CdtsState, DualArm};
use crate::kinematics::rates::join_dual;
use crate::kinematics::{split_dual, twist_jacobian_into, zero_jacobian, AnalyticJacobian, KinematicsError};
use crate::kinematics::{ChainState, Rates, TwistFrame};
use cdts_algebra::dual::{along_into, Dual};
use cdts_algebra::{MotorChart, Native};
use nalgebra::Matrix6xX;

/// Two arms evaluated along a motion: the backend's own rates where it has them (the native
/// backend of an 8-blade motor algebra: `blade_rates.rs`), else the CDTS over dual numbers
/// ([`DualArm::rates`]).
#[derive(Clone, Debug)]
pub struct CdtsRates<A: Rates, B: CdtsBackend = Native> {
    plain: DualArm<A, B>,
    arms: DualArm<A::Dual, B>,
}

/// The CDTS's motors with their rates, `(M, Ṁ)`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RateMotors<A> {
    pub ee1: (A, A),
    pub ee2: (A, A),
    pub relative: (A, A),
    pub half: (A, A),
    pub absolute: (A, A),
}

/// What [`CdtsRates::evaluate`] computes: every motor and Jacobian of the CDTS with its time
/// derivative. Reuse it across calls (no allocation).
#[derive(Clone, Debug)]
pub struct CdtsRateState<A: Rates, B: CdtsBackend = Native> {
    /// The CDTS over dual numbers: every quantity `x + ε ẋ`, filled by
    /// [`CdtsRates::evaluate_dual`]. Evaluate anything written over a [`CdtsState`] on it for
    /// that quantity's time derivative.
    pub dual: CdtsState<A::Dual, B>,
    q: Vec<Dual>,
    plain: [ChainState<A, B>; 2],
    /// `J1` and `J̇1`.
    pub arm1: (AnalyticJacobian<f64>, AnalyticJacobian<f64>),
    /// `J2` and `J̇2`.
    pub arm2: (AnalyticJacobian<f64>, AnalyticJacobian<f64>),
    /// `Jr` and `J̇r`.
    pub relative: (AnalyticJacobian<f64>, AnalyticJacobian<f64>),
    /// `Ja` and `J̇a`.
    pub absolute: (AnalyticJacobian<f64>, AnalyticJacobian<f64>),
    pub(crate) motors: RateMotors<A>,
    along: AnalyticJacobian<Dual>,
    twist: Matrix6xX<Dual>,
}

impl<A: Rates, B: CdtsBackend> DualArm<A, B> {
    /// The same arms, backend and convention along a motion, for time derivatives.
    pub fn rates(&self) -> CdtsRates<A, B> {
        CdtsRates {
            plain: self.clone(),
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
        let still = (A::identity(), A::identity());
        CdtsRateState {
            dual: self.arms.state(),
            q: vec![Dual::from(0.0); n],
            plain: [self.plain.arm1.state(), self.plain.arm2.state()],
            arm1: pair::<A>(n1),
            arm2: pair::<A>(n2),
            relative: pair::<A>(n),
            absolute: pair::<A>(n),
            motors: RateMotors { ee1: still, ee2: still, relative: still, half: still, absolute: still },
            along: zero_jacobian::<A::Dual>(n),
            twist: Matrix6xX::zeros(n),
        }
    }

    fn check(&self, q: &[f64], dq: &[f64]) -> Result<(), CdtsError> {
        crate::kinematics::rates::check_velocity(dq, self.dof())?;
        if q.len() != self.dof() {
            return Err(KinematicsError::Dimension { expected: self.dof(), found: q.len() }.into());
        }
        Ok(())
    }

    /// The CDTS at `q = [q1; q2]` moving at `dq = [q̇1; q̇2]`: every Jacobian and its time
    /// derivative into `state`, by the backend's own rates where it has them
    /// ([`CdtsBackend::relative_absolute_rates`]), else over dual numbers.
    pub fn evaluate(&self, q: &[f64], dq: &[f64], state: &mut CdtsRateState<A, B>) -> Result<(), CdtsError> {
        self.check(q, dq)?;
        if self.arm_rates(q, dq, state)? {
            if let Some(done) = B::relative_absolute_rates(self.plain.convention, state) {
                return done;
            }
        }
        self.evaluate_dual(q, dq, state)
    }

    /// Each arm's `M`, `Ṁ`, `J`, `J̇` into `state` by the backend's own `J̇`; `false` if it has none.
    fn arm_rates(&self, q: &[f64], dq: &[f64], state: &mut CdtsRateState<A, B>) -> Result<bool, CdtsError> {
        let n1 = self.plain.arm1.dof();
        let [p1, p2] = &mut state.plain;
        let Some(r1) = self.plain.arm1.evaluate_rates(&q[..n1], &dq[..n1], p1, &mut state.arm1.1)? else {
            return Ok(false);
        };
        let two = self.plain.arm2.evaluate_rates(&q[n1..], &dq[n1..], p2, &mut state.arm2.1);
        let Some(r2) = two.map_err(|e| e.offset(n1))? else { return Ok(false) };
        // The plain states' Jacobians are scratch: swapped in, not copied.
        std::mem::swap(&mut state.arm1.0, &mut p1.jacobian);
        std::mem::swap(&mut state.arm2.0, &mut p2.jacobian);
        (state.motors.ee1, state.motors.ee2) = ((p1.ee, r1), (p2.ee, r2));
        Ok(true)
    }

    /// [`CdtsRates::evaluate`] over dual numbers, whatever the backend, filling
    /// [`CdtsRateState::dual`] too.
    pub fn evaluate_dual(&self, q: &[f64], dq: &[f64], state: &mut CdtsRateState<A, B>) -> Result<(), CdtsError> {
        self.check(q, dq)?;
        along_into(q, dq, &mut state.q);
        self.arms.evaluate(&state.q, &mut state.dual)?;
        let d = &state.dual;
        split_dual(&d.arm1.jacobian, &mut state.arm1.0, &mut state.arm1.1);
        split_dual(&d.arm2.jacobian, &mut state.arm2.0, &mut state.arm2.1);
        split_dual(&d.relative_jacobian, &mut state.relative.0, &mut state.relative.1);
        split_dual(&d.absolute_jacobian, &mut state.absolute.0, &mut state.absolute.1);
        let split = |x: &A::Dual| (A::value_of(x), A::rate_of(x));
        state.motors = RateMotors {
            ee1: split(&d.arm1.ee),
            ee2: split(&d.arm2.ee),
            relative: split(&d.relative),
            half: split(&d.half_relative),
            absolute: split(&d.absolute),
        };
        Ok(())
    }
}

impl<A: Rates, B: CdtsBackend> CdtsRateState<A, B> {
    /// `Mr`.
    pub fn relative_motor(&self) -> A {
        self.motors.relative.0
    }

    /// `Ṁr = Jr q̇`.
    pub fn relative_rate(&self) -> A {
        self.motors.relative.1
    }

    /// `Ma`.
    pub fn absolute_motor(&self) -> A {
        self.motors.absolute.0
    }

    /// `Ṁa = Ja q̇`.
    pub fn absolute_rate(&self) -> A {
        self.motors.absolute.1
    }

    /// The time derivative of the relative twist Jacobian in `frame` (end effector 2 the
    /// reference, as [`CdtsState::relative_twist_jacobian_into`]).
    pub fn relative_twist_jacobian_derivative_into(&mut self, frame: TwistFrame, out: &mut Matrix6xX<f64>) {
        join_dual(&self.relative.0, &self.relative.1, &mut self.along);
        let motor = A::dual_of(&self.motors.relative.0, &self.motors.relative.1);
        twist_jacobian_into(&motor, &self.along, frame, &mut self.twist);
        copy_rates(&self.twist, out);
    }

    /// The time derivative of the absolute twist Jacobian in `frame` (in the world).
    pub fn absolute_twist_jacobian_derivative_into(&mut self, frame: TwistFrame, out: &mut Matrix6xX<f64>) {
        join_dual(&self.absolute.0, &self.absolute.1, &mut self.along);
        let motor = A::dual_of(&self.motors.absolute.0, &self.motors.absolute.1);
        twist_jacobian_into(&motor, &self.along, frame, &mut self.twist);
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
