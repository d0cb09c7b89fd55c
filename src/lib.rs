#![doc = include_str!("../README.md")]
// The book's chapters with Rust examples: their code runs as doctests of this crate.
#![doc = include_str!("../docs/src/algebras.md")]
#![doc = include_str!("../docs/src/kinematics.md")]
//! The `cdts` program's library: the reports and command-line front ends, shared by the binary,
//! the tests and the benches.

pub mod algebra_report;
pub mod bench;
pub mod compare;
pub mod files;
pub mod rng;
pub mod tasks_report;

// The request API lives in `cdts-api`; the program's own paths to it.
pub use cdts_api::dynamics as dynamics_cli;
pub use cdts_api::{batch, eval, registry, schema, with_algebra};
/// The experiments, from their own crate.
pub use cdts_experiments as experiments;

/// The most random configurations a report takes (`--samples`).
pub const MAX_SAMPLES: u64 = 100_000;
