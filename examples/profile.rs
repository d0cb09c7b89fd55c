//! A fixed workload per kernel for instruction counting (valgrind's callgrind counts
//! repeatably on a noisy machine): `valgrind --tool=callgrind target/release/examples/profile
//! <kernel> <algebra> <iterations> [native|canonical]` (kernel `fk`, `jacobian`, `jacobian_with_rates`,
//! `geometric_jacobian_with_rates` (J and the geometric J̇ in LOCAL_WORLD_ALIGNED), `cdts`,
//! `cdts_with_rates` or `cdts_with_rates_dual`, the same over dual numbers), or `x mpc
//! <iterations>`, `x pointpair <iterations>`, `x closed_chain <iterations>` (DQ); instructions
//! per call = (total - setup) / iterations.

use cdts_algebra::{Backend, LogConvention, MotorAlgebra};
use cdts_cga::Motor;
use cdts_conformal::point_pair::PointPairState;
use cdts_core::kinematics::{twist_jacobian_derivative_into, twist_jacobian_into, Rates, TwistFrame};
use cdts_core::space::CdtsBackend;
use cdts_core::workcell::{ready_configuration, two_pandas, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use std::hint::black_box;

fn run<A: MotorAlgebra<Scalar = f64> + Rates, B: CdtsBackend>(kernel: &str, iterations: usize) -> Result<(), String> {
    let arms =
        two_pandas::<A>(DEFAULT_EE_FRAME, LogConvention::Decoupled).map_err(|e| e.to_string())?.with_backend::<B>();
    let mut s = arms.state();
    let (rates, mut r) = (arms.rates(), arms.rates().state());
    let (chain_rates, mut chain_state) = (arms.arm1.rates(), arms.arm1.rates().state());
    let (mut twist, mut twist_dot) = (nalgebra::Matrix6xX::zeros(7), nalgebra::Matrix6xX::zeros(7));
    let dq: [f64; 14] = std::array::from_fn(|k| 0.3 * (k as f64 * 0.7).cos());
    let mut q = ready_configuration();
    for k in 0..iterations {
        q[k % 14] += 1e-3;
        match kernel {
            "fk" => drop(black_box(arms.arm1.forward(black_box(&q[..7])))),
            "jacobian" => drop(black_box(arms.arm1.evaluate(black_box(&q[..7]), &mut s.arm1))),
            "jacobian_with_rates" => {
                drop(black_box(chain_rates.evaluate(black_box(&q[..7]), &dq[..7], &mut chain_state)))
            }
            "geometric_jacobian_with_rates" => {
                let _ = arms.arm1.evaluate(black_box(&q[..7]), &mut s.arm1);
                let (ee, j) = (&s.arm1.ee, &s.arm1.jacobian);
                let lwa = TwistFrame::LocalWorldAligned;
                twist_jacobian_into(ee, j, lwa, &mut twist);
                let _ = twist_jacobian_derivative_into(ee, j, &dq[..7], lwa, &mut twist_dot);
                black_box((&twist, &twist_dot));
            }
            "cdts" => drop(black_box(arms.evaluate(black_box(&q), &mut s))),
            "cdts_with_rates" => drop(black_box(rates.evaluate(black_box(&q), &dq, &mut r))),
            "cdts_with_rates_dual" => drop(black_box(rates.evaluate_dual(black_box(&q), &dq, &mut r))),
            other => return Err(format!("unknown kernel {other}")),
        }
    }
    Ok(())
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let kernel = args.get(1).map_or("cdts", |s| s.as_str());
    let algebra = args.get(2).map_or("cga", |s| s.as_str());
    let iterations = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1000);
    let backend: Backend = args.get(4).map_or(Ok(Backend::Canonical), |s| s.parse())?;
    cdts_api::with_backend!(backend, B => match algebra {
        "cga" => run::<Motor<f64>, B>(kernel, iterations),
        "dq" => run::<DualQuaternion<f64>, B>(kernel, iterations),
        "pga" => run::<cdts_pga::Motor<f64>, B>(kernel, iterations),
        "mpc" => {
            // One warm-started MPC step of balance-plate's hold phase (the `mpc_step` kernel).
            let (arms, phases) = cdts::experiments::balance::cga_phases::<B>(&ready_configuration())?;
            let mut fixture = cdts::bench::MpcFixture::new(&arms, &phases.hold, phases.rows(14));
            for _ in 0..iterations {
                black_box(fixture.step());
            }
            Ok(())
        }
        "closed_chain" => {
            // Closed-chain forward dynamics of two Pandas and the plate (the
            // `closed_chain_forward_dynamics` kernel).
            let (cc, q, v, tau, plate) = cdts::bench::closed_chain_fixture::<DualQuaternion<f64>, B>()?;
            let mut s = cc.state();
            for _ in 0..iterations {
                drop(black_box(cc.forward(black_box(&q), &v, &tau, &plate, &mut s)));
            }
            Ok(())
        }
        "pointpair" => {
            let arms = two_pandas::<Motor<f64>>(DEFAULT_EE_FRAME, LogConvention::Decoupled)
                .map_err(|e| e.to_string())?
                .with_backend::<B>();
            let mut s = arms.state();
            let mut pair = PointPairState::new(7, 7);
            let q = ready_configuration();
            for _ in 0..iterations {
                let _ = arms.evaluate(black_box(&q), &mut s);
                pair.evaluate(&s);
            }
            Ok(())
        }
        other => Err(format!("unknown algebra {other}")),
    })
}
