//! The native kinematics pass: eq. 4 and 5 in the algebra's own terms, written once, with each
//! product reduced to the blades its operands have.
//!
//! `M = B Π_i P_i exp(q_i G_i) E` with the algebra's own exp and product. The pass carries each
//! joint frame as the algebra's own translator and rotor, `F = (1 + τ) R`
//! ([`cdts_algebra::factored`]): CGA's `T R`, the dual quaternions' `(1 + ½ ε t) r`, PGA's
//! translator and rotor. When the model is built, every constant motor is made with the
//! algebra's own exp (a placement is `exp(G_t) exp(G_r)`) and classified by its non-zero blades
//! in the algebra's own basis: a rotor `α + β e_k` (a rotation about a principal axis) or
//! general, and a translation by its few translation blades. A joint about a principal axis
//! moves by `cos ½q + sin ½q Ĝ` with `Ĝ = σ e_k` one blade (the closed form of the algebra's exp
//! for a generator squaring to -1, checked against it when the model is built); a prismatic one
//! by `1 + q ρ e_k`. So a rotation touches the rotor alone (8 multiplications), a translation
//! adds `β R e_k R̃` to `τ`, and the motor `R + τ R` is formed once, at the end. The products run
//! only over the terms the algebra's blade table [`MotorAlgebra::PRODUCTS`] gives those blades
//! ([`cdts_algebra::sparse`]), so each algebra's pass is its own sparse code.
//!
//! The Jacobian column (eq. 5) is `∂M/∂q_i = F_i Ġ_i F̃_i M = W_i M`: the joint's world line
//! `W_i = T_i (R_i Ġ_i R̃_i) T̃_i` (the rate's blade turned by the rotor, then moved by the
//! translator) times the end effector. A skew joint axis takes the algebra's exp, factored.

use super::composed::joint_generator;
use super::{AnalyticJacobian, OwnArm};
use crate::robot::{ArmModel, JointKind, Pose};
use cdts_algebra::factored;
use cdts_algebra::sparse::{self, line_slots};
use cdts_algebra::{lit, Coefficients, Generator, LogConvention, MotorAlgebra, MotorChart, RigidMotion, Scalar};
use nalgebra::{one, zero, ComplexField, Matrix3, Vector3};

/// Joints processed together: the half angles' sines and cosines.
const LANES: usize = 8;

type Coeffs<A> = [<A as RigidMotion>::Scalar; 8];

/// A joint frame `F = (1 + τ) R` of the native pass, in the algebra's own blades: the rotor
/// `R` (rotor slots) and the translator's bivector `τ` (translation slots)
/// ([`cdts_algebra::factored`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NativeFrame<T> {
    rotor: [T; 8],
    tau: [T; 8],
}

impl<T: Scalar> NativeFrame<T> {
    fn of<A: MotorAlgebra<Scalar = T>>(m: &A) -> Self {
        let (tau, rotor) = factored::split::<A>(&coeffs(m));
        NativeFrame { rotor, tau }
    }

    /// The motor `R + τ R`.
    #[inline(always)]
    fn motor<A: MotorAlgebra<Scalar = T>>(&self) -> A {
        from_coeffs(&factored::compose::<A>(&self.tau, &self.rotor))
    }

    /// `F (1 + β e_slot)`: the translation moved by the rotor and added, `τ + β R e_slot R̃`.
    #[inline(always)]
    fn translated<A: MotorAlgebra<Scalar = T>>(&self, slot: u8, beta: T) -> Self {
        let moved = factored::rotor_sandwich::<A>(&self.rotor, slot, beta);
        let t = const { factored::translation_slots(&A::PRODUCTS) };
        let tau = core::array::from_fn(|k| if t & (1 << k) != 0 { self.tau[k] + moved[k] } else { self.tau[k] });
        NativeFrame { rotor: self.rotor, tau }
    }

    /// `F (α + β e_slot)`: a rotation about a principal axis, on the rotor alone.
    #[inline(always)]
    fn rotated<A: MotorAlgebra<Scalar = T>>(&self, slot: u8, alpha: T, beta: T) -> Self {
        let rotor = const { factored::rotor_slots(&A::PRODUCTS) };
        NativeFrame { rotor: sparse::binomial::<A>(&self.rotor, slot, alpha, beta, rotor), tau: self.tau }
    }

    /// `F (1 + τ') R'` for any constant or joint motion in its factors.
    #[inline(always)]
    fn times<A: MotorAlgebra<Scalar = T>>(&self, translation: &Blades<T>, rotation: &Rotation<T>) -> Self {
        let mut f = *self;
        translation.for_each(|slot, beta| f = f.translated::<A>(slot, beta));
        match *rotation {
            Rotation::Identity => f,
            Rotation::Axis { slot, alpha, beta } => f.rotated::<A>(slot, alpha, beta),
            Rotation::General(r) => NativeFrame { rotor: factored::rotor_product::<A>(&f.rotor, &r), tau: f.tau },
        }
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

/// An element by its non-zero blades (at most six: a line), found when the model is built.
#[derive(Clone, Copy, Debug)]
struct Blades<T> {
    slots: [u8; 6],
    values: [T; 6],
    len: u8,
}

impl<T: Scalar> Blades<T> {
    /// The non-zero coefficients of `c` in the slots `mask`.
    fn of(c: &[T; 8], mask: u8) -> Self {
        let mut blades = Blades { slots: [0; 6], values: [zero(); 6], len: 0 };
        for (k, &x) in c.iter().enumerate() {
            if mask & (1 << k) != 0 && x != zero::<T>() {
                let n = blades.len as usize;
                (blades.slots[n], blades.values[n]) = (k as u8, x);
                blades.len += 1;
            }
        }
        blades
    }

    /// Calls `f(slot, value)` for each blade; one blade (the common case) without a loop.
    #[inline(always)]
    fn for_each(&self, mut f: impl FnMut(u8, T)) {
        match self.len {
            0 => {}
            1 => f(self.slots[0], self.values[0]),
            n => (0..n as usize).for_each(|i| f(self.slots[i], self.values[i])),
        }
    }

    fn single(&self) -> Option<(u8, T)> {
        (self.len == 1).then(|| (self.slots[0], self.values[0]))
    }
}

/// A constant rotor by its non-zero blades.
#[derive(Clone, Copy, Debug)]
enum Rotation<T> {
    Identity,
    /// `α + β e_slot`: a rotation about a principal axis.
    Axis {
        slot: u8,
        alpha: T,
        beta: T,
    },
    General([T; 8]),
}

impl<T: Scalar> Rotation<T> {
    fn classify<A: MotorAlgebra<Scalar = T>>(r: &[T; 8]) -> Self {
        let s = const { cdts_algebra::own::scalar_slot(&A::PRODUCTS) };
        let bivector = Blades::of(r, const { cdts_algebra::own::rotation_slots(&A::PRODUCTS) });
        match (bivector.len, r[s] == one::<T>()) {
            (0, true) => Rotation::Identity,
            (1, _) => Rotation::Axis { slot: bivector.slots[0], alpha: r[s], beta: bivector.values[0] },
            _ => Rotation::General(*r),
        }
    }

    fn is_general(&self) -> bool {
        matches!(self, Rotation::General(_))
    }
}

/// A constant transform `P = exp(G_t) exp(G_r)` (translation after rotation), in its factors.
#[derive(Clone, Copy, Debug)]
struct Placement<T> {
    translation: Blades<T>,
    rotation: Rotation<T>,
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

impl<T: Scalar> Placement<T> {
    fn new<A: MotorAlgebra<Scalar = T>>(pose: &Pose) -> Self {
        let (t, r) = factors_of::<A>(pose);
        let (tau, _) = factored::split::<A>(&coeffs(&t));
        let (_, rotor) = factored::split::<A>(&coeffs(&r));
        Placement {
            translation: Blades::of(&tau, const { factored::translation_slots(&A::PRODUCTS) }),
            rotation: Rotation::classify::<A>(&rotor),
        }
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

/// A joint: its placement, its motion and its rate `Ġ = ∂exp(q G)/∂q` at 0 (a line).
#[derive(Clone, Debug)]
struct NativeJoint<A: MotorAlgebra> {
    placement: Placement<A::Scalar>,
    motion: Motion<A>,
    rate: Blades<A::Scalar>,
}

/// An arm's constant motors and joints in the algebra `A`, classified by their blades.
#[derive(Clone, Debug)]
pub struct NativeArm<A: MotorAlgebra> {
    base: NativeFrame<A::Scalar>,
    joints: Vec<NativeJoint<A>>,
    tip: Placement<A::Scalar>,
}

impl<A: MotorAlgebra> Motion<A> {
    /// The closed form for a one-blade rate, if the algebra's exp agrees with it at a test
    /// angle (else the exp itself).
    fn new(kind: JointKind, generator: Generator<A::Scalar>, rate: &Blades<A::Scalar>) -> Self {
        let general = Motion::Exp { generator };
        let Some((slot, beta)) = rate.single() else { return general };
        let closed = match kind {
            JointKind::Revolute => Motion::Turn { slot, sign: beta + beta },
            JointKind::Prismatic => Motion::Slide { slot, rate: beta },
        };
        let q = lit::<A::Scalar>(0.7);
        let exact = A::exp(&(generator * q), LogConvention::Decoupled).coefficients();
        let identity = NativeFrame::of(&A::exp(&Generator::zeros(), LogConvention::Decoupled));
        let mine = closed.apply(&identity, q, (q * lit(0.5)).cos(), (q * lit(0.5)).sin()).motor::<A>();
        if (exact - mine.coefficients()).amax() <= lit(1e-14) {
            closed
        } else {
            general
        }
    }

    /// `F exp(q G)`, with `(c, s)` the cosine and sine of `q / 2`.
    #[inline(always)]
    fn apply(&self, f: &NativeFrame<A::Scalar>, q: A::Scalar, c: A::Scalar, s: A::Scalar) -> NativeFrame<A::Scalar> {
        match *self {
            Motion::Turn { slot, sign } => f.rotated::<A>(slot, c, sign * s),
            Motion::Slide { slot, rate } => f.translated::<A>(slot, q * rate),
            Motion::Exp { generator } => {
                let motion = NativeFrame::of(&A::exp(&(generator * reduced(q)), LogConvention::Decoupled));
                let translation = Blades::of(&motion.tau, const { factored::translation_slots(&A::PRODUCTS) });
                f.times::<A>(&translation, &Rotation::General(motion.rotor))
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

impl<A: MotorAlgebra> NativeJoint<A> {
    fn new(joint: &crate::robot::Joint, at_identity: &cdts_algebra::ExpJacobian<A::Scalar>) -> Self {
        let generator = joint_generator::<A>(joint.kind, &joint.axis);
        // Ġ = J_exp(0) G: the algebra's own exp Jacobian at the identity.
        let rate = coeffs(&A::from_coefficients(&(at_identity * generator)));
        let rate = Blades::of(&rate, const { line_slots(&A::PRODUCTS) });
        NativeJoint {
            placement: Placement::new::<A>(&joint.placement),
            motion: Motion::new(joint.kind, generator, &rate),
            rate,
        }
    }

    /// The joint's world line `W = F Ġ F̃`: `Ġ`'s blades moved by the rotor (`R e_k R̃`), then
    /// by the translator.
    #[inline(always)]
    fn world_line(&self, frame: &NativeFrame<A::Scalar>) -> Coeffs<A> {
        let turned = match self.rate.single() {
            Some((slot, beta)) => factored::rotor_sandwich::<A>(&frame.rotor, slot, beta),
            None => {
                let mut sum = [zero::<A::Scalar>(); 8];
                self.rate.for_each(|slot, beta| {
                    let moved = factored::rotor_sandwich::<A>(&frame.rotor, slot, beta);
                    sum = core::array::from_fn(|k| sum[k] + moved[k]);
                });
                sum
            }
        };
        factored::translate_line::<A>(&frame.tau, &turned)
    }

    /// eq. 5's column `W M`.
    #[inline(always)]
    fn column(world_line: &Coeffs<A>, ee: &Coeffs<A>) -> Coeffs<A> {
        sparse::product_on::<A>(world_line, ee, const { line_slots(&A::PRODUCTS) }, !0, !0)
    }
}

impl<A: MotorAlgebra> NativeArm<A> {
    fn build(model: &ArmModel, base: &Pose) -> Self {
        let (_, at_identity) = A::exp_with_jacobian(&Generator::zeros(), LogConvention::Decoupled);
        let joints = model.joints.iter().map(|j| NativeJoint::new(j, &at_identity)).collect();
        let (t, r) = factors_of::<A>(base);
        NativeArm { base: NativeFrame::of(&t.compose(&r)), joints, tip: Placement::new::<A>(&model.tip) }
    }

    /// `F_i = F_{i-1} P_i exp(q_i G_i)` for every joint (into `visit`), and the end effector.
    /// The half angles' sines and cosines are taken eight joints at a time (vectorised).
    #[inline(always)]
    fn pass(&self, q: &[A::Scalar], mut visit: impl FnMut(usize, &NativeFrame<A::Scalar>)) -> NativeFrame<A::Scalar> {
        let mut frame = self.base;
        let one_half = lit::<A::Scalar>(0.5);
        for (chunk, (joints, q)) in self.joints.chunks(LANES).zip(q.chunks(LANES)).enumerate() {
            let mut half = [zero::<A::Scalar>(); LANES];
            for (h, &qi) in half.iter_mut().zip(q) {
                *h = one_half * qi;
            }
            let (sin, cos) = A::Scalar::sin_cos_lanes(&half);
            for (k, (joint, &qk)) in joints.iter().zip(q).enumerate() {
                let placed = frame.times::<A>(&joint.placement.translation, &joint.placement.rotation);
                frame = joint.motion.apply(&placed, qk, cos[k], sin[k]);
                visit(chunk * LANES + k, &frame);
            }
        }
        frame.times::<A>(&self.tip.translation, &self.tip.rotation)
    }

    /// The number of placements and joints that take a general rotor product or the algebra's
    /// exp (zero for the built-in Panda: every placement rotation and joint axis is principal).
    pub fn general_count(&self) -> usize {
        let joints = self.joints.iter().map(|j| {
            usize::from(j.placement.rotation.is_general()) + usize::from(matches!(j.motion, Motion::Exp { .. }))
        });
        joints.sum::<usize>() + usize::from(self.tip.rotation.is_general())
    }
}

impl<A: MotorAlgebra> OwnArm<A> for NativeArm<A> {
    type Frame = NativeFrame<A::Scalar>;

    fn new(model: &ArmModel, base: &Pose) -> Self {
        NativeArm::build(model, base)
    }

    fn base_frame(&self) -> Self::Frame {
        self.base
    }

    #[inline]
    fn forward(&self, q: &[A::Scalar]) -> A {
        self.pass(q, |_, _| ()).motor()
    }

    #[inline]
    fn evaluate(&self, q: &[A::Scalar], frames: &mut [Self::Frame], jacobian: &mut AnalyticJacobian<A::Scalar>) -> A {
        let arm = self;
        let ee = coeffs(&arm.pass(q, |i, f| frames[i] = *f).motor::<A>());
        let columns = jacobian.as_mut_slice();
        for (i, joint) in arm.joints.iter().enumerate() {
            // eq. 5: ∂M/∂q_i = F_i Ġ_i F̃_i M.
            let column = NativeJoint::<A>::column(&joint.world_line(&frames[i]), &ee);
            columns[8 * i..8 * (i + 1)].copy_from_slice(&column);
        }
        from_coeffs(&ee)
    }

    /// The pass with `J̇` (`super::blade_rates`): each world line parked in `J̇`'s column on the
    /// way up, the rates on the way down.
    fn evaluate_rates(
        &self,
        q: &[A::Scalar],
        dq: &[A::Scalar],
        frames: &mut [Self::Frame],
        jacobian: &mut AnalyticJacobian<A::Scalar>,
        jacobian_dot: &mut AnalyticJacobian<A::Scalar>,
    ) -> Option<(A, A)> {
        let ee = coeffs(&self.pass(q, |i, f| frames[i] = *f).motor::<A>());
        let mut v = [zero::<A::Scalar>(); 8];
        for (i, joint) in self.joints.iter().enumerate() {
            let world_line = joint.world_line(&frames[i]);
            jacobian.as_mut_slice()[8 * i..8 * (i + 1)].copy_from_slice(&NativeJoint::<A>::column(&world_line, &ee));
            jacobian_dot.as_mut_slice()[8 * i..8 * (i + 1)].copy_from_slice(&world_line);
            for (v, w) in v.iter_mut().zip(world_line) {
                *v += dq[i] * w;
            }
        }
        let rate = super::blade_rates::rates_from_lines::<A>(jacobian, dq, &v, jacobian_dot);
        Some((from_coeffs(&ee), rate))
    }

    fn motor(frame: &Self::Frame) -> A {
        frame.motor()
    }

    fn rotation_translation(frame: &Self::Frame) -> (Matrix3<A::Scalar>, Vector3<A::Scalar>) {
        frame.motor::<A>().to_rotation_translation()
    }
}
