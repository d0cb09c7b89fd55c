//! The default plant of `balance-plate`: both arms and the plate (1 kg, 0.8 x 0.2 x 0.02 m, as the
//! MuJoCo scene) as one closed chain ([`cdts_core::dynamics::ClosedChain`]), simulated at 1 kHz
//! (semi-implicit Euler; the plate's rotation by its exp), with Baumgarte stabilisation of the
//! welds. Each arm runs computed torque on its own dynamics, `τ_k = RNEA_k(q, q̇, q̈_ref) + J_kᵀ F_k`,
//! where `F_k` is hand k's half of the wrench the plate needs (its weight and inertia at its last
//! acceleration, the moment shared about the two weld points); pushes are forces at a link's or
//! the plate's centre of mass, as the MuJoCo run's `xfrc_applied`.

use crate::balance::{PushedBody, DT, KD, KP, PLANT_DT};
use crate::error::ExperimentError;
use cdts_core::dynamics::{Baumgarte, ClosedChain, ClosedChainState, Dynamics, DynamicsState, Plate, PlateState};
use cdts_core::robot::Pose;
use cdts_core::workcell::{default_bases, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use nalgebra::{DVector, Matrix3, Rotation3, UnitQuaternion, Vector3, Vector6};

type Dq = DualQuaternion<f64>;

/// The plate's mass (kg) and size (m), as the MuJoCo scene's.
pub const PLATE_MASS: f64 = 1.0;
/// Edge lengths (m).
pub const PLATE_SIZE: [f64; 3] = [0.8, 0.2, 0.02];
/// Baumgarte's natural frequency of the welds (rad/s), critically damped.
pub const WELD_FREQUENCY: f64 = 50.0;

/// What one control period of the plant measured (the worst over its substeps).
#[derive(Clone, Copy, Debug, Default)]
pub struct PeriodReport {
    /// Largest commanded joint torque relative to its effort limit.
    pub torque_ratio: f64,
    /// Largest force each weld carried (N).
    pub weld_force: [f64; 2],
    /// Largest distance of a hand from its grasp on the plate (m).
    pub weld_position: f64,
    /// Largest angle of a hand from its grasp on the plate (degrees).
    pub weld_angle_deg: f64,
}

/// Two Pandas welded to one plate under computed torque.
pub struct WeldedPlant {
    chain: ClosedChain<Dq>,
    state: ClosedChainState<Dq>,
    /// The plate's state (world).
    pub plate: PlateState,
    arms: [Dynamics<Dq>; 2],
    arm_states: [DynamicsState<Dq>; 2],
    effort: Vec<f64>,
    start: DVector<f64>,
    /// `[q1; q2]` and `[v1; v2]` of the current substep.
    joints: (Vec<f64>, Vec<f64>),
}

/// A level frame at the hands' midpoint, its x-axis along the horizontal line between them.
fn plate_frame(h1: &Pose, h2: &Pose) -> Pose {
    let along = h2.translation - h1.translation;
    let x = Vector3::new(along.x, along.y, 0.0).normalize();
    let z = Vector3::z();
    let y = z.cross(&x);
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_basis_unchecked(&[x, y, z]));
    Pose { rotation, translation: (h1.translation + h2.translation) * 0.5 }
}

fn relative(from: &Pose, to: &Pose) -> Pose {
    let inverse = from.rotation.inverse();
    Pose { rotation: inverse * to.rotation, translation: inverse * (to.translation - from.translation) }
}

impl WeldedPlant {
    /// The plant at rest at `q0`: the plate level between the hands, each grasp where its hand is.
    pub fn new(q0: &[f64]) -> Result<Self, ExperimentError> {
        let model = cdts_core::robot::panda(DEFAULT_EE_FRAME)?;
        let [b1, b2] = default_bases();
        let plate = Plate::cuboid(PLATE_MASS, Vector3::from(PLATE_SIZE));
        let mut chain =
            ClosedChain::<Dq>::new([(model.clone(), b1), (model.clone(), b2)], plate, [Pose::identity(); 2]);
        // The hands as the plate's grasp sees them (identity grasps: X = H_k).
        let (h1, h2) = (chain.plate_pose(0, &q0[..7]).map_err(fail)?, chain.plate_pose(1, &q0[7..14]).map_err(fail)?);
        let frame = plate_frame(&h1, &h2);
        chain.grasps = [relative(&frame, &h1), relative(&frame, &h2)];
        let w = WELD_FREQUENCY;
        chain.baumgarte = Baumgarte { position: w * w, velocity: 2.0 * w };
        let arms = [Dynamics::new(model.clone(), &b1), Dynamics::new(model.clone(), &b2)];
        let effort = model.joints.iter().chain(&model.joints).map(|j| j.effort).collect();
        let zero = Vector3::zeros();
        Ok(WeldedPlant {
            state: chain.state(),
            plate: PlateState {
                position: frame.translation,
                rotation: frame.rotation,
                velocity: zero,
                angular_velocity: zero,
            },
            arm_states: [arms[0].state(), arms[1].state()],
            arms,
            chain,
            effort,
            start: DVector::zeros(28),
            joints: (vec![0.0; 14], vec![0.0; 14]),
        })
    }

    /// The plate's pose.
    pub fn plate_pose(&self) -> Pose {
        Pose { rotation: self.plate.rotation, translation: self.plate.position }
    }

    /// Hand k's share of the plate's wrench `[m (a - g); I α + ω × I ω]` at its weld point: half
    /// the force, and half of the moment left after both forces' moments about the centre.
    fn hand_wrenches(&self) -> [(Vector3<f64>, Vector3<f64>); 2] {
        let (p, s) = (&self.plate, &self.state);
        let r = p.rotation.to_rotation_matrix().into_inner();
        let inertia: Matrix3<f64> = r * self.chain.plate.inertia * r.transpose();
        let w = p.angular_velocity;
        let force = (s.plate_acceleration - self.chain.gravity()) * self.chain.plate.mass;
        let moment = inertia * s.plate_angular_acceleration + w.cross(&(inertia * w));
        let arms = self.chain.grasps.map(|g| r * g.translation);
        let half = force * 0.5;
        let left = (moment - arms[0].cross(&half) - arms[1].cross(&half)) * 0.5;
        [(half, left), (half, left)]
    }

    /// One control period: track `q̈ = u` from the period's start state for `DT` under the push
    /// forces (N, world, each at its body's centre of mass).
    pub fn period(
        &mut self,
        x: &mut DVector<f64>,
        u: &DVector<f64>,
        pushes: &[(PushedBody, Vector3<f64>)],
    ) -> Result<PeriodReport, ExperimentError> {
        let plate_force: Vector3<f64> = pushes.iter().filter(|(b, _)| *b == PushedBody::Plate).map(|(_, f)| f).sum();
        let plate_load = Vector6::new(plate_force.x, plate_force.y, plate_force.z, 0.0, 0.0, 0.0);
        let n = 7;
        self.start.copy_from(x);
        let substeps = (DT / PLANT_DT).round() as usize;
        let mut report = PeriodReport::default();
        let (mut reference, mut tau, mut extra) = ([0.0; 7], vec![0.0; 14], [0.0; 7]);
        for j in 0..substeps {
            let t = j as f64 * PLANT_DT;
            let shares = self.hand_wrenches();
            for arm in 0..2 {
                let (qs, vs) = (arm * n, 2 * n + arm * n);
                let q: [f64; 7] = std::array::from_fn(|i| x[qs + i]);
                let v: [f64; 7] = std::array::from_fn(|i| x[vs + i]);
                for i in 0..n {
                    let (a, s) = (u[arm * n + i], &self.start);
                    let q_des = s[qs + i] + s[vs + i] * t + 0.5 * a * t * t;
                    reference[i] = a + KP * (q_des - q[i]) + KD * (s[vs + i] + a * t - v[i]);
                }
                let (dynamics, state) = (&self.arms[arm], &mut self.arm_states[arm]);
                let tau_arm = &mut tau[arm * n..arm * n + n];
                dynamics.rnea(&q, &v, &reference, state, tau_arm)?;
                dynamics.external_wrench_torque(state, &shares[arm].0, &shares[arm].1, &mut extra)?;
                for (i, (t, &limit)) in tau_arm.iter_mut().zip(&self.effort[arm * n..arm * n + n]).enumerate() {
                    *t += extra[i];
                    report.torque_ratio = report.torque_ratio.max(t.abs() / limit);
                    *t = t.clamp(-limit, limit);
                }
                for (body, force) in pushes {
                    let PushedBody::Link { arm: pushed, link } = *body else { continue };
                    if pushed != arm {
                        continue;
                    }
                    let joint = link.checked_sub(1).and_then(|j| dynamics.chain().model().joints.get(j));
                    let com = joint.and_then(|j| j.inertial).map_or(Vector3::zeros(), |i| i.com);
                    dynamics.body_force_torque(state, link.saturating_sub(1), &com, force, &mut extra)?;
                    tau_arm.iter_mut().zip(&extra).for_each(|(t, e)| *t += e);
                }
            }
            let (q, v) = &mut self.joints;
            q.copy_from_slice(&x.as_slice()[..14]);
            v.copy_from_slice(&x.as_slice()[14..28]);
            self.chain.forward_loaded(q, v, &tau, &self.plate, &plate_load, &mut self.state).map_err(fail)?;
            self.measure(&mut report);
            self.integrate(x);
        }
        Ok(report)
    }

    fn measure(&self, report: &mut PeriodReport) {
        for k in 0..2 {
            let (e, f) = (&self.state.weld_error[k], &self.state.weld_wrench[k]);
            report.weld_force[k] = report.weld_force[k].max(f.fixed_rows::<3>(0).norm());
            report.weld_position = report.weld_position.max(e.fixed_rows::<3>(0).norm());
            report.weld_angle_deg = report.weld_angle_deg.max(e.fixed_rows::<3>(3).norm().to_degrees());
        }
    }

    /// Semi-implicit Euler: velocities first, then positions with the new velocities.
    fn integrate(&mut self, x: &mut DVector<f64>) {
        for i in 0..14 {
            x[14 + i] += PLANT_DT * self.state.ddq[i];
            x[i] += PLANT_DT * x[14 + i];
        }
        let p = &mut self.plate;
        p.velocity += self.state.plate_acceleration * PLANT_DT;
        p.angular_velocity += self.state.plate_angular_acceleration * PLANT_DT;
        p.position += p.velocity * PLANT_DT;
        p.rotation = UnitQuaternion::from_scaled_axis(p.angular_velocity * PLANT_DT) * p.rotation;
    }
}

fn fail(e: cdts_core::dynamics::ClosedChainError) -> ExperimentError {
    ExperimentError::Failed(format!("closed chain: {e}"))
}

/// The plate's tilt: the angle of its normal from the vertical (degrees).
pub fn tilt_deg(rotation: &UnitQuaternion<f64>) -> f64 {
    (rotation * Vector3::z()).z.clamp(-1.0, 1.0).acos().to_degrees()
}
