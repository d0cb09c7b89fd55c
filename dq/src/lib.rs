//! # cdts-dq: dual quaternions
//!
//! [`DualQuaternion`] with DQ Robotics' conventions (`vec8 = [1, i, j, k, ε, εi, εj, εk]`, Hamilton
//! product, `x = r + ½ ε t r`), implementing [`cdts_algebra::MotorAlgebra`]; Plücker lines
//! ([`PluckerLine`]) and planes ([`DqPlane`]) as the DQ counterparts of CGA primitives.
//!
//! Deliberate differences from DQ Robotics: `log(-1)` and `pow(-1, ½)` are a typed error
//! ([`cdts_algebra::AlgebraError::FullTurn`]) instead of `0` and `1` (which `exp` does not
//! invert), and small rotations keep full precision (`atan2` and series, not `acos`).

mod distance;
mod dual_quaternion;
pub mod exp_log;
mod line;
mod plane;

pub use dual_quaternion::{DualQuaternion, DQ};
pub use line::PluckerLine;
pub use plane::DqPlane;
