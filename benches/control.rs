//! One warm-started MPC step of the plate-balancing controller (dual arm, 28 states, 14
//! controls, horizon 10, 2 iLQR iterations), both algebras; and one reach-point IK solve. The
//! fixtures are `cdts bench`'s, so that both tools time the same work.

use cdts::bench::{reach_point_problem, MpcFixture};
use cdts::experiments::balance::{cga_phases, dq_phases};
use cdts_algebra::Canonical;
use cdts_cga::Motor;
use cdts_conformal::ConformalDualArm;
use cdts_core::tasks::problem::TaskProblem;
use cdts_core::workcell::{ready_configuration, two_pandas, DEFAULT_EE_FRAME};
use cdts_solvers::least_squares;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn control(c: &mut Criterion) {
    let q0 = ready_configuration();
    let (Ok((dq, dq_phases)), Ok((cga, cga_phases))) = (dq_phases::<Canonical>(&q0), cga_phases::<Canonical>(&q0))
    else {
        return;
    };
    let mut fixture = MpcFixture::new(&dq, &dq_phases.hold, dq_phases.rows(14));
    c.bench_function("dq/mpc_step", |b| b.iter(|| fixture.step()));
    let mut fixture = MpcFixture::new(&cga, &cga_phases.hold, cga_phases.rows(14));
    c.bench_function("cga/mpc_step", |b| b.iter(|| fixture.step()));
    let Ok(arms) = two_pandas::<Motor<f64>>(DEFAULT_EE_FRAME, cdts_algebra::LogConvention::Decoupled) else { return };
    let arms = ConformalDualArm(arms);
    let (stack, options) = reach_point_problem();
    c.bench_function("cga/ik_reach_point", |b| {
        b.iter(|| {
            let mut p = TaskProblem::new(&arms, &stack);
            least_squares::solve(&mut p, black_box(&q0), &options)
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(3));
    targets = control
}
criterion_main!(benches);
