//! Typed errors of the algebra layer.

use std::fmt;

/// Why an algebraic operation refused its input.
#[derive(Clone, Debug, PartialEq)]
pub enum AlgebraError {
    /// A coefficient is NaN or infinite.
    NonFinite {
        /// What was being computed.
        operation: &'static str,
    },
    /// The element is not a unit motor: `|r|² - 1` or `r·d` (the two conditions of a unit dual
    /// quaternion, in canonical coordinates) exceeds [`crate::canonical::unit_tolerance`].
    NotUnit {
        /// What was being computed.
        operation: &'static str,
        /// `max(| |r|² - 1 |, |r·d|)`.
        deviation: f64,
        /// The tolerance it exceeds ([`crate::canonical::unit_tolerance`] of the scalar).
        tolerance: f64,
    },
    /// The logarithm of a rotation by a full turn (the motor `-1` times a translation) is not
    /// unique: every axis is a solution. DQ Robotics returns 0 here, which `exp` does not invert.
    FullTurn {
        /// What was being computed.
        operation: &'static str,
    },
    /// A vector or matrix has the wrong length.
    Dimension {
        /// What was being read.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Length found.
        found: usize,
    },
    /// A geometric construction is degenerate (coincident points, zero direction, ...).
    Degenerate {
        /// What was being constructed or extracted, and why it failed.
        what: &'static str,
    },
}

impl fmt::Display for AlgebraError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AlgebraError::NonFinite { operation } => {
                write!(f, "{operation}: input has a NaN or infinite coefficient")
            }
            AlgebraError::NotUnit { operation, deviation, tolerance } => write!(
                f,
                "{operation}: input is not a unit motor (deviation {deviation:.3e} > tolerance {tolerance:.1e}); normalize it first"
            ),
            AlgebraError::FullTurn { operation } => write!(
                f,
                "{operation}: rotation by a full turn (motor -1): the logarithm is not unique"
            ),
            AlgebraError::Dimension { what, expected, found } => {
                write!(f, "{what}: expected {expected} values, found {found}")
            }
            AlgebraError::Degenerate { what } => write!(f, "degenerate geometry: {what}"),
        }
    }
}

impl std::error::Error for AlgebraError {}
