//! Residuals on the cooperative primitive and similarity of three or four end effectors, each
//! with its Jacobian (checked against central differences in the tests):
//!
//! - [`ReachSimilarity`]: `log(V_t⁻¹ V)`, the cooperative similarity reaching a target one, in
//!   all seven coordinates or only those that move the primitive ([`Coordinates`]);
//! - [`Radius`]: `ρ - ρ_t`;
//! - [`Containment`]: `Y* ⌋ X_c`, zero iff every end effector lies on the sphere or plane `Y`.
//!
//! The logarithm is read in the canonical generator coordinates `[a; b; μ]` (`a` half the
//! rotation vector, `b` half the translation under the decoupled convention; the algebra's own
//! coordinates are mapped through its `GENERATOR_CHART`), so that a coordinate selection means
//! the same in every algebra.

use crate::similarity::{CooperativeSimilarityState, SimilarityError};
use cdts_algebra::MotorChart;
use cdts_algebra::{lit, AlgebraError, ConformalAlgebra, ConformalPrimitive, Similarity};
use cdts_algebra::{Scalar, SimilarityAlgebra};
use nalgebra::{ComplexField, DMatrix, UnitQuaternion, Vector3};

/// Which coordinates of `log(V_t⁻¹ V)` a [`ReachSimilarity`] drives to zero.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Coordinates {
    /// All seven: the first end effector at the target's reference point too.
    Similarity,
    /// Six: the rotation about the target circle's normal is left free (where the arms sit on
    /// the circle); zero iff `X_c` is the target circle with its orientation.
    Circle,
    /// Four, translation and scale: every rotation is left free; zero iff `X_c` is the target
    /// sphere.
    Sphere,
}

impl Coordinates {
    /// The indices into `[a; b; μ]`.
    pub fn indices(self) -> &'static [usize] {
        match self {
            Coordinates::Similarity => &[0, 1, 2, 3, 4, 5, 6],
            Coordinates::Circle => &[0, 1, 3, 4, 5, 6],
            Coordinates::Sphere => &[3, 4, 5, 6],
        }
    }
}

/// The similarity that maps the unit circle in the `e1 e2` plane onto the circle of this centre,
/// unit normal and radius (the rotation taking `e3` to the normal by the shortest arc).
pub fn circle_similarity<A: SimilarityAlgebra>(
    center: &Vector3<A::Scalar>,
    normal: &Vector3<A::Scalar>,
    radius: A::Scalar,
) -> Result<Similarity<A>, AlgebraError> {
    let finite = center.iter().chain(normal.iter()).all(|x| x.is_finite());
    if !finite || normal.norm() == nalgebra::zero::<A::Scalar>() {
        return Err(AlgebraError::Degenerate { what: "circle similarity: a finite centre and a non-zero normal" });
    }
    let z = Vector3::z();
    let rotation = UnitQuaternion::rotation_between(&z, normal)
        .unwrap_or_else(|| UnitQuaternion::from_axis_angle(&Vector3::x_axis(), lit(std::f64::consts::PI)));
    Similarity::new(A::from_rotation_translation(&rotation, center), radius)
}

/// The similarity that maps the unit sphere about the origin onto the sphere of this centre and
/// radius (no rotation).
pub fn sphere_similarity<A: SimilarityAlgebra>(
    center: &Vector3<A::Scalar>,
    radius: A::Scalar,
) -> Result<Similarity<A>, AlgebraError> {
    if !center.iter().all(|x| x.is_finite()) {
        return Err(AlgebraError::NonFinite { operation: "sphere similarity" });
    }
    Similarity::new(A::from_translation(center), radius)
}

/// `log(V_t⁻¹ V)` in the selected [`Coordinates`].
#[derive(Clone, Copy, Debug)]
pub struct ReachSimilarity<A: SimilarityAlgebra> {
    /// `V_t`.
    pub target: Similarity<A>,
    /// The coordinates driven to zero.
    pub coordinates: Coordinates,
}

impl<A: SimilarityAlgebra> ReachSimilarity<A> {
    /// Rows of the residual.
    pub fn rows(&self) -> usize {
        self.coordinates.indices().len()
    }

    /// The residual into `r` and its Jacobian into `j` (`rows` x Σ n_i). With
    /// `W = V_t⁻¹ V = (M_w, μ - μ_t)` and `M_w = M̃_t' (D(-μ_t) M D(μ_t))` (the factored
    /// product), `Ṁ_w` is the same product with `Ṁ`: one motor product per joint.
    pub fn evaluate(
        &self,
        s: &CooperativeSimilarityState<A>,
        r: &mut [A::Scalar],
        j: &mut DMatrix<A::Scalar>,
    ) -> Result<(), SimilarityError> {
        let inverse = self.target.inverse();
        let w = inverse.compose(&s.similarity);
        let sign = w.motor.hemisphere();
        let motor = w.motor.with_positive_scalar();
        let (g, log_jacobian) = motor.log_with_jacobian(s.convention).map_err(SimilarityError::Algebra)?;
        let chart = A::GENERATOR_CHART.matrix::<A::Scalar>();
        let canonical = chart * g;
        let to_canonical = chart * log_jacobian;
        let indices = self.coordinates.indices();
        let read = |i: usize, g6: &nalgebra::SVector<A::Scalar, 6>, mu: A::Scalar| if i < 6 { g6[i] } else { mu };
        for (slot, &i) in r.iter_mut().zip(indices) {
            *slot = read(i, &canonical, w.half_log_scale);
        }
        for k in 0..s.jacobian.ncols() {
            let rate = A::from_coefficients(&s.motor_rates.fixed_view::<8, 1>(0, k).into_owned());
            let moved = A::conjugate_by_dilator(&rate, inverse.half_log_scale);
            let dg = to_canonical * (inverse.motor.compose(&moved).coefficients() * sign);
            for (row, &i) in indices.iter().enumerate() {
                j[(row, k)] = read(i, &dg, s.jacobian[(6, k)]);
            }
        }
        Ok(())
    }
}

/// `ρ - ρ_t`: the cooperative primitive's radius against a target (one row).
#[derive(Clone, Copy, Debug)]
pub struct Radius<T> {
    /// `ρ_t` (m).
    pub target: T,
}

impl<T: Scalar> Radius<T> {
    /// The residual and its gradient (`ρ̇ = 2 ρ μ̇`).
    pub fn evaluate<A: SimilarityAlgebra<Scalar = T>>(
        &self,
        s: &CooperativeSimilarityState<A>,
        r: &mut [T],
        j: &mut DMatrix<T>,
    ) {
        r[0] = s.radius - self.target;
        let two_rho = s.radius * lit::<T>(2.0);
        for k in 0..s.jacobian.ncols() {
            j[(0, k)] = two_rho * s.jacobian[(6, k)];
        }
    }
}

/// `Y* ⌋ X_c` for a sphere or plane `Y` (ten rows: the blades of grade N - 1): zero iff every end
/// effector lies on `Y`. The contraction is linear in `X_c`, so its Jacobian is the contraction
/// of `∂X_c/∂q`.
#[derive(Clone, Debug)]
pub struct Containment<A: ConformalAlgebra> {
    /// `Y` as a multivector (a sphere or a plane, grade 4).
    pub primitive: A::Multivector,
}

impl<A: SimilarityAlgebra> Containment<A> {
    /// In the sphere `y`.
    pub fn in_sphere(y: &A::Sphere) -> Self {
        Containment { primitive: y.to_multivector() }
    }

    /// In the plane `y`.
    pub fn in_plane(y: &A::Plane) -> Self {
        Containment { primitive: y.to_multivector() }
    }

    /// Rows: the blades of grade N - 1 (ten for three or four end effectors).
    pub fn rows(&self) -> usize {
        10
    }

    /// The residual and its Jacobian.
    pub fn evaluate(&self, s: &CooperativeSimilarityState<A>, r: &mut [A::Scalar], j: &mut DMatrix<A::Scalar>) {
        let p = &s.primitive;
        let round = |c: &[A::Scalar]| match p.grade {
            3 => A::Circle::from_coefficients(c).map(|x| x.to_multivector()),
            _ => A::Sphere::from_coefficients(c).map(|x| x.to_multivector()),
        };
        if let Some(x) = round(&p.value) {
            A::dual_contraction(&self.primitive, &x, p.grade, r);
        }
        let mut column = [nalgebra::zero::<A::Scalar>(); 10];
        for k in 0..p.jacobian.ncols() {
            if let Some(dx) = round(p.jacobian.column(k).as_slice()) {
                A::dual_contraction(&self.primitive, &dx, p.grade, &mut column);
                j.column_mut(k).copy_from_slice(&column);
            }
        }
    }
}
