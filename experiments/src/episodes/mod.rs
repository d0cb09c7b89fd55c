//! Episodes of the research sweeps (`python -m cdts.sweep`), each the experiments' own code run on
//! one drawn problem and summarised by its outcome. An episode is a pure function of its
//! arguments: the same arguments give the same outcome, bit for bit, its timing fields aside, and
//! it runs on the calling thread only.
//!
//! - [`balance_plate`]: the `balance-plate` loop under given pushes.
//! - [`ik_basin`]: one of the paper's inverse-kinematics tasks, in one algebra's formulation,
//!   from a given start towards a given target.

mod balance_plate;
mod ik_basin;

pub use balance_plate::{balance_plate, outcome, BalanceOutcome, RECOVERY_BOUND_S};
pub use ik_basin::{ik_basin, task_error, Formulation, IkOutcome, IkTarget, CONVERGED, FORMULATIONS};
