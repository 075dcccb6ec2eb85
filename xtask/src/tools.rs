//! External importers the cross-check tests run as programs: rust-fmi's simulator
//! `fmi-sim`, built from crates.io at a pinned version into `target/tools/bin` (default
//! features: 0.7.0 does not build without `fmi3`). It is built unoptimised (`--debug`): it
//! only steps our FMUs, which are release builds, and an optimised build of it and its
//! dependencies costs CI minutes for nothing.

use std::path::PathBuf;
use std::process::Command;

use crate::tasks::{TaskError, root, run};

/// The pinned fmi-sim release (its own Cargo.lock is used, `--locked`).
const FMI_SIM_VERSION: &str = "0.7.0";

/// Installs `fmi-sim` unless the pinned version is already there; returns the executable.
pub fn ensure_fmi_sim() -> Result<PathBuf, TaskError> {
    let tools = root().join("target").join("tools");
    let exe = tools.join("bin").join("fmi-sim");
    let stamp = tools.join("fmi-sim.version");
    let current = std::fs::read_to_string(&stamp).ok();
    if exe.exists() && current.as_deref() == Some(FMI_SIM_VERSION) {
        return Ok(exe);
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    run(Command::new(cargo)
        .args([
            "install",
            "fmi-sim",
            "--locked",
            "--force",
            "--debug",
            "--version",
        ])
        .arg(format!("={FMI_SIM_VERSION}"))
        .arg("--root")
        .arg(&tools)
        .arg("--target-dir")
        .arg(tools.join("build")))?;
    std::fs::write(&stamp, FMI_SIM_VERSION).map_err(|source| TaskError::Io {
        what: format!("writing {}", stamp.display()),
        source,
    })?;
    Ok(exe)
}
