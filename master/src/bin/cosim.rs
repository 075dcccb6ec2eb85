//! `cosim`: run, check and inspect FMI 2.0 co-simulations described by SSP 1.0 files.
//!
//! Exit codes: 0 done, 2 usage error, 3 invalid input (FMU, system, scenario), 4 the run
//! failed or stopped early (results up to that point are written), 5 results could not be
//! written.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use clap::{Parser, Subcommand};
use master::engine::{Ending, RunOptions, Simulation};
use master::error::{CosimError, EXIT_RUN_FAILED};
use master::fmu::Fmu;
use master::plot;
use master::record::CsvSink;
use master::report::Summary;
use master::scenario::{Algorithm, Scenario};
use master::system::ResolvedSystem;

/// `println!` that ignores a closed stdout (`cosim ... | head` must not panic).
macro_rules! say {
    ($($arg:tt)*) => {{
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

/// `eprintln!` that ignores a closed stderr.
macro_rules! warn {
    ($($arg:tt)*) => {{
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}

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

fn inspect(path: &Path) -> Result<(), CosimError> {
    let md = Fmu::describe(path)?;
    say!(
        "{}  (FMI {}, GUID {})",
        md.model_name,
        md.fmi_version,
        md.guid
    );
    if let Some(d) = &md.description {
        say!("{d}");
    }
    if let Some(cs) = &md.co_simulation {
        say!(
            "Co-Simulation: modelIdentifier {}, variable step {}, get/set state {}, serialize state {}, directional derivatives {}",
            cs.model_identifier,
            cs.variable_step,
            cs.can_get_and_set_state,
            cs.can_serialize_state,
            cs.directional_derivatives
        );
    }
    say!(
        "Model Exchange: {}",
        if md.model_exchange { "yes" } else { "no" }
    );
    if let Some(e) = md.default_experiment {
        say!(
            "Default experiment: start {:?}, stop {:?}, step {:?}, tolerance {:?}",
            e.start,
            e.stop,
            e.step,
            e.tolerance
        );
    }
    say!(
        "\n{:<34} {:>5} {:<20} {:<11} {:<8} {:<10} {:>12}  description",
        "name",
        "vr",
        "causality",
        "variability",
        "type",
        "unit",
        "start"
    );
    for v in &md.variables {
        say!(
            "{:<34} {:>5} {:<20} {:<11} {:<8} {:<10} {:>12}  {}",
            v.name,
            v.vr,
            v.causality,
            v.variability,
            v.var_type.name(),
            v.unit.as_deref().unwrap_or(""),
            v.start.as_deref().unwrap_or(""),
            v.description.as_deref().unwrap_or("")
        );
    }
    Ok(())
}

struct Bar {
    started: Instant,
    last: Option<Instant>,
    enabled: bool,
}

impl Bar {
    fn update(&mut self, t: f64, start: f64, stop: f64) {
        if !self.enabled || self.started.elapsed().as_secs_f64() < 1.0 {
            return;
        }
        if self.last.is_some_and(|l| l.elapsed().as_millis() < 200) {
            return;
        }
        self.last = Some(Instant::now());
        let f = ((t - start) / (stop - start)).clamp(0.0, 1.0);
        let filled = (f * 30.0) as usize;
        let _ = write!(
            std::io::stderr(),
            "\r  [{}{}] {:5.1}%  t = {t:.2} / {stop} s",
            "#".repeat(filled),
            ".".repeat(30 - filled),
            f * 100.0
        );
    }

    fn done(&self) {
        if self.enabled && self.last.is_some() {
            warn!("");
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn run(
    system: &Path,
    scenario: Option<&Path>,
    out: &Path,
    options: RunOptions,
    fmus: &[PathBuf],
    quiet: bool,
) -> Result<ExitCode, CosimError> {
    let sim = prepare(system, scenario, fmus, options)?;
    std::fs::create_dir_all(out)
        .map_err(|e| CosimError::Output(format!("{}: {e}", out.display())))?;
    let plots = sim.scenario().plots.clone();
    let keep: Vec<String> = plots
        .iter()
        .flat_map(|p| p.signals.iter().cloned())
        .collect();
    let csv_path = out.join("results.csv");
    let mut sink = CsvSink::create(&csv_path, &keep)?;
    let mut bar = Bar {
        started: Instant::now(),
        last: None,
        enabled: !quiet && std::io::stderr().is_terminal(),
    };
    let result = sim.run(&mut sink, &mut |t, s| bar.update(t, s.start, s.stop));
    bar.done();
    let rows = sink.finish()?;
    let outcome = result?;
    let mut files = vec![csv_path.display().to_string()];
    for p in &plots {
        let path = out.join(plot::file_name(p));
        let series: Vec<(&str, &[f64])> = p
            .signals
            .iter()
            .filter_map(|s| sink.column(s).map(|c| (s.as_str(), c)))
            .collect();
        match plot::draw(&path, p, &sink.times, &series) {
            Ok(()) => files.push(path.display().to_string()),
            Err(e) => warn!("cosim: plot skipped: {e}"),
        }
    }
    let summary_path = out.join("summary.json");
    files.push(summary_path.display().to_string());
    let fmus_info = sim
        .system()
        .components
        .iter()
        .map(|c| {
            let md = c.fmu.description();
            (
                c.name.clone(),
                c.shown_path.clone(),
                md.model_name.clone(),
                md.guid.clone(),
            )
        })
        .collect();
    let summary = Summary::new(
        system.display().to_string(),
        (
            scenario.map(|p| p.display().to_string()),
            sim.scenario().description.clone(),
        ),
        sim.settings().clone(),
        &outcome,
        fmus_info,
        rows,
        files.clone(),
    );
    let json =
        serde_json::to_string_pretty(&summary).map_err(|e| CosimError::Output(e.to_string()))?;
    std::fs::write(&summary_path, json)
        .map_err(|e| CosimError::Output(format!("{}: {e}", summary_path.display())))?;
    for m in &summary.messages {
        warn!(
            "[{}] {} ({}): {}",
            m.status, m.instance, m.category, m.message
        );
    }
    let s = sim.settings();
    say!(
        "{}: {} steps of {} s ({}), t = {} s; {:.3} s wall, real-time factor {:.0}",
        outcome.ending.describe(),
        outcome.steps,
        s.step,
        s.algorithm.name(),
        outcome.final_time,
        outcome.wall_time,
        summary.real_time_factor
    );
    for f in &files {
        say!("wrote {f}");
    }
    Ok(if outcome.ending == Ending::Completed {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(EXIT_RUN_FAILED)
    })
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
        } => run(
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
        Command::Inspect { fmu } => inspect(&fmu).map(|_| ExitCode::SUCCESS),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            warn!("cosim: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
