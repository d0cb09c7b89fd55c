//! RNEA and forward dynamics of one Panda (7 joints, hand merged into link 7), both algebras.
//! Compare with `benches/pinocchio_dynamics.sh` (Pinocchio's rnea and aba) run in the same minute.

use cdts_algebra::MotorAlgebra;
use cdts_cga::Motor;
use cdts_core::dynamics::Dynamics;
use cdts_core::robot::{panda, Pose};
use cdts_dq::DualQuaternion;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn bench<A: MotorAlgebra<Scalar = f64>>(c: &mut Criterion) {
    let Ok(model) = panda("panda_hand_tcp") else { return };
    let dynamics = Dynamics::<A>::new(model, &Pose::identity());
    let mut s = dynamics.state();
    let q = [0.1, -0.6, 0.3, -2.1, 0.2, 1.7, 0.5];
    let v = [0.4, -0.3, 0.2, 0.5, -0.6, 0.3, 0.7];
    let a = [1.0, -0.5, 0.8, 0.2, -1.1, 0.4, 0.9];
    let mut out = [0.0; 7];
    c.bench_function(&format!("{}/rnea", A::NAME), |b| {
        b.iter(|| dynamics.rnea(black_box(&q), &v, &a, &mut s, &mut out))
    });
    c.bench_function(&format!("{}/forward_dynamics", A::NAME), |b| {
        b.iter(|| dynamics.forward(black_box(&q), &v, &a, &mut s, &mut out))
    });
}

/// Two Pandas welded to one plate at a moving closed state (`cdts bench`'s fixture). The issue's
/// target: at most 5 µs, and at most half Pinocchio's `constraintDynamics`
/// (benches/pinocchio_dynamics.sh).
fn closed_chain<A: MotorAlgebra<Scalar = f64>>(c: &mut Criterion) {
    let Ok((cc, q, v, tau, plate)) = cdts::bench::closed_chain_fixture::<A, cdts_algebra::Native>() else { return };
    let mut s = cc.state();
    c.bench_function(&format!("{}/closed_chain_forward_dynamics", A::NAME), |b| {
        b.iter(|| cc.forward(black_box(&q), &v, &tau, &plate, &mut s))
    });
}

fn dynamics(c: &mut Criterion) {
    bench::<DualQuaternion<f64>>(c);
    bench::<Motor<f64>>(c);
    closed_chain::<DualQuaternion<f64>>(c);
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = dynamics
}
criterion_main!(benches);
