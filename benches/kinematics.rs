//! Forward kinematics, the analytic Jacobian and the full CDTS evaluation of two Pandas, for every
//! algebra (DQ, CGA, PGA) and backend (canonical, native), and both exp/log conventions for the
//! CDTS. Compare with native Pinocchio in the same run (`benches/compare.sh`): quote ratios.

use cdts_algebra::{LogConvention, MotorAlgebra};
use cdts_api::each_backend;
use cdts_cga::Motor;
use cdts_core::kinematics::TwistFrame;
use cdts_core::space::CdtsBackend;
use cdts_core::workcell::{ready_configuration, two_pandas, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Matrix6xX;
use std::hint::black_box;

/// A configuration away from the ready pose, so that no joint value is special.
fn configuration() -> [f64; 14] {
    let mut q = ready_configuration();
    for (k, qk) in q.iter_mut().enumerate() {
        *qk += 0.05 * (k as f64 + 1.0).sin();
    }
    q
}

fn bench_kinematics<A: MotorAlgebra<Scalar = f64> + cdts_core::kinematics::Rates, B: CdtsBackend>(c: &mut Criterion) {
    let backend = B::NAME;
    let name = format!("{}-{backend}", A::NAME);
    let q = configuration();
    for convention in LogConvention::ALL {
        let Ok(arms) = two_pandas::<A>(DEFAULT_EE_FRAME, convention) else { return };
        let arms = arms.with_backend::<B>();
        let mut s = arms.state();
        if convention == LogConvention::Decoupled {
            c.bench_function(&format!("{name}/fk"), |b| b.iter(|| arms.arm1.forward(black_box(&q[..7]))));
            c.bench_function(&format!("{name}/jacobian"), |b| {
                b.iter(|| arms.arm1.evaluate(black_box(&q[..7]), &mut s.arm1))
            });
            // One arm's J with J̇ (the backend's own rates where it has them).
            let chain_rates = arms.arm1.rates();
            let mut chain_state = chain_rates.state();
            let dq: Vec<f64> = (0..7).map(|k| 0.3 * (k as f64 * 0.7).cos()).collect();
            c.bench_function(&format!("{name}/jacobian_with_rates"), |b| {
                b.iter(|| chain_rates.evaluate(black_box(&q[..7]), &dq, &mut chain_state))
            });
            let mut out = Matrix6xX::zeros(7);
            c.bench_function(&format!("{name}/geometric_jacobian"), |b| {
                b.iter(|| {
                    let r = arms.arm1.evaluate(black_box(&q[..7]), &mut s.arm1);
                    cdts_core::kinematics::twist_jacobian_into(
                        &s.arm1.ee,
                        &s.arm1.jacobian,
                        TwistFrame::LocalWorldAligned,
                        &mut out,
                    );
                    r
                })
            });
        }
        c.bench_function(&format!("{name}/cdts/{}", convention.name()), |b| {
            b.iter(|| arms.evaluate(black_box(&q), &mut s))
        });
        // The CDTS with every time derivative (J̇1, J̇2, J̇r, J̇a): the backend's own rates where
        // it has them, else the pass over dual numbers. The target: at most 2x the CDTS alone.
        let rates = arms.rates();
        let mut r = rates.state();
        let dq: Vec<f64> = (0..14).map(|k| 0.3 * (k as f64 * 0.7).cos()).collect();
        c.bench_function(&format!("{name}/cdts_with_rates/{}", convention.name()), |b| {
            b.iter(|| rates.evaluate(black_box(&q), &dq, &mut r))
        });
    }
}

fn kinematics(c: &mut Criterion) {
    each_backend!(B => {
        bench_kinematics::<DualQuaternion<f64>, B>(c);
        bench_kinematics::<Motor<f64>, B>(c);
        bench_kinematics::<cdts_pga::Motor<f64>, B>(c);
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = kinematics
}
criterion_main!(benches);
