//! What can stop a study: a missing prerequisite, a run cosim refused or could not finish,
//! a recorded column that is not there, a tool that failed, a file that could not be written.

use std::path::PathBuf;

/// Why a study could not go on.
#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    /// A file the study needs does not exist.
    #[error("{} is missing: {remedy}", path.display())]
    Missing {
        /// The file.
        path: PathBuf,
        /// What makes it.
        remedy: &'static str,
    },
    /// cosim refused or failed a run.
    #[error("cosim: {0}")]
    Cosim(#[from] master::error::CosimError),
    /// A run's table has no such column.
    #[error("no recorded column {name} (recorded: {available})")]
    NoColumn {
        /// The column asked for.
        name: String,
        /// What was recorded.
        available: String,
    },
    /// A file could not be read, parsed or written.
    #[error("{}: {why}", path.display())]
    File {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        why: String,
    },
    /// An external tool ran and failed, or could not be started.
    #[error("{tool}: {why}")]
    Tool {
        /// The tool.
        tool: String,
        /// Its output or the OS error.
        why: String,
    },
    /// A direct library run (plant, estimator or controller) failed.
    #[error("{0}")]
    Model(String),
}

impl EvalError {
    /// An I/O or parse error on `path`.
    pub fn file(path: impl Into<PathBuf>, why: impl std::fmt::Display) -> Self {
        Self::File {
            path: path.into(),
            why: why.to_string(),
        }
    }
}

impl EvalError {
    /// The exit code a binary ends with: 2 for a missing prerequisite (a usage problem the
    /// message says how to fix), 5 for a file that could not be written, 4 otherwise.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Missing { .. } => 2,
            Self::File { .. } => 5,
            _ => 4,
        }
    }
}

/// Runs a binary's body: on an error, its one-line message after the binary's name on
/// stderr and the matching exit code.
pub fn run_main(
    binary: &str,
    body: impl FnOnce() -> Result<(), EvalError>,
) -> std::process::ExitCode {
    match body() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{binary}: {e}");
            std::process::ExitCode::from(e.exit_code())
        }
    }
}
