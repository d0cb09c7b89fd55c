//! The suite can fail: a pose whose composition drops the rotation of the second translation,
//! `(q1 q2, t1 + t2)`, fails it, and the failure names the quantity.

use cdts_algebra::{Chart, Coefficients, Generator, LogConvention, RigidMotion};
use cdts_conformance::{algebra, kinematics, Config};
use nalgebra::SVector;
use pose_algebra::Pose;

type P = Pose<f64>;

/// The pose with the wrong product (everything else is the pose's own).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Unrotated(P);

impl RigidMotion for Unrotated {
    type Scalar = f64;
    type Coefficients = SVector<f64, 7>;
    const NAME: &'static str = "unrotated pose";
    const BASIS: &'static [&'static str] = P::BASIS;
    const GENERATOR_BASIS: [&'static str; 6] = P::GENERATOR_BASIS;
    const GENERATOR_CHART: Chart<6> = P::GENERATOR_CHART;

    fn from_coefficients(c: &SVector<f64, 7>) -> Self {
        Unrotated(P::from_coefficients(c))
    }
    fn coefficients(&self) -> SVector<f64, 7> {
        self.0.coefficients()
    }
    /// Wrong on purpose: `(q1 q2, t1 + t2)`.
    fn compose(&self, rhs: &Self) -> Self {
        Unrotated(Pose::new(self.0.rotation * rhs.0.rotation, self.0.translation + rhs.0.translation))
    }
    fn reverse(&self) -> Self {
        Unrotated(self.0.reverse())
    }
    fn to_canonical(&self) -> Coefficients<f64> {
        self.0.to_canonical()
    }
    fn from_canonical(c: &Coefficients<f64>) -> Self {
        Unrotated(P::from_canonical(c))
    }
    fn canonical_rate(&self, rate: &Self) -> Coefficients<f64> {
        self.0.canonical_rate(&rate.0)
    }
    fn own_rate(&self, rate: &Coefficients<f64>) -> Self {
        Unrotated(self.0.own_rate(rate))
    }
    fn exp(g: &Generator<f64>, c: LogConvention) -> Self {
        Unrotated(P::exp(g, c))
    }
    fn log(&self, c: LogConvention) -> Result<Generator<f64>, cdts_algebra::AlgebraError> {
        self.0.log(c)
    }
}

impl cdts_core::kinematics::OwnKinematics for Unrotated {
    type Arm = cdts_core::kinematics::ComposedArm<Self>;
}

#[test]
fn the_suite_reports_a_product_that_does_not_rotate_the_translation() {
    let config = Config { cases: 16 };
    let failure = algebra::group_laws::<Unrotated>(&config).expect_err("the group laws hold for a wrong product");
    assert_eq!((failure.check, failure.algebra), ("group_laws", "unrotated pose"));
    assert!(failure.to_string().contains("differs by"), "{failure}");
    let failure = algebra::rates::<Unrotated>(&config).expect_err("the rates matched a wrong product");
    assert!(failure.message.contains("the rate of a b"), "{failure}");
    let failure = kinematics::dual_arm::<Unrotated>(&config).expect_err("the CDTS matched with a wrong product");
    assert!(failure.message.contains("against the reference"), "{failure}");
    let failure = kinematics::random_chains::<Unrotated>(&config).expect_err("random chains matched");
    assert!(failure.check == "random_chains" && failure.message.contains("differs by"), "{failure}");
}

#[test]
fn the_suite_passes_the_pose() {
    cdts_conformance::run_all::<P>(&Config { cases: 8 }).unwrap_or_else(|f| panic!("{f:?}"));
}
