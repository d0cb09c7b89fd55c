//! What every algebra's own exp and log must satisfy, as numbers a test suite can bound: the
//! round trip, agreement with the canonical chart (an independent computation), and central
//! differences of both Jacobians. `cdts-dq` and `cdts-cga` run it; a new algebra runs it too.

use crate::backend::{chart_exp_with_jacobian, chart_log_with_jacobian_unchecked};
use crate::canonical::LogConvention;
use crate::finite_difference::{central_jacobian, relative_error};
use crate::motor::{Coefficients, Generator, MotorAlgebra};
use nalgebra::{DMatrix, DVector};

/// The largest deviations found at one generator.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ExpLogReport {
    /// `|log(exp g) - g|∞`.
    pub round_trip: f64,
    /// `|exp g - chart exp g|∞` over the motor and its Jacobian.
    pub exp_vs_chart: f64,
    /// `|log M - chart log M|∞`, and of `J_log J_exp` (their Jacobians along the manifold).
    pub log_vs_chart: f64,
    /// `|J_log J_exp - I|∞`: the Jacobians are inverse along the manifold.
    pub inverse: f64,
    /// Relative error of the exp Jacobian against central differences.
    pub exp_fd: f64,
    /// Relative error of the log Jacobian against central differences (off-manifold directions
    /// included: they differentiate the log formula's own extension).
    pub log_fd: f64,
    /// Number of coefficients of exp and log that differ in some bit from the chart's.
    pub differing_bits: usize,
}

/// Measures the algebra's own exp and log at `g` under convention `c`.
pub fn exp_log_report<A: MotorAlgebra<Scalar = f64>>(g: &Generator<f64>, c: LogConvention) -> ExpLogReport {
    let (m, je) = A::exp_with_jacobian(g, c);
    let (mc, jec) = chart_exp_with_jacobian::<A>(g, c);
    let (l, jl) = m.log_with_jacobian_unchecked(c);
    let (lc, jlc) = chart_log_with_jacobian_unchecked(&m, c);
    let exp_f = |x: &DVector<f64>| {
        DVector::from_column_slice(A::exp(&Generator::from_column_slice(x.as_slice()), c).coefficients().as_slice())
    };
    let log_f = |x: &DVector<f64>| {
        let m = A::from_coefficients(&Coefficients::from_column_slice(x.as_slice()));
        DVector::from_column_slice(m.log_with_jacobian_unchecked(c).0.as_slice())
    };
    let exp_fd = central_jacobian(exp_f, &DVector::from_column_slice(g.as_slice()), 1e-6);
    let log_fd = central_jacobian(log_f, &DVector::from_column_slice(m.coefficients().as_slice()), 1e-6);
    let differing = |a: &[f64], b: &[f64]| a.iter().zip(b).filter(|(x, y)| x != y).count();
    ExpLogReport {
        round_trip: (l - g).amax(),
        exp_vs_chart: (m.coefficients() - mc.coefficients()).amax().max((je - jec).amax()),
        log_vs_chart: (l - lc).amax().max((jl * je - jlc * je).amax()),
        inverse: (jl * je - nalgebra::SMatrix::<f64, 6, 6>::identity()).amax(),
        exp_fd: relative_error(&DMatrix::from_column_slice(8, 6, je.as_slice()), &exp_fd),
        log_fd: relative_error(&DMatrix::from_column_slice(6, 8, jl.as_slice()), &log_fd),
        differing_bits: differing(m.coefficients().as_slice(), mc.coefficients().as_slice())
            + differing(l.as_slice(), lc.as_slice()),
    }
}

/// The largest difference between the algebra's product of two basis blades and its blade
/// table [`MotorAlgebra::PRODUCTS`], over all 64 pairs (zero when the table is the product's).
pub fn blade_products_disagreement<A: MotorAlgebra<Scalar = f64>>() -> f64 {
    let blade = |k: usize| A::from_coefficients(&Coefficients::from_fn(|i, _| if i == k { 1.0 } else { 0.0 }));
    let mut worst: f64 = 0.0;
    for i in 0..8 {
        for j in 0..8 {
            let (k, sign) = A::PRODUCTS[i][j];
            let expected = Coefficients::from_fn(|r, _| if r == k as usize { f64::from(sign) } else { 0.0 });
            worst = worst.max((blade(i).compose(&blade(j)).coefficients() - expected).amax());
        }
    }
    worst
}

/// The largest difference between the algebra's own readings (translation, its rate, the twist
/// of a line, the hemisphere, the unit check) and the chart's, at the unit motor `m` moving with
/// `rate`: zero to rounding when each own formula is the chart's in the algebra's terms.
pub fn own_readings_disagreement<A: MotorAlgebra<Scalar = f64>>(m: &A, rate: &A) -> f64 {
    use crate::own;
    let line = rate.compose(&m.reverse());
    let differences = [
        (m.translation() - own::chart_translation(m)).amax(),
        (m.translation_rate(rate) - own::chart_translation_rate(m, rate)).amax(),
        (A::twist_of(&line) - own::chart_twist_of(&line)).amax(),
        (m.hemisphere() - own::chart_hemisphere(m)).abs(),
        (crate::canonical::check_loggable(&A::CHART.to_canonical(&m.coefficients()), "log").is_ok() as u8 as f64
            - m.check_loggable("log").is_ok() as u8 as f64)
            .abs(),
    ];
    differences.into_iter().fold(0.0, f64::max)
}

/// The largest difference between the factored kernels ([`crate::factored`]) and the algebra's
/// full product at the unit motor `m = (1 + τ) R`: the split and its composition, the rotor
/// sandwich of every blade (`R e_k R̃`), a rotor product, and a line moved by the translator
/// (`T L T̃`), each against [`RigidMotion::compose`](crate::RigidMotion::compose) of the whole elements.
pub fn factored_disagreement<A: MotorAlgebra<Scalar = f64>>(m: &A, line: &A) -> f64 {
    use crate::factored::{compose, rotor_product, rotor_sandwich, split, translate_line};
    let c = |x: &A| -> [f64; 8] { x.coefficients().into() };
    let of = |x: &[f64; 8]| A::from_coefficients(&Coefficients::from(*x));
    let amax = |a: &[f64; 8], b: &[f64; 8]| a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    let (tau, r) = split::<A>(&c(m));
    let rotor = of(&r);
    let translator = m.compose(&rotor.reverse());
    let mut worst = amax(&compose::<A>(&tau, &r), &c(m));
    let line_slots = crate::sparse::line_slots(&A::PRODUCTS);
    for k in (0..8).filter(|k| line_slots & (1 << k) != 0) {
        let blade = Coefficients::from_fn(|i, _| if i == k { 1.0 } else { 0.0 });
        let expected = rotor.compose(&A::from_coefficients(&blade)).compose(&rotor.reverse());
        worst = worst.max(amax(&rotor_sandwich::<A>(&r, k as u8, 1.0), &c(&expected)));
    }
    worst = worst.max(amax(&rotor_product::<A>(&r, &r), &c(&rotor.compose(&rotor))));
    let l: [f64; 8] = core::array::from_fn(|k| if line_slots & (1 << k) != 0 { c(line)[k] } else { 0.0 });
    let moved = translator.compose(&of(&l)).compose(&translator.reverse());
    worst.max(amax(&translate_line::<A>(&tau, &l), &c(&moved)))
}

/// [`factored_disagreement`] at motors with and without rotation (a half turn among them) and a
/// general line: what each algebra's test bounds.
pub fn factored_disagreement_at_samples<A: MotorAlgebra<Scalar = f64>>() -> f64 {
    let line = A::from_coefficients(&Coefficients::from_fn(|i, _| 0.3 * i as f64 - 0.7));
    let generators = [
        [0.3, -0.2, 0.5, 1.0, -2.0, 0.5],
        [0.0, 0.0, 0.0, 0.4, 0.1, -0.3],
        [std::f64::consts::FRAC_PI_2, 0.0, 0.0, -0.2, 0.3, 0.9],
    ];
    let at = |g: [f64; 6]| factored_disagreement(&A::exp(&Generator::from(g), LogConvention::Decoupled), &line);
    generators.into_iter().map(at).fold(0.0, f64::max)
}
