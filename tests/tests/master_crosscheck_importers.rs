//! cosim in its standard mode against two other importers of heli.fmu on the same input
//! table (a 3211 on each control in turn, the schedule of tests/tests/rust_fmi.rs): FMPy's
//! `fmpy.simulate_fmu` (tests/python/tools/fmpy_reference_run.py) and rust-fmi (the `fmi`
//! crate). cosim runs `target/ssp/heli.ssp` with table signals on its system inputs.
//!
//! What each importer does (t_n = n h, h = 0.02, 500 steps):
//! - cosim: fmi2SetupExperiment(start 0, stop 10); inputs at t0 set in initialization mode;
//!   each step: set inputs(t_n), fmi2DoStep(t_n, h), get outputs; rows at t0 and at t_{n+1}
//!   (stamped t0 + (n+1) h).
//! - rust-fmi (as driven here): fmi2SetupExperiment(start 0, no stop time); inputs set after
//!   fmi2ExitInitializationMode; then the same per-step sequence with fmi2DoStep(n h, h).
//! - fmi-sim (rust-fmi's simulator, `fmi-sim --model heli.fmu -i input.csv cs`): inputs at
//!   t0 set before fmi2EnterInitializationMode, fmi2SetupExperiment(start 0, stop 10); each
//!   step: record outputs at t_n, set inputs linearly interpolated in the table at t_n,
//!   fmi2DoStep(t0 + n h, h); rows at t_n. At a table row the interpolation returns
//!   v_{k-1} + (v_k - v_{k-1}) * 1, which equals v_k exactly for the 0, +A, -A values of a
//!   3211 (A - 2A and -A + 2A are exact in binary floating point).
//! - FMPy: fmi2SetupExperiment(start 0, stop 10); inputs at t0 set in initialization mode;
//!   fmi2DoStep(t_n, (n+1) h - n h): the step size is h only up to rounding
//!   (0.020000000000000018 at n = 25); rows stamped (n+1) h.
//!
//! So cosim, rust-fmi and fmi-sim make the same numerical calls and must agree bit for bit (the inputs
//! at t0 are the start values 0 for all three, and the stop time matters only to a step past
//! it): measured bit-identical. FMPy differs by the effect of its step-size rounding: measured
//! 3.45e-13 relative (in units of 1 + |y|, on az), as rust-fmi vs FMPy in rust_fmi.rs.

use std::path::Path;
use testbed_tests::cosim::Recorded;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use master::scenario::Shape;
use testbed_tests::cosim::{Table, bitwise_equal, heli_ssp, run_master, run_python_tool};
use testbed_tests::{fmi_sim, fmu_path, value_references};

const STEP: f64 = 0.02;
const STEPS: usize = 500;
const INPUTS: [&str; 4] = ["delta_lon", "delta_lat", "delta_col", "delta_ped"];
/// Compared outputs: sensed signals (system connectors of heli.ssp), one noise-free state
/// and the rotor speed.
const OUTPUTS: [&str; 8] = ["phi", "theta", "p", "q", "r", "az", "truth.u", "Omega"];

/// 3211 starts, unit times and amplitudes per input (as in tests/tests/rust_fmi.rs).
const SCHEDULE: [(f64, f64, f64); 4] = [
    (0.5, 0.3, 0.01),
    (3.0, 0.3, 0.01),
    (5.5, 0.3, 0.02),
    (8.0, 0.3, 0.05),
];

/// One row per communication point: t, then the four inputs. The 3211 values come from
/// cosim's own signal shape (window edges within 1e-9 s count as reached), so that the
/// table and the 3211 signals of `system_input_3211_signals_equal_the_table` are the same
/// function; for the importers the table is just data.
fn input_table() -> Vec<[f64; 5]> {
    (0..=STEPS)
        .map(|k| {
            let t = k as f64 * STEP;
            let mut row = [t, 0.0, 0.0, 0.0, 0.0];
            for (i, (start, unit_time, amplitude)) in SCHEDULE.iter().enumerate() {
                let shape = Shape::Multistep3211 {
                    start: *start,
                    amplitude: *amplitude,
                    unit_time: *unit_time,
                };
                row[i + 1] = shape.value(t).unwrap_or(0.0);
            }
            row
        })
        .collect()
}

fn write_table(table: &[[f64; 5]], path: &Path) {
    let mut text = format!("time,{}\n", INPUTS.join(","));
    for row in table {
        let cells: Vec<String> = row.iter().map(|v| format!("{v:?}")).collect();
        text += &cells.join(",");
        text.push('\n');
    }
    std::fs::write(path, text).expect("write the input table");
}

fn run_rust_fmi(table: &[[f64; 5]]) -> Table {
    let import: Fmi2Import =
        fmi::import::from_path(fmu_path("heli")).expect("rust-fmi imports heli.fmu");
    let vr = value_references(&import);
    let mut inst = import
        .instantiate_cs("rust-fmi", false, false)
        .expect("instantiate");
    Common::setup_experiment(&mut inst, None, 0.0, None).expect("setup");
    Common::enter_initialization_mode(&mut inst).expect("enter initialization");
    Common::exit_initialization_mode(&mut inst).expect("exit initialization");
    let in_vrs: Vec<u32> = INPUTS.iter().map(|n| vr[*n]).collect();
    let out_vrs: Vec<u32> = OUTPUTS.iter().map(|n| vr[*n]).collect();
    let mut out = Table {
        names: OUTPUTS.iter().map(|s| s.to_string()).collect(),
        ..Table::default()
    };
    let mut y = vec![0.0; OUTPUTS.len()];
    inst.set_real(&in_vrs, &table[0][1..]).expect("set inputs");
    inst.get_real(&out_vrs, &mut y).expect("get outputs");
    out.times.push(0.0);
    out.rows.push(y.clone());
    for (k, row) in table.iter().enumerate().take(table.len() - 1) {
        inst.set_real(&in_vrs, &row[1..]).expect("set inputs");
        CoSimulation::do_step(&inst, k as f64 * STEP, STEP, true).expect("do_step");
        inst.get_real(&out_vrs, &mut y).expect("get outputs");
        out.times.push((k + 1) as f64 * STEP);
        out.rows.push(y.clone());
    }
    out
}

fn run_fmi_sim(input: &Path, dir: &Path) -> Table {
    let output = dir.join("fmi-sim.csv");
    let out = std::process::Command::new(fmi_sim())
        .arg("--model")
        .arg(fmu_path("heli"))
        .arg("--input-file")
        .arg(input)
        .arg("--output-file")
        .arg(&output)
        .args(["co-simulation", "-s", "0", "-f"])
        .arg(format!("{:?}", STEPS as f64 * STEP))
        .arg("--output-interval")
        .arg(format!("{STEP:?}"))
        .output()
        .expect("run fmi-sim");
    assert!(
        out.status.success(),
        "fmi-sim failed:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    testbed_tests::cosim::read_csv(&output)
}

fn run_fmpy(input: &Path, dir: &Path) -> Table {
    let output = dir.join("fmpy.csv");
    let outputs = OUTPUTS.join(",");
    run_python_tool(
        &testbed_tests::cosim::cross_check_tool("fmpy_reference_run.py"),
        &[
            fmu_path("heli").as_os_str(),
            input.as_os_str(),
            output.as_os_str(),
            "--outputs".as_ref(),
            outputs.as_ref(),
        ],
    );
    testbed_tests::cosim::read_csv(&output)
}

/// cosim's column of an output: sensed signals through heli.ssp's system connectors, the
/// rest as heli.<name> ([record] add).
fn cosim_column(t: &Table, name: &str) -> Vec<f64> {
    match name {
        "truth.u" => t.col("heli.truth.u"),
        n => t.col(n),
    }
}

fn table_scenario() -> String {
    let mut s = format!(
        "[experiment]\nstart = 0.0\nstop = {:?}\nstep = {STEP:?}\nalgorithm = \"jacobi\"\n",
        STEPS as f64 * STEP
    );
    for name in INPUTS {
        s += &format!(
            "[[signal]]\ntarget = \"{name}\"\nkind = \"table\"\nfile = \"input.csv\"\ncolumn = \"{name}\"\n"
        );
    }
    s += "[record]\nadd = [\"heli.truth.u\"]\n";
    s
}

/// The three importers on the same input table.
#[test]
fn cosim_fmpy_and_rust_fmi_fly_the_same_3211_table() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let table = input_table();
    let input = dir.path().join("input.csv");
    write_table(&table, &input);

    let cosim = run_master(&heli_ssp(), &table_scenario(), dir.path());
    assert_eq!(
        cosim.outcome.ending,
        master::engine::Ending::Completed,
        "{}",
        cosim.outcome.ending.describe()
    );
    let cosim = cosim.table;
    let rust = run_rust_fmi(&table);
    let fmpy = run_fmpy(&input, dir.path());

    // Rows at t0 and after each step, stamped t_n = n h: the same grid everywhere.
    assert_eq!(cosim.rows.len(), STEPS + 1, "cosim rows");
    assert_eq!(fmpy.rows.len(), STEPS + 1, "FMPy rows");
    assert!(
        bitwise_equal(&cosim.times, &rust.times),
        "cosim's times are n h"
    );
    assert!(
        bitwise_equal(&cosim.times, &fmpy.times),
        "cosim's and FMPy's times"
    );
    // The inputs cosim applied: row n + 1 holds what was applied over the step from t_n.
    for (i, name) in INPUTS.iter().enumerate() {
        let applied = cosim.col(&format!("heli.{name}"));
        for (k, row) in table.iter().enumerate().take(STEPS) {
            assert_eq!(
                applied[k + 1].to_bits(),
                row[i + 1].to_bits(),
                "{name} over the step from row {k}"
            );
        }
    }

    let mut worst_fmpy: (f64, &str) = (0.0, "");
    for name in OUTPUTS {
        let ours = cosim_column(&cosim, name);
        let rust_fmi = rust.col(name);
        // Same calls with the same arguments on the same binary: bit for bit.
        if let Some(k) = (0..ours.len()).find(|&k| ours[k].to_bits() != rust_fmi[k].to_bits()) {
            panic!(
                "{name} at row {k} (t = {:?}): cosim {:?}, rust-fmi {:?}",
                cosim.times[k], ours[k], rust_fmi[k]
            );
        }
        // FMPy: its step sizes (n+1) h - n h differ from h by up to ~1e-15 relative; cosim vs
        // FMPy measured 3.45e-13 relative in units of 1 + |y| over this flight (on az; the
        // same as rust-fmi vs FMPy in tests/tests/rust_fmi.rs, since cosim equals rust-fmi).
        // The bound 1e-12 leaves margin and still catches any real difference (a step of
        // delay or a missed input changes values by 1e-4 or more).
        let theirs = fmpy.col(name);
        for (k, (x, y)) in ours.iter().zip(&theirs).enumerate() {
            let err = (x - y).abs() / (1.0 + y.abs());
            assert!(
                err < 1e-12,
                "{name} at row {k} (t = {:?}): cosim {x:?}, FMPy {y:?} ({err:e})",
                cosim.times[k]
            );
            if err > worst_fmpy.0 {
                worst_fmpy = (err, name);
            }
        }
    }
    // The comparison is not of flat lines: the 3211s moved the helicopter.
    let phi = cosim.col("phi");
    let span =
        phi.iter().cloned().fold(f64::MIN, f64::max) - phi.iter().cloned().fold(f64::MAX, f64::min);
    assert!(span > 0.01, "roll moved only {span} rad");
    eprintln!(
        "cosim = rust-fmi bit for bit; cosim vs FMPy at most {:e} relative ({})",
        worst_fmpy.0, worst_fmpy.1
    );
}

/// The same flight written as 3211 signals on heli.ssp's system inputs (the way a scenario
/// usually says it) must apply the same inputs as the table: each 3211 is active only inside
/// its window, so afterwards the connector is back at 0 (a system input with no signal
/// active holds 0, not its last value).
#[test]
fn system_input_3211_signals_equal_the_table() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let table = input_table();
    write_table(&table, &dir.path().join("input.csv"));
    let tabled = run_master(&heli_ssp(), &table_scenario(), dir.path()).table;
    let mut scenario = format!(
        "[experiment]\nstart = 0.0\nstop = {:?}\nstep = {STEP:?}\nalgorithm = \"jacobi\"\n",
        STEPS as f64 * STEP
    );
    for (name, (t0, u, a)) in INPUTS.iter().zip(SCHEDULE) {
        scenario += &format!(
            "[[signal]]\ntarget = \"{name}\"\nkind = \"3211\"\nstart = {t0:?}\nunit_time = {u:?}\namplitude = {a:?}\n"
        );
    }
    scenario += "[record]\nadd = [\"heli.truth.u\"]\n";
    let signalled = run_master(&heli_ssp(), &scenario, dir.path()).table;
    assert_eq!(signalled.names, tabled.names, "columns");
    for name in &tabled.names {
        let (a, b) = (signalled.col(name), tabled.col(name));
        if let Some(k) = (0..a.len()).find(|&k| a[k].to_bits() != b[k].to_bits()) {
            panic!(
                "{name} at row {k} (t = {:?}): with 3211 signals {:?}, with the table {:?}",
                tabled.times[k], a[k], b[k]
            );
        }
    }
}

/// rust-fmi's own simulator `fmi-sim` on the same table: the same calls as cosim, so the
/// same bits, and its rows on the same time grid.
#[test]
fn cosim_and_fmi_sim_fly_the_same_3211_table() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let table = input_table();
    let input = dir.path().join("input.csv");
    write_table(&table, &input);
    let cosim = run_master(&heli_ssp(), &table_scenario(), dir.path()).table;
    let sim = run_fmi_sim(&input, dir.path());
    assert_eq!(sim.rows.len(), STEPS + 1, "fmi-sim rows");
    assert!(
        bitwise_equal(&cosim.times, &sim.times),
        "fmi-sim's times are n h"
    );
    for name in OUTPUTS {
        let (ours, theirs) = (cosim_column(&cosim, name), sim.col(name));
        if let Some(k) = (0..ours.len()).find(|&k| ours[k].to_bits() != theirs[k].to_bits()) {
            panic!(
                "{name} at row {k} (t = {:?}): cosim {:?}, fmi-sim {:?}",
                cosim.times[k], ours[k], theirs[k]
            );
        }
    }
    let theta = cosim.col("theta");
    let span = theta.iter().cloned().fold(f64::MIN, f64::max)
        - theta.iter().cloned().fold(f64::MAX, f64::min);
    assert!(span > 0.01, "pitch moved only {span} rad");
}
