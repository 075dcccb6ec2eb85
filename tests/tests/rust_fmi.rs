//! heli.fmu imported by rust-fmi (the `fmi` crate) and by FMPy on the same input table: both
//! importers must see the same helicopter.

use std::path::Path;
use std::process::Command;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use testbed_tests::{fmu_path, value_references, venv_python, workspace_root};

const STEP: f64 = 0.02;
const INPUTS: [&str; 4] = ["delta_lon", "delta_lat", "delta_col", "delta_ped"];
const OUTPUTS: [&str; 8] = ["phi", "theta", "p", "q", "r", "az", "truth.u", "Omega"];

/// A 3211 multistep of amplitude `a` and unit time `t_unit` starting at `t0`.
fn multistep_3211(t: f64, t0: f64, t_unit: f64, a: f64) -> f64 {
    let s = (t - t0) / t_unit;
    match s {
        s if (0.0..3.0).contains(&s) => a,
        s if (3.0..5.0).contains(&s) => -a,
        s if (5.0..6.0).contains(&s) => a,
        s if (6.0..7.0).contains(&s) => -a,
        _ => 0.0,
    }
}

/// The input table: a 3211 on each control in turn, one row per communication point.
fn input_table(n: usize) -> Vec<[f64; 5]> {
    (0..=n)
        .map(|k| {
            let t = k as f64 * STEP;
            [
                t,
                multistep_3211(t, 0.5, 0.3, 0.01),
                multistep_3211(t, 3.0, 0.3, 0.01),
                multistep_3211(t, 5.5, 0.3, 0.02),
                multistep_3211(t, 8.0, 0.3, 0.05),
            ]
        })
        .collect()
}

fn run_rust_fmi(table: &[[f64; 5]], start: &[(&str, f64)]) -> Vec<Vec<f64>> {
    let import: Fmi2Import =
        fmi::import::from_path(fmu_path("heli")).expect("rust-fmi imports heli.fmu");
    let vr = value_references(&import);
    let mut inst = import
        .instantiate_cs("rust-fmi", false, false)
        .expect("instantiate");
    Common::setup_experiment(&mut inst, None, 0.0, None).expect("setup");
    for (name, value) in start {
        inst.set_real(&[vr[*name]], &[*value])
            .expect("set a start value");
    }
    Common::enter_initialization_mode(&mut inst).expect("enter initialization");
    Common::exit_initialization_mode(&mut inst).expect("exit initialization");
    let in_vrs: Vec<u32> = INPUTS.iter().map(|n| vr[*n]).collect();
    let out_vrs: Vec<u32> = OUTPUTS.iter().map(|n| vr[*n]).collect();
    let mut rows = Vec::new();
    let mut out = vec![0.0; OUTPUTS.len()];
    inst.set_real(&in_vrs, &table[0][1..]).expect("set inputs");
    inst.get_real(&out_vrs, &mut out).expect("get outputs");
    rows.push(out.clone());
    for (k, row) in table.iter().enumerate().take(table.len() - 1) {
        inst.set_real(&in_vrs, &row[1..]).expect("set inputs");
        CoSimulation::do_step(&inst, k as f64 * STEP, STEP, true).expect("do_step");
        inst.get_real(&out_vrs, &mut out).expect("get outputs");
        rows.push(out.clone());
    }
    rows
}

fn run_fmpy(table: &[[f64; 5]], start: &[(&str, f64)], dir: &Path) -> Vec<Vec<f64>> {
    let input = dir.join("input.csv");
    let mut text = format!("time,{}\n", INPUTS.join(","));
    for row in table {
        let cells: Vec<String> = row.iter().map(|v| format!("{v:?}")).collect();
        text += &cells.join(",");
        text.push('\n');
    }
    std::fs::write(&input, text).expect("write the input table");
    let output = dir.join("fmpy.csv");
    let mut cmd = Command::new(venv_python());
    cmd.arg(workspace_root().join("tests/python/tools/fmpy_reference_run.py"))
        .arg(fmu_path("heli"))
        .arg(&input)
        .arg(&output)
        .arg("--outputs")
        .arg(OUTPUTS.join(","));
    for (name, value) in start {
        cmd.arg("--set").arg(format!("{name}={value}"));
    }
    let status = cmd.output().expect("run FMPy");
    assert!(
        status.status.success(),
        "FMPy failed: {}",
        String::from_utf8_lossy(&status.stderr)
    );
    std::fs::read_to_string(&output)
        .expect("read FMPy's output")
        .lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .skip(1)
                .map(|v| v.parse().expect("number"))
                .collect()
        })
        .collect()
}

fn compare(start: &[(&str, f64)]) {
    let table = input_table(500);
    let dir = tempfile::tempdir().expect("temporary directory");
    let ours = run_rust_fmi(&table, start);
    let theirs = run_fmpy(&table, start, dir.path());
    assert_eq!(ours.len(), theirs.len(), "rows");
    let mut worst: f64 = 0.0;
    for (k, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        for (j, (x, y)) in a.iter().zip(b).enumerate() {
            // Same binary, same inputs, same calls. FMPy steps by (n+1) h - n h, which is h
            // only up to rounding (0.020000000000000018 for n = 25), so the two runs differ
            // by the effect of 1e-15 relative step-size changes: measured 3.4e-13 relative
            // at most over 10 s. 1e-12 leaves margin and still catches any real difference.
            let err = (x - y).abs() / (1.0 + y.abs());
            worst = worst.max(err);
            assert!(
                err < 1e-12,
                "row {k} {}: rust-fmi {x} vs FMPy {y}",
                OUTPUTS[j]
            );
        }
    }
    // The inputs really moved the helicopter (the comparison is not of two flat lines).
    let phi: Vec<f64> = ours.iter().map(|r| r[0]).collect();
    let span =
        phi.iter().cloned().fold(f64::MIN, f64::max) - phi.iter().cloned().fold(f64::MAX, f64::min);
    assert!(span > 0.01, "roll moved only {span} rad");
    eprintln!("largest relative difference rust-fmi vs FMPy: {worst:e}");
}

#[test]
fn rust_fmi_and_fmpy_see_the_same_helicopter_at_hover() {
    compare(&[]);
}

#[test]
fn rust_fmi_and_fmpy_agree_in_turbulence_with_sensor_noise() {
    compare(&[
        ("trim_speed", 10.0),
        ("turbulence_W20", 7.6),
        ("sensor_noise", 0.05),
    ]);
}
