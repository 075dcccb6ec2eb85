//! System packages the tests need beyond the Rust toolchain, installed from Debian's
//! archive when missing: libclang-dev (rust-fmi's `fmi-sys` runs bindgen on the FMI
//! headers), python3-venv (the pinned Python environment) and fonts-dejavu-core (the font
//! cosim's plots are labelled with).

use std::process::Command;

use crate::tasks::{TaskError, run};

/// Debian packages the test suite needs.
pub const TEST_PACKAGES: &[&str] = &["libclang-dev", "python3-venv", "fonts-dejavu-core"];
/// Debian packages the demo needs (the plots' font).
pub const DEMO_PACKAGES: &[&str] = &["fonts-dejavu-core"];

fn installed(package: &str) -> Option<bool> {
    let out = Command::new("dpkg-query")
        .args(["-W", "-f=${Status}", package])
        .output()
        .ok()?;
    Some(String::from_utf8_lossy(&out.stdout).contains("install ok installed"))
}

fn python_has_venv() -> bool {
    let python = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    Command::new(python)
        .args(["-c", "import venv, ensurepip"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

fn is_root() -> bool {
    Command::new("id")
        .arg("-u")
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim() == "0")
        .unwrap_or(false)
}

/// Installs the missing packages with apt-get (as root, or through `sudo -n`); on a
/// machine without dpkg it assumes the user provides them.
pub fn ensure_packages(packages: &[&str]) -> Result<(), TaskError> {
    let missing: Vec<&str> = packages
        .iter()
        .copied()
        .filter(|p| match installed(p) {
            Some(true) => false,
            Some(false) => !(*p == "python3-venv" && python_has_venv()),
            None => false,
        })
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    let sudo: &[&str] = if is_root() { &[] } else { &["sudo", "-n"] };
    let apt = |args: &[&str]| {
        let mut line: Vec<&str> = sudo.to_vec();
        line.push("apt-get");
        line.extend_from_slice(args);
        let mut cmd = Command::new(line[0]);
        cmd.args(&line[1..])
            .env("DEBIAN_FRONTEND", "noninteractive");
        run(&mut cmd)
    };
    let mut install = vec!["install", "-y", "-q"];
    install.extend_from_slice(&missing);
    apt(&["update", "-q"])
        .and_then(|_| apt(&install))
        .map_err(|e| {
            TaskError::Missing(format!(
                "{e}\nthe tests need the Debian packages {}: install them with\n  sudo apt-get install {}",
                missing.join(", "),
                missing.join(" ")
            ))
        })
}
