//! Operation counts measured by running the code with the instrumented scalar
//! (`cdts_algebra::counted::Counted`): the motor product of each algebra agrees with what its
//! generated kernel says it costs, and the counts of each algebra's own exp and log are reported.

use cdts_algebra::counted::{count, Counted, Ops};
use cdts_algebra::{Generator, LogConvention, MotorAlgebra, RigidMotion};

type Cga = cdts_cga::Motor<Counted>;
type Dq = cdts_dq::DualQuaternion<Counted>;
type Pga = cdts_pga::Motor<Counted>;

fn generator() -> Generator<Counted> {
    Generator::from([0.3, -0.2, 0.5, 1.0, -2.0, 0.5].map(Counted))
}

fn product_ops<A: MotorAlgebra<Scalar = Counted>>() -> Ops {
    let a = A::exp(&generator(), LogConvention::Decoupled);
    let b = A::exp(&(generator() * Counted(0.5)), LogConvention::Screw);
    count(|| a.compose(&b)).1
}

#[test]
fn the_counted_product_costs_what_the_generated_kernel_says() {
    // Each generated term is one multiplication; the sums over terms are the additions.
    assert_eq!(product_ops::<Cga>().mul, cdts_cga::MOTOR_GP_MOTOR_TERMS as u64);
    assert_eq!(product_ops::<Pga>().mul, cdts_pga::MOTOR_GP_MOTOR_TERMS as u64);
    // The Hamilton product of dual quaternions: three quaternion products of 16.
    assert_eq!(product_ops::<Dq>().mul, 48);
    // The three products cost the same: 48 multiplications and 40 additions.
    for ops in [product_ops::<Cga>(), product_ops::<Dq>(), product_ops::<Pga>()] {
        assert_eq!((ops.mul, ops.add, ops.div, ops.sqrt, ops.trig), (48, 40, 0, 0, 0));
    }
}

#[test]
fn a_joint_exp_costs_cga_fewer_multiplications_than_dq() {
    // A revolute joint's motion exp(q G) as the native FK computes it: one generator coordinate set.
    let joint = |a: f64| Generator::from([0.0, 0.0, a, 0.0, 0.0, 0.0].map(Counted));
    let cga = count(|| Cga::exp(&joint(0.35), LogConvention::Decoupled)).1;
    let dq = count(|| Dq::exp(&joint(0.35), LogConvention::Decoupled)).1;
    assert!(cga.mul < dq.mul, "cga {cga:?}, dq {dq:?}");
}

#[test]
fn the_decoupled_logs_read_only_the_translation_part() {
    // CGA's and PGA's decoupled log Jacobians take the translation part of M R̃ from a generated
    // kernel that computes nothing else: under 300 multiplications (the full products took 700).
    let (d, g) = (LogConvention::Decoupled, generator());
    let (cga, pga) = (Cga::exp(&g, d), Pga::exp(&g, d));
    for ops in [count(|| cga.log_with_jacobian_unchecked(d)).1, count(|| pga.log_with_jacobian_unchecked(d)).1] {
        assert!(ops.mul < 300, "{ops:?}");
    }
}

#[test]
fn counted_results_are_the_f64_results_bit_for_bit() {
    let g = Generator::from([0.3, -0.2, 0.5, 1.0, -2.0, 0.5]);
    for c in LogConvention::ALL {
        let exact = cdts_cga::Motor::<f64>::exp(&g, c).log(c).unwrap();
        let counted = Cga::exp(&generator(), c).log(c).unwrap();
        assert!(exact.iter().zip(counted.iter()).all(|(a, b)| a.to_bits() == b.0.to_bits()));
    }
}

#[test]
fn exp_and_log_counts_per_algebra() {
    // Printed for the record (`cargo test --test operation_counts -- --nocapture`); the assertion is
    // that every count is measured and non-zero where the formula has the operation.
    for c in LogConvention::ALL {
        let report = |name: &str, exp: Ops, log: Ops| {
            println!("{name} {c:?}: exp {exp:?}; log with Jacobian {log:?}");
            assert!(exp.mul > 0 && log.mul > 0 && exp.trig > 0 && log.trig > 0);
        };
        let g = generator();
        let (m, e) = count(|| Cga::exp_with_jacobian(&g, c));
        report("cga", e, count(|| m.0.log_with_jacobian_unchecked(c)).1);
        let (m, e) = count(|| Dq::exp_with_jacobian(&g, c));
        report("dq", e, count(|| m.0.log_with_jacobian_unchecked(c)).1);
        let (m, e) = count(|| Pga::exp_with_jacobian(&g, c));
        report("pga", e, count(|| m.0.log_with_jacobian_unchecked(c)).1);
    }
}

/// Multiplications of one kinematics pass of the built-in Panda in the algebra `A`.
fn pass_ops<A: MotorAlgebra<Scalar = Counted>, B: cdts_core::kinematics::KinematicsBackend>(jacobian: bool) -> Ops {
    use cdts_core::robot::{panda, Pose};
    let chain = cdts_core::kinematics::Chain::<A, B>::new(panda("panda_hand_tcp").unwrap(), &Pose::identity());
    let q = cdts_core::workcell::PANDA_READY.map(Counted);
    let mut state = chain.state();
    count(|| if jacobian { chain.evaluate(&q, &mut state).unwrap() } else { chain.forward(&q).map(|_| ()).unwrap() }).1
}

#[test]
fn the_native_pass_runs_only_the_terms_of_its_blades() {
    use cdts_algebra::{Canonical, Native};
    // Every Panda placement and joint is a one-blade factor in each algebra's own basis, and the
    // frame is carried as translator times rotor, so the sparse products of the three algebras
    // (their own tables, the same shape) cost the same, and no more than the canonical pass: 208
    // multiplications against 220, since a unit rotor's sandwich takes its squares as
    // `1 - 2 Σ_anti r_i²` (a full motor per frame took 297, a dense product per placement and
    // joint 1029-1225). With the Jacobian, 565 against 545: a column is a line times the motor.
    let fk = [pass_ops::<Cga, Native>(false), pass_ops::<Dq, Native>(false), pass_ops::<Pga, Native>(false)];
    let canonical = pass_ops::<Cga, Canonical>(false);
    println!("native FK {fk:?}; canonical {canonical:?}");
    assert!(fk.iter().all(|ops| ops.mul == fk[0].mul), "{fk:?}");
    assert!(fk[0].mul <= canonical.mul, "native {:?}, canonical {canonical:?}", fk[0]);
    let jacobian = [pass_ops::<Cga, Native>(true), pass_ops::<Dq, Native>(true), pass_ops::<Pga, Native>(true)];
    let canonical = pass_ops::<Cga, Canonical>(true);
    println!("native FK + Jacobian {jacobian:?}; canonical {canonical:?}");
    assert!(jacobian.iter().all(|ops| ops.mul == jacobian[0].mul), "{jacobian:?}");
    assert!(jacobian[0].mul as f64 <= 1.05 * canonical.mul as f64, "native {:?}, canonical {canonical:?}", jacobian[0]);
}
