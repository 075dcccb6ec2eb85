//! pd_attitude.fmu, an FMI 2.0 Co-Simulation FMU written by hand in C and built here with the
//! system C compiler: what it declares, what it exports, FMPy's validation and simulation,
//! rust-fmi's import (control law, direct feedthrough, declared dependencies, refused calls),
//! and a C host for what neither importer reaches.

use std::collections::BTreeSet;
use std::path::Path;
use std::process::Command;

use c_fmus::pd_attitude::{MODEL_IDENTIFIER, model_description};
use c_fmus::{compile_c, fmi2_headers, source_dir, write_fmu};
use fmi::fmi2::Fmi2Error;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use testbed_tests::model_description::{self, ModelDescription, Unknown};
use testbed_tests::{venv_python, workspace_root};

const STEP: f64 = 0.02;

/// Every variable with its value reference, in the order of `ModelVariables`.
const VARIABLES: [(&str, u32); 13] = [
    ("phi", 0),
    ("theta", 1),
    ("p", 2),
    ("q", 3),
    ("phi_ref", 4),
    ("theta_ref", 5),
    ("delta_lat", 6),
    ("delta_lon", 7),
    ("kp_lat", 8),
    ("kd_lat", 9),
    ("kp_lon", 10),
    ("kd_lon", 11),
    ("limit", 12),
];
const INPUTS: [u32; 6] = [0, 1, 2, 3, 4, 5];
const OUTPUTS: [u32; 2] = [6, 7];
const INPUT_NAMES: [&str; 6] = ["phi", "theta", "p", "q", "phi_ref", "theta_ref"];

/// The parameters kp_lat, kd_lat, kp_lon, kd_lon, limit.
type Gains = [f64; 5];
const DEFAULT_GAINS: Gains = [0.02, 0.008, 0.02, 0.008, 0.05];

fn clamp(u: f64, limit: f64) -> f64 {
    if u > limit {
        limit
    } else if u < -limit {
        -limit
    } else {
        u
    }
}

/// The control law on the inputs phi, theta, p, q, phi_ref, theta_ref, in the C code's order
/// of operations (so the results agree to the bit).
fn law(g: &Gains, x: &[f64]) -> [f64; 2] {
    [
        clamp(g[0] * (x[4] - x[0]) - g[1] * x[2], g[4]),
        clamp(g[2] * (x[5] - x[1]) - g[3] * x[3], g[4]),
    ]
}

/// Smooth inputs; p reaches 8 rad/s, enough to saturate the default lateral command.
fn inputs_at(t: f64) -> [f64; 6] {
    [
        0.3 * (1.3 * t).sin(),
        0.2 * (0.7 * t).cos(),
        8.0 * (3.0 * t).sin(),
        3.0 * (2.0 * t).sin(),
        0.2 * (0.5 * t).sin(),
        0.1,
    ]
}

fn import_fmu(dir: &Path) -> Fmi2Import {
    fmi::import::from_path(c_fmus::pd_attitude::build(dir))
        .expect("rust-fmi imports pd_attitude.fmu")
}

fn instantiate(import: &Fmi2Import) -> InstanceCS {
    import
        .instantiate_cs("pd", false, false)
        .expect("instantiate pd_attitude")
}

fn outputs(inst: &mut InstanceCS) -> [f64; 2] {
    let mut y = [0.0; 2];
    inst.get_real(&OUTPUTS, &mut y).expect("get the outputs");
    y
}

fn is_error<T: std::fmt::Debug>(r: Result<T, Fmi2Error>) -> bool {
    matches!(r, Err(Fmi2Error::Error))
}

#[test]
fn the_model_description_declares_the_documented_interface() {
    let facts = model_description::parse(&model_description());
    assert_eq!(facts.fmi_version, "2.0");
    assert_eq!(facts.model_identifiers(), [MODEL_IDENTIFIER]);
    let declared: Vec<(&str, u32)> = facts
        .variables
        .iter()
        .map(|v| (v.name.as_str(), v.vr))
        .collect();
    assert_eq!(declared, VARIABLES);
    for v in &facts.variables {
        if let Some(unit) = &v.unit {
            assert!(facts.units.contains(unit), "unit {unit} of {}", v.name);
        }
    }
    let index = |name: &str| facts.variable(name).expect(name).index;
    let deps = |names: &[&str]| Some(names.iter().map(|n| index(n)).collect::<Vec<_>>());
    let lat = ["phi", "p", "phi_ref"];
    let lon = ["theta", "q", "theta_ref"];
    let outputs: Vec<_> = facts
        .outputs
        .iter()
        .map(|u| (u.index, u.dependencies.clone()))
        .collect();
    assert_eq!(
        outputs,
        [
            (index("delta_lat"), deps(&lat)),
            (index("delta_lon"), deps(&lon))
        ]
    );
    let initial: Vec<_> = facts
        .initial_unknowns
        .iter()
        .map(|u| (u.index, u.dependencies.clone()))
        .collect();
    assert_eq!(
        initial,
        [
            (
                index("delta_lat"),
                deps(&[&lat[..], &["kp_lat", "kd_lat", "limit"]].concat())
            ),
            (
                index("delta_lon"),
                deps(&[&lon[..], &["kp_lon", "kd_lon", "limit"]].concat())
            ),
        ]
    );
    let starts: Vec<f64> = ["kp_lat", "kd_lat", "kp_lon", "kd_lon", "limit"]
        .iter()
        .map(|n| {
            let v = facts.variable(n).expect(n);
            assert_eq!(
                (v.causality.as_str(), v.variability.as_str()),
                ("parameter", "fixed")
            );
            v.start
                .as_deref()
                .expect("a start value")
                .parse()
                .expect("a number")
        })
        .collect();
    assert_eq!(starts, DEFAULT_GAINS);
}

#[test]
fn the_fmu_holds_the_binary_and_it_exports_exactly_the_44_fmi2_functions() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let fmu = c_fmus::pd_attitude::build(dir.path());
    let mut archive =
        zip::ZipArchive::new(std::fs::File::open(&fmu).expect("open the FMU")).expect("a zip");
    let names: Vec<String> = archive
        .file_names()
        .map(|n| n.map(|n| n.into_owned()))
        .collect::<Result<_, _>>()
        .expect("entry names");
    assert_eq!(
        names,
        [
            "modelDescription.xml",
            "binaries/linux64/pd_attitude.so",
            "resources/"
        ]
    );
    archive.extract(dir.path().join("x")).expect("extract");
    let nm = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(dir.path().join("x/binaries/linux64/pd_attitude.so"))
        .output()
        .expect("run nm");
    assert!(nm.status.success(), "nm failed");
    let exported: BTreeSet<String> = String::from_utf8_lossy(&nm.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(str::to_owned))
        .collect();
    // The standard's list: the `#define fmi2X fmi2FullName(fmi2X)` lines of fmi2Functions.h.
    let header = std::fs::read_to_string(fmi2_headers().join("fmi2Functions.h")).expect("header");
    let standard: BTreeSet<String> = header
        .lines()
        .filter_map(|l| {
            let mut w = l.split_whitespace();
            match (w.next(), w.next(), w.next()) {
                (Some("#define"), Some(name), Some(full)) if full.starts_with("fmi2FullName(") => {
                    Some(name.to_owned())
                }
                _ => None,
            }
        })
        .collect();
    assert_eq!(standard.len(), 44, "functions named by fmi2Functions.h");
    assert_eq!(exported, standard, "the dynamic symbols of pd_attitude.so");
}

#[test]
fn fmpy_validates_the_fmu_without_problems() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let fmu = c_fmus::pd_attitude::build(dir.path());
    let out = Command::new(venv_python())
        .args([
            "-c",
            "import json, sys\n\
             from fmpy.validation import validate_fmu\n\
             print(json.dumps(validate_fmu(sys.argv[1])))",
        ])
        .arg(&fmu)
        .output()
        .expect("run FMPy");
    assert!(
        out.status.success(),
        "FMPy failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let problems: Vec<String> =
        serde_json::from_slice(&out.stdout).expect("a JSON list of problems");
    assert!(problems.is_empty(), "FMPy's problems: {problems:#?}");
}

/// Simulates the FMU in FMPy on `inputs_at` for 5 s with `start` values and returns the rows
/// time, the six inputs as FMPy set them, delta_lat, delta_lon.
fn run_fmpy(dir: &Path, start: &[(&str, f64)]) -> Vec<Vec<f64>> {
    let fmu = c_fmus::pd_attitude::build(dir);
    let input = dir.join("input.csv");
    let mut text = format!("time,{}\n", INPUT_NAMES.join(","));
    for k in 0..=250 {
        let t = k as f64 * STEP;
        let row: Vec<String> = inputs_at(t).iter().map(|v| format!("{v:?}")).collect();
        text += &format!("{t:?},{}\n", row.join(","));
    }
    std::fs::write(&input, text).expect("write the input table");
    let output = dir.join("fmpy.csv");
    let mut cmd = Command::new(venv_python());
    cmd.arg(workspace_root().join("tests/python/tools/fmpy_reference_run.py"))
        .arg(&fmu)
        .arg(&input)
        .arg(&output)
        .arg("--outputs")
        .arg(format!("{},delta_lat,delta_lon", INPUT_NAMES.join(",")))
        .arg("--step")
        .arg(format!("{STEP:?}"));
    for (name, value) in start {
        cmd.arg("--set").arg(format!("{name}={value:?}"));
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
        .map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect())
        .collect()
}

fn check_fmpy_run(start: &[(&str, f64)], gains: Gains) {
    let dir = tempfile::tempdir().expect("temporary directory");
    let rows = run_fmpy(dir.path(), start);
    assert_eq!(rows.len(), 251, "rows from 0 to 5 s");
    let mut saturated = [0; 2];
    for (k, row) in rows.iter().enumerate() {
        assert!(
            (row[0] - k as f64 * STEP).abs() < 1e-9,
            "row {k} at t = {}",
            row[0]
        );
        // FMPy sets the inputs at t_k, steps to t_k+1 and records there: row k holds the
        // inputs of t_(k-1) (of t_0 for row 0).
        let held = inputs_at(k.saturating_sub(1) as f64 * STEP);
        for (j, (got, want)) in row[1..7].iter().zip(&held).enumerate() {
            assert!(
                (got - want).abs() < 1e-12,
                "row {k} {}: FMPy set {got}, the table has {want}",
                INPUT_NAMES[j]
            );
        }
        // The outputs are the control law of the recorded inputs, to the bit.
        let want = law(&gains, &row[1..7]);
        assert_eq!(
            [row[7], row[8]],
            want,
            "row {k}: outputs of inputs {:?}",
            &row[1..7]
        );
        for j in 0..2 {
            saturated[j] += usize::from(want[j].abs() == gains[4]);
        }
    }
    eprintln!("saturated rows (lat, lon): {saturated:?} of {}", rows.len());
    assert!(
        saturated.iter().any(|&n| n > 0) && saturated.iter().all(|&n| n < rows.len()),
        "the run covers the linear range and the saturation: {saturated:?}"
    );
}

#[test]
fn fmpy_simulation_follows_the_control_law_with_the_default_gains() {
    check_fmpy_run(&[], DEFAULT_GAINS);
}

#[test]
fn fmpy_simulation_follows_the_control_law_with_gains_set_as_start_values() {
    let gains = [0.05, 0.002, 0.4, 0.05, 0.03];
    let names = ["kp_lat", "kd_lat", "kp_lon", "kd_lon", "limit"];
    let start: Vec<(&str, f64)> = names.into_iter().zip(gains).collect();
    check_fmpy_run(&start, gains);
}

#[test]
fn rust_fmi_steps_the_fmu_and_outputs_follow_new_inputs_at_once() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let import = import_fmu(dir.path());
    let mut inst = instantiate(&import);
    Common::setup_experiment(&mut inst, None, 0.0, Some(1.0)).expect("setup");
    Common::enter_initialization_mode(&mut inst).expect("enter initialization");
    let x0 = inputs_at(0.3);
    inst.set_real(&INPUTS, &x0).expect("set inputs");
    assert_eq!(
        outputs(&mut inst),
        law(&DEFAULT_GAINS, &x0),
        "initial outputs"
    );
    Common::exit_initialization_mode(&mut inst).expect("exit initialization");
    let mut saturated = 0;
    for k in 0..50 {
        let t = k as f64 * STEP;
        let x = inputs_at(t);
        inst.set_real(&INPUTS, &x).expect("set inputs");
        // Direct feedthrough: the outputs follow the inputs before any step.
        let y = outputs(&mut inst);
        assert_eq!(y, law(&DEFAULT_GAINS, &x), "t = {t}: outputs of {x:?}");
        saturated += usize::from(y[0].abs() == DEFAULT_GAINS[4]);
        inst.do_step(t, STEP, true).expect("do_step");
        assert_eq!(
            outputs(&mut inst),
            y,
            "a step without new inputs changes nothing"
        );
        assert_eq!(inst.last_successful_time().expect("status"), t + STEP);
        assert!(!inst.terminated().expect("status"));
    }
    assert!(
        saturated > 0 && saturated < 50,
        "saturated {saturated} of 50"
    );
    Common::terminate(&mut inst).expect("terminate");
    assert_eq!(
        outputs(&mut inst),
        law(&DEFAULT_GAINS, &inputs_at(49.0 * STEP))
    );
}

/// The 1-based variable indices of the knowns `vrs` that change each output when moved in
/// turn (from the present operating point).
fn observed_dependencies(
    inst: &mut InstanceCS,
    facts: &ModelDescription,
    vrs: &[u32],
) -> [BTreeSet<usize>; 2] {
    let mut deps = [BTreeSet::new(), BTreeSet::new()];
    let base = outputs(inst);
    for &vr in vrs {
        let index = facts
            .variables
            .iter()
            .find(|v| v.vr == vr)
            .expect("a declared value reference")
            .index;
        let mut old = [0.0];
        inst.get_real(&[vr], &mut old).expect("get");
        inst.set_real(&[vr], &[old[0] + 0.5]).expect("move");
        let moved = outputs(inst);
        inst.set_real(&[vr], &old).expect("restore");
        for j in 0..2 {
            if moved[j] != base[j] {
                deps[j].insert(index);
            }
        }
    }
    deps
}

#[test]
fn rust_fmi_observes_the_dependencies_the_model_structure_declares() {
    let facts = model_description::parse(&model_description());
    let declared = |list: &[Unknown]| {
        [0, 1].map(|j| {
            let deps = list[j].dependencies.clone().expect("explicit dependencies");
            deps.into_iter().collect::<BTreeSet<_>>()
        })
    };
    let dir = tempfile::tempdir().expect("temporary directory");
    let import = import_fmu(dir.path());
    let mut inst = instantiate(&import);
    Common::setup_experiment(&mut inst, None, 0.0, None).expect("setup");
    Common::enter_initialization_mode(&mut inst).expect("enter initialization");
    inst.set_real(&INPUTS, &[0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
        .expect("set inputs");
    // Two operating points: a wide limit shows the gains and inputs in the linear range, a
    // tight one shows the limit in saturation.
    let knowns: Vec<u32> = INPUTS.iter().copied().chain(8..=12).collect();
    inst.set_real(&[12], &[100.0]).expect("wide limit");
    let [mut lat, mut lon] = observed_dependencies(&mut inst, &facts, &knowns);
    inst.set_real(&[12], &[0.001]).expect("tight limit");
    let [lat_sat, lon_sat] = observed_dependencies(&mut inst, &facts, &knowns);
    lat.extend(lat_sat);
    lon.extend(lon_sat);
    assert_eq!(
        [lat, lon],
        declared(&facts.initial_unknowns),
        "InitialUnknowns"
    );
    inst.set_real(&[12], &[100.0]).expect("wide limit");
    Common::exit_initialization_mode(&mut inst).expect("exit initialization");
    assert_eq!(
        observed_dependencies(&mut inst, &facts, &INPUTS),
        declared(&facts.outputs),
        "Outputs"
    );
}

#[test]
fn rust_fmi_gets_errors_for_calls_out_of_order_and_unsupported_functions() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let import = import_fmu(dir.path());
    let mut inst = instantiate(&import);
    let mut y = [0.0; 2];
    // Instantiated: no step, no outputs, no initialization before fmi2SetupExperiment.
    assert!(is_error(inst.do_step(0.0, STEP, true)), "do_step");
    assert!(is_error(inst.get_real(&OUTPUTS, &mut y)), "get_real");
    assert!(
        is_error(Common::exit_initialization_mode(&mut inst)),
        "exit"
    );
    assert!(is_error(Common::terminate(&mut inst)), "terminate");
    assert!(
        is_error(Common::enter_initialization_mode(&mut inst)),
        "enter"
    );
    // The standard asks for fmi2Reset (or fmi2FreeInstance) after fmi2Error.
    Common::reset(&mut inst).expect("reset");
    inst.set_real(&[8], &[1.0]).expect("kp_lat in Instantiated");
    Common::setup_experiment(&mut inst, None, 0.0, Some(1.0)).expect("setup");
    Common::enter_initialization_mode(&mut inst).expect("enter initialization");
    assert!(
        is_error(Common::setup_experiment(&mut inst, None, 0.0, None)),
        "setup twice"
    );
    assert!(
        is_error(inst.do_step(0.0, STEP, true)),
        "do_step in initialization"
    );
    inst.set_real(&[0], &[-0.01]).expect("phi");
    assert_eq!(outputs(&mut inst)[0], 0.01, "kp_lat = 1 is in effect");
    Common::exit_initialization_mode(&mut inst).expect("exit initialization");
    assert!(
        is_error(Common::enter_initialization_mode(&mut inst)),
        "enter again"
    );
    assert!(
        is_error(inst.set_real(&[8], &[0.5])),
        "a fixed parameter after initialization"
    );
    assert!(is_error(inst.set_real(&[6], &[0.5])), "an output");
    assert!(
        is_error(inst.set_real(&[13], &[0.5])),
        "an unknown value reference"
    );
    assert!(
        is_error(inst.get_real(&[99], &mut y[..1])),
        "an unknown value reference"
    );
    assert!(
        is_error(inst.set_integer(&[0], &[1])),
        "no Integer variables"
    );
    assert!(is_error(inst.do_step(0.0, 0.0, true)), "a zero step");
    assert!(
        is_error(inst.do_step(0.0, 2.0, true)),
        "a step past the stop time"
    );
    assert!(is_error(inst.cancel_step()), "fmi2CancelStep");
    assert!(inst.get_fmu_state().is_err(), "fmi2GetFMUstate");
    let mut dv = [0.0];
    assert!(
        is_error(inst.get_directional_derivative(&[6], &[0], &[1.0], &mut dv)),
        "fmi2GetDirectionalDerivative"
    );
    assert!(is_error(inst.do_step_status()), "fmi2GetStatus");
    assert!(inst.pending_status().is_err(), "fmi2GetStringStatus");
    // None of the refused calls changed the instance.
    inst.do_step(0.0, 0.5, true).expect("do_step");
    assert_eq!(inst.last_successful_time().expect("status"), 0.5);
    assert_eq!(outputs(&mut inst)[0], 0.01);
    Common::terminate(&mut inst).expect("terminate");
    assert!(
        is_error(inst.do_step(0.5, STEP, true)),
        "do_step after terminate"
    );
    assert!(is_error(Common::terminate(&mut inst)), "terminate twice");
    assert_eq!(
        outputs(&mut inst)[0],
        0.01,
        "outputs readable after terminate"
    );
    // Reset restores the start values: kp_lat is 0.02 again.
    Common::reset(&mut inst).expect("reset");
    Common::setup_experiment(&mut inst, None, 0.0, None).expect("setup");
    Common::enter_initialization_mode(&mut inst).expect("enter initialization");
    Common::exit_initialization_mode(&mut inst).expect("exit initialization");
    inst.set_real(&[0], &[-0.01]).expect("phi");
    assert_eq!(outputs(&mut inst)[0], 0.02 * 0.01);
}

#[test]
fn rust_fmi_cannot_instantiate_the_binary_under_another_guid() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let md = model_description();
    let guid = model_description::parse(&md).guid;
    let wrong = md.replace(&guid, "{00000000-0000-0000-0000-000000000000}");
    assert_ne!(wrong, md);
    let library = dir.path().join("pd_attitude.so");
    c_fmus::pd_attitude::compile(&library);
    let fmu = dir.path().join("wrong_guid.fmu");
    write_fmu(
        &fmu,
        wrong.as_bytes(),
        MODEL_IDENTIFIER,
        &std::fs::read(&library).expect("read the binary"),
    )
    .expect("write the FMU");
    let import: Fmi2Import = fmi::import::from_path(&fmu).expect("rust-fmi imports the FMU");
    assert!(
        import.instantiate_cs("pd", false, false).is_err(),
        "fmi2Instantiate returned an instance for a foreign GUID"
    );
}

#[test]
fn a_c_host_checks_refusals_logging_and_every_unsupported_function() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let library = dir.path().join("pd_attitude.so");
    c_fmus::pd_attitude::compile(&library);
    let exe = dir.path().join("host_check");
    let rpath = format!("-Wl,-rpath,{}", dir.path().display());
    compile_c(
        &[&source_dir().join("host_check.c"), &library],
        &[&fmi2_headers()],
        &exe,
        &[&rpath],
    );
    let guid = model_description::parse(&model_description()).guid;
    let out = Command::new(&exe)
        .arg(&guid)
        .output()
        .expect("run host_check");
    let report = String::from_utf8_lossy(&out.stdout);
    eprintln!("{report}");
    assert!(out.status.success(), "host_check failed:\n{report}");
    assert!(report.ends_with("0 failed\n"), "{report}");
}
