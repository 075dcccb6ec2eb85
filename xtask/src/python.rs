//! The Python virtual environment the tests and the demo use (FMPy, numpy, scipy,
//! python-control, matplotlib, pytest at pinned versions).

use std::path::PathBuf;
use std::process::Command;

use crate::tasks::{TaskError, root, run};

/// The pinned requirements file.
const REQUIREMENTS: &str = "tests/python/requirements.txt";

/// Creates `.venv` if needed and installs the requirements when they changed; returns the
/// interpreter.
pub fn setup() -> Result<PathBuf, TaskError> {
    let venv = root().join(".venv");
    let python = venv.join("bin").join("python");
    if !python.exists() {
        let system = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
        run(Command::new(&system).args(["-m", "venv"]).arg(&venv)).map_err(|e| {
            TaskError::Missing(format!(
                "{e}: a Python 3 with the venv module is needed (Debian: apt-get install python3-venv)"
            ))
        })?;
    }
    let wanted =
        std::fs::read_to_string(root().join(REQUIREMENTS)).map_err(|source| TaskError::Io {
            what: format!("reading {REQUIREMENTS}"),
            source,
        })?;
    let stamp = venv.join("installed-requirements.txt");
    if std::fs::read_to_string(&stamp).ok().as_deref() != Some(wanted.as_str()) {
        run(Command::new(&python).args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            "-r",
            REQUIREMENTS,
        ]))?;
        std::fs::write(&stamp, &wanted).map_err(|source| TaskError::Io {
            what: "recording the installed requirements".into(),
            source,
        })?;
    }
    Ok(python)
}
