//! `cargo xtask <task>`: the project's documented commands.
//!
//! - `package`: the model descriptions generated from the FMUs' declarations, release cdylibs
//!   of every FMU zipped to `target/fmu/<name>.fmu`, and the systems to `target/ssp/<name>.ssp`.
//! - `setup`: the Python virtual environment `.venv` with the pinned test requirements and
//!   rust-fmi's `fmi-sim` in `target/tools/bin`.
//! - `demo`: the main job (package, then the closed-loop hover fault demonstration and the
//!   fault scenarios' metrics).
//! - `reproduce`: the study's estimation tables with the thesis mode (out/reproduction).
//! - `test`: everything CI runs (system packages, format, lints, the main job's dependency
//!   closure, Rust tests, Python tests).

mod closure;
mod docs;
mod generate;
mod package;
mod python;
mod system;
mod tasks;
mod tools;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "cargo xtask", about = "The project's tasks")]
struct Cli {
    #[command(subcommand)]
    task: Task,
}

#[derive(Subcommand)]
enum Task {
    /// Build the FMUs into target/fmu/ and the systems into target/ssp/.
    Package,
    /// Create .venv (pinned Python requirements) and install fmi-sim.
    Setup,
    /// Package, then fly the closed-loop hover fault demonstration through cosim and the
    /// fault scenarios of every controller variant (results in out/demo).
    Demo {
        /// Output directory.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Fly the study's estimation grid with the estimator's thesis mode and write its tables
    /// beside the study's (out/reproduction).
    Reproduce {
        /// Hover, stack 150 only.
        #[arg(long)]
        quick: bool,
    },
    /// Format check, clippy, the main job's dependency closure, Rust and Python tests (what
    /// CI runs).
    Test {
        /// Skip the format and lint checks.
        #[arg(long)]
        quick: bool,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.task {
        Task::Package => tasks::package(),
        Task::Setup => tasks::setup(),
        Task::Demo { out } => tasks::demo(out),
        Task::Reproduce { quick } => tasks::reproduce(quick),
        Task::Test { quick } => tasks::test(quick),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}
