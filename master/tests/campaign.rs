//! Campaigns run locally: `campaigns/smoke.toml` (a dozen closed-loop runs) on two workers,
//! resumed, and each run checked against a plain `cosim run` of its rendered scenario; an FMU
//! that aborts its process in the middle of a batch; campaign files that are wrong; the
//! summary's tables against the Parquet rows.

mod support;

use std::collections::BTreeMap;
use std::path::Path;

use support::{cosim, crash_campaign, crashing_sensor_ssp, p, workspace_root};

/// The rows of a campaign folder's journal, by id.
fn journal(dir: &Path) -> BTreeMap<String, serde_json::Value> {
    let text = std::fs::read_to_string(dir.join("runs.jsonl")).expect("runs.jsonl");
    text.lines()
        .map(|l| {
            let row: serde_json::Value = serde_json::from_str(l).expect("a JSON row");
            (row["id"].as_str().expect("id").to_owned(), row)
        })
        .collect()
}

/// Field `k` (from 0) of the line of `csv` that starts with `prefix`, as a number.
fn csv_field(csv: &str, prefix: &str, k: usize) -> f64 {
    let line = csv
        .lines()
        .find(|l| l.starts_with(prefix))
        .unwrap_or_else(|| panic!("no line starts with {prefix}: {csv}"));
    line.split(',')
        .nth(k)
        .and_then(|f| f.parse().ok())
        .unwrap_or_else(|| panic!("field {k} of {line}"))
}

/// `cosim campaign run CAMPAIGN --out DIR --jobs 2`.
fn run_smoke(campaign: &Path, dir: &Path) -> std::process::Output {
    cosim(&[
        "campaign",
        "run",
        p(campaign),
        "--out",
        p(dir),
        "--jobs",
        "2",
    ])
}

#[test]
fn the_smoke_campaign_runs_on_two_workers_resumes_and_equals_plain_runs() {
    let campaign = workspace_root().join("campaigns/smoke.toml");
    let out = tempfile::tempdir().expect("tmp");
    let dir = out.path().join("smoke");
    let run = run_smoke(&campaign, &dir);
    let said = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{said}{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let rows = support::parquet_rows(&dir.join("runs.parquet"));
    assert_eq!(rows.len(), 12, "one row per run");
    assert!(rows.iter().all(|r| r["status"] == "ok"), "{rows:?}");
    let workers: std::collections::BTreeSet<&str> = rows
        .iter()
        .map(|r| r["worker"].as_str().expect("worker"))
        .collect();
    assert!(workers.len() > 1, "both workers ran: {workers:?}");
    // The seeds make the replicates different flights (turbulence and noise are on).
    let rms: Vec<f64> = rows
        .iter()
        .map(|r| {
            r["roll_error_rms_deg_before_fault"]
                .as_f64()
                .expect("a number")
        })
        .collect();
    assert_ne!(
        rms[0], rms[1],
        "replicates 0 and 1 of the first point differ"
    );

    // The summary's means are the Parquet table's, per group; the comparison their ratio.
    let summary = cosim(&[
        "campaign",
        "summary",
        p(&dir),
        "--by",
        "controller",
        "--metric",
        "roll_error_rms_*",
        "--compare",
        "controller=nnrfc/plain_di",
    ]);
    assert!(
        summary.status.success(),
        "{}",
        String::from_utf8_lossy(&summary.stderr)
    );
    let metric = "roll_error_rms_deg_before_fault";
    let mean = |label: &str| {
        let x: Vec<f64> = rows
            .iter()
            .filter(|r| r["controller"] == label)
            .map(|r| r[metric].as_f64().expect("a number"))
            .collect();
        x.iter().sum::<f64>() / x.len() as f64
    };
    let csv = std::fs::read_to_string(dir.join("summary.csv")).expect("summary.csv");
    let tabulated = csv_field(&csv, &format!("nnrfc,6,0,{metric},6,"), 5);
    assert!(
        (tabulated - mean("nnrfc")).abs() <= 1e-12 * mean("nnrfc"),
        "{csv}"
    );
    assert!(
        csv.lines().all(|l| !l.contains("within_30")),
        "only the metrics asked for: {csv}"
    );
    let compared = std::fs::read_to_string(dir.join("comparison.csv")).expect("comparison.csv");
    let ratio = csv_field(&compared, &format!("{metric},"), 3);
    assert!(
        (ratio - mean("nnrfc") / mean("plain_di")).abs() < 1e-12,
        "{compared}"
    );
    // A comparison that cannot be made is refused before anything is written.
    std::fs::remove_file(dir.join("summary.csv")).expect("remove summary.csv");
    let bogus = cosim(&[
        "campaign",
        "summary",
        p(&dir),
        "--compare",
        "controller=nnrfc/bogus",
    ]);
    assert_eq!(
        bogus.status.code(),
        Some(3),
        "an unknown setting is refused"
    );
    assert!(String::from_utf8_lossy(&bogus.stderr).contains("no run has controller = \"bogus\""));
    assert!(!dir.join("summary.csv").exists(), "nothing written");
    let wrong = cosim(&["campaign", "summary", p(&dir), "--by", "no_such_column"]);
    assert_eq!(wrong.status.code(), Some(3), "an unknown column is refused");
    assert!(String::from_utf8_lossy(&wrong.stderr).contains("no column \"no_such_column\""));

    // Resuming makes nothing again.
    let lines = std::fs::read_to_string(dir.join("runs.jsonl")).expect("journal");
    let again = run_smoke(&campaign, &dir);
    assert!(again.status.success());
    let said = String::from_utf8_lossy(&again.stdout);
    assert!(said.contains("12 finished before, 0 to make"), "{said}");
    assert_eq!(
        std::fs::read_to_string(dir.join("runs.jsonl")).expect("journal"),
        lines,
        "nothing appended"
    );

    // A run made alone with `cosim run` measures exactly what the campaign recorded.
    let rows = journal(&dir);
    for id in [rows.keys().next(), rows.keys().last()]
        .into_iter()
        .flatten()
    {
        let shown = cosim(&["campaign", "scenario", p(&campaign), "--run", id]);
        assert!(shown.status.success());
        let scenario = out.path().join(format!("{id}.toml"));
        std::fs::write(&scenario, &shown.stdout).expect("write the scenario");
        let single = out.path().join(id);
        let system = workspace_root().join("target/ssp/closed_loop.ssp");
        let plain = cosim(&[
            "run",
            p(&system),
            "--scenario",
            p(&scenario),
            "--out",
            p(&single),
            "--quiet",
        ]);
        assert!(
            plain.status.success(),
            "{}",
            String::from_utf8_lossy(&plain.stderr)
        );
        let summary = support::summary(&single);
        assert_eq!(summary["metrics"], rows[id]["metrics"], "run {id}");
    }
}

#[test]
fn an_fmu_that_aborts_its_process_fails_its_run_and_nothing_else() {
    let tmp = tempfile::tempdir().expect("tmp");
    let ssp = crashing_sensor_ssp(tmp.path());
    // One worker, one batch of four: the crash at t_fail = 0.5 s comes second.
    let file = crash_campaign(tmp.path(), &ssp, "[100.0, 0.5, 50.0, 200.0]", 1);
    let dir = tmp.path().join("out");
    // A temporary folder of the campaign's own, to see that the crash leaves nothing in it.
    let scratch = tmp.path().join("tmp");
    std::fs::create_dir_all(&scratch).expect("scratch");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args([
            "campaign",
            "run",
            p(&file),
            "--out",
            p(&dir),
            "--jobs",
            "1",
            "--batch",
            "4",
        ])
        .env("TMPDIR", &scratch)
        .output()
        .expect("run cosim");
    let left: Vec<_> = std::fs::read_dir(&scratch).expect("scratch").collect();
    assert!(
        left.is_empty(),
        "the crashed worker's unpacked files are removed: {left:?}"
    );
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(
        run.status.code(),
        Some(4),
        "a campaign with a failed run exits 4: {stderr}"
    );
    let rows = support::parquet_rows(&dir.join("runs.parquet"));
    assert_eq!(rows.len(), 4, "{rows:?}");
    for r in &rows {
        let t_fail = r["sensor.t_fail"].as_f64().expect("t_fail");
        if t_fail < 2.0 {
            assert_eq!(r["status"], "failed");
            let why = r["error"].as_str().expect("an error");
            assert!(why.contains("worker process died"), "{why}");
            assert!(
                r["roll_rms_rad"].is_null(),
                "a crashed run measures nothing"
            );
        } else {
            assert_eq!(r["status"], "ok", "{r:?}");
            assert!(r["roll_rms_rad"].as_f64().expect("a number") > 0.0);
        }
    }
    // Failed runs are rerun only on request, and fail again.
    let again = cosim(&["campaign", "run", p(&file), "--out", p(&dir), "--jobs", "1"]);
    assert!(String::from_utf8_lossy(&again.stdout).contains("4 finished before, 0 to make"));
    let retried = cosim(&[
        "campaign",
        "run",
        p(&file),
        "--out",
        p(&dir),
        "--jobs",
        "1",
        "--retry-failed",
    ]);
    assert!(String::from_utf8_lossy(&retried.stdout).contains("3 finished before, 1 to make"));
    assert_eq!(retried.status.code(), Some(4));
}

#[test]
fn wrong_campaigns_are_refused_before_any_run_with_what_is_wrong() {
    let tmp = tempfile::tempdir().expect("tmp");
    let scenario = workspace_root().join("scenarios/hover_fault.toml");
    let system = workspace_root().join("target/ssp/closed_loop.ssp");
    let base = format!(
        "system = \"{}\"\nscenarios = [\"{}\"]\nseed = 1\n",
        system.display(),
        scenario.display()
    );
    let cases = [
        (format!("{base}replicate = 2\n"), "replicate"),
        (
            format!("{base}[[axis]]\nparameters = [\"scenario.fault.2.time\"]\nvalues = [1.0]\n"),
            "fault.2.time",
        ),
        (
            format!("{base}[[axis]]\nparameters = [\"heli.trim_speed\"]\nvalues = [0.0, 0.0]\n"),
            "same run",
        ),
        (
            format!(
                "{base}[sample]\ncount = 2\nparameters = {{ \"heli.Ixx\" = {{ distribution = \"normal\", mean = 0.2, sd = 0.0 }} }}\n"
            ),
            "sd",
        ),
        (
            base.replace("closed_loop.ssp", "missing.ssp"),
            "missing.ssp",
        ),
        (
            format!(
                "{base}[sample]\ncount = 2\nparameters = {{ \"scenario.fault.1.time\" = {{ distribution = \"uniform\", low = 0.9, high = 1.1, relative = true }} }}\n"
            ),
            "no nominal value",
        ),
    ];
    for (text, expected) in cases {
        let file = tmp.path().join("c.toml");
        std::fs::write(&file, &text).expect("write");
        let dir = tmp.path().join("never");
        let out = cosim(&["campaign", "run", p(&file), "--out", p(&dir)]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(3), "{expected}: {stderr}");
        assert!(stderr.contains(expected), "{expected}: {stderr}");
        assert!(
            !dir.join("runs.jsonl").exists(),
            "{expected}: nothing was run"
        );
    }
}

#[test]
fn relative_samples_multiply_the_nominal_value_of_the_system_or_scenario() {
    let tmp = tempfile::tempdir().expect("tmp");
    let scenario = workspace_root().join("scenarios/hover_fault.toml");
    let system = workspace_root().join("target/ssp/closed_loop.ssp");
    // hover_fault.toml does not set heli.Ixx: nominal is the FMU's start, 0.18 kg m2.
    let file = tmp.path().join("c.toml");
    std::fs::write(
        &file,
        format!(
            "system = \"{}\"\nscenarios = [\"{}\"]\nseed = 3\n[sample]\ncount = 8\n[sample.parameters]\n\"heli.Ixx\" = {{ distribution = \"uniform\", low = 0.9, high = 1.1, relative = true }}\n",
            system.display(),
            scenario.display()
        ),
    )
    .expect("write");
    let out = cosim(&["campaign", "expand", p(&file)]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let runs: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(runs.len(), 8);
    let mut strata: Vec<usize> = runs
        .iter()
        .map(|r| {
            let ixx = r["parameters"]["heli.Ixx"].as_f64().expect("a number");
            assert!((0.162..=0.198).contains(&ixx), "{ixx}");
            ((ixx / 0.18 - 0.9) / 0.2 * 8.0) as usize
        })
        .collect();
    strata.sort_unstable();
    assert_eq!(strata, (0..8).collect::<Vec<_>>(), "one sample per stratum");
}
