//! Forward kinematics and Jacobians of a serial chain, generic over the motor algebra.
//!
//! A [`Chain`] instantiates an [`ArmModel`] for an algebra (placement motors, joint generators,
//! base and tip); [`Chain::evaluate`] fills a reusable [`ChainState`] with every joint frame,
//! the end-effector motor `M = B Π_i (P_i J_i(q_i)) E` (paper eq. 4) and the analytic Jacobian
//! `∂M/∂q` (eq. 5), in O(n) and without allocating.
//!
//! With `J_i(q) = exp(q G_i)` (`G_i` half the joint axis as a pure element, commuting with
//! `J_i`), `∂M/∂q_i = F_i G_i S_i` where `F_i` is the frame of joint i after its motion and
//! `S_i = F̃_i M` the rest of the chain; that is `W_i M` with `W_i = F_i G_i F̃_i` the joint's axis
//! line in the world, which is how it is computed (no products of the rest of the chain).

use crate::robot::{ArmModel, JointKind, Pose, LENGTH_LIMIT};
use cdts_algebra::MotorChart;
use cdts_algebra::{lit, Backend, MotorAlgebra, Scalar};
use nalgebra::ComplexField;
use nalgebra::{Dyn, Matrix3, Matrix6xX, OMatrix, Quaternion, UnitQuaternion, Vector3, U8};
use std::fmt;

pub(crate) mod frame;
mod native;
use frame::{Axis, Frame, Placement};
use native::NativeChain;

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
    /// A prismatic joint value lies outside the validity range of lengths, ±[`LENGTH_LIMIT`]
    /// metres (revolute angles have no range: any finite angle is reduced keeping the double
    /// cover).
    OutOfRange {
        /// Index of the joint.
        joint: usize,
        /// Its value (m).
        value: f64,
    },
}

impl KinematicsError {
    /// The same error with its joint index counted from `first` (the chain's first joint in a
    /// longer configuration).
    pub fn offset(self, first: usize) -> Self {
        match self {
            KinematicsError::NonFinite { joint } => KinematicsError::NonFinite { joint: joint + first },
            KinematicsError::OutOfRange { joint, value } => KinematicsError::OutOfRange { joint: joint + first, value },
            other => other,
        }
    }
}

impl fmt::Display for KinematicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KinematicsError::Dimension { expected, found } => {
                write!(f, "expected {expected} joint values, found {found}")
            }
            KinematicsError::NonFinite { joint } => write!(f, "joint {joint} is NaN or infinite"),
            KinematicsError::OutOfRange { joint, value } => write!(
                f,
                "joint {joint} (prismatic) at {} m is outside the validity range of ±{LENGTH_LIMIT:e} m",
                crate::robot::show_number(*value)
            ),
        }
    }
}

impl std::error::Error for KinematicsError {}

/// The frame in which a geometric (twist) Jacobian is expressed, named as in Pinocchio. Rows
/// are always `[v; ω]` (linear, then angular).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TwistFrame {
    /// Spatial twist in the reference frame: `ω`, and the velocity of the point at the
    /// reference origin (`2 Ṁ M̃`, [`MotorChart::spatial_twist`]).
    World,
    /// Velocity of the moving frame's origin and `ω`, in the reference frame's axes
    /// ([`MotorChart::aligned_twist`]).
    LocalWorldAligned,
    /// Body twist in the moving frame's axes (`2 M̃ Ṁ`, [`MotorChart::body_twist`]).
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
    // In the canonical chart, as MotorChart::spatial_twist / body_twist (`2 Ṁ M̃`, `2 M̃ Ṁ`),
    // keeping only the six vector parts of the product.
    let m: frame::Canonical<f64> = motor.to_canonical().into();
    let m_rev = frame::dq_reverse(&m);
    // The shift to the moving origin uses one translation for all columns.
    let t = match frame {
        TwistFrame::LocalWorldAligned => motor.translation().into(),
        _ => [0.0; 3],
    };
    for (k, own) in jacobian.as_slice().chunks_exact(8).enumerate() {
        let rate: frame::Canonical<f64> = core::array::from_fn(|i| own[A::CHART.index[i]] * A::CHART.factor[i]);
        let (a, b) = match frame {
            TwistFrame::World | TwistFrame::LocalWorldAligned => (&rate, &m_rev),
            TwistFrame::Local => (&m_rev, &rate),
        };
        let (w, v) = frame::dq_vector_parts(a, b);
        let mut v = v.map(|x| 2.0 * x);
        let w = w.map(|x| 2.0 * x);
        if frame == TwistFrame::LocalWorldAligned {
            let shift = frame::cross(&w, &t);
            v = core::array::from_fn(|i| v[i] + shift[i]);
        }
        out.fixed_view_mut::<6, 1>(0, k).copy_from_slice(&[v[0], v[1], v[2], w[0], w[1], w[2]]);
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

/// A motor of the algebra from an `f64` pose (converted into the algebra's scalar).
pub fn motor_of<A: MotorAlgebra>(pose: &Pose) -> A {
    let q = pose.rotation.quaternion();
    let rotation = UnitQuaternion::new_unchecked(Quaternion::new(lit(q.w), lit(q.i), lit(q.j), lit(q.k)));
    A::from_rotation_translation(&rotation, &pose.translation.map(lit))
}

/// Joints processed together: the half angles' sines and cosines, and the Jacobian columns.
const LANES: usize = 8;

/// The canonical Jacobian column `W_i M` of a revolute joint (eq. 5 as `∂M/∂q_i = W_i M`): with
/// the joint's world axis line `W_i = u + ε t_i × u` (`u` half the world axis) and
/// `M_d = ½ t_e M_r`, the column is `[u M_r; n M_r]` with `n = ½ u t_e + t_i × u
/// = (-u·½t_e, u × (½t_e - t_i))`: two quaternion products with `M_r`.
#[inline(always)]
fn joint_column<T: Scalar>(u: &[T; 3], t: &[T; 3], half_ee: &[T; 3], mr: &[T; 4]) -> [T; 8] {
    let h = [half_ee[0] - t[0], half_ee[1] - t[1], half_ee[2] - t[2]];
    let n0 = -(u[0] * half_ee[0] + u[1] * half_ee[1] + u[2] * half_ee[2]);
    let [n1, n2, n3] = frame::cross(u, &h);
    let (r, d) = (frame::pure_mul(u, mr), frame::qmul(&[n0, n1, n2, n3], mr));
    [r[0], r[1], r[2], r[3], d[0], d[1], d[2], d[3]]
}

/// A joint's constant data in the canonical chart.
#[derive(Clone, Copy, Debug)]
struct JointFrame<T> {
    kind: JointKind,
    /// The placement `P`, classified by its zeros.
    placement: Placement<T>,
    /// The axis in the joint frame, classified.
    axis: Axis<T>,
    /// Prismatic motion: the placement, and the axis in the parent frame `R_P a`.
    dense: Frame<T>,
    moved_axis: [T; 3],
}

impl<T: Scalar> JointFrame<T> {
    /// `F P exp(q G)`: the joint's frame after its motion, from its parent's frame `F`, with
    /// `(c, s)` the cosine and sine of `q / 2` (unused by a prismatic joint).
    #[inline(always)]
    fn advance(&self, parent: &Frame<T>, q: T, c: T, s: T) -> Frame<T> {
        match self.kind {
            JointKind::Revolute => {
                let placed = self.placement.after(parent);
                Frame { r: self.axis.turned(&placed.r, c, s), t: placed.t }
            }
            JointKind::Prismatic => parent.compose(&Frame {
                r: self.dense.r,
                t: core::array::from_fn(|i| self.dense.t[i] + q * self.moved_axis[i]),
            }),
        }
    }
}

/// An arm model instantiated for the algebra `A`, with a base pose.
///
/// One kinematics pass composes the joint transforms in the canonical chart (rotation
/// quaternion and translation) and maps the frames, the end effector and each Jacobian column
/// into the algebra's coefficients by its chart. The Jacobian column of joint i is
/// `∂M/∂q_i = W_i M` (eq. 5 rewritten: `F_i G_i S_i = (F_i G_i F̃_i) M`), with `W_i` the joint's
/// world axis line `½(u + ε p × u)` (revolute) or `½ ε u` (prismatic): no suffix products.
/// [`Chain::new`] classifies every constant transform by its zeros (a placement about one
/// principal axis, a translation along one axis, a principal joint axis), so that each product
/// of the pass costs only the multiplications its non-zero terms need, with the same result as
/// the dense product.
///
/// ```
/// use cdts_algebra::MotorAlgebra;
/// use cdts_core::kinematics::Chain;
/// use cdts_core::robot::{panda, Pose};
/// use cdts_core::workcell::{DEFAULT_EE_FRAME, PANDA_READY};
/// use cdts_dq::DualQuaternion;
///
/// let chain = Chain::<DualQuaternion<f64>>::new(panda(DEFAULT_EE_FRAME)?, &Pose::identity());
/// let mut state = chain.state(); // reuse it: evaluation allocates nothing
/// chain.evaluate(&PANDA_READY, &mut state)?;
/// assert_eq!(state.jacobian.shape(), (8, 7));
/// assert_eq!(state.ee.coefficients(), chain.forward(&PANDA_READY)?.coefficients());
/// // Bad input is a typed error, not a panic or a NaN.
/// assert!(chain.forward(&[0.0; 6]).is_err() && chain.forward(&[f64::NAN; 7]).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug)]
pub struct Chain<A: MotorAlgebra> {
    model: ArmModel,
    base: A,
    base_frame: Frame<A::Scalar>,
    joints: Vec<JointFrame<A::Scalar>>,
    tip: Placement<A::Scalar>,
    backend: Backend,
    native: NativeChain<A>,
}

/// Everything one kinematics pass computes; reuse it across calls (no allocation).
#[derive(Clone, Debug)]
pub struct ChainState<A: MotorAlgebra> {
    /// The end-effector motor `M`.
    pub ee: A,
    /// The analytic Jacobian `∂M/∂q` (8 x n).
    pub jacobian: AnalyticJacobian<A::Scalar>,
    /// The joint frames `F_i` in the canonical chart (canonical backend; mapped into the
    /// algebra on request).
    canonical: Vec<Frame<A::Scalar>>,
    /// The joint frames `F_i` as motors of the algebra (native backend).
    frames: Vec<A>,
    /// The backend that filled this state.
    backend: Backend,
}

impl<A: MotorAlgebra> ChainState<A> {
    /// `F_i`: the world frame of joint i after its motion, as a motor of the algebra.
    pub fn frame(&self, i: usize) -> A {
        match self.backend {
            Backend::Native => self.frames[i],
            Backend::Canonical => A::from_canonical(&self.canonical[i].canonical()),
        }
    }

    /// Every joint frame, as motors of the algebra.
    pub fn frames(&self) -> impl Iterator<Item = A> + '_ {
        (0..self.dof()).map(|i| self.frame(i))
    }

    /// The backend that filled this state.
    pub fn backend(&self) -> Backend {
        self.backend
    }

    /// Rotation matrix and position of joint frame i.
    pub fn frame_rotation_translation(&self, i: usize) -> (Matrix3<A::Scalar>, Vector3<A::Scalar>) {
        if self.backend == Backend::Native {
            return self.frames[i].to_rotation_translation();
        }
        let f = &self.canonical[i];
        let q = UnitQuaternion::new_unchecked(Quaternion::new(f.r[0], f.r[1], f.r[2], f.r[3]));
        (q.to_rotation_matrix().into_inner(), Vector3::new(f.t[0], f.t[1], f.t[2]))
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.canonical.len()
    }
}

impl<A: MotorAlgebra> Chain<A> {
    /// Instantiates `model` for the algebra, with its root link at `base` in the world.
    pub fn new(model: ArmModel, base: &Pose) -> Self {
        let joints = model
            .joints
            .iter()
            .map(|j| {
                let dense = Frame::of(&j.placement);
                let a = [j.axis.x, j.axis.y, j.axis.z].map(lit);
                JointFrame {
                    kind: j.kind,
                    placement: Placement::new(&dense),
                    axis: Axis::classify(&a),
                    dense,
                    moved_axis: frame::rotate(&dense.r, &a),
                }
            })
            .collect();
        let tip = Placement::new(&Frame::of(&model.tip));
        let native = NativeChain::new(&model, base);
        Chain {
            base: motor_of::<A>(base),
            base_frame: Frame::of(base),
            tip,
            joints,
            model,
            backend: Backend::default(),
            native,
        }
    }

    /// The same chain, evaluated by `backend` ([`Backend::Canonical`] unless set).
    pub fn with_backend(mut self, backend: Backend) -> Self {
        self.backend = backend;
        self
    }

    /// The backend that evaluates this chain.
    pub fn backend(&self) -> Backend {
        self.backend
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
            ee: A::identity(),
            jacobian: AnalyticJacobian::zeros(n),
            canonical: vec![self.base_frame; n],
            frames: vec![self.base; n],
            backend: self.backend,
        }
    }

    /// Checks the configuration's length and values.
    pub fn check(&self, q: &[A::Scalar]) -> Result<(), KinematicsError> {
        if q.len() != self.dof() {
            return Err(KinematicsError::Dimension { expected: self.dof(), found: q.len() });
        }
        // 0 x is NaN exactly for NaN and ±∞: one branch for the whole configuration.
        let zero = nalgebra::zero::<A::Scalar>();
        if q.iter().fold(zero, |acc, &x| acc + zero * x) != zero {
            // The sum is NaN only if some value is not finite, so the search always finds one.
            let joint = q.iter().position(|x| !x.is_finite()).unwrap_or_default();
            return Err(KinematicsError::NonFinite { joint });
        }
        let limit = lit::<A::Scalar>(LENGTH_LIMIT);
        let prismatic = |(j, x): &(&crate::robot::Joint, &A::Scalar)| j.kind == JointKind::Prismatic && x.abs() > limit;
        match self.model.joints.iter().zip(q).enumerate().find(|(_, jx)| prismatic(jx)) {
            Some((joint, (_, &x))) => Err(KinematicsError::OutOfRange { joint, value: cdts_algebra::to_f64(x) }),
            None => Ok(()),
        }
    }

    /// Forward kinematics only: the end-effector motor.
    pub fn forward(&self, q: &[A::Scalar]) -> Result<A, KinematicsError> {
        self.check(q)?;
        if self.backend == Backend::Native {
            return Ok(self.native.forward(q));
        }
        let last = self.pass(q, |_, _| ());
        Ok(A::from_canonical(&self.tip.after(&last).canonical()))
    }

    /// The kinematics pass over a checked configuration: hands each joint frame to `visit` and
    /// returns the last. The half angles' sines and cosines are taken eight joints at a time
    /// (independent of the chain of products, and vectorised).
    #[inline(always)]
    fn pass(&self, q: &[A::Scalar], mut visit: impl FnMut(usize, &Frame<A::Scalar>)) -> Frame<A::Scalar> {
        let mut frame = self.base_frame;
        let one_half = lit::<A::Scalar>(0.5);
        for (chunk, (joints, q)) in self.joints.chunks(LANES).zip(q.chunks(LANES)).enumerate() {
            let mut half = [nalgebra::zero::<A::Scalar>(); LANES];
            for (h, &qi) in half.iter_mut().zip(q) {
                *h = one_half * qi;
            }
            let (sin, cos) = A::Scalar::sin_cos_lanes(&half);
            for (k, (joint, &qk)) in joints.iter().zip(q).enumerate() {
                frame = joint.advance(&frame, qk, cos[k], sin[k]);
                visit(chunk * LANES + k, &frame);
            }
        }
        frame
    }

    /// One kinematics pass: every joint frame, the end-effector motor and the analytic Jacobian.
    pub fn evaluate(&self, q: &[A::Scalar], state: &mut ChainState<A>) -> Result<(), KinematicsError> {
        self.check(q)?;
        state.backend = self.backend;
        if self.backend == Backend::Native {
            self.native.evaluate(q, state);
            return Ok(());
        }
        let last = self.pass(q, |i, frame| state.canonical[i] = *frame);
        let tip = self.tip.after(&last);
        let ee = tip.canonical();
        let (zero, one_half) = (nalgebra::zero::<A::Scalar>(), lit::<A::Scalar>(0.5));
        state.ee = A::from_canonical(&ee);
        let mr = [ee[0], ee[1], ee[2], ee[3]];
        let half_ee = tip.t.map(|v| one_half * v);
        let columns = state.jacobian.as_mut_slice();
        for (i, joint) in self.joints.iter().enumerate() {
            let f = &state.canonical[i];
            let c = joint_column(&joint.axis.half_moved(&f.r), &f.t, &half_ee, &mr);
            let c = match joint.kind {
                JointKind::Revolute => c,
                // ½ ε u M: the revolute column's real part moves to the dual part.
                JointKind::Prismatic => [zero, zero, zero, zero, c[0], c[1], c[2], c[3]],
            };
            // The chart map (as in space.rs) written in place: moved into a shared helper, the
            // compiler schedules this loop worse (CGA FK + Jacobian 151 -> 164 ns, measured).
            let out = &mut columns[8 * i..8 * (i + 1)];
            for r in 0..8 {
                out[A::CHART.index[r]] = cdts_algebra::chart::scale(1.0 / A::CHART.factor[r], c[r]);
            }
        }
        Ok(())
    }

    /// The spatial geometric Jacobian (Pinocchio's WORLD frame), rows `[v; w]`: the twist of
    /// the end effector expressed at the world origin, from an evaluated state.
    pub fn geometric_jacobian_world(&self, state: &ChainState<A>) -> Matrix6xX<A::Scalar> {
        let mut j = Matrix6xX::zeros(self.dof());
        for (i, joint) in self.model.joints.iter().enumerate() {
            let (rot, p) = state.frame_rotation_translation(i);
            let axis = rot * joint.axis.into_inner().map(lit::<A::Scalar>);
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
    pub fn geometric_jacobian_local_world_aligned(&self, state: &ChainState<A>) -> Matrix6xX<A::Scalar> {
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
