//! The (algebra, backend) instances the package holds, in one list. Each class keeps its Rust
//! object in an enum with one variant per pair (`CgaCanonical`, `CgaNative`, `DqCanonical`, ...);
//! these macros are the one dispatch from a variant to code written once over the algebra and
//! the backend types.

/// Runs `$body` with `$x` bound to the payload of `$value`, an enum of one variant per instance.
macro_rules! for_each_instance {
    ($value:expr, $Enum:ident, $x:ident => $body:expr) => {
        match $value {
            $Enum::CgaCanonical($x) => $body,
            $Enum::CgaNative($x) => $body,
            $Enum::DqCanonical($x) => $body,
            $Enum::DqNative($x) => $body,
            $Enum::PgaCanonical($x) => $body,
            $Enum::PgaNative($x) => $body,
        }
    };
}

/// Runs `$body` with the payloads of two enums of the same instance (`$other` if they differ,
/// which the classes never let happen).
macro_rules! for_each_pair {
    ($a:expr, $b:expr, $E1:ident, $E2:ident, ($x:ident, $y:ident) => $body:expr, else $other:expr) => {
        match ($a, $b) {
            ($E1::CgaCanonical($x), $E2::CgaCanonical($y)) => $body,
            ($E1::CgaNative($x), $E2::CgaNative($y)) => $body,
            ($E1::DqCanonical($x), $E2::DqCanonical($y)) => $body,
            ($E1::DqNative($x), $E2::DqNative($y)) => $body,
            ($E1::PgaCanonical($x), $E2::PgaCanonical($y)) => $body,
            ($E1::PgaNative($x), $E2::PgaNative($y)) => $body,
            _ => $other,
        }
    };
}

/// Builds the variant of `$Enum` for the named algebra and backend, with the types `$A` (the
/// motor) and `$B` (the backend) bound in `$cga` (CGA's instance) and `$motor` (DQ's and PGA's).
macro_rules! instance_of {
    ($algebra:expr, $backend:expr, $Enum:ident, |$A:ident, $B:ident| cga: $cga:expr, motor: $motor:expr) => {{
        use crate::options::Algebra;
        use cdts_algebra::Backend;
        match ($algebra, $backend) {
            (Algebra::Cga, Backend::Canonical) => {
                type $A = crate::instances::Cga;
                type $B = cdts_algebra::Canonical;
                $Enum::CgaCanonical($cga)
            }
            (Algebra::Cga, Backend::Native) => {
                type $A = crate::instances::Cga;
                type $B = cdts_algebra::Native;
                $Enum::CgaNative($cga)
            }
            (Algebra::Dq, Backend::Canonical) => {
                type $A = crate::instances::Dq;
                type $B = cdts_algebra::Canonical;
                $Enum::DqCanonical($motor)
            }
            (Algebra::Dq, Backend::Native) => {
                type $A = crate::instances::Dq;
                type $B = cdts_algebra::Native;
                $Enum::DqNative($motor)
            }
            (Algebra::Pga, Backend::Canonical) => {
                type $A = crate::instances::Pga;
                type $B = cdts_algebra::Canonical;
                $Enum::PgaCanonical($motor)
            }
            (Algebra::Pga, Backend::Native) => {
                type $A = crate::instances::Pga;
                type $B = cdts_algebra::Native;
                $Enum::PgaNative($motor)
            }
        }
    }};
}

/// Declares an enum of one variant per instance: `$Cga<A, B>` for CGA's, `$Motor<A, B>` for DQ's
/// and PGA's (each a type of two parameters, the motor and the backend).
macro_rules! instance_enum {
    ($(#[$meta:meta])* $vis:vis enum $Name:ident { cga: $Cga:ident, motor: $Motor:ident }) => {
        $(#[$meta])*
        $vis enum $Name {
            CgaCanonical($Cga<crate::instances::Cga, cdts_algebra::Canonical>),
            CgaNative($Cga<crate::instances::Cga, cdts_algebra::Native>),
            DqCanonical($Motor<crate::instances::Dq, cdts_algebra::Canonical>),
            DqNative($Motor<crate::instances::Dq, cdts_algebra::Native>),
            PgaCanonical($Motor<crate::instances::Pga, cdts_algebra::Canonical>),
            PgaNative($Motor<crate::instances::Pga, cdts_algebra::Native>),
        }
    };
}

pub(crate) use {for_each_instance, for_each_pair, instance_enum, instance_of};

/// The motor types of the instances.
pub type Cga = cdts_cga::Motor<f64>;
/// See [`Cga`].
pub type Dq = cdts_dq::DualQuaternion<f64>;
/// See [`Cga`].
pub type Pga = cdts_pga::Motor<f64>;
