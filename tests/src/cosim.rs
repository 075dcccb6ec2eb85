//! Helpers of the cross-checks of the `master` crate (cosim): running a system with a
//! scenario into memory, packaging test systems into `.ssp` archives, reading the CSV files
//! the Python tools write, and comparing tables column by column.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use master::engine::{RowSink, RunOptions, RunOutcome, Settings, Simulation};
use master::error::CosimError;
use master::scenario::Scenario;
use master::system::ResolvedSystem;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::{venv_python, workspace_root};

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
    /// The index of a column; panics with the available names.
    pub fn index(&self, name: &str) -> usize {
        self.names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("no column {name} among {:?}", self.names))
    }

    /// A column by name; panics if there is none.
    pub fn column(&self, name: &str) -> Vec<f64> {
        let i = self.index(name);
        self.rows.iter().map(|r| r[i]).collect()
    }

    /// Reads a CSV with a header `time,<names>` (numbers in any form `f64` parses, `True` and
    /// `False` as 1 and 0).
    pub fn read_csv(path: &Path) -> Self {
        let text =
            std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header = lines
            .next()
            .unwrap_or_else(|| panic!("{}: empty", path.display()));
        let mut names: Vec<String> = header.split(',').map(|s| s.trim().to_owned()).collect();
        assert_eq!(
            names.first().map(String::as_str),
            Some("time"),
            "{}: the first column is not time",
            path.display()
        );
        names.remove(0);
        let mut table = Self {
            names,
            ..Self::default()
        };
        for (n, line) in lines.enumerate() {
            let cells: Vec<f64> = line
                .split(',')
                .map(|c| match c.trim() {
                    "True" => 1.0,
                    "False" => 0.0,
                    c => c.parse().unwrap_or_else(|_| {
                        panic!("{}: row {}: {c:?} is not a number", path.display(), n + 1)
                    }),
                })
                .collect();
            assert_eq!(
                cells.len(),
                table.names.len() + 1,
                "{}: row {} has {} cells",
                path.display(),
                n + 1,
                cells.len()
            );
            table.times.push(cells[0]);
            table.rows.push(cells[1..].to_vec());
        }
        table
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
/// files resolve against `dir`); panics with the master's message on failure.
pub fn prepare(system: &Path, scenario: &str, dir: &Path) -> Simulation {
    let sys = ResolvedSystem::load(system, &[])
        .unwrap_or_else(|e| panic!("cosim cannot load {}: {e}", system.display()));
    let scen = Scenario::parse(scenario, dir)
        .unwrap_or_else(|e| panic!("cosim refuses the scenario: {e}\n{scenario}"));
    Simulation::prepare(sys, scen, RunOptions::default())
        .unwrap_or_else(|e| panic!("cosim cannot prepare {}: {e}", system.display()))
}

/// Runs `system` with `scenario` into memory (see [`prepare`]).
pub fn run_master(system: &Path, scenario: &str, dir: &Path) -> MasterRun {
    let sim = prepare(system, scenario, dir);
    let mut table = Table::default();
    let outcome = sim
        .run(&mut table, &mut |_, _| {})
        .unwrap_or_else(|e| panic!("cosim run of {} failed: {e}", system.display()));
    MasterRun {
        table,
        outcome,
        settings: sim.settings().clone(),
    }
}

/// `target/ssp/heli.ssp`; panics with the command that builds it.
pub fn heli_ssp() -> PathBuf {
    let path = workspace_root().join("target/ssp/heli.ssp");
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask package` first (`cargo xtask test` does)",
        path.display()
    );
    path
}

/// A test system of `tests/systems/<name>/SystemStructure.ssd`.
pub fn test_system(name: &str) -> PathBuf {
    workspace_root()
        .join("tests/systems")
        .join(name)
        .join("SystemStructure.ssd")
}

/// Writes an `.ssp` archive: `SystemStructure.ssd` from `ssd` and each `(name, file)` of
/// `resources` as `resources/<name>` (stored, fixed timestamps).
pub fn package_ssp(ssd: &Path, resources: &[(&str, &Path)], out: &Path) {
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
    write().unwrap_or_else(|e| panic!("writing {}: {e}", out.display()));
}

/// Runs `tests/python/tools/<script>` with the project's Python and `args`; panics with its
/// output on failure.
pub fn run_python_tool(script: &str, args: &[&std::ffi::OsStr]) {
    let out = Command::new(venv_python())
        .arg(workspace_root().join("tests/python/tools").join(script))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {script}: {e}"));
    assert!(
        out.status.success(),
        "{script} failed:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Runs `ssp` in `fmpy.ssp.simulate_ssp` with the JSON `spec` of `fmpy_ssp_run.py` and returns
/// every connector it recorded.
pub fn run_fmpy_ssp(ssp: &Path, spec: &serde_json::Value, dir: &Path) -> Table {
    let spec_path = dir.join("fmpy_ssp_spec.json");
    let out = dir.join("fmpy_ssp.csv");
    std::fs::write(&spec_path, spec.to_string()).expect("write the FMPy spec");
    run_python_tool(
        "fmpy_ssp_run.py",
        &[ssp.as_os_str(), spec_path.as_os_str(), out.as_os_str()],
    );
    Table::read_csv(&out)
}

/// The largest relative difference |a - b| / max(|a|, |b|) over two equal-length slices
/// (0 where both are 0), with the index where it occurs.
pub fn max_relative_difference(a: &[f64], b: &[f64]) -> (f64, usize) {
    assert_eq!(a.len(), b.len(), "lengths");
    let mut worst = (0.0, 0);
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        let scale = x.abs().max(y.abs());
        let d = if x == y { 0.0 } else { (x - y).abs() / scale };
        if d > worst.0 || d.is_nan() {
            worst = (d, k);
        }
    }
    worst
}

/// Whether two slices are equal bit for bit.
pub fn bitwise_equal(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}
