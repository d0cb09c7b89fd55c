//! The algebras the program knows, in one place: their names as the command line, the requests
//! and Python spell them, their coefficient names, and [`with_algebra!`](crate::with_algebra),
//! which runs code written once over `MotorAlgebra` for the algebra a user named. Adding an
//! algebra to the program is a variant here and an arm in the macro.

use cdts_algebra::RigidMotion;

/// A motor algebra of the program (`--algebra`, a request's `"algebra"`, Python's `algebra=`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Algebra {
    /// Conformal geometric algebra G(4,1) motors.
    Cga,
    /// Dual quaternions.
    Dq,
    /// Projective geometric algebra G(3,0,1) motors.
    Pga,
}

impl std::fmt::Display for Algebra {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The double-precision motor type of each algebra, for [`with_algebra!`](crate::with_algebra).
pub type Cga = cdts_cga::Motor<f64>;
/// See [`Cga`].
pub type Dq = cdts_dq::DualQuaternion<f64>;
/// See [`Cga`].
pub type Pga = cdts_pga::Motor<f64>;

impl Algebra {
    /// Every algebra, in the order tables list them.
    pub const ALL: [Algebra; 3] = [Algebra::Cga, Algebra::Dq, Algebra::Pga];

    /// The name on the command line, in JSON and in Python (the motor type's `NAME`).
    pub fn name(self) -> &'static str {
        crate::with_algebra!(self, A => <A as RigidMotion>::NAME)
    }

    /// Parses a [`name`](Algebra::name).
    pub fn parse(s: &str) -> Result<Self, String> {
        Algebra::ALL.into_iter().find(|a| a.name() == s).ok_or_else(|| {
            let names: Vec<String> = Algebra::ALL.iter().map(|a| format!("\"{}\"", a.name())).collect();
            format!(
                "unknown algebra '{s}' (expected {} or {})",
                names[..names.len() - 1].join(", "),
                names[names.len() - 1]
            )
        })
    }

    /// The names of the 8 motor coefficients, in the algebra's order.
    pub fn motor_basis(self) -> &'static [&'static str] {
        crate::with_algebra!(self, A => <A as RigidMotion>::BASIS)
    }
}

/// Runs `$body` with the type `$A` bound to the double-precision motor of the named algebra:
/// `with_algebra!(algebra, A => Chain::<A>::new(model, &base).dof())`.
#[macro_export]
macro_rules! with_algebra {
    ($algebra:expr, $A:ident => $body:expr) => {
        match $algebra {
            $crate::registry::Algebra::Cga => {
                type $A = $crate::registry::Cga;
                $body
            }
            $crate::registry::Algebra::Dq => {
                type $A = $crate::registry::Dq;
                $body
            }
            $crate::registry::Algebra::Pga => {
                type $A = $crate::registry::Pga;
                $body
            }
        }
    };
}

/// The backend types, for [`with_backend!`](crate::with_backend).
pub use cdts_algebra::{Backend, Canonical, Native};

/// Runs `$body` with the type `$B` bound to the backend type the runtime name `$backend`
/// ([`Backend`]) stands for: the one dispatch from a user's choice to code generic over the
/// backend (`with_backend!(backend, B => DualArm::<A, B>::new(...))`).
#[macro_export]
macro_rules! with_backend {
    ($backend:expr, $B:ident => $body:expr) => {
        match $backend {
            $crate::registry::Backend::Native => {
                type $B = $crate::registry::Native;
                $body
            }
            $crate::registry::Backend::Canonical => {
                type $B = $crate::registry::Canonical;
                $body
            }
        }
    };
}

/// Runs `$body` once for each backend type, with `$B` bound to it: code written once over the
/// backend, run by every backend (`each_backend!(B => check(&arms.clone().with_backend::<B>()))`).
#[macro_export]
macro_rules! each_backend {
    ($B:ident => $body:expr) => {{
        {
            type $B = $crate::registry::Canonical;
            $body
        }
        {
            type $B = $crate::registry::Native;
            $body
        }
    }};
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_back_and_unknown_ones_are_listed() {
        for a in Algebra::ALL {
            assert_eq!(Algebra::parse(a.name()), Ok(a));
        }
        assert_eq!(
            Algebra::parse("quaternions").unwrap_err(),
            "unknown algebra 'quaternions' (expected \"cga\", \"dq\" or \"pga\")"
        );
        assert_eq!(Algebra::Dq.motor_basis()[0], "1");
    }
}
