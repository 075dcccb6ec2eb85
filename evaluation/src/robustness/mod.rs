//! Robustness of the controller as shipped, measured the ways adaptive flight controllers
//! are: the broken-loop sweep with adaptation on, a linear analysis with the adaptive
//! element's update law in the loop, margins by simulation, deliberately bad estimates,
//! flights without excitation and with the plant's parameters off nominal.

pub mod bad_estimates;
pub mod linear;
pub mod model_error;
pub mod trained_margins;

use std::path::{Path, PathBuf};

use master::engine::Ending;

use crate::EvalError;
use crate::closed_loop_cases::{Case, Extras, Metrics, Variant, metrics, scenario_with};
use crate::cosim::{Table, run_master};

/// One flight and what it left.
#[derive(Debug)]
pub struct Flight {
    /// The recorded rows.
    pub table: Table,
    /// The case's metrics.
    pub metrics: Metrics,
    /// The controller snapshots written: (time s, file).
    pub snapshots: Vec<(f64, PathBuf)>,
}

/// Flies `case` by `variant` with `extras` through cosim on `ssp`; with `snapshots`
/// (times, directory, file stem) nnrfc's state is saved at those times as
/// `<stem>@<time>.fmustate` in the directory.
pub fn fly(
    ssp: &Path,
    case: &Case,
    variant: &Variant,
    extras: &Extras,
    snapshots: Option<(&[f64], &Path, &str)>,
) -> Result<Flight, EvalError> {
    let mut extras = extras.clone();
    if let Some((times, _, _)) = snapshots {
        let list: Vec<String> = times.iter().map(|t| format!("{t:?}")).collect();
        extras.toml.push_str(&format!(
            "\n[snapshots]\ntimes = [{}]\ncomponents = [\"nnrfc\"]\n",
            list.join(", ")
        ));
    }
    let scenarios = crate::paths::workspace_root().join("scenarios");
    let run = run_master(ssp, &scenario_with(case, variant, &extras), &scenarios)?;
    let completed = run.outcome.ending == Ending::Completed;
    let mut written = Vec::new();
    if let Some((_, dir, stem)) = snapshots {
        for s in &run.outcome.snapshots {
            let bytes = s.state.as_ref().map_err(|why| EvalError::Tool {
                tool: format!("nnrfc snapshot at {} s", s.time),
                why: why.clone(),
            })?;
            let path = dir.join(format!("{stem}@{:.2}.fmustate", s.time));
            std::fs::write(&path, bytes).map_err(|e| EvalError::file(&path, e))?;
            written.push((s.time, path));
        }
    }
    Ok(Flight {
        metrics: metrics(case, &run.table, completed)?,
        table: run.table,
        snapshots: written,
    })
}

/// What a derivative's `.ok` steps claimed in a flight, against the derivative in effect.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct OkTally {
    /// Steps with `.ok` true.
    pub ok: usize,
    /// Of those, steps whose `.ci95` interval holds the truth.
    pub covered: usize,
    /// Of those, steps more than 40% off the truth.
    pub false_ok: usize,
}

impl std::ops::AddAssign for OkTally {
    fn add_assign(&mut self, other: Self) {
        self.ok += other.ok;
        self.covered += other.covered;
        self.false_ok += other.false_ok;
    }
}

/// The signals [`ok_steps`] reads for each of `derivatives`, to record in a flight: the
/// estimator's output, its `.ok` and `.ci95`, and the plant's derivative in effect.
pub fn estimate_signals(derivatives: &[&str]) -> Vec<String> {
    derivatives
        .iter()
        .flat_map(|d| {
            [
                format!("estimator.{d}"),
                format!("estimator.{d}.ok"),
                format!("estimator.{d}.ci95"),
                format!("heli.truth.{d}"),
            ]
        })
        .collect()
}

/// A derivative's `.ok` steps in a recorded flight, from a time on.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct OkSteps {
    /// Recorded rows from that time on.
    pub rows: usize,
    /// What the `.ok` ones claimed.
    pub tally: OkTally,
    /// |value − truth| / |truth| at each `.ok` step, sorted.
    pub relative_errors: Vec<f64>,
}

impl OkSteps {
    /// The share of the rows at which it was `.ok` (0 with no rows).
    pub fn share(&self) -> f64 {
        if self.rows == 0 {
            0.0
        } else {
            self.tally.ok as f64 / self.rows as f64
        }
    }

    /// The median relative error over the `.ok` steps (None if there are none).
    pub fn median_error(&self) -> Option<f64> {
        self.relative_errors
            .get(self.relative_errors.len() / 2)
            .copied()
    }
}

/// Reads the rows from `from` (s) on: how many, and at those where `value.ok` is true how
/// many have |value − truth| ≤ `value.ci95`, how many |value − truth| > 0.4 |truth|, and the
/// relative errors.
pub fn ok_steps(table: &Table, value: &str, truth: &str, from: f64) -> Result<OkSteps, EvalError> {
    let v = table.column(value)?;
    let ok = table.column(&format!("{value}.ok"))?;
    let ci = table.column(&format!("{value}.ci95"))?;
    let t = table.column(truth)?;
    let mut steps = OkSteps::default();
    for (i, &time) in table.times.iter().enumerate() {
        if time < from {
            continue;
        }
        steps.rows += 1;
        if ok[i] == 0.0 {
            continue;
        }
        let error = (v[i] - t[i]).abs();
        steps.tally.ok += 1;
        steps.tally.covered += usize::from(error <= ci[i]);
        steps.tally.false_ok += usize::from(error > 0.4 * t[i].abs());
        steps.relative_errors.push((error / t[i]).abs());
    }
    steps.relative_errors.sort_by(f64::total_cmp);
    Ok(steps)
}
