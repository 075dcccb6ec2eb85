//! Where the workspace keeps what the studies read: packaged FMUs and systems, scenarios,
//! the Python environment and the analysis tools.

use std::path::{Path, PathBuf};

use crate::EvalError;

/// The workspace root.
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from(".."))
}

/// A file the packaging step writes (`target/fmu/<name>.fmu`, `target/ssp/<name>.ssp`), or
/// the error naming the command that writes it.
pub fn packaged(relative: &str) -> Result<PathBuf, EvalError> {
    built(relative, "run `cargo xtask package`")
}

/// A file of the workspace that a build step writes, or the error naming `remedy`, the
/// command that writes it.
pub fn built(relative: &str, remedy: &'static str) -> Result<PathBuf, EvalError> {
    let path = workspace_root().join(relative);
    if path.exists() {
        Ok(path)
    } else {
        Err(EvalError::Missing { path, remedy })
    }
}

/// The interpreter of the project's Python environment (`.venv`, or the one the environment
/// variable `TESTBED_VENV` names), or the error naming the command that creates it.
pub fn venv_python() -> Result<PathBuf, EvalError> {
    let venv = std::env::var_os("TESTBED_VENV")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join(".venv"));
    let python = venv.join("bin/python");
    if python.exists() {
        Ok(python)
    } else {
        Err(EvalError::Missing {
            path: python,
            remedy: "this needs the project's Python environment: run `cargo xtask setup`",
        })
    }
}

/// An analysis tool of `evaluation/python/`.
pub fn python_tool(script: &str) -> PathBuf {
    workspace_root().join("evaluation/python").join(script)
}
