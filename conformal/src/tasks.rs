//! Tasks on conformal primitives (paper eq. 16-25), for any [`ConformalAlgebra`] in its own
//! primitive types. They read a [`ConformalView`], which only a conformal algebra's state provides:
//! a dual-quaternion stack cannot hold them.
//!
//! Every residual here is linear (or bilinear) in the moving primitives, so its Jacobian is the
//! same product applied to the primitives' derivatives `Ṁ X M̃ + M X Ṁ~` (eq. 13) or to the
//! columns of the point pair's Jacobian (eq. 18 and 20, the latter with `J_P` where the paper
//! writes `J_E`).

use crate::point_pair::ConformalBackend;
use crate::state::ConformalView;
use cdts_algebra::MotorChart;
use cdts_algebra::{lit, Coefficients, ConformalAlgebra, ConformalPrimitive};
use cdts_core::tasks::{rate, unit_direction, MotorSource, Residual, Rows, ScalarOf, TaskError};
use nalgebra::Vector3;

/// The number of blades of grade `k` in a 5-dimensional algebra, `C(5, k)`.
fn blades_of_grade(k: u32) -> usize {
    [1, 5, 10, 10, 5, 1].get(k as usize).copied().unwrap_or(0)
}

/// A primitive `X` carried by one of the CDTS motors reaches a target primitive `X_d`:
/// `E = X_d ∧ (M X M̃)` (eq. 16), zero iff `M X M̃` lies in `X_d` (for a point `X = e0`: the end
/// effector lies on the plane, sphere, line, circle or point `X_d`).
#[derive(Clone, Debug)]
pub struct PrimitiveReach<A: ConformalAlgebra, X: ConformalPrimitive<A>> {
    /// The motor that carries `object`.
    pub source: MotorSource,
    /// `X`, in the motor's frame.
    pub object: X,
    target: A::Multivector,
    grade: u32,
}

impl<A: ConformalAlgebra, X: ConformalPrimitive<A>> PrimitiveReach<A, X> {
    /// `object` (in the frame of `source`) to lie in `target`. `None` when the grades add up
    /// beyond 5 (the outer product would vanish identically).
    pub fn new<Y: ConformalPrimitive<A>>(source: MotorSource, object: X, target: &Y) -> Option<Self> {
        let grade = X::GRADE + Y::GRADE;
        (grade <= 5).then(|| PrimitiveReach { source, object, target: target.to_multivector(), grade })
    }
}

impl<A: ConformalAlgebra> PrimitiveReach<A, A::Point> {
    /// The end-effector point `e0` of `source` to lie in `target`.
    pub fn point<Y: ConformalPrimitive<A>>(source: MotorSource, target: &Y) -> Option<Self> {
        PrimitiveReach::new(source, A::point(&Vector3::zeros()), target)
    }
}

impl<A, X, S> Residual<S> for PrimitiveReach<A, X>
where
    A: ConformalAlgebra,
    X: ConformalPrimitive<A>,
    S: ConformalView<Algebra = A>,
{
    fn name(&self) -> String {
        format!("Xd ∧ ({0} X {0}~)", self.source.name())
    }
    fn dim(&self) -> usize {
        blades_of_grade(self.grade)
    }
    fn basis(&self) -> Vec<String> {
        A::grade_basis(self.grade)
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let (m, j, offset) = self.source.of(state.cdts());
        let moved = self.object.transform(m);
        A::outer_grade(&self.target, &moved.to_multivector(), self.grade, value);
        jacobian.fill(nalgebra::zero());
        // At most C(5, 2) = 10 blades of one grade: a buffer on the stack.
        let mut buffer = [nalgebra::zero::<A::Scalar>(); 10];
        let column = &mut buffer[..value.len()];
        for k in 0..j.ncols() {
            let dx = S::Backend::moved_derivative(&self.object, &moved, m, &rate::<A>(j, k));
            A::outer_grade(&self.target, &dx.to_multivector(), self.grade, column);
            jacobian.column_mut(offset + k).copy_from_slice(column);
        }
        Ok(())
    }
}

/// The two end effectors cooperatively reach a point: `E = P_target ∧ P_cdts` (eq. 17-18), a
/// trivector, zero iff the target is one of the two end-effector points.
#[derive(Clone, Copy, Debug)]
pub struct CooperativePointReach<A: ConformalAlgebra> {
    /// The target point.
    pub target: A::Point,
}

impl<A: ConformalAlgebra> CooperativePointReach<A> {
    /// Reach the point at `x`.
    pub fn new(x: &Vector3<A::Scalar>) -> Self {
        CooperativePointReach { target: A::point(x) }
    }
}

impl<A: ConformalAlgebra, S: ConformalView<Algebra = A>> Residual<S> for CooperativePointReach<A> {
    fn name(&self) -> String {
        "P_target ∧ P_cdts".into()
    }
    fn dim(&self) -> usize {
        A::Circle::zero().coefficients().len()
    }
    fn basis(&self) -> Vec<String> {
        A::Circle::basis()
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let pp = state.point_pair();
        pp.check()?;
        value.copy_from_slice(A::wedge_point_pair(&self.target, &pp.value).coefficients());
        for k in 0..pp.jacobian.ncols() {
            let column = A::wedge_point_pair(&self.target, &pp.jacobian_column(k));
            jacobian.column_mut(k).copy_from_slice(column.coefficients());
        }
        Ok(())
    }
}

/// The cooperative point pair contained in a primitive: `E = X_d × P_cdts` (eq. 19-20), zero
/// when both end effectors lie on the circle, sphere, plane or line `X_d`.
#[derive(Clone, Copy, Debug)]
pub struct Containment<X> {
    /// The primitive.
    pub target: X,
}

impl<A, X, S> Residual<S> for Containment<X>
where
    A: ConformalAlgebra,
    X: ConformalPrimitive<A>,
    S: ConformalView<Algebra = A>,
{
    fn name(&self) -> String {
        "Xd × P_cdts".into()
    }
    fn dim(&self) -> usize {
        self.target.coefficients().len()
    }
    fn basis(&self) -> Vec<String> {
        X::basis()
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let pp = state.point_pair();
        pp.check()?;
        value.copy_from_slice(self.target.commutator_with_point_pair(&pp.value).coefficients());
        for k in 0..pp.jacobian.ncols() {
            let column = self.target.commutator_with_point_pair(&pp.jacobian_column(k));
            jacobian.column_mut(k).copy_from_slice(column.coefficients());
        }
        Ok(())
    }
}

/// End-effector distance with conformal points: `E = -2 X1·X2 - d²` (eq. 21).
#[derive(Clone, Copy, Debug)]
pub struct ConformalDistance {
    /// Desired distance d (metres).
    pub distance: f64,
}

impl<S: ConformalView> Residual<S> for ConformalDistance {
    fn name(&self) -> String {
        format!("-2 X1·X2 - {}²", self.distance)
    }
    fn dim(&self) -> usize {
        1
    }
    fn basis(&self) -> Vec<String> {
        vec!["1".into()]
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let pp = state.point_pair();
        let inner = <S::Algebra as ConformalAlgebra>::inner;
        let (x1, x2) = (&pp.x1, &pp.x2);
        let (minus_two, d) = (lit::<ScalarOf<S>>(-2.0), lit::<ScalarOf<S>>(self.distance));
        value[0] = minus_two * inner(x1, x2) - d * d;
        let n1 = pp.x1_jacobian.ncols();
        for k in 0..n1 {
            jacobian[(0, k)] = minus_two * inner(&pp.point_rate(false, k), x2);
        }
        for k in 0..pp.x2_jacobian.ncols() {
            jacobian[(0, n1 + k)] = minus_two * inner(x1, &pp.point_rate(true, k));
        }
        Ok(())
    }
}

/// Collinear end-effector lines: `E = (M1 L1 M̃1) × (M2 L2 M̃2)` (eq. 24), a bivector, zero iff
/// the two lines coincide; `L1`, `L2` in the end-effector frames.
#[derive(Clone, Copy, Debug)]
pub struct LineAlignment<A: ConformalAlgebra> {
    /// `L1`, in arm 1's end-effector frame.
    pub line1: A::Line,
    /// `L2`, in arm 2's end-effector frame.
    pub line2: A::Line,
}

impl<A: ConformalAlgebra, S: ConformalView<Algebra = A>> Residual<S> for LineAlignment<A> {
    fn name(&self) -> String {
        "(M1 L1 M̃1) × (M2 L2 M̃2)".into()
    }
    fn dim(&self) -> usize {
        A::PointPair::zero().coefficients().len()
    }
    fn basis(&self) -> Vec<String> {
        A::PointPair::basis()
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let cdts = state.cdts();
        let (m1, m2) = (&cdts.arm1.ee, &cdts.arm2.ee);
        let (a, b) = (self.line1.transform(m1), self.line2.transform(m2));
        value.copy_from_slice(A::line_commutator(&a, &b).coefficients());
        let n1 = cdts.arm1.jacobian.ncols();
        for k in 0..n1 {
            let da = S::Backend::moved_derivative(&self.line1, &a, m1, &rate::<A>(&cdts.arm1.jacobian, k));
            jacobian.column_mut(k).copy_from_slice(A::line_commutator(&da, &b).coefficients());
        }
        for k in 0..cdts.arm2.jacobian.ncols() {
            let db = S::Backend::moved_derivative(&self.line2, &b, m2, &rate::<A>(&cdts.arm2.jacobian, k));
            jacobian.column_mut(n1 + k).copy_from_slice(A::line_commutator(&a, &db).coefficients());
        }
        Ok(())
    }
}

/// The absolute axis: `E = (Ta L T̃a) × (Ma L M̃a)` (eq. 25), `Ta` the translator of `Ma`: zero
/// iff the line `L` moved by the absolute motor keeps its direction (e.g. the plate's normal
/// stays vertical for `L` the z-axis).
#[derive(Clone, Copy, Debug)]
pub struct AbsoluteAxis<A: ConformalAlgebra> {
    /// `L`, through the origin of the absolute frame.
    pub line: A::Line,
}

impl<A: ConformalAlgebra, S: ConformalView<Algebra = A>> Residual<S> for AbsoluteAxis<A> {
    fn name(&self) -> String {
        "(Ta L T̃a) × (Ma L M̃a)".into()
    }
    fn dim(&self) -> usize {
        A::PointPair::zero().coefficients().len()
    }
    fn basis(&self) -> Vec<String> {
        A::PointPair::basis()
    }
    fn write(&self, state: &S, value: &mut [ScalarOf<S>], mut jacobian: Rows<'_, S>) -> Result<(), TaskError> {
        let cdts = state.cdts();
        let ma = &cdts.absolute;
        let ta = A::from_translation(&ma.translation());
        let (a, b) = (self.line.transform(&ta), self.line.transform(ma));
        value.copy_from_slice(A::line_commutator(&a, &b).coefficients());
        for k in 0..cdts.absolute_jacobian.ncols() {
            let dm = rate::<A>(&cdts.absolute_jacobian, k);
            // T(t) is affine in t: its derivative is the pure translation part of ṫ.
            let (zero, dt) = (nalgebra::zero::<A::Scalar>(), ma.translation_rate(&dm) * lit::<A::Scalar>(0.5));
            let dta = A::from_canonical(&Coefficients::from([zero, zero, zero, zero, zero, dt.x, dt.y, dt.z]));
            let da = S::Backend::moved_derivative(&self.line, &a, &ta, &dta);
            let db = S::Backend::moved_derivative(&self.line, &b, ma, &dm);
            let (c1, c2) = (A::line_commutator(&da, &b), A::line_commutator(&a, &db));
            for (r, (x, y)) in c1.coefficients().iter().zip(c2.coefficients()).enumerate() {
                jacobian[(r, k)] = *x + *y;
            }
        }
        Ok(())
    }
}

/// The line through the origin along a frame axis (`e0 ∧ (e0 + a + ½ ei) ∧ ei` for the paper's
/// x-axis `a = e1`). A zero or non-finite axis is [`TaskError::Degenerate`].
pub fn axis_line<A: ConformalAlgebra>(axis: &Vector3<f64>) -> Result<A::Line, TaskError> {
    let u = unit_direction(axis, "axis_line")?;
    A::line(&Vector3::zeros(), &u.map(lit))
        .map_err(|_| TaskError::Degenerate { task: "axis_line".into(), what: "zero or non-finite direction" })
}
