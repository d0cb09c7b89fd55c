//! The `cdts` command-line program.

use cdts::eval::{self, AlgebraName, Overrides};
use clap::{Parser, Subcommand, ValueEnum};
use std::io::Read as _;
use std::process::ExitCode;

/// Dual-arm control in the cooperative dual-task space, in dual quaternions and conformal
/// geometric algebra.
#[derive(Parser)]
#[command(name = "cdts", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Self-check of the motor algebras: bases, the CGA ↔ DQ isomorphism and exp/log round
    /// trips on random motors, as a table.
    Algebra {
        /// Number of random motor pairs to check.
        #[arg(long, default_value_t = 10_000)]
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
        /// Experiments to run (default: all): reach-point, reach-circle, align-axes,
        /// absolute-axis, reach-plane, balance-plate.
        names: Vec<String>,
    },
    /// Quick benchmark of every kernel for both algebras (medians in ns): fk, jacobian,
    /// geometric_jacobian, cdts, cdts_screw, pointpair, ik_reach_point, mpc_step, rnea,
    /// forward_dynamics. The criterion benches (`cargo bench`) are the detailed tool.
    Bench {
        /// Print one JSON object (`{"fk": {"cga": ns, "dq": ns}, ...}`) instead of a table.
        #[arg(long)]
        json: bool,
        /// Measurement time per kernel and algebra, in milliseconds.
        #[arg(long, default_value_t = 300)]
        millis: u64,
    },
    /// Rigid-body dynamics as a batch: reads {"robot", "gravity", "samples": [{"q", "v", "a",
    /// "tau"}]} on stdin and writes RNEA torques, mass matrices, gravity torques and forward
    /// dynamics accelerations as JSON on stdout.
    Dynamics,
    /// Which task each algebra expresses, and whether the CGA and DQ formulations have the
    /// same solutions (measured at random configurations of the built-in workcell), as a table.
    Tasks {
        /// Number of random configurations.
        #[arg(long, default_value_t = 1000)]
        samples: usize,
    },
    /// Batch evaluation: reads one JSON request on stdin (algebra, log, robot, ee_frame, bases,
    /// configurations) and writes the motors, analytic Jacobians and homogeneous matrices of
    /// both arms and of the cooperative dual-task space as one JSON response on stdout.
    Eval {
        /// Overrides the request's "algebra".
        #[arg(long, value_enum)]
        algebra: Option<AlgebraArg>,
        /// Overrides the request's "log" (exp/log convention of the absolute motor).
        #[arg(long, value_enum)]
        log: Option<LogArg>,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum PlantArg {
    /// Rigid-body dynamics with computed-torque control at 1 kHz.
    RigidBody,
    /// The joint-space double integrator.
    DoubleIntegrator,
}

#[derive(Clone, Copy, ValueEnum)]
enum AlgebraArg {
    Cga,
    Dq,
}

#[derive(Clone, Copy, ValueEnum)]
enum LogArg {
    Decoupled,
    Screw,
}

fn run_eval(algebra: Option<AlgebraArg>, log: Option<LogArg>) -> Result<String, String> {
    let overrides = Overrides {
        algebra: algebra.map(|a| match a {
            AlgebraArg::Cga => AlgebraName::Cga,
            AlgebraArg::Dq => AlgebraName::Dq,
        }),
        log: log.map(|l| match l {
            LogArg::Decoupled => cdts_algebra::LogConvention::Decoupled,
            LogArg::Screw => cdts_algebra::LogConvention::Screw,
        }),
    };
    let mut input = String::new();
    std::io::stdin().read_to_string(&mut input).map_err(|e| format!("cannot read stdin: {e}"))?;
    eval::run(&input, overrides).map_err(|e| e.to_string())
}

/// Writes to stdout without panicking on a closed pipe (`cdts eval | head`).
fn emit(text: &str) -> ExitCode {
    use std::io::Write as _;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(_) => ExitCode::FAILURE,
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Algebra { samples } => match cdts::algebra_report::run(samples) {
            Ok(report) => emit(&report),
            Err(e) => {
                eprintln!("cdts algebra: {e}");
                ExitCode::FAILURE
            }
        },
        Command::Experiments { out, plant, names } => {
            let plant = match plant {
                PlantArg::RigidBody => cdts::experiments::balance::PlantKind::RigidBody,
                PlantArg::DoubleIntegrator => cdts::experiments::balance::PlantKind::DoubleIntegrator,
            };
            match cdts::experiments::run(&names, &out, plant, |line| eprintln!("cdts experiments: {line}")) {
                Ok(results) => {
                    let written = emit(&cdts::experiments::summary(&results));
                    if results.iter().all(|e| e.passed()) {
                        written
                    } else {
                        eprintln!("cdts experiments: some checks failed (see the table)");
                        ExitCode::FAILURE
                    }
                }
                Err(e) => {
                    eprintln!("cdts experiments: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        Command::Bench { json, millis } => match cdts::bench::run(std::time::Duration::from_millis(millis.max(1))) {
            Ok(report) => {
                let text = if json {
                    serde_json::to_string(&report)
                        .map(|t| t + "\n")
                        .unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}\n"))
                } else {
                    cdts::bench::table(&report)
                };
                emit(&text)
            }
            Err(e) => {
                eprintln!("cdts bench: {e}");
                ExitCode::FAILURE
            }
        },
        Command::Dynamics => {
            let mut input = String::new();
            let result = std::io::stdin()
                .read_to_string(&mut input)
                .map_err(|e| format!("cannot read stdin: {e}"))
                .and_then(|_| cdts::dynamics_cli::run(&input).map_err(|e| e.to_string()));
            match result {
                Ok(response) => emit(&format!("{response}\n")),
                Err(e) => {
                    eprintln!("cdts dynamics: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        Command::Tasks { samples } => match cdts::tasks_report::run(samples) {
            Ok(report) => emit(&report),
            Err(e) => {
                eprintln!("cdts tasks: {e}");
                ExitCode::FAILURE
            }
        },
        Command::Eval { algebra, log } => match run_eval(algebra, log) {
            Ok(response) => emit(&format!("{response}\n")),
            Err(e) => {
                eprintln!("cdts eval: {e}");
                ExitCode::FAILURE
            }
        },
    }
}
