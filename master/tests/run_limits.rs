//! What a run may ask for before it starts: a step that fits the interval a whole number of
//! times, and a size (steps, CSV bytes) within the documented limits unless `--allow-long`.
//! A refused run starts nothing and says why, with numbers the user can act on.

mod support;

use std::path::Path;

use master::engine::{RunOptions, Simulation};
use master::error::{CosimError, EXIT_USAGE};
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
