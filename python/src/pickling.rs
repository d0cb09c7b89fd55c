//! Pickling of the package's objects (`Chain`, `DualArm`, `Dynamics`): each reduces to a
//! constructor and what it was built from, the URDF's **text** (not its path, so that an object
//! unpickles on a Ray or Dask worker that has no such file), the end effector, the cut and the
//! base; a workspace is made anew on unpickling. The same protocol serves `pickle`, `copy`,
//! `multiprocessing`, Ray and Dask.

use crate::chain::Source;
use cdts_core::robot::{ChainCut, Pose};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use pyo3::prelude::*;
use std::collections::BTreeMap;
use std::sync::Arc;

/// A chain's source as a pickle carries it:
/// `(urdf text, ee_frame, root, {locked joint: value}, (translation, quaternion wxyz))`.
pub type SourceState = (String, String, Option<String>, BTreeMap<String, f64>, ([f64; 3], [f64; 4]));

/// `source` as a pickle carries it.
pub fn source_state(source: &Source) -> SourceState {
    let (t, r) = (source.base.translation, source.base.rotation.quaternion());
    (
        source.urdf.to_string(),
        source.model.ee_frame.clone(),
        source.cut.root.clone(),
        source.cut.locked.iter().cloned().collect(),
        ([t.x, t.y, t.z], [r.w, r.i, r.j, r.k]),
    )
}

/// The source a pickle carried (the URDF parsed again, the chain cut again).
pub fn source_of(state: SourceState) -> PyResult<Source> {
    let (urdf, ee_frame, root, locked, base) = state;
    let cut = ChainCut { root, locked: locked.into_iter().collect() };
    Source::new(Arc::from(urdf), &ee_frame, cut, pose_of(base))
}

/// A pose from a pickle's `(translation, quaternion wxyz)`: the quaternion as it was, bit for bit,
/// when it is unit (it came from an object), normalized otherwise (a hand-made state).
pub fn pose_of((t, q): ([f64; 3], [f64; 4])) -> Pose {
    let q = Quaternion::new(q[0], q[1], q[2], q[3]);
    let rotation = if (q.norm() - 1.0).abs() < 1e-12 {
        UnitQuaternion::new_unchecked(q)
    } else {
        UnitQuaternion::new_normalize(q)
    };
    Pose { translation: Vector3::from(t), rotation }
}

/// What `__reduce__` returns: the callable that rebuilds the object, and its arguments.
pub type Reduced<'py, A> = PyResult<(Bound<'py, PyAny>, A)>;

/// `(callable, args)`: what `__reduce__` returns, the callable looked up on the class `class`
/// of the module `cdts` by `name`.
pub fn reduce_with<'py, A: IntoPyObject<'py>>(py: Python<'py>, class: &str, name: &str, args: A) -> Reduced<'py, A> {
    let callable = py.import("cdts")?.getattr(class)?.getattr(name)?;
    Ok((callable, args))
}
