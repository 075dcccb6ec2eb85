//! The tasks behind the subcommands.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::package::{FMUS, package_fmu, package_system, systems};
use crate::python;

/// What can go wrong in a task.
#[derive(Debug, thiserror::Error)]
pub enum TaskError {
    /// A command could not be started.
    #[error("cannot run {command}: {source}")]
    Spawn {
        /// The command line.
        command: String,
        /// The OS error.
        source: std::io::Error,
    },
    /// A command ran and failed.
    #[error("{command} failed ({status})")]
    Failed {
        /// The command line.
        command: String,
        /// Its exit status.
        status: std::process::ExitStatus,
    },
    /// File handling failed.
    #[error("{what}: {source}")]
    Io {
        /// What was being done.
        what: String,
        /// The OS error.
        source: std::io::Error,
    },
    /// Packaging failed.
    #[error(transparent)]
    Package(#[from] crate::package::PackageError),
    /// A prerequisite is missing.
    #[error("{0}")]
    Missing(String),
}

/// The workspace root (the parent of this crate's directory).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// Runs a command in the workspace root, failing on a non-zero exit.
pub fn run(cmd: &mut Command) -> Result<(), TaskError> {
    let line = format!("{cmd:?}");
    eprintln!("xtask: {line}");
    let status = cmd
        .current_dir(root())
        .status()
        .map_err(|source| TaskError::Spawn {
            command: line.clone(),
            source,
        })?;
    if status.success() {
        Ok(())
    } else {
        Err(TaskError::Failed {
            command: line,
            status,
        })
    }
}

fn cargo() -> Command {
    Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
}

/// `cargo xtask package`.
pub fn package() -> Result<(), TaskError> {
    crate::generate::model_descriptions(&root())?;
    for fmu in FMUS {
        run(cargo().args([
            "build",
            "--release",
            "--package",
            fmu.package,
            "--lib",
            "--features",
            "fmi-export",
        ]))?;
        let path = package_fmu(&root(), fmu)?;
        eprintln!("xtask: wrote {}", path.display());
    }
    for system in systems(&root()) {
        let path = package_system(&root(), &system)?;
        eprintln!("xtask: wrote {}", path.display());
    }
    Ok(())
}

/// The study's estimation grid with the thesis mode, its tables in out/reproduction.
pub fn reproduce(quick: bool) -> Result<(), TaskError> {
    let mut cmd = cargo();
    cmd.args([
        "run",
        "--release",
        "--package",
        "evaluation",
        "--bin",
        "thesis-reproduce",
        "--",
    ]);
    if quick {
        cmd.arg("--quick");
    }
    run(&mut cmd)
}

/// `cargo xtask demo [--out DIR]`: the README's main job, the closed-loop hover demonstration
/// through `cosim` (plant, online estimator, NN-RFC: attitude doublets, a lateral cyclic
/// fault at t = 20 s), then the fault scenarios' metrics for every controller variant, then
/// the smoke campaign and its report.
pub fn demo(out: Option<PathBuf>) -> Result<(), TaskError> {
    crate::system::ensure_packages(crate::system::DEMO_PACKAGES)?;
    package()?;
    run(cargo().args([
        "build",
        "--release",
        "--package",
        "master",
        "--bin",
        "cosim",
        "--package",
        "evaluation",
        "--bin",
        "closed-loop-eval",
    ]))?;
    let out = out.unwrap_or_else(|| root().join("out").join("demo"));
    run(Command::new(root().join("target/release/cosim"))
        .arg("run")
        .arg(root().join("target/ssp/closed_loop.ssp"))
        .arg("--scenario")
        .arg(root().join("scenarios/hover_fault.toml"))
        .arg("--out")
        .arg(&out))?;
    run(Command::new(root().join("target/release/closed-loop-eval"))
        .arg("--faults-only")
        .arg("--out")
        .arg(out.join("metrics")))?;
    // The smoke campaign (12 short runs: speeds x controllers x seeds), its report and its
    // summary tables; a second demo resumes it and makes nothing again.
    let campaign = out.join("campaign");
    run(Command::new(root().join("target/release/cosim"))
        .args(["campaign", "run"])
        .arg(root().join("campaigns/smoke.toml"))
        .arg("--out")
        .arg(&campaign))?;
    run(Command::new(root().join("target/release/cosim"))
        .args(["campaign", "report"])
        .arg(&campaign))?;
    run(Command::new(root().join("target/release/cosim"))
        .args(["campaign", "summary"])
        .arg(&campaign)
        .args(["--compare", "controller=nnrfc/plain_di"]))?;
    eprintln!("xtask: results in {}", out.display());
    Ok(())
}

/// `cargo xtask setup`: the Python environment and the external importers.
pub fn setup() -> Result<(), TaskError> {
    python::setup()?;
    crate::tools::ensure_fmi_sim()?;
    Ok(())
}

/// `cargo xtask test`: what CI runs. `quick` skips format and lint checks.
pub fn test(quick: bool) -> Result<(), TaskError> {
    crate::closure::check()?;
    crate::system::ensure_packages(crate::system::TEST_PACKAGES)?;
    if !quick {
        run(cargo().args(["fmt", "--all", "--", "--check"]))?;
        // In the release profile: the proc macros and build scripts it compiles are then the
        // ones the release build and tests below reuse, instead of a second, debug set.
        run(cargo().args([
            "clippy",
            "--release",
            "--workspace",
            "--all-targets",
            "--features",
            "evaluation/c-fixtures",
            "--",
            "-D",
            "warnings",
        ]))?;
    }
    let py = python::setup()?;
    crate::tools::ensure_fmi_sim()?;
    package()?;
    run(cargo().args(["test", "--workspace", "--release"]))?;
    run(Command::new(&py).args(["-m", "pytest", "-q", "tests/python"]))?;
    Ok(())
}
