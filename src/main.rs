//! The `cdts` command-line program.

use cdts::eval::{self, Overrides};
use cdts::registry::Algebra;
use cdts_algebra::Backend;
use clap::{Parser, Subcommand, ValueEnum};
use std::process::ExitCode;

/// Dual-arm control in the cooperative dual-task space, in dual quaternions, conformal geometric
/// algebra and projective geometric algebra.
#[derive(Parser)]
#[command(name = "cdts", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Self-check of the motor algebras: bases, the CGA ↔ DQ and PGA ↔ DQ isomorphisms and each
    /// algebra's exp/log round trips on random motors, as a table.
    Algebra {
        /// Number of random motor pairs to check (1 to 100000).
        #[arg(long, default_value_t = 10_000, value_parser = samples_range())]
        samples: usize,
    },
    /// The paper's experiments (inverse kinematics, and plate balancing by MPC) on two built-in
    /// Pandas (the main job): prints a
    /// summary table and writes one JSON file and one SVG figure per experiment.
    Experiments {
        /// Output directory.
        #[arg(long, default_value = "results")]
        out: std::path::PathBuf,
        /// The plant of balance-plate.
        #[arg(long, value_enum, default_value_t = PlantArg::RigidBody)]
        plant: PlantArg,
        /// The backend of the kinematics, the CDTS and the tasks.
        #[arg(long, value_enum, default_value_t = BackendArg::Native)]
        backend: BackendArg,
        /// Only the experiments this algebra expresses (each still solved in every algebra that
        /// expresses it, and checked against them).
        #[arg(long, value_enum)]
        algebra: Option<Algebra>,
        /// Also write each figure as a PNG, `<name>.chart.png` (for papers; the SVG is always
        /// written).
        #[arg(long)]
        png: bool,
        /// Experiments to run (default: all): reach-point, reach-circle, align-axes,
        /// absolute-axis, reach-plane, balance-plate, three-arm-circle, four-arm-sphere,
        /// three-arm-mean, cross-arms.
        names: Vec<String>,
    },
    /// Quick benchmark of every kernel for each algebra (cga, dq, pga; medians in ns): fk, jacobian,
    /// geometric_jacobian, cdts, cdts_screw, pointpair, ik_reach_point, mpc_step, rnea,
    /// forward_dynamics. The criterion benches (`cargo bench`) are the detailed tool.
    Bench {
        /// Print one JSON object (`{"fk": {"cga": ns, "dq": ns, "pga": ns}, ...}`) instead of a table.
        #[arg(long)]
        json: bool,
        /// Measurement time per kernel and algebra, in milliseconds (1 to 60000).
        #[arg(long, default_value_t = 300, value_parser = clap::value_parser!(u64).range(1..=60_000))]
        millis: u64,
        /// The backend measured; `all` measures both in one process, in interleaved rounds
        /// (best of `--rounds`), with the native/canonical ratios.
        #[arg(long, value_enum, default_value_t = BenchBackendArg::Native)]
        backend: BenchBackendArg,
        /// With `--backend all`: the interleaved rounds (1 to 100).
        #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u64).range(1..=100))]
        rounds: u64,
    },
    /// The cost, precision and expressiveness of DQ-, CGA- and PGA-CDTS side by side: per kernel
    /// (fk, jacobian, cdts, cdts_screw, pointpair, every task, ik_reach_pose, ik_reach_point,
    /// mpc_step), algebra and backend, the operations counted by running the code, the median
    /// time, the largest relative error against double-double (random and hard configurations)
    /// and of f32 against f64; then the expressiveness table of `cdts tasks`.
    Compare(cdts::compare::command::CompareArgs),
    /// Rigid-body dynamics as a batch: reads {"robot", "gravity", "samples": [{"q", "v", "a",
    /// "tau"}]} on stdin and writes RNEA torques, mass matrices, gravity torques and forward
    /// dynamics accelerations as JSON on stdout.
    Dynamics {
        /// Overrides the request's "backend" (of the kinematics pass under the dynamics).
        #[arg(long, value_enum)]
        backend: Option<BackendArg>,
    },
    /// The 3-D page of a result file: reads RESULT.json (its "view", as `cdts experiments`
    /// writes it; at most 512 MiB) and writes one self-contained HTML page that opens offline,
    /// each scene thinned to 400 frames.
    View {
        /// The result file (`-` for standard input).
        result: std::path::PathBuf,
        /// The page to write (default: RESULT with the extension .html; standard output when
        /// the result comes from standard input). Never the result itself.
        #[arg(long)]
        out: Option<std::path::PathBuf>,
    },
    /// The JSON Schema (draft 2020-12) of a batch interface's request and response, derived from
    /// their types: `{"request": ..., "response": ...}`.
    Schema {
        /// The interface.
        #[arg(value_parser = clap::builder::PossibleValuesParser::new(cdts::schema::NAMES))]
        name: String,
    },
    /// Which task each algebra expresses, and whether the CGA, DQ and PGA formulations have the
    /// same solutions (measured at random configurations of the built-in workcell), as a table.
    Tasks {
        /// Number of random configurations (1 to 100000).
        #[arg(long, default_value_t = 1000, value_parser = samples_range())]
        samples: usize,
    },
    /// Batch evaluation: reads one JSON request on stdin (algebra, log, robot, ee_frame, bases,
    /// configurations) and writes the motors, analytic Jacobians and homogeneous matrices of
    /// both arms and of the cooperative dual-task space as one JSON response on stdout.
    Eval {
        /// Overrides the request's "algebra".
        #[arg(long, value_enum)]
        algebra: Option<Algebra>,
        /// Overrides the request's "log" (exp/log convention of the absolute motor).
        #[arg(long, value_enum)]
        log: Option<LogArg>,
        /// Overrides the request's "backend".
        #[arg(long, value_enum)]
        backend: Option<BackendArg>,
    },
}

/// The bound of every `--samples`: a report over more random configurations says nothing more,
/// and the run's time and memory stay bounded.
use cdts::MAX_SAMPLES;

fn samples_range() -> clap::builder::RangedU64ValueParser<usize> {
    clap::builder::RangedU64ValueParser::<usize>::new().range(1..=MAX_SAMPLES)
}

/// Which computation answers: each algebra's own operations, or the canonical chart.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum BackendArg {
    /// Each algebra in its own terms: its product, exp and log.
    Native,
    /// Every algebra mapped onto the unit dual quaternion: the fast kernel.
    Canonical,
}

impl From<BackendArg> for cdts_algebra::Backend {
    fn from(b: BackendArg) -> Self {
        match b {
            BackendArg::Native => cdts_algebra::Backend::Native,
            BackendArg::Canonical => cdts_algebra::Backend::Canonical,
        }
    }
}

/// The backends `cdts bench` measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum BenchBackendArg {
    /// Each algebra in its own terms.
    Native,
    /// The canonical chart.
    Canonical,
    /// Both, in interleaved rounds, with their ratios.
    All,
}

#[derive(Clone, Copy, ValueEnum)]
enum PlantArg {
    /// Both arms and the plate welded to their hands, one closed chain under computed torque at 1 kHz.
    RigidBody,
    /// The joint-space double integrator.
    DoubleIntegrator,
}

#[derive(Clone, Copy, ValueEnum)]
enum LogArg {
    Decoupled,
    Screw,
}

fn overrides(algebra: Option<Algebra>, log: Option<LogArg>, backend: Option<BackendArg>) -> Overrides {
    Overrides {
        algebra,
        log: log.map(|l| match l {
            LogArg::Decoupled => cdts_algebra::LogConvention::Decoupled,
            LogArg::Screw => cdts_algebra::LogConvention::Screw,
        }),
        backend: backend.map(Into::into),
    }
}

/// Whether standard output is open. A program started with file descriptor 1 closed finds it
/// reopened by the Rust runtime on `/dev/null`, read-write, and its writes succeed into nothing;
/// a user's `> /dev/null` opens it write-only. So: `/dev/null` opened read-write means closed.
#[cfg(unix)]
fn stdout_is_open() -> bool {
    // SAFETY: fcntl and fstat only read the state of descriptor 1 into a local struct.
    unsafe {
        let flags = libc::fcntl(1, libc::F_GETFL);
        if flags < 0 {
            return false;
        }
        let (mut fd1, mut null) = (std::mem::zeroed::<libc::stat>(), std::mem::zeroed::<libc::stat>());
        let is_null = libc::fstat(1, &mut fd1) == 0
            && libc::stat(c"/dev/null".as_ptr(), &mut null) == 0
            && (fd1.st_mode & libc::S_IFMT) == libc::S_IFCHR
            && fd1.st_rdev == null.st_rdev;
        !(is_null && flags & libc::O_ACCMODE == libc::O_RDWR)
    }
}

#[cfg(not(unix))]
fn stdout_is_open() -> bool {
    true
}

/// Runs `command`, whose output goes to stdout; any failure, including one to write, is one
/// line `cdts NAME: why` on stderr and a non-zero exit.
fn report(name: &str, command: impl FnOnce(&mut dyn std::io::Write) -> Result<(), String>) -> ExitCode {
    if !stdout_is_open() {
        eprintln!("cdts {name}: cannot write the response: standard output is closed");
        return ExitCode::FAILURE;
    }
    let mut out = std::io::stdout().lock();
    match command(&mut out) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cdts {name}: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Writes a finished text to `out`.
fn emit(out: &mut dyn std::io::Write, text: &str) -> Result<(), String> {
    out.write_all(text.as_bytes()).and_then(|_| out.flush()).map_err(|e| format!("cannot write the response: {e}"))
}

/// `cdts view`: the result's 3-D page, next to it (`.html`), at `out`, or to standard output.
fn view(
    stdout: &mut dyn std::io::Write,
    result: &std::path::Path,
    out: Option<std::path::PathBuf>,
) -> Result<(), String> {
    use cdts::files::{self, Source};
    let source = Source::of(result);
    // Standard input has no name to put `.html` on: its page goes to standard output.
    let target = out.or_else(|| match &source {
        Source::Stdin => None,
        Source::File(p) => Some(p.with_extension("html")),
    });
    if let Some(path) = &target {
        files::check_output_file(path)?;
        if files::same_file(path, result) {
            return Err(format!("{} is the result itself: name another page with --out", path.display()));
        }
    }
    let result = files::read_result(&source)?;
    let page = cdts_view::page_of_view(result.view, &cdts_view::built_in_meshes)
        .map_err(|e| format!("{}: {e}", source.name()))?;
    match target {
        Some(path) => {
            std::fs::write(&path, page).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
            eprintln!("cdts view: {}", path.display());
            Ok(())
        }
        None => emit(stdout, &page),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Algebra { samples } => {
            report("algebra", |out| emit(out, &cdts::algebra_report::run(samples).map_err(|e| e.to_string())?))
        }
        Command::Experiments { out, plant, backend, algebra, png, names } => {
            let plant = match plant {
                PlantArg::RigidBody => cdts::experiments::balance::PlantKind::RigidBody,
                PlantArg::DoubleIntegrator => cdts::experiments::balance::PlantKind::DoubleIntegrator,
            };
            report("experiments", |stdout| {
                let results = cdts::experiments::run(
                    &names,
                    &out,
                    plant,
                    backend.into(),
                    algebra.map(Algebra::name),
                    png,
                    |line| eprintln!("cdts experiments: {line}"),
                )
                .map_err(|e| e.to_string())?;
                emit(stdout, &cdts::experiments::summary(&results))?;
                match results.iter().all(|e| e.passed()) {
                    true => Ok(()),
                    false => Err("some checks failed (see the table)".into()),
                }
            })
        }
        Command::Bench { json, millis, backend, rounds } => report("bench", |out| {
            let budget = std::time::Duration::from_millis(millis);
            let single = |b: Backend| cdts::bench::run(budget, b);
            let text = match (backend, json) {
                (BenchBackendArg::All, true) => {
                    serde_json::to_string(&cdts::bench::run_both(budget, rounds as usize)?)
                        .map_err(|e| e.to_string())?
                        + "\n"
                }
                (BenchBackendArg::All, false) => {
                    cdts::bench::both_table(&cdts::bench::run_both(budget, rounds as usize)?)
                }
                (BenchBackendArg::Native, true) => {
                    serde_json::to_string(&single(Backend::Native)?).map_err(|e| e.to_string())? + "\n"
                }
                (BenchBackendArg::Canonical, true) => {
                    serde_json::to_string(&single(Backend::Canonical)?).map_err(|e| e.to_string())? + "\n"
                }
                (BenchBackendArg::Native, false) => cdts::bench::table(&single(Backend::Native)?),
                (BenchBackendArg::Canonical, false) => cdts::bench::table(&single(Backend::Canonical)?),
            };
            emit(out, &text)
        }),
        Command::Compare(args) => {
            report("compare", |out| cdts::compare::command::command(out, &args, &cdts::compare::builtin()))
        }
        Command::Dynamics { backend } => report("dynamics", |out| {
            cdts::dynamics_cli::run(std::io::stdin().lock(), out, backend.map(Into::into)).map_err(|e| e.to_string())
        }),
        Command::View { result, out } => report("view", |stdout| view(stdout, &result, out)),
        Command::Schema { name } => report("schema", |out| {
            let schema = cdts::schema::of(&name)?;
            emit(out, &(serde_json::to_string_pretty(&schema).map_err(|e| e.to_string())? + "\n"))
        }),
        Command::Tasks { samples } => {
            report("tasks", |out| emit(out, &cdts::tasks_report::run(samples).map_err(|e| e.to_string())?))
        }
        Command::Eval { algebra, log, backend } => report("eval", |out| {
            eval::run(std::io::stdin().lock(), out, overrides(algebra, log, backend)).map_err(|e| e.to_string())
        }),
    }
}
