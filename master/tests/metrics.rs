//! Scenario metrics: `cosim run` writes what a scenario declares it measures into
//! summary.json, and the values are those of the recorded signals (recomputed here from
//! results.csv); a metric on a signal the run does not record is refused before the run.

mod support;

use std::path::Path;

use master::error::EXIT_INVALID_INPUT;
use support::{cosim, heli_ssp, p, summary};

/// Hover with a lateral doublet at 0.5 s; roll measured in degrees against its trim value.
const MEASURED: &str = r#"
[experiment]
stop = 4.0
step = 0.02
[[signal]]
target = "delta_lat"
kind = "doublet"
start = 0.5
amplitude = 0.02
duration = 0.3
[[metric]]
name = "roll_minus_pitch_rms_deg"
kind = "rms"
signal = "phi"
minus = "theta"
from = 0.5
to = 3.0
scale = 57.29577951308232
[[metric]]
name = "roll_peak"
kind = "peak"
signal = "phi"
[[metric]]
name = "roll_final"
kind = "final"
signal = "phi"
[[metric]]
name = "rate_within"
kind = "within"
signal = "p"
tolerance = 0.05
[[metric]]
name = "roll_safe"
kind = "safe"
signal = "phi"
limit = 0.5
[[metric]]
name = "never_in_a_tiny_band"
kind = "settling_time"
signal = "p"
band = 1e-12
from = 0.5
"#;

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write");
    p(&path).to_owned()
}

/// The recorded columns of results.csv by name.
fn columns(out: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(out.join("results.csv")).expect("results.csv");
    let mut lines = text.lines();
    let names: Vec<String> = lines
        .next()
        .expect("header")
        .split(',')
        .map(str::to_owned)
        .collect();
    let mut cols = vec![Vec::new(); names.len()];
    for line in lines {
        for (c, v) in line.split(',').enumerate() {
            cols[c].push(v.parse::<f64>().expect("a number"));
        }
    }
    (names, cols)
}

#[test]
fn a_run_writes_its_metrics_and_they_are_those_of_the_recorded_signals() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("out");
    let scenario = write(dir.path(), "measured.toml", MEASURED);
    let ssp = p(&heli_ssp()).to_owned();
    let run = cosim(&[
        "run",
        &ssp,
        "--scenario",
        &scenario,
        "--out",
        p(&out),
        "--quiet",
    ]);
    assert_eq!(
        run.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let s = summary(&out);
    let m = &s["metrics"];
    let (names, cols) = columns(&out);
    let col = |n: &str| &cols[names.iter().position(|c| c == n).expect(n)];
    let (t, phi, theta, rate) = (col("time"), col("phi"), col("theta"), col("p"));
    let window: Vec<usize> = (0..t.len())
        .filter(|&i| (0.5..=3.0).contains(&t[i]))
        .collect();
    let rms = (window
        .iter()
        .map(|&i| (57.29577951308232 * (phi[i] - theta[i])).powi(2))
        .sum::<f64>()
        / window.len() as f64)
        .sqrt();
    let close = |a: &serde_json::Value, b: f64| {
        let a = a.as_f64().expect("a number");
        (a - b).abs() <= 1e-12 * b.abs().max(1.0)
    };
    assert!(
        close(&m["roll_minus_pitch_rms_deg"], rms),
        "{m} against {rms}"
    );
    let peak = phi.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    assert!(close(&m["roll_peak"], peak), "{m} against {peak}");
    assert!(close(&m["roll_final"], phi[phi.len() - 1]));
    let within = rate.iter().filter(|v| v.abs() <= 0.05).count() as f64 / rate.len() as f64;
    assert!(close(&m["rate_within"], within), "{m} against {within}");
    // The doublet moves the roll angle, within half a radian.
    assert!(peak > 1e-3, "the doublet moved nothing: {peak}");
    assert_eq!(m["roll_safe"], serde_json::Value::Bool(true));
    // A band no sampled rate stays in: no settling time.
    assert!(m["never_in_a_tiny_band"].is_null(), "{m}");
}

#[test]
fn a_metric_on_a_signal_not_recorded_or_malformed_is_refused_before_the_run() {
    let dir = tempfile::tempdir().expect("tmp");
    let ssp = p(&heli_ssp()).to_owned();
    let cases = [
        (
            "[record]\nsignals = [\"phi\"]\n[[metric]]\nname = \"q\"\nkind = \"rms\"\nsignal = \"theta\"\n",
            "metric q: theta is not recorded",
        ),
        (
            "[[metric]]\nname = \"s\"\nkind = \"settling_time\"\nsignal = \"phi\"\n",
            "metric s: kind \"settling_time\" needs band",
        ),
        (
            "[[metric]]\nname = \"r\"\nkind = \"rms\"\nsignal = \"phi\"\nlimit = 1.0\n",
            "metric r: kind \"rms\" does not use limit",
        ),
        (
            "[[metric]]\nname = \"w\"\nkind = \"rms\"\nsignal = \"phi\"\nfrom = 2.0\nto = 1.0\n",
            "metric w: to (1) must be after from (2)",
        ),
        (
            "[[metric]]\nname = \"d\"\nkind = \"mean\"\nsignal = \"phi\"\n[[metric]]\nname = \"d\"\nkind = \"max\"\nsignal = \"phi\"\n",
            "metric d: two metrics have this name",
        ),
        (
            "[[metric]]\nname = \"k\"\nkind = \"median\"\nsignal = \"phi\"\n",
            "unknown kind \"median\"",
        ),
    ];
    for (k, (text, expected)) in cases.iter().enumerate() {
        let scenario = write(dir.path(), &format!("bad{k}.toml"), text);
        let out = dir.path().join(format!("out{k}"));
        let run = cosim(&[
            "run",
            &ssp,
            "--scenario",
            &scenario,
            "--out",
            p(&out),
            "--quiet",
        ]);
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert_eq!(
            run.status.code(),
            Some(i32::from(EXIT_INVALID_INPUT)),
            "{text}: {stderr}"
        );
        assert!(stderr.contains(expected), "{text}: {stderr}");
    }
}
