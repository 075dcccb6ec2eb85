//! The main job's build closure: the crates `cargo xtask demo` builds must not include the
//! cross-checks' bindings generator (rust-fmi's `fmi-sys` runs bindgen, which needs
//! libclang), so that the demo runs on a machine with only a Rust toolchain.

use std::process::Command;

use crate::tasks::{TaskError, root};

/// The packages the main job builds: the FMUs, cosim and the evaluation binaries.
pub const MAIN_JOB_PACKAGES: &[&str] = &[
    "fmu-heli",
    "fmu-estimator",
    "fmu-nnrfc",
    "master",
    "evaluation",
];

/// Crates that must not be in the main job's closure.
pub const FORBIDDEN: &[&str] = &["bindgen", "clang-sys", "fmi-sys"];

/// The forbidden crates in `cargo tree`'s output (one `name vX` per line), if any.
pub fn forbidden_in(tree: &str) -> Vec<String> {
    let mut found: Vec<String> = tree
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .filter(|name| FORBIDDEN.contains(name))
        .map(str::to_owned)
        .collect();
    found.sort();
    found.dedup();
    found
}

/// Fails when a forbidden crate is a normal or build dependency of the main job.
pub fn check() -> Result<(), TaskError> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.current_dir(root())
        .args(["tree", "--edges", "normal,build", "--prefix", "none"])
        .args([
            "--features",
            "fmu-heli/fmi-export,fmu-estimator/fmi-export,fmu-nnrfc/fmi-export",
        ]);
    for p in MAIN_JOB_PACKAGES {
        cmd.args(["--package", p]);
    }
    let line = format!("{cmd:?}");
    eprintln!("xtask: {line}");
    let out = cmd.output().map_err(|source| TaskError::Spawn {
        command: line.clone(),
        source,
    })?;
    if !out.status.success() {
        return Err(TaskError::Failed {
            command: line,
            status: out.status,
        });
    }
    let found = forbidden_in(&String::from_utf8_lossy(&out.stdout));
    if found.is_empty() {
        eprintln!(
            "xtask: the main job's build closure has no {}",
            FORBIDDEN.join(", ")
        );
        Ok(())
    } else {
        Err(TaskError::Missing(format!(
            "the main job ({}) depends on {}: those need libclang, which a fresh machine lacks",
            MAIN_JOB_PACKAGES.join(", "),
            found.join(", ")
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bindgen_line_is_found_and_a_clean_tree_passes() {
        let tree = "master v0.1.0 (/w/master)\nbindgen v0.72.1\nzip v9.9.0\nbindgen v0.72.1\n";
        assert_eq!(forbidden_in(tree), vec!["bindgen".to_string()]);
        assert!(forbidden_in("master v0.1.0\nbindgenx v1\nzip v9\n").is_empty());
    }
}
