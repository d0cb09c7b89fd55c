//! The exported equivalence suite (`cdts-conformance`) on the workspace's three algebras: what an
//! algebra plugged in from another crate runs, the same checks.

use cdts_conformance::{conformance_tests, Config};

conformance_tests!(dual_quaternions, cdts_dq::DualQuaternion<f64>, Config { cases: 256 });
conformance_tests!(cga_motors, cdts_cga::Motor<f64>, Config { cases: 256 });
conformance_tests!(pga_motors, cdts_pga::Motor<f64>, Config { cases: 256 });

/// The multiplication matrices, which only an 8-blade motor algebra has.
#[test]
fn the_blade_matrices_are_the_product() {
    let config = Config { cases: 256 };
    cdts_conformance::algebra::blade_matrices::<cdts_dq::DualQuaternion<f64>>(&config).unwrap();
    cdts_conformance::algebra::blade_matrices::<cdts_cga::Motor<f64>>(&config).unwrap();
    cdts_conformance::algebra::blade_matrices::<cdts_pga::Motor<f64>>(&config).unwrap();
}

/// The distances of each algebra that measures, against Euclidean geometry and central
/// differences (`cdts_conformance::distance`).
mod distances {
    use cdts_conformance::{distance::distances, Config};
    const CONFIG: Config = Config { cases: 256 };

    #[test]
    fn dual_quaternions() {
        distances::<cdts_dq::DualQuaternion<f64>>(&CONFIG).unwrap();
    }

    #[test]
    fn cga_motors() {
        distances::<cdts_cga::Motor<f64>>(&CONFIG).unwrap();
    }

    #[test]
    fn pga_motors() {
        distances::<cdts_pga::Motor<f64>>(&CONFIG).unwrap();
    }
}
