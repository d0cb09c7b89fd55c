//! `cdts compare` as a command any program can run on its own list of algebras: the workspace's
//! `cdts compare`, and a crate that plugs in a representation from outside (its `main` is one
//! call to [`main_with`]).

use super::{Measurer, Options};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

/// The options of `cdts compare`.
#[derive(clap::Args, Clone, Debug)]
pub struct CompareArgs {
    /// Print one JSON object `{kernel: {algebra: {backend: {"mul", "add", "div", "sqrt",
    /// "trig", "ns", "max_rel_error", ...}}}}` (`null` where an algebra lacks the kernel).
    #[arg(long)]
    pub json: bool,
    /// Measurement time per kernel, algebra and backend, in milliseconds (1 to 60000).
    #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u64).range(1..=60_000))]
    pub millis: u64,
    /// Random configurations for the precision (and the expressiveness table), besides the
    /// hard cases (1 to 100000).
    #[arg(long, default_value_t = 32, value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..=crate::MAX_SAMPLES))]
    pub samples: usize,
    /// Also write `compare.json` (the report) and `compare.svg` (the chart of the operation
    /// counts) into this directory, from the same run.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Measures `algebras` ([`super::builtin`], and any plugged in) and writes the report to `out`
/// (JSON or text), and its files into `args.out`.
pub fn command(out: &mut dyn Write, args: &CompareArgs, algebras: &[(&'static str, Measurer)]) -> Result<(), String> {
    if let Some(dir) = &args.out {
        crate::files::check_output_dir(dir)?;
    }
    let options = Options { budget: std::time::Duration::from_millis(args.millis), samples: args.samples };
    let report = super::run_with(options, algebras, |k| eprintln!("cdts compare: {k}"))?;
    let json_text = serde_json::to_string(&report).map_err(|e| e.to_string())? + "\n";
    if let Some(dir) = &args.out {
        let write = |name: &str, text: &str| {
            let path = dir.join(name);
            std::fs::create_dir_all(dir)
                .and_then(|_| std::fs::write(&path, text))
                .map_err(|e| format!("cannot write {}: {e}", path.display()))
        };
        write("compare.json", &json_text)?;
        write("compare.svg", &super::chart::svg(&report))?;
    }
    let text = if args.json { json_text } else { super::text(&report, args.samples)? };
    out.write_all(text.as_bytes()).and_then(|_| out.flush()).map_err(|e| format!("cannot write the response: {e}"))
}

#[derive(clap::Parser, Debug)]
#[command(about = "The cost, precision and expressiveness of the algebras side by side")]
struct Program {
    #[command(subcommand)]
    command: Subcommand,
}

#[derive(clap::Subcommand, Debug)]
enum Subcommand {
    /// `cdts compare` on this program's algebras.
    Compare(CompareArgs),
}

/// A program's `main`: `<program> compare [--json] [--millis N] [--samples N] [--out DIR]` on
/// `algebras`, with `cdts compare`'s output and errors (a message on standard error and a
/// failure status).
pub fn main_with(algebras: &[(&'static str, Measurer)]) -> ExitCode {
    let program = <Program as clap::Parser>::parse();
    let Subcommand::Compare(args) = program.command;
    match command(&mut std::io::stdout().lock(), &args, algebras) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("compare: {e}");
            ExitCode::FAILURE
        }
    }
}
