//! `cdts compare`: the cost, precision and expressiveness of DQ-, CGA- and PGA-CDTS side by side,
//! per kernel, algebra and backend.
//!
//! - **Operations** are counted by running the kernel in the instrumented scalar
//!   ([`cdts_algebra::counted::Counted`], bit-identical to `f64`) at the configuration
//!   `cdts bench` times; the solves by replay ([`solves`]).
//! - **Time** is the median of the same run, in `f64`.
//! - **Precision** is `‖y − y_ref‖∞ / ‖y_ref‖∞` over every number the kernel outputs, `y` in
//!   `f64` and `y_ref` the same code in double-double
//!   ([`cdts_algebra::double_double::DoubleDouble`], about 106 bits), largest over random
//!   configurations and the hard cases of [`cases`]; the `f32` error is the same measure of `f32`
//!   against `f64`. The solvers are `f64` code: they have no precision entry.
//! - **Expressiveness** is the table of `cdts tasks`.
//!
//! The algebras measured are any list of [`Compared`] implementations ([`run_with`]); `cdts
//! compare` runs the workspace's three ([`builtin`]). The tables and the chart take a column per
//! algebra in the report.

pub mod cases;
pub mod chart;
pub mod command;
pub mod kernels;
pub mod solves;

use crate::bench::median_ns;
use cases::{Case, Cases, CASE_NAMES};
use cdts_algebra::counted::{count, Counted, Ops};
use cdts_algebra::double_double::DoubleDouble;
use cdts_algebra::{lit, to_f64, Backend, Scalar};
use cdts_api::registry::Algebra;
use cdts_conformal::ConformalBackend;
use cdts_core::robot::panda;
use cdts_core::workcell::{default_bases, DEFAULT_EE_FRAME};
use kernels::{Instance, Workcell, KINEMATIC_KERNELS};
use serde::Serialize;
use solves::SolveMeasure;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::time::Duration;

/// The algebras, in report order.
pub const ALGEBRAS: [Algebra; 3] = [Algebra::Dq, Algebra::Cga, Algebra::Pga];
/// The solve kernels (after [`KINEMATIC_KERNELS`]).
pub const SOLVE_KERNELS: [&str; 3] = ["ik_reach_pose", "ik_reach_point", "mpc_step"];

/// One kernel, algebra and backend.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Entry {
    /// Multiplications.
    pub mul: u64,
    /// Additions and subtractions.
    pub add: u64,
    /// Divisions.
    pub div: u64,
    /// Square roots.
    pub sqrt: u64,
    /// Trigonometric, inverse trigonometric, exp and log calls.
    pub trig: u64,
    /// Median time per call (ns).
    pub ns: f64,
    /// Largest relative error of the `f64` result against double-double, over all cases.
    pub max_rel_error: Option<f64>,
    /// The case where it occurs.
    pub worst_case: Option<String>,
    /// The largest relative error per case.
    pub errors: BTreeMap<String, f64>,
    /// Largest relative error of the `f32` result against `f64` (`None`: not computed, or refused
    /// in `f32`, see `f32_refused`).
    pub f32_rel_error: Option<f64>,
    /// Why the `f32` evaluation was refused, where it was.
    pub f32_refused: Option<String>,
    /// Kinematics evaluations (the solves).
    pub evaluations: Option<usize>,
}

impl Entry {
    fn with_ops(ops: Ops, ns: f64) -> Self {
        Entry { mul: ops.mul, add: ops.add, div: ops.div, sqrt: ops.sqrt, trig: ops.trig, ns, ..Entry::default() }
    }
}

/// `{kernel: {algebra: {backend: entry}}}`, `null` where an algebra does not express a kernel.
pub type Report = BTreeMap<String, BTreeMap<String, Option<BTreeMap<String, Entry>>>>;

/// What `cdts compare` measures with.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// Measurement time per kernel, algebra and backend.
    pub budget: Duration,
    /// Random configurations for the precision (besides the hard cases).
    pub samples: usize,
}

/// An algebra `cdts compare` measures, from this crate or another: its kernels in any scalar by
/// either backend (the instrumented scalar counts them, double-double is their reference, `f32`
/// their low-precision twin) and its solves. [`run_with`] measures any list of them through the
/// same code; the three of the workspace are [`DqCompared`], [`CgaCompared`], [`PgaCompared`].
pub trait Compared {
    /// The algebra's key in the report (`RigidMotion::NAME`).
    const NAME: &'static str;
    /// `kernel` in the scalar `T` by the backend `B`, on `cell` (`None`: not expressed).
    fn instance<T: Scalar, B: ConformalBackend>(kernel: &str, cell: &Workcell) -> Option<Box<dyn Instance<T>>>;
    /// The solve `kernel` by the backend `B` (`Ok(None)`: not expressed).
    fn solve<B: ConformalBackend>(kernel: &str, budget: Duration) -> Result<Option<SolveMeasure>, String>;
}

/// The dual quaternions: DQ-CDTS's formulation of each task.
pub struct DqCompared;
/// CGA: the point pair and its own formulation of each task.
pub struct CgaCompared;
/// PGA: its own points and planes where it has them.
pub struct PgaCompared;

impl Compared for DqCompared {
    const NAME: &'static str = "dq";
    fn instance<T: Scalar, B: ConformalBackend>(kernel: &str, cell: &Workcell) -> Option<Box<dyn Instance<T>>> {
        kernels::dual_quaternion_kernel::<T, B>(kernel, cell)
    }
    fn solve<B: ConformalBackend>(kernel: &str, budget: Duration) -> Result<Option<SolveMeasure>, String> {
        type A<T> = cdts_dq::DualQuaternion<T>;
        solves::motor_solve::<A<f64>, A<Counted>, B>(kernel, budget)
    }
}

impl Compared for CgaCompared {
    const NAME: &'static str = "cga";
    fn instance<T: Scalar, B: ConformalBackend>(kernel: &str, cell: &Workcell) -> Option<Box<dyn Instance<T>>> {
        kernels::conformal_kernel::<T, B>(kernel, cell)
    }
    fn solve<B: ConformalBackend>(kernel: &str, budget: Duration) -> Result<Option<SolveMeasure>, String> {
        type A<T> = cdts_cga::Motor<T>;
        match kernel {
            "ik_reach_point" => solves::ik_reach_point::<B>(budget).map(Some),
            "mpc_step" => solves::mpc_step_conformal::<B>(budget).map(Some),
            _ => solves::motor_solve::<A<f64>, A<Counted>, B>(kernel, budget),
        }
    }
}

impl Compared for PgaCompared {
    const NAME: &'static str = "pga";
    fn instance<T: Scalar, B: ConformalBackend>(kernel: &str, cell: &Workcell) -> Option<Box<dyn Instance<T>>> {
        kernels::projective_kernel::<T, B>(kernel, cell)
    }
    fn solve<B: ConformalBackend>(kernel: &str, budget: Duration) -> Result<Option<SolveMeasure>, String> {
        type A<T> = cdts_pga::Motor<T>;
        solves::motor_solve::<A<f64>, A<Counted>, B>(kernel, budget)
    }
}

/// A kernel of `C` in the scalar `T`.
fn instance<C: Compared, T: Scalar>(kernel: &str, cell: &Workcell, backend: Backend) -> Option<Box<dyn Instance<T>>> {
    cdts_api::with_backend!(backend, B => C::instance::<T, B>(kernel, cell))
}

/// Runs `kernel` at `q` in the scalar `T` and returns its outputs.
fn outputs<C: Compared, T: Scalar>(kernel: &str, case: &Case, backend: Backend) -> Result<Vec<T>, String> {
    let mut k = instance::<C, T>(kernel, &case.cell, backend).ok_or("not expressed")?;
    let q: Vec<T> = case.q.iter().map(|&x| lit(x)).collect();
    k.prepare(&q)?;
    k.run(&q)?;
    Ok(k.outputs())
}

/// `‖y − r‖∞ / ‖r‖∞` (absolute where the reference is zero).
fn relative_error<T: Scalar, R: Scalar>(y: &[T], reference: &[R]) -> f64 {
    let (mut diff, mut scale) = (0.0_f64, 0.0_f64);
    for (a, r) in y.iter().zip(reference) {
        // The difference in the reference's precision, then rounded.
        let d = to_f64(*r - lit::<R>(to_f64(*a)));
        diff = diff.max(d.abs());
        scale = scale.max(to_f64(*r).abs());
    }
    if scale > 0.0 {
        diff / scale
    } else {
        diff
    }
}

/// Precision of one kernel for one algebra and backend over all cases.
fn precision<C: Compared>(entry: &mut Entry, kernel: &str, backend: Backend, cases: &Cases) -> Result<(), String> {
    let mut f32_error = Some(0.0_f64);
    for case in cases.iter() {
        let y = outputs::<C, f64>(kernel, &case, backend)
            .map_err(|e| format!("{kernel} {} {}: {e}", C::NAME, case.name))?;
        let reference = outputs::<C, DoubleDouble>(kernel, &case, backend)
            .map_err(|e| format!("{kernel} {} {} in double-double: {e}", C::NAME, case.name))?;
        let e = relative_error(&y, &reference);
        let slot = entry.errors.entry(case.name.to_string()).or_insert(0.0);
        *slot = slot.max(e);
        match outputs::<C, f32>(kernel, &case, backend) {
            Ok(y32) => f32_error = f32_error.map(|f| f.max(relative_error(&y32, &y))),
            Err(why) => {
                f32_error = None;
                entry.f32_refused.get_or_insert(format!("{}: {why}", case.name));
            }
        }
    }
    let worst = entry.errors.iter().max_by(|a, b| a.1.total_cmp(b.1));
    entry.max_rel_error = worst.map(|(_, e)| *e);
    entry.worst_case = worst.map(|(c, _)| c.clone());
    entry.f32_rel_error = f32_error;
    Ok(())
}

/// The configuration `cdts bench` times (near the ready pose), on the default workcell.
fn bench_case() -> Result<Case, String> {
    let model = panda(DEFAULT_EE_FRAME).map_err(|e| e.to_string())?;
    let mut q = cdts_core::workcell::ready_configuration().to_vec();
    for (k, qk) in q.iter_mut().enumerate() {
        *qk += 0.05 * (k as f64 + 1.0).sin();
    }
    Ok(Case { name: "bench", cell: std::rc::Rc::new(Workcell { model, bases: default_bases() }), q })
}

/// Counts and times one kinematic kernel.
fn cost<C: Compared>(kernel: &str, backend: Backend, budget: Duration) -> Result<Option<Entry>, String> {
    let case = bench_case()?;
    let Some(mut counted) = instance::<C, Counted>(kernel, &case.cell, backend) else {
        return Ok(None);
    };
    let qc: Vec<Counted> = case.q.iter().map(|&x| Counted(x)).collect();
    counted.prepare(&qc)?;
    let (result, ops) = count(|| counted.run(&qc));
    result?;
    let mut timed = instance::<C, f64>(kernel, &case.cell, backend).ok_or("no f64 instance")?;
    timed.prepare(&case.q)?;
    let q = case.q.clone();
    let ns = median_ns(budget, || {
        let _ = std::hint::black_box(timed.run(std::hint::black_box(&q)));
    });
    Ok(Some(Entry::with_ops(ops, ns)))
}

fn solve<C: Compared>(kernel: &str, backend: Backend, budget: Duration) -> Result<Option<Entry>, String> {
    let Some(measure) = cdts_api::with_backend!(backend, B => C::solve::<B>(kernel, budget)?) else {
        return Ok(None);
    };
    let mut entry = Entry::with_ops(measure.ops, measure.ns);
    entry.evaluations = Some(measure.evaluations);
    Ok(Some(entry))
}

/// Measures every kernel × algebra × backend; `progress` hears one line per kernel.
pub fn run(options: Options, progress: impl FnMut(&str)) -> Result<Report, String> {
    run_with(options, &builtin(), progress)
}

/// One algebra's entries for one kernel, by backend (`None`: expressed by neither).
pub type Measurer = fn(&str, &Options, &Cases) -> Result<Option<BTreeMap<String, Entry>>, String>;

/// The workspace's three algebras, in report order.
pub fn builtin() -> Vec<(&'static str, Measurer)> {
    vec![measurer::<DqCompared>(), measurer::<CgaCompared>(), measurer::<PgaCompared>()]
}

/// `C`'s name and measurer, for [`run_with`].
pub fn measurer<C: Compared>() -> (&'static str, Measurer) {
    (C::NAME, measure::<C>)
}

fn measure<C: Compared>(
    kernel: &str,
    options: &Options,
    cases: &Cases,
) -> Result<Option<BTreeMap<String, Entry>>, String> {
    let mut by_backend = BTreeMap::new();
    for backend in Backend::ALL {
        let entry = if SOLVE_KERNELS.contains(&kernel) {
            solve::<C>(kernel, backend, options.budget)?
        } else {
            let mut e = cost::<C>(kernel, backend, options.budget)?;
            if let Some(e) = &mut e {
                precision::<C>(e, kernel, backend, cases)?;
            }
            e
        };
        if let Some(entry) = entry {
            by_backend.insert(backend.name().to_string(), entry);
        }
    }
    Ok((!by_backend.is_empty()).then_some(by_backend))
}

/// Measures every kernel of each of `algebras` (from [`measurer`]; [`builtin`] and any plugged
/// in from another crate), kernel by kernel, calling `progress` with each kernel's name.
pub fn run_with(
    options: Options,
    algebras: &[(&'static str, Measurer)],
    mut progress: impl FnMut(&str),
) -> Result<Report, String> {
    if options.samples == 0 {
        return Err("--samples must be at least 1".into());
    }
    let cases = cases::cases(options.samples)?;
    let mut report = Report::new();
    for kernel in KINEMATIC_KERNELS.iter().chain(&SOLVE_KERNELS) {
        progress(kernel);
        let row = report.entry(kernel.to_string()).or_default();
        for (name, measure) in algebras {
            row.insert(name.to_string(), measure(kernel, &options, &cases)?);
        }
    }
    Ok(report)
}

/// The algebras of `report`, the workspace's three first (in [`ALGEBRAS`] order), then any other
/// in name order.
pub fn algebra_names(report: &Report) -> Vec<String> {
    let mut names: Vec<String> = ALGEBRAS.iter().map(|a| a.name().to_string()).collect();
    let others = report.values().flat_map(|row| row.keys()).filter(|n| !names.contains(n));
    let mut others: Vec<String> = others.cloned().collect();
    others.sort();
    others.dedup();
    names.extend(others);
    names.retain(|n| report.values().any(|row| row.contains_key(n)));
    names
}

fn cells(report: &Report, kernel: &str, backend: &str, f: impl Fn(&Entry) -> String) -> Vec<String> {
    algebra_names(report)
        .iter()
        .map(|a| {
            report
                .get(kernel)
                .and_then(|r| r.get(a))
                .and_then(|b| b.as_ref())
                .and_then(|b| b.get(backend))
                .map_or("—".to_string(), &f)
        })
        .collect()
}

/// A column's label from the algebra's name (upper case) and its place among the algebras.
type ColumnLabel = dyn Fn(&str, usize) -> String;

/// A table's header: `first` columns, then `label(name, k)` for each algebra, in `groups` runs.
fn header(report: &Report, first: &str, groups: &[&ColumnLabel]) -> String {
    let names: Vec<String> = algebra_names(report).iter().map(|n| n.to_uppercase()).collect();
    let mut columns = vec![first.to_string()];
    for label in groups {
        columns.extend(names.iter().enumerate().map(|(k, n)| label(n, k)));
    }
    let rule = vec!["---"; first.matches('|').count() + 1 + columns.len() - 1].join("|");
    format!("| {} |\n|{rule}|\n", columns.join(" | "))
}

/// The cost table: operations `mul / add / sqrt / trig` and median ns per algebra.
pub fn cost_table(report: &Report) -> String {
    let ops = |n: &str, k: usize| if k == 0 { format!("{n} mul / add / sqrt / trig") } else { n.to_string() };
    let mut out = header(report, "kernel | backend", &[&ops, &|n, _| format!("{n} ns")]);
    for kernel in report.keys() {
        for backend in Backend::ALL.map(Backend::name) {
            let ops = cells(report, kernel, backend, |e| format!("{} / {} / {} / {}", e.mul, e.add, e.sqrt, e.trig));
            let ns = cells(report, kernel, backend, |e| format!("{:.0}", e.ns));
            let _ = writeln!(out, "| {kernel} | {backend} | {} | {} |", ops.join(" | "), ns.join(" | "));
        }
    }
    out
}

/// The precision table: the largest relative error against double-double (and its case), and
/// `f32` against `f64`.
pub fn precision_table(report: &Report) -> String {
    let f64_label = |n: &str, k: usize| if k == 0 { format!("{n} f64 error (worst case)") } else { n.to_string() };
    let f32_label = |n: &str, k: usize| if k == 0 { format!("{n} f32 error") } else { format!("{n} f32") };
    let mut out = header(report, "kernel | backend", &[&f64_label, &f32_label]);
    for kernel in KINEMATIC_KERNELS {
        for backend in Backend::ALL.map(Backend::name) {
            let f64_error = cells(report, kernel, backend, |e| match (&e.max_rel_error, &e.worst_case) {
                (Some(x), Some(c)) => format!("{x:.1e} ({c})"),
                _ => "—".into(),
            });
            let f32_error = cells(report, kernel, backend, |e| match e.f32_rel_error {
                Some(x) => format!("{x:.1e}"),
                None => "refused".into(),
            });
            let _ = writeln!(out, "| {kernel} | {backend} | {} | {} |", f64_error.join(" | "), f32_error.join(" | "));
        }
    }
    out
}

/// The per-case error of the CDTS kernel, each algebra and backend: where precision differs.
pub fn case_table(report: &Report, kernel: &str) -> String {
    let mut out = header(report, &format!("{kernel}: case | backend"), &[&|n, _| n.to_string()]);
    for case in CASE_NAMES {
        for backend in Backend::ALL.map(Backend::name) {
            let e = cells(report, kernel, backend, |e| e.errors.get(case).map_or("—".into(), |x| format!("{x:.1e}")));
            let _ = writeln!(out, "| {case} | {backend} | {} |", e.join(" | "));
        }
    }
    out
}

/// The whole text report: cost, precision, the CDTS's hard cases, and the expressiveness table.
pub fn text(report: &Report, samples: usize) -> Result<String, String> {
    let mut out = String::from("Cost (operations counted by running the code; medians of this run)\n\n");
    out += &cost_table(report);
    out += "\nPrecision (largest ‖y − y_ref‖∞ / ‖y_ref‖∞ against double-double; f32 against f64)\n\n";
    out += &precision_table(report);
    out += "\nThe CDTS at each case\n\n";
    out += &case_table(report, "cdts");
    out += "\nExpressiveness (which task each algebra expresses, and whether the formulations agree)\n\n";
    out += &crate::tasks_report::run(samples)?;
    Ok(out)
}

/// Checks used by tests and the README: the count of one entry.
pub fn entry<'a>(report: &'a Report, kernel: &str, algebra: Algebra, backend: Backend) -> Option<&'a Entry> {
    report.get(kernel)?.get(algebra.name())?.as_ref()?.get(backend.name())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reference_sees_a_cancellation() {
        // (1 + 1e-10) - 1 in f64 keeps 6 digits: double-double shows the loss.
        let f = |one: f64| (one + 1e-10) - one;
        let y = [f(1.0)];
        let dd = DoubleDouble::from(1.0);
        let reference = [(dd + DoubleDouble::from(1e-10)) - dd];
        let e = relative_error(&y, &reference);
        assert!(e > 1e-8 && e < 1e-5, "{e:e}");
        assert_eq!(relative_error(&[0.5_f64], &[DoubleDouble::from(0.5)]), 0.0);
    }

    #[test]
    fn counted_kernels_compute_the_f64_numbers_bit_for_bit() {
        // So that the counts are the counts of the very computation that is timed.
        let case = bench_case().unwrap();
        fn check<C: Compared>(case: &Case) {
            for kernel in KINEMATIC_KERNELS {
                for backend in Backend::ALL {
                    let Ok(y) = outputs::<C, f64>(kernel, case, backend) else { continue };
                    let c = outputs::<C, Counted>(kernel, case, backend).unwrap();
                    assert!(y.iter().zip(&c).all(|(a, b)| a.to_bits() == b.0.to_bits()), "{kernel} {}", C::NAME);
                    assert_eq!(y.len(), c.len());
                }
            }
        }
        check::<DqCompared>(&case);
        check::<CgaCompared>(&case);
        check::<PgaCompared>(&case);
    }
}
