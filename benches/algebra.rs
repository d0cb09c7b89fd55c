//! Motor product, exp and log (with and without Jacobians) of both backends, both conventions.

use cdts_algebra::MotorChart;
use cdts_algebra::{Generator, LogConvention, MotorAlgebra};
use cdts_cga::Motor;
use cdts_dq::DualQuaternion;
use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::{UnitQuaternion, Vector3};
use std::hint::black_box;

fn sample<A: MotorAlgebra<Scalar = f64>>(k: f64) -> A {
    A::from_rotation_translation(
        &UnitQuaternion::from_scaled_axis(Vector3::new(0.3 + k, -0.7, 1.1)),
        &Vector3::new(0.4, -0.2 * k, 0.9),
    )
}

fn bench_algebra<A: MotorAlgebra<Scalar = f64>>(c: &mut Criterion) {
    let (a, b) = (sample::<A>(0.1), sample::<A>(0.5));
    let name = A::NAME;
    c.bench_function(&format!("{name}/product"), |bench| bench.iter(|| black_box(a).compose(&black_box(b))));
    for conv in LogConvention::ALL {
        // The sample motors are unit and far from a full turn: their log exists.
        let Ok(g) = a.log(conv) else { continue };
        let g: Generator<f64> = g;
        let cn = conv.name();
        c.bench_function(&format!("{name}/exp/{cn}"), |bench| bench.iter(|| A::exp(&black_box(g), conv)));
        c.bench_function(&format!("{name}/log/{cn}"), |bench| bench.iter(|| black_box(a).log(conv)));
        c.bench_function(&format!("{name}/exp_with_jacobian/{cn}"), |bench| {
            bench.iter(|| A::exp_with_jacobian(&black_box(g), conv))
        });
        c.bench_function(&format!("{name}/log_with_jacobian/{cn}"), |bench| {
            bench.iter(|| black_box(a).log_with_jacobian(conv))
        });
    }
}

fn algebra(c: &mut Criterion) {
    bench_algebra::<DualQuaternion<f64>>(c);
    bench_algebra::<Motor<f64>>(c);
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(300)).measurement_time(std::time::Duration::from_secs(1));
    targets = algebra
}
criterion_main!(benches);
