//! One campaign run made in this process, as `cosim run` makes it (the same loading,
//! checks, engine and metrics), recording nothing but the metrics.

use std::time::Instant;

use super::expand::RunSpec;
use super::journal::{Row, Status};
use crate::engine::{Ending, Interrupt, RunOptions, Simulation};
use crate::error::CosimError;
use crate::metrics::MetricSink;
use crate::record::NoRecording;
use crate::scenario::Scenario;
use crate::system::ResolvedSystem;

/// What became of a run asked to stop by a signal: nothing to journal, it is made again
/// when the campaign resumes.
pub struct Interrupted;

/// Prepares and runs `spec`; the row says how it ended and what it measured.
pub fn execute(spec: &RunSpec, worker: &str, interrupt: Interrupt<'_>) -> Result<Row, Interrupted> {
    let started = Instant::now();
    let mut row = Row::new(spec, Status::Ok, None, worker);
    match fly(spec, interrupt) {
        Ok((ending, metrics)) => {
            if let Ending::Interrupted { .. } = ending {
                return Err(Interrupted);
            }
            if ending != Ending::Completed {
                row.status = Status::Failed;
                row.error = Some(ending.describe());
            }
            row.metrics = metrics;
        }
        Err(e) => {
            row.status = Status::Failed;
            row.error = Some(e.to_string());
        }
    }
    row.wall_time_s = started.elapsed().as_secs_f64();
    Ok(row)
}

/// The run's ending and metrics (those the campaign collects; null where a metric has
/// nothing to report).
type Flown = (
    Ending,
    std::collections::BTreeMap<String, serde_json::Value>,
);

fn fly(spec: &RunSpec, interrupt: Interrupt<'_>) -> Result<Flown, CosimError> {
    let scenario = Scenario::parse(&spec.scenario_text, &spec.scenario_dir)?;
    let resolved = ResolvedSystem::load(&spec.system, &spec.fmus)?;
    let sim = Simulation::prepare(resolved, scenario, RunOptions::default())?;
    let mut sink = NoRecording;
    let mut measured = MetricSink::new(&mut sink, &sim.scenario().metrics);
    let outcome = sim.run_interruptible(&mut measured, &mut |_, _| {}, interrupt)?;
    let metrics = measured
        .values_after(&outcome)
        .into_iter()
        .filter(|(name, _)| spec.metrics.as_ref().is_none_or(|m| m.contains(name)))
        .map(|(name, v)| {
            let json = serde_json::to_value(v).unwrap_or(serde_json::Value::Null);
            (name, json)
        })
        .collect();
    Ok((outcome.ending, metrics))
}
