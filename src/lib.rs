#![doc = include_str!("../README.md")]
//! The `cdts` program's library: the reports and command-line front ends, shared by the binary,
//! the tests and the benches.

pub mod algebra_report;
pub mod batch;
pub mod bench;
pub mod compare;
pub mod dynamics_cli;
pub mod eval;
pub mod experiments;
pub mod files;
pub mod registry;
pub mod rng;
pub mod tasks_report;
