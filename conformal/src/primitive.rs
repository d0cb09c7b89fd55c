//! The cooperative primitive of N = 2, 3 or 4 end effectors, `X_c = X_1 ∧ … ∧ X_N` — the point
//! pair, the circle through three, the sphere through four (Löw, Bilaloglu, Calinon, "Cooperative
//! Task Spaces for Multi-Arm Manipulation Control based on Similarity Transformations"; the paper's
//! outlook: "for a 3-finger hand the cooperative point pair could become a cooperative circle") —
//! and its exact Jacobian by the product rule over the wedge: moving `Ẋ_i` to the front past `i`
//! vectors, `∂X_c/∂q_i = (-1)^i Ẋ_i ∧ W_i` with `W_i` the wedge of the other points in order
//! (each column one generated sparse product). N = 2 is the point pair of eq. 11-14.
//!
//! Near-degenerate input stays finite: three nearly collinear end effectors give a circle of
//! growing radius that tends to a line (a finite trivector), four nearly coplanar a sphere that
//! tends to a plane; two coincident end effectors make `X_c` vanish, which [`check`] reports as
//! [`CoincidentEndEffectors`] (as the point pair's tasks do).
//!
//! [`check`]: CooperativePrimitiveState::check

use crate::point_pair::{point_jacobian, ConformalBackend};
use cdts_algebra::{lit, ConformalAlgebra, ConformalPrimitive};
use cdts_core::multi_arm::CooperativeState;
pub use cdts_core::tasks::{CoincidentEndEffectors, COINCIDENCE_DISTANCE};
use nalgebra::{DMatrix, Vector3};
use std::fmt;

/// More end effectors than a conformal primitive of G(4,1) can pass through (a 5-fold wedge of
/// points is the pseudoscalar: no primitive).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnsupportedCount {
    /// End effectors given.
    pub found: usize,
}

impl fmt::Display for UnsupportedCount {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the cooperative primitive takes 2, 3 or 4 end effectors (point pair, circle, sphere), found {}",
            self.found
        )
    }
}

impl std::error::Error for UnsupportedCount {}

/// `X_c`, its Jacobian and the end-effector points, from a [`CooperativeState`].
#[derive(Clone, Debug)]
pub struct CooperativePrimitiveState<A: ConformalAlgebra> {
    /// `X_i = M_i e0 M̃_i`.
    pub points: Vec<A::Point>,
    /// `∂X_i/∂q_i` (5 x n_i).
    pub point_jacobians: Vec<DMatrix<A::Scalar>>,
    /// The grade of `X_c`: the number of end effectors.
    pub grade: u32,
    /// `X_c`'s coefficients (the algebra's basis of grade N: [`ConformalAlgebra::grade_basis`]).
    pub value: Vec<A::Scalar>,
    /// `∂X_c/∂q` (blades x Σ n_i).
    pub jacobian: DMatrix<A::Scalar>,
    /// The smallest distance between two end effectors (metres).
    pub min_distance: A::Scalar,
    /// `W_i` for N = 3 (point pairs) and N = 4 (circles): each column's one wedge partner.
    pairs: Vec<A::PointPair>,
    circles: Vec<A::Circle>,
}

impl<A: ConformalAlgebra> CooperativePrimitiveState<A> {
    /// A buffer for chains of `dofs` joints each (2, 3 or 4 of them).
    pub fn new(dofs: &[usize]) -> Result<Self, UnsupportedCount> {
        let n = dofs.len();
        let rows = match n {
            2 => A::PointPair::zero().coefficients().len(),
            3 => A::Circle::zero().coefficients().len(),
            4 => A::Sphere::zero().coefficients().len(),
            _ => return Err(UnsupportedCount { found: n }),
        };
        let origin = A::point(&Vector3::zeros());
        let points_rows = origin.coefficients().len();
        Ok(CooperativePrimitiveState {
            points: vec![origin; n],
            point_jacobians: dofs.iter().map(|&d| DMatrix::zeros(points_rows, d)).collect(),
            grade: n as u32,
            value: vec![nalgebra::zero(); rows],
            jacobian: DMatrix::zeros(rows, dofs.iter().sum()),
            min_distance: nalgebra::zero(),
            pairs: vec![A::PointPair::zero(); n],
            circles: vec![A::Circle::zero(); n],
        })
    }

    /// The names of `X_c`'s coefficients.
    pub fn basis(&self) -> Vec<String> {
        A::grade_basis(self.grade)
    }

    /// Evaluates `X_c` and its Jacobian from the chains' kinematics in `s` (as many chains as
    /// this buffer was made for).
    pub fn evaluate<B: ConformalBackend>(&mut self, s: &CooperativeState<A, B>) -> Result<(), UnsupportedCount> {
        let n = s.chains.len();
        if n != self.points.len() {
            return Err(UnsupportedCount { found: n });
        }
        let origin = A::point(&Vector3::zeros());
        for (i, c) in s.chains.iter().enumerate() {
            self.points[i] = origin.transform(&c.ee);
            point_jacobian::<A, B>(&c.ee, &self.points[i], &c.jacobian, &mut self.point_jacobians[i]);
        }
        self.min_distance = min_distance(s);
        let x = &self.points;
        let (one, minus) = (lit::<A::Scalar>(1.0), lit::<A::Scalar>(-1.0));
        // W_i, the wedge of every point but i in order (a point for N = 2, a point pair for 3, a
        // circle for 4), and X_c = (-1)^(N-1) X_last ∧ W_last.
        let others = |i: usize| -> [usize; 3] {
            let mut o = [0; 3];
            for (slot, j) in o.iter_mut().zip((0..n).filter(|&j| j != i)) {
                *slot = j;
            }
            o
        };
        for i in 0..n {
            let o = others(i);
            match n {
                3 => self.pairs[i] = A::wedge(&x[o[0]], &x[o[1]]),
                4 => self.circles[i] = A::wedge_point_pair(&x[o[2]], &A::wedge(&x[o[0]], &x[o[1]])),
                _ => {}
            }
        }
        let mut column = 0;
        for i in 0..n {
            let sign = if i % 2 == 0 { one } else { minus };
            let other = others(i)[0];
            for k in 0..self.point_jacobians[i].ncols() {
                let dx = column_point::<A>(&self.point_jacobians[i], k);
                let mut out = self.jacobian.column_mut(column);
                let mut put = |c: &[A::Scalar]| c.iter().zip(out.iter_mut()).for_each(|(v, o)| *o = sign * *v);
                match n {
                    2 => put(A::wedge(&dx, &x[other]).coefficients()),
                    3 => put(A::wedge_point_pair(&dx, &self.pairs[i]).coefficients()),
                    _ => put(A::wedge_point_circle(&dx, &self.circles[i]).coefficients()),
                }
                column += 1;
            }
        }
        let last = n - 1;
        let sign = if last.is_multiple_of(2) { one } else { minus };
        let mut put = |c: &[A::Scalar]| c.iter().zip(self.value.iter_mut()).for_each(|(v, o)| *o = sign * *v);
        match n {
            2 => put(A::wedge(&x[1], &x[0]).coefficients()),
            3 => put(A::wedge_point_pair(&x[2], &self.pairs[2]).coefficients()),
            _ => put(A::wedge_point_circle(&x[3], &self.circles[3]).coefficients()),
        }
        Ok(())
    }

    /// The squared radius `ρ²` of `X_c` (half the end effectors' distance for N = 2, the circle's
    /// or sphere's radius for 3 and 4) and its gradient with respect to all joints; `None` where
    /// `X_c` is flat (collinear or coplanar end effectors: the radius is infinite).
    pub fn squared_radius(&self) -> Option<(A::Scalar, Vec<A::Scalar>)> {
        fn of<A: ConformalAlgebra, X: ConformalPrimitive<A>>(c: &[A::Scalar]) -> Option<A::Multivector> {
            X::from_coefficients(c).map(|x| x.to_multivector())
        }
        let round = |c: &[A::Scalar]| match self.grade {
            2 => of::<A, A::PointPair>(c),
            3 => of::<A, A::Circle>(c),
            _ => of::<A, A::Sphere>(c),
        };
        let x = round(&self.value)?;
        let mut value = None;
        let mut gradient = Vec::with_capacity(self.jacobian.ncols());
        for k in 0..self.jacobian.ncols() {
            let dx = round(self.jacobian.column(k).as_slice())?;
            let (r2, rate) = A::squared_radius_rate(&x, &dx)?;
            value = Some(r2);
            gradient.push(rate);
        }
        value.map(|v| (v, gradient))
    }

    /// `Ok` unless two end effectors (nearly) coincide, where `X_c` vanishes.
    pub fn check(&self) -> Result<(), CoincidentEndEffectors> {
        if self.min_distance >= lit(COINCIDENCE_DISTANCE) {
            Ok(())
        } else {
            Err(CoincidentEndEffectors { distance: cdts_algebra::to_f64(self.min_distance) })
        }
    }
}

/// Column `k` of a point Jacobian as a point-shaped element.
fn column_point<A: ConformalAlgebra>(j: &DMatrix<A::Scalar>, k: usize) -> A::Point {
    let mut x = A::Point::zero();
    x.coefficients_mut().copy_from_slice(j.column(k).as_slice());
    x
}

/// The smallest distance between two end effectors, from the motors' translations.
fn min_distance<A: ConformalAlgebra, B: ConformalBackend>(s: &CooperativeState<A, B>) -> A::Scalar {
    let mut best: Option<A::Scalar> = None;
    for (i, a) in s.chains.iter().enumerate() {
        let ta = a.ee.translation();
        for b in &s.chains[i + 1..] {
            let d = (ta - b.ee.translation()).norm();
            best = Some(best.map_or(d, |m| if d < m { d } else { m }));
        }
    }
    best.unwrap_or_else(nalgebra::zero)
}
