//! What the master's integration tests share: where the packaged FMUs and systems are, and
//! running the `cosim` binary. (Each test binary uses a part of it.)
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The workspace root.
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the master crate is inside the workspace")
        .to_path_buf()
}

/// `target/fmu`, where `cargo xtask package` puts heli.fmu.
pub fn fmu_dir() -> PathBuf {
    workspace_root().join("target/fmu")
}

/// A packaged file; panics with the command that makes it.
fn packaged(path: PathBuf) -> PathBuf {
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask package` first",
        path.display()
    );
    path
}

/// `target/fmu/heli.fmu`.
pub fn heli_fmu() -> PathBuf {
    packaged(fmu_dir().join("heli.fmu"))
}

/// `target/ssp/heli.ssp`.
pub fn heli_ssp() -> PathBuf {
    packaged(workspace_root().join("target/ssp/heli.ssp"))
}

/// The cosim binary run with `args`.
pub fn cosim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(args)
        .output()
        .expect("run cosim")
}

/// A path as a command-line argument.
pub fn p(path: &Path) -> &str {
    path.to_str().expect("UTF-8 path")
}
