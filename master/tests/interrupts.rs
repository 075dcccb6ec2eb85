//! SIGINT and SIGTERM during a run: cosim stops at the current step, writes what it
//! recorded and summary.json (status "interrupted"), removes its temporary folders (the
//! unpacked SSP and FMUs) and exits with code 130, instead of dying by the signal.

mod support;

use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use master::error::EXIT_INTERRUPTED;
use support::{heli_ssp, p, summary};

/// A long run recording one signal: 5 million steps (minutes), about 100 MB of CSV.
const LONG: &str = "[experiment]\nstop = 1e5\nstep = 0.02\n[record]\nsignals = [\"phi\"]\n";

/// The cosim temporary folders in `tmp`.
fn temporary_folders(tmp: &Path) -> Vec<String> {
    std::fs::read_dir(tmp)
        .expect("read TMPDIR")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("cosim-"))
        .collect()
}

/// Waits for `child` for at most `seconds`; kills it and panics past that.
fn wait(child: &mut Child, seconds: u64) -> std::process::ExitStatus {
    let deadline = Instant::now() + Duration::from_secs(seconds);
    loop {
        if let Some(status) = child.try_wait().expect("poll cosim") {
            return status;
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            panic!("cosim did not end within {seconds} s");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn interrupt_with(signal: &str) {
    let dir = tempfile::tempdir().expect("tmp");
    let tmp = dir.path().join("tmp");
    std::fs::create_dir_all(&tmp).expect("TMPDIR");
    let scenario = dir.path().join("long.toml");
    std::fs::write(&scenario, LONG).expect("write");
    let out = dir.path().join("out");
    let mut child = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args([
            "run",
            p(&heli_ssp()),
            "--scenario",
            p(&scenario),
            "--out",
            p(&out),
            "--quiet",
        ])
        .env("TMPDIR", &tmp)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start cosim");
    // Wait until rows reach the file (flushed every 1000 rows): the run is stepping.
    let csv = out.join("results.csv");
    let deadline = Instant::now() + Duration::from_secs(60);
    while std::fs::metadata(&csv).map_or(0, |m| m.len()) < 1000 {
        if Instant::now() > deadline || child.try_wait().expect("poll").is_some() {
            let _ = child.kill();
            panic!("cosim did not start writing rows");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let folders = temporary_folders(&tmp);
    assert!(
        folders.iter().any(|f| f.starts_with("cosim-ssp-"))
            && folders.iter().any(|f| f.starts_with("cosim-fmu-")),
        "the run unpacked into TMPDIR: {folders:?}"
    );
    let sent = Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .expect("run kill");
    assert!(sent.success(), "kill -{signal}");
    let status = wait(&mut child, 30);
    // How it ended is said on stderr (a few lines: the pipe does not fill up).
    let mut said = String::new();
    if let Some(mut e) = child.stderr.take() {
        let _ = std::io::Read::read_to_string(&mut e, &mut said);
    }
    assert_eq!(
        status.code(),
        Some(i32::from(EXIT_INTERRUPTED)),
        "{signal}: {status:?}\n{said}"
    );
    assert!(
        said.contains("interrupted at t = ") && said.contains(&format!("by SIG{signal}")),
        "{said}"
    );
    assert_eq!(
        temporary_folders(&tmp),
        Vec::<String>::new(),
        "the temporary folders are removed"
    );
    let s = summary(&out);
    assert_eq!(s["status"], "interrupted");
    assert_eq!(s["ending"]["signal"], format!("SIG{signal}"));
    let t = s["final_time"].as_f64().expect("final_time");
    assert!(t > 0.0 && t < 1e5, "stopped at t = {t}");
    let text = std::fs::read_to_string(&csv).expect("results.csv");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(Some(lines.len() as u64 - 1), s["rows"].as_u64());
    let last: Vec<f64> = lines
        .last()
        .expect("rows")
        .split(',')
        .map(|v| v.parse().expect("a complete row"))
        .collect();
    assert_eq!(last.len(), 2);
    assert!(
        (last[0] - t).abs() < 1e-9,
        "the last row is at t = {t}: {last:?}"
    );
}

#[test]
fn sigint_stops_the_run_cleanly() {
    interrupt_with("INT");
}

#[test]
fn sigterm_stops_the_run_cleanly() {
    interrupt_with("TERM");
}
