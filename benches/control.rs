//! One warm-started MPC step of the plate-balancing controller (dual arm, 28 states, 14
//! controls, horizon 10, 2 iLQR iterations), both algebras; and one reach-point IK solve.

use cdts::experiments::balance::{cga_phases, controller, dq_phases, perturbed_state, stage_cost};
use cdts_cga::Motor;
use cdts_core::tasks::conformal::CooperativePointReach;
use cdts_core::tasks::problem::TaskProblem;
use cdts_core::tasks::{ConformalDualArm, Evaluator, TaskStack};
use cdts_core::workcell::{ready_configuration, two_pandas, DEFAULT_EE_FRAME};
use cdts_solvers::{least_squares, DoubleIntegrator, Method, Options};
use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::{DVector, Vector3};
use std::hint::black_box;

fn step<E: Evaluator>(
    c: &mut Criterion,
    name: &str,
    evaluator: &E,
    stack: &cdts_core::tasks::TaskStack<E::State>,
    rows: usize,
) {
    let n = evaluator.dof();
    let mut cost = stage_cost(evaluator, stack);
    let mut mpc = controller(n, rows);
    let model = DoubleIntegrator { dof: n, dt: 0.01 };
    let x = perturbed_state(n);
    let mut u = DVector::zeros(n);
    c.bench_function(name, |b| b.iter(|| mpc.step(&model, &mut cost, black_box(&x), &mut u)));
}

fn ik(c: &mut Criterion) {
    let arms =
        ConformalDualArm(two_pandas::<Motor<f64>>(DEFAULT_EE_FRAME, cdts_algebra::LogConvention::Decoupled).unwrap());
    let stack = TaskStack::new().with(CooperativePointReach::new(&Vector3::new(0.45, 0.32, 0.32)), 1.0);
    let options = Options {
        method: Method::GaussNewton { relative_damping: 1e-6 },
        residual_tolerance: 1e-12,
        ..Options::default()
    };
    let q0 = ready_configuration();
    c.bench_function("cga/ik_reach_point", |b| {
        b.iter(|| {
            let mut p = TaskProblem::new(&arms, &stack);
            least_squares::solve(&mut p, black_box(&q0), &options)
        })
    });
}

fn control(c: &mut Criterion) {
    let q0 = ready_configuration();
    let (dq, dq_phases) = dq_phases(&q0).unwrap();
    step(c, "dq/mpc_step", &dq, &dq_phases.hold, dq_phases.rows(14));
    let (cga, cga_phases) = cga_phases(&q0).unwrap();
    step(c, "cga/mpc_step", &cga, &cga_phases.hold, cga_phases.rows(14));
    ik(c);
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(3));
    targets = control
}
criterion_main!(benches);
