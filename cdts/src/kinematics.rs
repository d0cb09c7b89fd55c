//! Forward kinematics and Jacobians of a serial chain, generic over the motor algebra.
//!
//! A [`Chain`] instantiates an [`ArmModel`] for an algebra (placement motors, joint generators,
//! base and tip); [`Chain::evaluate`] fills a reusable [`ChainState`] with every joint frame,
//! the end-effector motor `M = B Π_i (P_i J_i(q_i)) E` (paper eq. 4) and the analytic Jacobian
//! `∂M/∂q` (eq. 5), in O(n) and without allocating.
//!
//! With `J_i(q) = exp(q G_i)` (`G_i` half the joint axis as a pure element, commuting with
//! `J_i`), `∂M/∂q_i = F_i G_i S_i` where `F_i` is the frame of joint i after its motion and
//! `S_i = F̃_i M` the rest of the chain.

use crate::robot::{ArmModel, JointKind, Pose};
use cdts_algebra::{Coefficients, MotorAlgebra};
use nalgebra::{Dyn, Matrix6xX, OMatrix, Vector3, U8};
use std::fmt;

/// An 8 x n analytic Jacobian: column i is `∂M/∂q_i` as motor coefficients.
pub type AnalyticJacobian<T> = OMatrix<T, U8, Dyn>;

/// Why a configuration was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum KinematicsError {
    /// Wrong number of joint values.
    Dimension {
        /// Expected number.
        expected: usize,
        /// Number given.
        found: usize,
    },
    /// A joint value is NaN or infinite.
    NonFinite {
        /// Index of the joint.
        joint: usize,
    },
}

impl fmt::Display for KinematicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KinematicsError::Dimension { expected, found } => {
                write!(f, "expected {expected} joint values, found {found}")
            }
            KinematicsError::NonFinite { joint } => write!(f, "joint {joint} is NaN or infinite"),
        }
    }
}

impl std::error::Error for KinematicsError {}

/// The frame in which a geometric (twist) Jacobian is expressed, named as in Pinocchio. Rows
/// are always `[v; ω]` (linear, then angular).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TwistFrame {
    /// Spatial twist in the reference frame: `ω`, and the velocity of the point at the
    /// reference origin (`2 Ṁ M̃`, [`MotorAlgebra::spatial_twist`]).
    World,
    /// Velocity of the moving frame's origin and `ω`, in the reference frame's axes
    /// ([`MotorAlgebra::aligned_twist`]).
    LocalWorldAligned,
    /// Body twist in the moving frame's axes (`2 M̃ Ṁ`, [`MotorAlgebra::body_twist`]).
    Local,
}

/// The geometric Jacobian (6 x n, rows `[v; ω]`) of any motor-valued map `M(q)` from its value
/// and analytic Jacobian `∂M/∂q`, in `frame`; the reference frame is the one `M` is expressed
/// in (the world for an arm or the absolute motor, arm 2's end effector for `Mr = M̃2 M1`).
/// Writes into `out` (resized only if its width differs).
pub fn twist_jacobian_into<A: MotorAlgebra<Scalar = f64>>(
    motor: &A,
    jacobian: &AnalyticJacobian<f64>,
    frame: TwistFrame,
    out: &mut Matrix6xX<f64>,
) {
    if out.ncols() != jacobian.ncols() {
        *out = Matrix6xX::zeros(jacobian.ncols());
    }
    for k in 0..jacobian.ncols() {
        let rate = A::from_coefficients(&jacobian.fixed_view::<8, 1>(0, k).into_owned());
        let twist = match frame {
            TwistFrame::World => motor.spatial_twist(&rate),
            TwistFrame::LocalWorldAligned => motor.aligned_twist(&rate),
            TwistFrame::Local => motor.body_twist(&rate),
        };
        out.set_column(k, &twist);
    }
}

/// [`twist_jacobian_into`], allocating the result.
pub fn twist_jacobian<A: MotorAlgebra<Scalar = f64>>(
    motor: &A,
    jacobian: &AnalyticJacobian<f64>,
    frame: TwistFrame,
) -> Matrix6xX<f64> {
    let mut out = Matrix6xX::zeros(jacobian.ncols());
    twist_jacobian_into(motor, jacobian, frame, &mut out);
    out
}

/// A motor of the algebra from an `f64` pose.
pub fn motor_of<A: MotorAlgebra<Scalar = f64>>(pose: &Pose) -> A {
    A::from_rotation_translation(&pose.rotation, &pose.translation)
}

/// Right multiplication by a joint generator `G_i`, precomputed: for an axis along a frame
/// axis (every Panda joint) the product is a signed, scaled permutation of the coefficients.
#[derive(Clone, Debug)]
enum RightFactor {
    /// `(x G)[r] = factor[r] · x[index[r]]`.
    Permutation { index: [usize; 8], factor: [f64; 8] },
    /// The general 8 x 8 right-multiplication matrix.
    Dense(Box<nalgebra::SMatrix<f64, 8, 8>>),
}

impl RightFactor {
    fn of<A: MotorAlgebra<Scalar = f64>>(g: &A) -> Self {
        let m = g.right_matrix();
        let mut index = [0; 8];
        let mut factor = [0.0; 8];
        for r in 0..8 {
            let nonzero: Vec<usize> = (0..8).filter(|&c| m[(r, c)] != 0.0).collect();
            match nonzero.as_slice() {
                [c] => {
                    index[r] = *c;
                    factor[r] = m[(r, *c)];
                }
                [] => {}
                _ => return RightFactor::Dense(Box::new(m)),
            }
        }
        RightFactor::Permutation { index, factor }
    }

    #[inline(always)]
    fn apply<A: MotorAlgebra<Scalar = f64>>(&self, x: &A) -> A {
        let c = x.coefficients();
        match self {
            RightFactor::Permutation { index, factor } => {
                A::from_coefficients(&Coefficients::from(core::array::from_fn::<f64, 8, _>(|r| {
                    factor[r] * c[index[r]]
                })))
            }
            RightFactor::Dense(m) => A::from_coefficients(&(**m * c)),
        }
    }
}

/// An arm model instantiated for the algebra `A`, with a base pose.
///
/// Each joint's local motor is `P_i exp(q_i G_i) = α(q) P_i + β(q) P_i Ĝ_i` with `(α, β) =
/// (cos ½q, sin ½q)` and `Ĝ_i = 2 G_i` for a revolute joint (`Ĝ² = -1`), `(1, q)` and `Ĝ_i = G_i`
/// for a prismatic one (`G² = 0`): the products `P_i` and `P_i Ĝ_i` are precomputed, so that a
/// joint costs one sine/cosine pair and 16 multiplications before its frame product.
#[derive(Clone, Debug)]
pub struct Chain<A: MotorAlgebra<Scalar = f64>> {
    model: ArmModel,
    base: A,
    placements: Vec<A>,
    placed_generators: Vec<A>,
    generators: Vec<RightFactor>,
    tip: A,
}

/// Everything one kinematics pass computes; reuse it across calls (no allocation).
#[derive(Clone, Debug)]
pub struct ChainState<A: MotorAlgebra<Scalar = f64>> {
    /// `F_i`: the world frame of joint i after its motion.
    pub frames: Vec<A>,
    /// The end-effector motor `M`.
    pub ee: A,
    /// The analytic Jacobian `∂M/∂q` (8 x n).
    pub jacobian: AnalyticJacobian<f64>,
    suffix: Vec<A>,
    local: Vec<A>,
}

impl<A: MotorAlgebra<Scalar = f64>> Chain<A> {
    /// Instantiates `model` for the algebra, with its root link at `base` in the world.
    pub fn new(model: ArmModel, base: &Pose) -> Self {
        let placements: Vec<A> = model.joints.iter().map(|j| motor_of::<A>(&j.placement)).collect();
        // G_i: half the joint axis as a pure element; Ĝ_i the unit one of the local-motor formula.
        let generator = |j: &crate::robot::Joint, scale: f64| {
            let h = j.axis.into_inner() * scale;
            let mut c = Coefficients::<f64>::zeros();
            match j.kind {
                JointKind::Revolute => c.fixed_rows_mut::<3>(1).copy_from(&h),
                JointKind::Prismatic => c.fixed_rows_mut::<3>(5).copy_from(&h),
            }
            A::from_canonical(&c)
        };
        let placed_generators = model
            .joints
            .iter()
            .zip(&placements)
            .map(|(j, p)| {
                let unit = match j.kind {
                    JointKind::Revolute => 1.0,
                    JointKind::Prismatic => 0.5,
                };
                p.compose(&generator(j, unit))
            })
            .collect();
        let generators = model.joints.iter().map(|j| RightFactor::of(&generator(j, 0.5))).collect();
        let tip = motor_of::<A>(&model.tip);
        Chain { base: motor_of::<A>(base), placements, placed_generators, generators, tip, model }
    }

    /// The model.
    pub fn model(&self) -> &ArmModel {
        &self.model
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.model.joints.len()
    }

    /// The base motor.
    pub fn base(&self) -> &A {
        &self.base
    }

    /// A state buffer sized for this chain.
    pub fn state(&self) -> ChainState<A> {
        let n = self.dof();
        ChainState {
            frames: vec![A::identity(); n],
            ee: A::identity(),
            jacobian: AnalyticJacobian::zeros(n),
            suffix: vec![A::identity(); n],
            local: vec![A::identity(); n],
        }
    }

    /// The local motor `P_i exp(q G_i)` of joint i.
    #[inline(always)]
    fn local_motor(&self, i: usize, q: f64) -> A {
        let (alpha, beta) = match self.model.joints[i].kind {
            JointKind::Revolute => {
                let (s, c) = cdts_algebra::trig::sin_cos(0.5 * q);
                (c, s)
            }
            JointKind::Prismatic => (1.0, q),
        };
        A::from_coefficients(
            &(self.placements[i].coefficients() * alpha + self.placed_generators[i].coefficients() * beta),
        )
    }

    /// Checks the configuration's length and values.
    pub fn check(&self, q: &[f64]) -> Result<(), KinematicsError> {
        if q.len() != self.dof() {
            return Err(KinematicsError::Dimension { expected: self.dof(), found: q.len() });
        }
        match q.iter().position(|x| !x.is_finite()) {
            Some(joint) => Err(KinematicsError::NonFinite { joint }),
            None => Ok(()),
        }
    }

    /// Forward kinematics only: the end-effector motor.
    pub fn forward(&self, q: &[f64]) -> Result<A, KinematicsError> {
        self.check(q)?;
        let mut m = self.base;
        for (i, &qi) in q.iter().enumerate() {
            m = m.compose(&self.local_motor(i, qi));
        }
        Ok(m.compose(&self.tip))
    }

    /// One kinematics pass: every joint frame, the end-effector motor and the analytic Jacobian
    /// `∂M/∂q_i = (F_i G_i) S_i`, `S_i` the rest of the chain after joint i.
    pub fn evaluate(&self, q: &[f64], state: &mut ChainState<A>) -> Result<(), KinematicsError> {
        self.check(q)?;
        let n = self.dof();
        let mut frame = self.base;
        for (i, &qi) in q.iter().enumerate() {
            state.local[i] = self.local_motor(i, qi);
            frame = frame.compose(&state.local[i]);
            state.frames[i] = frame;
        }
        state.ee = frame.compose(&self.tip);
        let mut rest = self.tip;
        for i in (0..n).rev() {
            state.suffix[i] = rest;
            rest = state.local[i].compose(&rest);
        }
        for i in 0..n {
            let column = self.generators[i].apply(&state.frames[i]).compose(&state.suffix[i]);
            state.jacobian.set_column(i, &column.coefficients());
        }
        Ok(())
    }

    /// The spatial geometric Jacobian (Pinocchio's WORLD frame), rows `[v; w]`: the twist of
    /// the end effector expressed at the world origin, from an evaluated state.
    pub fn geometric_jacobian_world(&self, state: &ChainState<A>) -> Matrix6xX<f64> {
        let mut j = Matrix6xX::zeros(self.dof());
        for (i, joint) in self.model.joints.iter().enumerate() {
            let (rot, p) = state.frames[i].to_rotation_translation();
            let axis = rot * joint.axis.into_inner();
            let (v, w) = match joint.kind {
                JointKind::Revolute => (p.cross(&axis), axis),
                JointKind::Prismatic => (axis, Vector3::zeros()),
            };
            j.fixed_view_mut::<3, 1>(0, i).copy_from(&v);
            j.fixed_view_mut::<3, 1>(3, i).copy_from(&w);
        }
        j
    }

    /// The geometric Jacobian in Pinocchio's LOCAL_WORLD_ALIGNED frame, rows `[v; w]`: the
    /// linear velocity of the end-effector point and the angular velocity, in world axes.
    pub fn geometric_jacobian_local_world_aligned(&self, state: &ChainState<A>) -> Matrix6xX<f64> {
        let mut j = self.geometric_jacobian_world(state);
        let p = state.ee.translation();
        for i in 0..self.dof() {
            let w = Vector3::new(j[(3, i)], j[(4, i)], j[(5, i)]);
            let v = Vector3::new(j[(0, i)], j[(1, i)], j[(2, i)]) + w.cross(&p);
            j.fixed_view_mut::<3, 1>(0, i).copy_from(&v);
        }
        j
    }
}
