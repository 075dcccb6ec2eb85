//! `cargo run --release -p evaluation --bin bench-estimator`: the estimator's cost per
//! step against the 20 ms real-time budget, and its OLS centre selection against
//! sysidentpy's FROLS on the same candidate matrix.
//!
//! 1. The 40 s hover identification flight of `scenarios/hover_estimation.toml` (3211s on
//!    the collective, pedal, longitudinal and lateral cyclic), ideal and noisy, simulated
//!    once and replayed to the estimator: all eight channels; the FMU's defaults
//!    (`fmu_estimator::fmu::default_config`, what users fly: adaptive MDM, window 100), the
//!    same at window 150 and again on the portable kernels, then every mode, DM and MDM, at
//!    window 150; the wall time of each
//!    `step` (median, 99th percentile, worst, mean) and the real-time factor 20 ms / mean on
//!    one core; then the shipped mean at window 150 in means of the equation-error peer (DM)
//!    of the same run, the figure that does not move with the machine's speed, and over the
//!    same replay on the portable kernels (`fmu_estimator::lanes`: the AVX2 kernels' peer,
//!    the same bits).
//! 2. The selection of 20 regressors from the 150 x 166 candidate matrix of
//!    `evaluation::estimation::frols_problem`: this crate's OLS against
//!    `FROLS.error_reduction_ratio` (sysidentpy 0.9.0, numpy), medians of repeated runs.
//!
//! Writes target/bench/estimator.json. Needs the Python environment (`cargo xtask setup`).

use std::process::Command;
use std::time::Instant;

use evaluation::EvalError;
use evaluation::bench::{percentile, write_report};
use evaluation::estimation::{STEP, frols_problem, multistep_3211, write_matrix, write_values};
use evaluation::paths::{python_tool, venv_python};
use fmu_estimator::ols::{OlsWorkspace, Stop};
use fmu_estimator::signals::{N_CHANNELS, N_INPUTS};
use fmu_estimator::{Config, Estimator, MODES, Method};
use xcell::plant::{Plant, PlantConfig};
use xcell::yaw_gyro::YawGyro;
use xcell::{Controls, Faults, Params};

/// (control, start s, amplitude) of the hover estimation flight.
const FLIGHT: [(usize, f64, f64); 4] = [
    (2, 2.0, 0.02),
    (3, 11.0, 0.05),
    (0, 20.0, 0.004),
    (1, 30.0, 0.004),
];
const STEPS: usize = 2000;
const TERMS: usize = 20;

type Samples = Vec<([f64; N_INPUTS], [f64; N_CHANNELS])>;

fn fly(noisy: bool) -> Result<Samples, EvalError> {
    let config = PlantConfig {
        turbulence_w20: if noisy { 7.6 } else { 0.0 },
        sensor_noise: if noisy { 0.05 } else { 0.0 },
        seed: 2011,
        ..PlantConfig::default()
    };
    let mut plant = Plant::new(
        Params::default(),
        YawGyro::default(),
        config,
        Faults::default(),
    )
    .map_err(|e| EvalError::Model(e.to_string()))?;
    (0..STEPS)
        .map(|k| {
            let t = k as f64 * STEP;
            let mut c = [0.0; 5];
            for (control, start, amplitude) in FLIGHT {
                c[control] += multistep_3211(t, start, 0.5, amplitude);
            }
            let s = plant.outputs().sensed;
            let sample = (
                [
                    s[0], s[1], s[2], s[6], s[7], s[8], s[3], s[4], s[9], s[10], c[0], c[1], c[2],
                    c[3], c[4],
                ],
                [s[11], s[12], s[13], s[14], s[15], s[16], s[17], s[18]],
            );
            plant.controls = Controls::from_array(c);
            plant
                .step(STEP)
                .map_err(|e| EvalError::Model(e.to_string()))?;
            Ok(sample)
        })
        .collect()
}

/// Step times (s) of one replay.
fn replay(samples: &Samples, config: &Config) -> Result<Vec<f64>, EvalError> {
    let mut est = Estimator::new(config.clone()).map_err(|e| EvalError::Model(e.to_string()))?;
    Ok(samples
        .iter()
        .map(|(x, y)| {
            let t0 = Instant::now();
            est.step(x, y, STEP);
            t0.elapsed().as_secs_f64()
        })
        .collect())
}

/// The benchmark takes no arguments (a misspelt one is an error, not ignored).
#[derive(clap::Parser)]
#[command(
    name = "bench-estimator",
    about = "See the module documentation and the README's Speed section"
)]
struct Options {}

fn main() -> std::process::ExitCode {
    let _: Options = clap::Parser::parse();
    evaluation::run_main("bench-estimator", bench)
}

fn bench() -> Result<(), EvalError> {
    // The FROLS peer runs in the project's Python: say so before the replays.
    let python = venv_python()?;
    let mut report = serde_json::Map::new();
    println!(
        "1. estimator step, hover estimation flight ({STEPS} steps of 20 ms), 8 channels, window 150"
    );
    println!(
        "   case   mode      method   median µs      p99 µs    worst µs     mean µs   × real time"
    );
    let shipped = fmu_estimator::fmu::default_config().map_err(EvalError::Model)?;
    let mut steps = Vec::new();
    for noisy in [false, true] {
        let samples = fly(noisy)?;
        // The FMU's defaults first (what users fly: adaptive MDM, window 100), the same at
        // window 150, then every mode and method at window 150.
        let w150 = Config {
            window: 150,
            ..shipped.clone()
        };
        let mut configs = vec![
            ("shipped".to_owned(), "w 100", shipped.clone()),
            ("shipped".to_owned(), "w 150", w150.clone()),
            // The same on the portable kernels (SSE2), the peer of the AVX2 ones.
            ("portable".to_owned(), "w 150", w150),
        ];
        for mode in MODES {
            for (method, name) in [(Method::Delta, "DM"), (Method::ModifiedDelta, "MDM")] {
                let config = Config {
                    window: 150,
                    method,
                    max_neurons: 150,
                    ..Config::for_mode(mode)
                };
                configs.push((mode.name().to_owned(), name, config));
            }
        }
        for (mode, name, config) in &configs {
            fmu_estimator::lanes::set_portable_only(mode == "portable");
            let t = replay(&samples, config);
            fmu_estimator::lanes::set_portable_only(false);
            let mut t = t?;
            let mean = t.iter().sum::<f64>() / t.len() as f64;
            t.sort_by(f64::total_cmp);
            let case = if noisy { "noisy" } else { "ideal" };
            let (median, p99, worst) = (percentile(&t, 0.5), percentile(&t, 0.99), t[t.len() - 1]);
            println!(
                "   {case:6} {mode:9} {name:7} {:11.1} {:11.1} {:11.1} {:11.1} {:13.0}",
                median * 1e6,
                p99 * 1e6,
                worst * 1e6,
                mean * 1e6,
                STEP / mean
            );
            steps.push(serde_json::json!({
                "case": case, "mode": mode, "method": name,
                "median_us": median * 1e6, "p99_us": p99 * 1e6, "worst_us": worst * 1e6,
                "mean_us": mean * 1e6, "real_time_factor": STEP / mean,
            }));
        }
    }
    // The figures that do not move with the machine: the shipped mean at window 150 over
    // that of a peer of the same run, the same flight and window.
    let mean_of = |case: &str, mode: &str, method: &str| {
        steps
            .iter()
            .find(|s| s["case"] == case && s["mode"] == mode && s["method"] == method)
            .and_then(|s| s["mean_us"].as_f64())
    };
    let ratios = |peer: (&str, &str), say: &dyn Fn(&str, f64)| {
        let mut by_case = serde_json::Map::new();
        for case in ["ideal", "noisy"] {
            if let (Some(shipped), Some(of_peer)) = (
                mean_of(case, "shipped", "w 150"),
                mean_of(case, peer.0, peer.1),
            ) {
                say(case, shipped / of_peer);
                by_case.insert(case.into(), serde_json::json!(shipped / of_peer));
            }
        }
        serde_json::Value::Object(by_case)
    };
    // The estimator's peer, the equation-error DM.
    let in_peer_means = ratios(("equation_error", "DM"), &|case, r| {
        println!("   {case:6} shipped at window 150: {r:.1} peer means (the equation-error DM's)")
    });
    report.insert("shipped_w150_in_peer_means".into(), in_peer_means);
    // The kernels' peer, the same replay on the portable ones (1 where the CPU has no AVX2:
    // the same kernels twice).
    let avx2 = fmu_estimator::lanes::uses_avx2();
    let kernels = if avx2 { "AVX2" } else { "portable" };
    let over_portable = ratios(("portable", "w 150"), &|case, r| {
        println!(
            "   {case:6} shipped at window 150 on {kernels} kernels: {r:.2} of the portable kernels' mean"
        )
    });
    report.insert("avx2".into(), serde_json::json!(avx2));
    report.insert("shipped_w150_over_portable".into(), over_portable);
    report.insert("step".into(), serde_json::Value::Array(steps));

    let (matrix, rows, columns, target) = frols_problem()?;
    let mut ws = OlsWorkspace::new(rows, columns);
    let stop = Stop {
        goal: 0.0,
        max_regressors: TERMS,
        collinearity: 1e-10,
    };
    let mut times = Vec::with_capacity(200);
    for _ in 0..200 {
        let t0 = Instant::now();
        ws.select(&matrix, rows, columns, 0, &target, stop, None)
            .ok_or_else(|| EvalError::Model("the OLS selection found no regressor".into()))?;
        times.push(t0.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    let ours = percentile(&times, 0.5);
    let chosen = ws.chosen().to_vec();
    let dir = tempfile::tempdir().map_err(|e| EvalError::file(std::env::temp_dir(), e))?;
    let (m, t) = (dir.path().join("psi.bin"), dir.path().join("y.bin"));
    write_matrix(&m, &matrix, rows, columns)?;
    write_values(&t, &target)?;
    let tool = |why: String| EvalError::Tool {
        tool: "frols_select.py".into(),
        why,
    };
    let out = Command::new(python)
        .arg(python_tool("frols_select.py"))
        .arg(&m)
        .arg(&t)
        .arg(TERMS.to_string())
        .arg("20")
        .output()
        .map_err(|e| tool(e.to_string()))?;
    if !out.status.success() {
        return Err(tool(String::from_utf8_lossy(&out.stderr).into_owned()));
    }
    let json: serde_json::Value =
        serde_json::from_slice(&out.stdout).map_err(|e| tool(e.to_string()))?;
    let theirs = json["seconds"].as_f64().unwrap_or(f64::NAN);
    let same = json["chosen"].as_array().map(|a| {
        a.iter()
            .filter_map(|v| v.as_u64())
            .map(|v| v as usize)
            .collect::<Vec<_>>()
    }) == Some(chosen);
    println!(
        "\n2. OLS selection of {TERMS} regressors from {rows} x {columns} candidates (medians)\n   this crate {:9.1} µs\n   sysidentpy {:9.1} µs   FROLS / OLS = {:.0}   same regressors: {same}",
        ours * 1e6,
        theirs * 1e6,
        theirs / ours
    );
    report.insert(
        "ols".into(),
        serde_json::json!({"rows": rows, "columns": columns, "terms": TERMS, "ours_us": ours * 1e6,
            "sysidentpy_us": theirs * 1e6, "ratio": theirs / ours, "same_regressors": same}),
    );
    write_report("estimator", &serde_json::Value::Object(report))
}
