//! `cargo xtask <task>`: the project's documented commands.
//!
//! - `package`: release cdylibs of every FMU, zipped to `target/fmu/<name>.fmu`.
//! - `setup`: the Python virtual environment `.venv` with the pinned test requirements and
//!   rust-fmi's `fmi-sim` in `target/tools/bin`.
//! - `demo`: the main job (package, then the scenario the README names).
//! - `test`: everything CI runs (system packages, format, lints, Rust tests, Python tests).

mod docs;
mod package;
mod python;
mod system;
mod tasks;
mod tools;

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("package") => tasks::package(),
        Some("setup") => tasks::setup(),
        Some("demo") => tasks::demo(&args[1..]),
        Some("test") => tasks::test(&args[1..]),
        _ => {
            eprintln!(
                "usage: cargo xtask <package | setup | demo [--out DIR] | test [--quick]>\n\
                 package  build the FMUs into target/fmu/\n\
                 setup    create .venv (pinned Python requirements), install fmi-sim\n\
                 demo     package and fly the hover estimation flight through cosim (results in out/demo)\n\
                 test     format check, clippy, Rust and Python tests (what CI runs)"
            );
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}
