//! The evaluation of a `cdts eval` request: validation of the batch, the kinematics of every
//! configuration in its algebra, and the streamed response.

use super::*;
use crate::batch::{self, ResultsWriter, REQUEST_LIMIT};
use cdts_algebra::MotorChart;
use cdts_algebra::{Backend, Differentiable, Dual, LogConvention, MotorAlgebra};
use cdts_cga::{Motor, PointPair};
use cdts_conformal::point_pair::PointPairState;
use cdts_conformal::similarity::{log_basis, CooperativeSimilarityState, SimilarityError};
use cdts_conformal::ConformalBackend;
use cdts_core::kinematics::{AnalyticJacobian, Chain, KinematicsError, Rates};
use cdts_core::multi_arm::{CooperativeState, CooperativeTaskSpace};
use cdts_core::robot::{panda, ArmModel, Pose};
use cdts_core::space::{CdtsBackend, CdtsError, CdtsRates, CdtsState, DualArm};
use cdts_core::workcell::{default_bases, DEFAULT_EE_FRAME};
use cdts_dq::DualQuaternion;
use nalgebra::Matrix4;
use std::io::{Read, Write};

fn motor_result<A: MotorAlgebra<Scalar = f64>>(m: &A, j: &AnalyticJacobian<f64>) -> MotorResult {
    MotorResult { M: motor_row(m), J: rows(j), T: homogeneous(m) }
}

/// What an algebra adds to an N-arm result (CGA's cooperative primitive and similarity).
#[derive(Default)]
struct MultiExtra {
    primitive: Option<PrimitiveResult>,
    similarity: Option<SimilarityResult>,
    similarity_error: Option<String>,
}

type MultiExtras<'a, A, B> = &'a mut dyn FnMut(&CooperativeState<A, B>) -> MultiExtra;

/// The cooperative primitive and similarity into `workspace` (made at the first configuration,
/// reused after).
fn conformal_result<B: ConformalBackend>(
    s: &CooperativeState<Motor<f64>, B>,
    convention: LogConvention,
    workspace: &mut Option<CooperativeSimilarityState<Motor<f64>>>,
) -> MultiExtra {
    if workspace.is_none() {
        let dofs: Vec<usize> = s.chains.iter().map(|c| c.dof()).collect();
        *workspace = CooperativeSimilarityState::new(&dofs, convention).ok();
    }
    let Some(v) = workspace.as_mut() else { return MultiExtra::default() };
    // Every error but the count comes after the primitive is evaluated: it stands as it is.
    let similarity = v.evaluate(s);
    if let Err(SimilarityError::Count(_)) = similarity {
        return MultiExtra::default();
    }
    let x = &v.primitive;
    let table = |j: &nalgebra::DMatrix<f64>| j.row_iter().map(|r| r.iter().copied().collect()).collect();
    let primitive = Some(PrimitiveResult {
        basis: x.basis(),
        value: x.value.clone(),
        jacobian: table(&x.jacobian),
        degenerate: x.check().is_err(),
    });
    match similarity {
        Ok(()) => MultiExtra {
            primitive,
            similarity: Some(SimilarityResult {
                basis: log_basis::<Motor<f64>>(),
                value: v.value.iter().copied().collect(),
                jacobian: table(&v.jacobian),
                center: v.center.iter().copied().collect(),
                radius: v.radius,
            }),
            similarity_error: None,
        },
        Err(e) => MultiExtra { primitive, similarity: None, similarity_error: Some(e.to_string()) },
    }
}

/// Three or more bases: every arm, the mean motor, and what the algebra adds.
fn evaluate_many<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(
    batch: &Batch<'_>,
    extras: MultiExtras<'_, A, B>,
    sink: &mut dyn FnMut(EvalResult) -> Result<(), EvalError>,
    checked: &dyn Fn(usize, EvalResult) -> Result<EvalResult, EvalError>,
    limits: &dyn Fn(&[f64]) -> Option<Vec<usize>>,
) -> Result<(), EvalError> {
    let chains = batch.models.iter().zip(&batch.bases).map(|(m, b)| Chain::<A, B>::new(m.clone(), b)).collect();
    let space = CooperativeTaskSpace::new(chains, batch.convention).map_err(|e| EvalError::Request(e.to_string()))?;
    let mut s = space.state();
    for (index, q) in batch.configurations.iter().enumerate() {
        space.evaluate(q, &mut s).map_err(|error| EvalError::Configuration { index, error })?;
        let arms: Vec<MotorResult> = s.chains.iter().map(|c| motor_result(&c.ee, &c.jacobian)).collect();
        let extra = extras(&s);
        let first = &s.chains[0];
        sink(checked(
            index,
            EvalResult {
                M1: motor_row(&first.ee),
                J1: rows(&first.jacobian),
                T1: homogeneous(&first.ee),
                arms: Some(arms),
                mean: Some(motor_result(&s.mean, &s.mean_jacobian)),
                primitive: extra.primitive,
                similarity: extra.similarity,
                similarity_error: extra.similarity_error,
                outside_limits: limits(q),
                ..EvalResult::default()
            },
        )?)?;
    }
    Ok(())
}

fn point_pair_result<B: ConformalBackend>(
    s: &CdtsState<Motor<f64>, B>,
    pair: &mut PointPairState<Motor<f64>>,
) -> PointPairResult {
    pair.evaluate(s);
    PointPairResult {
        basis: PointPair::<f64>::basis().iter().map(|b| b.to_string()).collect(),
        value: pair.value.c.to_vec(),
        jacobian: pair.jacobian.row_iter().map(|r| r.iter().copied().collect()).collect(),
        distance: pair.distance,
        degenerate: pair.check().is_err(),
        jacobian_dot: None,
    }
}

/// The point pair's Jacobian's time derivative from the CDTS over dual numbers.
fn point_pair_rate<B: ConformalBackend>(
    s: &CdtsState<Motor<Dual>, B>,
    pair: &mut PointPairState<Motor<Dual>>,
) -> Vec<Vec<f64>> {
    pair.evaluate(s);
    pair.jacobian.row_iter().map(|r| r.iter().map(|d| d.eps).collect()).collect()
}

fn motor_row<A: MotorAlgebra<Scalar = f64>>(m: &A) -> Vec<f64> {
    m.coefficients().iter().copied().collect()
}

fn rows(j: &AnalyticJacobian<f64>) -> Vec<Vec<f64>> {
    j.row_iter().map(|r| r.iter().copied().collect()).collect()
}

fn homogeneous<A: MotorAlgebra<Scalar = f64>>(m: &A) -> Vec<Vec<f64>> {
    let t: Matrix4<f64> = m.to_homogeneous();
    t.row_iter().map(|r| r.iter().copied().collect()).collect()
}

/// The built-in Panda or a URDF file's chain to `ee_frame`.
pub fn load_model(robot: &str, ee_frame: Option<&str>) -> Result<ArmModel, EvalError> {
    if robot == "panda" {
        return panda(ee_frame.unwrap_or(DEFAULT_EE_FRAME)).map_err(EvalError::Model);
    }
    let frame = ee_frame
        .ok_or_else(|| EvalError::Request(format!("\"ee_frame\" is required with a URDF file (robot \"{robot}\")")))?;
    ArmModel::from_urdf_file(std::path::Path::new(robot), frame).map_err(EvalError::Model)
}

/// What an algebra adds to a two-arm result (the CGA point pair).
type Extras<'a, A, B> = &'a mut dyn FnMut(&CdtsState<A, B>) -> Option<PointPairResult>;
/// What an algebra adds to the time derivatives (CGA: the point pair's), from the dual state.
type RateExtras<'a, A, B> = &'a mut dyn FnMut(&CdtsState<<A as Differentiable>::Dual, B>) -> Option<Vec<Vec<f64>>>;

/// A validated request: the robot, the arms' bases, and how to evaluate.
struct Batch<'a> {
    /// One model per arm.
    models: Vec<ArmModel>,
    bases: Vec<Pose>,
    convention: LogConvention,
    backend: Backend,
    configurations: &'a [Vec<f64>],
    /// The request's joint velocities, checked against `configurations`.
    velocities: Option<&'a [Vec<f64>]>,
}

/// One base: the arm's motor, Jacobian and homogeneous matrix at every configuration.
fn evaluate_one<A: MotorAlgebra<Scalar = f64> + Rates, B: CdtsBackend>(
    batch: &Batch<'_>,
    base: &Pose,
    sink: &mut dyn FnMut(EvalResult) -> Result<(), EvalError>,
    checked: &dyn Fn(usize, EvalResult) -> Result<EvalResult, EvalError>,
    limits: &dyn Fn(&[f64]) -> Option<Vec<usize>>,
) -> Result<(), EvalError> {
    let chain = Chain::<A, B>::new(batch.models[0].clone(), base);
    let mut s = chain.state();
    let rates = chain.rates();
    let mut r = rates.state();
    for (index, q) in batch.configurations.iter().enumerate() {
        chain.evaluate(q, &mut s).map_err(|e| EvalError::Configuration { index, error: CdtsError::Kinematics(e) })?;
        let j1_dot = match batch.velocities {
            Some(v) => {
                rates
                    .evaluate(q, &v[index], &mut r)
                    .map_err(|e| EvalError::Configuration { index, error: e.into() })?;
                Some(rows(&r.jacobian_dot))
            }
            None => None,
        };
        sink(checked(
            index,
            EvalResult {
                M1: motor_row(&s.ee),
                M2: None,
                Mr: None,
                Ma: None,
                J1: rows(&s.jacobian),
                J2: None,
                Jr: None,
                Ja: None,
                T1: homogeneous(&s.ee),
                T2: None,
                Tr: None,
                Ta: None,
                pointpair: None,
                J1_dot: j1_dot,
                outside_limits: limits(q),
                ..EvalResult::default()
            },
        )?)?;
    }
    Ok(())
}

/// Evaluates every configuration of `batch` in order and hands each result to `sink`.
fn evaluate_with<A: MotorAlgebra<Scalar = f64> + Rates, B: CdtsBackend>(
    batch: &Batch<'_>,
    extras: Extras<'_, A, B>,
    rate_extras: RateExtras<'_, A, B>,
    multi_extras: MultiExtras<'_, A, B>,
    sink: &mut dyn FnMut(EvalResult) -> Result<(), EvalError>,
) -> Result<(), EvalError> {
    let models = &batch.models;
    let lower: Vec<f64> = models.iter().flat_map(|m| m.lower_limits()).collect();
    let upper: Vec<f64> = models.iter().flat_map(|m| m.upper_limits()).collect();
    let expected = lower.len();
    for (index, q) in batch.configurations.iter().enumerate() {
        if q.len() != expected {
            let error = CdtsError::Kinematics(KinematicsError::Dimension { expected, found: q.len() });
            return Err(EvalError::Configuration { index, error });
        }
        if let Some(message) = batch::prismatic_out_of_range_of_arms(models, q) {
            return Err(EvalError::Unanswerable { index, message });
        }
    }
    let limits = |q: &[f64]| Some(batch::outside_limits(q, &lower, &upper)).filter(|v| !v.is_empty());
    let checked = |index: usize, r: EvalResult| {
        r.check_finite().map(|()| r).map_err(|message| EvalError::Unanswerable { index, message })
    };
    if batch.bases.len() >= 3 {
        return evaluate_many(batch, multi_extras, sink, &checked, &limits);
    }
    if let [base] = batch.bases[..] {
        return evaluate_one::<A, B>(batch, &base, sink, &checked, &limits);
    }
    let arms = DualArm::<A, B>::new(
        Chain::new(models[0].clone(), &batch.bases[0]),
        Chain::new(models[1].clone(), &batch.bases[1]),
        batch.convention,
    );
    let mut s = arms.state();
    let rates = arms.rates();
    let mut r = rates.state();
    for (index, q) in batch.configurations.iter().enumerate() {
        arms.evaluate(q, &mut s).map_err(|error| EvalError::Configuration { index, error })?;
        let mut pointpair = extras(&s);
        let dots = match batch.velocities {
            Some(v) => {
                // The point pair's J̇ is its pass over the CDTS over dual numbers.
                let evaluate = if pointpair.is_some() { CdtsRates::evaluate_dual } else { CdtsRates::evaluate };
                evaluate(&rates, q, &v[index], &mut r).map_err(|error| EvalError::Configuration { index, error })?;
                if let Some(p) = pointpair.as_mut() {
                    p.jacobian_dot = rate_extras(&r.dual);
                }
                [&r.arm1.1, &r.arm2.1, &r.relative.1, &r.absolute.1].map(|j| Some(rows(j)))
            }
            None => [None, None, None, None],
        };
        let [j1_dot, j2_dot, jr_dot, ja_dot] = dots;
        sink(checked(
            index,
            EvalResult {
                J1_dot: j1_dot,
                J2_dot: j2_dot,
                Jr_dot: jr_dot,
                Ja_dot: ja_dot,
                M1: motor_row(&s.arm1.ee),
                M2: Some(motor_row(&s.arm2.ee)),
                Mr: Some(motor_row(&s.relative)),
                Ma: Some(motor_row(&s.absolute)),
                J1: rows(&s.arm1.jacobian),
                J2: Some(rows(&s.arm2.jacobian)),
                Jr: Some(rows(&s.relative_jacobian)),
                Ja: Some(rows(&s.absolute_jacobian)),
                T1: homogeneous(&s.arm1.ee),
                T2: Some(homogeneous(&s.arm2.ee)),
                Tr: Some(homogeneous(&s.relative)),
                Ta: Some(homogeneous(&s.absolute)),
                pointpair,
                outside_limits: limits(q),
                ..EvalResult::default()
            },
        )?)?;
    }
    Ok(())
}

/// The algebra, the convention and the batch of a request; every field is checked, including
/// those a command-line override replaces.
fn prepare<'a>(request: &'a Request, overrides: Overrides) -> Result<(AlgebraName, Batch<'a>), EvalError> {
    let requested_algebra = parse_algebra(request.algebra.as_deref().unwrap_or("cga"))?;
    let requested_convention = parse_convention(request.log.as_deref().unwrap_or("decoupled"))?;
    let requested_backend = parse_backend(request.backend.as_deref().unwrap_or("native"))?;
    let algebra = overrides.algebra.unwrap_or(requested_algebra);
    let convention = overrides.log.unwrap_or(requested_convention);
    let backend = overrides.backend.unwrap_or(requested_backend);
    let (models, bases) = match &request.arms {
        Some(arms) => models_of_arms(request, arms)?,
        None => {
            let bases: Vec<Pose> = match &request.bases {
                None => default_bases().to_vec(),
                Some(specs) if specs.is_empty() || specs.len() > MAX_BASES => {
                    return Err(EvalError::Request(format!(
                        "\"bases\" must hold 1 to {MAX_BASES} poses, found {}",
                        specs.len()
                    )));
                }
                Some(specs) => specs.iter().enumerate().map(|(i, b)| b.pose(i)).collect::<Result<_, _>>()?,
            };
            let model = load_model(request.robot.as_deref().unwrap_or("panda"), request.ee_frame.as_deref())?;
            (vec![model; bases.len()], bases)
        }
    };
    let velocities = request.velocities.as_deref();
    if let Some(v) = velocities {
        check_velocities(v, &request.configurations, bases.len())?;
    }
    let configurations = &request.configurations;
    Ok((algebra, Batch { models, bases, convention, backend, configurations, velocities }))
}

/// The models and bases of a request's `"arms"` (which excludes `"robot"`, `"ee_frame"` and
/// `"bases"`).
fn models_of_arms(request: &Request, arms: &[ArmSpec]) -> Result<(Vec<ArmModel>, Vec<Pose>), EvalError> {
    if request.robot.is_some() || request.ee_frame.is_some() || request.bases.is_some() {
        return Err(EvalError::Request(
            "\"arms\" gives each arm its robot, ee_frame and base: leave out \"robot\", \"ee_frame\" and \"bases\""
                .into(),
        ));
    }
    if arms.is_empty() || arms.len() > MAX_BASES {
        return Err(EvalError::Request(format!("\"arms\" must hold 1 to {MAX_BASES} arms, found {}", arms.len())));
    }
    let mut models = Vec::with_capacity(arms.len());
    let mut bases = Vec::with_capacity(arms.len());
    for (i, arm) in arms.iter().enumerate() {
        let in_arm = |e: EvalError| match e {
            EvalError::Request(m) => EvalError::Request(format!("arms[{i}]: {m}")),
            EvalError::Model(m) => EvalError::Request(format!("arms[{i}].robot: {m}")),
            other => other,
        };
        let model = load_model(arm.robot.as_deref().unwrap_or("panda"), arm.ee_frame.as_deref()).map_err(in_arm)?;
        let base = match &arm.base {
            None => Pose::identity(),
            // BaseSpec names its field `bases[i].…`: here it is the arm's `base`.
            Some(b) => b.pose(i).map_err(|e| match e {
                EvalError::Request(m) => {
                    EvalError::Request(m.replacen(&format!("bases[{i}]"), &format!("arms[{i}].base"), 1))
                }
                other => other,
            })?,
        };
        models.push(model);
        bases.push(base);
    }
    Ok((models, bases))
}

/// `"velocities"`: one row per configuration, each of its length and finite, for one or two arms.
fn check_velocities(v: &[Vec<f64>], configurations: &[Vec<f64>], arms: usize) -> Result<(), EvalError> {
    if arms > 2 {
        return Err(EvalError::Request(format!("\"velocities\" are for one or two arms, not {arms}")));
    }
    if v.len() != configurations.len() {
        return Err(EvalError::Request(format!(
            "\"velocities\" has {} rows, \"configurations\" {}: one velocity per configuration",
            v.len(),
            configurations.len()
        )));
    }
    for (index, (dq, q)) in v.iter().zip(configurations).enumerate() {
        if dq.len() != q.len() {
            return Err(EvalError::Request(format!(
                "velocities[{index}] has {} values, configurations[{index}] {}",
                dq.len(),
                q.len()
            )));
        }
        if let Some(joint) = dq.iter().position(|x| !x.is_finite()) {
            return Err(EvalError::Request(format!("velocities[{index}][{joint}] is NaN or infinite")));
        }
    }
    Ok(())
}

/// Runs `batch` in `algebra`, handing each result to `sink`.
fn dispatch(
    algebra: AlgebraName,
    batch: &Batch<'_>,
    sink: &mut dyn FnMut(EvalResult) -> Result<(), EvalError>,
) -> Result<(), EvalError> {
    crate::with_backend!(batch.backend, B => match algebra {
        AlgebraName::Cga => {
            let (n1, n2) = (batch.models[0].dof(), batch.models.get(1).map_or(0, ArmModel::dof));
            let (mut pair, mut primitive) = (PointPairState::new(n1, n2), None);
            let mut dual_pair = PointPairState::new(n1, n2);
            evaluate_with::<Motor<f64>, B>(
                batch,
                &mut |s| Some(point_pair_result(s, &mut pair)),
                &mut |s| Some(point_pair_rate(s, &mut dual_pair)),
                &mut |s| conformal_result(s, batch.convention, &mut primitive),
                sink,
            )
        }
        AlgebraName::Dq => {
            evaluate_with::<DualQuaternion<f64>, B>(batch, &mut |_| None, &mut |_| None, &mut |_| MultiExtra::default(), sink)
        }
        AlgebraName::Pga => {
            evaluate_with::<cdts_pga::Motor<f64>, B>(batch, &mut |_| None, &mut |_| None, &mut |_| MultiExtra::default(), sink)
        }
    })
}

/// The response without its results: what answered, and how.
fn header(algebra: AlgebraName, batch: &Batch<'_>) -> Response {
    let basis = algebra.motor_basis();
    Response {
        algebra: algebra.name().to_string(),
        log: batch.convention.name().to_string(),
        backend: batch.backend.name().to_string(),
        motor_basis: basis.iter().map(|s| s.to_string()).collect(),
        results: vec![],
        warnings: batch.models.iter().flat_map(|m| m.warnings.iter().cloned()).collect(),
    }
}

/// Evaluates a parsed request into memory (a library convenience; the program streams with
/// [`run`]).
pub fn evaluate(request: &Request, overrides: Overrides) -> Result<Response, EvalError> {
    let (algebra, batch) = prepare(request, overrides)?;
    let mut results = Vec::with_capacity(batch.configurations.len());
    dispatch(algebra, &batch, &mut |r| {
        results.push(r);
        Ok(())
    })?;
    Ok(Response { results, ..header(algebra, &batch) })
}

/// Evaluates `configurations` on arms of the given models at the given bases (1 to
/// [`MAX_BASES`]), exactly as `cdts eval` evaluates an `"arms"` request: the library entry for
/// models built otherwise (a chain cut from a bimanual URDF, say).
pub fn evaluate_models(
    algebra: AlgebraName,
    convention: LogConvention,
    backend: Backend,
    arms: Vec<(ArmModel, Pose)>,
    configurations: &[Vec<f64>],
) -> Result<Response, EvalError> {
    if arms.is_empty() || arms.len() > MAX_BASES {
        return Err(EvalError::Request(format!("1 to {MAX_BASES} arms, not {}", arms.len())));
    }
    let (models, bases) = arms.into_iter().unzip();
    let batch = Batch { models, bases, convention, backend, configurations, velocities: None };
    let mut results = Vec::with_capacity(configurations.len());
    dispatch(algebra, &batch, &mut |r| {
        results.push(r);
        Ok(())
    })?;
    Ok(Response { results, ..header(algebra, &batch) })
}

/// Reads a request from `input` (at most [`REQUEST_LIMIT`] bytes), checks every configuration,
/// then writes the response to `output` one result at a time. On an error nothing is written.
pub fn run(input: impl Read, output: impl Write, overrides: Overrides) -> Result<(), EvalError> {
    let request: Request = batch::read_object(input, REQUEST_LIMIT)?;
    let (algebra, batch) = prepare(&request, overrides)?;
    // Pass 1: the whole batch is answerable (all or nothing), without keeping any result.
    dispatch(algebra, &batch, &mut |_| Ok(()))?;
    // Pass 2: write as we go.
    let mut writer = ResultsWriter::begin(output, &header(algebra, &batch))?;
    dispatch(algebra, &batch, &mut |r| writer.push(&r).map_err(EvalError::from))?;
    writer.finish()?;
    Ok(())
}
