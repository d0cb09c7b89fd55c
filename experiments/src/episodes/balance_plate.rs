//! The `balance-plate` episode: one run under given pushes, the experiment's own loop
//! ([`crate::balance`]: the welded plant at 1 kHz, the MPC at 100 Hz), summarised by its outcome
//! against the experiment's bounds.

use crate::balance::{
    cga_phases, dq_phases, motor_phases, run, PlantKind, Push, TimeSeries, HEIGHT_LOSS_M, HEIGHT_RECOVERED_M, LIFT,
    LIFT_END, TILT_BOUND_DEG, TILT_RECOVERED_DEG, WELD_DRIFT_DEG, WELD_DRIFT_M,
};
use crate::error::ExperimentError;
use cdts_algebra::{Backend, Canonical, Native};
use cdts_conformal::ConformalBackend;
use cdts_core::workcell::ready_configuration;
use serde::Serialize;

/// The longest a successful episode takes to recover after its last push (s).
pub const RECOVERY_BOUND_S: f64 = 1.0;

/// The outcome of one `balance-plate` episode. An episode whose simulation fails (a push so hard
/// that the torques leave double precision) is an outcome too: `failure` says why, `success` is
/// false, and the measures it could not take are `None`.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct BalanceOutcome {
    /// Why the simulation stopped early, if it did.
    pub failure: Option<String>,
    /// The largest plate tilt after the lift (deg).
    pub max_tilt_deg: Option<f64>,
    /// The largest distance of a hand from its grasp, whole run (m): the closure's drift.
    pub max_grasp_drift_m: Option<f64>,
    /// The largest angle of a hand from its grasp, whole run (deg).
    pub max_grasp_turn_deg: Option<f64>,
    /// The most the plate fell below its lifted height after the lift (m).
    pub max_height_loss_m: Option<f64>,
    /// Time from the last push's end until the plate is back, for good, within
    /// [`TILT_RECOVERED_DEG`] and [`HEIGHT_RECOVERED_M`] (s); `None`: not back by the end.
    pub recovery_s: Option<f64>,
    /// Every bound held: tilt, drift, height loss, recovery, no failed MPC step.
    pub success: bool,
    /// MPC steps whose solve failed.
    pub failed_steps: usize,
    /// Median MPC step time (µs): a timing field, not reproducible.
    pub step_us_median: Option<f64>,
    /// Largest MPC step time (µs): a timing field.
    pub step_us_max: Option<f64>,
}

/// One episode: `algebra` (`"cga"`, `"dq"` or `"pga"`) on `backend`, the rigid-body plant, under
/// `pushes`.
pub fn balance_plate(algebra: &str, backend: Backend, pushes: &[Push]) -> Result<BalanceOutcome, ExperimentError> {
    if !["cga", "dq", "pga"].contains(&algebra) {
        return Err(ExperimentError::Failed(format!(
            "unknown algebra {algebra:?}: expected \"cga\", \"dq\" or \"pga\""
        )));
    }
    let series = match backend {
        Backend::Native => series_on::<Native>(algebra, pushes),
        Backend::Canonical => series_on::<Canonical>(algebra, pushes),
    };
    Ok(match series {
        Ok(series) => outcome(&series, pushes),
        Err(e) => BalanceOutcome { failure: Some(e.to_string()), ..BalanceOutcome::default() },
    })
}

fn series_on<B: ConformalBackend>(algebra: &str, pushes: &[Push]) -> Result<TimeSeries, ExperimentError> {
    let q0 = ready_configuration();
    let plant = (PlantKind::RigidBody, pushes);
    match algebra {
        "cga" => cga_phases::<B>(&q0).and_then(|(arms, phases)| run(&arms, &phases, &q0, plant)),
        "dq" => dq_phases::<B>(&q0).and_then(|(arms, phases)| run(&arms, &phases, &q0, plant)),
        "pga" => {
            motor_phases::<cdts_pga::Motor<f64>, B>(&q0).and_then(|(arms, phases)| run(&arms, &phases, &q0, plant))
        }
        other => {
            Err(ExperimentError::Failed(format!("unknown algebra {other:?}: expected \"cga\", \"dq\" or \"pga\"")))
        }
    }
}

/// The largest of `values` (NaN if one is NaN: a NaN must fail).
fn largest<'a>(values: impl Iterator<Item = &'a f64>) -> f64 {
    values.fold(0.0_f64, |m, v| if m.is_nan() || v.is_nan() { f64::NAN } else { m.max(*v) })
}

/// The outcome of `s` under `pushes`, against the experiment's bounds.
pub fn outcome(s: &TimeSeries, pushes: &[Push]) -> BalanceOutcome {
    let after_lift = |i: &usize| s.time[*i] >= LIFT_END;
    let indices = || (0..s.time.len()).filter(after_lift);
    let max_tilt_deg = largest(indices().map(|i| &s.tilt_deg[i]));
    let loss: Vec<f64> = s.height_m.iter().map(|h| LIFT - h).collect();
    let max_height_loss_m = largest(indices().map(|i| &loss[i]));
    let last_push_end = pushes.iter().map(|p| p.time + p.duration).fold(LIFT_END, f64::max);
    let off = |i: usize| !(s.tilt_deg[i] <= TILT_RECOVERED_DEG && (s.height_m[i] - LIFT).abs() <= HEIGHT_RECOVERED_M);
    // The last step still off, after the last push: recovered one step later.
    let last_off = (0..s.time.len()).rev().find(|&i| s.time[i] >= last_push_end && off(i));
    let recovery_s = match last_off {
        None => Some(0.0),
        Some(i) if i + 1 < s.time.len() => Some(s.time[i + 1] - last_push_end),
        Some(_) => None,
    };
    let failed_steps = s.status.iter().filter(|st| st.starts_with("failed") || st.as_str() == "singular").count();
    let (max_grasp_drift_m, max_grasp_turn_deg) = (largest(s.weld_position_m.iter()), largest(s.weld_angle_deg.iter()));
    let success = max_tilt_deg <= TILT_BOUND_DEG
        && max_grasp_drift_m <= WELD_DRIFT_M
        && max_grasp_turn_deg <= WELD_DRIFT_DEG
        && max_height_loss_m <= HEIGHT_LOSS_M
        && recovery_s.is_some_and(|r| r <= RECOVERY_BOUND_S)
        && failed_steps == 0;
    let mut times = s.solve_time_us.clone();
    times.sort_by(f64::total_cmp);
    BalanceOutcome {
        failure: None,
        max_tilt_deg: Some(max_tilt_deg),
        max_grasp_drift_m: Some(max_grasp_drift_m),
        max_grasp_turn_deg: Some(max_grasp_turn_deg),
        max_height_loss_m: Some(max_height_loss_m),
        recovery_s,
        success,
        failed_steps,
        step_us_median: times.get(times.len() / 2).copied(),
        step_us_max: times.last().copied(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::balance::{pushes, PushedBody};

    fn without_times(o: &BalanceOutcome) -> BalanceOutcome {
        BalanceOutcome { step_us_median: None, step_us_max: None, ..o.clone() }
    }

    #[test]
    fn the_experiments_pushes_are_a_successful_episode_and_repeat_bit_for_bit() {
        let a = balance_plate("dq", Backend::Native, &pushes()).unwrap();
        assert!(a.success && a.failure.is_none(), "{a:?}");
        assert!(a.max_tilt_deg.is_some_and(|t| t > 0.05 && t <= TILT_BOUND_DEG), "{a:?}");
        assert!(a.recovery_s.is_some_and(|r| r <= 1.0) && a.step_us_median.is_some_and(|t| t > 0.0), "{a:?}");
        let b = balance_plate("dq", Backend::Native, &pushes()).unwrap();
        assert_eq!(without_times(&a), without_times(&b));
    }

    #[test]
    fn a_shove_too_hard_is_a_failure_and_bad_names_are_refused() {
        // 200 N sideways on the plate for 0.1 s: the plate tilts past its 3 deg (3.9 deg, measured).
        let shove = [Push::force(2.0, PushedBody::Plate, [0.0, 200.0, 0.0])];
        let o = balance_plate("cga", Backend::Canonical, &shove).unwrap();
        assert!(!o.success && o.max_tilt_deg.is_some_and(|t| t > TILT_BOUND_DEG), "{o:?}");
        // 300 N sideways: the torques leave double precision; the episode is a failure that says so.
        let crushed = balance_plate("pga", Backend::Native, &[Push::force(2.0, PushedBody::Plate, [0.0, 300.0, 0.0])]);
        let o = crushed.unwrap();
        assert!(!o.success && o.failure.as_deref().is_some_and(|f| f.contains("not finite")), "{o:?}");
        let e = balance_plate("quaternion", Backend::Native, &pushes()).unwrap_err();
        assert!(e.to_string().contains("unknown algebra"), "{e}");
    }
}
