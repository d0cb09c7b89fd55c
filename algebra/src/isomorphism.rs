//! Isomorphisms between motor algebras, and the checks that prove them.

use crate::chart::Chart;
use crate::motor::{inverse_of, Coefficients, Generator, MotorAlgebra};
use crate::MotorChart;
use nalgebra::SMatrix;
use std::marker::PhantomData;

/// The linear map from algebra `A` to algebra `B` given by their charts onto the canonical unit
/// dual quaternion: `own_B = C_B⁻¹ C_A own_A`. It is an algebra isomorphism exactly when both
/// products agree with their charts, which [`check_isomorphism`] verifies on samples.
#[derive(Clone, Copy, Debug, Default)]
pub struct Isomorphism<A, B>(PhantomData<(A, B)>);

impl<A: MotorAlgebra, B: MotorAlgebra<Scalar = A::Scalar>> Isomorphism<A, B> {
    /// The 8x8 matrix of the map on coefficients.
    pub fn matrix() -> SMatrix<A::Scalar, 8, 8> {
        inverse_of(&B::CHART).matrix::<A::Scalar>() * A::CHART.matrix::<A::Scalar>()
    }

    /// The 6x6 matrix of the map on generators.
    pub fn generator_matrix() -> SMatrix<A::Scalar, 6, 6> {
        inverse_of(&B::GENERATOR_CHART).matrix::<A::Scalar>() * A::GENERATOR_CHART.matrix::<A::Scalar>()
    }

    /// Maps an element.
    #[inline]
    pub fn map(a: &A) -> B {
        B::from_canonical(&a.to_canonical())
    }

    /// Maps coefficients (a Jacobian column, for instance).
    #[inline]
    pub fn map_coefficients(c: &Coefficients<A::Scalar>) -> Coefficients<A::Scalar> {
        B::CHART.from_canonical(&A::CHART.to_canonical(c))
    }

    /// Maps a generator.
    #[inline]
    pub fn map_generator(g: &Generator<A::Scalar>) -> Generator<A::Scalar> {
        B::GENERATOR_CHART.from_canonical(&A::GENERATOR_CHART.to_canonical(g))
    }

    /// Maps every column of an 8 x N matrix (an analytic Jacobian).
    pub fn map_columns<const N: usize>(j: &SMatrix<A::Scalar, 8, N>) -> SMatrix<A::Scalar, 8, N> {
        SMatrix::from_columns(&core::array::from_fn::<_, N, _>(|k| Self::map_coefficients(&j.column(k).into_owned())))
    }
}

/// Largest deviations found by [`check_isomorphism`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct IsomorphismReport {
    /// `max |φ(a b) - φ(a) φ(b)|` over the samples.
    pub product: f64,
    /// `max |φ(ã) - reverse(φ(a))|`.
    pub reverse: f64,
    /// `|φ(1) - 1|`.
    pub identity: f64,
    /// Whether both charts are valid (so the map is bijective).
    pub bijective: bool,
}

impl IsomorphismReport {
    /// Whether every deviation is at most `tolerance` and the map is bijective.
    pub fn holds(&self, tolerance: f64) -> bool {
        self.bijective && self.product <= tolerance && self.reverse <= tolerance && self.identity <= tolerance
    }
}

/// Measures how far the map `A → B` is from an algebra isomorphism on the sample pairs:
/// preservation of products, of the reverse and of the identity, and bijectivity.
pub fn check_isomorphism<A, B>(samples: &[(A, A)]) -> IsomorphismReport
where
    A: MotorAlgebra<Scalar = f64>,
    B: MotorAlgebra<Scalar = f64>,
{
    let map = Isomorphism::<A, B>::map;
    let bijective = chart_ok(&A::CHART) && chart_ok(&B::CHART);
    let mut report = IsomorphismReport {
        identity: (map(&A::identity()).coefficients() - B::identity().coefficients()).amax(),
        bijective,
        ..Default::default()
    };
    for (a, b) in samples {
        let lhs = map(&a.compose(b)).coefficients();
        let rhs = map(a).compose(&map(b)).coefficients();
        report.product = report.product.max((lhs - rhs).amax());
        let rev = (map(&a.reverse()).coefficients() - map(a).reverse().coefficients()).amax();
        report.reverse = report.reverse.max(rev);
    }
    report
}

fn chart_ok<const N: usize>(c: &Chart<N>) -> bool {
    c.is_valid()
}
