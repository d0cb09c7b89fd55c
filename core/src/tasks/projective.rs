//! Tasks in an algebra's own points and planes ([`ProjectiveAlgebra`]: PGA's): the projective
//! formulations of what [`super::generic`] states with translations.

use super::{rate, CdtsView, MotorSource, Residual, Rows, ScalarOf, TaskError};
use cdts_algebra::ProjectiveAlgebra;
use nalgebra::Vector3;

/// The origin of a CDTS motor on a plane, by incidence: `E = p ∧ (M X0 M̃)` with `X0` the point at
/// the origin of the motor's frame (PGA's `e123`); its Jacobian `p ∧ (J X0 M̃ + M X0 J̃)` (the
/// incidence is linear in the point). The same solutions as the translation form `n·t - d`
/// ([`super::generic::PointOnPlane`]): `cdts tasks` measures it.
#[derive(Clone, Copy, Debug)]
pub struct PlaneIncidence<A: ProjectiveAlgebra> {
    /// The motor whose origin must lie on the plane.
    pub source: MotorSource,
    /// The plane.
    pub plane: A::Plane,
}

impl<A: ProjectiveAlgebra> PlaneIncidence<A> {
    /// The plane `n·x = d` for `source` (a zero or non-finite normal is [`TaskError::Degenerate`]).
    pub fn new(source: MotorSource, normal: &Vector3<A::Scalar>, offset: A::Scalar) -> Result<Self, TaskError> {
        let plane = A::plane(normal, offset)
            .map_err(|_| TaskError::Degenerate { task: "PlaneIncidence".into(), what: "zero or non-finite normal" })?;
        Ok(PlaneIncidence { source, plane })
    }
}

impl<A: ProjectiveAlgebra, S: CdtsView<Algebra = A>> Residual<S> for PlaneIncidence<A> {
    fn name(&self) -> String {
        format!("p ∧ ({0} X0 {0}~)", self.source.name())
    }
    fn dim(&self) -> usize {
        1
    }
    fn basis(&self) -> Vec<String> {
        vec!["I".into()]
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let (m, j, offset) = self.source.of(state.cdts());
        let origin = A::point(&Vector3::zeros());
        value[0] = A::incidence(&self.plane, &A::point_between(&origin, m, m));
        jacobian.fill(nalgebra::zero::<A::Scalar>());
        for k in 0..j.ncols() {
            let dm = rate::<A>(j, k);
            let d = A::incidence(&self.plane, &A::point_between(&origin, &dm, m))
                + A::incidence(&self.plane, &A::point_between(&origin, m, &dm));
            jacobian[(0, offset + k)] = d;
        }
        Ok(())
    }
}

/// End-effector distance from the algebra's own points (PGA's counterpart of eq. 21 and of
/// [`super::generic::Distance`]): `E = ⟨D, D⟩∞ - d²` with `D = X1 - X2` and `X_i = M_i e123 M̃_i`
/// the moved origins; the Jacobian `±2 ⟨D, Ẋ_i⟩∞` with `Ẋ_i = J X0 M̃ + M X0 J̃` (eq. 13).
#[derive(Clone, Copy, Debug)]
pub struct PointDistance {
    /// Desired distance d (metres).
    pub distance: f64,
}

impl<A: ProjectiveAlgebra, S: CdtsView<Algebra = A>> Residual<S> for PointDistance {
    fn name(&self) -> String {
        format!("‖X1 - X2‖∞² - {}²", self.distance)
    }
    fn dim(&self) -> usize {
        1
    }
    fn basis(&self) -> Vec<String> {
        vec!["m²".into()]
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let s = state.cdts();
        let origin = A::point(&Vector3::zeros());
        let (m1, m2) = (&s.arm1.ee, &s.arm2.ee);
        let (x1, x2) = (A::point_between(&origin, m1, m1), A::point_between(&origin, m2, m2));
        let separation = A::point_difference(&x1, &x2);
        let d = cdts_algebra::lit::<A::Scalar>(self.distance);
        value[0] = A::ideal_inner(&separation, &separation) - d * d;
        let rate_of = |m: &A, dm: &A| {
            let (a, b) = (A::point_between(&origin, dm, m), A::point_between(&origin, m, dm));
            A::ideal_inner(&separation, &a) + A::ideal_inner(&separation, &b)
        };
        let (n1, two) = (s.arm1.jacobian.ncols(), cdts_algebra::lit::<A::Scalar>(2.0));
        for k in 0..n1 {
            jacobian[(0, k)] = two * rate_of(m1, &rate::<A>(&s.arm1.jacobian, k));
        }
        for k in 0..s.arm2.jacobian.ncols() {
            jacobian[(0, n1 + k)] = -two * rate_of(m2, &rate::<A>(&s.arm2.jacobian, k));
        }
        Ok(())
    }
}
