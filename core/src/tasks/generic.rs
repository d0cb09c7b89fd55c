//! Tasks written against [`MotorAlgebra`] alone: the DQ-CDTS formulations, which run on every
//! algebra (dual quaternions, CGA motors, ...).
//!
//! Lines are *pure* elements of the motor algebra (the Plücker line `u + ε (p × u)` of a dual
//! quaternion, the dual line bivector of CGA), moved by the sandwich `M l M̃` and compared by
//! the commutator `a × b = ½(ab - ba)`, which vanishes iff the lines are collinear.

use super::{rate, unit_direction, CdtsView, MotorSource, Residual, Rows, ScalarOf, TaskError};
use crate::kinematics::OwnKinematics;
use cdts_algebra::MotorChart;
use cdts_algebra::{lit, CoefficientVector, Coefficients, LogConvention, MotorAlgebra, MotorBackend, RigidMotion};
use nalgebra::Vector3;

/// The positions, in an algebra's own coefficient order, of the six pure (bivector)
/// coefficients, listed in the canonical order `[i, j, k, εi, εj, εk]` so that every algebra
/// reports them alike (up to signs).
pub fn pure_positions<A: MotorAlgebra>() -> [usize; 6] {
    // CHART.index[c] is the own position of canonical coefficient c.
    [1, 2, 3, 5, 6, 7].map(|c| A::CHART.index[c])
}

fn pure_basis<A: MotorAlgebra>() -> Vec<String> {
    pure_positions::<A>().iter().map(|&j| A::BASIS[j].to_string()).collect()
}

/// The line through `point` along the unit `direction` as a pure element of the algebra:
/// canonical `u + ε (p × u)` (DQ Robotics' Plücker line). A zero or non-finite direction, or a
/// non-finite point, is [`TaskError::Degenerate`].
pub fn line_element<A: MotorAlgebra>(point: &Vector3<f64>, direction: &Vector3<f64>) -> Result<A, TaskError> {
    let u = unit_direction(direction, "line_element")?;
    if !point.iter().all(|x| x.is_finite()) {
        return Err(TaskError::Degenerate { task: "line_element".into(), what: "non-finite point" });
    }
    let m = point.cross(&u);
    Ok(A::from_canonical(&Coefficients::from([0.0, u.x, u.y, u.z, 0.0, m.x, m.y, m.z].map(lit))))
}

/// The commutator `½(ab - ba)`.
#[inline]
pub fn commutator<A: MotorAlgebra>(a: &A, b: &A) -> A {
    A::from_coefficients(&((a.compose(b).coefficients() - b.compose(a).coefficients()) * lit::<A::Scalar>(0.5)))
}

/// `M X M̃` and its derivative `Ṁ X M̃ + M X Ṁ~` for a (non-unit) velocity `Ṁ`.
#[inline]
fn sandwich_rate<A: MotorAlgebra>(m: &A, x: &A, rate: &A) -> A {
    let a = rate.compose(x).compose(&m.reverse());
    let b = m.compose(x).compose(&rate.reverse());
    A::from_coefficients(&(a.coefficients() + b.coefficients()))
}

fn write_pure<A: MotorAlgebra>(x: &A, out: &mut [A::Scalar]) {
    let c = x.coefficients();
    for (o, &j) in out.iter_mut().zip(pure_positions::<A>().iter()) {
        *o = c[j];
    }
}

pub(crate) fn check_dim(task: &str, expected: usize, found: usize) -> Result<(), TaskError> {
    if expected == found {
        Ok(())
    } else {
        Err(TaskError::Dimension { task: task.to_string(), expected, found })
    }
}

/// Reach a target motor (paper eq. 15): `E = log(M̃_target M)`, 6 generator coefficients, for
/// `M` any of the CDTS motors.
#[derive(Clone, Debug)]
pub struct MotorTarget<A: RigidMotion> {
    /// The motor driven to the target.
    pub source: MotorSource,
    target_reverse: A,
    convention: LogConvention,
}

impl<A: RigidMotion> MotorTarget<A> {
    /// `source` to reach `target`, with the logarithm of `convention`.
    pub fn new(source: MotorSource, target: &A, convention: LogConvention) -> Self {
        MotorTarget { source, target_reverse: target.reverse(), convention }
    }
}

impl<A: OwnKinematics, S: CdtsView<Algebra = A>> Residual<S> for MotorTarget<A> {
    fn name(&self) -> String {
        format!("log(M̃t {})", self.source.name())
    }
    fn dim(&self) -> usize {
        6
    }
    fn basis(&self) -> Vec<String> {
        A::GENERATOR_BASIS.iter().map(|s| s.to_string()).collect()
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let (m, j, offset) = self.source.of(state.cdts());
        // The error motor in the identity's hemisphere (±M̃t M, one pose): the residual is the
        // shorter way to the target, the same whichever sign M and the target carry. The other
        // sheet is the antipode of M̃t: (antipode M̃t) M = antipode(M̃t M).
        let raw = self.target_reverse.compose(m);
        let flip = raw.hemisphere() < nalgebra::zero::<A::Scalar>();
        let (target_reverse, error) =
            if flip { (self.target_reverse.antipode(), raw.antipode()) } else { (self.target_reverse, raw) };
        cdts_algebra::canonical::check_loggable(&error.to_canonical(), "log").map_err(TaskError::Algebra)?;
        // The logarithm of the backend that computed the state: the algebra's own, or the chart's.
        let (log, log_jacobian) = <S::Backend as MotorBackend>::log_with_jacobian_unchecked(&error, self.convention);
        value.copy_from_slice(log.as_slice());
        // ∂/∂q log(±M̃t M) = J_log · D(±M̃t M) · ∂M/∂q.
        let chain = target_reverse.log_jacobian_of_product(m, &log_jacobian);
        jacobian.fill(nalgebra::zero::<A::Scalar>());
        for k in 0..j.ncols() {
            let column =
                <A::Coefficients as CoefficientVector<A::Scalar>>::log_apply(&chain, &rate::<A>(j, k).coefficients());
            jacobian.column_mut(offset + k).copy_from(&column);
        }
        Ok(())
    }
}

/// End-effector distance from the motors' translations: `E = |t1 - t2|² - d²` (the DQ-CDTS
/// counterpart of eq. 21).
#[derive(Clone, Copy, Debug)]
pub struct Distance {
    /// Desired distance d (metres).
    pub distance: f64,
}

impl<S: CdtsView> Residual<S> for Distance {
    fn name(&self) -> String {
        format!("|t1 - t2|² - {}²", self.distance)
    }
    fn dim(&self) -> usize {
        1
    }
    fn basis(&self) -> Vec<String> {
        vec!["m²".into()]
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let s = state.cdts();
        let (m1, m2) = (&s.arm1.ee, &s.arm2.ee);
        let delta = m1.translation() - m2.translation();
        let d = lit::<ScalarOf<S>>(self.distance);
        value[0] = delta.norm_squared() - d * d;
        let (n1, two) = (s.arm1.jacobian.ncols(), lit::<ScalarOf<S>>(2.0));
        for k in 0..n1 {
            jacobian[(0, k)] = two * delta.dot(&m1.translation_rate(&rate(&s.arm1.jacobian, k)));
        }
        for k in 0..s.arm2.jacobian.ncols() {
            jacobian[(0, n1 + k)] = -two * delta.dot(&m2.translation_rate(&rate(&s.arm2.jacobian, k)));
        }
        Ok(())
    }
}

/// The origin of a motor at a target position: `E = t - t_target` (3 coordinates, metres).
#[derive(Clone, Copy, Debug)]
pub struct Position {
    /// The motor whose translation is driven.
    pub source: MotorSource,
    /// The target position.
    pub target: Vector3<f64>,
}

impl<S: CdtsView> Residual<S> for Position {
    fn name(&self) -> String {
        format!("t({}) - t*", self.source.name())
    }
    fn dim(&self) -> usize {
        3
    }
    fn basis(&self) -> Vec<String> {
        vec!["x".into(), "y".into(), "z".into()]
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let (m, j, offset) = self.source.of(state.cdts());
        let t = m.translation() - self.target.map(lit);
        value.copy_from_slice(t.as_slice());
        jacobian.fill(nalgebra::zero::<ScalarOf<S>>());
        for k in 0..j.ncols() {
            jacobian.fixed_view_mut::<3, 1>(0, offset + k).copy_from(&m.translation_rate(&rate(j, k)));
        }
        Ok(())
    }
}

/// The origin of a motor on a plane `{x : n·x = d}`: `E = n·t - d` (DQ Robotics' point-to-plane
/// distance; per arm, the DQ counterpart of a point reaching a plane).
#[derive(Clone, Copy, Debug)]
pub struct PointOnPlane {
    /// The motor whose translation must lie on the plane.
    pub source: MotorSource,
    /// Unit normal.
    pub normal: Vector3<f64>,
    /// Offset d.
    pub offset: f64,
}

impl PointOnPlane {
    /// The plane `n·x = d` (n normalized here; a zero or non-finite normal, or a non-finite
    /// offset, is [`TaskError::Degenerate`]).
    pub fn new(source: MotorSource, normal: &Vector3<f64>, offset: f64) -> Result<Self, TaskError> {
        let normal = unit_direction(normal, "PointOnPlane")?;
        if !offset.is_finite() {
            return Err(TaskError::Degenerate { task: "PointOnPlane".into(), what: "non-finite offset" });
        }
        Ok(PointOnPlane { source, normal, offset })
    }
}

impl<S: CdtsView> Residual<S> for PointOnPlane {
    fn name(&self) -> String {
        format!("n·t({}) - d", self.source.name())
    }
    fn dim(&self) -> usize {
        1
    }
    fn basis(&self) -> Vec<String> {
        vec!["m".into()]
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let (m, j, offset) = self.source.of(state.cdts());
        let normal = self.normal.map(lit::<ScalarOf<S>>);
        value[0] = normal.dot(&m.translation()) - lit(self.offset);
        jacobian.fill(nalgebra::zero::<ScalarOf<S>>());
        for k in 0..j.ncols() {
            jacobian[(0, offset + k)] = normal.dot(&m.translation_rate(&rate(j, k)));
        }
        Ok(())
    }
}

/// Collinear end-effector lines with Plücker lines (the DQ counterpart of eq. 24):
/// `E = (M1 l1 M̃1) × (M2 l2 M̃2)`, the six pure coefficients; `l1`, `l2` in the end-effector frames.
#[derive(Clone, Copy, Debug)]
pub struct LineAlignment<A: MotorAlgebra> {
    /// Line of arm 1, in its end-effector frame ([`line_element`]).
    pub line1: A,
    /// Line of arm 2, in its end-effector frame.
    pub line2: A,
}

impl<A: MotorAlgebra, S: CdtsView<Algebra = A>> Residual<S> for LineAlignment<A> {
    fn name(&self) -> String {
        "(M1 l1 M̃1) × (M2 l2 M̃2)".into()
    }
    fn dim(&self) -> usize {
        6
    }
    fn basis(&self) -> Vec<String> {
        pure_basis::<A>()
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let s = state.cdts();
        let (m1, m2) = (&s.arm1.ee, &s.arm2.ee);
        let a = m1.compose(&self.line1).compose(&m1.reverse());
        let b = m2.compose(&self.line2).compose(&m2.reverse());
        write_pure(&commutator(&a, &b), value);
        let n1 = s.arm1.jacobian.ncols();
        let mut column = [nalgebra::zero::<A::Scalar>(); 6];
        for k in 0..n1 {
            let da = sandwich_rate(m1, &self.line1, &rate(&s.arm1.jacobian, k));
            write_pure(&commutator(&da, &b), &mut column);
            jacobian.column_mut(k).copy_from_slice(&column);
        }
        for k in 0..s.arm2.jacobian.ncols() {
            let db = sandwich_rate(m2, &self.line2, &rate(&s.arm2.jacobian, k));
            write_pure(&commutator(&a, &db), &mut column);
            jacobian.column_mut(n1 + k).copy_from_slice(&column);
        }
        Ok(())
    }
}

/// The absolute axis with a Plücker line (the DQ counterpart of eq. 25):
/// `E = (Ta l T̃a) × (Ma l M̃a)`, `Ta` the translation of `Ma`: zero iff the line moved by the
/// absolute motor is parallel to `l` (its orientation about that axis is free).
#[derive(Clone, Copy, Debug)]
pub struct AbsoluteAxis<A: MotorAlgebra> {
    /// The line `l` (through the origin along the axis: [`line_element`]).
    pub line: A,
}

impl<A: MotorAlgebra, S: CdtsView<Algebra = A>> Residual<S> for AbsoluteAxis<A> {
    fn name(&self) -> String {
        "(Ta l T̃a) × (Ma l M̃a)".into()
    }
    fn dim(&self) -> usize {
        6
    }
    fn basis(&self) -> Vec<String> {
        pure_basis::<A>()
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let s = state.cdts();
        let ma = &s.absolute;
        let ta = A::from_translation(&ma.translation());
        let a = ta.compose(&self.line).compose(&ta.reverse());
        let b = ma.compose(&self.line).compose(&ma.reverse());
        write_pure(&commutator(&a, &b), value);
        let zero = nalgebra::zero::<A::Scalar>();
        let mut column = [zero; 6];
        for k in 0..s.absolute_jacobian.ncols() {
            let dm = rate(&s.absolute_jacobian, k);
            // T(t) = 1 + ½ ε t in the canonical chart, linear in t.
            let dt = ma.translation_rate(&dm) * lit::<A::Scalar>(0.5);
            let dta = A::from_canonical(&Coefficients::from([zero, zero, zero, zero, zero, dt.x, dt.y, dt.z]));
            let da = sandwich_rate(&ta, &self.line, &dta);
            let db = sandwich_rate(ma, &self.line, &dm);
            let c = commutator(&da, &b).coefficients() + commutator(&a, &db).coefficients();
            write_pure(&A::from_coefficients(&c), &mut column);
            jacobian.column_mut(k).copy_from_slice(&column);
        }
        Ok(())
    }
}
