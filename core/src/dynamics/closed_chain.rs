//! Two arms holding one rigid plate: closed-chain forward dynamics.
//!
//! The plate is a free body (centre of mass `c`, rotation `R`, velocity `v_c`, angular
//! velocity `ω`, all in world axes) welded to each end effector at a grasp placement `G_k` (the
//! hand's frame in the plate's frame, translation `t_k`). Each weld is a 6-D constraint, written
//! at the weld point in world axes with the rows `[v; ω]` of the arm's LOCAL_WORLD_ALIGNED
//! Jacobian `J_k`, `r_k = R t_k`:
//!
//! ```text
//!   J_k q̈_k + J̇_k q̇_k = a_c + α × r_k + ω × (ω × r_k),      (angular rows: α)
//! ```
//!
//! that is `J_c a = γ` for `a = [q̈1; q̈2; a_c; α]`, `J_c = [[J1, 0, -G1], [0, J2, -G2]]`,
//! `G_k = [[1, -[r_k]×], [0, 1]]`, with Baumgarte's `-K_d ė - K_p e` added to `γ` ([`Baumgarte`]).
//! Forward dynamics is the KKT system `M a + h = τ + J_cᵀ λ`, `J_c a = γ`, solved by the Schur
//! complement of the block-diagonal `M` (each arm's mass matrix, factored by its Cholesky; the
//! plate's `m 1` and `I_w = R I Rᵀ`):
//!
//! ```text
//!   a_free = M⁻¹ (τ - h),   S = J_c M⁻¹ J_cᵀ (12 x 12),   λ = S⁻¹ (γ - J_c a_free),   a = a_free + M⁻¹ J_cᵀ λ,
//! ```
//!
//! `S` factored by the same Cholesky. `λ_k = [f_k; n_k]` is the wrench the plate exerts on hand
//! `k` at its weld point (world axes); the plate feels `-λ_k`. `J̇_k q̇_k` is the arm's own RNEA
//! pass (the last body's bias acceleration, turned from Featherstone's spatial acceleration into
//! the weld point's classical one): no second kinematics pass.

use super::{Dynamics, DynamicsError, DynamicsState};
use crate::kinematics::KinematicsBackend;
use crate::kinematics::OwnKinematics;
use crate::robot::{ArmModel, Pose};
use cdts_algebra::{MotorChart, Native};
use nalgebra::{DMatrix, Matrix3, Matrix6, Matrix6xX, UnitQuaternion, Vector3, Vector6};
use std::fmt;

/// The plate's mass properties: mass (kg) and rotational inertia about its centre of mass in
/// its own axes (kg m²).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plate {
    /// Mass (kg).
    pub mass: f64,
    /// Inertia about the centre of mass, plate axes (kg m²).
    pub inertia: Matrix3<f64>,
}

impl Plate {
    /// A uniform box of `mass` and edge lengths `size` (m): `I = m/12 diag(b² + c², a² + c², a² + b²)`.
    pub fn cuboid(mass: f64, size: Vector3<f64>) -> Plate {
        let [a, b, c] = [size.x * size.x, size.y * size.y, size.z * size.z];
        Plate { mass, inertia: Matrix3::from_diagonal(&Vector3::new(b + c, a + c, a + b)) * (mass / 12.0) }
    }
}

/// Baumgarte stabilisation of the welds: `ë = -K_d ė - K_p e` replaces `ë = 0`, so that a drift
/// of the closure (integration error) decays. Zero gains give the exact constraint dynamics.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Baumgarte {
    /// `K_p` (1/s²), on the position and orientation error.
    pub position: f64,
    /// `K_d` (1/s), on the velocity error.
    pub velocity: f64,
}

/// The plate's state: pose of its centre of mass and its velocity, in world axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlateState {
    /// Centre of mass (m).
    pub position: Vector3<f64>,
    /// Orientation.
    pub rotation: UnitQuaternion<f64>,
    /// Velocity of the centre of mass (m/s).
    pub velocity: Vector3<f64>,
    /// Angular velocity (rad/s).
    pub angular_velocity: Vector3<f64>,
}

/// Why a closed-chain computation failed.
#[derive(Clone, Debug, PartialEq)]
pub enum ClosedChainError {
    /// An arm's dynamics refused its part (which arm, 0 or 1).
    Arm {
        /// 0 or 1.
        arm: usize,
        /// Why.
        error: DynamicsError,
    },
    /// The plate's state or mass properties are not finite, or its mass or inertia not
    /// positive definite.
    Plate(&'static str),
    /// A result would not be finite (inputs beyond what double precision can answer).
    NotFinite,
    /// `q`, `v` or `tau` has the wrong length (both arms' joints).
    Dimension {
        /// `"q"`, `"v"` or `"tau"`.
        quantity: &'static str,
        /// Expected length.
        expected: usize,
        /// Found.
        found: usize,
    },
    /// The welds' Schur complement `J_c M⁻¹ J_cᵀ` is singular to working precision: an arm at a
    /// singularity cannot follow every motion of the plate.
    Constraints {
        /// The Cholesky pivot that vanished (0..12).
        index: usize,
    },
    /// An arm index other than 0 or 1.
    ArmIndex {
        /// The index given.
        found: usize,
    },
}

impl fmt::Display for ClosedChainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ClosedChainError::Arm { arm, error } => write!(f, "arm {}: {error}", arm + 1),
            ClosedChainError::Plate(what) => write!(f, "plate: {what}"),
            ClosedChainError::NotFinite => write!(f, "the closed-chain accelerations are not finite: the inputs are beyond what double precision can answer"),
            ClosedChainError::Dimension { quantity, expected, found } => {
                write!(f, "{quantity} has {found} values, expected {expected} (both arms' joints)")
            }
            ClosedChainError::Constraints { index } => write!(
                f,
                "the welds' Schur complement is singular (pivot {index}): an arm is at a singularity and cannot follow the plate"
            ),
            ClosedChainError::ArmIndex { found } => write!(f, "arm: expected 0 or 1, found {found}"),
        }
    }
}

impl std::error::Error for ClosedChainError {}

/// `arm` if it names one of the two arms.
fn arm_index(arm: usize) -> Result<usize, ClosedChainError> {
    match arm {
        0 | 1 => Ok(arm),
        found => Err(ClosedChainError::ArmIndex { found }),
    }
}

/// Two arms and a plate welded to both end effectors.
#[derive(Clone, Debug)]
pub struct ClosedChain<A: OwnKinematics<Scalar = f64>, B: KinematicsBackend = Native> {
    arms: [Dynamics<A, B>; 2],
    /// Each arm's dynamics origin (its first joint) in the world.
    origins: [Vector3<f64>; 2],
    /// The plate's mass properties.
    pub plate: Plate,
    /// Each hand's frame in the plate's frame (origin at the centre of mass).
    pub grasps: [Pose; 2],
    /// The welds' stabilisation (default: none, the exact constraint).
    pub baumgarte: Baumgarte,
}

/// One arm's part of a closed-chain evaluation.
#[derive(Clone, Debug)]
struct ArmPart<A: OwnKinematics<Scalar = f64>, B: KinematicsBackend> {
    dynamics: DynamicsState<A, B>,
    /// `q̈` without the welds, then with them.
    ddq: Vec<f64>,
    /// `J_k` at the weld point (6 x n).
    jacobian: Matrix6xX<f64>,
    /// `M_k⁻¹ J_kᵀ` (n x 6).
    coupling: DMatrix<f64>,
    /// The weld point's classical acceleration at `q̈ = 0`, `J̇_k q̇_k`, and its velocity `J_k q̇_k`.
    drift: Vector6<f64>,
    velocity: Vector6<f64>,
    /// Hand position (world) and rotation.
    position: Vector3<f64>,
    rotation: Matrix3<f64>,
}

/// The workspace and results of [`ClosedChain::forward`]; reuse it (no allocation).
#[derive(Clone, Debug)]
pub struct ClosedChainState<A: OwnKinematics<Scalar = f64>, B: KinematicsBackend = Native> {
    parts: [ArmPart<A, B>; 2],
    schur: DMatrix<f64>,
    multipliers: Vec<f64>,
    /// `q̈ = [q̈1; q̈2]`.
    pub ddq: Vec<f64>,
    /// The plate's centre-of-mass acceleration (m/s², world).
    pub plate_acceleration: Vector3<f64>,
    /// The plate's angular acceleration (rad/s², world).
    pub plate_angular_acceleration: Vector3<f64>,
    /// `λ_k = [f; n]`: the wrench (N, N m) the plate exerts on hand k at its weld point, world
    /// axes.
    pub weld_wrench: [Vector6<f64>; 2],
    /// The welds' closure error `e_k = [p_hand - p_weld; rotation vector of R_hand R_weldᵀ]`.
    pub weld_error: [Vector6<f64>; 2],
    /// Its rate `ė_k` (hand minus plate, at the weld point).
    pub weld_rate_error: [Vector6<f64>; 2],
}

fn skew(r: &Vector3<f64>) -> Matrix3<f64> {
    r.cross_matrix()
}

/// The rotation vector of a rotation matrix near the identity (`2 atan2(|v|, w) v / |v|` of its
/// quaternion, in the hemisphere `w ≥ 0`; `2 v` below rounding), finite at the identity.
fn rotation_vector(r: &Matrix3<f64>) -> Vector3<f64> {
    // A product of rotation matrices: orthonormal to rounding, so the closed form suffices.
    let q = UnitQuaternion::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(*r));
    let (w, v) = if q.w < 0.0 { (-q.w, -q.imag()) } else { (q.w, q.imag()) };
    let n = v.norm();
    if n < 1e-150 {
        v * 2.0
    } else {
        v * (2.0 * n.atan2(w) / n)
    }
}

/// `[a; b]` as one 6-vector.
fn stack(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// `G = [[1, -[r]×], [0, 1]]`: the plate's `[a_c; α]` to the weld point's `[a; α]`.
fn weld_map(r: &Vector3<f64>) -> Matrix6<f64> {
    let mut g = Matrix6::identity();
    g.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-skew(r)));
    g
}

impl<A: OwnKinematics<Scalar = f64>, B: KinematicsBackend> ClosedChain<A, B> {
    /// Two arms on their bases and a plate held at `grasps` (each hand's frame in the plate's).
    pub fn new(arms: [(ArmModel, Pose); 2], plate: Plate, grasps: [Pose; 2]) -> Self {
        let origin = |(model, base): &(ArmModel, Pose)| {
            let first = model.joints.first().map_or(Vector3::zeros(), |j| j.placement.translation);
            base.translation + base.rotation * first
        };
        let origins = [origin(&arms[0]), origin(&arms[1])];
        let [(m1, b1), (m2, b2)] = arms;
        let dynamics =
            [Dynamics::<A>::new(m1, &b1).with_backend::<B>(), Dynamics::<A>::new(m2, &b2).with_backend::<B>()];
        ClosedChain { arms: dynamics, origins, plate, grasps, baumgarte: Baumgarte::default() }
    }

    /// Gravity (world), for both arms and the plate.
    pub fn set_gravity(&mut self, gravity: Vector3<f64>) {
        self.arms.iter_mut().for_each(|a| a.gravity = gravity);
    }

    /// Gravity (world).
    pub fn gravity(&self) -> Vector3<f64> {
        self.arms[0].gravity
    }

    /// The two arms' dynamics.
    pub fn arms(&self) -> &[Dynamics<A, B>; 2] {
        &self.arms
    }

    /// Total number of joints.
    pub fn dof(&self) -> usize {
        self.arms[0].dof() + self.arms[1].dof()
    }

    /// A workspace.
    pub fn state(&self) -> ClosedChainState<A, B> {
        let part = |d: &Dynamics<A, B>| ArmPart {
            dynamics: d.state(),
            ddq: vec![0.0; d.dof()],
            jacobian: Matrix6xX::zeros(d.dof()),
            coupling: DMatrix::zeros(d.dof(), 6),
            drift: Vector6::zeros(),
            velocity: Vector6::zeros(),
            position: Vector3::zeros(),
            rotation: Matrix3::identity(),
        };
        ClosedChainState {
            parts: [part(&self.arms[0]), part(&self.arms[1])],
            schur: DMatrix::zeros(12, 12),
            multipliers: vec![0.0; 12],
            ddq: vec![0.0; self.dof()],
            plate_acceleration: Vector3::zeros(),
            plate_angular_acceleration: Vector3::zeros(),
            weld_wrench: [Vector6::zeros(); 2],
            weld_error: [Vector6::zeros(); 2],
            weld_rate_error: [Vector6::zeros(); 2],
        }
    }

    /// The plate's pose that hand `arm` (0 or 1) holds at `q` (the closure: `X = H_k G_k⁻¹`).
    pub fn plate_pose(&self, arm: usize, q_arm: &[f64]) -> Result<Pose, ClosedChainError> {
        let k = arm_index(arm)?;
        let m = self.arms[k].chain().forward(q_arm).map_err(|e| ClosedChainError::Arm { arm: k, error: e.into() })?;
        let (r, t) = m.to_rotation_translation();
        let hand = Pose {
            rotation: UnitQuaternion::from_matrix_eps(&r, 1e-15, 64, UnitQuaternion::identity()),
            translation: t + self.origins[k],
        };
        let g = &self.grasps[k];
        let rotation = hand.rotation * g.rotation.inverse();
        Ok(Pose { rotation, translation: hand.translation - rotation * g.translation })
    }

    /// The plate's state that hand `arm` (0 or 1) holds at `q_arm`, moving with it at `v_arm`:
    /// [`plate_pose`](Self::plate_pose), the hand's angular velocity, and its centre's velocity
    /// `v_c = v_hand + ω × (c - p_hand)`. This is a state that satisfies that hand's weld.
    pub fn plate_state(&self, arm: usize, q_arm: &[f64], v_arm: &[f64]) -> Result<PlateState, ClosedChainError> {
        let k = arm_index(arm)?;
        let fail = |e: crate::kinematics::KinematicsError| ClosedChainError::Arm { arm: k, error: e.into() };
        let chain = self.arms[k].chain();
        crate::kinematics::check_velocity(v_arm, q_arm.len()).map_err(fail)?;
        let mut state = chain.state();
        chain.evaluate(q_arm, &mut state).map_err(fail)?;
        let twist = crate::kinematics::twist_jacobian(
            &state.ee,
            &state.jacobian,
            crate::kinematics::TwistFrame::LocalWorldAligned,
        ) * nalgebra::DVector::from_column_slice(v_arm);
        let pose = self.plate_pose(k, q_arm)?;
        let hand = state.ee.translation() + self.origins[k];
        let (v_hand, omega) = (twist.fixed_rows::<3>(0).into_owned(), twist.fixed_rows::<3>(3).into_owned());
        let velocity = v_hand + omega.cross(&(pose.translation - hand));
        let plate =
            PlateState { position: pose.translation, rotation: pose.rotation, velocity, angular_velocity: omega };
        match plate.velocity.iter().chain(plate.angular_velocity.iter()).all(|x| x.is_finite()) {
            true => Ok(plate),
            false => Err(ClosedChainError::NotFinite),
        }
    }

    /// Arm `k`'s free acceleration, Jacobian at the weld point, `M⁻¹ Jᵀ` and the weld point's
    /// drift acceleration and velocity.
    fn arm_part(
        &self,
        k: usize,
        q: &[f64],
        v: &[f64],
        tau: &[f64],
        p: &mut ArmPart<A, B>,
    ) -> Result<(), DynamicsError> {
        let dynamics = &self.arms[k];
        dynamics.forward(q, v, tau, &mut p.dynamics, &mut p.ddq)?;
        let s = &p.dynamics;
        let (rotation, point) = s.kinematics.ee.to_rotation_translation();
        // LOCAL_WORLD_ALIGNED at the weld point: v = p_i × a + a × p, ω = a.
        for (i, (a, m)) in s.axes.iter().enumerate() {
            let column = Vector6::new(0.0, 0.0, 0.0, a.x, a.y, a.z);
            p.jacobian.set_column(i, &column);
            p.jacobian.fixed_view_mut::<3, 1>(0, i).copy_from(&(m + a.cross(&point)));
        }
        // J̇ q̇: the last body's bias acceleration (gravity removed), from spatial to classical.
        let (alpha, a_origin) = (s.tip_acceleration.0, s.tip_acceleration.1 + dynamics.gravity);
        let (omega, v_origin) = s.velocity[dynamics.dof() - 1];
        let v_point = v_origin + omega.cross(&point);
        let a_point = a_origin + alpha.cross(&point) + omega.cross(&v_point);
        p.drift = Vector6::new(a_point.x, a_point.y, a_point.z, alpha.x, alpha.y, alpha.z);
        p.velocity = Vector6::new(v_point.x, v_point.y, v_point.z, omega.x, omega.y, omega.z);
        p.position = point + self.origins[k];
        p.rotation = rotation;
        // M⁻¹ Jᵀ with the factored mass matrix, the six rows of J solved together.
        for row in 0..6 {
            for (c, j) in p.coupling.column_mut(row).iter_mut().zip(p.jacobian.row(row).iter()) {
                *c = *j;
            }
        }
        cdts_solvers::linalg::cholesky_upper_solve_columns(&s.mass, &mut p.coupling);
        Ok(())
    }

    fn check_plate(&self, plate: &PlateState) -> Result<(), ClosedChainError> {
        let finite = plate.position.iter().chain(plate.velocity.iter()).chain(plate.angular_velocity.iter());
        if !finite.chain(plate.rotation.coords.iter()).all(|x| x.is_finite()) {
            return Err(ClosedChainError::Plate("state is not finite"));
        }
        let p = &self.plate;
        if !(p.mass.is_finite() && p.mass > 0.0)
            || p.inertia.cholesky().is_none()
            || !p.inertia.iter().all(|x| x.is_finite())
        {
            return Err(ClosedChainError::Plate("mass and inertia must be finite and positive definite"));
        }
        Ok(())
    }

    /// The plate's `M_p⁻¹ = diag(1/m, I_w⁻¹)` and free acceleration under an external wrench
    /// `[f; n]` at its centre, `[g + f/m; I_w⁻¹ (n - ω × I_w ω)]`.
    fn plate_terms(
        &self,
        plate: &PlateState,
        load: &Vector6<f64>,
    ) -> Result<(Matrix6<f64>, Vector6<f64>), ClosedChainError> {
        let r = plate.rotation.to_rotation_matrix().into_inner();
        let inertia = r * self.plate.inertia * r.transpose();
        let inverse = inertia.try_inverse().ok_or(ClosedChainError::Plate("inertia is singular"))?;
        let omega = plate.angular_velocity;
        let mut plate_inverse = Matrix6::zeros();
        plate_inverse.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() / self.plate.mass));
        plate_inverse.fixed_view_mut::<3, 3>(3, 3).copy_from(&inverse);
        let (force, moment) = (load.fixed_rows::<3>(0), load.fixed_rows::<3>(3));
        let alpha = inverse * (moment - omega.cross(&(inertia * omega)));
        Ok((plate_inverse, stack(&(self.gravity() + force / self.plate.mass), &alpha)))
    }

    /// Weld k's map `G_k`, its errors `e_k`, `ė_k` (into `s`) and its row of `γ - J_c a_free`.
    fn weld_row(
        &self,
        k: usize,
        plate: &PlateState,
        plate_free: &Vector6<f64>,
        s: &mut ClosedChainState<A, B>,
    ) -> (Matrix6<f64>, Vector6<f64>) {
        let (part, grasp, omega) = (&s.parts[k], &self.grasps[k], plate.angular_velocity);
        let r = plate.rotation * grasp.translation;
        let weld_rotation = (plate.rotation * grasp.rotation).to_rotation_matrix().into_inner();
        let e = stack(
            &(part.position - (plate.position + r)),
            &rotation_vector(&(part.rotation * weld_rotation.transpose())),
        );
        let e_rate = part.velocity - stack(&(plate.velocity + omega.cross(&r)), &omega);
        // γ_k = [ω × (ω × r_k); 0] - J̇_k q̇_k - K_d ė - K_p e.
        let gamma = stack(&omega.cross(&omega.cross(&r)), &Vector3::zeros())
            - part.drift
            - e_rate * self.baumgarte.velocity
            - e * self.baumgarte.position;
        let mut j_free = Vector6::zeros();
        for (column, a) in part.jacobian.column_iter().zip(&part.ddq) {
            j_free += column * *a;
        }
        let map = weld_map(&r);
        (s.weld_error[k], s.weld_rate_error[k]) = (e, e_rate);
        (map, gamma - j_free + map * plate_free)
    }

    /// `λ = S⁻¹ (γ - J_c a_free)` with `S = J_c M⁻¹ J_cᵀ`: `S_kk = J_k M_k⁻¹ J_kᵀ + G_k M_p⁻¹ G_kᵀ`,
    /// `S_kl = G_k M_p⁻¹ G_lᵀ`, into `s.multipliers`.
    fn multipliers(
        s: &mut ClosedChainState<A, B>,
        maps: &[Matrix6<f64>; 2],
        rhs: &[Vector6<f64>; 2],
        plate_inverse: &Matrix6<f64>,
    ) -> Result<(), ClosedChainError> {
        for k in 0..2 {
            for l in 0..2 {
                let mut block: Matrix6<f64> = maps[k] * plate_inverse * maps[l].transpose();
                if k == l {
                    // J_k M_k⁻¹ J_kᵀ, without a dynamic product's allocation.
                    let (j, coupling) = (&s.parts[k].jacobian, &s.parts[k].coupling);
                    for (c, column) in coupling.column_iter().enumerate() {
                        for (joint, x) in column.iter().enumerate() {
                            for r in 0..6 {
                                block[(r, c)] += j[(r, joint)] * x;
                            }
                        }
                    }
                }
                s.schur.view_mut((6 * k, 6 * l), (6, 6)).copy_from(&block);
            }
            s.multipliers[6 * k..6 * k + 6].copy_from_slice(rhs[k].as_slice());
        }
        let largest = (0..12).map(|i| s.schur[(i, i)]).fold(0.0_f64, f64::max);
        let threshold = (12.0 * f64::EPSILON * largest).max(f64::MIN_POSITIVE);
        cdts_solvers::linalg::cholesky_upper(&mut s.schur, threshold)
            .map_err(|e| ClosedChainError::Constraints { index: e.index })?;
        cdts_solvers::linalg::cholesky_upper_solve(&s.schur, &mut s.multipliers);
        Ok(())
    }

    /// Forward dynamics of the closed chain at joint positions `q = [q1; q2]`, velocities `v`,
    /// torques `tau` and the plate's state: `q̈`, the plate's accelerations and the weld
    /// wrenches into `s` (module documentation).
    pub fn forward(
        &self,
        q: &[f64],
        v: &[f64],
        tau: &[f64],
        plate: &PlateState,
        s: &mut ClosedChainState<A, B>,
    ) -> Result<(), ClosedChainError> {
        self.forward_loaded(q, v, tau, plate, &Vector6::zeros(), s)
    }

    /// [`forward`](Self::forward) with an external wrench `load = [f; n]` (N, N m, world axes)
    /// on the plate at its centre of mass (a push; MuJoCo's `xfrc_applied`).
    pub fn forward_loaded(
        &self,
        q: &[f64],
        v: &[f64],
        tau: &[f64],
        plate: &PlateState,
        load: &Vector6<f64>,
        s: &mut ClosedChainState<A, B>,
    ) -> Result<(), ClosedChainError> {
        self.check_plate(plate)?;
        if !load.iter().all(|x| x.is_finite()) {
            return Err(ClosedChainError::Plate("load is not finite"));
        }
        let (n1, n) = (self.arms[0].dof(), self.dof());
        for (quantity, x) in [("q", q), ("v", v), ("tau", tau)] {
            if x.len() != n {
                return Err(ClosedChainError::Dimension { quantity, expected: n, found: x.len() });
            }
        }
        for (k, range) in [(0, 0..n1), (1, n1..n)] {
            self.arm_part(k, &q[range.clone()], &v[range.clone()], &tau[range], &mut s.parts[k])
                .map_err(|error| ClosedChainError::Arm { arm: k, error })?;
        }
        let (plate_inverse, plate_free) = self.plate_terms(plate, load)?;
        let (row0, row1) = (self.weld_row(0, plate, &plate_free, s), self.weld_row(1, plate, &plate_free, s));
        let (maps, rhs) = ([row0.0, row1.0], [row0.1, row1.1]);
        Self::multipliers(s, &maps, &rhs, &plate_inverse)?;
        // a = a_free + M⁻¹ J_cᵀ λ.
        let mut plate_force = Vector6::zeros();
        for (k, map) in maps.iter().enumerate() {
            let lambda = Vector6::from_column_slice(&s.multipliers[6 * k..6 * k + 6]);
            s.weld_wrench[k] = lambda;
            let (part, offset) = (&s.parts[k], if k == 0 { 0 } else { n1 });
            for (i, x) in part.ddq.iter().enumerate() {
                s.ddq[offset + i] = x + part.coupling.row(i).dot(&lambda.transpose());
            }
            plate_force += map.transpose() * lambda;
        }
        let plate_a = plate_free - plate_inverse * plate_force;
        s.plate_acceleration = plate_a.fixed_rows::<3>(0).into();
        s.plate_angular_acceleration = plate_a.fixed_rows::<3>(3).into();
        match s.ddq.iter().chain(plate_a.iter()).chain(s.multipliers.iter()).all(|x| x.is_finite()) {
            true => Ok(()),
            false => Err(ClosedChainError::NotFinite),
        }
    }
}
