//! Runs that stop early: an FMU that returns fmi2Error in the middle of a run, an FMU that
//! discards a step, and an FMU that fails its set-up. The master must stop at that point,
//! name the FMU, the call and the time, leave the CSV complete up to there, and (`cosim`)
//! exit with code 4.
//!
//! The failing FMU is heli.fmu itself: `faulty_source.fmu` (a failing sensor, see
//! `tests/c-fmus/src/faulty_source.rs`) feeds heli's lateral cyclic with a value that turns to NaN at
//! `t_fail`, and heli refuses NaN in fmi2SetReal with fmi2Error. The discard is heli's own:
//! full back cyclic pitches it up to the Euler-angle singularity in a fraction of a second.

mod support;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use master::engine::{Ending, RunOptions, RunOutcome, Simulation};
use master::error::{CosimError, EXIT_RUN_FAILED};
use master::record::CsvSink;
use master::scenario::{Algorithm, Scenario};
use master::system::ResolvedSystem;
use support::{SENSOR_SSD, cosim, fmu_dir, heli_ssp, p, workspace_root};

/// faulty_source.fmu, built once per test binary.
fn faulty_fmu() -> &'static PathBuf {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        c_fmus::faulty_source::build(&Path::new(env!("CARGO_TARGET_TMPDIR")).join("run_failures"))
    })
}

/// A CSV file read back: header names (after time), times, rows.
struct Csv {
    names: Vec<String>,
    times: Vec<f64>,
    rows: Vec<Vec<f64>>,
}

impl Csv {
    fn read(path: &Path) -> Self {
        let text =
            std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut lines = text.lines();
        let header: Vec<String> = lines
            .next()
            .expect("a header line")
            .split(',')
            .map(str::to_owned)
            .collect();
        assert_eq!(header[0], "time");
        let (mut times, mut rows) = (Vec::new(), Vec::new());
        for line in lines {
            let values: Vec<f64> = line
                .split(',')
                .map(|v| v.parse().unwrap_or_else(|_| panic!("not a number: {v}")))
                .collect();
            assert_eq!(values.len(), header.len(), "a complete row: {line}");
            times.push(values[0]);
            rows.push(values[1..].to_vec());
        }
        Self {
            names: header[1..].to_vec(),
            times,
            rows,
        }
    }

    fn column(&self, name: &str) -> Vec<f64> {
        let i = self
            .names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("no column {name} in {:?}", self.names));
        self.rows.iter().map(|r| r[i]).collect()
    }
}

/// Runs `system` with `scenario` through the library into `dir/results.csv`.
fn run(
    system: &Path,
    search: &[PathBuf],
    scenario: &str,
    options: RunOptions,
    dir: &Path,
) -> (RunOutcome, Csv, u64) {
    let scenario = Scenario::parse(scenario, Path::new(".")).expect("the scenario parses");
    let resolved = ResolvedSystem::load(system, search).expect("the system loads");
    let sim = Simulation::prepare(resolved, scenario, options).expect("the scenario fits");
    let csv = dir.join("results.csv");
    let mut sink = CsvSink::create(&csv, &[]).expect("create the CSV");
    let outcome = sim
        .run(&mut sink, &mut |_, _| {})
        .expect("the run itself works");
    let rows = sink.finish().expect("flush the CSV");
    (outcome, Csv::read(&csv), rows)
}

fn summary(dir: &Path) -> serde_json::Value {
    let path = dir.join("summary.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).expect("summary.json is JSON")
}

/// The sensor fails at 0.5 s of a 2 s run in steps of 0.02 s.
const SENSOR_SCENARIO: &str = r#"
[experiment]
stop = 2.0
step = 0.02
[parameters]
"sensor.t_fail" = 0.5
"#;

const STEP: f64 = 0.02;
const T_FAIL: f64 = 0.5;
const VALUE: f64 = 0.01;

/// The sensor system in a fresh directory; FMUs are found through the search path.
fn sensor_system() -> (tempfile::TempDir, PathBuf, Vec<PathBuf>) {
    let dir = tempfile::tempdir().expect("tmp");
    let ssd = dir.path().join("SystemStructure.ssd");
    std::fs::write(&ssd, SENSOR_SSD).expect("write SSD");
    let search = vec![fmu_dir(), faulty_fmu().parent().expect("dir").to_path_buf()];
    (dir, ssd, search)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + b.abs())
}

#[test]
fn faulty_source_passes_fmpy_validation_and_fails_on_time() {
    let python = workspace_root().join(".venv/bin/python");
    assert!(
        python.exists(),
        "{} is missing: run `cargo xtask setup`",
        python.display()
    );
    let script = r#"
import sys, math
from fmpy.validation import validate_fmu
from fmpy import simulate_fmu
problems = validate_fmu(sys.argv[1])
assert problems == [], problems
r = simulate_fmu(sys.argv[1], stop_time=2.0, output_interval=0.25,
                 start_values={'value': 3.5, 't_fail': 1.0}, output=['y', 'failed'])
for t, y, failed in r:
    if t < 1.0:
        assert y == 3.5 and not failed, (t, y, failed)
    else:
        assert math.isnan(y) and failed, (t, y, failed)
print('ok', len(r))
"#;
    let out = Command::new(&python)
        .args(["-c", script, p(faulty_fmu())])
        .output()
        .expect("run python");
    assert!(
        out.status.success() && String::from_utf8_lossy(&out.stdout).starts_with("ok 9"),
        "FMPy refused faulty_source.fmu:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn faulty_source_alone_runs_to_the_end_delivering_nan() {
    // NaN as such is no failure of the master: the sensor alone completes.
    let dir = tempfile::tempdir().expect("tmp");
    let ssd = SENSOR_SSD
        .replace(
            r#"      <ssd:Connection startElement="sensor" startConnector="y" endElement="heli" endConnector="delta_lat"/>
"#,
            "",
        )
        .replace(
            r#"      <ssd:Connection startElement="heli" startConnector="phi" endConnector="roll"/>
"#,
            "",
        );
    let start = ssd
        .find("      <ssd:Component name=\"heli\"")
        .expect("heli");
    let end = ssd.find("    </ssd:Elements>").expect("end");
    let ssd = format!("{}{}", &ssd[..start], &ssd[end..]);
    let path = dir.path().join("SystemStructure.ssd");
    std::fs::write(&path, ssd).expect("write");
    let search = [faulty_fmu().parent().expect("dir").to_path_buf()];
    let (outcome, csv, rows) = run(
        &path,
        &search,
        SENSOR_SCENARIO,
        RunOptions::default(),
        dir.path(),
    );
    assert_eq!(outcome.ending, Ending::Completed);
    assert_eq!(rows, 101);
    let (y, failed) = (csv.column("sensor.y"), csv.column("sensor.failed"));
    for (k, t) in csv.times.iter().enumerate() {
        if *t < T_FAIL - 1e-9 {
            assert!(
                y[k] == VALUE && failed[k] == 0.0,
                "t = {t}: {} {}",
                y[k],
                failed[k]
            );
        } else {
            assert!(
                y[k].is_nan() && failed[k] == 1.0,
                "t = {t}: {} {}",
                y[k],
                failed[k]
            );
        }
    }
}

/// Checks the CSV of a run that failed at `t_stop`: one row per communication point up to
/// and including it, the sensor's value in every row before the last, NaN in the last.
fn assert_rows_up_to(csv: &Csv, rows: u64, t_stop: f64) {
    let n = (t_stop / STEP).round() as usize + 1;
    assert_eq!(rows as usize, n, "rows written");
    assert_eq!(csv.times.len(), n, "rows in the file");
    for (k, t) in csv.times.iter().enumerate() {
        assert!(close(*t, k as f64 * STEP), "row {k} at t = {t}");
    }
    let y = csv.column("sensor.y");
    let lat = csv.column("heli.delta_lat");
    let failed = csv.column("sensor.failed");
    for k in 0..n {
        let last = k == n - 1;
        // The last row is the one at which the sensor's NaN appeared (when t_fail is reached
        // at the end of a step); before, the sensor works.
        if last && close(csv.times[k], T_FAIL) {
            assert!(y[k].is_nan() && failed[k] == 1.0, "row {k}");
        } else {
            assert!(
                y[k] == VALUE && failed[k] == 0.0,
                "row {k}: {} {}",
                y[k],
                failed[k]
            );
        }
        // heli never received the NaN: its input held the sensor's last good value.
        assert_eq!(lat[k], VALUE, "row {k}");
    }
    // The sensor's value did reach heli: the lateral cyclic rolled it.
    let roll = csv.column("roll");
    assert!(
        (roll[n - 1] - roll[0]).abs() > 1e-4,
        "roll {} -> {}",
        roll[0],
        roll[n - 1]
    );
}

fn assert_failed_in_set_real(ending: &Ending, t: f64) {
    match ending {
        Ending::Failed {
            component,
            call,
            status,
            time,
            messages,
        } => {
            assert_eq!(component, "heli");
            assert_eq!(call, "fmi2SetReal");
            assert_eq!(status, "fmi2Error");
            assert!(close(*time, t), "failed at t = {time}, expected {t}");
            assert!(
                messages
                    .iter()
                    .any(|m| m.contains("delta_lat") && m.contains("NaN")),
                "{messages:?}"
            );
        }
        other => panic!("expected a failure, got {other:?}"),
    }
    let line = ending.describe();
    assert!(
        line.starts_with(&format!(
            "failed at t = {t}: heli: fmi2SetReal returned fmi2Error: "
        )),
        "{line}"
    );
}

#[test]
fn an_fmu_error_mid_run_stops_the_run_there_with_the_csv_complete() {
    let (dir, ssd, search) = sensor_system();
    let (outcome, csv, rows) = run(
        &ssd,
        &search,
        SENSOR_SCENARIO,
        RunOptions::default(),
        dir.path(),
    );
    // Jacobi: the sensor's output at t_fail reaches heli in the step that starts at t_fail.
    assert_failed_in_set_real(&outcome.ending, T_FAIL);
    assert_eq!(outcome.steps, 25);
    assert!(close(outcome.final_time, T_FAIL), "{}", outcome.final_time);
    assert_rows_up_to(&csv, rows, T_FAIL);
}

#[test]
fn gauss_seidel_meets_the_nan_one_step_earlier() {
    // Gauss-Seidel feeds heli the sensor's output at the end of the same step, so the NaN the
    // sensor produces at t_fail reaches heli in the step that starts at t_fail - h.
    let (dir, ssd, search) = sensor_system();
    let options = RunOptions {
        algorithm: Some(Algorithm::GaussSeidel),
        ..RunOptions::default()
    };
    let (outcome, csv, rows) = run(&ssd, &search, SENSOR_SCENARIO, options, dir.path());
    let t = T_FAIL - STEP;
    assert_failed_in_set_real(&outcome.ending, t);
    assert_eq!(outcome.steps, 24);
    assert_rows_up_to(&csv, rows, t);
}

#[test]
fn cli_run_failure_exits_4_with_the_reason_and_the_results() {
    let (dir, ssd, _) = sensor_system();
    let scenario = dir.path().join("sensor.toml");
    std::fs::write(&scenario, SENSOR_SCENARIO).expect("write scenario");
    let out_dir = dir.path().join("out");
    let fmus = fmu_dir();
    let faulty = faulty_fmu().parent().expect("dir").to_path_buf();
    let out = cosim(&[
        "run",
        p(&ssd),
        "--scenario",
        p(&scenario),
        "--out",
        p(&out_dir),
        "--fmus",
        p(&fmus),
        "--fmus",
        p(&faulty),
        "--quiet",
    ]);
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert_eq!(
        out.status.code(),
        Some(i32::from(EXIT_RUN_FAILED)),
        "stdout:\n{stdout}\nstderr:\n{stderr}"
    );
    // The failure is an error message: on stderr, not among stdout's results.
    assert!(
        stderr.contains("cosim: failed at t = 0.5: heli: fmi2SetReal returned fmi2Error: fmi2SetReal: delta_lat = NaN refused"),
        "{stderr}"
    );
    assert!(!stdout.contains("failed at"), "{stdout}");
    assert!(
        stderr.contains("[fmi2Error] heli (logStatusError): fmi2SetReal: delta_lat = NaN refused"),
        "{stderr}"
    );
    let csv = Csv::read(&out_dir.join("results.csv"));
    assert_rows_up_to(&csv, csv.times.len() as u64, T_FAIL);
    let s = summary(&out_dir);
    assert_eq!(s["ending"]["outcome"], "failed");
    assert_eq!(s["ending"]["component"], "heli");
    assert_eq!(s["ending"]["call"], "fmi2SetReal");
    assert_eq!(s["ending"]["status"], "fmi2Error");
    assert_eq!(s["ending"]["time"], 0.5);
    assert_eq!(s["rows"], 26);
    assert_eq!(s["steps"], 25);
}

/// Full back cyclic with a little left cyclic, held: heli pitches up to the Euler-angle
/// singularity (|theta| >= 85 deg) and discards the step that gets there.
const BACK_CYCLIC: &str = r#"
[experiment]
stop = 2.0
step = 0.02
[[signal]]
target = "delta_lon"
kind = "constant"
value = 0.3
[[signal]]
target = "delta_lat"
kind = "constant"
value = -0.035
"#;

fn assert_discarded(ending: &Ending) -> f64 {
    match ending {
        Ending::Discarded {
            component,
            time,
            terminated,
            messages,
        } => {
            assert_eq!(component, "heli");
            assert!(*terminated, "heli asks to terminate after the discard");
            assert!(*time > 0.0 && *time < 1.0, "discarded at t = {time}");
            assert!(
                messages.iter().any(|m| m.contains("singularity")),
                "{messages:?}"
            );
            *time
        }
        other => panic!("expected a discard, got {other:?}"),
    }
}

#[test]
fn a_discard_stops_the_run_cleanly_with_the_csv_up_to_there() {
    let dir = tempfile::tempdir().expect("tmp");
    let (outcome, csv, rows) = run(
        &heli_ssp(),
        &[],
        BACK_CYCLIC,
        RunOptions::default(),
        dir.path(),
    );
    let t = assert_discarded(&outcome.ending);
    assert!(
        close(outcome.steps as f64 * STEP, t),
        "{} steps",
        outcome.steps
    );
    assert!(close(outcome.final_time, t));
    assert_eq!(rows, outcome.steps + 1);
    assert_eq!(csv.times.len() as u64, rows);
    assert!(close(*csv.times.last().expect("rows"), t));
    // Every recorded row is before the singularity, and the pitch-up is on its way there.
    let theta = csv.column("theta");
    let last = *theta.last().expect("rows");
    assert!(
        theta.iter().all(|th| th.abs() < 85f64.to_radians()),
        "{theta:?}"
    );
    assert!(last.abs() > 45f64.to_radians(), "theta {last}");
    assert!(csv.column("delta_lon").iter().all(|&d| d == 0.3));
    let line = outcome.ending.describe();
    assert!(
        line.starts_with(&format!(
            "stopped at t = {t}: heli discarded the step and asked to terminate: "
        )),
        "{line}"
    );
}

#[test]
fn cli_discard_exits_4_with_the_results() {
    let dir = tempfile::tempdir().expect("tmp");
    let scenario = dir.path().join("back.toml");
    std::fs::write(&scenario, BACK_CYCLIC).expect("write scenario");
    let out_dir = dir.path().join("out");
    let out = cosim(&[
        "run",
        p(&heli_ssp()),
        "--scenario",
        p(&scenario),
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
        Some(i32::from(EXIT_RUN_FAILED)),
        "{stdout}{stderr}"
    );
    assert!(
        stderr.contains("heli discarded the step and asked to terminate")
            && stderr.contains("Euler-angle singularity"),
        "{stderr}"
    );
    assert!(!stdout.contains("discarded"), "{stdout}");
    let s = summary(&out_dir);
    assert_eq!(s["ending"]["outcome"], "discarded");
    assert_eq!(s["ending"]["terminated"], true);
    // The FMU is named where the user finds it (the unpacked copy is gone), and its share of
    // the stepping loop excludes initialization (once it read 1.84).
    let fmu = &s["fmus"][0];
    let shown = format!("{}!resources/heli.fmu", heli_ssp().display());
    assert_eq!(fmu["fmu"].as_str(), Some(shown.as_str()));
    let share = fmu["share"].as_f64().expect("share");
    assert!(share > 0.0 && share <= 1.0, "share {share}");
    let csv = Csv::read(&out_dir.join("results.csv"));
    assert_eq!(Some(csv.times.len() as u64), s["rows"].as_u64());
    let t = s["ending"]["time"].as_f64().expect("time");
    assert!(close(*csv.times.last().expect("rows"), t));
}

#[test]
fn a_failing_initialization_names_the_fmu_and_exits_4() {
    // heli refuses a trim speed above its maximum of 25 m/s before initialization. The
    // master refuses it itself from the declared max (prepare), so the model description is
    // stripped of that max: only heli's fmi2SetReal can refuse it then.
    let scenario = "[parameters]\n\"heli.trim_speed\" = 30.0\n";
    let dir = tempfile::tempdir().expect("tmp");
    let system = support::heli_system_with_edited_md(dir.path(), |md| {
        md.replace(
            r#"<Real unit="m/s" min="0" max="25" start="0"/>"#,
            r#"<Real unit="m/s" min="0" start="0"/>"#,
        )
    });
    let sim = Simulation::prepare(
        ResolvedSystem::load(&system, &[]).expect("the system"),
        Scenario::parse(scenario, Path::new(".")).expect("parses"),
        RunOptions::default(),
    )
    .expect("consistent");
    let mut sink = CsvSink::create(&dir.path().join("r.csv"), &[]).expect("csv");
    let outcome = sim
        .run(&mut sink, &mut |_, _| {})
        .expect("an FMU failure is an ending, not an error");
    match &outcome.ending {
        Ending::Failed {
            component,
            call,
            status,
            time,
            messages,
        } => {
            assert_eq!(
                (component.as_str(), call.as_str(), status.as_str(), *time),
                ("heli", "fmi2SetReal", "fmi2Error", 0.0)
            );
            assert_eq!(messages[0], "setting scenario parameter heli.trim_speed");
            assert!(messages[1].contains("above max = 25"), "{messages:?}");
        }
        other => panic!("expected a set-up failure, got {other:?}"),
    }
    assert_eq!(outcome.ending.exit_code(), EXIT_RUN_FAILED);
    assert_eq!(outcome.steps, 0);
    let path = dir.path().join("trim.toml");
    std::fs::write(&path, scenario).expect("write");
    let out = cosim(&[
        "run",
        p(&system),
        "--scenario",
        p(&path),
        "--out",
        p(&dir.path().join("out")),
        "--quiet",
    ]);
    assert_eq!(out.status.code(), Some(i32::from(EXIT_RUN_FAILED)));
    assert!(String::from_utf8_lossy(&out.stderr).contains("trim_speed = 30 refused"));
    // With heli's own model description the master refuses 30 before anything runs.
    let e = Simulation::prepare(
        ResolvedSystem::load(&heli_ssp(), &[]).expect("heli.ssp"),
        Scenario::parse(scenario, Path::new(".")).expect("parses"),
        RunOptions::default(),
    )
    .expect_err("30 m/s is above the declared max");
    assert!(
        matches!(e, CosimError::Invalid(_)) && e.to_string().contains("above its declared max 25"),
        "{e}"
    );
}

/// A scenario parameter the FMU cannot take (an output, a wrong type) is invalid input found
/// by `prepare` (so by `cosim check`), not a failure at set-up.
#[test]
fn scenario_parameters_that_cannot_be_set_are_invalid_input() {
    for (line, needle) in [
        ("\"heli.phi\" = 1.0", "causality output"),
        ("\"heli.gyro_on\" = \"yes\"", "Boolean"),
        ("\"heli.seed\" = 1.5", "Integer"),
    ] {
        let scenario = format!("[parameters]\n{line}\n");
        let e = Simulation::prepare(
            ResolvedSystem::load(&heli_ssp(), &[]).expect("heli.ssp"),
            Scenario::parse(&scenario, Path::new(".")).expect("parses"),
            RunOptions::default(),
        )
        .expect_err("refused before running (cosim check must say so)");
        assert!(matches!(e, CosimError::Invalid(_)), "{line}: {e:?}");
        assert!(e.to_string().contains(needle), "{line}: {e}");
    }
}
