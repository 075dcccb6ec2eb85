//! The output folder: every ending of a prepared run writes summary.json (a failure before
//! the first step too), and what an earlier run wrote there (results.csv, summary.json and
//! the files its summary lists) is cleared first, so old plots and an old "completed"
//! never sit beside new results. Files cosim did not write stay.

mod support;

use std::path::Path;

use master::error::{EXIT_INVALID_INPUT, EXIT_RUN_FAILED};
use support::{cosim, heli_ssp, heli_system_with_edited_md, p, summary};

/// A short run of heli with one plot.
const PLOTTED: &str = r#"
[experiment]
stop = 0.2
step = 0.02
[[plot]]
title = "Roll"
signals = ["phi"]
"#;

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write");
    p(&path).to_owned()
}

fn run(system: &str, scenario: &str, out: &Path) -> std::process::Output {
    cosim(&[
        "run",
        system,
        "--scenario",
        scenario,
        "--out",
        p(out),
        "--quiet",
    ])
}

fn names(files: &serde_json::Value) -> Vec<String> {
    files
        .as_array()
        .expect("files is a list")
        .iter()
        .map(|f| {
            let f = f.as_str().expect("a path");
            Path::new(f)
                .file_name()
                .expect("a file name")
                .to_string_lossy()
                .into_owned()
        })
        .collect()
}

#[test]
fn a_completed_run_lists_what_it_wrote_and_the_next_run_removes_an_old_plot() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("out");
    let first = write(dir.path(), "first.toml", PLOTTED);
    let ssp = p(&heli_ssp()).to_owned();
    let done = run(&ssp, &first, &out);
    assert_eq!(
        done.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
    let s = summary(&out);
    assert_eq!(s["status"], "completed");
    assert_eq!(
        names(&s["files"]),
        ["results.csv", "roll.png", "summary.json"]
    );
    assert!(out.join("roll.png").exists());
    std::fs::write(out.join("notes.txt"), "mine").expect("write");
    // The next run plots something else: the old plot goes, the user's notes stay.
    let second = write(
        dir.path(),
        "second.toml",
        &PLOTTED.replace("title = \"Roll\"", "title = \"Bank\""),
    );
    let done = run(&ssp, &second, &out);
    assert_eq!(done.status.code(), Some(0));
    assert!(!out.join("roll.png").exists(), "the old plot is removed");
    assert!(out.join("bank.png").exists());
    assert!(
        out.join("notes.txt").exists(),
        "files cosim did not write stay"
    );
    assert_eq!(
        names(&summary(&out)["files"]),
        ["results.csv", "bank.png", "summary.json"]
    );
}

#[test]
fn a_failure_before_the_first_step_replaces_the_old_results_and_writes_a_summary() {
    // heli without its declared max on trim_speed: the master cannot know 30 is refused, and
    // heli refuses it in initialization (fmi2SetReal returns fmi2Error).
    let dir = tempfile::tempdir().expect("tmp");
    let ssd = heli_system_with_edited_md(dir.path(), |md| {
        md.replace(
            r#"<Real unit="m/s" min="0" max="25" start="0"/>"#,
            r#"<Real unit="m/s" min="0" start="0"/>"#,
        )
    });
    let system = p(&ssd).to_owned();
    let out = dir.path().join("out");
    let first = write(dir.path(), "first.toml", PLOTTED);
    let done = run(&system, &first, &out);
    assert_eq!(
        done.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&done.stderr)
    );
    assert!(out.join("roll.png").exists());

    let failing = write(
        dir.path(),
        "fast.toml",
        "[experiment]\nstop = 0.2\nstep = 0.02\n[parameters]\n\"heli.trim_speed\" = 30.0\n",
    );
    let failed = run(&system, &failing, &out);
    let stderr = String::from_utf8_lossy(&failed.stderr);
    assert_eq!(
        failed.status.code(),
        Some(i32::from(EXIT_RUN_FAILED)),
        "{stderr}"
    );
    assert!(!out.join("roll.png").exists(), "the old plot is gone");
    let s = summary(&out);
    assert_eq!(s["status"], "failed");
    assert_eq!(s["ending"]["outcome"], "failed");
    assert_eq!(s["ending"]["component"], "heli");
    assert_eq!(s["ending"]["call"], "fmi2SetReal");
    assert_eq!(s["ending"]["status"], "fmi2Error");
    assert_eq!(s["ending"]["time"], 0.0);
    let said = s["ending"]["messages"].to_string();
    assert!(
        said.contains("heli.trim_speed") && said.contains("trim_speed = 30 refused"),
        "{said}"
    );
    assert_eq!(s["steps"], 0);
    assert_eq!(s["rows"], 0);
    assert_eq!(names(&s["files"]), ["results.csv", "summary.json"]);
    let csv = std::fs::read_to_string(out.join("results.csv")).expect("results.csv");
    assert_eq!(csv.lines().count(), 1, "the header only: {csv}");
}

#[test]
fn an_fmu_that_does_not_instantiate_still_gets_a_summary() {
    let dir = tempfile::tempdir().expect("tmp");
    let ssd = heli_system_with_edited_md(dir.path(), |md| {
        let at = md.find("guid=\"").expect("a guid") + 6;
        let end = at + md[at..].find('"').expect("its end");
        format!("{}{{not-heli}}{}", &md[..at], &md[end..])
    });
    let out = dir.path().join("out");
    std::fs::create_dir_all(&out).expect("out");
    std::fs::write(
        out.join("summary.json"),
        r#"{"status": "completed", "files": ["results.csv", "roll.png", "summary.json"]}"#,
    )
    .expect("an old summary");
    std::fs::write(out.join("roll.png"), "old").expect("an old plot");
    let scenario = write(
        dir.path(),
        "s.toml",
        "[experiment]\nstop = 0.2\nstep = 0.02\n",
    );
    let done = run(p(&ssd), &scenario, &out);
    assert_eq!(done.status.code(), Some(i32::from(EXIT_INVALID_INPUT)));
    let s = summary(&out);
    assert_eq!(s["status"], "error");
    let m = s["ending"]["message"].as_str().expect("a message");
    assert!(
        m.contains("fmi2Instantiate of \"heli\" failed") && m.contains("GUID"),
        "{m}"
    );
    assert!(!out.join("roll.png").exists());
}
