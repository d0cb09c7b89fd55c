//! The cooperative similarity transformation of three or four end effectors (Löw, Bilaloglu,
//! Calinon, "Cooperative Task Spaces for Multi-Arm Manipulation Control based on Similarity
//! Transformations"): the `V = T R D` that maps a unit reference primitive onto the cooperative
//! primitive `X_c`, its seven-coordinate logarithm and their Jacobian.
//!
//! **The reference and the frame.** For three end effectors the reference is the unit circle in
//! the `e1 e2` plane about the origin, for four the unit sphere about the origin. `V` scales by
//! `X_c`'s radius `ρ` (`D(½ ln ρ)`), rotates by the frame `R = [r1 r2 r3]` and translates to its
//! centre `c`:
//!
//! - circle: `r3` the unit normal of `X_c`'s plane (oriented with `X_c`, along
//!   `(x2 - x1) × (x3 - x1)`), `r1` toward the first end effector, `r2 = r3 × r1`;
//! - sphere: `r1` toward the first end effector, `r2` toward the second (its part orthogonal to
//!   `r1`), `r3 = r1 × r2`.
//!
//! So `V` maps the reference point `e1` onto the first end effector: the circle's symmetry (the
//! rotation about its normal) and the sphere's (every rotation) are fixed by the arms, and the
//! seven coordinates are all defined. `c` and `ρ` are read from `X_c` in the algebra's terms
//! ([`ConformalAlgebra::round_center_rate`], [`ConformalAlgebra::squared_radius_rate`]), the
//! normal from its carrier plane ([`ConformalAlgebra::circle_normal_rate`]), all three at once
//! ([`ConformalAlgebra::round_rates`]).
//!
//! **The Jacobian.** Per joint, `ċ`, `ρ̇` and the normal's rate come from the column of `∂X_c/∂q`;
//! the frame's rate from those and the end effectors' velocities, its angular velocity as
//! `ω = ½ Σ r_k × ṙ_k` (exact for an orthonormal frame); then `Ṁ = ½ ξ M` with the spatial twist
//! `ξ = [ċ - ω × c; ω]`, and the logarithm's rate from the motor logarithm's own Jacobian.
//!
//! **Limits.** Two coincident end effectors ([`CooperativePrimitiveState::check`]), three
//! collinear or four coplanar ones (the primitive is flat: no centre, no finite radius), four on
//! one circle (`X_c` vanishes) and, for the sphere, a second end effector on the diameter
//! through the first (no `r2`) are typed errors (flat meaning a radius above [`FLAT_RATIO`] times the end effectors' spread). Near
//! them the values stay finite and grow, the radius like the inverse distance to collinearity
//! (tested 1 mm off a line and off a plane).

use crate::point_pair::ConformalBackend;
use crate::primitive::{CoincidentEndEffectors, CooperativePrimitiveState, UnsupportedCount};
use cdts_algebra::BladeMatrices;
use cdts_algebra::MotorChart;
use cdts_algebra::{lit, AlgebraError, ConformalPrimitive, LogConvention, MotorAlgebra, Similarity, SimilarityAlgebra};
use cdts_algebra::{ConformalAlgebra, RoundReading, Scalar, SimilarityLog};
use cdts_core::multi_arm::CooperativeState;
use nalgebra::{ComplexField, DMatrix, Matrix3, Rotation3, SMatrix, SVector, UnitQuaternion, Vector3};
use std::fmt;

/// Three end effectors whose circle has a radius above this many times their largest distance
/// (four: sphere) are treated as flat: at `10⁶` (a circle of 500 km through end effectors 0.5 m
/// apart) the radius is set by rounding, not by the arms.
pub const FLAT_RATIO: f64 = 1e6;

/// The wedge of the end effectors' points, moved to the first and scaled to unit spread, below
/// this many times the product of those points' largest coefficients is zero up to rounding
/// (`10⁻¹²`, a thousand roundings of the product): the end effectors are concyclic
/// (cospherical). Moved and scaled first, the test reads the shape alone, the same from 10 µm
/// to 100 km.
pub const VANISHING: f64 = 1e-12;

/// Whether three (four) points lie on one circle (sphere) up to rounding: the wedge of their
/// conformal points vanishes ([`VANISHING`]), read in coordinates where the first point is the
/// origin and the largest distance between two points is 1. Coincident points are refused before.
fn concyclic<A: ConformalAlgebra>(x: &[Vector3<A::Scalar>]) -> bool {
    let zero = nalgebra::zero::<A::Scalar>();
    let spread =
        x.iter().flat_map(|a| x.iter().map(move |b| (a - b).norm())).fold(zero, |m, d| if d > m { d } else { m });
    if !greater(spread, zero) {
        return true;
    }
    let points: Vec<A::Point> = x.iter().map(|p| A::point(&((p - x[0]) / spread))).collect();
    let amax = |c: &[A::Scalar]| c.iter().fold(zero, |m, v| if v.abs() > m { v.abs() } else { m });
    let size = points.iter().fold(nalgebra::one::<A::Scalar>(), |p, y| p * amax(y.coefficients()));
    let circle = A::wedge_point_pair(&points[2], &A::wedge(&points[0], &points[1]));
    let wedge = match points.get(3) {
        Some(p) => amax(A::wedge_point_circle(p, &circle).coefficients()),
        None => amax(circle.coefficients()),
    };
    !greater(wedge, size * lit::<A::Scalar>(VANISHING))
}

/// Why the cooperative similarity is not defined at a configuration.
#[derive(Clone, Debug, PartialEq)]
pub enum SimilarityError {
    /// Not three or four end effectors.
    Count(UnsupportedCount),
    /// Two end effectors (nearly) coincide: `X_c` vanishes.
    Coincident(CoincidentEndEffectors),
    /// Three collinear or four coplanar end effectors: `X_c` is a line or a plane.
    Flat {
        /// The number of end effectors.
        count: usize,
    },
    /// Four end effectors on one circle: `X_c` vanishes, no sphere is determined.
    Concyclic,
    /// Four end effectors with the second on the diameter through the first: no `r2`.
    DegenerateFrame,
    /// The motor logarithm refused the frame.
    Algebra(AlgebraError),
}

impl fmt::Display for SimilarityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimilarityError::Count(e) => write!(f, "cooperative similarity: {e}; it is defined for 3 or 4"),
            SimilarityError::Coincident(e) => write!(f, "cooperative similarity: {e}"),
            SimilarityError::Flat { count: 3 } => {
                write!(f, "cooperative similarity: the three end effectors are collinear (the circle is a line)")
            }
            SimilarityError::Flat { count } => {
                write!(f, "cooperative similarity: the {count} end effectors are coplanar (the sphere is a plane)")
            }
            SimilarityError::Concyclic => {
                write!(f, "cooperative similarity: the four end effectors lie on one circle (no sphere through them)")
            }
            SimilarityError::DegenerateFrame => write!(
                f,
                "cooperative similarity: the second end effector lies on the sphere's diameter through the first (no frame)"
            ),
            SimilarityError::Algebra(e) => write!(f, "cooperative similarity: {e}"),
        }
    }
}

impl std::error::Error for SimilarityError {}

impl From<UnsupportedCount> for SimilarityError {
    fn from(e: UnsupportedCount) -> Self {
        SimilarityError::Count(e)
    }
}

/// The cooperative primitive, the similarity `V` that maps the unit reference onto it, `log V`
/// and its Jacobian, for one configuration.
#[derive(Clone, Debug)]
pub struct CooperativeSimilarityState<A: SimilarityAlgebra> {
    /// `X_c` and its Jacobian.
    pub primitive: CooperativePrimitiveState<A>,
    /// The convention of the motor logarithm.
    pub convention: LogConvention,
    /// `V = M D(½ ln ρ)`.
    pub similarity: Similarity<A>,
    /// The centre `c` of `X_c`.
    pub center: Vector3<A::Scalar>,
    /// Its radius `ρ`.
    pub radius: A::Scalar,
    /// The frame `[r1 r2 r3]` (columns).
    pub frame: Matrix3<A::Scalar>,
    /// `log V`: the motor's generator in the algebra's own coordinates, then `μ = ½ ln ρ`.
    pub value: SimilarityLog<A::Scalar>,
    /// `∂ log V / ∂q` (7 x Σ n_i).
    pub jacobian: DMatrix<A::Scalar>,
    /// `Ṁ` for each joint (8 x Σ n_i; `μ̇` is the last row of [`Self::jacobian`]).
    pub motor_rates: DMatrix<A::Scalar>,
}

/// The names of the seven logarithm coordinates: the algebra's generator basis, then `mu`.
pub fn log_basis<A: MotorAlgebra>() -> Vec<String> {
    A::GENERATOR_BASIS.iter().map(|s| s.to_string()).chain(std::iter::once("mu".to_string())).collect()
}

/// The largest distance between two of the points.
fn spread<A: SimilarityAlgebra>(points: &[Vector3<A::Scalar>]) -> A::Scalar {
    let pairs = (0..points.len()).flat_map(|i| (0..i).map(move |j| (i, j)));
    pairs.fold(nalgebra::zero::<A::Scalar>(), |m, (i, j)| {
        let d = (points[i] - points[j]).norm();
        if d > m {
            d
        } else {
            m
        }
    })
}

/// The linear maps from `Ẋ_c`'s blade coefficients to `[ċ; (ρ²)˙; ṅ]`, one column per blade.
fn rate_maps<A: SimilarityAlgebra>(rates: &[RoundReading<A::Scalar>]) -> SMatrix<A::Scalar, 7, 10> {
    let mut maps = SMatrix::<A::Scalar, 7, 10>::zeros();
    for (b, rate) in rates.iter().enumerate() {
        maps.fixed_view_mut::<3, 1>(0, b).copy_from(&rate.center);
        maps[(3, b)] = rate.squared_radius;
        maps.fixed_view_mut::<3, 1>(4, b).copy_from(&rate.normal);
    }
    maps
}

/// `ω` of a rotating frame `F` from its rate: `½ Σ_k F e_k × Ḟ e_k`.
fn angular_rate<T: Scalar>(frame: &Matrix3<T>, rate: &Matrix3<T>) -> Vector3<T> {
    let sum = frame.column(0).cross(&rate.column(0))
        + frame.column(1).cross(&rate.column(1))
        + frame.column(2).cross(&rate.column(2));
    sum * lit::<T>(0.5)
}

impl<A: SimilarityAlgebra> CooperativeSimilarityState<A> {
    /// A buffer for three or four chains of `dofs` joints each.
    pub fn new(dofs: &[usize], convention: LogConvention) -> Result<Self, UnsupportedCount> {
        if !(3..=4).contains(&dofs.len()) {
            return Err(UnsupportedCount { found: dofs.len() });
        }
        let n = dofs.iter().sum();
        Ok(CooperativeSimilarityState {
            primitive: CooperativePrimitiveState::new(dofs)?,
            convention,
            similarity: Similarity::identity(),
            center: Vector3::zeros(),
            radius: nalgebra::zero(),
            frame: Matrix3::identity(),
            value: SimilarityLog::zeros(),
            jacobian: DMatrix::zeros(7, n),
            motor_rates: DMatrix::zeros(8, n),
        })
    }

    /// Evaluates `X_c`, `V`, `log V` and the Jacobian from the chains' kinematics in `s`.
    ///
    /// The Jacobian column of a joint: the rates of the centre, squared radius and normal it
    /// causes (linear in `Ẋ_c`, by `rate_maps`), the frame's rate, and from those the motor's
    /// twist and `log V`'s rate.
    pub fn evaluate<B: ConformalBackend>(&mut self, s: &CooperativeState<A, B>) -> Result<(), SimilarityError> {
        self.primitive.evaluate(s)?;
        self.primitive.check().map_err(SimilarityError::Coincident)?;
        let count = s.chains.len();
        let flat = SimilarityError::Flat { count };
        let ee: Vec<Vector3<A::Scalar>> = s.chains.iter().map(|c| c.ee.translation()).collect();
        if concyclic::<A>(&ee) {
            return Err(SimilarityError::Concyclic);
        }
        let x = self.round(self.primitive.value.as_slice()).ok_or(flat.clone())?;
        // ċ, (ρ²)˙ and ṅ are linear in Ẋ_c: the rates along each blade of X_c (ten for a circle,
        // five for a sphere), read at once with the centre, radius and normal; per joint then a
        // product with its Jacobian column.
        let blades = self.primitive.value.len();
        let still = match self.primitive.grade {
            3 => A::Circle::zero().to_multivector(),
            _ => A::Sphere::zero().to_multivector(),
        };
        let directions: [A::Multivector; 10] = core::array::from_fn(|b| {
            let mut unit = [nalgebra::zero::<A::Scalar>(); 10];
            unit[b] = nalgebra::one::<A::Scalar>();
            self.round(&unit[..blades]).unwrap_or_else(|| still.clone())
        });
        let zero = Vector3::zeros();
        let none = RoundReading { center: zero, squared_radius: nalgebra::zero::<A::Scalar>(), normal: zero };
        let mut rates = [none; 10];
        let reading =
            A::round_rates(&x, count == 3, &directions[..blades], &mut rates[..blades]).ok_or(flat.clone())?;
        let (c, r2, normal) = (reading.center, reading.squared_radius, reading.normal);
        let (x1, x2) = (ee[0], ee[1]);
        // A radius beyond FLAT_RATIO times the end effectors' spread is rounding, not geometry.
        let limit = spread::<A>(&ee) * lit::<A::Scalar>(FLAT_RATIO);
        if !greater(limit * limit, r2) {
            return Err(flat);
        }
        let (frame, _) = frame_and_rate(count, &c, &zero, &x1, &zero, &x2, &zero, &normal, &zero)?;
        let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(frame));
        let motor = A::from_rotation_translation(&q, &c).with_positive_scalar();
        let mu = r2.ln() * lit::<A::Scalar>(0.25);
        let (g, log_jacobian) = motor.log_with_jacobian(self.convention).map_err(SimilarityError::Algebra)?;
        self.similarity = Similarity { motor, half_log_scale: mu };
        self.center = c;
        self.radius = r2.sqrt();
        self.frame = frame;
        self.value.fixed_rows_mut::<6>(0).copy_from(&g);
        self.value[6] = mu;
        // Columns: chain `i`'s joints move only its end effector.
        let maps = rate_maps::<A>(&rates[..blades]);
        let mut column = 0;
        for (i, chain) in s.chains.iter().enumerate() {
            for k in 0..chain.jacobian.ncols() {
                let mut rates = SVector::<A::Scalar, 7>::zeros();
                for (b, &d) in self.primitive.jacobian.column(column).iter().enumerate() {
                    rates += maps.column(b) * d;
                }
                let (dc, dr2, dn) =
                    (rates.fixed_rows::<3>(0).into_owned(), rates[3], rates.fixed_rows::<3>(4).into_owned());
                let velocity = chain.ee.translation_rate(&cdts_core::tasks::rate::<A>(&chain.jacobian, k));
                let moving = |j: usize| if j == i { velocity } else { zero };
                let (_, df) = frame_and_rate(count, &c, &dc, &x1, &moving(0), &x2, &moving(1), &normal, &dn)?;
                let omega = angular_rate(&frame, &df);
                let v = dc - omega.cross(&c);
                let twist = SVector::<A::Scalar, 6>::from([v.x, v.y, v.z, omega.x, omega.y, omega.z]);
                let rate = motor.rate_from_spatial_twist(&twist).coefficients();
                self.motor_rates.column_mut(column).copy_from(&rate);
                self.jacobian.fixed_view_mut::<6, 1>(0, column).copy_from(&(log_jacobian * rate));
                self.jacobian[(6, column)] = dr2 / (r2 * lit::<A::Scalar>(4.0));
                column += 1;
            }
        }
        Ok(())
    }

    /// The round (circle or sphere) with these coefficients, as a multivector.
    fn round(&self, c: &[A::Scalar]) -> Option<A::Multivector> {
        match self.primitive.grade {
            3 => A::Circle::from_coefficients(c).map(|x| x.to_multivector()),
            _ => A::Sphere::from_coefficients(c).map(|x| x.to_multivector()),
        }
    }
}

/// `a > b`, false if either is NaN.
fn greater<T: Scalar>(a: T, b: T) -> bool {
    a.partial_cmp(&b) == Some(std::cmp::Ordering::Greater)
}

/// `a / |a|` and its rate; `None` for a vector below `floor` in length.
fn unit<T: Scalar>(a: &Vector3<T>, da: &Vector3<T>, floor: T) -> Option<(Vector3<T>, Vector3<T>)> {
    let l = a.norm();
    if !greater(l, floor) || !l.is_finite() {
        return None;
    }
    let u = a / l;
    Some((u, (da - u * u.dot(da)) / l))
}

/// The unit part of `b` orthogonal to the unit `u` (one Gram-Schmidt step), and its rate.
fn orthogonal_unit<T: Scalar>(
    (u, du): (&Vector3<T>, &Vector3<T>),
    b: &Vector3<T>,
    db: &Vector3<T>,
    floor: T,
) -> Option<(Vector3<T>, Vector3<T>)> {
    let along = u.dot(b);
    let w = b - u * along;
    let dw = db - du * along - u * (du.dot(b) + u.dot(db));
    unit(&w, &dw, floor)
}

/// The frame `[r1 r2 r3]` of the module's description and its rate.
#[allow(clippy::too_many_arguments)]
fn frame_and_rate<T: Scalar>(
    count: usize,
    c: &Vector3<T>,
    dc: &Vector3<T>,
    x1: &Vector3<T>,
    dx1: &Vector3<T>,
    x2: &Vector3<T>,
    dx2: &Vector3<T>,
    normal: &Vector3<T>,
    dnormal: &Vector3<T>,
) -> Result<(Matrix3<T>, Matrix3<T>), SimilarityError> {
    let (d1, dd1) = (x1 - c, dx1 - dc);
    // Relative to the primitive's size: below it the frame is lost in rounding.
    let floor = d1.norm() * lit::<T>(1e-9);
    let ((r1, dr1), (r2, dr2), (r3, dr3)) = if count == 3 {
        let (r3, dr3) = unit(normal, dnormal, T::zero()).ok_or(SimilarityError::Flat { count })?;
        let (r1, dr1) = orthogonal_unit((&r3, &dr3), &d1, &dd1, floor).ok_or(SimilarityError::Flat { count })?;
        ((r1, dr1), (r3.cross(&r1), dr3.cross(&r1) + r3.cross(&dr1)), (r3, dr3))
    } else {
        let (r1, dr1) = unit(&d1, &dd1, floor).ok_or(SimilarityError::Flat { count })?;
        let (r2, dr2) = orthogonal_unit((&r1, &dr1), &(x2 - c), &(dx2 - dc), floor * lit::<T>(1e3))
            .ok_or(SimilarityError::DegenerateFrame)?;
        ((r1, dr1), (r2, dr2), (r1.cross(&r2), dr1.cross(&r2) + r1.cross(&dr2)))
    };
    Ok((Matrix3::from_columns(&[r1, r2, r3]), Matrix3::from_columns(&[dr1, dr2, dr3])))
}
