//! `cdts tasks`: which task each algebra expresses, and whether the CGA, DQ and PGA formulations
//! have the same solutions — measured, on the built-in workcell, at random configurations.
//!
//! Gauss-Newton and Levenberg-Marquardt see a residual only through `|E|²`, `Jᵀ E` and `Jᵀ J`;
//! where those agree (up to a constant factor) the two formulations have the same solutions and
//! the same iterates.

use crate::rng::SplitMix;
use cdts_algebra::{LogConvention, RigidMotion};
use cdts_api::tasks::{expression, TaskBuilder, TaskKind, TaskSpec};
use cdts_cga::Motor;
use cdts_conformal::{ConformalDualArm, ConformalState};
use cdts_core::space::CdtsState;
use cdts_core::tasks::{Evaluator, F64Evaluator, MotorSource, Residual, TaskError};
use cdts_core::workcell::{two_pandas, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use nalgebra::{DMatrix, DVector, UnitQuaternion, Vector3};
use std::fmt::Write as _;

type Dq = DualQuaternion<f64>;
type Cga = Motor<f64>;
type Pga = cdts_pga::Motor<f64>;

/// `(|E|², Jᵀ E, Jᵀ J)` of a task at `q`.
pub type NormalEquations = (f64, DVector<f64>, DMatrix<f64>);

/// Evaluates a task's normal equations.
pub fn normal_equations<E: F64Evaluator>(
    arms: &E,
    task: &dyn Residual<E::State>,
    q: &[f64],
) -> Result<NormalEquations, TaskError> {
    let mut s = arms.new_state();
    arms.evaluate(q, &mut s)?;
    let mut v = DVector::zeros(task.dim());
    let mut j = DMatrix::zeros(task.dim(), q.len());
    task.evaluate(&s, v.as_mut_slice(), j.rows_mut(0, task.dim()))?;
    Ok((v.norm_squared(), j.transpose() * &v, j.transpose() * &j))
}

/// The largest relative deviation between two normal equations, the second scaled by `factor`
/// (the residual of the first is `factor` times that of the second).
pub fn deviation(a: &NormalEquations, b: &NormalEquations, factor: f64) -> f64 {
    let f2 = factor * factor;
    let rel = |x: f64, scale: f64| x / (1.0 + scale);
    rel((a.0 - b.0 * f2).abs(), a.0)
        .max(rel((&a.1 - &b.1 * f2).amax(), a.1.amax()))
        .max(rel((&a.2 - &b.2 * f2).amax(), a.2.amax()))
}

/// The rows of the report: one task of each two-arm kind the catalogue has (both motor targets),
/// with the data the measurement uses.
fn specs() -> Vec<(String, TaskSpec)> {
    let (a, normal) = (Vector3::new(0.5, 0.1, 0.3), Vector3::new(0.2, -0.3, 1.0));
    let (rotation, translation) =
        (UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -1.2, 0.4)), Vector3::new(0.4, 0.1, 0.5));
    let (p2, u2) = (Vector3::new(0.1, 0.0, -0.03), Vector3::new(0.2, 1.0, -0.1).normalize());
    let reach = |source| TaskSpec::ReachPose { source, rotation, translation };
    let named = |spec: TaskSpec| (expression(spec.kind()).name.to_string(), spec);
    vec![
        ("reach a relative motor".into(), reach(MotorSource::Relative)),
        ("reach an absolute motor".into(), reach(MotorSource::Absolute)),
        named(TaskSpec::PointOnPlane { source: MotorSource::Arm1, normal, offset: 0.4 }),
        named(TaskSpec::PointOnSphere { source: MotorSource::Arm1, center: a, radius: 0.3 }),
        named(TaskSpec::CooperativePoint(a)),
        named(TaskSpec::PointPairInCircle { center: a, normal, radius: 0.3 }),
        named(TaskSpec::PointPairInSphere { center: a, radius: 0.3 }),
        named(TaskSpec::PointPairInPlane { normal, offset: 0.4 }),
        named(TaskSpec::Distance(0.3)),
        named(TaskSpec::LineAlignment { lines: [(Vector3::zeros(), Vector3::x()), (p2, u2)] }),
        named(TaskSpec::AbsoluteAxis(Vector3::z())),
    ]
}

/// The largest deviation of the normal equations of two formulations over `configurations`
/// (the second's residual scaled by `factor`).
fn worst_deviation<E: F64Evaluator, F: F64Evaluator>(
    (e, a): (&E, &dyn Residual<E::State>),
    (f, b): (&F, &dyn Residual<F::State>),
    factor: f64,
    configurations: &[Vec<f64>],
) -> Result<f64, String> {
    let mut worst = 0.0_f64;
    for q in configurations {
        let x = normal_equations(e, a, q).map_err(|e| e.to_string())?;
        let y = normal_equations(f, b, q).map_err(|e| e.to_string())?;
        worst = worst.max(deviation(&x, &y, factor));
    }
    Ok(worst)
}

/// A formula of the table, or why the algebra has none.
fn formula(f: Result<&'static str, &'static str>) -> String {
    f.map_or_else(|why| format!("— ({why})"), str::to_string)
}

/// The table as markdown, from `samples` random configurations of the built-in workcell.
pub fn run(samples: usize) -> Result<String, String> {
    if samples == 0 {
        return Err("--samples must be at least 1".into());
    }
    let cga = two_pandas::<Cga>(DEFAULT_EE_FRAME, LogConvention::Decoupled).map_err(|e| e.to_string())?;
    let dq = two_pandas::<Dq>(DEFAULT_EE_FRAME, LogConvention::Decoupled).map_err(|e| e.to_string())?;
    let pga = two_pandas::<Pga>(DEFAULT_EE_FRAME, LogConvention::Decoupled).map_err(|e| e.to_string())?;
    let (lower, upper) = (cga.lower_limits(), cga.upper_limits());
    let conformal_arms = ConformalDualArm(cga);
    let mut rng = SplitMix(7);
    let configurations: Vec<Vec<f64>> = (0..samples).map(|_| rng.configuration(&lower, &upper)).collect();
    let mut out = String::new();
    let w = &mut out;
    writeln!(w, "| task | eq. | CGA-CDTS | DQ-CDTS | same solutions? (max deviation of \\|E\\|², JᵀE, JᵀJ over {samples} configurations) | PGA-CDTS | PGA against DQ |").ok();
    writeln!(w, "|---|---|---|---|---|---|---|").ok();
    // CGA's generator B (M = exp(-½B)) is twice DQ Robotics' log: the motor targets' factor.
    let log_factor = Dq::GENERATOR_CHART.factor[0].abs() / Cga::GENERATOR_CHART.factor[0].abs();
    for (task, spec) in specs() {
        let row = expression(spec.kind());
        let factor = if matches!(row.kind, TaskKind::ReachPose | TaskKind::ReachMotor) { log_factor } else { 1.0 };
        let built = (
            ConformalState::<Cga>::task(&spec).ok(),
            CdtsState::<Dq>::task(&spec).ok(),
            CdtsState::<Pga>::task(&spec).ok(),
        );
        let verdict = match (&built.0, &built.1) {
            (Some(c), Some(d)) => {
                let worst = worst_deviation((&conformal_arms, c.as_ref()), (&dq, d.as_ref()), factor, &configurations)?;
                let scale = if factor == 1.0 { "identical".to_string() } else { format!("CGA = {factor} x DQ") };
                format!("{}: {scale}, {worst:.1e}", if worst < 1e-9 { "yes" } else { "NO" })
            }
            (Some(_), None) => "CGA only".to_string(),
            _ => "—".to_string(),
        };
        let pga_verdict = match (&built.2, &built.1) {
            (Some(p), Some(d)) => {
                let worst = worst_deviation((&pga, p.as_ref()), (&dq, d.as_ref()), 1.0, &configurations)?;
                format!("{}, {worst:.1e}", if worst < 1e-9 { "identical" } else { "DIFFERENT" })
            }
            _ => "—".to_string(),
        };
        let (cga, dq_formula, pga_formula) = (formula(row.cga), formula(row.dq), formula(row.pga));
        let eq = row.equation;
        writeln!(w, "| {task} | {eq} | {cga} | {dq_formula} | {verdict} | {pga_formula} | {pga_verdict} |").ok();
    }
    Ok(out)
}
