//! `summary.json`: what ran, with which settings, how it ended, and where the time went.

use serde::Serialize;

use std::collections::BTreeMap;

use crate::engine::{RunOutcome, Settings};
use crate::fmu::import::LogMessage;
use crate::metrics::MetricValue;

/// One FMU of the run.
#[derive(Debug, Clone, Serialize)]
pub struct FmuSummary {
    /// Component name.
    pub component: String,
    /// FMU file.
    pub fmu: String,
    /// Model name and GUID.
    pub model: String,
    /// GUID.
    pub guid: String,
    /// Wall time inside the component's calls (s).
    pub time_in_fmu: f64,
    /// Share of the stepping loop's wall time.
    pub share: f64,
}

/// The run summary.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// The system file.
    pub system: String,
    /// The scenario file, if any.
    pub scenario: Option<String>,
    /// The scenario's description.
    pub description: Option<String>,
    /// How the run ended, as a word: completed, discarded, failed, interrupted,
    /// output_failed or error (the `outcome` of `ending`).
    pub status: String,
    /// How it ended, as one line (what cosim printed).
    pub message: String,
    /// Settings in force.
    pub settings: Settings,
    /// How it ended (status, and the cause if it stopped early).
    pub ending: crate::engine::Ending,
    /// Steps done.
    pub steps: u64,
    /// Simulated time reached (s).
    pub final_time: f64,
    /// Wall time of the stepping loop (s).
    pub wall_time: f64,
    /// Simulated over wall time.
    pub real_time_factor: f64,
    /// Wall time spent in the master itself (loop time minus time in FMUs) per step (s).
    pub master_time_per_step: f64,
    /// Per FMU.
    pub fmus: Vec<FmuSummary>,
    /// Rows written to the CSV.
    pub rows: u64,
    /// Files written.
    pub files: Vec<String>,
    /// FMU messages with a status other than OK.
    pub messages: Vec<LogMessage>,
    /// The scenario's metrics by name (`[[metric]]`; null: no sample in the window, or a
    /// settling time that never came).
    pub metrics: BTreeMap<String, MetricValue>,
}

impl Summary {
    /// Assembles the summary of a run (its metrics are set apart: [`Summary::metrics`]).
    pub fn new(
        system: String,
        scenario: (Option<String>, Option<String>),
        settings: Settings,
        outcome: &RunOutcome,
        fmus: Vec<(String, String, String, String)>,
        rows: u64,
        files: Vec<String>,
    ) -> Self {
        let simulated = outcome.final_time - settings.start;
        let in_fmus: f64 = outcome.fmu_time.iter().map(|(_, t)| t).sum();
        let wall = outcome.wall_time.max(1e-12);
        Self {
            system,
            scenario: scenario.0,
            description: scenario.1,
            status: outcome.ending.status().to_owned(),
            message: outcome.ending.describe(),
            ending: outcome.ending.clone(),
            steps: outcome.steps,
            final_time: outcome.final_time,
            wall_time: outcome.wall_time,
            real_time_factor: simulated / wall,
            master_time_per_step: if outcome.steps > 0 {
                (outcome.wall_time - in_fmus).max(0.0) / outcome.steps as f64
            } else {
                0.0
            },
            fmus: fmus
                .into_iter()
                .map(|(component, fmu, model, guid)| {
                    // No time for a component the run did not reach (a failed start).
                    let t = outcome
                        .fmu_time
                        .iter()
                        .find(|(c, _)| *c == component)
                        .map_or(0.0, |(_, t)| *t);
                    FmuSummary {
                        component,
                        fmu,
                        model,
                        guid,
                        time_in_fmu: t,
                        share: t / wall,
                    }
                })
                .collect(),
            rows,
            files,
            messages: outcome
                .messages
                .iter()
                .filter(|m| m.status != "fmi2OK")
                .cloned()
                .collect(),
            settings,
            metrics: BTreeMap::new(),
        }
    }
}
