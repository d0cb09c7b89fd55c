//! # cdts-conformance: the equivalence suite, for any representation of rigid motions
//!
//! Everything the workspace writes once (kinematics, the CDTS eq. 4-10, the pose tasks) runs on
//! any [`RigidMotion`] the kinematics runs on ([`OwnKinematics`]); this crate checks that a
//! representation plugged into it computes what the others do. It is the suite the workspace
//! runs on its own DQ, CGA and PGA, exported so that a representation written in another crate
//! (a unit quaternion and a translation, in `examples/pose-algebra`) runs the same checks:
//!
//! - [`algebra::group_laws`]: associativity, the reverse as an anti-automorphism and as the
//!   inverse, the antipode as the same pose, the chart there and back, and the product agreeing
//!   with the composition of poses (homogeneous matrices);
//! - [`algebra::rates`]: the rates of the product, the reverse, the antipode, the chart and the
//!   translation against central differences, and the twists against the chart's reading;
//! - [`algebra::exp_log`]: exp/log round trips under both conventions, and both Jacobians against
//!   central differences, at random generators and at the edge cases (small angles, π, beyond);
//! - [`kinematics::random_chains`]: forward kinematics of random robots (every class of placement
//!   and joint, prismatic ones too) against nalgebra isometries, and the analytic Jacobian against
//!   central differences;
//! - [`kinematics::dual_arm`]: the two-arm CDTS (M1 M2 Mr Ma, their analytic Jacobians against
//!   central differences, their geometric Jacobians in the three frames, both exp/log
//!   conventions, the pose tasks' residuals and Jacobians) on random robots, bases and
//!   configurations, against the dual-quaternion reference of `cdts-dq`;
//! - [`distance::distances`], for an algebra that measures ([`DistanceAlgebra`](cdts_algebra::DistanceAlgebra)):
//!   point-point, point-plane, point-line and line-line distances (parallel lines too) against
//!   Euclidean geometry, and their rates against central differences along random motions.
//!
//! Comparisons between algebras go through quantities that do not depend on the representation:
//! poses as homogeneous matrices, 6 x n geometric Jacobians, task residuals. Each check runs both
//! kinematics backends. A failure ([`Failure`]) names the check, the algebra, the quantity, the
//! difference and the smallest failing draw proptest's shrinking found.
//!
//! ```
//! // The whole suite on the dual quaternions, with few cases (a test would use the default).
//! let config = cdts_conformance::Config { cases: 4 };
//! cdts_conformance::run_all::<cdts_dq::DualQuaternion<f64>>(&config).unwrap();
//! ```
//!
//! In a crate's tests, [`conformance_tests!`] writes one `#[test]` per check.

pub mod algebra;
pub mod distance;
pub mod kinematics;
pub mod strategies;

use cdts_algebra::RigidMotion;
use cdts_core::kinematics::OwnKinematics;
use proptest::strategy::Strategy;
use proptest::test_runner::{Config as RunnerConfig, TestCaseError, TestError, TestRng, TestRunner};
use std::fmt;

/// How many random cases each check draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Config {
    /// Cases per check (the edge cases are always all run).
    pub cases: u32,
}

impl Default for Config {
    fn default() -> Self {
        Config { cases: 64 }
    }
}

/// A check that did not hold.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    /// The check (`group_laws`, `exp_log`, ...).
    pub check: &'static str,
    /// The representation's [`RigidMotion::NAME`].
    pub algebra: &'static str,
    /// What differed, by how much, and the (shrunk) draw at which it did.
    pub message: String,
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} fails {}: {}", self.algebra, self.check, self.message)
    }
}

impl std::error::Error for Failure {}

/// `Err` naming `quantity` and its difference when `difference` is not below `tolerance` (a NaN
/// fails too).
pub(crate) fn within(quantity: &str, difference: f64, tolerance: f64) -> Result<(), TestCaseError> {
    if difference < tolerance {
        Ok(())
    } else {
        Err(TestCaseError::fail(format!("{quantity} differs by {difference:e} (tolerance {tolerance:e})")))
    }
}

/// Runs `test` on `config.cases` draws of `strategy` from a fixed seed (the same cases on every
/// run and machine), shrinking a failure to its smallest draw.
pub(crate) fn run_cases<A: RigidMotion, S: Strategy>(
    check: &'static str,
    config: &Config,
    strategy: S,
    test: impl Fn(S::Value) -> Result<(), TestCaseError>,
) -> Result<(), Failure>
where
    S::Value: fmt::Debug,
{
    let runner_config = RunnerConfig { cases: config.cases, failure_persistence: None, ..RunnerConfig::default() };
    let rng = TestRng::deterministic_rng(runner_config.rng_algorithm);
    let mut runner = TestRunner::new_with_rng(runner_config, rng);
    runner.run(&strategy, test).map_err(|e| Failure {
        check,
        algebra: A::NAME,
        message: match e {
            TestError::Fail(reason, draw) => format!("{reason}, at {draw:?}"),
            TestError::Abort(reason) => format!("aborted: {reason}"),
        },
    })
}

/// Every check of the suite on `A`; all failures, not only the first.
pub fn run_all<A: OwnKinematics<Scalar = f64>>(config: &Config) -> Result<(), Vec<Failure>> {
    let results = [
        algebra::group_laws::<A>(config),
        algebra::rates::<A>(config),
        algebra::exp_log::<A>(config),
        algebra::exp_log_edges::<A>(),
        kinematics::random_chains::<A>(config),
        kinematics::dual_arm::<A>(config),
    ];
    let failures: Vec<Failure> = results.into_iter().filter_map(Result::err).collect();
    if failures.is_empty() {
        Ok(())
    } else {
        Err(failures)
    }
}

/// One `#[test]` per check of the suite for the representation `$algebra`, in a module `$name`:
///
/// ```ignore
/// cdts_conformance::conformance_tests!(pose_suite, my_crate::Pose<f64>);
/// ```
#[macro_export]
macro_rules! conformance_tests {
    ($name:ident, $algebra:ty) => {
        $crate::conformance_tests!($name, $algebra, $crate::Config::default());
    };
    ($name:ident, $algebra:ty, $config:expr) => {
        mod $name {
            #[allow(unused_imports)]
            use super::*;
            fn config() -> $crate::Config {
                $config
            }
            // Expands only into `#[test]` functions: a failed check fails its test, by panicking
            // with the failure's message, which is how the test harness reports one.
            fn check(result: Result<(), $crate::Failure>) {
                if let Err(failure) = result {
                    panic!("{failure}");
                }
            }
            #[test]
            fn group_laws() {
                check($crate::algebra::group_laws::<$algebra>(&config()));
            }
            #[test]
            fn rates() {
                check($crate::algebra::rates::<$algebra>(&config()));
            }
            #[test]
            fn exp_log() {
                check($crate::algebra::exp_log::<$algebra>(&config()));
            }
            #[test]
            fn exp_log_edges() {
                check($crate::algebra::exp_log_edges::<$algebra>());
            }
            #[test]
            fn random_chains() {
                check($crate::kinematics::random_chains::<$algebra>(&config()));
            }
            #[test]
            fn dual_arm() {
                check($crate::kinematics::dual_arm::<$algebra>(&config()));
            }
        }
    };
}
