//! `cdts bench`: the quick benchmark a user runs (criterion, `cargo bench`, is the detailed one).
//! Every kernel for every algebra that has it (CGA, DQ, PGA), with warm-up and repetitions,
//! medians in nanoseconds.

use crate::experiments::balance::{cga_phases, controller, dq_phases, motor_phases, perturbed_state, stage_cost};
use cdts_algebra::{Backend, LogConvention, MotorAlgebra};
use cdts_cga::Motor;
use cdts_conformal::point_pair::PointPairState;
use cdts_conformal::tasks::CooperativePointReach;
use cdts_conformal::ConformalBackend;
use cdts_conformal::{ConformalDualArm, ConformalState};
use cdts_core::dynamics::Dynamics;
use cdts_core::kinematics::{twist_jacobian_derivative_into, twist_jacobian_into, TwistFrame};
use cdts_core::robot::{panda, Pose};
use cdts_core::space::CdtsBackend;
use cdts_core::tasks::problem::TaskProblem;
use cdts_core::tasks::{Evaluator, F64Evaluator, TaskStack};
use cdts_core::workcell::{ready_configuration, two_pandas, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use cdts_solvers::qp::QpMethod;
use cdts_solvers::{least_squares, DoubleIntegrator, Method, Options};
use nalgebra::{DVector, Matrix6xX, Vector3};
use serde::Serialize;
use std::collections::BTreeMap;
use std::hint::black_box;
use std::time::{Duration, Instant};

type Dq = DualQuaternion<f64>;
type Cga = Motor<f64>;
type Pga = cdts_pga::Motor<f64>;

/// Median nanoseconds per call of `f`: about `budget` of batches after a warm-up.
pub fn median_ns(budget: Duration, mut f: impl FnMut()) -> f64 {
    let start = Instant::now();
    while start.elapsed() < budget / 10 {
        f();
    }
    // Batch size: about 1/40 of the budget per batch.
    let t = Instant::now();
    let mut calls = 0u64;
    while t.elapsed() < budget / 40 {
        f();
        calls += 1;
    }
    let batch = calls.max(1);
    let mut samples = Vec::new();
    let measure = Instant::now();
    while samples.len() < 11 || (measure.elapsed() < budget && samples.len() < 200) {
        let t = Instant::now();
        for _ in 0..batch {
            f();
        }
        samples.push(t.elapsed().as_secs_f64() * 1e9 / batch as f64);
    }
    samples.sort_by(f64::total_cmp);
    samples[samples.len() / 2]
}

/// The measured kernels: name → algebra → ns (`None` where the algebra lacks the kernel).
#[derive(Clone, Debug, Default, Serialize)]
pub struct BenchReport {
    /// Medians.
    #[serde(flatten)]
    pub kernels: BTreeMap<String, BTreeMap<String, Option<f64>>>,
}

fn configuration() -> [f64; 14] {
    let mut q = ready_configuration();
    for (k, qk) in q.iter_mut().enumerate() {
        *qk += 0.05 * (k as f64 + 1.0).sin();
    }
    q
}

fn kinematics<A: MotorAlgebra<Scalar = f64> + cdts_core::kinematics::Rates, B: CdtsBackend>(
    budget: Duration,
    out: &mut BenchReport,
) -> Result<(), String> {
    let put = |out: &mut BenchReport, k: &str, v: f64| {
        out.kernels.entry(k.to_string()).or_default().insert(A::NAME.to_string(), Some(v));
    };
    let q = configuration();
    let arms =
        two_pandas::<A>(DEFAULT_EE_FRAME, LogConvention::Decoupled).map_err(|e| e.to_string())?.with_backend::<B>();
    let mut s = arms.state();
    put(out, "fk", median_ns(budget, || drop(black_box(arms.arm1.forward(black_box(&q[..7]))))));
    put(out, "jacobian", median_ns(budget, || drop(black_box(arms.arm1.evaluate(black_box(&q[..7]), &mut s.arm1)))));
    let mut twist = Matrix6xX::zeros(7);
    put(
        out,
        "geometric_jacobian",
        median_ns(budget, || {
            let _ = arms.arm1.evaluate(black_box(&q[..7]), &mut s.arm1);
            twist_jacobian_into(&s.arm1.ee, &s.arm1.jacobian, TwistFrame::LocalWorldAligned, &mut twist);
        }),
    );
    let dq: [f64; 14] = std::array::from_fn(|k| 0.3 * (k as f64 * 0.7).cos());
    // One arm's J with J̇ along a motion; and its geometric J with J̇ in LOCAL_WORLD_ALIGNED, what
    // Pinocchio's computeJointJacobiansTimeVariation, getFrameJacobian and
    // getFrameJacobianTimeVariation give (the twists' brackets: no analytic J̇ needed).
    let (chain, mut c) = (arms.arm1.rates(), arms.arm1.rates().state());
    put(
        out,
        "jacobian_with_rates",
        median_ns(budget, || drop(black_box(chain.evaluate(black_box(&q[..7]), &dq[..7], &mut c)))),
    );
    let mut twist_dot = Matrix6xX::zeros(7);
    put(
        out,
        "geometric_jacobian_with_rates",
        median_ns(budget, || {
            let _ = arms.arm1.evaluate(black_box(&q[..7]), &mut s.arm1);
            let (ee, j) = (&s.arm1.ee, &s.arm1.jacobian);
            twist_jacobian_into(ee, j, TwistFrame::LocalWorldAligned, &mut twist);
            let _ = twist_jacobian_derivative_into(ee, j, &dq[..7], TwistFrame::LocalWorldAligned, &mut twist_dot);
            black_box((&twist, &twist_dot));
        }),
    );
    put(out, "cdts", median_ns(budget, || drop(black_box(arms.evaluate(black_box(&q), &mut s)))));
    // The CDTS with J̇1, J̇2, J̇r and J̇a along a motion (issue target: at most 2x `cdts`).
    let rates = arms.rates();
    let mut r = rates.state();
    put(out, "cdts_with_rates", median_ns(budget, || drop(black_box(rates.evaluate(black_box(&q), &dq, &mut r)))));
    let screw = two_pandas::<A>(DEFAULT_EE_FRAME, LogConvention::Screw).map_err(|e| e.to_string())?.with_backend::<B>();
    put(out, "cdts_screw", median_ns(budget, || drop(black_box(screw.evaluate(black_box(&q), &mut s)))));
    let dynamics =
        Dynamics::<A>::new(panda(DEFAULT_EE_FRAME).map_err(|e| e.to_string())?, &Pose::identity()).with_backend::<B>();
    let mut ds = dynamics.state();
    let (v, a) = ([0.4, -0.3, 0.2, 0.5, -0.6, 0.3, 0.7], [1.0, -0.5, 0.8, 0.2, -1.1, 0.4, 0.9]);
    let mut tau = [0.0; 7];
    put(
        out,
        "rnea",
        median_ns(budget, || drop(black_box(dynamics.rnea(black_box(&q[..7]), &v, &a, &mut ds, &mut tau)))),
    );
    put(
        out,
        "forward_dynamics",
        median_ns(budget, || drop(black_box(dynamics.forward(black_box(&q[..7]), &v, &a, &mut ds, &mut tau)))),
    );
    let (cc, q2, v2, tau2, plate) = closed_chain_fixture::<A, B>()?;
    let mut cs = cc.state();
    put(
        out,
        "closed_chain_forward_dynamics",
        median_ns(budget, || drop(black_box(cc.forward(black_box(&q2), &v2, &tau2, &plate, &mut cs)))),
    );
    Ok(())
}

/// Two Pandas on the default bases welded to one plate (1 kg, 0.8 x 0.2 x 0.02 m) at a closed
/// state near the ready pose, moving: the `closed_chain_forward_dynamics` kernel's fixture (also
/// run by the criterion bench `dynamics`), as `(chain, q, v, tau, plate)`.
pub type ClosedChainFixture<A, B> =
    (cdts_core::dynamics::ClosedChain<A, B>, [f64; 14], [f64; 14], [f64; 14], cdts_core::dynamics::PlateState);

/// See [`ClosedChainFixture`].
pub fn closed_chain_fixture<A: MotorAlgebra<Scalar = f64>, B: cdts_core::kinematics::KinematicsBackend>(
) -> Result<ClosedChainFixture<A, B>, String> {
    use cdts_core::dynamics::{ClosedChain, Plate};
    let model = panda(DEFAULT_EE_FRAME).map_err(|e| e.to_string())?;
    let [left, right] = cdts_core::workcell::default_bases();
    let plate = Plate::cuboid(1.0, Vector3::new(0.8, 0.2, 0.02));
    let mut cc = ClosedChain::<A, B>::new([(model.clone(), left), (model, right)], plate, [Pose::identity(); 2]);
    let q = configuration();
    let (x1, x2) = (cc.plate_pose(0, &q[..7]), cc.plate_pose(1, &q[7..]));
    let (x1, x2) = (x1.map_err(|e| e.to_string())?, x2.map_err(|e| e.to_string())?);
    let inverse = x1.rotation.inverse();
    cc.grasps = [
        Pose::identity(),
        Pose { rotation: inverse * x2.rotation, translation: inverse * (x2.translation - x1.translation) },
    ];
    let v: [f64; 14] = std::array::from_fn(|k| 0.3 * (k as f64 * 0.7).cos());
    let tau: [f64; 14] = std::array::from_fn(|k| 5.0 * (k as f64 * 1.3).sin());
    let plate = cc.plate_state(0, &q[..7], &v[..7]).map_err(|e| e.to_string())?;
    Ok((cc, q, v, tau, plate))
}

/// One warm-started step of the plate-balancing MPC from a fixed state near the ready pose:
/// the `mpc_step` kernel (also run by the criterion bench `control`).
pub struct MpcFixture<'a, E: F64Evaluator> {
    cost: cdts_core::tasks::control::TaskCost<'a, E>,
    mpc: cdts_solvers::Mpc,
    model: DoubleIntegrator,
    x: DVector<f64>,
    u: DVector<f64>,
}

impl<'a, E: F64Evaluator> MpcFixture<'a, E> {
    /// The fixture over `stack` with `rows` residual rows.
    pub fn new(evaluator: &'a E, stack: &'a TaskStack<E::State>, rows: usize) -> Self {
        let n = evaluator.dof();
        MpcFixture {
            cost: stage_cost(evaluator, stack),
            mpc: controller(n, rows),
            model: DoubleIntegrator { dof: n, dt: 0.01 },
            x: perturbed_state(n),
            u: DVector::zeros(n),
        }
    }

    /// One MPC step.
    pub fn step(&mut self) -> cdts_solvers::IlqrReport {
        self.mpc.step(&self.model, &mut self.cost, black_box(&self.x), &mut self.u)
    }
}

/// The `ik_reach_point` kernel: the point-reaching task and the solver options of a full solve
/// from the ready pose (also run by the criterion bench `control`).
pub fn reach_point_problem<B: ConformalBackend>() -> (TaskStack<ConformalState<Cga, B>>, Options) {
    let stack = TaskStack::new().with(CooperativePointReach::new(&Vector3::new(0.45, 0.32, 0.32)), 1.0);
    let options = Options {
        method: Method::GaussNewton { relative_damping: 1e-6 },
        residual_tolerance: 1e-12,
        ..Options::default()
    };
    (stack, options)
}

fn mpc_step<E: F64Evaluator>(budget: Duration, evaluator: &E, stack: &TaskStack<E::State>, rows: usize) -> f64 {
    let mut fixture = MpcFixture::new(evaluator, stack, rows);
    median_ns(budget, || drop(black_box(fixture.step())))
}

/// N arms on the ring of the multi-arm experiments, and a configuration for them.
fn ring<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    n: usize,
) -> Result<(cdts_core::multi_arm::CooperativeTaskSpace<A, B>, Vec<f64>), String> {
    let model = panda(DEFAULT_EE_FRAME).map_err(|e| e.to_string())?;
    let bases = crate::experiments::multi::ring_bases(n);
    let chains = bases.iter().map(|b| cdts_core::kinematics::Chain::<A, B>::new(model.clone(), b)).collect();
    let space =
        cdts_core::multi_arm::CooperativeTaskSpace::new(chains, LogConvention::Decoupled).map_err(|e| e.to_string())?;
    // Elbows bent by 0.1 rad more from arm to arm: the same configuration on a symmetric ring
    // puts four end effectors on one circle, where the sphere through them is undetermined.
    let q = (0..n)
        .flat_map(|k| {
            let mut q = configuration()[..7].to_vec();
            q[3] += 0.1 * k as f64;
            q
        })
        .collect();
    Ok((space, q))
}

/// `cooperative_mean`: three arms' kinematics and their mean motor with its Jacobian.
fn cooperative_mean<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(budget: Duration) -> Result<f64, String> {
    let (space, q) = ring::<A, B>(3)?;
    let mut s = space.state();
    Ok(median_ns(budget, || drop(black_box(space.evaluate(black_box(&q), &mut s)))))
}

/// `cooperative_circle` (N = 3) and `cooperative_sphere` (N = 4): the arms' kinematics (and mean
/// motor) and the cooperative primitive with its Jacobian.
fn cooperative_primitive<B: ConformalBackend>(budget: Duration, n: usize) -> Result<f64, String> {
    let (space, q) = ring::<Cga, B>(n)?;
    let mut s = space.state();
    let mut x =
        cdts_conformal::primitive::CooperativePrimitiveState::<Cga>::new(&vec![7; n]).map_err(|e| e.to_string())?;
    Ok(median_ns(budget, || {
        let _ = space.evaluate(black_box(&q), &mut s);
        let _ = black_box(x.evaluate(&s));
    }))
}

/// `similarity_circle` (N = 3) and `similarity_sphere` (N = 4): the arms' kinematics, the
/// cooperative primitive and the similarity `V = T R D` with `log V` and its Jacobian.
fn cooperative_similarity<B: ConformalBackend>(budget: Duration, n: usize) -> Result<f64, String> {
    let (space, q) = ring::<Cga, B>(n)?;
    let mut s = space.state();
    let mut v =
        cdts_conformal::similarity::CooperativeSimilarityState::<Cga>::new(&vec![7; n], LogConvention::Decoupled)
            .map_err(|e| e.to_string())?;
    space.evaluate(&q, &mut s).map_err(|e| e.to_string())?;
    v.evaluate(&s).map_err(|e| e.to_string())?;
    Ok(median_ns(budget, || {
        let _ = space.evaluate(black_box(&q), &mut s);
        let _ = black_box(v.evaluate(&s));
    }))
}

/// Runs every kernel by `backend` with about `budget` of measurement each.
pub fn run(budget: Duration, backend: Backend) -> Result<BenchReport, String> {
    cdts_api::with_backend!(backend, B => run_with::<B>(budget))
}

/// [`run`] by the backend `B`.
fn run_with<B: ConformalBackend>(budget: Duration) -> Result<BenchReport, String> {
    let mut out = BenchReport::default();
    kinematics::<Dq, B>(budget, &mut out)?;
    kinematics::<Cga, B>(budget, &mut out)?;
    kinematics::<cdts_pga::Motor<f64>, B>(budget, &mut out)?;
    let q = configuration();
    let cga = ConformalDualArm(
        two_pandas::<Cga>(DEFAULT_EE_FRAME, LogConvention::Decoupled).map_err(|e| e.to_string())?.with_backend::<B>(),
    );
    let mut s = cga.new_state();
    let mut pair = PointPairState::new(7, 7);
    let pointpair = median_ns(budget, || {
        let _ = cga.0.evaluate(black_box(&q), &mut s.cdts);
        pair.evaluate(&s.cdts);
    });
    let (ik_stack, options) = reach_point_problem::<B>();
    let q0 = ready_configuration();
    let ik = median_ns(budget, || {
        let mut p = TaskProblem::new(&cga, &ik_stack);
        black_box(least_squares::solve(&mut p, black_box(&q0), &options));
    });
    let (dq_arms, dq_ph) = dq_phases::<B>(&q0)?;
    let (cga_arms, cga_ph) = cga_phases::<B>(&q0)?;
    let (pga_arms, pga_ph) = motor_phases::<cdts_pga::Motor<f64>, B>(&q0)?;
    let mpc_dq = mpc_step(budget, &dq_arms, &dq_ph.hold, dq_ph.rows(14));
    let mpc_cga = mpc_step(budget, &cga_arms, &cga_ph.hold, cga_ph.rows(14));
    let mpc_pga = mpc_step(budget, &pga_arms, &pga_ph.hold, pga_ph.rows(14));
    let mut put = |k: &str, c: Option<f64>, d: Option<f64>, p: Option<f64>| {
        let e = out.kernels.entry(k.to_string()).or_default();
        e.insert("cga".into(), c);
        e.insert("dq".into(), d);
        e.insert("pga".into(), p);
    };
    let (circle, sphere) = (cooperative_primitive::<B>(budget, 3)?, cooperative_primitive::<B>(budget, 4)?);
    let similarity = (cooperative_similarity::<B>(budget, 3)?, cooperative_similarity::<B>(budget, 4)?);
    let mean = [
        cooperative_mean::<Cga, B>(budget)?,
        cooperative_mean::<Dq, B>(budget)?,
        cooperative_mean::<cdts_pga::Motor<f64>, B>(budget)?,
    ];
    // The point pair and the cooperative point are CGA's alone.
    put("pointpair", Some(pointpair), None, None);
    put("ik_reach_point", Some(ik), None, None);
    put("mpc_step", Some(mpc_cga), Some(mpc_dq), Some(mpc_pga));
    put("cooperative_circle", Some(circle), None, None);
    put("cooperative_sphere", Some(sphere), None, None);
    put("similarity_circle", Some(similarity.0), None, None);
    put("similarity_sphere", Some(similarity.1), None, None);
    put("cooperative_mean", Some(mean[0]), Some(mean[1]), Some(mean[2]));
    let ip = QpMethod::InteriorPoint;
    let steps = [
        qp_step::<Cga, B>(budget, false, ip)?,
        qp_step::<Dq, B>(budget, false, ip)?,
        qp_step::<Pga, B>(budget, false, ip)?,
    ];
    let all_rows = [
        qp_step::<Cga, B>(budget, true, ip)?,
        qp_step::<Dq, B>(budget, true, ip)?,
        qp_step::<Pga, B>(budget, true, ip)?,
    ];
    for (k, name) in ["qp_control_step", "qp_step_kinematics", "qp_step_distances", "qp_step_qp"].iter().enumerate() {
        put(name, Some(steps[0][k]), Some(steps[1][k]), Some(steps[2][k]));
    }
    put("qp_control_step_36_vfi_rows", Some(all_rows[0][0]), Some(all_rows[1][0]), Some(all_rows[2][0]));
    let os = QpMethod::OperatorSplitting;
    if os.is_available() {
        let warm = [
            qp_step::<Cga, B>(budget, false, os)?,
            qp_step::<Dq, B>(budget, false, os)?,
            qp_step::<Pga, B>(budget, false, os)?,
        ];
        for (k, name) in ["qp_control_step_osqp", "qp_step_qp_osqp"].iter().enumerate() {
            let k = [0, 3][k];
            put(name, Some(warm[0][k]), Some(warm[1][k]), Some(warm[2][k]));
        }
    }
    Ok(out)
}

/// One QP control step of `cross-arms` with the VFIs (14 joints, the relative and absolute
/// tasks, the 36 monitored pairs measured, joint position and velocity limits), along the run
/// from 1.5 s to 2.5 s where VFIs are active: each timed step is the next configuration of the
/// run, the solver set up by the previous steps (OSQP warm-started from the previous step; one
/// step in a hundred wraps around to 1.5 s). With `all_rows`, every pair's VFI is in the QP (an
/// influence distance of 10 m). `[step, kinematics, distances, qp]` medians (ns).
fn qp_step<A, B>(budget: Duration, all_rows: bool, method: QpMethod) -> Result<[f64; 4], String>
where
    A: cdts_core::collision::Measuring + MotorAlgebra<Scalar = f64>,
    B: CdtsBackend,
{
    use crate::experiments::cross_arms::{controller, tasks};
    let (mut c, stack) =
        (controller::<A, B>(true).map_err(|e| e.to_string())?, tasks::<A, B>().map_err(|e| e.to_string())?);
    c.settings.method = method;
    if all_rows {
        c.settings.influence_distance = 10.0;
    }
    let mut q = ready_configuration().to_vec();
    let mut step = cdts_core::qp_control::ControlStep::default();
    let mut run = Vec::with_capacity(100);
    for k in 0..250 {
        c.step_into(&q, &stack, None, &mut step).map_err(|e| e.to_string())?;
        if !step.status.is_success() {
            return Err(format!("the QP by {method} failed at step {k}: {}", step.status));
        }
        q.iter_mut().zip(step.velocity.iter()).for_each(|(x, v)| *x += 0.01 * v);
        if k >= 150 {
            run.push(q.clone());
        }
    }
    let mut parts = [Vec::new(), Vec::new(), Vec::new()];
    let mut next = 0;
    let total = median_ns(budget, || {
        let _ = c.step_into(black_box(&run[next]), &stack, None, &mut step);
        next = (next + 1) % run.len();
        let t = step.times;
        for (p, v) in parts.iter_mut().zip([t.kinematics, t.distances, t.qp]) {
            p.push(v * 1e9);
        }
    });
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let [a, b, d] = &mut parts;
    Ok([total, median(a), median(b), median(d)])
}

/// Both backends measured in one process, in interleaved rounds.
#[derive(Clone, Debug, Default, Serialize)]
pub struct BothBackends {
    /// The native backend: each kernel's best median over the rounds.
    pub native: BenchReport,
    /// The canonical backend, the same way.
    pub canonical: BenchReport,
    /// `native / canonical` per kernel and algebra.
    pub native_over_canonical: BTreeMap<String, BTreeMap<String, Option<f64>>>,
}

/// Runs every kernel by both backends, `rounds` times in interleaved order (native, canonical,
/// native, ...), and keeps each kernel's best median: this machine's times vary between rounds,
/// the best of several interleaved rounds compares the backends under the same conditions.
pub fn run_both(budget: Duration, rounds: usize) -> Result<BothBackends, String> {
    let mut best = [BenchReport::default(), BenchReport::default()];
    for _ in 0..rounds.max(1) {
        for (slot, backend) in best.iter_mut().zip([Backend::Native, Backend::Canonical]) {
            let round = run(budget, backend)?;
            for (kernel, by_algebra) in round.kernels {
                let kept = slot.kernels.entry(kernel).or_default();
                for (algebra, ns) in by_algebra {
                    let entry = kept.entry(algebra).or_insert(ns);
                    if let (Some(a), Some(b)) = (*entry, ns) {
                        *entry = Some(a.min(b));
                    }
                }
            }
        }
    }
    let [native, canonical] = best;
    let native_over_canonical = native
        .kernels
        .iter()
        .map(|(kernel, by_algebra)| {
            let ratios = by_algebra.iter().map(|(algebra, n)| {
                let c = canonical.kernels.get(kernel).and_then(|k| k.get(algebra)).copied().flatten();
                (algebra.clone(), n.zip(c).map(|(n, c)| n / c))
            });
            (kernel.clone(), ratios.collect())
        })
        .collect();
    Ok(BothBackends { native, canonical, native_over_canonical })
}

/// Both backends as a markdown table: per kernel and algebra the native and canonical medians
/// and their ratio.
pub fn both_table(report: &BothBackends) -> String {
    use std::fmt::Write as _;
    let mut out = String::from(
        "| kernel | CGA native / canonical (ns) | ratio | DQ native / canonical (ns) | ratio | PGA native / canonical (ns) | ratio |\n|---|---|---|---|---|---|---|\n",
    );
    for (kernel, by_algebra) in &report.native.kernels {
        let cells: Vec<String> = ["cga", "dq", "pga"]
            .iter()
            .map(|a| {
                let n = by_algebra.get(*a).copied().flatten();
                let c = report.canonical.kernels.get(kernel).and_then(|k| k.get(*a)).copied().flatten();
                match (n, c) {
                    (Some(n), Some(c)) => format!("{n:.0} / {c:.0} | {:.2}", n / c),
                    _ => "— | —".to_string(),
                }
            })
            .collect();
        let _ = writeln!(out, "| {kernel} | {} |", cells.join(" | "));
    }
    out
}

/// The report as a markdown table: one column per algebra, and CGA and PGA relative to DQ.
pub fn table(report: &BenchReport) -> String {
    use std::fmt::Write as _;
    const ALGEBRAS: [&str; 3] = ["cga", "dq", "pga"];
    let mut out =
        String::from("| kernel | cga (ns) | dq (ns) | pga (ns) | cga / dq | pga / dq |\n|---|---|---|---|---|---|\n");
    let show = |v: Option<f64>| v.map_or("—".to_string(), |x| format!("{x:.0}"));
    for (k, v) in &report.kernels {
        let [c, d, p] = ALGEBRAS.map(|a| v.get(a).copied().flatten());
        let ratio = |x: Option<f64>| match (x, d) {
            (Some(x), Some(d)) => format!("{:.2}", x / d),
            _ => "—".into(),
        };
        let _ = writeln!(out, "| {k} | {} | {} | {} | {} | {} |", show(c), show(d), show(p), ratio(c), ratio(p));
    }
    out
}
