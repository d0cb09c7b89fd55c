//! The equivalence suite: native CGA, native DQ, native PGA and the canonical backend (for each algebra)
//! are independent computations of the same quantities, and agree on every one of them — joint
//! frames, M1, M2, Mr, Ma and their analytic and geometric Jacobians, the point pair and its
//! Jacobian, task residuals and their Jacobians — at 256 random configurations and base poses,
//! under each exp/log convention. CGA's own point sandwich `M e0 M̃`, which no other algebra has,
//! is checked against canonical DQ's end-effector positions and velocities. They agree to rounding, not bit for bit. Two deliberately
//! broken algebras (a wrong chart sign, an exp that ignores the screw convention) make the suite
//! fail, and tests below assert that they do.

use cdts_algebra::Canonical;
use cdts_algebra::MotorChart;
use cdts_algebra::Native;
use cdts_conformal::ConformalBackend;
use cdts_core::space::CdtsBackend;
mod common;

use cdts_algebra::{
    Backend, Chart, Coefficients, ExpJacobian, Generator, LogConvention, LogWithJacobian, MotorAlgebra, RigidMotion,
};
use cdts_cga::Motor;
use cdts_cga::{Line, Plane, Point, Sphere};
use cdts_conformal::point_pair::PointPairState;
use cdts_conformal::tasks::{
    AbsoluteAxis as ConformalAbsoluteAxis, Containment, CooperativePointReach, LineAlignment as ConformalLineAlignment,
    PrimitiveReach,
};
use cdts_conformal::ConformalState;
use cdts_core::kinematics::{AnalyticJacobian, Chain, TwistFrame};
use cdts_core::robot::{panda, ArmModel, Pose};
use cdts_core::space::{CdtsState, DualArm};
use cdts_core::tasks::generic::{Distance, MotorTarget, PointOnPlane};
use cdts_core::tasks::{MotorSource, Residual};
use cdts_dq::DualQuaternion;
use nalgebra::{DMatrix, DVector, UnitQuaternion, Vector3};
use proptest::prelude::*;

type Dq = DualQuaternion<f64>;
type Cga = Motor<f64>;
type Pga = cdts_pga::Motor<f64>;

const TOLERANCE: f64 = 1e-12;

fn pose() -> impl Strategy<Value = Pose> {
    (common::vec3(), common::vec3())
        .prop_map(|(r, t)| Pose { rotation: UnitQuaternion::from_scaled_axis(r * 0.8), translation: t * 0.5 })
}

/// The end effectors' distance at `q` on bases `b1`, `b2` (canonical DQ).
fn end_effector_distance(q: &[f64], b1: &Pose, b2: &Pose) -> f64 {
    let model = panda("panda_hand_tcp").unwrap();
    let arms = arms::<Dq, Canonical>(&model, b1, b2, LogConvention::Decoupled);
    let mut s = arms.state();
    arms.evaluate(q, &mut s).map_or(0.0, |()| (s.arm1.ee.translation() - s.arm2.ee.translation()).norm())
}

/// A configuration and two bases whose end effectors are at least 1 mm apart: the point pair and
/// the tasks on it are defined there, so a draw (and a shrunk one) never reaches the degenerate
/// case, where the suite would have nothing to compare.
fn draw() -> impl Strategy<Value = (Vec<f64>, Pose, Pose)> {
    (configuration(&panda("panda_hand_tcp").unwrap()), pose(), pose())
        .prop_filter("end effectors at least 1 mm apart", |(q, b1, b2)| end_effector_distance(q, b1, b2) >= 1e-3)
}

/// Joint values uniformly inside the Panda's limits, both arms.
fn configuration(model: &ArmModel) -> impl Strategy<Value = Vec<f64>> {
    let ranges: Vec<_> = model.joints.iter().map(|j| j.lower..j.upper).collect();
    (ranges.clone(), ranges).prop_map(|(a, b)| a.into_iter().chain(b).collect())
}

/// Every quantity of one evaluation, in the canonical chart's coordinates (each algebra's
/// results mapped by its constant chart), named for the failure message.
#[derive(Debug, Default)]
struct Snapshot {
    values: Vec<(String, DMatrix<f64>)>,
}

impl Snapshot {
    fn push(&mut self, name: &str, m: DMatrix<f64>) {
        self.values.push((name.to_string(), m));
    }

    fn motor<A: MotorAlgebra<Scalar = f64>>(&mut self, name: &str, m: &A, j: Option<&AnalyticJacobian<f64>>) {
        self.push(name, DMatrix::from_column_slice(8, 1, m.to_canonical().as_slice()));
        if let Some(j) = j {
            let mapped = A::CHART.matrix::<f64>() * j;
            self.push(&format!("∂{name}/∂q"), DMatrix::from_column_slice(8, j.ncols(), mapped.as_slice()));
        }
    }

    /// `max |a - b| / (1 + max |b|)` over the quantities, with the worst one's name.
    fn difference(&self, reference: &Snapshot) -> (f64, String) {
        let mut worst = (0.0, String::new());
        for ((name, a), (_, b)) in self.values.iter().zip(&reference.values) {
            let e = (a - b).amax() / (1.0 + b.amax());
            let e = if e.is_nan() { f64::INFINITY } else { e };
            if e > worst.0 {
                worst = (e, name.clone());
            }
        }
        worst
    }

    fn differing_bits(&self, other: &Snapshot) -> usize {
        self.values
            .iter()
            .zip(&other.values)
            .map(|((_, a), (_, b))| a.iter().zip(b.iter()).filter(|(x, y)| x != y).count())
            .sum()
    }
}

fn arms<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    m: &ArmModel,
    b1: &Pose,
    b2: &Pose,
    c: LogConvention,
) -> DualArm<A, B> {
    DualArm::new(Chain::new(m.clone(), b1), Chain::new(m.clone(), b2), c)
}

fn task<S: cdts_core::tasks::CdtsView<Algebra: MotorAlgebra<Scalar = f64>>>(
    snap: &mut Snapshot,
    name: &str,
    r: &dyn Residual<S>,
    s: &S,
    map: &DMatrix<f64>,
) -> Result<(), String> {
    let dof = s.cdts().configuration.len();
    let (mut v, mut j) = (DVector::zeros(r.dim()), DMatrix::zeros(r.dim(), dof));
    r.evaluate(s, v.as_mut_slice(), j.as_view_mut()).map_err(|e| format!("{name}: {e}"))?;
    snap.push(name, map * DMatrix::from_column_slice(r.dim(), 1, v.as_slice()));
    snap.push(&format!("∂{name}/∂q"), map * j);
    Ok(())
}

/// Everything the generic code computes for algebra `A` by `backend` (an error if the CDTS
/// refuses the configuration, which a correct algebra never does here).
fn try_snapshot<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    q: &[f64],
    b1: &Pose,
    b2: &Pose,
    c: LogConvention,
) -> Result<Snapshot, String> {
    let model = panda("panda_hand_tcp").unwrap();
    let arms = arms::<A, B>(&model, b1, b2, c);
    let mut s = arms.state();
    arms.evaluate(q, &mut s).map_err(|e| e.to_string())?;
    let mut snap = Snapshot::default();
    for (i, f) in s.arm1.frames().chain(s.arm2.frames()).enumerate() {
        snap.motor(&format!("joint frame {i}"), &f, None);
    }
    snap.motor("M1", &s.arm1.ee, Some(&s.arm1.jacobian));
    snap.motor("M2", &s.arm2.ee, Some(&s.arm2.jacobian));
    snap.motor("Mr", &s.relative, Some(&s.relative_jacobian));
    snap.motor("Ma", &s.absolute, Some(&s.absolute_jacobian));
    for frame in [TwistFrame::World, TwistFrame::LocalWorldAligned, TwistFrame::Local] {
        snap.push(
            &format!("Jr twist {frame:?}"),
            DMatrix::from_column_slice(6, q.len(), s.relative_twist_jacobian(frame).as_slice()),
        );
        snap.push(
            &format!("Ja twist {frame:?}"),
            DMatrix::from_column_slice(6, q.len(), s.absolute_twist_jacobian(frame).as_slice()),
        );
    }
    let target =
        A::from_rotation_translation(&UnitQuaternion::from_euler_angles(0.3, -0.2, 0.9), &Vector3::new(0.4, 0.1, 0.5));
    let generator_map = A::GENERATOR_CHART.matrix::<f64>();
    let generator_map = DMatrix::from_column_slice(6, 6, generator_map.as_slice());
    for source in [MotorSource::Arm1, MotorSource::Relative, MotorSource::Absolute] {
        task(
            &mut snap,
            &format!("log(M̃t {})", source.name()),
            &MotorTarget::new(source, &target, c),
            &s,
            &generator_map,
        )?;
    }
    let one = DMatrix::identity(1, 1);
    task(&mut snap, "distance", &Distance { distance: 0.3 }, &s, &one)?;
    let plane = PointOnPlane::new(MotorSource::Absolute, &Vector3::new(0.2, 0.1, 1.0), 0.4).unwrap();
    task(&mut snap, "point on plane", &plane, &s, &one)?;
    Ok(snap)
}

fn snapshot<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    q: &[f64],
    b1: &Pose,
    b2: &Pose,
    c: LogConvention,
) -> Snapshot {
    try_snapshot::<A, B>(q, b1, b2, c)
        .unwrap_or_else(|e| panic!("{} {} ({c:?}) refused q = {q:?}, bases at {b1:?}, {b2:?}: {e}", B::NAME, A::NAME))
}

/// The conformal extension: the point pair and the tasks on conformal primitives, for CGA by
/// `backend`.
fn conformal_snapshot<B: ConformalBackend>(q: &[f64], b1: &Pose, b2: &Pose, c: LogConvention) -> Snapshot {
    let model = panda("panda_hand_tcp").unwrap();
    let arms = arms::<Cga, B>(&model, b1, b2, c);
    let mut cdts: CdtsState<Cga, B> = arms.state();
    arms.evaluate(q, &mut cdts).unwrap();
    let mut point_pair = PointPairState::new(7, 7);
    point_pair.evaluate(&cdts);
    let fail = |e: String| panic!("{} CGA refused q = {q:?}: {e}", B::NAME);
    let mut snap = Snapshot::default();
    snap.push("X1 ∧ X2", DMatrix::from_column_slice(10, 1, &point_pair.value.c));
    snap.push("∂(X1 ∧ X2)/∂q", DMatrix::from_column_slice(10, 14, point_pair.jacobian.as_slice()));
    let state = ConformalState { cdts, point_pair };
    let id = |r: &dyn Residual<ConformalState<Cga>>| DMatrix::identity(r.dim(), r.dim());
    let reach = CooperativePointReach::new(&Vector3::new(0.5, 0.0, 0.4));
    task(&mut snap, "cooperative point reach", &reach, &state, &id(&reach)).unwrap_or_else(fail);
    let sphere = Sphere::from_center_radius(&Vector3::new(0.4, 0.1, 0.5), 0.3).unwrap();
    task(
        &mut snap,
        "point pair in a sphere",
        &Containment { target: sphere },
        &state,
        &id(&Containment { target: sphere }),
    )
    .unwrap_or_else(fail);
    let plane = Plane::from_normal_distance(&Vector3::new(0.1, 0.2, 1.0), 0.4).unwrap();
    for source in [MotorSource::Arm1, MotorSource::Absolute] {
        let on_plane = PrimitiveReach::<cdts_cga::Motor<f64>, Point<f64>>::point(source, &plane).unwrap();
        task(&mut snap, &format!("{} on a plane", source.name()), &on_plane, &state, &id(&on_plane))
            .unwrap_or_else(fail);
    }
    let line = |d: Vector3<f64>| Line::from_point_direction(&Vector3::zeros(), &d).unwrap();
    let lines = ConformalLineAlignment { line1: line(Vector3::x()), line2: line(Vector3::new(0.0, 1.0, 0.3)) };
    task(&mut snap, "collinear lines", &lines, &state, &id(&lines)).unwrap_or_else(fail);
    let axis = ConformalAbsoluteAxis { line: line(Vector3::z()) };
    task(&mut snap, "absolute axis", &axis, &state, &id(&axis)).unwrap_or_else(fail);
    snap
}

/// The end effectors' conformal points by `sandwich` (`M e0 M̃`, CGA's own) and the cooperative
/// point pair's points and their Jacobians (eq. 13) from native CGA, against the points of the
/// positions and velocities that canonical DQ computes (`X = e0 + x + ½|x|² e∞`, with `∂X =
/// (X(x + ∂x) - X(x - ∂x)) / 2`, exact for a quadratic): the one check across algebras of the
/// point sandwich, which no other algebra has.
fn point_disagreement(q: &[f64], b1: &Pose, b2: &Pose, sandwich: impl Fn(&Point<f64>, &Cga) -> Point<f64>) -> f64 {
    use cdts_core::kinematics::twist_jacobian_into;
    let model = panda("panda_hand_tcp").unwrap();
    let (cga, dq) = (
        arms::<Cga, Native>(&model, b1, b2, LogConvention::Decoupled),
        arms::<Dq, Canonical>(&model, b1, b2, LogConvention::Decoupled),
    );
    let (mut s, mut reference) = (cga.state(), dq.state());
    cga.evaluate(q, &mut s).unwrap();
    dq.evaluate(q, &mut reference).unwrap();
    let mut pair = PointPairState::new(7, 7);
    pair.evaluate(&s);
    let amax = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    let mut worst = 0.0_f64;
    let mut twist = nalgebra::Matrix6xX::zeros(7);
    let arms = [
        (&s.arm1.ee, &reference.arm1, &pair.x1, &pair.x1_jacobian),
        (&s.arm2.ee, &reference.arm2, &pair.x2, &pair.x2_jacobian),
    ];
    for (m, dq_arm, x, jacobian) in arms {
        let t = dq_arm.ee.translation();
        let expected = Point::new(&t);
        worst = worst.max(amax(&sandwich(&Point::origin(), m).c, &expected.c)).max(amax(&x.c, &expected.c));
        twist_jacobian_into(&dq_arm.ee, &dq_arm.jacobian, TwistFrame::LocalWorldAligned, &mut twist);
        for k in 0..7 {
            let v = twist.fixed_view::<3, 1>(0, k).into_owned();
            let rate: Vec<f64> =
                (0..5).map(|i| 0.5 * (Point::new(&(t + v)).c[i] - Point::new(&(t - v)).c[i])).collect();
            worst = worst.max(amax(jacobian.column(k).as_slice(), &rate));
        }
    }
    worst
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn native_cga_native_dq_and_canonical_agree((q, b1, b2) in draw()) {
        let at = format!("at q = {q:?}, bases at {:?} and {:?}", b1.translation.as_slice(), b2.translation.as_slice());
        for c in LogConvention::ALL {
            let reference = snapshot::<Dq, Canonical>(&q, &b1, &b2, c);
            for (name, snap) in [
                ("native CGA", snapshot::<Cga, Native>(&q, &b1, &b2, c)),
                ("native DQ", snapshot::<Dq, Native>(&q, &b1, &b2, c)),
                ("native PGA", snapshot::<Pga, Native>(&q, &b1, &b2, c)),
                ("canonical CGA", snapshot::<Cga, Canonical>(&q, &b1, &b2, c)),
                ("canonical PGA", snapshot::<Pga, Canonical>(&q, &b1, &b2, c)),
            ] {
                let (err, what) = snap.difference(&reference);
                prop_assert!(err < TOLERANCE, "{name} against canonical DQ, {c:?}: {what} differs by {err:e} {at}");
            }
            let err = point_disagreement(&q, &b1, &b2, |x, m| x.transform(m));
            prop_assert!(err < TOLERANCE, "CGA's points against canonical DQ's positions differ by {err:e} {at}");
            let (err, what) = conformal_snapshot::<Native>(&q, &b1, &b2, c)
                .difference(&conformal_snapshot::<Canonical>(&q, &b1, &b2, c));
            prop_assert!(err < TOLERANCE, "native against canonical CGA, {c:?}: {what} differs by {err:e} {at}");
        }
    }
}

#[test]
fn the_computations_are_independent() {
    // Agreeing to rounding is not being one computation: the backends differ in bits.
    let q = [0.1, -0.4, 0.3, -2.0, 0.2, 1.8, 0.7, -0.2, -0.5, 0.1, -1.9, -0.1, 1.6, 0.9];
    let (b1, b2) =
        (Pose::from_xyz_rpy([0.0, 0.3, 0.0], [0.1, 0.0, 0.2]), Pose::from_xyz_rpy([0.0, -0.3, 0.1], [0.0, 0.3, -0.1]));
    for c in LogConvention::ALL {
        let canonical = snapshot::<Dq, Canonical>(&q, &b1, &b2, c);
        let (cga, dq) = (snapshot::<Cga, Native>(&q, &b1, &b2, c), snapshot::<Dq, Native>(&q, &b1, &b2, c));
        assert!(cga.differing_bits(&canonical) > 0 && dq.differing_bits(&canonical) > 0 && cga.differing_bits(&dq) > 0);
        let (native, canonical) =
            (conformal_snapshot::<Native>(&q, &b1, &b2, c), conformal_snapshot::<Canonical>(&q, &b1, &b2, c));
        assert!(native.differing_bits(&canonical) > 0);
    }
}

/// CGA motors with one deliberate defect, by `K`: 0 flips the chart's sign of `e1∞`; 1 has an
/// exp that ignores the convention (always decoupled); 2 a product off by 0.1 % in `e2∞`; 3 a
/// reverse that keeps `e1∞`'s sign; 4 an exp Jacobian off by 0.1 % in one column; 5 a log off by
/// 0.1 % in its translation; 6 a log Jacobian off in one row; 7 a translation rate scaled by
/// 2.001; 8 a translation off by 0.1 %; 9 a twist reading off by 0.1 % in `v`; 10 a blade table
/// with one sign flipped (`e12 e1∞`), which the sparse placements and joints read.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Mutant<const K: u8>(Cga);

const fn flipped_chart() -> Chart<8> {
    let mut chart = Cga::CHART;
    chart.factor[5] = -chart.factor[5];
    chart
}

const fn flipped_table() -> cdts_algebra::sparse::BladeProducts {
    let mut table = Cga::PRODUCTS;
    table[1][4].1 = -table[1][4].1;
    table
}

/// `x` with coefficient `i` scaled by `f` when `K == k`.
fn off<const N: usize>(mut x: nalgebra::SVector<f64, N>, i: usize, on: bool) -> nalgebra::SVector<f64, N> {
    if on {
        x[i] *= 1.001;
    }
    x
}

impl<const K: u8> RigidMotion for Mutant<K> {
    type Scalar = f64;
    type Coefficients = cdts_algebra::Coefficients<f64>;
    const NAME: &'static str = "mutant";
    const BASIS: &'static [&'static str] = Cga::BASIS;
    const GENERATOR_BASIS: [&'static str; 6] = Cga::GENERATOR_BASIS;
    const GENERATOR_CHART: Chart<6> = Cga::GENERATOR_CHART;
    fn from_coefficients(c: &Coefficients<f64>) -> Self {
        Mutant(Cga::from_coefficients(c))
    }
    fn coefficients(&self) -> Coefficients<f64> {
        self.0.coefficients()
    }
    fn compose(&self, rhs: &Self) -> Self {
        Mutant(Cga::from_coefficients(&off(self.0.compose(&rhs.0).coefficients(), 5, K == 2)))
    }
    fn reverse(&self) -> Self {
        let mut r = self.0.reverse();
        if K == 3 {
            r.c[4] = -r.c[4];
        }
        Mutant(r)
    }
    fn exp(g: &Generator<f64>, c: LogConvention) -> Self {
        Mutant(Cga::exp(g, if K == 1 { LogConvention::Decoupled } else { c }))
    }
    fn exp_with_jacobian(g: &Generator<f64>, c: LogConvention) -> (Self, ExpJacobian<f64>) {
        let (m, mut j) = Cga::exp_with_jacobian(g, if K == 1 { LogConvention::Decoupled } else { c });
        if K == 4 {
            j.column_mut(3).scale_mut(1.001);
        }
        (Mutant(m), j)
    }
    fn log(&self, c: LogConvention) -> Result<Generator<f64>, cdts_algebra::AlgebraError> {
        Ok(off(self.0.log(c)?, 3, K == 5))
    }
    fn log_with_jacobian_unchecked(&self, c: LogConvention) -> LogWithJacobian<f64> {
        let (g, mut j) = self.0.log_with_jacobian_unchecked(c);
        if K == 6 {
            j.row_mut(0).scale_mut(1.001);
        }
        (off(g, 3, K == 5), j)
    }
    fn translation(&self) -> Vector3<f64> {
        off(self.0.translation(), 0, K == 8)
    }
    fn translation_rate(&self, rate: &Self) -> Vector3<f64> {
        self.0.translation_rate(&rate.0) * if K == 7 { 2.001 } else { 1.0 }
    }
    fn hemisphere(&self) -> f64 {
        self.0.hemisphere()
    }
    cdts_algebra::blade_motion!(f64);
}

impl<const K: u8> MotorAlgebra for Mutant<K> {
    const CHART: Chart<8> = if K == 0 { flipped_chart() } else { Cga::CHART };
    const PRODUCTS: cdts_algebra::sparse::BladeProducts = if K == 10 { flipped_table() } else { Cga::PRODUCTS };
    fn twist_of(line: &Self) -> nalgebra::SVector<f64, 6> {
        off(Cga::twist_of(&line.0), 0, K == 9)
    }
}

/// The suite's comparison for a mutant at a fixed sample (infinite if the mutant's CDTS refuses
/// the configuration, which fails the suite as surely).
fn mutant_difference<const K: u8>(c: LogConvention) -> f64 {
    let q = [0.1, -0.4, 0.3, -2.0, 0.2, 1.8, 0.7, -0.2, -0.5, 0.1, -1.9, -0.1, 1.6, 0.9];
    let (b1, b2) =
        (Pose::from_xyz_rpy([0.0, 0.3, 0.0], [0.1, 0.0, 0.2]), Pose::from_xyz_rpy([0.0, -0.3, 0.1], [0.0, 0.3, -0.1]));
    let reference = snapshot::<Dq, Canonical>(&q, &b1, &b2, c);
    try_snapshot::<Mutant<K>, Native>(&q, &b1, &b2, c).map_or(f64::INFINITY, |s| s.difference(&reference).0)
}

#[test]
fn the_suite_fails_for_a_wrong_chart_sign() {
    for c in LogConvention::ALL {
        let err = mutant_difference::<0>(c);
        assert!(err > 1e-3, "{c:?}: a flipped chart sign went unnoticed ({err:e})");
    }
}

#[test]
fn the_suite_fails_for_an_exp_that_ignores_the_screw_convention() {
    assert!(mutant_difference::<1>(LogConvention::Decoupled) < TOLERANCE, "the mutant is right where it should be");
    let err = mutant_difference::<1>(LogConvention::Screw);
    assert!(err > 1e-3, "a wrong screw exp went unnoticed ({err:e})");
}

/// A mutation's name and the suite's difference for it under a convention.
type MutantCheck = (&'static str, fn(LogConvention) -> f64);

#[test]
fn the_suite_fails_for_each_wrong_own_operation() {
    // Nothing but the generic formulas is shared between the algebras, so each own operation
    // broken by 0.1 % (or the 2.001 translation rate) shows in the comparison with canonical DQ.
    let mutants: [MutantCheck; 9] = [
        ("compose", mutant_difference::<2>),
        ("reverse", mutant_difference::<3>),
        ("exp Jacobian", mutant_difference::<4>),
        ("log", mutant_difference::<5>),
        ("log Jacobian", mutant_difference::<6>),
        ("translation rate x 2.001", mutant_difference::<7>),
        ("translation", mutant_difference::<8>),
        ("twist of a line", mutant_difference::<9>),
        ("blade table (placements, joints)", mutant_difference::<10>),
    ];
    for (name, difference) in mutants {
        for c in LogConvention::ALL {
            let err = difference(c);
            assert!(err > 1e-6, "{c:?}: a wrong {name} went unnoticed ({err:e})");
        }
    }
}

#[test]
fn the_suite_fails_for_a_wrong_point_sandwich() {
    let q = [0.1, -0.4, 0.3, -2.0, 0.2, 1.8, 0.7, -0.2, -0.5, 0.1, -1.9, -0.1, 1.6, 0.9];
    let (b1, b2) =
        (Pose::from_xyz_rpy([0.0, 0.3, 0.0], [0.1, 0.0, 0.2]), Pose::from_xyz_rpy([0.0, -0.3, 0.1], [0.0, 0.3, -0.1]));
    assert!(point_disagreement(&q, &b1, &b2, |x, m| x.transform(m)) < TOLERANCE, "the right sandwich agrees");
    // M e0 M̃ off by 0.1 % in e1, or the sandwich taken with the motor unreversed on the right.
    let scaled = |x: &Point<f64>, m: &Cga| {
        let mut y = x.transform(m);
        y.c[1] *= 1.001;
        y
    };
    let unreversed = |x: &Point<f64>, m: &Cga| x.between(m, &m.reverse());
    for (name, err) in [
        ("scaled", point_disagreement(&q, &b1, &b2, scaled)),
        ("unreversed", point_disagreement(&q, &b1, &b2, unreversed)),
    ] {
        assert!(err > 1e-6, "a {name} point sandwich went unnoticed ({err:e})");
    }
}

#[test]
fn conformal_states_hold_the_backend_of_their_kinematics() {
    let model = panda("panda_hand_tcp").unwrap();
    let arms = arms::<Cga, Native>(&model, &Pose::identity(), &Pose::identity(), LogConvention::Decoupled);
    assert_eq!(arms.state().backend(), Backend::Native);
}
