//! `cosim`: run, check and inspect FMI 2.0 co-simulations described by SSP 1.0 files.
//!
//! Exit codes: 0 done, 2 usage error (a step that does not fit, a run over the size limits
//! without --allow-long), 3 invalid input (FMU, system, scenario), 4 the run failed or stopped
//! early (results up to that point are written), 5 results could not be written, 130
//! interrupted by SIGINT or SIGTERM (results up to there written, temporary folders removed).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};
use master::engine::{RunOptions, Simulation};
use master::error::{CosimError, EXIT_INTERRUPTED};
use master::scenario::{Algorithm, Scenario};
use master::show;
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

mod campaign;
mod inspect;
mod progress;
mod run;
mod signals;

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

/// What `run` and `check` both take: the system, the scenario and the overrides.
#[derive(Args)]
struct Setup {
    /// The system: an .ssp archive or a SystemStructure.ssd beside its FMUs.
    system: PathBuf,
    /// A scenario (TOML).
    #[arg(long)]
    scenario: Option<PathBuf>,
    /// Co-simulation algorithm.
    #[arg(long, value_parser = parse_algorithm)]
    algorithm: Option<Algorithm>,
    /// Communication step (s); it must fit the run a whole number of times.
    #[arg(long)]
    step: Option<f64>,
    /// Stop time (s).
    #[arg(long)]
    stop: Option<f64>,
    /// Directories to look for FMUs the system does not carry.
    #[arg(long = "fmus")]
    fmus: Vec<PathBuf>,
    /// Allow a run of more than 10000000 steps or of more than 2 GB of CSV (estimated
    /// before it starts); without it such a run is refused.
    #[arg(long)]
    allow_long: bool,
}

#[derive(Subcommand)]
enum Command {
    /// Run a system and write results.csv, summary.json and the scenario's plots.
    ///
    /// Before it starts, the run says its step count and the estimated size of its CSV, and
    /// is refused (exit 2) above 10000000 steps or 2 GB of CSV unless --allow-long is given.
    Run {
        #[command(flatten)]
        setup: Setup,
        /// Output directory.
        #[arg(long, default_value = "out/cosim")]
        out: PathBuf,
        /// Ask the FMUs for debug logging.
        #[arg(long)]
        fmu_logging: bool,
        /// No progress display.
        #[arg(long)]
        quiet: bool,
    },
    /// Check a system (and scenario) against its FMUs without running.
    Check {
        #[command(flatten)]
        setup: Setup,
    },
    /// Grid and Monte Carlo studies: many runs of a system, in a local process pool.
    Campaign {
        #[command(subcommand)]
        command: campaign::CampaignCommand,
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

/// Reads the scenario and the system and prepares the run; refuses a run over the size
/// limits unless `--allow-long`.
fn prepare(setup: &Setup, fmu_logging: bool) -> Result<Simulation, CosimError> {
    let scenario = match &setup.scenario {
        Some(p) => Scenario::load(p)?,
        None => Scenario::default(),
    };
    let resolved = ResolvedSystem::load(&setup.system, &setup.fmus)?;
    let options = RunOptions {
        algorithm: setup.algorithm,
        step: setup.step,
        stop: setup.stop,
        start: None,
        fmu_logging,
    };
    let sim = Simulation::prepare(resolved, scenario, options)?;
    sim.size().check(setup.allow_long)?;
    Ok(sim)
}

/// One line: the steps, the interval and the size of the CSV.
fn describe_size(sim: &Simulation) -> String {
    let s = sim.settings();
    format!(
        "{} steps of {} s from {} s to {} s ({}); {}",
        s.steps,
        show::number(s.step),
        show::number(s.start),
        show::number(s.stop),
        s.algorithm.name(),
        sim.size().describe()
    )
}

/// `cosim check`: prepares everything and says what a run would do.
fn check(setup: &Setup) -> Result<(), CosimError> {
    let sim = prepare(setup, false)?;
    let s = sim.settings();
    say!(
        "{}: {} components, {} connections; {} from {} s to {} s, step {} s, order {}",
        setup.system.display(),
        sim.system().components.len(),
        sim.system().links.len(),
        s.algorithm.name(),
        s.start,
        s.stop,
        s.step,
        s.order.join(" → ")
    );
    say!("a run makes {}", describe_size(&sim));
    say!(
        "records {} signals; the system and scenario are consistent",
        sim.recorded_names().len()
    );
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    // Handled from here on, so that an interrupt ends cosim through its normal return: the
    // temporary folders are removed as their owners drop.
    let signals = signals::Signals::install().unwrap_or_else(|e| {
        warn!("cosim: {e}; an interrupt will leave temporary folders behind");
        signals::Signals::unhandled()
    });
    let result = match cli.command {
        Command::Run {
            setup,
            out,
            fmu_logging,
            quiet,
        } => run::run(&setup, &out, fmu_logging, quiet, &signals),
        Command::Check { setup } => check(&setup).map(|_| match signals.received() {
            Some(_) => ExitCode::from(EXIT_INTERRUPTED),
            None => ExitCode::SUCCESS,
        }),
        Command::Inspect { fmu } => inspect::inspect(&fmu).map(|_| ExitCode::SUCCESS),
        Command::Campaign { command } => {
            return campaign::campaign(command, &signals).unwrap_or_else(|e| {
                warn!("cosim: {e}");
                ExitCode::from(e.exit_code())
            });
        }
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            warn!("cosim: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
