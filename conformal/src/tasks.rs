//! Tasks on conformal primitives (paper eq. 16-25). They read a [`ConformalView`], which only a
//! [`cdts_cga::ConformalAlgebra`] state provides: a dual-quaternion stack cannot hold them.
//!
//! Every residual here is linear (or bilinear) in the moving primitives, so its Jacobian is the
//! same product applied to the primitives' derivatives `Ṁ X M̃ + M X Ṁ~` (eq. 13) or to the
//! columns of the point pair's Jacobian (eq. 18 and 20, the latter with `J_P` where the paper
//! writes `J_E`).

use crate::cooperative::moved_derivative;
use crate::state::ConformalView;
use cdts_algebra::{Coefficients, MotorAlgebra};
use cdts_cga::kernels::{vector_op_bivector, TRIVECTOR_BLADES};
use cdts_cga::{Line, Motor, Multivector, Point, PointPair, Primitive, BLADE_NAMES};
use cdts_core::tasks::{unit_direction, JacobianBlock, MotorSource, Residual, TaskError};
use nalgebra::Vector3;

fn names(blades: &[u8]) -> Vec<String> {
    blades.iter().map(|&b| BLADE_NAMES[b as usize].to_string()).collect()
}

fn blades_of_grade(grade: u32) -> Vec<u8> {
    (0u8..32).filter(|b| b.count_ones() == grade).collect()
}

/// A primitive `X` carried by one of the CDTS motors reaches a target primitive `X_d`:
/// `E = X_d ∧ (M X M̃)` (eq. 16), zero iff `M X M̃` lies in `X_d` (for a point `X = e0`: the end
/// effector lies on the plane, sphere, line, circle or point `X_d`).
#[derive(Clone, Debug)]
pub struct PrimitiveReach<X: Primitive<f64>> {
    /// The motor that carries `object`.
    pub source: MotorSource,
    /// `X`, in the motor's frame.
    pub object: X,
    target: Multivector<f64>,
    blades: Vec<u8>,
}

impl<X: Primitive<f64>> PrimitiveReach<X> {
    /// `object` (in the frame of `source`) to lie in `target`. `None` when the grades add up
    /// beyond 5 (the outer product would vanish identically).
    pub fn new<Y: Primitive<f64>>(source: MotorSource, object: X, target: &Y) -> Option<Self> {
        let grade = X::GRADE + Y::GRADE;
        (grade <= 5).then(|| PrimitiveReach {
            source,
            object,
            target: target.to_multivector(),
            blades: blades_of_grade(grade),
        })
    }

    /// The end-effector point `e0` of `source` to lie in `target`.
    pub fn point<Y: Primitive<f64>>(source: MotorSource, target: &Y) -> Option<PrimitiveReach<Point<f64>>> {
        PrimitiveReach::new(source, Point::origin(), target)
    }
}

impl<X: Primitive<f64>, S: ConformalView> Residual<S> for PrimitiveReach<X> {
    fn name(&self) -> String {
        format!("Xd ∧ ({0} X {0}~)", self.source.name())
    }
    fn dim(&self) -> usize {
        self.blades.len()
    }
    fn basis(&self) -> Vec<String> {
        names(&self.blades)
    }
    fn write(&self, state: &S, value: &mut [f64], mut jacobian: JacobianBlock<'_>) -> Result<(), TaskError> {
        let m = state.cga_motor(self.source);
        let (_, j, offset) = self.source.of(state.cdts());
        let moved = self.object.transform(&m);
        let e = self.target.outer(&moved.to_multivector());
        for (v, &b) in value.iter_mut().zip(&self.blades) {
            *v = e.c[b as usize];
        }
        jacobian.fill(0.0);
        for k in 0..j.ncols() {
            let dm = state.cga_rate(self.source, k);
            let dx = moved_derivative(state.cdts().backend, &self.object, &moved, &m, &dm);
            let de = self.target.outer(&dx.to_multivector());
            for (r, &b) in self.blades.iter().enumerate() {
                jacobian[(r, offset + k)] = de.c[b as usize];
            }
        }
        Ok(())
    }
}

/// The two end effectors cooperatively reach a point: `E = P_target ∧ P_cdts` (eq. 17-18), a
/// trivector, zero iff the target is one of the two end-effector points.
#[derive(Clone, Copy, Debug)]
pub struct CooperativePointReach {
    /// The target point.
    pub target: Point<f64>,
}

impl CooperativePointReach {
    /// Reach the point at `x`.
    pub fn new(x: &Vector3<f64>) -> Self {
        CooperativePointReach { target: Point::new(x) }
    }
}

impl<S: ConformalView> Residual<S> for CooperativePointReach {
    fn name(&self) -> String {
        "P_target ∧ P_cdts".into()
    }
    fn dim(&self) -> usize {
        10
    }
    fn basis(&self) -> Vec<String> {
        names(&TRIVECTOR_BLADES)
    }
    fn write(&self, state: &S, value: &mut [f64], mut jacobian: JacobianBlock<'_>) -> Result<(), TaskError> {
        let pp = state.point_pair();
        pp.check()?;
        value.copy_from_slice(&vector_op_bivector(&self.target.c, &pp.value.c));
        for k in 0..pp.jacobian.ncols() {
            let column: [f64; 10] = pp.jacobian.fixed_view::<10, 1>(0, k).into_owned().into();
            jacobian.column_mut(k).copy_from_slice(&vector_op_bivector(&self.target.c, &column));
        }
        Ok(())
    }
}

/// The cooperative point pair contained in a primitive: `E = X_d × P_cdts` (eq. 19-20), zero
/// when both end effectors lie on the circle, sphere, plane or line `X_d`.
#[derive(Clone, Copy, Debug)]
pub struct Containment<X: Primitive<f64>> {
    /// The primitive.
    pub target: X,
}

impl<X: Primitive<f64> + Send + Sync, S: ConformalView> Residual<S> for Containment<X> {
    fn name(&self) -> String {
        "Xd × P_cdts".into()
    }
    fn dim(&self) -> usize {
        X::blades().len()
    }
    fn basis(&self) -> Vec<String> {
        names(X::blades())
    }
    fn write(&self, state: &S, value: &mut [f64], mut jacobian: JacobianBlock<'_>) -> Result<(), TaskError> {
        let pp = state.point_pair();
        pp.check()?;
        value.copy_from_slice(self.target.commutator_with_point_pair(&pp.value).coefficients());
        for k in 0..pp.jacobian.ncols() {
            let column = PointPair { c: pp.jacobian.fixed_view::<10, 1>(0, k).into_owned().into() };
            jacobian.column_mut(k).copy_from_slice(self.target.commutator_with_point_pair(&column).coefficients());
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
    fn write(&self, state: &S, value: &mut [f64], mut jacobian: JacobianBlock<'_>) -> Result<(), TaskError> {
        let pp = state.point_pair();
        let (x1, x2) = (&pp.x1, &pp.x2);
        value[0] = -2.0 * x1.inner(x2) - self.distance * self.distance;
        let n1 = pp.x1_jacobian.ncols();
        let point = |j: &crate::cooperative::PointJacobian, k: usize| Point {
            c: j.fixed_view::<5, 1>(0, k).into_owned().into(),
        };
        for k in 0..n1 {
            jacobian[(0, k)] = -2.0 * point(&pp.x1_jacobian, k).inner(x2);
        }
        for k in 0..pp.x2_jacobian.ncols() {
            jacobian[(0, n1 + k)] = -2.0 * x1.inner(&point(&pp.x2_jacobian, k));
        }
        Ok(())
    }
}

/// Collinear end-effector lines: `E = (M1 L1 M̃1) × (M2 L2 M̃2)` (eq. 24), a bivector, zero iff
/// the two lines coincide; `L1`, `L2` in the end-effector frames.
#[derive(Clone, Copy, Debug)]
pub struct LineAlignment {
    /// `L1`, in arm 1's end-effector frame.
    pub line1: Line<f64>,
    /// `L2`, in arm 2's end-effector frame.
    pub line2: Line<f64>,
}

impl<S: ConformalView> Residual<S> for LineAlignment {
    fn name(&self) -> String {
        "(M1 L1 M̃1) × (M2 L2 M̃2)".into()
    }
    fn dim(&self) -> usize {
        10
    }
    fn basis(&self) -> Vec<String> {
        names(PointPair::<f64>::blades())
    }
    fn write(&self, state: &S, value: &mut [f64], mut jacobian: JacobianBlock<'_>) -> Result<(), TaskError> {
        let (m1, m2) = (state.cga_motor(MotorSource::Arm1), state.cga_motor(MotorSource::Arm2));
        let (a, b) = (self.line1.transform(&m1), self.line2.transform(&m2));
        value.copy_from_slice(&a.commutator(&b).c);
        let backend = state.cdts().backend;
        let n1 = state.cdts().arm1.jacobian.ncols();
        for k in 0..n1 {
            let da = moved_derivative(backend, &self.line1, &a, &m1, &state.cga_rate(MotorSource::Arm1, k));
            jacobian.column_mut(k).copy_from_slice(&da.commutator(&b).c);
        }
        for k in 0..state.cdts().arm2.jacobian.ncols() {
            let db = moved_derivative(backend, &self.line2, &b, &m2, &state.cga_rate(MotorSource::Arm2, k));
            jacobian.column_mut(n1 + k).copy_from_slice(&a.commutator(&db).c);
        }
        Ok(())
    }
}

/// The absolute axis: `E = (Ta L T̃a) × (Ma L M̃a)` (eq. 25), `Ta` the translator of `Ma`: zero
/// iff the line `L` moved by the absolute motor keeps its direction (e.g. the plate's normal
/// stays vertical for `L` the z-axis).
#[derive(Clone, Copy, Debug)]
pub struct AbsoluteAxis {
    /// `L`, through the origin of the absolute frame.
    pub line: Line<f64>,
}

impl<S: ConformalView> Residual<S> for AbsoluteAxis {
    fn name(&self) -> String {
        "(Ta L T̃a) × (Ma L M̃a)".into()
    }
    fn dim(&self) -> usize {
        10
    }
    fn basis(&self) -> Vec<String> {
        names(PointPair::<f64>::blades())
    }
    fn write(&self, state: &S, value: &mut [f64], mut jacobian: JacobianBlock<'_>) -> Result<(), TaskError> {
        let ma = state.cga_motor(MotorSource::Absolute);
        let ta = Motor::<f64>::from_translation(&ma.translation());
        let (a, b) = (self.line.transform(&ta), self.line.transform(&ma));
        value.copy_from_slice(&a.commutator(&b).c);
        for k in 0..state.cdts().absolute_jacobian.ncols() {
            let dm = state.cga_rate(MotorSource::Absolute, k);
            // T(t) is affine in t: its derivative is the pure translation part of ṫ.
            let dt = ma.translation_rate(&dm) * 0.5;
            let dta = Motor::<f64>::from_canonical(&Coefficients::from([0.0, 0.0, 0.0, 0.0, 0.0, dt.x, dt.y, dt.z]));
            let backend = state.cdts().backend;
            let da = moved_derivative(backend, &self.line, &a, &ta, &dta);
            let db = moved_derivative(backend, &self.line, &b, &ma, &dm);
            let c1 = da.commutator(&b).c;
            let c2 = a.commutator(&db).c;
            let column: [f64; 10] = core::array::from_fn(|i| c1[i] + c2[i]);
            jacobian.column_mut(k).copy_from_slice(&column);
        }
        Ok(())
    }
}

/// The line through the origin along a frame axis (`e0 ∧ (e0 + a + ½ ei) ∧ ei` for the paper's
/// x-axis `a = e1`). A zero or non-finite axis is [`TaskError::Degenerate`].
pub fn axis_line(axis: &Vector3<f64>) -> Result<Line<f64>, TaskError> {
    let u = unit_direction(axis, "axis_line")?;
    Line::from_point_direction(&Vector3::zeros(), &u)
        .map_err(|_| TaskError::Degenerate { task: "axis_line".into(), what: "zero or non-finite direction" })
}
