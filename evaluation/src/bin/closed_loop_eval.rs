//! The closed-loop evaluation: every scenario of `evaluation::closed_loop_cases` flown by cosim on `target/ssp/closed_loop.ssp` with each
//! controller variant; writes `table.csv` and `table.md` (metrics per run, and the fault
//! goal: the NN-RFC's RMS error after the fault at most half that of plain DI on a priori
//! derivatives) into `--out` (default `out/closed_loop`).
//!
//! Then the specification table through the FMUs (`specs.md`) and the broken-loop frequency
//! sweep through cosim beside it (`sweep.md`).
//!
//! `cargo run --release -p evaluation --bin closed-loop-eval [-- --faults-only | --sweep-only] [--out DIR]`

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Parser;
use evaluation::EvalError;
use evaluation::closed_loop_cases::{
    Case, EXCITATION_AMPLITUDE, EXCITATION_HALF_PERIOD, Extras, Metrics, SEED, VARIANTS, all_cases,
    fault_cases, fault_error,
};
use evaluation::cosim::run_master;
use evaluation::paths::{packaged, python_tool, venv_python, workspace_root};
use evaluation::robustness::fly;
use master::tabular::{csv_field, markdown_header};

fn opt(x: Option<f64>, digits: usize) -> String {
    x.map_or("-".into(), |v| format!("{v:.digits$}"))
}

/// The closed-loop evaluation through cosim on closed_loop.ssp: attitude and fault cases
/// for every controller variant, the specification table and the broken-loop sweep.
#[derive(Parser)]
#[command(name = "closed-loop-eval")]
struct Options {
    /// Only the four fault scenarios (no Python needed).
    #[arg(long, conflicts_with = "sweep_only")]
    faults_only: bool,
    /// Only the broken-loop frequency sweep (shows the linearization beside it when a full
    /// run left specs.json).
    #[arg(long)]
    sweep_only: bool,
    /// Output directory (default out/closed_loop).
    #[arg(long)]
    out: Option<PathBuf>,
}

fn main() -> std::process::ExitCode {
    let o = Options::parse();
    evaluation::run_main("closed-loop-eval", || evaluate(&o))
}

fn evaluate(o: &Options) -> Result<(), EvalError> {
    let (faults_only, sweep_only) = (o.faults_only, o.sweep_only);
    let out = o
        .out
        .clone()
        .unwrap_or_else(|| workspace_root().join("out/closed_loop"));
    let ssp = packaged("target/ssp/closed_loop.ssp")?;
    if !faults_only && !sweep_only {
        // The specification table runs python-control: say so before an hour of flights.
        venv_python()?;
    }
    std::fs::create_dir_all(&out).map_err(|e| EvalError::file(&out, e))?;
    if sweep_only {
        return sweeps(&ssp, &out);
    }
    let cases = if faults_only {
        fault_cases()
    } else {
        all_cases()
    };
    let mut results: Vec<(Case, &str, Metrics)> = Vec::new();
    // The derivatives the NN-RFC flew on at the end of the calm 5 degree run at each speed.
    let mut estimates = serde_json::Map::new();
    for case in &cases {
        for v in &VARIANTS {
            let flight = fly(&ssp, case, v, &Extras::default(), None)?;
            if v.name == "NN-RFC"
                && case.fault.is_none()
                && !case.noisy
                && case.name.starts_with("5 ")
            {
                let last = flight.table.rows.len().saturating_sub(1);
                let mut model = serde_json::Map::new();
                for n in fmu_nnrfc::derivatives::NAMES {
                    let column = flight.table.column(&format!("nnrfc.model.{n}"))?;
                    model.insert(n.to_string(), column[last].into());
                }
                estimates.insert(format!("{}", case.speed), model.into());
            }
            let m = flight.metrics;
            eprintln!(
                "closed-loop-eval: {} m/s {} / {}: rms after {:.3} {:.3} deg{}",
                case.speed,
                case.name,
                v.name,
                m.rms_after_deg[0],
                m.rms_after_deg[1],
                if m.safe { "" } else { "  NOT SAFE" }
            );
            results.push((case.clone(), v.name, m));
        }
    }
    let mut csv = String::from(
        "speed,case,variant,completed,safe,largest_excursion_deg,rise_time_s,overshoot_percent,settling_time_s,rms_before_roll_deg,rms_before_pitch_deg,rms_after_roll_deg,rms_after_pitch_deg,activity_lon_rad_s,activity_lat_rad_s\n",
    );
    let mut md = format!(
        "# Closed-loop evaluation\n\nEvery run: 40 s at 50 Hz through cosim on closed_loop.ssp (plant, estimator at its defaults, adaptive MDM window 100, NN-RFC), cyclic excitation: square waves of {EXCITATION_AMPLITUDE} rad, half periods {:?} s (lon, lat); noisy = W20 7.6 m/s and 5% sensor noise; seed {SEED}. RMS: model-following error (reference model − true attitude), before and after t = 20 s. Rise (10–90%), overshoot and settling (10% band) of the true attitude on each step or first doublet half. Command: `cargo run --release -p evaluation --bin closed-loop-eval`.\n\n| speed | case | variant | safe | max att. ° | rise s | overshoot % | settling s | RMS roll/pitch before ° | RMS roll/pitch after ° | activity lon/lat rad/s |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
        EXCITATION_HALF_PERIOD
    );
    for (c, v, m) in &results {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{:.3},{},{:.2},{},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4}",
            c.speed,
            csv_field(&c.name),
            csv_field(v),
            m.completed,
            m.safe,
            m.largest_excursion_deg,
            opt(m.rise_time, 3),
            m.overshoot_percent,
            opt(m.settling_time, 2),
            m.rms_before_deg[0],
            m.rms_before_deg[1],
            m.rms_after_deg[0],
            m.rms_after_deg[1],
            m.activity[0],
            m.activity[1]
        );
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {:.1} | {} | {:.0} | {} | {:.3} / {:.3} | {:.3} / {:.3} | {:.3} / {:.3} |",
            c.speed,
            c.name,
            v,
            if m.safe { "yes" } else { "**no**" },
            m.largest_excursion_deg,
            opt(m.rise_time, 2),
            m.overshoot_percent,
            opt(m.settling_time, 1),
            m.rms_before_deg[0],
            m.rms_before_deg[1],
            m.rms_after_deg[0],
            m.rms_after_deg[1],
            m.activity[0],
            m.activity[1]
        );
    }
    md.push_str("\n## Fault goal\n\nAfter the fault, the NN-RFC's RMS error on the affected axis (lateral: roll, longitudinal: pitch, else the larger of the two) against plain DI on a priori derivatives (goal ≤ 0.5), and whether each stayed safe.\n\n| fault | DI a priori RMS ° | NN-RFC RMS ° | ratio | goal | DI safe | NN-RFC safe |\n|---|---|---|---|---|---|---|\n");
    for c in cases.iter().filter(|c| c.fault.is_some()) {
        let find = |v: &str| {
            results
                .iter()
                .find(|(k, name, _)| k == c && *name == v)
                .map(|(_, _, m)| m)
        };
        if let (Some(di), Some(nn)) = (find("DI a priori"), find("NN-RFC")) {
            let worst = |m: &Metrics| fault_error(c, m);
            let ratio = worst(nn) / worst(di);
            let _ = writeln!(
                md,
                "| {} | {:.3} | {:.3} | {:.2} | {} | {} | {} |",
                c.name,
                worst(di),
                worst(nn),
                ratio,
                if ratio <= 0.5 && (nn.safe || !di.safe) {
                    "met"
                } else {
                    "**not met**"
                },
                di.safe,
                nn.safe
            );
        }
    }
    for (name, text) in [("table.csv", &csv), ("table.md", &md)] {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(|e| EvalError::file(&path, e))?;
    }
    if !estimates.is_empty() {
        specifications(&out, estimates)?;
    }
    if !faults_only {
        sweeps(&ssp, &out)?;
    }
    eprintln!(
        "closed-loop-eval: {} runs; wrote {}",
        results.len(),
        out.display()
    );
    Ok(())
}

/// The specification table (thesis 5.3) with a priori and in-flight derivatives, by
/// `evaluation/python/loop_specs.py` through the FMUs: `specs.md` and `specs.json`.
fn specifications(
    out: &std::path::Path,
    estimates: serde_json::Map<String, serde_json::Value>,
) -> Result<(), EvalError> {
    let est = out.join("estimates.json");
    let json = out.join("specs.json");
    std::fs::write(&est, serde_json::Value::from(estimates).to_string())
        .map_err(|e| EvalError::file(&est, e))?;
    let o = std::process::Command::new(venv_python()?)
        .arg(python_tool("loop_specs.py"))
        .arg(packaged("target/fmu/heli.fmu")?)
        .arg(packaged("target/fmu/nnrfc.fmu")?)
        .arg("--estimates")
        .arg(&est)
        .arg("--json")
        .arg(&json)
        .output()
        .map_err(|e| EvalError::Tool {
            tool: "loop_specs.py".into(),
            why: e.to_string(),
        })?;
    let table = String::from_utf8_lossy(&o.stdout);
    let md = format!(
        "# Attitude-control specifications (thesis 5.3)\n\nheli.fmu linearized through Model Exchange, nnrfc.fmu through its directional derivatives, loop by python-control (`evaluation/python/loop_specs.py`); one loop broken at a time at the actuator, the other closed. Estimated: the derivatives the NN-RFC flew on at the end of the calm 5 degree run at that speed. Specs: max Re(λ) ≤ 0, GM ≥ 6 dB, PM ≥ 45°, ωc ≤ 10 rad/s.\n\n{table}"
    );
    let path = out.join("specs.md");
    std::fs::write(&path, md).map_err(|e| EvalError::file(&path, e))?;
    if !o.status.success() {
        eprintln!(
            "closed-loop-eval: a specification is not met:\n{table}{}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    Ok(())
}

/// The broken-loop sweep through cosim at every speed and axis, beside the linearization's
/// margins (`specs.json` if present): `sweep.md`.
fn sweeps(ssp: &std::path::Path, out: &std::path::Path) -> Result<(), EvalError> {
    use evaluation::loop_metrics::Axis;
    use evaluation::loop_sweep::{
        FREQUENCIES as SWEEP_FREQUENCIES, loop_transfer, margins, scenario as sweep_scenario,
    };
    let linear: Vec<serde_json::Value> = std::fs::read_to_string(out.join("specs.json"))
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or_default();
    let lin = |speed: f64, axis: &str, key: &str| {
        linear
            .iter()
            .find(|r| {
                r["speed"].as_f64() == Some(speed)
                    && r["derivatives"] == "a priori"
                    && r["delay_s"].as_f64().is_some_and(|d| d > 0.0)
            })
            .and_then(|r| r[axis][key].as_f64())
    };
    let dir = workspace_root().join("scenarios");
    let mut md = String::from(
        "# Broken-loop frequency sweep through the co-simulation\n\nA sine of 0.002 rad injected at the loop break (`excitation_lat` or `excitation_lon`, added to the controller's cyclic), 10 periods (at least 12 s) per frequency, the last 60% fitted at the injected frequency; L(jω) = −C/U with C the controller's part and U the total cyclic. Controller on a priori derivatives, no adaptation (the linear controller the linearization describes). Beside it, the linearization through ME and directional derivatives with the 30 ms sample delay (`specs.md`). Command: `cargo run --release -p evaluation --bin closed-loop-eval`.\n\n| speed | axis | ωc sweep | ωc linear | PM sweep ° | PM linear ° | GM sweep dB | GM linear dB |\n|---|---|---|---|---|---|---|---|\n",
    );
    let titles = ["speed", "axis"].map(String::from).into_iter();
    let mut points_md = String::from("\n## Measured points |L|, ∠L\n\n");
    points_md.push_str(&markdown_header(
        &titles
            .chain(SWEEP_FREQUENCIES.iter().map(|w| format!("{w} rad/s")))
            .collect::<Vec<_>>(),
    ));
    for speed in [0.0, 10.0, 20.0] {
        for axis in [Axis::Roll, Axis::Pitch] {
            let mut points = Vec::with_capacity(SWEEP_FREQUENCIES.len());
            for w in SWEEP_FREQUENCIES {
                let run = run_master(ssp, &sweep_scenario(speed, axis, w), &dir)?;
                points.push((w, loop_transfer(&run.table, axis, w)?));
            }
            let m = margins(&points);
            let name = axis.name();
            let _ = writeln!(
                md,
                "| {speed} | {name} | {} | {} | {} | {} | {} | {} |",
                opt(m.crossover, 2),
                opt(lin(speed, name, "crossover_rad_s"), 2),
                opt(m.phase_margin, 1),
                opt(lin(speed, name, "phase_margin_deg"), 1),
                opt(m.gain_margin_db, 1),
                opt(lin(speed, name, "gain_margin_db"), 1),
            );
            let _ = write!(points_md, "| {speed} | {name} | ");
            for (_, l) in &points {
                let _ = write!(points_md, "{:.3}, {:.0}° | ", l.abs(), l.phase_deg());
            }
            points_md.push('\n');
            eprintln!("closed-loop-eval: sweep {speed} m/s {name}: {m:?}");
        }
    }
    md.push_str(&points_md);
    let path = out.join("sweep.md");
    std::fs::write(&path, md).map_err(|e| EvalError::file(&path, e))
}
