//! Which computation answers: each algebra's own operations, or the canonical chart.
//!
//! [`Backend::Native`] calls the algebra's own `exp`/`log` (CGA's in blades, DQ's as dual
//! extensions; an algebra that brings only a product falls back to the chart). [`Backend::Canonical`]
//! maps every algebra onto the unit dual quaternion by its constant signed permutation
//! ([`crate::Chart`]) and runs the formulas of [`crate::canonical`] there: the fast path, and the
//! same numbers for every algebra up to that permutation.

use crate::canonical::{self, LogConvention};
use crate::chart::jacobian_to_own;
use crate::error::AlgebraError;
use crate::motor::{ExpJacobian, Generator, LogWithJacobian, MotorAlgebra};
use crate::MotorChart;
use std::fmt;
use std::str::FromStr;

/// The computation behind kinematics, the CDTS and the tasks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Backend {
    /// Each algebra in its own terms: its product for every composition, its own exp and log.
    Native,
    /// Everything in the canonical (dual-quaternion) chart: the fast kernel.
    #[default]
    Canonical,
}

impl Backend {
    /// Both backends.
    pub const ALL: [Backend; 2] = [Backend::Native, Backend::Canonical];

    /// The lower-case name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Backend::Native => "native",
            Backend::Canonical => "canonical",
        }
    }

    /// `exp(g)` and its Jacobian, by this backend.
    #[inline]
    pub fn exp_with_jacobian<A: MotorAlgebra>(
        self,
        g: &Generator<A::Scalar>,
        c: LogConvention,
    ) -> (A, ExpJacobian<A::Scalar>) {
        match self {
            Backend::Native => A::exp_with_jacobian(g, c),
            Backend::Canonical => chart_exp_with_jacobian(g, c),
        }
    }

    /// `log(m)` and its Jacobian, by this backend, without the unit check.
    #[inline]
    pub fn log_with_jacobian_unchecked<A: MotorAlgebra>(self, m: &A, c: LogConvention) -> LogWithJacobian<A::Scalar> {
        match self {
            Backend::Native => m.log_with_jacobian_unchecked(c),
            Backend::Canonical => chart_log_with_jacobian_unchecked(m, c),
        }
    }

    /// `log(m)` by this backend: finite unit motors only.
    #[inline]
    pub fn log<A: MotorAlgebra>(self, m: &A, c: LogConvention) -> Result<Generator<A::Scalar>, AlgebraError> {
        match self {
            Backend::Native => m.log(c),
            Backend::Canonical => {
                let x = m.to_canonical();
                canonical::check_loggable(&x, "log")?;
                Ok(A::GENERATOR_CHART.from_canonical(&canonical::log_unchecked(&x, c)))
            }
        }
    }
}

impl fmt::Display for Backend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Backend {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "native" => Ok(Backend::Native),
            "canonical" => Ok(Backend::Canonical),
            other => Err(format!("unknown backend {other:?}: expected \"native\" or \"canonical\"")),
        }
    }
}

/// `exp(g)` through the chart.
#[inline]
pub fn chart_exp<A: MotorAlgebra>(g: &Generator<A::Scalar>, c: LogConvention) -> A {
    A::from_canonical(&canonical::exp(&A::GENERATOR_CHART.to_canonical(g), c))
}

/// `exp(g)` and its Jacobian through the chart (own coordinates on both sides).
#[inline]
pub fn chart_exp_with_jacobian<A: MotorAlgebra>(
    g: &Generator<A::Scalar>,
    c: LogConvention,
) -> (A, ExpJacobian<A::Scalar>) {
    let (m, j) = canonical::exp_with_jacobian(&A::GENERATOR_CHART.to_canonical(g), c);
    (A::from_canonical(&m), jacobian_to_own(&j, &A::CHART, &A::GENERATOR_CHART))
}

/// `log(m)` and its Jacobian through the chart, without the unit check.
#[inline]
pub fn chart_log_with_jacobian_unchecked<A: MotorAlgebra>(m: &A, c: LogConvention) -> LogWithJacobian<A::Scalar> {
    let (g, j) = canonical::log_with_jacobian_unchecked(&m.to_canonical(), c);
    (A::GENERATOR_CHART.from_canonical(&g), jacobian_to_own(&j, &A::GENERATOR_CHART, &A::CHART))
}
