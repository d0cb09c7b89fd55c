//! The kernels behind the Python classes: the two-arm CDTS (with CGA's point pair), one chain's
//! kinematics, and the dynamics — each writing numpy-ready row-major fields.

use crate::kernel::{Field, Kernel};
use cdts_algebra::MotorChart;
use cdts_algebra::{ConformalAlgebra, ConformalPrimitive, MotorAlgebra};
use cdts_conformal::point_pair::PointPairState;
use cdts_conformal::{ConformalBackend, ConformalDualArm, ConformalState};
use cdts_core::kinematics::Rates;
use cdts_core::kinematics::{twist_jacobian_into, AnalyticJacobian, Chain, ChainState, KinematicsBackend, TwistFrame};
use cdts_core::space::{CdtsBackend, CdtsRateState, CdtsRates, CdtsState, DualArm};
use cdts_core::tasks::Evaluator;
use nalgebra::{DMatrix, Matrix6xX};

pub fn copy_motor<A: MotorAlgebra<Scalar = f64>>(m: &A, out: &mut [f64]) {
    out.copy_from_slice(m.coefficients().as_slice());
}

/// A column-major nalgebra matrix into row-major `out`.
pub fn copy_rows(m: &DMatrix<f64>, out: &mut [f64]) {
    let cols = m.ncols();
    for (j, column) in m.column_iter().enumerate() {
        for (i, x) in column.iter().enumerate() {
            out[i * cols + j] = *x;
        }
    }
}

fn copy_jacobian(j: &AnalyticJacobian<f64>, out: &mut [f64]) {
    let cols = j.ncols();
    for (c, column) in j.as_slice().chunks_exact(8).enumerate() {
        for (i, x) in column.iter().enumerate() {
            out[i * cols + c] = *x;
        }
    }
}

fn copy_homogeneous<A: MotorAlgebra<Scalar = f64>>(m: &A, out: &mut [f64]) {
    let t = m.to_homogeneous();
    for i in 0..4 {
        for j in 0..4 {
            out[4 * i + j] = t[(i, j)];
        }
    }
}

/// The names of the CDTS fields, in order.
const CDTS_FIELDS: [&str; 12] = ["M1", "M2", "Mr", "Ma", "J1", "J2", "Jr", "Ja", "T1", "T2", "Tr", "Ta"];

fn cdts_fields(n1: usize, n2: usize) -> Vec<Field> {
    let n = n1 + n2;
    let shapes: [&[usize]; 12] =
        [&[8], &[8], &[8], &[8], &[8, n1], &[8, n2], &[8, n], &[8, n], &[4, 4], &[4, 4], &[4, 4], &[4, 4]];
    CDTS_FIELDS.iter().zip(shapes).map(|(name, shape)| Field::new(name, shape)).collect()
}

fn write_cdts<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(s: &CdtsState<A, B>, out: &mut [&mut [f64]]) {
    let motors = [&s.arm1.ee, &s.arm2.ee, &s.relative, &s.absolute];
    for (k, m) in motors.iter().enumerate() {
        copy_motor(*m, out[k]);
        copy_homogeneous(*m, out[8 + k]);
    }
    let jacobians = [&s.arm1.jacobian, &s.arm2.jacobian, &s.relative_jacobian, &s.absolute_jacobian];
    for (k, j) in jacobians.iter().enumerate() {
        copy_jacobian(j, out[4 + k]);
    }
}

/// The two-arm CDTS of a motor algebra.
pub struct CdtsKernel<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend>(pub DualArm<A, B>);

impl<A: MotorAlgebra<Scalar = f64>, B: CdtsBackend> Kernel for CdtsKernel<A, B> {
    type State = CdtsState<A, B>;
    fn new_state(&self) -> CdtsState<A, B> {
        self.0.state()
    }
    fn input_len(&self) -> usize {
        self.0.dof()
    }
    fn fields(&self) -> Vec<Field> {
        cdts_fields(self.0.arm1.dof(), self.0.arm2.dof())
    }
    fn write(&self, s: &mut CdtsState<A, B>, q: &[f64], out: &mut [&mut [f64]]) -> Result<(), String> {
        self.0.evaluate(q, s).map_err(|e| e.to_string())?;
        write_cdts(s, out);
        Ok(())
    }
}

/// The CDTS of a conformal algebra, with the cooperative point pair and its Jacobian.
pub struct ConformalKernel<A: ConformalAlgebra<Scalar = f64>, B: ConformalBackend>(pub ConformalDualArm<A, B>);

impl<A: ConformalAlgebra<Scalar = f64>, B: ConformalBackend> Kernel for ConformalKernel<A, B> {
    type State = ConformalState<A, B>;
    fn new_state(&self) -> ConformalState<A, B> {
        self.0.new_state()
    }
    fn input_len(&self) -> usize {
        self.0.dof()
    }
    fn fields(&self) -> Vec<Field> {
        let (n1, n2) = (self.0 .0.arm1.dof(), self.0 .0.arm2.dof());
        let rows = A::PointPair::zero().coefficients().len();
        let mut f = cdts_fields(n1, n2);
        f.push(Field::new("pointpair", &[rows]));
        f.push(Field::new("pointpair_jacobian", &[rows, n1 + n2]));
        f
    }
    fn write(&self, s: &mut ConformalState<A, B>, q: &[f64], out: &mut [&mut [f64]]) -> Result<(), String> {
        self.0.evaluate(q, s).map_err(|e| e.to_string())?;
        write_cdts(&s.cdts, out);
        out[12].copy_from_slice(s.point_pair.value.coefficients());
        copy_rows(&s.point_pair.jacobian, out[13]);
        Ok(())
    }
}

/// What a chain kernel returns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ChainOutput {
    /// The end-effector motor (8,).
    Motor,
    /// The analytic Jacobian (8, n).
    Jacobian,
    /// The homogeneous matrix (4, 4).
    Homogeneous,
    /// The geometric Jacobian (6, n), rows `[v; ω]`, in a frame.
    Geometric(TwistFrame),
}

/// One chain's forward kinematics, in one of its outputs.
pub struct ChainKernel<'a, A: MotorAlgebra<Scalar = f64>, B: KinematicsBackend> {
    pub chain: &'a Chain<A, B>,
    pub output: ChainOutput,
}

impl<A: MotorAlgebra<Scalar = f64>, B: KinematicsBackend> ChainKernel<'_, A, B> {
    /// The field of `output` for a chain of `n` joints.
    pub fn field(output: ChainOutput, n: usize) -> Field {
        match output {
            ChainOutput::Motor => Field::new("M", &[8]),
            ChainOutput::Jacobian => Field::new("J", &[8, n]),
            ChainOutput::Homogeneous => Field::new("T", &[4, 4]),
            ChainOutput::Geometric(_) => Field::new("J", &[6, n]),
        }
    }
}

impl<A: MotorAlgebra<Scalar = f64>, B: KinematicsBackend> Kernel for ChainKernel<'_, A, B> {
    type State = (ChainState<A, B>, Matrix6xX<f64>);
    fn new_state(&self) -> Self::State {
        (self.chain.state(), Matrix6xX::zeros(self.chain.dof()))
    }
    fn input_len(&self) -> usize {
        self.chain.dof()
    }
    fn fields(&self) -> Vec<Field> {
        vec![Self::field(self.output, self.chain.dof())]
    }
    fn write(&self, (s, twist): &mut Self::State, q: &[f64], out: &mut [&mut [f64]]) -> Result<(), String> {
        let err = |e: cdts_core::kinematics::KinematicsError| e.to_string();
        match self.output {
            ChainOutput::Motor => copy_motor(&self.chain.forward(q).map_err(err)?, out[0]),
            ChainOutput::Homogeneous => copy_homogeneous(&self.chain.forward(q).map_err(err)?, out[0]),
            ChainOutput::Jacobian => {
                self.chain.evaluate(q, s).map_err(err)?;
                copy_jacobian(&s.jacobian, out[0]);
            }
            ChainOutput::Geometric(frame) => {
                self.chain.evaluate(q, s).map_err(err)?;
                twist_jacobian_into(&s.ee, &s.jacobian, frame, twist);
                let n = twist.ncols();
                for (c, column) in twist.column_iter().enumerate() {
                    for (i, x) in column.iter().enumerate() {
                        out[0][i * n + c] = *x;
                    }
                }
            }
        }
        Ok(())
    }
}

/// The names of the time-derivative fields, in order (after the CDTS's, and the point pair's).
const RATE_FIELDS: [&str; 4] = ["J1_dot", "J2_dot", "Jr_dot", "Ja_dot"];

fn rate_fields(n1: usize, n2: usize) -> Vec<Field> {
    let n = n1 + n2;
    let shapes: [[usize; 2]; 4] = [[8, n1], [8, n2], [8, n], [8, n]];
    RATE_FIELDS.iter().zip(shapes).map(|(name, shape)| Field::new(name, &shape)).collect()
}

fn write_rates<A: Rates, B: CdtsBackend>(r: &CdtsRateState<A, B>, out: &mut [&mut [f64]]) -> Result<(), String> {
    let dots = [&r.arm1.1, &r.arm2.1, &r.relative.1, &r.absolute.1];
    for (k, j) in dots.iter().enumerate() {
        copy_jacobian(j, out[k]);
    }
    match out.iter().all(|o| o.iter().all(|x| x.is_finite())) {
        true => Ok(()),
        false => Err(NOT_FINITE.into()),
    }
}

const NOT_FINITE: &str =
    "the time derivatives are not finite: the velocities are beyond what double precision can answer";

/// `input = [q; dq]` split in half, `dq` checked by the rates pass.
fn halves(input: &[f64]) -> (&[f64], &[f64]) {
    input.split_at(input.len() / 2)
}

/// The two-arm CDTS and its time derivatives along `dq`: input `[q; dq]`, the CDTS's fields
/// then [`RATE_FIELDS`].
pub struct CdtsRatesKernel<A: MotorAlgebra<Scalar = f64> + Rates, B: CdtsBackend> {
    arms: DualArm<A, B>,
    rates: CdtsRates<A, B>,
}

impl<A: MotorAlgebra<Scalar = f64> + Rates, B: CdtsBackend> CdtsRatesKernel<A, B> {
    pub fn new(arms: &DualArm<A, B>) -> Self {
        CdtsRatesKernel { arms: arms.clone(), rates: arms.rates() }
    }
}

impl<A: MotorAlgebra<Scalar = f64> + Rates, B: CdtsBackend> Kernel for CdtsRatesKernel<A, B> {
    type State = (CdtsState<A, B>, CdtsRateState<A, B>);
    fn new_state(&self) -> Self::State {
        (self.arms.state(), self.rates.state())
    }
    fn input_len(&self) -> usize {
        2 * self.arms.dof()
    }
    fn fields(&self) -> Vec<Field> {
        let (n1, n2) = (self.arms.arm1.dof(), self.arms.arm2.dof());
        let mut f = cdts_fields(n1, n2);
        f.extend(rate_fields(n1, n2));
        f
    }
    fn write(&self, (s, r): &mut Self::State, input: &[f64], out: &mut [&mut [f64]]) -> Result<(), String> {
        let (q, dq) = halves(input);
        self.arms.evaluate(q, s).map_err(|e| e.to_string())?;
        self.rates.evaluate(q, dq, r).map_err(|e| e.to_string())?;
        write_cdts(s, out);
        write_rates(r, &mut out[12..])
    }
}

/// [`CdtsRatesKernel`] of a conformal algebra: the point pair and its Jacobian after the CDTS's
/// fields, and `pointpair_jacobian_dot` after the rates.
pub struct ConformalRatesKernel<A: ConformalAlgebra<Scalar = f64> + Rates, B: ConformalBackend>
where
    A::Dual: ConformalAlgebra,
{
    arms: ConformalDualArm<A, B>,
    rates: CdtsRates<A, B>,
}

impl<A: ConformalAlgebra<Scalar = f64> + Rates, B: ConformalBackend> ConformalRatesKernel<A, B>
where
    A::Dual: ConformalAlgebra,
{
    pub fn new(arms: &ConformalDualArm<A, B>) -> Self {
        ConformalRatesKernel { arms: ConformalDualArm(arms.0.clone()), rates: arms.0.rates() }
    }
}

impl<A: ConformalAlgebra<Scalar = f64> + Rates, B: ConformalBackend> Kernel for ConformalRatesKernel<A, B>
where
    A::Dual: ConformalAlgebra,
    CdtsRateState<A, B>: Send,
{
    type State = (ConformalState<A, B>, CdtsRateState<A, B>, PointPairState<A::Dual>);
    fn new_state(&self) -> Self::State {
        let (n1, n2) = (self.arms.0.arm1.dof(), self.arms.0.arm2.dof());
        (self.arms.new_state(), self.rates.state(), PointPairState::new(n1, n2))
    }
    fn input_len(&self) -> usize {
        2 * self.arms.dof()
    }
    fn fields(&self) -> Vec<Field> {
        let (n1, n2) = (self.arms.0.arm1.dof(), self.arms.0.arm2.dof());
        let plain = ConformalKernel(ConformalDualArm(self.arms.0.clone()));
        let mut f = plain.fields();
        let rows = A::PointPair::zero().coefficients().len();
        f.extend(rate_fields(n1, n2));
        f.push(Field::new("pointpair_jacobian_dot", &[rows, n1 + n2]));
        f
    }
    fn write(&self, (s, r, pair): &mut Self::State, input: &[f64], out: &mut [&mut [f64]]) -> Result<(), String> {
        let (q, dq) = halves(input);
        self.arms.evaluate(q, s).map_err(|e| e.to_string())?;
        self.rates.evaluate_dual(q, dq, r).map_err(|e| e.to_string())?;
        write_cdts(&s.cdts, out);
        out[12].copy_from_slice(s.point_pair.value.coefficients());
        copy_rows(&s.point_pair.jacobian, out[13]);
        write_rates(r, &mut out[14..18])?;
        pair.evaluate(&r.dual);
        let cols = pair.jacobian.ncols();
        for (j, column) in pair.jacobian.column_iter().enumerate() {
            for (i, x) in column.iter().enumerate() {
                out[18][i * cols + j] = x.eps;
            }
        }
        match out[18].iter().all(|x| x.is_finite()) {
            true => Ok(()),
            false => Err(NOT_FINITE.into()),
        }
    }
}
