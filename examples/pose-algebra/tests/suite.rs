//! The exported equivalence suite on the pose: every check, at the workspace's own count.

use cdts_conformance::{conformance_tests, Config};

conformance_tests!(pose_suite, pose_algebra::Pose<f64>, Config { cases: 256 });
