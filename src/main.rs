//! The `cdts` command-line program.

use clap::{Parser, Subcommand};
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
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Algebra { samples } => match cdts::algebra_report::run(samples) {
            Ok(report) => {
                print!("{report}");
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("cdts algebra: {e}");
                ExitCode::FAILURE
            }
        },
    }
}
