//! The hot paths allocate nothing on a reused workspace: counted by a global allocator.

use cdts_algebra::MotorBackend;
use cdts_algebra::{LogConvention, MotorAlgebra};
use cdts_api::each_backend;
use cdts_cga::Motor;
use cdts_conformal::ConformalBackend;
use cdts_core::kinematics::{twist_jacobian_into, TwistFrame};
use cdts_core::space::CdtsBackend;
use cdts_core::workcell::{ready_configuration, two_pandas, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use nalgebra::Matrix6xX;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    // Per thread: the test harness allocates on other threads meanwhile.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_during(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    f();
    ALLOCATIONS.with(Cell::get) - before
}

fn no_allocation<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>() {
    let backend = B::NAME;
    for convention in LogConvention::ALL {
        let arms = two_pandas::<A>(DEFAULT_EE_FRAME, convention).unwrap().with_backend::<B>();
        let mut s = arms.state();
        let mut twist = Matrix6xX::zeros(14);
        let mut arm_twist = Matrix6xX::zeros(7);
        let mut q = ready_configuration();
        let n = allocations_during(|| {
            for k in 0..100 {
                q[k % 14] += 0.01;
                arms.evaluate(&q, &mut s).unwrap();
                arms.arm1.forward(&q[..7]).unwrap();
                s.relative_twist_jacobian_into(TwistFrame::World, &mut twist);
                s.absolute_twist_jacobian_into(TwistFrame::LocalWorldAligned, &mut twist);
                twist_jacobian_into(&s.arm1.ee, &s.arm1.jacobian, TwistFrame::Local, &mut arm_twist);
            }
        });
        assert_eq!(n, 0, "{} {backend} {convention:?}: {n} allocations", A::NAME);
    }
}

#[test]
fn cdts_evaluation_allocates_nothing() {
    each_backend!(B => {
        no_allocation::<Motor<f64>, B>();
        no_allocation::<DualQuaternion<f64>, B>();
        no_allocation::<cdts_pga::Motor<f64>, B>();
    });
}

#[test]
fn the_counter_sees_allocations() {
    let n = allocations_during(|| {
        std::hint::black_box(vec![1.0_f64; 3]);
    });
    assert_eq!(n, 1);
}

/// A solve allocates its buffers once: the count does not grow with the number of iterations.
#[test]
fn solver_iterations_allocate_nothing() {
    use cdts_conformal::tasks::CooperativePointReach;
    use cdts_conformal::ConformalDualArm;
    use cdts_core::tasks::problem::TaskProblem;
    use cdts_core::tasks::TaskStack;
    use cdts_solvers::{least_squares, solve_sqp, Options, SqpOptions};
    let arms = ConformalDualArm(two_pandas::<Motor<f64>>(DEFAULT_EE_FRAME, LogConvention::Decoupled).unwrap());
    let stack = TaskStack::new().with(CooperativePointReach::new(&nalgebra::Vector3::new(0.45, 0.32, 0.32)), 1.0);
    let q0 = ready_configuration();
    let count = |iterations: usize| {
        let options = Options { max_iterations: iterations, residual_tolerance: 0.0, ..Options::default() };
        let mut problem = TaskProblem::new(&arms, &stack);
        allocations_during(|| {
            let r = least_squares::solve(&mut problem, &q0, &options);
            assert_eq!(r.iterations, iterations);
        })
    };
    assert_eq!(count(1), count(4));
    let constraint = TaskStack::new().with(cdts_conformal::tasks::ConformalDistance { distance: 0.5 }, 1.0);
    let sqp_count = |iterations: usize| {
        let options = SqpOptions { max_iterations: iterations, constraint_tolerance: 0.0, ..SqpOptions::default() };
        let mut problem = TaskProblem::constrained(&arms, &stack, &constraint);
        allocations_during(|| {
            let r = solve_sqp(&mut problem, &q0, &options);
            assert_eq!(r.iterations, iterations, "{r:?}");
        })
    };
    assert_eq!(sqp_count(1), sqp_count(3));
}

#[test]
fn dynamics_allocate_nothing() {
    each_backend!(B => {
        let _backend = B::NAME;
        dynamics_allocate_nothing_with::<B>();
    });
}

fn dynamics_allocate_nothing_with<B: ConformalBackend>() {
    use cdts_core::dynamics::Dynamics;
    use cdts_core::robot::{panda, Pose};
    let dynamics = Dynamics::<Motor<f64>>::new(panda(DEFAULT_EE_FRAME).unwrap(), &Pose::identity()).with_backend::<B>();
    let mut s = dynamics.state();
    let mut m = nalgebra::DMatrix::zeros(7, 7);
    let (q, v, a) = ([0.1, -0.5, 0.2, -2.0, 0.3, 1.6, 0.4], [0.2; 7], [0.5; 7]);
    let (mut tau, mut ddq) = ([0.0; 7], [0.0; 7]);
    let n = allocations_during(|| {
        for _ in 0..10 {
            dynamics.rnea(&q, &v, &a, &mut s, &mut tau).unwrap();
            dynamics.gravity_torque(&q, &mut s, &mut tau).unwrap();
            dynamics.mass_matrix(&q, &mut s, &mut m).unwrap();
            dynamics.forward(&q, &v, &tau, &mut s, &mut ddq).unwrap();
            dynamics.external_torque(&s, &nalgebra::Vector3::new(1.0, 2.0, 3.0), &mut tau).unwrap();
        }
    });
    assert_eq!(n, 0);
}

/// A warm MPC step of the plate-balancing controller (dual arm, horizon 10, the task stack's
/// residuals and Jacobians, the iLQR passes) allocates nothing.
#[test]
fn mpc_steps_allocate_nothing() {
    each_backend!(B => {
        let backend = B::NAME;
        let (arms, phases) = cdts::experiments::balance::cga_phases::<B>(&ready_configuration()).unwrap();
        let mut fixture = cdts::bench::MpcFixture::new(&arms, &phases.hold, phases.rows(14));
        fixture.step();
        assert_eq!(allocations_during(|| drop(fixture.step())), 0, "{backend}");
    });
}
