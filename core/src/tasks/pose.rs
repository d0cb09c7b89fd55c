//! Tasks written against the poses alone: lines as a point and a direction moved by the
//! representation's rotation and translation, their rates from its twists. Any representation
//! of rigid motions has them (a unit quaternion and a translation, a matrix); the motor algebras
//! have their own, with lines as elements ([`super::generic`], `cdts-conformal`).
//!
//! The residuals are the Plücker commutators of DQ-CDTS written in vectors: a line is
//! `(u, m = p × u)`, and `(u1, m1) × (u2, m2) = (u1 × u2, u1 × m2 + m1 × u2)`, which vanishes iff
//! the lines are collinear (the values are the dual quaternions' own, coefficient for
//! coefficient).

use super::{rate, unit_direction, CdtsView, Residual, Rows, ScalarOf, TaskError};
use cdts_algebra::{lit, RigidMotion};
use nalgebra::Vector3;

fn basis() -> Vec<String> {
    ["ux", "uy", "uz", "mx", "my", "mz"].map(String::from).to_vec()
}

/// A line in the world: its direction and its moment.
#[derive(Clone, Copy, Debug)]
struct Line<T: cdts_algebra::Scalar> {
    u: Vector3<T>,
    m: Vector3<T>,
}

impl<T: cdts_algebra::Scalar> Line<T> {
    /// `(u1 × u2, u1 × m2 + m1 × u2)`.
    fn commutator(&self, other: &Line<T>) -> [T; 6] {
        let (a, b) = (self.u.cross(&other.u), self.u.cross(&other.m) + self.m.cross(&other.u));
        [a.x, a.y, a.z, b.x, b.y, b.z]
    }
}

/// The line through `p` along `u` (both in the moving frame) moved by the pose `m`, and its rate
/// for the aligned twist `[ṫ; ω]` of the frame's origin.
fn moved<A: RigidMotion>(
    m: &A,
    p: &Vector3<A::Scalar>,
    u: &Vector3<A::Scalar>,
    twist: Option<&nalgebra::SVector<A::Scalar, 6>>,
) -> Line<A::Scalar> {
    let (arm, direction) = (m.rotate(p), m.rotate(u));
    let point = arm + m.translation();
    match twist {
        None => Line { u: direction, m: point.cross(&direction) },
        Some(xi) => {
            let (v, w) = (Vector3::new(xi[0], xi[1], xi[2]), Vector3::new(xi[3], xi[4], xi[5]));
            let (dpoint, du) = (v + w.cross(&arm), w.cross(&direction));
            Line { u: du, m: dpoint.cross(&direction) + point.cross(&du) }
        }
    }
}

fn sum<T: cdts_algebra::Scalar>(a: [T; 6], b: [T; 6]) -> [T; 6] {
    core::array::from_fn(|i| a[i] + b[i])
}

fn point_direction(
    point: &Vector3<f64>,
    direction: &Vector3<f64>,
    task: &str,
) -> Result<(Vector3<f64>, Vector3<f64>), TaskError> {
    let u = unit_direction(direction, task)?;
    if !point.iter().all(|x| x.is_finite()) {
        return Err(TaskError::Degenerate { task: task.into(), what: "non-finite point" });
    }
    Ok((*point, u))
}

/// Collinear end-effector lines (the counterpart of eq. 24 in vectors): line `i` through `p_i`
/// along `u_i` in end effector `i`'s frame.
#[derive(Clone, Copy, Debug)]
pub struct LineAlignment {
    lines: [(Vector3<f64>, Vector3<f64>); 2],
}

impl LineAlignment {
    /// The lines `(p1, u1)` and `(p2, u2)`; a zero or non-finite direction, or a non-finite point,
    /// is [`TaskError::Degenerate`].
    pub fn new(
        line1: (&Vector3<f64>, &Vector3<f64>),
        line2: (&Vector3<f64>, &Vector3<f64>),
    ) -> Result<Self, TaskError> {
        let task = "pose::LineAlignment";
        Ok(LineAlignment {
            lines: [point_direction(line1.0, line1.1, task)?, point_direction(line2.0, line2.1, task)?],
        })
    }
}

impl<S: CdtsView> Residual<S> for LineAlignment {
    fn name(&self) -> String {
        "(R1 u1, t1 × ...) × (R2 u2, t2 × ...)".into()
    }
    fn dim(&self) -> usize {
        6
    }
    fn basis(&self) -> Vec<String> {
        basis()
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let s = state.cdts();
        let [(p1, u1), (p2, u2)] = self.lines.map(|(p, u)| (p.map(lit::<ScalarOf<S>>), u.map(lit::<ScalarOf<S>>)));
        let (a, b) = (moved(&s.arm1.ee, &p1, &u1, None), moved(&s.arm2.ee, &p2, &u2, None));
        value.copy_from_slice(&a.commutator(&b));
        let n1 = s.arm1.jacobian.ncols();
        for k in 0..n1 {
            let twist = s.arm1.ee.aligned_twist(&rate(&s.arm1.jacobian, k));
            let da = moved(&s.arm1.ee, &p1, &u1, Some(&twist));
            jacobian.column_mut(k).copy_from_slice(&da.commutator(&b));
        }
        for k in 0..s.arm2.jacobian.ncols() {
            let twist = s.arm2.ee.aligned_twist(&rate(&s.arm2.jacobian, k));
            let db = moved(&s.arm2.ee, &p2, &u2, Some(&twist));
            jacobian.column_mut(n1 + k).copy_from_slice(&a.commutator(&db));
        }
        Ok(())
    }
}

/// The absolute axis (the counterpart of eq. 25 in vectors): the line through the absolute
/// frame's origin along `u`, fixed and moved by the absolute rotation, commute:
/// `(u, t × u) × (Ra u, t × Ra u)`, zero iff `Ra u ∥ u`.
#[derive(Clone, Copy, Debug)]
pub struct AbsoluteAxis {
    axis: Vector3<f64>,
}

impl AbsoluteAxis {
    /// The axis `u`; a zero or non-finite one is [`TaskError::Degenerate`].
    pub fn new(axis: &Vector3<f64>) -> Result<Self, TaskError> {
        Ok(AbsoluteAxis { axis: unit_direction(axis, "pose::AbsoluteAxis")? })
    }
}

impl<S: CdtsView> Residual<S> for AbsoluteAxis {
    fn name(&self) -> String {
        "(u, ta × u) × (Ra u, ta × Ra u)".into()
    }
    fn dim(&self) -> usize {
        6
    }
    fn basis(&self) -> Vec<String> {
        basis()
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let s = state.cdts();
        let ma = &s.absolute;
        let (u, t) = (self.axis.map(lit::<ScalarOf<S>>), ma.translation());
        let fixed = Line { u, m: t.cross(&u) };
        let turned = moved(ma, &Vector3::zeros(), &u, None);
        value.copy_from_slice(&fixed.commutator(&turned));
        for k in 0..s.absolute_jacobian.ncols() {
            let twist = ma.aligned_twist(&rate(&s.absolute_jacobian, k));
            let dt = Vector3::new(twist[0], twist[1], twist[2]);
            let dfixed = Line { u: Vector3::zeros(), m: dt.cross(&u) };
            let dturned = moved(ma, &Vector3::zeros(), &u, Some(&twist));
            jacobian.column_mut(k).copy_from_slice(&sum(dfixed.commutator(&turned), fixed.commutator(&dturned)));
        }
        Ok(())
    }
}
