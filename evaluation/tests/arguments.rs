//! Every evaluation and benchmark binary refuses an argument it does not know (a misspelt
//! `--fault-only` once silently ran the whole closed-loop evaluation) with clap's usage
//! error and exit code 2, before doing any work.

use std::process::Command;

fn refuses(exe: &str, args: &[&str]) {
    let out = Command::new(exe)
        .args(args)
        .output()
        .expect("run the binary");
    assert_eq!(out.status.code(), Some(2), "{exe} {args:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("unexpected argument"), "{exe}: {err}");
}

#[test]
fn misspelt_flags_are_errors() {
    refuses(env!("CARGO_BIN_EXE_closed-loop-eval"), &["--fault-only"]);
    refuses(env!("CARGO_BIN_EXE_estimator-eval"), &["--quik"]);
    refuses(env!("CARGO_BIN_EXE_heli-trim"), &["--sped", "10"]);
    refuses(env!("CARGO_BIN_EXE_bench-heli"), &["--fast"]);
    refuses(env!("CARGO_BIN_EXE_bench-estimator"), &["--mode", "0"]);
    refuses(env!("CARGO_BIN_EXE_bench-nnrfc"), &["extra"]);
}

#[test]
fn a_number_that_is_not_one_is_an_error() {
    let out = Command::new(env!("CARGO_BIN_EXE_estimator-eval"))
        .args(["--threads", "0"])
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn a_binary_that_needs_python_says_so_in_one_line_without_a_panic() {
    for exe in [
        env!("CARGO_BIN_EXE_bench-estimator"),
        env!("CARGO_BIN_EXE_closed-loop-eval"),
    ] {
        let out = Command::new(exe)
            .env("TESTBED_VENV", "/nonexistent/venv")
            .output()
            .expect("run");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{exe}: {err}");
        assert!(!err.contains("panicked"), "{exe}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{exe}: {err}");
        assert!(
            err.contains("cargo xtask setup") || err.contains("cargo xtask package"),
            "{exe}: {err}"
        );
    }
}
