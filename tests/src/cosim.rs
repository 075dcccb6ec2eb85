//! Helpers of the cross-checks of the `master` crate (cosim): packaging test systems into
//! `.ssp` archives, running the FMPy side, and comparing tables column by column. Running a
//! system into memory and the table it gives are `evaluation::cosim`.

use std::path::{Path, PathBuf};
use std::process::Command;

pub use evaluation::cosim::{MasterRun, Table};
use master::engine::Simulation;

use crate::{venv_python, workspace_root};

/// The cross-checks' view of a recorded table: columns that must be there.
pub trait Recorded {
    /// A column by name; panics with what was recorded.
    fn col(&self, name: &str) -> Vec<f64>;
}

impl Recorded for Table {
    fn col(&self, name: &str) -> Vec<f64> {
        self.column(name).unwrap_or_else(|e| panic!("{e}"))
    }
}

/// Reads a CSV the Python tools wrote; panics with the reason.
pub fn read_csv(path: &Path) -> Table {
    Table::read_csv(path).unwrap_or_else(|e| panic!("{e}"))
}

/// [`evaluation::cosim::prepare`]; panics with cosim's message.
pub fn prepare(system: &Path, scenario: &str, dir: &Path) -> Simulation {
    evaluation::cosim::prepare(system, scenario, dir)
        .unwrap_or_else(|e| panic!("{}: {e}\n{scenario}", system.display()))
}

/// [`evaluation::cosim::run_master`]; panics with cosim's message.
pub fn run_master(system: &Path, scenario: &str, dir: &Path) -> MasterRun {
    evaluation::cosim::run_master(system, scenario, dir)
        .unwrap_or_else(|e| panic!("{}: {e}\n{scenario}", system.display()))
}

/// [`evaluation::cosim::package_ssp`]; panics with the reason.
pub fn package_ssp(ssd: &Path, resources: &[(&str, &Path)], out: &Path) {
    evaluation::cosim::package_ssp(ssd, resources, out).unwrap_or_else(|e| panic!("{e}"));
}

/// `target/ssp/<name>`, a system `cargo xtask package` builds; panics with that command.
pub fn ssp_path(name: &str) -> PathBuf {
    let path = workspace_root().join("target/ssp").join(name);
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask package` first (`cargo xtask test` does)",
        path.display()
    );
    path
}

/// `target/ssp/heli.ssp`; panics with the command that builds it.
pub fn heli_ssp() -> PathBuf {
    ssp_path("heli.ssp")
}

/// A test system of `tests/systems/<name>/SystemStructure.ssd`.
pub fn test_system(name: &str) -> PathBuf {
    workspace_root()
        .join("tests/systems")
        .join(name)
        .join("SystemStructure.ssd")
}

/// A cross-check tool of `tests/python/tools/`.
pub fn cross_check_tool(script: &str) -> PathBuf {
    workspace_root().join("tests/python/tools").join(script)
}

/// Runs the Python `script` (a cross-check tool, or an analysis tool of
/// `evaluation/python/`) with the project's Python and `args`; panics with its output on
/// failure.
pub fn run_python_tool(script: &Path, args: &[&std::ffi::OsStr]) {
    let out = Command::new(venv_python())
        .arg(script)
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", script.display()));
    assert!(
        out.status.success(),
        "{} failed:\n{}{}",
        script.display(),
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
        &cross_check_tool("fmpy_ssp_run.py"),
        &[ssp.as_os_str(), spec_path.as_os_str(), out.as_os_str()],
    );
    read_csv(&out)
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
