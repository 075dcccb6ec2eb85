//! `cosim run`: prepare, run, and write results.csv, the plots and summary.json.

use std::io::IsTerminal;
use std::path::Path;
use std::process::ExitCode;

use master::engine::Ending;
use master::error::{CosimError, EXIT_RUN_FAILED};
use master::plot;
use master::record::CsvSink;
use master::report::Summary;

use crate::Setup;
use crate::progress::Bar;

/// Runs the system of `setup` and writes its results into `out`.
pub fn run(
    setup: &Setup,
    out: &Path,
    fmu_logging: bool,
    quiet: bool,
) -> Result<ExitCode, CosimError> {
    let sim = crate::prepare(setup, fmu_logging)?;
    let (system, scenario) = (setup.system.as_path(), setup.scenario.as_deref());
    say!("{}: {}", system.display(), crate::describe_size(&sim));
    std::fs::create_dir_all(out)
        .map_err(|e| CosimError::Output(format!("{}: {e}", out.display())))?;
    let plots = sim.scenario().plots.clone();
    let keep: Vec<String> = plots
        .iter()
        .flat_map(|p| p.signals.iter().cloned())
        .collect();
    let csv_path = out.join("results.csv");
    let mut sink = CsvSink::create(&csv_path, &keep)?;
    let mut bar = Bar::new(!quiet && std::io::stderr().is_terminal());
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
