//! `cosim run`: prepare, run, and write results.csv, the plots and summary.json. Once the
//! run is prepared, every ending writes summary.json (failures before the first step too),
//! after what an earlier run left in the folder is cleared.

use std::collections::BTreeMap;
use std::io::IsTerminal;
use std::path::Path;
use std::process::ExitCode;

use master::engine::{Ending, RunOutcome, Simulation};
use master::error::{CosimError, EXIT_OUTPUT};
use master::metrics::{MetricSink, MetricValue};
use master::output;
use master::plot;
use master::record::CsvSink;
use master::report::Summary;

use crate::Setup;
use crate::progress::Bar;
use crate::signals::Signals;

/// Runs the system of `setup` and writes its results into `out`.
pub fn run(
    setup: &Setup,
    out: &Path,
    fmu_logging: bool,
    quiet: bool,
    signals: &Signals,
) -> Result<ExitCode, CosimError> {
    let sim = crate::prepare(setup, fmu_logging)?;
    say!("{}: {}", setup.system.display(), crate::describe_size(&sim));
    let plots = sim.scenario().plots.clone();
    let planned: Vec<String> = plots.iter().map(plot::file_name).collect();
    output::prepare_dir(out, &planned)?;
    // Every plotted signal and every signal a plot masks its lines with.
    let keep: Vec<String> = plots
        .iter()
        .flat_map(|p| p.signals.iter().chain(p.valid.values()).cloned())
        .collect();
    let csv_path = out.join(output::RESULTS);
    let mut files = Vec::new();
    // A run that never records still says what it was to measure.
    let mut metrics: BTreeMap<String, MetricValue> = sim
        .scenario()
        .metrics
        .iter()
        .map(|m| (m.name.clone(), MetricValue::None))
        .collect();
    let (outcome, rows, sink) = match CsvSink::create(&csv_path, &keep) {
        Ok(mut sink) => {
            files.push(csv_path.display().to_string());
            let mut bar = Bar::new(!quiet && std::io::stderr().is_terminal());
            let mut measured = MetricSink::new(&mut sink, &sim.scenario().metrics);
            let result = sim.run_interruptible(
                &mut measured,
                &mut |t, s| bar.update(t, s.start, s.stop),
                &|| signals.received(),
            );
            bar.done();
            let mut outcome = result.unwrap_or_else(|e| not_run(&sim, &e));
            metrics = measured.values_after(&outcome);
            let rows = match sink.finish() {
                Ok(rows) => rows,
                Err(e) => {
                    if outcome.ending == Ending::Completed {
                        outcome.ending = Ending::OutputFailed {
                            time: outcome.final_time,
                            message: e.to_string(),
                        };
                    }
                    0
                }
            };
            (outcome, rows, Some(sink))
        }
        Err(e) => (not_run(&sim, &e), 0, None),
    };
    if let Some(sink) = sink.as_ref().filter(|s| !s.times.is_empty()) {
        for p in &plots {
            let path = out.join(plot::file_name(p));
            let masked: Vec<(&str, Vec<f64>)> = p
                .signals
                .iter()
                .filter_map(|s| {
                    let values = sink.column(s)?;
                    let valid = p.valid.get(s).and_then(|v| sink.column(v));
                    Some((s.as_str(), plot::masked(values, valid)))
                })
                .collect();
            let series: Vec<(&str, &[f64])> =
                masked.iter().map(|(n, v)| (*n, v.as_slice())).collect();
            match plot::draw(&path, p, &sink.times, &series) {
                Ok(()) => files.push(path.display().to_string()),
                Err(e) => warn!("cosim: plot skipped: {e}"),
            }
        }
    }
    for snap in &outcome.snapshots {
        match &snap.state {
            Ok(bytes) => match output::write_snapshot(out, &snap.component, snap.time, bytes) {
                Ok(path) => files.push(path.display().to_string()),
                Err(e) => warn!("cosim: snapshot skipped: {e}"),
            },
            Err(why) => warn!(
                "cosim: no snapshot of {} at t = {} s: {why}",
                snap.component, snap.time
            ),
        }
    }
    files.push(out.join(output::SUMMARY).display().to_string());
    let summary = summarize(setup, &sim, &outcome, rows, files.clone(), metrics);
    let written = output::write_summary(out, &summary);
    for m in &summary.messages {
        warn!(
            "[{}] {} ({}): {}",
            m.status, m.instance, m.category, m.message
        );
    }
    report(&sim, &outcome, &summary);
    match written {
        Ok(_) => {
            for f in &files {
                say!("wrote {f}");
            }
        }
        Err(e) => {
            warn!("cosim: {e}");
            return Ok(ExitCode::from(EXIT_OUTPUT));
        }
    }
    Ok(ExitCode::from(outcome.ending.exit_code()))
}

/// The outcome of a run that could not start (or go on) because of `error`.
fn not_run(sim: &Simulation, error: &CosimError) -> RunOutcome {
    RunOutcome {
        snapshots: Vec::new(),
        ending: Ending::from_error(error),
        steps: 0,
        final_time: sim.settings().start,
        wall_time: 0.0,
        fmu_time: Vec::new(),
        messages: Vec::new(),
    }
}

/// The summary of the run.
fn summarize(
    setup: &Setup,
    sim: &Simulation,
    outcome: &RunOutcome,
    rows: u64,
    files: Vec<String>,
    metrics: BTreeMap<String, MetricValue>,
) -> Summary {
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
    let mut summary = Summary::new(
        setup.system.display().to_string(),
        (
            setup.scenario.as_ref().map(|p| p.display().to_string()),
            sim.scenario().description.clone(),
        ),
        sim.settings().clone(),
        outcome,
        fmus_info,
        rows,
        files,
    );
    summary.metrics = metrics;
    summary
}

/// Says how the run ended: on stdout when it completed, as an error on stderr otherwise.
fn report(sim: &Simulation, outcome: &RunOutcome, summary: &Summary) {
    if let Ending::Error { message, .. } = &outcome.ending {
        warn!("cosim: {message}");
        return;
    }
    let s = sim.settings();
    let line = format!(
        "{}: {} steps of {} s ({}), t = {} s; {:.3} s wall, real-time factor {:.0}",
        outcome.ending.describe(),
        outcome.steps,
        s.step,
        s.algorithm.name(),
        outcome.final_time,
        outcome.wall_time,
        summary.real_time_factor
    );
    if outcome.ending == Ending::Completed {
        say!("{line}");
    } else {
        warn!("cosim: {line}");
    }
}
