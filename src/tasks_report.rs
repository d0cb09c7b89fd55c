//! `cdts tasks`: which task each algebra expresses, and whether the CGA, DQ and PGA formulations
//! have the same solutions — measured, on the built-in workcell, at random configurations.
//!
//! Gauss-Newton and Levenberg-Marquardt see a residual only through `|E|²`, `Jᵀ E` and `Jᵀ J`;
//! where those agree (up to a constant factor) the two formulations have the same solutions and
//! the same iterates.

use crate::rng::SplitMix;
use cdts_algebra::MotorChart;
use cdts_algebra::{LogConvention, MotorAlgebra};
use cdts_cga::{Circle, Line, Motor, Plane, Point, Sphere};
use cdts_conformal::tasks::{self as conformal, axis_line};
use cdts_conformal::{ConformalDualArm, ConformalState};
use cdts_core::space::CdtsState;
use cdts_core::tasks::generic::{self, line_element};
use cdts_core::tasks::projective::{PlaneIncidence, PointDistance};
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

type CgaTask = Box<dyn Residual<ConformalState<Cga>>>;
type DqTask = Box<dyn Residual<CdtsState<Dq>>>;

type PgaTask = Box<dyn Residual<CdtsState<Pga>>>;

/// One row: a task, its CGA residual, its DQ counterpart with the factor between them, and the
/// same motor-algebra formulation in PGA (its lines are its own bivectors).
struct Row {
    task: &'static str,
    equation: &'static str,
    cga: (&'static str, Option<CgaTask>),
    dq: (&'static str, Option<(DqTask, f64)>),
    pga: (&'static str, Option<PgaTask>),
}

/// The motor-algebra formulations (DQ-CDTS, written against `MotorAlgebra` alone) of the rows
/// that have one, for any algebra.
fn motor_formulation<A: MotorAlgebra<Scalar = f64>>(
    task: &str,
) -> Result<Option<Box<dyn Residual<CdtsState<A>>>>, String> {
    let (r, t) = (UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -1.2, 0.4)), Vector3::new(0.4, 0.1, 0.5));
    let (p2, u2) = (Vector3::new(0.1, 0.0, -0.03), Vector3::new(0.2, 1.0, -0.1).normalize());
    let target =
        |source| generic::MotorTarget::new(source, &A::from_rotation_translation(&r, &t), LogConvention::Decoupled);
    Ok(Some(match task {
        "reach a relative motor" => Box::new(target(MotorSource::Relative)),
        "reach an absolute motor" => Box::new(target(MotorSource::Absolute)),
        "end effector on a plane (per arm)" => {
            Box::new(generic::PointOnPlane::new(MotorSource::Arm1, &Vector3::new(0.2, -0.3, 1.0), 0.4)?)
        }
        "end-effector distance" => Box::new(generic::Distance { distance: 0.3 }),
        "collinear end-effector lines" => Box::new(generic::LineAlignment {
            line1: line_element::<A>(&Vector3::zeros(), &Vector3::x())?,
            line2: line_element::<A>(&p2, &u2)?,
        }),
        "absolute axis" => {
            Box::new(generic::AbsoluteAxis { line: line_element::<A>(&Vector3::zeros(), &Vector3::z())? })
        }
        _ => return Ok(None),
    }))
}

fn rows() -> Result<Vec<Row>, String> {
    let (a, b, c, d) = (
        Vector3::new(0.5, 0.1, 0.3),
        Vector3::new(0.4, -0.3, 0.5),
        Vector3::new(0.6, 0.2, 0.7),
        Vector3::new(0.2, 0.0, 0.4),
    );
    let normal = Vector3::new(0.2, -0.3, 1.0);
    // The constructions below are of distinct, non-collinear points: never degenerate.
    let plane = Plane::from_normal_distance(&normal, 0.4).ok();
    let circle = Circle::through(&a, &b, &c).ok();
    let sphere = Sphere::through(&a, &b, &c, &d).ok();
    let r = UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -1.2, 0.4));
    let t = Vector3::new(0.4, 0.1, 0.5);
    let motor_target = |source| -> Row {
        Row {
            task: if source == MotorSource::Relative { "reach a relative motor" } else { "reach an absolute motor" },
            equation: "15",
            cga: ("log(M̃t M) in CGA", None),
            dq: ("log(M̃t M) in DQ", None),
            pga: ("", None),
        }
        .with_motor(source, &r, &t)
    };
    let mut out = vec![motor_target(MotorSource::Relative), motor_target(MotorSource::Absolute)];
    out.push(Row {
        task: "end effector on a plane (per arm)",
        equation: "16",
        cga: (
            "Π ∧ (M1 e0 M̃1)",
            plane
                .and_then(|p| {
                    conformal::PrimitiveReach::<cdts_cga::Motor<f64>, Point<f64>>::point(MotorSource::Arm1, &p)
                })
                .map(|t| Box::new(t) as CgaTask),
        ),
        dq: ("n·t1 - d", None),
        pga: ("", None),
    });
    out.push(Row {
        task: "end effector on a sphere / circle (per arm)",
        equation: "16",
        cga: (
            "S ∧ (M1 e0 M̃1)",
            sphere
                .and_then(|s| {
                    conformal::PrimitiveReach::<cdts_cga::Motor<f64>, Point<f64>>::point(MotorSource::Arm1, &s)
                })
                .map(|t| Box::new(t) as CgaTask),
        ),
        dq: ("— (no sphere or circle primitive)", None),
        pga: ("", None),
    });
    out.push(Row {
        task: "cooperatively reach a point",
        equation: "17",
        cga: ("P_t ∧ P_cdts", Some(Box::new(conformal::CooperativePointReach::new(&a)))),
        dq: ("— (no point pair)", None),
        pga: ("", None),
    });
    out.push(Row {
        task: "point pair in a circle",
        equation: "19",
        cga: ("C × P_cdts", circle.map(|c| Box::new(conformal::Containment { target: c }) as CgaTask)),
        dq: ("— (no circle)", None),
        pga: ("", None),
    });
    out.push(Row {
        task: "point pair in a sphere / plane / line",
        equation: "19",
        cga: ("X × P_cdts", plane.map(|p| Box::new(conformal::Containment { target: p }) as CgaTask)),
        dq: ("per arm only, stacked (different solutions)", None),
        pga: ("", None),
    });
    out.push(Row {
        task: "end-effector distance",
        equation: "21",
        cga: ("-2 X1·X2 - d²", Some(Box::new(conformal::ConformalDistance { distance: 0.3 }))),
        dq: ("‖t1 - t2‖² - d²", None),
        pga: ("", None),
    });
    let (p2, u2) = (Vector3::new(0.1, 0.0, -0.03), Vector3::new(0.2, 1.0, -0.1).normalize());
    let x_axis = axis_line::<cdts_cga::Motor<f64>>(&Vector3::x())?;
    out.push(Row {
        task: "collinear end-effector lines",
        equation: "24",
        cga: (
            "(M1 L1 M̃1) × (M2 L2 M̃2)",
            Line::from_point_direction(&p2, &u2)
                .ok()
                .map(|l2| Box::new(conformal::LineAlignment { line1: x_axis, line2: l2 }) as CgaTask),
        ),
        dq: ("Plücker (x1 l1 x1*) × (x2 l2 x2*)", None),
        pga: ("", None),
    });
    out.push(Row {
        task: "absolute axis",
        equation: "25",
        cga: (
            "(Ta L T̃a) × (Ma L M̃a)",
            Some(Box::new(conformal::AbsoluteAxis { line: axis_line::<cdts_cga::Motor<f64>>(&Vector3::z())? })),
        ),
        dq: ("Plücker (ta l ta*) × (xa l xa*)", None),
        pga: ("", None),
    });
    for row in &mut out {
        // gafro's generator B (M = exp(-½B)) is twice DQ Robotics' log: the motor targets' factor.
        let factor = if row.task.starts_with("reach a") { 2.0 } else { 1.0 };
        row.dq.1 = motor_formulation::<Dq>(row.task)?.map(|t| (t, factor));
        row.pga = if row.task == "end effector on a plane (per arm)" {
            // PGA's own formulation: incidence of the moved origin with the plane.
            let incidence = PlaneIncidence::<Pga>::new(MotorSource::Arm1, &Vector3::new(0.2, -0.3, 1.0), 0.4)?;
            ("p ∧ (M1 e123 M̃1)", Some(Box::new(incidence) as PgaTask))
        } else if row.task == "end-effector distance" {
            // PGA's own points: the ideal norm of their difference.
            ("‖X1 - X2‖∞² - d²", Some(Box::new(PointDistance { distance: 0.3 }) as PgaTask))
        } else {
            let task = motor_formulation::<Pga>(row.task)?;
            (if task.is_some() { "DQ's, in PGA's products" } else { "—" }, task)
        };
    }
    Ok(out)
}

impl Row {
    /// The motor-target row's CGA task (the DQ and PGA ones come from [`motor_formulation`]).
    fn with_motor(mut self, source: MotorSource, r: &UnitQuaternion<f64>, t: &Vector3<f64>) -> Row {
        let c = LogConvention::Decoupled;
        // A generic task runs on the conformal state too (it reads only the CDTS part).
        self.cga.1 = Some(Box::new(generic::MotorTarget::new(source, &Cga::from_rotation_translation(r, t), c)));
        self
    }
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
    for row in rows()? {
        let verdict = match (&row.cga.1, &row.dq.1) {
            (Some(c), Some((d, factor))) => {
                let mut worst = 0.0_f64;
                for q in &configurations {
                    let a = normal_equations(&conformal_arms, c.as_ref(), q).map_err(|e| e.to_string())?;
                    let b = normal_equations(&dq, d.as_ref(), q).map_err(|e| e.to_string())?;
                    worst = worst.max(deviation(&a, &b, *factor));
                }
                let scale = if *factor == 1.0 { "identical".to_string() } else { format!("CGA = {factor} x DQ") };
                let same = if worst < 1e-9 { "yes" } else { "NO" };
                format!("{same}: {scale}, {worst:.1e}")
            }
            (Some(_), None) => "CGA only".to_string(),
            _ => "—".to_string(),
        };
        let pga_verdict = match (&row.pga.1, &row.dq.1) {
            (Some(p), Some((d, _))) => {
                let mut worst = 0.0_f64;
                for q in &configurations {
                    let a = normal_equations(&pga, p.as_ref(), q).map_err(|e| e.to_string())?;
                    let b = normal_equations(&dq, d.as_ref(), q).map_err(|e| e.to_string())?;
                    worst = worst.max(deviation(&a, &b, 1.0));
                }
                format!("{}, {worst:.1e}", if worst < 1e-9 { "identical" } else { "DIFFERENT" })
            }
            _ => "—".to_string(),
        };
        let (task, eq, cga, dq, pga) = (row.task, row.equation, row.cga.0, row.dq.0, row.pga.0);
        writeln!(w, "| {task} | {eq} | {cga} | {dq} | {verdict} | {pga} | {pga_verdict} |").ok();
    }
    Ok(out)
}
