//! Which computation answers: each algebra's own operations, or the canonical chart.
//!
//! Each backend is a type implementing [`MotorBackend`] ([`Native`], [`Canonical`]); the enum
//! [`Backend`] is its name, for command lines and requests.
//!
//! [`Native`] calls the algebra's own `exp`/`log` (CGA's in blades, DQ's as dual
//! extensions; an algebra that brings only a product falls back to the chart). [`Canonical`]
//! maps every algebra onto the unit dual quaternion by its constant signed permutation
//! ([`crate::Chart`]) and runs the formulas of [`crate::canonical`] there: the fast path, and the
//! same numbers for every algebra up to that permutation.

use crate::canonical::{self, LogConvention};
use crate::error::AlgebraError;
use crate::motor::{ExpJacobianOf, Generator, LogWithJacobianOf, RigidMotion};
use std::fmt;
use std::str::FromStr;

/// The name of a backend: the runtime choice (`--backend`, a request's `"backend"`), mapped to
/// its type ([`Native`], [`Canonical`]) once, at the edge.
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
}

/// A backend as a type: the computation that answers exp and log for kinematics, the CDTS and
/// the tasks. Code written once is generic over it (`B: MotorBackend`); the runtime name
/// ([`Backend`]) picks the type once, at the edge of a program.
pub trait MotorBackend: Copy + Default + fmt::Debug + Send + Sync + 'static {
    /// The name of this backend.
    const NAME: Backend;

    /// `exp(g)` and its Jacobian.
    fn exp_with_jacobian<A: RigidMotion>(g: &Generator<A::Scalar>, c: LogConvention) -> (A, ExpJacobianOf<A>);

    /// `log(m)` and its Jacobian, without the unit check.
    fn log_with_jacobian_unchecked<A: RigidMotion>(m: &A, c: LogConvention) -> LogWithJacobianOf<A>;

    /// `log(m)`: finite unit motors only.
    fn log<A: RigidMotion>(m: &A, c: LogConvention) -> Result<Generator<A::Scalar>, AlgebraError>;
}

/// Each algebra in its own terms: its product for every composition, its own exp and log.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Native;

/// Everything in the canonical (dual-quaternion) chart: the fast kernel, shared by all algebras.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Canonical;

impl MotorBackend for Native {
    const NAME: Backend = Backend::Native;

    #[inline]
    fn exp_with_jacobian<A: RigidMotion>(g: &Generator<A::Scalar>, c: LogConvention) -> (A, ExpJacobianOf<A>) {
        A::exp_with_jacobian(g, c)
    }

    #[inline]
    fn log_with_jacobian_unchecked<A: RigidMotion>(m: &A, c: LogConvention) -> LogWithJacobianOf<A> {
        m.log_with_jacobian_unchecked(c)
    }

    #[inline]
    fn log<A: RigidMotion>(m: &A, c: LogConvention) -> Result<Generator<A::Scalar>, AlgebraError> {
        m.log(c)
    }
}

impl MotorBackend for Canonical {
    const NAME: Backend = Backend::Canonical;

    #[inline]
    fn exp_with_jacobian<A: RigidMotion>(g: &Generator<A::Scalar>, c: LogConvention) -> (A, ExpJacobianOf<A>) {
        chart_exp_with_jacobian(g, c)
    }

    #[inline]
    fn log_with_jacobian_unchecked<A: RigidMotion>(m: &A, c: LogConvention) -> LogWithJacobianOf<A> {
        chart_log_with_jacobian_unchecked(m, c)
    }

    #[inline]
    fn log<A: RigidMotion>(m: &A, c: LogConvention) -> Result<Generator<A::Scalar>, AlgebraError> {
        chart_log(m, c)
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

/// `log(m)` through the chart: finite unit motors only.
#[inline]
pub fn chart_log<A: RigidMotion>(m: &A, c: LogConvention) -> Result<Generator<A::Scalar>, AlgebraError> {
    let x = m.to_canonical();
    canonical::check_loggable(&x, "log")?;
    Ok(A::GENERATOR_CHART.from_canonical(&canonical::log_unchecked(&x, c)))
}

/// `exp(g)` through the chart.
#[inline]
pub fn chart_exp<A: RigidMotion>(g: &Generator<A::Scalar>, c: LogConvention) -> A {
    A::from_canonical(&canonical::exp(&A::GENERATOR_CHART.to_canonical(g), c))
}

/// `exp(g)` and its Jacobian through the chart (own coordinates on both sides).
#[inline]
pub fn chart_exp_with_jacobian<A: RigidMotion>(g: &Generator<A::Scalar>, c: LogConvention) -> (A, ExpJacobianOf<A>) {
    let (m, j) = canonical::exp_with_jacobian(&A::GENERATOR_CHART.to_canonical(g), c);
    let own = A::from_canonical(&m);
    (own, own.exp_jacobian_to_own(&j))
}

/// `log(m)` and its Jacobian through the chart, without the unit check.
#[inline]
pub fn chart_log_with_jacobian_unchecked<A: RigidMotion>(m: &A, c: LogConvention) -> LogWithJacobianOf<A> {
    let (g, j) = canonical::log_with_jacobian_unchecked(&m.to_canonical(), c);
    (A::GENERATOR_CHART.from_canonical(&g), m.log_jacobian_to_own(&j))
}
