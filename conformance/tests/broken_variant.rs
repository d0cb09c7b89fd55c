//! The suite can fail: the dual quaternions with a product that drops the rotation of the
//! second translation, `(r1 r2, t1 + t2)`, fail it, and so do they with one sign of their blade
//! table flipped (which the native kinematics pass reads); the failure names the quantity.

use cdts_algebra::{Chart, Coefficients, MotorAlgebra, MotorChart, RigidMotion};
use cdts_conformance::{algebra, kinematics, Config};
use cdts_dq::DualQuaternion;
use nalgebra::UnitQuaternion;

type Dq = DualQuaternion<f64>;

/// Poses whose composition forgets to rotate the second translation.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Unrotated(Dq);

impl RigidMotion for Unrotated {
    type Scalar = f64;
    type Coefficients = cdts_algebra::Coefficients<f64>;
    const NAME: &'static str = "unrotated";
    const BASIS: &'static [&'static str] = Dq::BASIS;
    const GENERATOR_BASIS: [&'static str; 6] = Dq::GENERATOR_BASIS;
    const GENERATOR_CHART: Chart<6> = Dq::GENERATOR_CHART;
    fn from_coefficients(c: &Coefficients<f64>) -> Self {
        Unrotated(Dq::from_coefficients(c))
    }
    fn coefficients(&self) -> Coefficients<f64> {
        self.0.coefficients()
    }
    fn compose(&self, rhs: &Self) -> Self {
        let ((r1, t1), (r2, t2)) = (self.0.to_rotation_translation(), rhs.0.to_rotation_translation());
        let r = UnitQuaternion::from_matrix(&(r1 * r2));
        Unrotated(Dq::from_rotation_translation(&r, &(t1 + t2)))
    }
    fn reverse(&self) -> Self {
        Unrotated(self.0.reverse())
    }
    cdts_algebra::blade_motion!(f64);
}

impl MotorAlgebra for Unrotated {
    const CHART: Chart<8> = Dq::CHART;
    const PRODUCTS: cdts_algebra::sparse::BladeProducts = Dq::PRODUCTS;
}

#[test]
fn the_suite_reports_a_product_that_does_not_rotate_the_translation() {
    let config = Config { cases: 16 };
    let failure = algebra::group_laws::<Unrotated>(&config).expect_err("the group laws hold for a wrong product");
    assert_eq!((failure.check, failure.algebra), ("group_laws", "unrotated"));
    assert!(failure.to_string().contains("differs by"), "{failure}");
    let failure = kinematics::dual_arm::<Unrotated>(&config).expect_err("the CDTS matched with a wrong product");
    assert!(failure.message.contains("against the reference"), "{failure}");
}

/// The dual quaternions with the sign of `i ε i` flipped in the blade table the native
/// kinematics reads (their product itself is right).
#[derive(Clone, Copy, Debug, PartialEq)]
struct FlippedTable(Dq);

const fn flipped() -> cdts_algebra::sparse::BladeProducts {
    let mut table = Dq::PRODUCTS;
    table[1][5].1 = -table[1][5].1;
    table
}

impl RigidMotion for FlippedTable {
    type Scalar = f64;
    type Coefficients = cdts_algebra::Coefficients<f64>;
    const NAME: &'static str = "flipped table";
    const BASIS: &'static [&'static str] = Dq::BASIS;
    const GENERATOR_BASIS: [&'static str; 6] = Dq::GENERATOR_BASIS;
    const GENERATOR_CHART: Chart<6> = Dq::GENERATOR_CHART;
    fn from_coefficients(c: &Coefficients<f64>) -> Self {
        FlippedTable(Dq::from_coefficients(c))
    }
    fn coefficients(&self) -> Coefficients<f64> {
        self.0.coefficients()
    }
    fn compose(&self, rhs: &Self) -> Self {
        FlippedTable(self.0.compose(&rhs.0))
    }
    fn reverse(&self) -> Self {
        FlippedTable(self.0.reverse())
    }
    cdts_algebra::blade_motion!(f64);
}

impl MotorAlgebra for FlippedTable {
    const CHART: Chart<8> = Dq::CHART;
    const PRODUCTS: cdts_algebra::sparse::BladeProducts = flipped();
}

#[test]
fn the_suite_reports_a_wrong_blade_table() {
    let failure = kinematics::random_chains::<FlippedTable>(&Config { cases: 16 }).expect_err("random chains matched");
    assert!(failure.message.contains("native"), "{failure}");
}

#[test]
fn the_suite_passes_the_dual_quaternions() {
    cdts_conformance::run_all::<Dq>(&Config { cases: 8 }).unwrap_or_else(|f| panic!("{f:?}"));
}

#[test]
#[ignore = "prints the failures, for reading"]
fn print_failures() {
    let config = Config { cases: 16 };
    println!("{}", algebra::group_laws::<Unrotated>(&config).unwrap_err());
    println!("{}", kinematics::dual_arm::<Unrotated>(&config).unwrap_err());
    println!("{}", kinematics::random_chains::<FlippedTable>(&config).unwrap_err());
}
