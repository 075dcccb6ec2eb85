//! Running a system through cosim's engine into memory, and the table of named columns
//! the runs and the Python tools' CSV files are read into.

use std::io::Write;
use std::path::Path;

use master::engine::{RowSink, RunOptions, RunOutcome, Settings, Simulation};
use master::error::CosimError;
use master::scenario::Scenario;
use master::system::ResolvedSystem;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::EvalError;

/// Rows with named columns; `time` is kept apart.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table {
    /// Column names (after `time`).
    pub names: Vec<String>,
    /// The time of each row.
    pub times: Vec<f64>,
    /// Rows, in `names` order.
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// The index of a column, or the error listing what was recorded.
    pub fn index(&self, name: &str) -> Result<usize, EvalError> {
        self.names
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| EvalError::NoColumn {
                name: name.to_owned(),
                available: self.names.join(", "),
            })
    }

    /// A column by name.
    pub fn column(&self, name: &str) -> Result<Vec<f64>, EvalError> {
        let i = self.index(name)?;
        Ok(self.rows.iter().map(|r| r[i]).collect())
    }

    /// Reads a CSV with a header `time,<names>` (numbers in any form `f64` parses, `True` and
    /// `False` as 1 and 0).
    pub fn read_csv(path: &Path) -> Result<Self, EvalError> {
        let text = std::fs::read_to_string(path).map_err(|e| EvalError::file(path, e))?;
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header = lines.next().ok_or_else(|| EvalError::file(path, "empty"))?;
        let mut names: Vec<String> = header.split(',').map(|s| s.trim().to_owned()).collect();
        if names.first().map(String::as_str) != Some("time") {
            return Err(EvalError::file(path, "the first column is not time"));
        }
        names.remove(0);
        let mut table = Self {
            names,
            ..Self::default()
        };
        for (n, line) in lines.enumerate() {
            let cells = line
                .split(',')
                .map(|c| match c.trim() {
                    "True" => Ok(1.0),
                    "False" => Ok(0.0),
                    c => c.parse().map_err(|_| {
                        EvalError::file(path, format!("row {}: {c:?} is not a number", n + 1))
                    }),
                })
                .collect::<Result<Vec<f64>, _>>()?;
            if cells.len() != table.names.len() + 1 {
                return Err(EvalError::file(
                    path,
                    format!("row {} has {} cells", n + 1, cells.len()),
                ));
            }
            table.times.push(cells[0]);
            table.rows.push(cells[1..].to_vec());
        }
        Ok(table)
    }
}

impl RowSink for Table {
    fn header(&mut self, names: &[String]) -> Result<(), CosimError> {
        self.names = names.to_vec();
        Ok(())
    }

    fn row(&mut self, time: f64, values: &[f64]) -> Result<(), CosimError> {
        self.times.push(time);
        self.rows.push(values.to_vec());
        Ok(())
    }
}

/// What a master run gave.
#[derive(Debug)]
pub struct MasterRun {
    /// The recorded rows.
    pub table: Table,
    /// How it ended.
    pub outcome: RunOutcome,
    /// The settings it used (component order included).
    pub settings: Settings,
}

/// Prepares `system` (an `.ssp` or `.ssd`) with the scenario `scenario` (TOML text; table
/// files resolve against `dir`).
pub fn prepare(system: &Path, scenario: &str, dir: &Path) -> Result<Simulation, EvalError> {
    let sys = ResolvedSystem::load(system, &[])?;
    let scen = Scenario::parse(scenario, dir).map_err(master::error::CosimError::from)?;
    Ok(Simulation::prepare(sys, scen, RunOptions::default())?)
}

/// Runs `system` with `scenario` into memory (see [`prepare`]). A run that fails or stops
/// early is not an error: its outcome says how it ended.
pub fn run_master(system: &Path, scenario: &str, dir: &Path) -> Result<MasterRun, EvalError> {
    let sim = prepare(system, scenario, dir)?;
    let mut table = Table::default();
    let outcome = sim.run(&mut table, &mut |_, _| {})?;
    Ok(MasterRun {
        table,
        outcome,
        settings: sim.settings().clone(),
    })
}

/// Writes an `.ssp` archive: `SystemStructure.ssd` from `ssd` and each `(name, file)` of
/// `resources` as `resources/<name>` (stored, fixed timestamps).
pub fn package_ssp(ssd: &Path, resources: &[(&str, &Path)], out: &Path) -> Result<(), EvalError> {
    let write = || -> zip::result::ZipResult<()> {
        let mut zip = ZipWriter::new(std::fs::File::create(out)?);
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Stored)
            .last_modified_time(DateTime::default())
            .unix_permissions(0o644);
        zip.start_file("SystemStructure.ssd", options)?;
        zip.write_all(&std::fs::read(ssd)?)?;
        zip.add_directory("resources/", options)?;
        for (name, file) in resources {
            zip.start_file(format!("resources/{name}"), options)?;
            zip.write_all(&std::fs::read(file)?)?;
        }
        zip.finish()?;
        Ok(())
    };
    write().map_err(|e| EvalError::file(out, e))
}
