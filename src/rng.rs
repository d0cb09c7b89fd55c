//! A small deterministic random generator, so that every report is reproducible.

use cdts_algebra::MotorAlgebra;
use cdts_algebra::MotorChart;
use nalgebra::{UnitQuaternion, Vector3};

/// A small deterministic generator (SplitMix64), so that the report is reproducible.
pub struct SplitMix(pub u64);

impl SplitMix {
    /// A uniform sample in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        let u = ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }

    /// A random unit motor (rotation vector and translation up to 2 per axis).
    pub fn motor<A: MotorAlgebra<Scalar = f64>>(&mut self) -> A {
        let mut v = || Vector3::new(self.uniform(-2.0, 2.0), self.uniform(-2.0, 2.0), self.uniform(-2.0, 2.0));
        let (r, t) = (v(), v());
        A::from_rotation_translation(&UnitQuaternion::from_scaled_axis(r), &t)
    }

    /// A configuration uniformly inside the limits.
    pub fn configuration(&mut self, lower: &[f64], upper: &[f64]) -> Vec<f64> {
        lower.iter().zip(upper).map(|(l, u)| self.uniform(*l, *u)).collect()
    }
}
