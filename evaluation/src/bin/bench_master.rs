//! `cargo run --release -p evaluation --features c-fixtures --bin bench-master`: the master's own cost.
//!
//! 1. The hover identification flight (heli.fmu, 50 Hz, 40 s, 66 recorded columns) through
//!    cosim against a direct Rust loop over the same plant that evaluates the same signals
//!    and writes the same number of columns with the same CSV writer.
//! 2. The master's own time per step (wall time outside the FMUs' calls) against FMPy's,
//!    where the FMU's cost does not hide it: the C test FMU pd_attitude alone (cosim against
//!    fmpy.simulate_fmu and fmpy.ssp.simulate_ssp), and the heli + pd_attitude closed loop
//!    (cosim against fmpy.ssp.simulate_ssp) with the time inside fmi2DoStep subtracted.
//!
//! Blocks alternate and medians are reported. Needs `cargo xtask package` and the venv.

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use evaluation::EvalError;
use evaluation::bench::{median, write_report};
use evaluation::cosim::package_ssp;
use evaluation::paths::{packaged, python_tool, venv_python, workspace_root};
use master::engine::{RowSink, RunOptions, Simulation};
use master::error::CosimError;
use master::record::CsvSink;
use master::scenario::Scenario;
use master::system::ResolvedSystem;
use xcell::plant::{Plant, PlantConfig};
use xcell::{Faults, Params, yaw_gyro::YawGyro};

const BLOCKS: usize = 7;

/// One cosim run: (wall seconds per step, master seconds per step outside the FMUs).
fn cosim(system: &Path, scenario: &Scenario, csv: &Path) -> Result<(f64, f64), EvalError> {
    let sys = ResolvedSystem::load(system, &[])?;
    let sim = Simulation::prepare(sys, scenario.clone(), RunOptions::default())?;
    let mut sink = CsvSink::create(csv, &[])?;
    let t0 = Instant::now();
    let outcome = sim.run(&mut sink, &mut |_, _| {})?;
    sink.finish()?;
    let wall = t0.elapsed().as_secs_f64();
    let steps = outcome.steps as f64;
    let in_fmus: f64 = outcome.fmu_time.iter().map(|(_, t)| t).sum();
    Ok((wall / steps, (outcome.wall_time - in_fmus) / steps))
}

/// The direct loop: the plant, the scenario's signals, `columns` values per row.
fn direct(scenario: &Scenario, columns: usize, csv: &Path) -> Result<f64, EvalError> {
    let config = PlantConfig {
        trim_speed: 0.0,
        turbulence_w20: 7.6,
        sensor_noise: 0.05,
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
    let names: Vec<String> = (0..columns).map(|i| format!("c{i}")).collect();
    let mut sink = CsvSink::create(csv, &[])?;
    sink.header(&names)?;
    let (h, stop) = (0.02, 40.0);
    let n = (stop / h) as usize;
    let names_in = [
        "delta_lon",
        "delta_lat",
        "delta_col",
        "delta_ped",
        "delta_thr",
    ];
    let by_input: Vec<(usize, &master::scenario::signal::Signal)> = scenario
        .signals
        .iter()
        .filter_map(|s| names_in.iter().position(|n| *n == s.target).map(|i| (i, s)))
        .collect();
    let mut row = vec![0.0; columns];
    let t0 = Instant::now();
    for k in 0..n {
        let t = k as f64 * h;
        let mut c = [0.0; 5];
        for (i, s) in &by_input {
            c[*i] = s.apply(t, c[*i]);
        }
        plant.controls = xcell::Controls::from_array(c);
        plant.step(h).map_err(|e| EvalError::Model(e.to_string()))?;
        let o = plant.outputs();
        for (j, r) in row.iter_mut().enumerate() {
            *r = match j % 40 {
                i if i < 19 => o.sensed[i],
                i if i < 38 => o.truth[i - 19],
                38 => o.airframe.thrust,
                _ => o.actuators.throttle,
            };
        }
        sink.row((k + 1) as f64 * h, &row)?;
    }
    sink.finish()?;
    Ok(t0.elapsed().as_secs_f64() / n as f64)
}

/// The benchmark takes no arguments (a misspelt one is an error, not ignored).
#[derive(clap::Parser)]
#[command(
    name = "bench-master",
    about = "See the module documentation and the README's Speed section"
)]
struct Options {}

fn main() -> std::process::ExitCode {
    let _: Options = clap::Parser::parse();
    evaluation::run_main("bench-master", bench)
}

fn bench() -> Result<(), EvalError> {
    // FMPy is the peer: say at once when its environment is missing.
    let python = venv_python()?;
    let heli_ssp = packaged("target/ssp/heli.ssp")?;
    let heli_fmu = packaged("target/fmu/heli.fmu")?;
    let test_system = |name: &str| {
        workspace_root()
            .join("tests/systems")
            .join(name)
            .join("SystemStructure.ssd")
    };
    let dir = tempfile::tempdir().map_err(|e| EvalError::file(std::env::temp_dir(), e))?;
    let csv = dir.path().join("bench.csv");

    // 1. cosim against the direct loop on the hover identification flight.
    let hover = Scenario::load(&workspace_root().join("scenarios/hover_identification.toml"))
        .map_err(CosimError::from)?;
    let columns = {
        let sys = ResolvedSystem::load(&heli_ssp, &[])?;
        Simulation::prepare(sys, hover.clone(), RunOptions::default())?
            .recorded_names()
            .len()
    };
    let (mut d, mut c, mut m) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..BLOCKS {
        d.push(direct(&hover, columns, &csv)?);
        let (wall, own) = cosim(&heli_ssp, &hover, &csv)?;
        c.push(wall);
        m.push(own);
    }
    let (d, c, m) = (median(d), median(c), median(m));
    println!(
        "1. hover identification flight, heli.fmu at 50 Hz, {columns} columns written, {BLOCKS} alternating blocks, medians"
    );
    println!("   direct Rust loop          {:8.2} us/step", d * 1e6);
    println!(
        "   cosim                     {:8.2} us/step   ({:+.1}% of the direct loop)",
        c * 1e6,
        (c / d - 1.0) * 100.0
    );
    println!(
        "   cosim outside the FMU     {:8.2} us/step   (exchange, signals, CSV row)",
        m * 1e6
    );

    // 2. The master's own cost against FMPy's.
    let pd = c_fmus::pd_attitude::build(dir.path());
    let pd_ssp = dir.path().join("pd_alone.ssp");
    package_ssp(
        &test_system("pd_alone"),
        &[("pd_attitude.fmu", &pd)],
        &pd_ssp,
    )?;
    let loop_ssp = dir.path().join("heli_pd.ssp");
    package_ssp(
        &test_system("heli_pd"),
        &[("heli.fmu", &heli_fmu), ("pd_attitude.fmu", &pd)],
        &loop_ssp,
    )?;
    let steps = 5000;
    let plain = Scenario::parse(
        &format!(
            "[experiment]\nstop = {}\nstep = 0.02\n",
            steps as f64 * 0.02
        ),
        dir.path(),
    )
    .map_err(CosimError::from)?;
    let (mut pd_wall, mut pd_own, mut loop_own) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..BLOCKS {
        let (w, o) = cosim(&pd_ssp, &plain, &csv)?;
        pd_wall.push(w);
        pd_own.push(o);
        loop_own.push(cosim(&loop_ssp, &plain, &csv)?.1);
    }
    let (pd_wall, pd_own, loop_own) = (median(pd_wall), median(pd_own), median(loop_own));
    let tool = |why: String| EvalError::Tool {
        tool: "bench_fmpy.py".into(),
        why,
    };
    let out = Command::new(python)
        .arg(python_tool("bench_fmpy.py"))
        .arg("--fmu")
        .arg(&pd)
        .arg("--inputs")
        .arg("phi,theta,p,q,phi_ref,theta_ref")
        .arg("--ssp")
        .arg(&pd_ssp)
        .arg("--ssp")
        .arg(&loop_ssp)
        .arg("--steps")
        .arg(steps.to_string())
        .arg("--repeat")
        .arg("3")
        .output()
        .map_err(|e| tool(e.to_string()))?;
    if !out.status.success() {
        return Err(tool(String::from_utf8_lossy(&out.stderr).into_owned()));
    }
    let fmpy: serde_json::Value =
        serde_json::from_slice(&out.stdout).map_err(|e| tool(e.to_string()))?;
    let f = |v: &serde_json::Value| v.as_f64().unwrap_or(f64::NAN);
    let fmu_s = f(&fmpy["simulate_fmu_s_per_step"]);
    let ssp = |p: &Path, k: &str| f(&fmpy["ssp"][p.display().to_string()][k]);
    let (pd_ssp_wall, loop_ssp_own) = (
        ssp(&pd_ssp, "wall_s_per_step"),
        ssp(&loop_ssp, "master_s_per_step"),
    );
    println!(
        "\n2. the master's own cost per 20 ms step, {steps} steps (cosim: {BLOCKS} runs, FMPy: 3), medians"
    );
    println!("   pd_attitude alone (C FMU, 6 inputs, 2 outputs):");
    println!(
        "     cosim                   {:8.2} us/step ({:.2} us outside the FMU)",
        pd_wall * 1e6,
        pd_own * 1e6
    );
    println!(
        "     fmpy.simulate_fmu       {:8.2} us/step   FMPy / cosim = {:.0}",
        fmu_s * 1e6,
        fmu_s / pd_wall
    );
    println!(
        "     fmpy.ssp.simulate_ssp   {:8.2} us/step   FMPy / cosim = {:.0}",
        pd_ssp_wall * 1e6,
        pd_ssp_wall / pd_wall
    );
    println!("   heli + pd_attitude closed loop, time inside the FMUs subtracted:");
    println!(
        "     cosim                   {:8.2} us/step",
        loop_own * 1e6
    );
    println!(
        "     fmpy.ssp.simulate_ssp   {:8.2} us/step   FMPy / cosim = {:.0}",
        loop_ssp_own * 1e6,
        loop_ssp_own / loop_own
    );
    let report = serde_json::json!({
        "hover_identification": {"columns": columns, "direct_us_per_step": d * 1e6, "cosim_us_per_step": c * 1e6,
            "cosim_over_direct": c / d, "cosim_outside_fmu_us_per_step": m * 1e6},
        "pd_alone": {"cosim_us_per_step": pd_wall * 1e6, "cosim_outside_fmu_us_per_step": pd_own * 1e6,
            "fmpy_simulate_fmu_us_per_step": fmu_s * 1e6, "fmpy_simulate_ssp_us_per_step": pd_ssp_wall * 1e6},
        "heli_pd_loop": {"cosim_master_us_per_step": loop_own * 1e6, "fmpy_simulate_ssp_master_us_per_step": loop_ssp_own * 1e6},
    });
    write_report("master", &report)
}
