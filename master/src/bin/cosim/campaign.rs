//! `cosim campaign ...`: expand, run (a local process pool, resumable), tabulate and report
//! grid and Monte Carlo studies; `batch` and `worker` are what drivers and the pool call.

use std::io::{IsTerminal, Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use clap::Subcommand;
use master::campaign::execute::execute;
use master::campaign::origin::Origin;
use master::campaign::pool::{self, PoolOptions, WorkerLine};
use master::campaign::summary::{self, Comparison, SummaryOptions};
use master::campaign::{Campaign, CampaignError, Journal, RunSpec, Status, expand, report, table};
use master::error::{EXIT_INTERRUPTED, EXIT_RUN_FAILED};

use crate::signals::Signals;

/// The campaign subcommands.
#[derive(Subcommand)]
pub enum CampaignCommand {
    /// Run a campaign in a local process pool into DIR (runs.jsonl as runs finish,
    /// runs.parquet at the end); a rerun skips the runs already finished.
    Run {
        /// The campaign file (TOML).
        file: PathBuf,
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
        /// Worker processes at once (default: the machine's cores).
        #[arg(long)]
        jobs: Option<usize>,
        /// Runs per worker process (default: about four batches per worker, at most 16).
        #[arg(long)]
        batch: Option<usize>,
        /// Run again the runs that failed before.
        #[arg(long)]
        retry_failed: bool,
        /// No progress display.
        #[arg(long)]
        quiet: bool,
    },
    /// Print the campaign's runs as JSON (what a driver sends to workers); with --pending,
    /// only those DIR's journal has not finished.
    Expand {
        /// The campaign file.
        file: PathBuf,
        /// Leave out the runs finished in this output folder.
        #[arg(long)]
        pending: Option<PathBuf>,
        /// With --pending: keep the runs that failed there.
        #[arg(long)]
        retry_failed: bool,
    },
    /// Print one run's scenario as rendered (its parameters and seed written in), to make
    /// that run alone with `cosim run`.
    Scenario {
        /// The campaign file.
        file: PathBuf,
        /// The run id.
        #[arg(long)]
        run: String,
    },
    /// Make runs.parquet from DIR's journal (runs.jsonl).
    Table {
        /// The output folder.
        dir: PathBuf,
    },
    /// Write DIR/report.html: distributions of every metric, failures, the worst runs.
    Report {
        /// The output folder.
        dir: PathBuf,
    },
    /// Write DIR/summary.csv and summary.md from DIR/runs.parquet: per group of runs (by
    /// default the scenario and every axis) each metric's count, mean, median and extremes,
    /// or a yes/no metric's share with its 95% interval; with --compare, the ratio of two
    /// settings' means (comparison.csv).
    Summary {
        /// The output folder.
        dir: PathBuf,
        /// A column to group by (repeat, in order): an axis, a parameter, scenario, seed...
        #[arg(long = "by")]
        by: Vec<String>,
        /// A metric to tabulate, `*` as wildcard (repeat; default every metric).
        #[arg(long = "metric")]
        metrics: Vec<String>,
        /// AXIS=FIRST/SECOND: each metric's mean at FIRST over its mean at SECOND.
        #[arg(long)]
        compare: Option<Comparison>,
    },
    /// Read runs (JSON, as `expand` prints them) on stdin, make them in a pool of worker
    /// processes, print one JSON row per finished run on stdout (for drivers: Dask tasks).
    Batch {
        /// Worker processes at once.
        #[arg(long, default_value_t = 1)]
        jobs: usize,
        /// The workers' name in the rows.
        #[arg(long, default_value = "batch")]
        name: String,
    },
    /// Make the runs of a batch on stdin in this process (what the pool starts).
    #[command(hide = true)]
    Worker {
        /// This worker's name in the rows.
        #[arg(long)]
        name: String,
    },
}

/// Runs a campaign subcommand.
pub fn campaign(command: CampaignCommand, signals: &Signals) -> Result<ExitCode, CampaignError> {
    match command {
        CampaignCommand::Run {
            file,
            out,
            jobs,
            batch,
            retry_failed,
            quiet,
        } => run(&file, &out, jobs, batch, retry_failed, quiet, signals),
        CampaignCommand::Expand {
            file,
            pending,
            retry_failed,
        } => {
            let campaign = Campaign::load(&file)?;
            let mut runs = expand(&campaign)?;
            if let Some(dir) = pending {
                let journal = Journal::open(&dir)?;
                Origin::of(&campaign, &runs).write(&dir)?;
                runs.retain(|r| unfinished(&journal, r, retry_failed));
            }
            print_json(&runs)?;
            Ok(ExitCode::SUCCESS)
        }
        CampaignCommand::Scenario { file, run } => {
            let campaign = Campaign::load(&file)?;
            let runs = expand(&campaign)?;
            let spec =
                runs.iter()
                    .find(|r| r.place.id == run)
                    .ok_or_else(|| CampaignError::Invalid {
                        path: file.clone(),
                        message: format!("no run has the id {run}"),
                    })?;
            say!(
                "# Run {} of {} ({}): {} runs of the campaign expanded; its table files resolve against {}",
                spec.place.id,
                file.display(),
                spec.place.scenario,
                runs.len(),
                spec.scenario_dir.display()
            );
            say!("{}", spec.scenario_text);
            Ok(ExitCode::SUCCESS)
        }
        CampaignCommand::Table { dir } => {
            let journal = Journal::open(&dir)?;
            let rows = journal.current_rows();
            table::write(&dir.join(table::TABLE), &rows)?;
            say!(
                "wrote {} ({} runs)",
                dir.join(table::TABLE).display(),
                rows.len()
            );
            Ok(ExitCode::SUCCESS)
        }
        CampaignCommand::Report { dir } => {
            let journal = Journal::open(&dir)?;
            let page = report::write(&dir, &journal.current_rows())?;
            say!("wrote {}", page.display());
            Ok(ExitCode::SUCCESS)
        }
        CampaignCommand::Summary {
            dir,
            by,
            metrics,
            compare,
        } => {
            let options = SummaryOptions {
                by,
                metrics,
                compare,
            };
            let page = summary::write(&dir, &options)?;
            say!("wrote {}", page.display());
            Ok(ExitCode::SUCCESS)
        }
        CampaignCommand::Batch { jobs, name } => {
            let runs = read_runs()?;
            let options = PoolOptions {
                jobs,
                batch: PoolOptions::batch_for(runs.len(), jobs),
                executable: executable()?,
                name,
            };
            let interrupted = pool::run(
                runs,
                &options,
                &mut |row| {
                    let line = serde_json::to_string(&row)
                        .map_err(|e| CampaignError::Output(e.to_string()))?;
                    say!("{line}");
                    Ok(())
                },
                &|| signals.received().is_some(),
            )?;
            Ok(if interrupted {
                ExitCode::from(EXIT_INTERRUPTED)
            } else {
                ExitCode::SUCCESS
            })
        }
        CampaignCommand::Worker { name } => {
            let runs = read_runs()?;
            for spec in &runs {
                protocol(&WorkerLine::Start(spec.place.id.clone()))?;
                match execute(spec, &name, &|| signals.received()) {
                    Ok(row) => protocol(&WorkerLine::Row(Box::new(row)))?,
                    Err(_) => return Ok(ExitCode::from(EXIT_INTERRUPTED)),
                }
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// Whether `run` is still to be made: not in the journal, or failed there and retried.
fn unfinished(journal: &Journal, run: &RunSpec, retry_failed: bool) -> bool {
    match journal.get(&run.place.id) {
        None => true,
        Some(row) => retry_failed && row.status == Status::Failed,
    }
}

/// This executable, which the pool starts as its workers.
fn executable() -> Result<PathBuf, CampaignError> {
    std::env::current_exe()
        .map_err(|e| CampaignError::Worker(format!("cannot find the cosim executable: {e}")))
}

fn read_runs() -> Result<Vec<RunSpec>, CampaignError> {
    let mut text = String::new();
    std::io::stdin()
        .read_to_string(&mut text)
        .map_err(|e| CampaignError::Worker(format!("reading the runs on stdin: {e}")))?;
    serde_json::from_str(&text).map_err(|e| {
        CampaignError::Worker(format!(
            "the runs on stdin are not runs as `cosim campaign expand` prints them: {e}"
        ))
    })
}

fn print_json<T: serde::Serialize>(value: &T) -> Result<(), CampaignError> {
    let text =
        serde_json::to_string_pretty(value).map_err(|e| CampaignError::Output(e.to_string()))?;
    say!("{text}");
    Ok(())
}

/// One protocol line on stdout, flushed (the pool reads it as it comes).
fn protocol(line: &WorkerLine) -> Result<(), CampaignError> {
    let text = serde_json::to_string(line).map_err(|e| CampaignError::Output(e.to_string()))?;
    let mut out = std::io::stdout().lock();
    writeln!(out, "{text}")
        .and_then(|()| out.flush())
        .map_err(|e| CampaignError::Worker(format!("writing to the pool: {e}")))
}

/// `cosim campaign run`.
fn run(
    file: &Path,
    out: &Path,
    jobs: Option<usize>,
    batch: Option<usize>,
    retry_failed: bool,
    quiet: bool,
    signals: &Signals,
) -> Result<ExitCode, CampaignError> {
    let campaign = Campaign::load(file)?;
    let runs = expand(&campaign)?;
    let mut journal = Journal::open(out)?;
    Origin::of(&campaign, &runs).write(out)?;
    if journal.skipped_lines > 0 {
        warn!(
            "cosim: {} lines of {} did not parse (cut short when a campaign was killed); their runs are made again",
            journal.skipped_lines,
            out.join(master::campaign::journal::JOURNAL).display()
        );
    }
    let total = runs.len();
    let pending: Vec<RunSpec> = runs
        .iter()
        .filter(|r| unfinished(&journal, r, retry_failed))
        .cloned()
        .collect();
    let jobs = jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, usize::from))
        .max(1);
    say!(
        "{}: {total} runs, {} finished before, {} to make on {jobs} workers",
        file.display(),
        total - pending.len(),
        pending.len()
    );
    let options = PoolOptions {
        jobs,
        batch: batch.unwrap_or_else(|| PoolOptions::batch_for(pending.len(), jobs)),
        executable: executable()?,
        name: "local".into(),
    };
    let started = Instant::now();
    let to_make = pending.len();
    let mut made = 0usize;
    let mut failed_now = 0usize;
    let show = !quiet && std::io::stderr().is_terminal();
    let interrupted = pool::run(
        pending,
        &options,
        &mut |row| {
            made += 1;
            if row.status == Status::Failed {
                failed_now += 1;
                if !quiet {
                    warn!(
                        "\rcosim: run {} failed: {}",
                        row.place.id,
                        row.error.as_deref().unwrap_or("")
                    );
                }
            }
            journal.append(row)?;
            if show {
                let rate = made as f64 / started.elapsed().as_secs_f64().max(1e-9);
                let eta = (to_make - made) as f64 / rate;
                let _ = write!(
                    std::io::stderr(),
                    "\r  {made}/{to_make} runs, {failed_now} failed, {rate:.2} runs/s, {eta:.0} s to go   "
                );
            }
            Ok(())
        },
        &|| signals.received().is_some(),
    )?;
    if show {
        warn!("");
    }
    let rows = journal.current_rows();
    let path = out.join(table::TABLE);
    table::write(&path, &rows)?;
    let failed = rows.iter().filter(|r| r.status == Status::Failed).count();
    let wall = started.elapsed().as_secs_f64();
    say!(
        "made {made} runs in {wall:.1} s ({:.2} runs/s); {} of {total} runs finished, {failed} failed; wrote {}",
        made as f64 / wall.max(1e-9),
        rows.len(),
        path.display()
    );
    Ok(if interrupted {
        warn!("cosim: interrupted; run the same command again to make the rest");
        ExitCode::from(EXIT_INTERRUPTED)
    } else if failed > 0 {
        ExitCode::from(EXIT_RUN_FAILED)
    } else {
        ExitCode::SUCCESS
    })
}
