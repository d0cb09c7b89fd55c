//! `cdts compare`: the schema of its JSON, operation counts that differ exactly where the
//! formulas differ, errors against double-double at working precision, and a reference that
//! would see a loss of precision.

use cdts::compare::kernels::KINEMATIC_KERNELS;
use cdts::compare::{self, entry, Report, ALGEBRAS, SOLVE_KERNELS};
use cdts_algebra::counted::Counted;
use cdts_algebra::{Backend, LogConvention, MotorAlgebra, RigidMotion, Scalar};
use cdts_api::registry::Algebra;
use cdts_api::tasks::{motor_expression, motor_task, MotorTasks, TaskBuildError, TaskKind, TaskSpec};
use cdts_conformal::ConformalBackend;
use cdts_core::space::{CdtsBackend, CdtsState};
use cdts_core::tasks::BoxedResidual;
use std::process::Command;
use std::sync::OnceLock;
use std::time::Duration;

/// An algebra of this crate, outside the workspace's list: the dual quaternions behind a type of
/// its own, every operation delegated, so that each of its entries must equal DQ's.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Wrapped<T: Scalar>(cdts_dq::DualQuaternion<T>);

type Dq<T> = cdts_dq::DualQuaternion<T>;

impl<T: Scalar> RigidMotion for Wrapped<T> {
    type Scalar = T;
    type Coefficients = cdts_algebra::Coefficients<T>;
    const NAME: &'static str = "twin";
    const BASIS: &'static [&'static str] = Dq::<T>::BASIS;
    const GENERATOR_BASIS: [&'static str; 6] = Dq::<T>::GENERATOR_BASIS;
    const GENERATOR_CHART: cdts_algebra::Chart<6> = Dq::<T>::GENERATOR_CHART;
    fn from_coefficients(c: &cdts_algebra::Coefficients<T>) -> Self {
        Wrapped(Dq::from_coefficients(c))
    }
    fn coefficients(&self) -> cdts_algebra::Coefficients<T> {
        self.0.coefficients()
    }
    fn compose(&self, rhs: &Self) -> Self {
        Wrapped(self.0.compose(&rhs.0))
    }
    fn reverse(&self) -> Self {
        Wrapped(self.0.reverse())
    }
    fn translation(&self) -> nalgebra::Vector3<T> {
        self.0.translation()
    }
    fn translation_rate(&self, rate: &Self) -> nalgebra::Vector3<T> {
        self.0.translation_rate(&rate.0)
    }
    fn hemisphere(&self) -> T {
        self.0.hemisphere()
    }
    fn exp(g: &cdts_algebra::Generator<T>, c: LogConvention) -> Self {
        Wrapped(Dq::exp(g, c))
    }
    fn exp_with_jacobian(g: &cdts_algebra::Generator<T>, c: LogConvention) -> (Self, cdts_algebra::ExpJacobian<T>) {
        let (m, j) = Dq::exp_with_jacobian(g, c);
        (Wrapped(m), j)
    }
    fn log(&self, c: LogConvention) -> Result<cdts_algebra::Generator<T>, cdts_algebra::AlgebraError> {
        self.0.log(c)
    }
    fn log_with_jacobian_unchecked(&self, c: LogConvention) -> cdts_algebra::LogWithJacobian<T> {
        self.0.log_with_jacobian_unchecked(c)
    }
    cdts_algebra::blade_motion!(T);
}

impl<T: Scalar> MotorAlgebra for Wrapped<T> {
    const CHART: cdts_algebra::Chart<8> = Dq::<T>::CHART;
    const PRODUCTS: cdts_algebra::sparse::BladeProducts = Dq::<T>::PRODUCTS;
    fn twist_of(line: &Self) -> nalgebra::SVector<T, 6> {
        Dq::twist_of(&line.0)
    }
}

/// Its tasks: the formulations every motor algebra has.
impl<T: Scalar> MotorTasks for Wrapped<T> {
    fn expression(kind: TaskKind) -> Result<&'static str, &'static str> {
        motor_expression(kind)
    }
    fn own<B: CdtsBackend>(spec: &TaskSpec) -> Result<Option<BoxedResidual<CdtsState<Self, B>>>, TaskBuildError> {
        motor_task::<Self, CdtsState<Self, B>>(spec)
    }
}

/// It in the comparison, through the library's generic kernels and solves.
struct Twin;

impl compare::Compared for Twin {
    const NAME: &'static str = "twin";
    fn instance<T: Scalar, B: ConformalBackend>(
        kernel: &str,
        cell: &compare::kernels::Workcell,
    ) -> Option<Box<dyn compare::kernels::Instance<T>>> {
        compare::kernels::motor_kernel::<Wrapped<T>, B>(kernel, cell)
    }
    fn solve<B: ConformalBackend>(
        kernel: &str,
        budget: Duration,
    ) -> Result<Option<compare::solves::SolveMeasure>, String> {
        compare::solves::motor_solve::<Wrapped<f64>, Wrapped<Counted>, B>(kernel, budget)
    }
}

/// The report of the three algebras and [`Twin`], by `compare::run_with`.
fn report() -> &'static Report {
    static REPORT: OnceLock<Report> = OnceLock::new();
    REPORT.get_or_init(|| {
        let options = compare::Options { budget: Duration::from_millis(1), samples: 2 };
        let mut algebras = compare::builtin();
        algebras.push(compare::measurer::<Twin>());
        compare::run_with(options, &algebras, |_| ()).expect("cdts compare runs")
    })
}

#[test]
fn an_algebra_plugged_in_is_measured_by_the_same_code() {
    let r = report();
    for (kernel, row) in r {
        let strip = |e: &Option<std::collections::BTreeMap<String, compare::Entry>>| {
            e.as_ref().map(|b| b.iter().map(|(k, e)| (k.clone(), e.mul, e.add, e.max_rel_error)).collect::<Vec<_>>())
        };
        assert_eq!(strip(&row["twin"]), strip(&row["dq"]), "{kernel}");
    }
    assert_eq!(compare::algebra_names(r), ["dq", "cga", "pga", "twin"]);
    let header = compare::cost_table(r).lines().next().unwrap().to_string();
    assert_eq!(
        header,
        "| kernel | backend | DQ mul / add / sqrt / trig | CGA | PGA | TWIN | DQ ns | CGA ns | PGA ns | TWIN ns |"
    );
    assert!(compare::chart::svg(r).contains("\nTWIN\n"), "the legend names the plugged-in algebra");
}

#[test]
fn every_kernel_algebra_and_backend_is_in_the_report() {
    let r = report();
    for kernel in KINEMATIC_KERNELS.iter().chain(&SOLVE_KERNELS) {
        for algebra in ALGEBRAS {
            let conformal_only = ["pointpair", "task_reach_point", "task_reach_sphere", "ik_reach_point"];
            let expressed = algebra == Algebra::Cga || !conformal_only.contains(kernel);
            for backend in Backend::ALL {
                let e = entry(r, kernel, algebra, backend);
                assert_eq!(e.is_some(), expressed, "{kernel} {algebra} {backend:?}");
                if let Some(e) = e {
                    assert!(e.mul > 0 && e.add > 0 && e.ns > 0.0, "{kernel} {algebra} {backend:?}: {e:?}");
                }
            }
        }
    }
}

#[test]
fn counts_differ_between_algebras_where_their_formulas_differ() {
    let r = report();
    let mul = |k, a, b| entry(r, k, a, b).map(|e| e.mul);
    // Native kinematics: each algebra's own blade table, the same shape in all three (a one-blade
    // factor reaches as many blades in each), so the sparse passes cost the same.
    for kernel in ["fk", "jacobian"] {
        let [dq, cga, pga] = ALGEBRAS.map(|a| mul(kernel, a, Backend::Native));
        assert!(dq == cga && cga == pga, "{kernel}: {dq:?} {cga:?} {pga:?}");
    }
    // Native CDTS: each algebra's own exp and log; the counts differ.
    for kernel in ["cdts", "cdts_screw", "mpc_step"] {
        let [dq, cga, pga] = ALGEBRAS.map(|a| mul(kernel, a, Backend::Native));
        assert!(dq != cga && dq != pga && cga != pga, "{kernel}: {dq:?} {cga:?} {pga:?}");
    }
    // Canonical: one chart, one formula for all three: the same counts.
    for kernel in ["fk", "jacobian", "cdts", "cdts_screw"] {
        let [dq, cga, pga] = ALGEBRAS.map(|a| mul(kernel, a, Backend::Canonical));
        assert!(dq == cga && cga == pga, "{kernel}: {dq:?} {cga:?} {pga:?}");
    }
    // A motor-target solve: the same formula up to the algebras' generator charts (CGA's generator
    // is twice DQ's): within 1 %.
    let counts = ALGEBRAS.map(|a| mul("ik_reach_pose", a, Backend::Canonical).unwrap());
    let (lo, hi) = (counts.iter().min().unwrap(), counts.iter().max().unwrap());
    assert!(hi - lo <= lo / 100, "{counts:?}");
    // Each algebra's own task formulations: CGA's point-on-plane wedge and PGA's incidence are
    // not DQ's dot product.
    let [dq, cga, pga] = ALGEBRAS.map(|a| mul("task_point_on_plane", a, Backend::Canonical));
    assert!(dq != cga && dq != pga && cga != pga, "{dq:?} {cga:?} {pga:?}");
}

#[test]
fn f64_kernels_agree_with_double_double_to_working_precision_and_f32_is_f32() {
    let r = report();
    for kernel in KINEMATIC_KERNELS {
        for algebra in ALGEBRAS {
            for backend in Backend::ALL {
                let Some(e) = entry(r, kernel, algebra, backend) else { continue };
                let err = e.max_rel_error.expect("measured");
                assert!(err > 0.0 && err < 1e-13, "{kernel} {algebra} {backend:?}: {err:e}");
                // Every hard case was measured.
                assert_eq!(e.errors.len(), compare::cases::CASE_NAMES.len(), "{kernel}");
                let f32_err = e.f32_rel_error.expect("f32 evaluated");
                assert!(f32_err > 1e-9 && f32_err < 1e-4, "{kernel} {algebra} {backend:?}: f32 {f32_err:e}");
            }
        }
    }
}

#[test]
fn the_cli_prints_the_schema() {
    let out = Command::new(env!("CARGO_BIN_EXE_cdts"))
        .args(["compare", "--json", "--millis", "1", "--samples", "1"])
        .output()
        .expect("runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    for kernel in ["fk", "jacobian", "cdts", "pointpair", "mpc_step"] {
        let cga = &v[kernel]["cga"];
        for backend in ["native", "canonical"] {
            for field in ["mul", "add", "sqrt", "trig", "ns"] {
                assert!(cga[backend][field].is_number(), "{kernel} cga {backend} {field}: {}", cga[backend]);
            }
        }
    }
    assert!(v["fk"]["dq"]["native"]["max_rel_error"].is_number());
    assert!(v["mpc_step"]["dq"]["native"]["max_rel_error"].is_null(), "the solvers are f64 code");
    assert!(v["pointpair"]["dq"].is_null() && v["pointpair"]["pga"].is_null(), "no point pair outside CGA");
    let bad = Command::new(env!("CARGO_BIN_EXE_cdts")).args(["compare", "--samples", "0"]).output().expect("runs");
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("--samples"));
}
