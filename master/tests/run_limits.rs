//! What a run may ask for before it starts: a step that fits the interval a whole number of
//! times, and a size (steps, CSV bytes) within the documented limits unless `--allow-long`.
//! A refused run starts nothing and says why, with numbers the user can act on.

mod support;

use std::path::Path;

use master::engine::{RunOptions, Simulation};
use master::error::{CosimError, EXIT_USAGE};
use master::limits::{MAX_CSV_BYTES, MAX_STEPS};
use master::scenario::Scenario;
use master::system::ResolvedSystem;
use support::{cosim, heli_ssp, p};

/// `Simulation::prepare` of heli.ssp with the command-line `options`.
fn prepare(options: RunOptions) -> Result<Simulation, CosimError> {
    let system = ResolvedSystem::load(&heli_ssp(), &[]).expect("heli.ssp loads");
    let scenario = Scenario::parse("", Path::new(".")).expect("an empty scenario parses");
    Simulation::prepare(system, scenario, options)
}

fn with(step: f64, stop: f64) -> RunOptions {
    RunOptions {
        step: Some(step),
        stop: Some(stop),
        ..RunOptions::default()
    }
}

fn refused(step: f64, stop: f64) -> String {
    match prepare(with(step, stop)) {
        Err(e @ CosimError::Usage(_)) => {
            assert_eq!(e.exit_code(), EXIT_USAGE);
            e.to_string()
        }
        Err(other) => panic!("step {step}, stop {stop}: expected a usage error, got {other:?}"),
        Ok(sim) => panic!(
            "step {step}, stop {stop} was accepted: {:?}",
            sim.settings()
        ),
    }
}

#[test]
fn a_step_longer_than_the_run_is_refused() {
    let m = refused(5.0, 1.0);
    assert!(
        m.contains(
            "the step 5 s does not fit the run from 0 s to 1 s a whole number of times (0.2 steps)"
        ) && m.contains("1 s (1 step)"),
        "{m}"
    );
}

#[test]
fn a_step_that_does_not_divide_the_interval_names_the_steps_that_do() {
    let m = refused(0.3, 1.0);
    assert!(
        m.contains("the step 0.3 s does not fit the run from 0 s to 1 s a whole number of times (3.33333333333 steps)")
            && m.contains("0.333333333333 s (3 steps)")
            && m.contains("0.25 s (4 steps)")
            && m.contains("stop at 0.9 s or 1.2 s"),
        "{m}"
    );
}

#[test]
fn steps_that_fit_up_to_rounding_are_accepted() {
    for (step, stop, steps) in [
        (0.02, 10.0, 500),
        (0.1, 0.3, 3),
        (0.02, 40.0, 2000),
        (1e-3, 1.0, 1000),
        (1.0, 1.0, 1),
    ] {
        let sim =
            prepare(with(step, stop)).unwrap_or_else(|e| panic!("step {step}, stop {stop}: {e}"));
        assert_eq!(sim.settings().steps, steps, "step {step}, stop {stop}");
    }
}

#[test]
fn cli_a_step_that_does_not_fit_is_a_usage_error_and_nothing_runs() {
    let dir = tempfile::tempdir().expect("tmp");
    let out_dir = dir.path().join("out");
    for (step, stop) in [("5", "1"), ("0.3", "1")] {
        let out = cosim(&[
            "run",
            p(&heli_ssp()),
            "--step",
            step,
            "--stop",
            stop,
            "--out",
            p(&out_dir),
            "--quiet",
        ]);
        let (stdout, stderr) = (
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr),
        );
        assert_eq!(
            out.status.code(),
            Some(i32::from(EXIT_USAGE)),
            "step {step}, stop {stop}:\n{stdout}{stderr}"
        );
        assert!(stderr.contains("does not fit the run"), "{stderr}");
        assert!(!stdout.contains("completed"), "{stdout}");
        assert!(!out_dir.join("results.csv").exists());
    }
}

/// Runs cosim with `args`, killing it if it is still running after `seconds` (a refused
/// run must be refused at once, not start writing).
fn cosim_within(args: &[&str], seconds: u64) -> std::process::Output {
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("start cosim");
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(seconds);
    while child.try_wait().expect("poll cosim").is_none() {
        if std::time::Instant::now() > deadline {
            let _ = child.kill();
            let out = child.wait_with_output().expect("cosim output");
            panic!(
                "cosim {args:?} still running after {seconds} s:\n{}{}",
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            );
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    child.wait_with_output().expect("cosim output")
}

#[test]
fn cli_a_run_says_its_size_before_it_starts() {
    let dir = tempfile::tempdir().expect("tmp");
    let out_dir = dir.path().join("out");
    let out = cosim_within(
        &[
            "run",
            p(&heli_ssp()),
            "--stop",
            "10",
            "--out",
            p(&out_dir),
            "--quiet",
        ],
        60,
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    let first = stdout.lines().next().unwrap_or_default();
    assert!(
        first.contains("500 steps of 0.02 s from 0 s to 10 s")
            && first.contains("501 rows of 51 columns")
            && first.contains("of CSV"),
        "{stdout}"
    );
    // The estimate is of the right size: within a factor 1.5 of what was written.
    let size = std::fs::metadata(out_dir.join("results.csv"))
        .expect("results.csv")
        .len() as f64;
    let sim = prepare(with(0.02, 10.0)).expect("prepares");
    let estimate = sim.size().csv_bytes as f64;
    assert!(
        estimate > size && estimate < 1.5 * size,
        "estimated {estimate} bytes, wrote {size}"
    );
}

#[test]
fn cli_a_run_over_the_step_limit_is_refused_at_once() {
    let dir = tempfile::tempdir().expect("tmp");
    let out_dir = dir.path().join("out");
    let out = cosim_within(
        &[
            "run",
            p(&heli_ssp()),
            "--stop",
            "1e9",
            "--out",
            p(&out_dir),
            "--quiet",
        ],
        30,
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(i32::from(EXIT_USAGE)), "{stderr}");
    assert!(
        stderr.contains("50000000000 steps")
            && stderr.contains(&format!("{} steps", MAX_STEPS))
            && stderr.contains("--allow-long"),
        "{stderr}"
    );
    assert!(!out_dir.join("results.csv").exists(), "nothing is written");
}

#[test]
fn cli_a_run_over_the_csv_limit_is_refused_and_fewer_columns_fit() {
    // 5 million steps are within the step limit, but 51 columns of them are not within the
    // CSV limit; recording one signal is.
    let dir = tempfile::tempdir().expect("tmp");
    let out_dir = dir.path().join("out");
    let ssp = heli_ssp();
    let args = |extra: &[&'static str]| {
        let mut a = vec!["check", p(&ssp), "--stop", "1e5"];
        a.extend_from_slice(extra);
        a.into_iter().map(str::to_owned).collect::<Vec<_>>()
    };
    let run = |a: Vec<String>| {
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        cosim_within(&a, 30)
    };
    let out = run(args(&[]));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(i32::from(EXIT_USAGE)), "{stderr}");
    assert!(
        stderr.contains("5000000 steps")
            && stderr.contains("GB of CSV")
            && stderr.contains("the limit is 2.00 GB")
            && stderr.contains("--allow-long"),
        "{stderr}"
    );
    let out = run(args(&["--allow-long"]));
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let scenario = dir.path().join("one.toml");
    std::fs::write(&scenario, "[record]\nsignals = [\"phi\"]\n").expect("write");
    let mut a = args(&["--scenario"]);
    a.push(p(&scenario).to_owned());
    let out = run(a);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    assert!(stdout.contains("5000001 rows of 2 columns"), "{stdout}");
    assert!(!out_dir.exists());
}

#[test]
fn the_limits_are_documented_in_help_and_readme() {
    let out = cosim(&["run", "--help"]);
    let help = String::from_utf8_lossy(&out.stdout);
    assert!(
        help.contains("--allow-long") && help.contains("10000000 steps") && help.contains("2 GB"),
        "{help}"
    );
    assert_eq!(MAX_STEPS, 10_000_000);
    assert_eq!(MAX_CSV_BYTES, 2_000_000_000);
    let readme =
        std::fs::read_to_string(support::workspace_root().join("README.md")).expect("README.md");
    assert!(
        readme.contains("--allow-long") && readme.contains("10 000 000 steps"),
        "the README's cosim section names the limits"
    );
}
