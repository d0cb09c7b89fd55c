//! The native kinematics pass: eq. 4 and 5 in the algebra's own terms, written once, with each
//! product reduced to the blades its operands have.
//!
//! `M = B Π_i P_i exp(q_i G_i) E` with the algebra's own exp and product. When the model is
//! built, every constant motor is made with the algebra's own exp (a placement is
//! `exp(G_t) exp(G_r)`: CGA's translator times rotor, the dual quaternions' `(1 + ½ ε t) r`) and
//! classified by its non-zero coefficients in the algebra's own basis: `α + β e_k` (a rotation
//! about a principal axis), `1 + β e_k` (a translation along one), or dense. A joint about a
//! principal axis moves by `cos ½q + sin ½q Ĝ` with `Ĝ = σ e_k` one blade (the closed form of the
//! algebra's exp for a generator squaring to -1, checked against it when the model is built); a
//! prismatic one by `1 + q ρ e_k`. The products then run only over the terms the algebra's blade
//! table [`MotorAlgebra::PRODUCTS`] gives those blades ([`cdts_algebra::sparse`]), so each
//! algebra's pass is its own sparse code.
//!
//! The Jacobian column (eq. 5) is `∂M/∂q_i = F_i Ġ_i F̃_i M = W_i M`: the joint's world line
//! `W_i = ρ [F_i e_k F̃_i]` (only its line slots) times the end effector. Anything outside these
//! shapes (a skew joint axis, a general placement rotation) takes the dense product and exp.

use super::{AnalyticJacobian, KinematicsBackend};
use crate::robot::{ArmModel, JointKind, Pose};
use cdts_algebra::sparse::{self, line_slots};
use cdts_algebra::{lit, Coefficients, Generator, LogConvention, MotorAlgebra, MotorChart, Native, Scalar};
use nalgebra::{one, zero, ComplexField, Matrix3, Vector3};

/// Joints processed together: the half angles' sines and cosines.
const LANES: usize = 8;

type Coeffs<A> = [<A as MotorAlgebra>::Scalar; 8];

/// A constant motor by its non-zero coefficients in the algebra's own basis.
#[derive(Clone, Copy, Debug)]
enum Factor<A: MotorAlgebra> {
    Identity,
    /// `1 + β e_slot` (a translation along a principal axis).
    Unit {
        slot: u8,
        beta: A::Scalar,
    },
    /// `α + β e_slot` (a rotation about a principal axis).
    Binomial {
        slot: u8,
        alpha: A::Scalar,
        beta: A::Scalar,
    },
    Dense(A),
}

impl<A: MotorAlgebra> Factor<A> {
    fn classify(m: &A) -> Self {
        let (c, s) = (m.coefficients(), const { cdts_algebra::own::scalar_slot(&A::PRODUCTS) });
        let others: Vec<usize> = (0..8).filter(|&k| k != s && c[k] != zero::<A::Scalar>()).collect();
        match others[..] {
            [] if c[s] == one::<A::Scalar>() => Factor::Identity,
            [k] if c[s] == one::<A::Scalar>() => Factor::Unit { slot: k as u8, beta: c[k] },
            [k] => Factor::Binomial { slot: k as u8, alpha: c[s], beta: c[k] },
            _ => Factor::Dense(*m),
        }
    }

    /// `x · self`.
    #[inline(always)]
    fn right_of(&self, x: &Coeffs<A>) -> Coeffs<A> {
        match *self {
            Factor::Identity => *x,
            Factor::Unit { slot, beta } => sparse::unit_binomial::<A>(x, slot, beta),
            Factor::Binomial { slot, alpha, beta } => sparse::binomial::<A>(x, slot, alpha, beta),
            Factor::Dense(m) => coeffs(&from_coeffs::<A>(x).compose(&m)),
        }
    }

    fn is_dense(&self) -> bool {
        matches!(self, Factor::Dense(_))
    }
}

#[inline(always)]
fn coeffs<A: MotorAlgebra>(m: &A) -> Coeffs<A> {
    m.coefficients().into()
}

#[inline(always)]
fn from_coeffs<A: MotorAlgebra>(c: &Coeffs<A>) -> A {
    A::from_coefficients(&Coefficients::from(*c))
}

/// A constant transform `P = exp(G_t) exp(G_r)` (translation after rotation), factored.
#[derive(Clone, Copy, Debug)]
struct Placement<A: MotorAlgebra> {
    translation: Factor<A>,
    rotation: Factor<A>,
}

/// The algebra's own exp of the canonical generator `[a; b]` (`a` half the rotation vector, `b`
/// half the translation): how the model's poses become motors.
fn exp_of<A: MotorAlgebra>(a: &Vector3<f64>, b: &Vector3<f64>) -> A {
    let canonical = Generator::from([a.x, a.y, a.z, b.x, b.y, b.z].map(lit::<A::Scalar>));
    A::exp(&A::GENERATOR_CHART.from_canonical(&canonical), LogConvention::Decoupled)
}

/// A pose as the algebra's own motor `exp(G_t) exp(G_r)`, in its two factors. The rotation
/// vector is the quaternion's own, `2 atan2(|v|, w) v/|v|` (up to 2π), so that the motor has the
/// quaternion's sign: `q` and `-q` are one rotation but two motors, and the canonical pass keeps
/// the one given.
fn factors_of<A: MotorAlgebra>(pose: &Pose) -> (A, A) {
    let q = pose.rotation.quaternion();
    let (v, n) = (q.imag(), q.imag().norm());
    let rotation_vector = if n > 0.0 { v * (2.0 * n.atan2(q.w) / n) } else { Vector3::zeros() };
    let zero = Vector3::zeros();
    let rotation = exp_of::<A>(&(rotation_vector * 0.5), &zero);
    // A full turn (q = -1) has no rotation vector: its motor is the identity's negative.
    let rotation = if n == 0.0 && q.w < 0.0 { A::from_coefficients(&-rotation.coefficients()) } else { rotation };
    (exp_of::<A>(&zero, &(pose.translation * 0.5)), rotation)
}

impl<A: MotorAlgebra> Placement<A> {
    fn new(pose: &Pose) -> Self {
        let (t, r) = factors_of::<A>(pose);
        let (translation, rotation) = (Factor::classify(&t), Factor::classify(&r));
        if translation.is_dense() || rotation.is_dense() {
            // One dense product instead of two.
            return Placement { translation: Factor::Identity, rotation: Factor::Dense(t.compose(&r)) };
        }
        Placement { translation, rotation }
    }

    /// `x P`.
    #[inline(always)]
    fn right_of(&self, x: &Coeffs<A>) -> Coeffs<A> {
        self.rotation.right_of(&self.translation.right_of(x))
    }
}

/// How a joint moves its frame.
#[derive(Clone, Copy, Debug)]
enum Motion<A: MotorAlgebra> {
    /// `cos ½q + sin ½q · sign e_slot`: a revolute joint about a principal axis.
    Turn { slot: u8, sign: A::Scalar },
    /// `1 + q rate e_slot`: a prismatic joint along a principal axis.
    Slide { slot: u8, rate: A::Scalar },
    /// `exp(q G)`: any other axis, by the algebra's exp.
    Exp { generator: Generator<A::Scalar> },
}

/// A joint: its placement, its motion and its rate `Ġ = ∂exp(q G)/∂q` at 0.
#[derive(Clone, Debug)]
struct NativeJoint<A: MotorAlgebra> {
    placement: Placement<A>,
    motion: Motion<A>,
    /// `Ġ` as one blade `rate e_slot` (principal axes), or dense.
    rate: Factor<A>,
}

/// An arm's constant motors and joints in the algebra `A`, classified by their blades.
#[derive(Clone, Debug)]
pub struct NativeArm<A: MotorAlgebra> {
    base: A,
    joints: Vec<NativeJoint<A>>,
    tip: Placement<A>,
}

/// The unit joint generator in the algebra's coordinates: a rotation about the joint axis
/// through the joint frame's origin (`a = ½ axis` in the canonical chart) or a translation
/// along it (`b = ½ axis`).
fn joint_generator<A: MotorAlgebra>(kind: JointKind, axis: &Vector3<f64>) -> Generator<A::Scalar> {
    let h = (axis * 0.5).map(lit::<A::Scalar>);
    let z = lit(0.0);
    let canonical = match kind {
        JointKind::Revolute => Generator::from([h.x, h.y, h.z, z, z, z]),
        JointKind::Prismatic => Generator::from([z, z, z, h.x, h.y, h.z]),
    };
    A::GENERATOR_CHART.from_canonical(&canonical)
}

impl<A: MotorAlgebra> Motion<A> {
    /// The closed form for a one-blade rate, if the algebra's exp agrees with it at a test
    /// angle (else the exp itself).
    fn new(kind: JointKind, generator: Generator<A::Scalar>, rate: &Factor<A>) -> Self {
        let general = Motion::Exp { generator };
        let (slot, beta) = match *rate {
            Factor::Binomial { slot, alpha, beta } if alpha == zero::<A::Scalar>() => (slot, beta),
            _ => return general,
        };
        let closed = match kind {
            JointKind::Revolute => Motion::Turn { slot, sign: beta + beta },
            JointKind::Prismatic => Motion::Slide { slot, rate: beta },
        };
        let q = lit::<A::Scalar>(0.7);
        let exact = A::exp(&(generator * q), LogConvention::Decoupled).coefficients();
        let mine = Coefficients::from(closed.apply(
            &coeffs(&A::exp(&Generator::zeros(), LogConvention::Decoupled)),
            q,
            (q * lit(0.5)).cos(),
            (q * lit(0.5)).sin(),
        ));
        if (exact - mine).amax() <= lit(1e-14) {
            closed
        } else {
            general
        }
    }

    /// `x exp(q G)`, with `(c, s)` the cosine and sine of `q / 2`.
    #[inline(always)]
    fn apply(&self, x: &Coeffs<A>, q: A::Scalar, c: A::Scalar, s: A::Scalar) -> Coeffs<A> {
        match *self {
            Motion::Turn { slot, sign } => sparse::binomial::<A>(x, slot, c, sign * s),
            Motion::Slide { slot, rate } => sparse::unit_binomial::<A>(x, slot, q * rate),
            Motion::Exp { generator } => {
                coeffs(&from_coeffs::<A>(x).compose(&A::exp(&(generator * reduced(q)), LogConvention::Decoupled)))
            }
        }
    }
}

/// The joint value with the same motor and a bounded generator, for the dense exp: a revolute
/// angle beyond ±4π is taken to `2 atan2(sin ½q, cos ½q)` in (-2π, 2π] (the double cover kept,
/// the generator's square never overflowing); prismatic values are bounded by the chain's check.
#[inline(always)]
fn reduced<T: Scalar>(q: T) -> T {
    if q.abs() <= lit::<T>(4.0 * std::f64::consts::PI) {
        return q;
    }
    let (sin, cos) = (q * lit::<T>(0.5)).sin_cos();
    sin.atan2(cos) * lit::<T>(2.0)
}

/// A raw element `e` as a [`Factor`] with a zero scalar (a joint's rate).
fn rate_factor<A: MotorAlgebra>(rate: &A) -> Factor<A> {
    let c = rate.coefficients();
    let nonzero: Vec<usize> = (0..8).filter(|&k| c[k] != zero::<A::Scalar>()).collect();
    match nonzero[..] {
        [k] => Factor::Binomial { slot: k as u8, alpha: zero::<A::Scalar>(), beta: c[k] },
        _ => Factor::Dense(*rate),
    }
}

impl<A: MotorAlgebra> NativeJoint<A> {
    fn new(joint: &crate::robot::Joint, at_identity: &cdts_algebra::ExpJacobian<A::Scalar>) -> Self {
        let generator = joint_generator::<A>(joint.kind, &joint.axis);
        // Ġ = J_exp(0) G: the algebra's own exp Jacobian at the identity.
        let rate = rate_factor(&A::from_coefficients(&(at_identity * generator)));
        NativeJoint {
            placement: Placement::new(&joint.placement),
            motion: Motion::new(joint.kind, generator, &rate),
            rate,
        }
    }

    /// eq. 5's column `Ġ`-sandwich: `W M` with `W = F Ġ F̃` the joint's world line.
    #[inline(always)]
    fn column(&self, frame: &Coeffs<A>, ee: &Coeffs<A>) -> Coeffs<A> {
        let line = const { line_slots(&A::PRODUCTS) };
        let reverse = coeffs(&from_coeffs::<A>(frame).reverse());
        let world_line = match self.rate {
            Factor::Binomial { slot, beta, .. } => {
                sparse::blade_sandwich_line::<A>(frame, slot, &reverse).map(|w| w * beta)
            }
            Factor::Dense(rate) => coeffs(&from_coeffs::<A>(frame).compose(&rate).compose(&from_coeffs(&reverse))),
            _ => [zero::<A::Scalar>(); 8],
        };
        sparse::product_on::<A>(&world_line, ee, line, !0, !0)
    }
}

impl<A: MotorAlgebra> NativeArm<A> {
    fn new(model: &ArmModel, base: &Pose) -> Self {
        let (_, at_identity) = A::exp_with_jacobian(&Generator::zeros(), LogConvention::Decoupled);
        let joints = model.joints.iter().map(|j| NativeJoint::new(j, &at_identity)).collect();
        let (t, r) = factors_of::<A>(base);
        NativeArm { base: t.compose(&r), joints, tip: Placement::new(&model.tip) }
    }

    /// `F_i = F_{i-1} P_i exp(q_i G_i)` for every joint (into `visit`), and the end effector.
    /// The half angles' sines and cosines are taken eight joints at a time (vectorised).
    #[inline(always)]
    fn pass(&self, q: &[A::Scalar], mut visit: impl FnMut(usize, &Coeffs<A>)) -> Coeffs<A> {
        let mut frame = coeffs(&self.base);
        let one_half = lit::<A::Scalar>(0.5);
        for (chunk, (joints, q)) in self.joints.chunks(LANES).zip(q.chunks(LANES)).enumerate() {
            let mut half = [zero::<A::Scalar>(); LANES];
            for (h, &qi) in half.iter_mut().zip(q) {
                *h = one_half * qi;
            }
            let (sin, cos) = A::Scalar::sin_cos_lanes(&half);
            for (k, (joint, &qk)) in joints.iter().zip(q).enumerate() {
                frame = joint.motion.apply(&joint.placement.right_of(&frame), qk, cos[k], sin[k]);
                visit(chunk * LANES + k, &frame);
            }
        }
        self.tip.right_of(&frame)
    }

    /// The number of constant factors and joints that take the dense product (zero for the
    /// built-in Panda: every placement and joint axis is principal).
    pub fn dense_count(&self) -> usize {
        let placement = |p: &Placement<A>| usize::from(p.translation.is_dense() || p.rotation.is_dense());
        self.joints
            .iter()
            .map(|j| placement(&j.placement) + usize::from(matches!(j.motion, Motion::Exp { .. })))
            .sum::<usize>()
            + placement(&self.tip)
    }
}

impl KinematicsBackend for Native {
    type Arm<A: MotorAlgebra> = NativeArm<A>;
    type Frame<A: MotorAlgebra> = A;

    fn arm<A: MotorAlgebra>(model: &ArmModel, base: &Pose) -> Self::Arm<A> {
        NativeArm::new(model, base)
    }

    fn base_frame<A: MotorAlgebra>(arm: &Self::Arm<A>) -> A {
        arm.base
    }

    #[inline]
    fn forward<A: MotorAlgebra>(arm: &Self::Arm<A>, q: &[A::Scalar]) -> A {
        from_coeffs(&arm.pass(q, |_, _| ()))
    }

    #[inline]
    fn evaluate<A: MotorAlgebra>(
        arm: &Self::Arm<A>,
        q: &[A::Scalar],
        frames: &mut [A],
        jacobian: &mut AnalyticJacobian<A::Scalar>,
    ) -> A {
        let ee = arm.pass(q, |i, f| frames[i] = from_coeffs(f));
        let columns = jacobian.as_mut_slice();
        for (i, joint) in arm.joints.iter().enumerate() {
            // eq. 5: ∂M/∂q_i = F_i Ġ_i F̃_i M.
            let column = joint.column(&coeffs(&frames[i]), &ee);
            columns[8 * i..8 * (i + 1)].copy_from_slice(&column);
        }
        from_coeffs(&ee)
    }

    fn motor<A: MotorAlgebra>(frame: &A) -> A {
        *frame
    }

    fn rotation_translation<A: MotorAlgebra>(frame: &A) -> (Matrix3<A::Scalar>, Vector3<A::Scalar>) {
        frame.to_rotation_translation()
    }
}
