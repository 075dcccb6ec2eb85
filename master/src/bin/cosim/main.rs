//! `cosim`: run, check and inspect FMI 2.0 co-simulations described by SSP 1.0 files.
//!
//! Exit codes: 0 done, 2 usage error, 3 invalid input (FMU, system, scenario), 4 the run
//! failed or stopped early (results up to that point are written), 5 results could not be
//! written.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use master::engine::{RunOptions, Simulation};
use master::error::CosimError;
use master::scenario::{Algorithm, Scenario};
use master::system::ResolvedSystem;

/// `println!` that ignores a closed stdout (`cosim ... | head` must not panic).
macro_rules! say {
    ($($arg:tt)*) => {{
        let _ = std::io::Write::write_fmt(&mut std::io::stdout(), format_args!("{}\n", format_args!($($arg)*)));
    }};
}

/// `eprintln!` that ignores a closed stderr.
macro_rules! warn {
    ($($arg:tt)*) => {{
        let _ = std::io::Write::write_fmt(&mut std::io::stderr(), format_args!("{}\n", format_args!($($arg)*)));
    }};
}

mod inspect;
mod progress;
mod run;

#[derive(Parser)]
#[command(
    name = "cosim",
    version,
    about = "FMI 2.0 co-simulation of SSP 1.0 systems"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a system and write results.csv, summary.json and the scenario's plots.
    Run {
        /// The system: an .ssp archive or a SystemStructure.ssd beside its FMUs.
        system: PathBuf,
        /// A scenario (TOML).
        #[arg(long)]
        scenario: Option<PathBuf>,
        /// Output directory.
        #[arg(long, default_value = "out/cosim")]
        out: PathBuf,
        /// Co-simulation algorithm.
        #[arg(long, value_parser = parse_algorithm)]
        algorithm: Option<Algorithm>,
        /// Communication step (s).
        #[arg(long)]
        step: Option<f64>,
        /// Stop time (s).
        #[arg(long)]
        stop: Option<f64>,
        /// Directories to look for FMUs the system does not carry.
        #[arg(long = "fmus")]
        fmus: Vec<PathBuf>,
        /// Ask the FMUs for debug logging.
        #[arg(long)]
        fmu_logging: bool,
        /// No progress display.
        #[arg(long)]
        quiet: bool,
    },
    /// Check a system (and scenario) against its FMUs without running.
    Check {
        /// The system.
        system: PathBuf,
        /// A scenario (TOML).
        #[arg(long)]
        scenario: Option<PathBuf>,
        /// Directories to look for FMUs.
        #[arg(long = "fmus")]
        fmus: Vec<PathBuf>,
    },
    /// Print an FMU's variables, units, causalities, start values and capabilities.
    Inspect {
        /// The FMU.
        fmu: PathBuf,
    },
}

fn parse_algorithm(s: &str) -> Result<Algorithm, String> {
    match s {
        "jacobi" => Ok(Algorithm::Jacobi),
        "gauss-seidel" => Ok(Algorithm::GaussSeidel),
        other => Err(format!("\"{other}\" is not jacobi or gauss-seidel")),
    }
}

/// Reads the scenario and the system and prepares the run.
fn prepare(
    system: &Path,
    scenario: Option<&Path>,
    fmus: &[PathBuf],
    options: RunOptions,
) -> Result<Simulation, CosimError> {
    let scenario = match scenario {
        Some(p) => Scenario::load(p)?,
        None => Scenario::default(),
    };
    let resolved = ResolvedSystem::load(system, fmus)?;
    Simulation::prepare(resolved, scenario, options)
}

/// `cosim check`: prepares everything and says what a run would do.
fn check(system: &Path, scenario: Option<&Path>, fmus: &[PathBuf]) -> Result<(), CosimError> {
    let sim = prepare(system, scenario, fmus, RunOptions::default())?;
    let s = sim.settings();
    say!(
        "{}: {} components, {} connections; {} from {} s to {} s, step {} s, order {}",
        system.display(),
        sim.system().components.len(),
        sim.system().links.len(),
        s.algorithm.name(),
        s.start,
        s.stop,
        s.step,
        s.order.join(" → ")
    );
    say!(
        "records {} signals; the system and scenario are consistent",
        sim.recorded_names().len()
    );
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Run {
            system,
            scenario,
            out,
            algorithm,
            step,
            stop,
            fmus,
            fmu_logging,
            quiet,
        } => run::run(
            &system,
            scenario.as_deref(),
            &out,
            RunOptions {
                algorithm,
                step,
                stop,
                start: None,
                fmu_logging,
            },
            &fmus,
            quiet,
        ),
        Command::Check {
            system,
            scenario,
            fmus,
        } => check(&system, scenario.as_deref(), &fmus).map(|_| ExitCode::SUCCESS),
        Command::Inspect { fmu } => inspect::inspect(&fmu).map(|_| ExitCode::SUCCESS),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            warn!("cosim: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
