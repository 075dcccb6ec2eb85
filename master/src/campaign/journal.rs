//! The campaign's journal, `runs.jsonl` in its output folder: one JSON line per finished
//! run, appended and flushed as each run ends, so a campaign that is killed loses at most
//! the runs in flight. Resuming reads it back; `runs.parquet` is made from it. The local
//! pool and the Dask driver write the same lines.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::CampaignError;
use super::expand::{Place, RunSpec};
use super::origin::Origin;

/// The journal's file name.
pub const JOURNAL: &str = "runs.jsonl";

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Ran to its stop time.
    Ok,
    /// Refused, stopped early by an FMU, or its worker process died.
    Failed,
}

/// One finished run: what defined it and what came out.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// The run's id and place in the campaign.
    #[serde(flatten)]
    pub place: Place,
    /// How it ended.
    pub status: Status,
    /// Why it failed (the run's ending or the worker's death), if it did.
    pub error: Option<String>,
    /// Metric name → number, Boolean, or null (nothing to report).
    pub metrics: BTreeMap<String, serde_json::Value>,
    /// Wall-clock time of the run in its worker (s): loading, setting up and running.
    pub wall_time_s: f64,
    /// Which worker made it (`local-2`, a Dask worker's address).
    pub worker: String,
}

impl Row {
    /// A row for `spec` with the outcome given.
    pub fn new(spec: &RunSpec, status: Status, error: Option<String>, worker: &str) -> Self {
        Self {
            place: spec.place.clone(),
            status,
            error,
            metrics: BTreeMap::new(),
            wall_time_s: 0.0,
            worker: worker.to_owned(),
        }
    }
}

/// The journal of a campaign folder: the rows read back, and the file to append to.
pub struct Journal {
    path: PathBuf,
    file: std::fs::File,
    /// Latest row per run id.
    rows: BTreeMap<String, Row>,
    /// Lines that did not parse (a line cut short when a campaign was killed).
    pub skipped_lines: usize,
}

fn io(path: &Path, e: std::io::Error) -> CampaignError {
    CampaignError::Output(format!("{}: {e}", path.display()))
}

impl Journal {
    /// Opens (or starts) the journal in `dir`, creating the folder.
    pub fn open(dir: &Path) -> Result<Self, CampaignError> {
        std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
        let path = dir.join(JOURNAL);
        let (rows, skipped_lines) = read_rows(&path)?;
        let mut file = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&path)
            .map_err(|e| io(&path, e))?;
        // A line cut short by a kill is ended, so that the next row starts a line of its own.
        let cut_short = std::fs::read(&path)
            .map_err(|e| io(&path, e))?
            .last()
            .is_some_and(|&b| b != b'\n');
        if cut_short {
            file.write_all(b"\n").map_err(|e| io(&path, e))?;
        }
        Ok(Self {
            path,
            file,
            rows,
            skipped_lines,
        })
    }

    /// The latest row of run `id`, if it has finished before.
    pub fn get(&self, id: &str) -> Option<&Row> {
        self.rows.get(id)
    }

    /// Every run's latest row, in expansion order.
    pub fn rows(&self) -> Vec<&Row> {
        let mut rows: Vec<&Row> = self.rows.values().collect();
        rows.sort_by_key(|r| (r.place.index, r.place.id.clone()));
        rows
    }

    /// The rows of the runs the folder's campaign has now (the ids `campaign.json` lists,
    /// written by `cosim campaign run` and `expand --pending`), in expansion order: rows of
    /// runs a campaign file no longer has (an edited grid, a rebuilt FMU) are left out.
    /// Every row if the folder does not say.
    pub fn current_rows(&self) -> Vec<&Row> {
        let dir = self.path.parent().unwrap_or(Path::new("."));
        let ids: Option<std::collections::BTreeSet<String>> =
            Origin::read(dir).map(|o| o.runs.into_iter().collect());
        self.rows()
            .into_iter()
            .filter(|r| ids.as_ref().is_none_or(|ids| ids.contains(&r.place.id)))
            .collect()
    }

    /// Appends a row (one line, flushed) and keeps it as the run's latest.
    pub fn append(&mut self, row: Row) -> Result<(), CampaignError> {
        let line = serde_json::to_string(&row)
            .map_err(|e| CampaignError::Output(format!("a row as JSON: {e}")))?;
        self.file
            .write_all(format!("{line}\n").as_bytes())
            .and_then(|()| self.file.flush())
            .map_err(|e| io(&self.path, e))?;
        self.rows.insert(row.place.id.clone(), row);
        Ok(())
    }
}

/// The rows of a journal file (none if it does not exist), latest per id, and how many
/// lines did not parse.
pub fn read_rows(path: &Path) -> Result<(BTreeMap<String, Row>, usize), CampaignError> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
        Err(e) => return Err(io(path, e)),
    };
    let mut rows = BTreeMap::new();
    let mut skipped = 0;
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        match serde_json::from_str::<Row>(line) {
            Ok(row) => {
                rows.insert(row.place.id.clone(), row);
            }
            Err(_) => skipped += 1,
        }
    }
    Ok((rows, skipped))
}
