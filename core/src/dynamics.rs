//! Rigid-body dynamics of a chain, generic over the motor algebra: the link placements are the
//! joint frames of one kinematics pass ([`Chain::evaluate`], motors), twists and wrenches are
//! spatial 6-vectors `[ω; v]` / `[n; f]` in world axes (Featherstone's Plücker coordinates),
//! about the origin of the first joint's frame rather than the world origin. Joint torques,
//! the mass matrix and forward dynamics do not depend on where the arm stands, but spatial
//! inertias about a far point do (`m |c|²` at 10⁶ m is 10¹² times the link's own inertia, and
//! the mass matrix loses twelve digits to cancellation); about the first joint every position is
//! the arm's own size, and the results are the same at 1 km or 1000 km as at the origin.
//!
//! - [`Dynamics::rnea`] — inverse dynamics `τ = M(q) q̈ + C(q, q̇) q̇ + g(q)` (recursive
//!   Newton-Euler, gravity as a base acceleration);
//! - [`Dynamics::mass_matrix`] — `M(q)` by the composite-rigid-body algorithm;
//! - [`Dynamics::gravity_torque`] — `g(q)`;
//! - [`Dynamics::forward`] — `q̈ = M⁻¹ (τ - C q̇ - g)` (mass matrix and Cholesky).
//!
//! Everything runs on a reusable [`DynamicsState`]: no allocation.

use crate::kinematics::OwnKinematics;
use crate::kinematics::{Chain, ChainState, KinematicsBackend, KinematicsError};
use crate::robot::{ArmModel, JointKind, Pose};
use cdts_algebra::{MotorChart, Native};
use nalgebra::{DMatrix, Matrix3, Vector3};
use std::fmt;

mod closed_chain;
pub use closed_chain::{Baumgarte, ClosedChain, ClosedChainError, ClosedChainState, Plate, PlateState};

/// Why a dynamics computation failed.
#[derive(Clone, Debug, PartialEq)]
pub enum DynamicsError {
    /// A joint vector was refused (length, NaN or infinite value).
    Kinematics(KinematicsError),
    /// An output buffer has the wrong size.
    Output {
        /// Expected length (rows).
        expected: usize,
        /// Found.
        found: usize,
    },
    /// The mass matrix is singular to working precision: its Cholesky pivot at `joint` is
    /// below `n ε` times its largest diagonal entry, or below the smallest normal number (a joint
    /// that moves no mass, or moves only a subnormal one).
    MassMatrix {
        /// The joint whose pivot vanished.
        joint: usize,
        /// The pivot `M_kk - Σ L_kp²`.
        pivot: f64,
        /// The largest diagonal entry of M.
        largest: f64,
    },
    /// A result would not be finite: the inputs (velocities, accelerations, torques, gravity)
    /// are beyond what double precision can answer.
    NotFinite {
        /// `"tau"`, `"mass matrix"`, `"ddq"`.
        quantity: &'static str,
    },
    /// A body index beyond the chain's bodies.
    Body {
        /// The index asked for.
        body: usize,
        /// How many bodies the chain has (one per joint).
        bodies: usize,
    },
}

impl fmt::Display for DynamicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DynamicsError::Kinematics(e) => write!(f, "{e}"),
            DynamicsError::Output { expected, found } => write!(f, "output of size {found}, expected {expected}"),
            DynamicsError::Body { body, bodies } => {
                write!(f, "body {body} does not exist: the chain has {bodies} bodies")
            }
            DynamicsError::MassMatrix { joint, pivot, largest } => write!(
                f,
                "the mass matrix is singular to working precision at joint {joint} (Cholesky pivot {pivot:e}, \
                 largest diagonal entry {largest:e}): a joint moves no mass"
            ),
            DynamicsError::NotFinite { quantity } => {
                write!(f, "{quantity} is not finite: the inputs are beyond what double precision can answer")
            }
        }
    }
}

impl std::error::Error for DynamicsError {}

impl From<KinematicsError> for DynamicsError {
    fn from(e: KinematicsError) -> Self {
        DynamicsError::Kinematics(e)
    }
}

/// Standard gravity, `-9.81 z`.
pub const GRAVITY: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

/// A spatial inertia about the world origin: mass, first moment `m c`, rotational inertia
/// about the origin `I_c + m (|c|² 1 - c cᵀ)`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct SpatialInertia {
    mass: f64,
    moment: Vector3<f64>,
    rotational: Matrix3<f64>,
}

impl SpatialInertia {
    const ZERO: SpatialInertia = SpatialInertia {
        mass: 0.0,
        moment: Vector3::new(0.0, 0.0, 0.0),
        rotational: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };

    /// `I [ω; v] = [I_O ω + h × v; m v - h × ω]`.
    #[inline]
    fn apply(&self, w: &Vector3<f64>, v: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        (self.rotational * w + self.moment.cross(v), v * self.mass - self.moment.cross(w))
    }

    fn add(&mut self, other: &SpatialInertia) {
        self.mass += other.mass;
        self.moment += other.moment;
        self.rotational += other.rotational;
    }
}

/// A chain with its mass properties and gravity.
#[derive(Clone, Debug)]
pub struct Dynamics<A: OwnKinematics<Scalar = f64>, B: KinematicsBackend = Native> {
    chain: Chain<A, B>,
    /// Gravity in the world (default [`GRAVITY`]).
    pub gravity: Vector3<f64>,
}

/// The reusable workspace of [`Dynamics`].
#[derive(Clone, Debug)]
pub struct DynamicsState<A: OwnKinematics<Scalar = f64>, B: KinematicsBackend = Native> {
    /// The kinematics pass (frames, end effector, analytic Jacobian).
    pub kinematics: ChainState<A, B>,
    axes: Vec<(Vector3<f64>, Vector3<f64>)>,
    bodies: Vec<SpatialInertia>,
    composite: Vec<SpatialInertia>,
    velocity: Vec<(Vector3<f64>, Vector3<f64>)>,
    force: Vec<(Vector3<f64>, Vector3<f64>)>,
    mass: DMatrix<f64>,
    bias: Vec<f64>,
    /// The last body's spatial acceleration `[α; a_O]` of the last RNEA pass (gravity included
    /// as the base's acceleration).
    tip_acceleration: (Vector3<f64>, Vector3<f64>),
}

/// `[ω1; v1] ×m [ω2; v2] = [ω1 × ω2; ω1 × v2 + v1 × ω2]`.
#[inline]
fn cross_motion(a: &(Vector3<f64>, Vector3<f64>), b: &(Vector3<f64>, Vector3<f64>)) -> (Vector3<f64>, Vector3<f64>) {
    (a.0.cross(&b.0), a.0.cross(&b.1) + a.1.cross(&b.0))
}

/// `[ω; v] ×* [n; f] = [ω × n + v × f; ω × f]`.
#[inline]
fn cross_force(a: &(Vector3<f64>, Vector3<f64>), f: &(Vector3<f64>, Vector3<f64>)) -> (Vector3<f64>, Vector3<f64>) {
    (a.0.cross(&f.0) + a.1.cross(&f.1), a.0.cross(&f.1))
}

#[inline]
fn dot(a: &(Vector3<f64>, Vector3<f64>), f: &(Vector3<f64>, Vector3<f64>)) -> f64 {
    a.0.dot(&f.0) + a.1.dot(&f.1)
}

fn all_finite(x: &[f64], quantity: &'static str) -> Result<(), DynamicsError> {
    match x.iter().all(|v| v.is_finite()) {
        true => Ok(()),
        false => Err(DynamicsError::NotFinite { quantity }),
    }
}

/// Solves `M x = b` in place (`b` becomes `x`) with the workspace's one Cholesky factorisation
/// ([`cdts_solvers::linalg::cholesky_upper`]), from the upper triangle of `m`. A pivot below
/// `n ε` times the largest diagonal entry (or the smallest normal number) is a singular mass
/// matrix to working precision.
fn cholesky_solve_upper(m: &mut DMatrix<f64>, b: &mut [f64]) -> Result<(), DynamicsError> {
    let n = m.nrows();
    let largest = (0..n).map(|k| m[(k, k)]).fold(0.0_f64, f64::max);
    let threshold = (n as f64 * f64::EPSILON * largest).max(f64::MIN_POSITIVE);
    cdts_solvers::linalg::cholesky_upper(m, threshold).map_err(|e| DynamicsError::MassMatrix {
        joint: e.index,
        pivot: e.pivot,
        largest,
    })?;
    cdts_solvers::linalg::cholesky_upper_solve(m, b);
    Ok(())
}

impl<A: OwnKinematics<Scalar = f64>, B: KinematicsBackend> Dynamics<A, B> {
    /// The dynamics of `model` with its root at `base`, under [`GRAVITY`] (in world axes).
    ///
    /// The chain is placed with its first joint's frame at the origin, keeping every rotation:
    /// the base and the placement before the first joint (a URDF's fixed root joint) contribute
    /// their orientation, which turns gravity, and not their translation, which changes nothing
    /// but the digits (module documentation).
    pub fn new(mut model: ArmModel, base: &Pose) -> Self {
        if let Some(first) = model.joints.first_mut() {
            first.placement.translation = Vector3::zeros();
        }
        let oriented = Pose { rotation: base.rotation, translation: Vector3::zeros() };
        Dynamics { chain: Chain::new(model, &oriented), gravity: GRAVITY }
    }

    /// The same dynamics with the kinematics pass of the backend `C`.
    pub fn with_backend<C: KinematicsBackend>(self) -> Dynamics<A, C> {
        Dynamics { chain: self.chain.with_backend(), gravity: self.gravity }
    }

    /// The kinematic chain the dynamics runs on: the arm's, in world axes, its first joint's
    /// frame at the origin ([`Dynamics::new`]).
    pub fn chain(&self) -> &Chain<A, B> {
        &self.chain
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.chain.dof()
    }

    /// A workspace.
    pub fn state(&self) -> DynamicsState<A, B> {
        let n = self.dof();
        DynamicsState {
            kinematics: self.chain.state(),
            axes: vec![(Vector3::zeros(), Vector3::zeros()); n],
            bodies: vec![SpatialInertia::ZERO; n],
            composite: vec![SpatialInertia::ZERO; n],
            velocity: vec![(Vector3::zeros(), Vector3::zeros()); n],
            force: vec![(Vector3::zeros(), Vector3::zeros()); n],
            mass: DMatrix::zeros(n, n),
            bias: vec![0.0; n],
            tip_acceleration: (Vector3::zeros(), Vector3::zeros()),
        }
    }

    /// A joint vector of the right length with finite values.
    fn check(&self, x: &[f64]) -> Result<(), DynamicsError> {
        if x.len() != self.dof() {
            return Err(KinematicsError::Dimension { expected: self.dof(), found: x.len() }.into());
        }
        match x.iter().position(|v| !v.is_finite()) {
            Some(joint) => Err(KinematicsError::NonFinite { joint }.into()),
            None => Ok(()),
        }
    }

    fn check_output(&self, len: usize) -> Result<(), DynamicsError> {
        if len == self.dof() {
            Ok(())
        } else {
            Err(DynamicsError::Output { expected: self.dof(), found: len })
        }
    }

    /// One kinematics pass, then the joint motion subspaces `S_i` and body inertias in the world.
    fn placements(&self, q: &[f64], s: &mut DynamicsState<A, B>) -> Result<(), KinematicsError> {
        self.chain.evaluate(q, &mut s.kinematics)?;
        for (i, joint) in self.chain.model().joints.iter().enumerate() {
            let (r, p) = s.kinematics.frame_rotation_translation(i);
            let axis = r * joint.axis.into_inner();
            // S = [a; p × a] for a revolute joint (the velocity of the point at the origin), [0; a] prismatic.
            s.axes[i] = match joint.kind {
                JointKind::Revolute => (axis, p.cross(&axis)),
                JointKind::Prismatic => (Vector3::zeros(), axis),
            };
            s.bodies[i] = match &joint.inertial {
                Some(b) => {
                    let c = r * b.com + p;
                    let ic = r * b.inertia * r.transpose();
                    SpatialInertia {
                        mass: b.mass,
                        moment: c * b.mass,
                        rotational: ic + (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * b.mass,
                    }
                }
                None => SpatialInertia::ZERO,
            };
        }
        Ok(())
    }

    /// RNEA on evaluated placements, with gravity scaled by `with_gravity` (0 or 1).
    fn rnea_placed(&self, v: &[f64], a: &[f64], with_gravity: f64, s: &mut DynamicsState<A, B>, tau: &mut [f64]) {
        let n = self.dof();
        // Gravity as an acceleration of the base: A_0 = [0; -g].
        let mut vel = (Vector3::zeros(), Vector3::zeros());
        let mut acc = (Vector3::zeros(), -self.gravity * with_gravity);
        for i in 0..n {
            let si = s.axes[i];
            vel = (vel.0 + si.0 * v[i], vel.1 + si.1 * v[i]);
            // Ṡ_i q̇_i = V_i ×m S_i q̇_i.
            let c = cross_motion(&vel, &si);
            acc = (acc.0 + si.0 * a[i] + c.0 * v[i], acc.1 + si.1 * a[i] + c.1 * v[i]);
            s.velocity[i] = vel;
            let body = &s.bodies[i];
            let ia = body.apply(&acc.0, &acc.1);
            let iv = body.apply(&vel.0, &vel.1);
            let gyro = cross_force(&vel, &iv);
            s.force[i] = (ia.0 + gyro.0, ia.1 + gyro.1);
        }
        s.tip_acceleration = acc;
        for i in (0..n).rev() {
            tau[i] = dot(&s.axes[i], &s.force[i]);
            if i > 0 {
                let f = s.force[i];
                s.force[i - 1].0 += f.0;
                s.force[i - 1].1 += f.1;
            }
        }
    }

    /// Inverse dynamics: `τ = M(q) a + C(q, v) v + g(q)` into `tau`.
    pub fn rnea(
        &self,
        q: &[f64],
        v: &[f64],
        a: &[f64],
        s: &mut DynamicsState<A, B>,
        tau: &mut [f64],
    ) -> Result<(), DynamicsError> {
        self.check(q)?;
        self.check(v)?;
        self.check(a)?;
        self.check_output(tau.len())?;
        self.placements(q, s)?;
        self.rnea_placed(v, a, 1.0, s, tau);
        all_finite(tau, "tau")
    }

    /// The gravity torque `g(q)` into `tau`.
    pub fn gravity_torque(&self, q: &[f64], s: &mut DynamicsState<A, B>, tau: &mut [f64]) -> Result<(), DynamicsError> {
        self.check(q)?;
        self.check_output(tau.len())?;
        self.placements(q, s)?;
        // Zero velocity and acceleration: the bias buffer is all zeros between uses.
        let zeros = std::mem::take(&mut s.bias);
        self.rnea_placed(&zeros, &zeros, 1.0, s, tau);
        s.bias = zeros;
        all_finite(tau, "gravity torque")
    }

    /// CRBA on evaluated placements: the upper triangle of `s.mass` (column j holds
    /// `M_ij = S_iᵀ IC_j S_j` for i ≤ j, the subtree of the later joint; contiguous in memory).
    fn mass_placed(&self, s: &mut DynamicsState<A, B>) {
        let n = self.dof();
        let mut acc = SpatialInertia::ZERO;
        for i in (0..n).rev() {
            acc.add(&s.bodies[i]);
            s.composite[i] = acc;
        }
        for j in 0..n {
            let f = s.composite[j].apply(&s.axes[j].0, &s.axes[j].1);
            for i in 0..=j {
                s.mass[(i, j)] = dot(&s.axes[i], &f);
            }
        }
    }

    /// The joint-space mass matrix `M(q)` (n x n) into `out`.
    pub fn mass_matrix(
        &self,
        q: &[f64],
        s: &mut DynamicsState<A, B>,
        out: &mut DMatrix<f64>,
    ) -> Result<(), DynamicsError> {
        self.check(q)?;
        if out.shape() != (self.dof(), self.dof()) {
            return Err(DynamicsError::Output { expected: self.dof(), found: out.nrows() });
        }
        self.placements(q, s)?;
        self.mass_placed(s);
        let n = self.dof();
        for j in 0..n {
            for i in 0..j {
                out[(i, j)] = s.mass[(i, j)];
                out[(j, i)] = s.mass[(i, j)];
            }
            out[(j, j)] = s.mass[(j, j)];
        }
        all_finite(out.as_slice(), "mass matrix")
    }

    /// Forward dynamics: `q̈ = M⁻¹ (τ - C v - g)` into `ddq`, with one kinematics pass.
    pub fn forward(
        &self,
        q: &[f64],
        v: &[f64],
        tau: &[f64],
        s: &mut DynamicsState<A, B>,
        ddq: &mut [f64],
    ) -> Result<(), DynamicsError> {
        self.check(q)?;
        self.check(v)?;
        self.check(tau)?;
        self.check_output(ddq.len())?;
        self.placements(q, s)?;
        let n = self.dof();
        // Bias C v + g: RNEA with zero acceleration (ddq as the zero vector, then as the output).
        ddq.iter_mut().for_each(|x| *x = 0.0);
        let mut bias = std::mem::take(&mut s.bias);
        self.rnea_placed(v, ddq, 1.0, s, &mut bias);
        self.mass_placed(s);
        for i in 0..n {
            ddq[i] = tau[i] - bias[i];
        }
        bias.iter_mut().for_each(|x| *x = 0.0);
        s.bias = bias;
        all_finite(ddq, "tau - C v - g")?;
        cholesky_solve_upper(&mut s.mass, ddq)?;
        all_finite(ddq, "ddq")
    }

    /// The joint torques of an external force `force` (N, world axes) applied at the end
    /// effector of the last evaluated state: `τ = J_vᵀ f` with `J_v` the end-effector point's
    /// velocity Jacobian (independent of the reference point, which is the first joint's).
    pub fn external_torque(
        &self,
        s: &DynamicsState<A, B>,
        force: &Vector3<f64>,
        tau: &mut [f64],
    ) -> Result<(), DynamicsError> {
        self.check_output(tau.len())?;
        if !force.iter().all(|f| f.is_finite()) {
            return Err(DynamicsError::NotFinite { quantity: "force" });
        }
        let p = s.kinematics.ee.translation();
        for (i, axis) in s.axes.iter().enumerate() {
            // Velocity of the point p for S_i: v_o + ω × p.
            let vp = axis.1 + axis.0.cross(&p);
            tau[i] = vp.dot(force);
        }
        all_finite(tau, "external torque")
    }

    /// The joint torques of an external force `force` (N, world axes) applied at `point` of
    /// body `body` (the body moved by joint `body`, `point` in that joint's frame) of the last
    /// evaluated state: `τ_i = (v_o,i + ω_i × p)·f` for the joints `i ≤ body`, zero after it
    /// (MuJoCo's `xfrc_applied` at a body's centre of mass, for `point` its `com`).
    pub fn body_force_torque(
        &self,
        s: &DynamicsState<A, B>,
        body: usize,
        point: &Vector3<f64>,
        force: &Vector3<f64>,
        tau: &mut [f64],
    ) -> Result<(), DynamicsError> {
        self.check_output(tau.len())?;
        if body >= self.dof() {
            return Err(DynamicsError::Body { body, bodies: self.dof() });
        }
        if !force.iter().chain(point.iter()).all(|f| f.is_finite()) {
            return Err(DynamicsError::NotFinite { quantity: "force" });
        }
        let (rotation, origin) = s.kinematics.frame(body).to_rotation_translation();
        let p = origin + rotation * point;
        for (i, (t, axis)) in tau.iter_mut().zip(&s.axes).enumerate() {
            *t = if i <= body { (axis.1 + axis.0.cross(&p)).dot(force) } else { 0.0 };
        }
        all_finite(tau, "external torque")
    }

    /// The joint torques of an external wrench (`force` in N and `moment` in N m, world axes)
    /// applied at the end-effector point of the last evaluated state: `τ = J_vᵀ f + J_ωᵀ n`.
    pub fn external_wrench_torque(
        &self,
        s: &DynamicsState<A, B>,
        force: &Vector3<f64>,
        moment: &Vector3<f64>,
        tau: &mut [f64],
    ) -> Result<(), DynamicsError> {
        if !moment.iter().all(|f| f.is_finite()) {
            return Err(DynamicsError::NotFinite { quantity: "moment" });
        }
        self.external_torque(s, force, tau)?;
        for (t, axis) in tau.iter_mut().zip(&s.axes) {
            *t += axis.0.dot(moment);
        }
        all_finite(tau, "external torque")
    }
}
