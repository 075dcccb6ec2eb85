//! estimator.fmu through importers: cosim flies `target/ssp/heli_estimator.ssp` and the
//! estimator FMU gives, step for step and bit for bit, what the estimator library gives on
//! the same sample stream; rust-fmi drives it through a missing sample (NaN), settings out of
//! range and a contradictory setting.

use fmi::fmi2::Fmi2Error;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmu_estimator::signals::{CHANNELS, DERIVATIVES, INPUTS, N_CHANNELS, N_INPUTS};
use fmu_estimator::{Config, Estimator, Method, Mode};
use testbed_tests::cosim::Recorded;
use testbed_tests::cosim::run_master;
use testbed_tests::{fmu_path, value_references};

const STEP: f64 = 0.02;

fn heli_estimator_ssp() -> std::path::PathBuf {
    testbed_tests::cosim::ssp_path("heli_estimator.ssp")
}

/// The column cosim records for network input `i`.
fn input_column(i: usize) -> String {
    let name = INPUTS[i];
    if name.starts_with("delta_") {
        name.to_owned()
    } else {
        format!("heli.{name}")
    }
}

#[test]
fn cosim_with_estimator_fmu_equals_the_library_step_for_step() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let mut record: Vec<String> = (0..N_INPUTS).map(input_column).collect();
    record.extend(CHANNELS.iter().map(|c| format!("heli.{c}")));
    for d in DERIVATIVES {
        record.push(format!("estimator.{}", d.name));
        record.push(format!("estimator.{}.ci95", d.name));
    }
    let quoted: Vec<String> = record.iter().map(|s| format!("\"{s}\"")).collect();
    let scenario = format!(
        "[experiment]\nstop = 10.0\nstep = {STEP:?}\n[parameters]\n\"estimator.window\" = 50\n\
         [[signal]]\ntarget = \"delta_lat\"\nkind = \"3211\"\nstart = 0.5\nunit_time = 0.5\namplitude = 0.004\n\
         [[signal]]\ntarget = \"delta_col\"\nkind = \"doublet\"\nstart = 5.0\nduration = 1.0\namplitude = 0.01\n\
         [record]\nsignals = [{}]\n",
        quoted.join(", ")
    );
    let run = run_master(&heli_estimator_ssp(), &scenario, dir.path());
    let t = &run.table;
    let rows = t.rows.len();
    assert_eq!(rows, 501);
    let config = Config {
        window: 50,
        method: Method::ModifiedDelta,
        ..Config::for_mode(Mode::Adaptive)
    };
    let mut est = Estimator::new(config).expect("settings");
    let columns: Vec<Vec<f64>> = record.iter().map(|n| t.col(n)).collect();
    let mut estimated = 0;
    for k in 0..rows - 1 {
        // Row k: outputs at t_k; row k + 1: the inputs applied over the step from t_k.
        let x: [f64; N_INPUTS] = std::array::from_fn(|i| {
            let row = if INPUTS[i].starts_with("delta_") {
                k + 1
            } else {
                k
            };
            columns[i][row]
        });
        let y: [f64; N_CHANNELS] = std::array::from_fn(|c| columns[N_INPUTS + c][k]);
        est.step(&x, &y, STEP);
        for (j, o) in est.outputs().iter().enumerate() {
            let fmu = columns[N_INPUTS + N_CHANNELS + 2 * j][k + 1];
            let ci = columns[N_INPUTS + N_CHANNELS + 2 * j + 1][k + 1];
            assert_eq!(
                (fmu.to_bits(), ci.to_bits()),
                (o.value.to_bits(), o.ci95.to_bits()),
                "{} after step {k}: FMU {fmu} ± {ci}, library {} ± {}",
                DERIVATIVES[j].name,
                o.value,
                o.ci95
            );
            estimated += usize::from(o.estimated);
        }
    }
    assert!(
        estimated > 1000,
        "the flight estimated something ({estimated})"
    );
}

fn instance(import: &Fmi2Import) -> fmi::fmi2::instance::InstanceCS {
    import
        .instantiate_cs("estimator", false, true)
        .expect("instantiate")
}

#[test]
fn rust_fmi_sees_a_missing_sample_held_and_settings_refused() {
    let import: Fmi2Import = fmi::import::from_path(fmu_path("estimator")).expect("import");
    let vr = value_references(&import);
    // A window of 10 samples of a moving lateral cyclic for 1.6 s (the window fills in
    // 0.2 s and `.ok` needs 0.5 s of qualifying estimates); then a NaN sample. The flapping
    // rate is made from the deflection the rotor gets (the estimator's nominal servo on the
    // command): made from the command, which leads it by about 50 ms, the data contradict
    // any B_lat and the estimate is rightly never `.ok`.
    let mut servo = fmu_estimator::actuators::ServoFilters::default();
    let mut inst = instance(&import);
    inst.set_integer(&[vr["window"], vr["mode"]], &[10, 4])
        .expect("settings");
    Common::setup_experiment(&mut inst, None, 0.0, None).expect("setup");
    Common::enter_initialization_mode(&mut inst).expect("enter");
    Common::exit_initialization_mode(&mut inst).expect("exit");
    let inputs: Vec<u32> = INPUTS
        .iter()
        .chain(CHANNELS.iter())
        .map(|n| vr[*n])
        .collect();
    let outs: Vec<u32> = DERIVATIVES.iter().map(|d| vr[d.name]).collect();
    let oks: Vec<u32> = DERIVATIVES
        .iter()
        .map(|d| vr[&format!("{}.ok", d.name)])
        .collect();
    for k in 0..80 {
        let s = (k as f64 * 0.7).sin();
        let mut values = vec![0.0; inputs.len()];
        values[9] = 0.01 * s; // b1
        values[11] = 0.004 * (k as f64 * 0.3).cos(); // delta_lat
        let mut deflected = values.clone();
        servo.apply(&mut deflected, STEP);
        values[N_INPUTS + 7] = -8.0 * values[9] + 35.0 * deflected[11]; // b1_dot
        inst.set_real(&inputs, &values).expect("inputs");
        CoSimulation::do_step(&inst, k as f64 * STEP, STEP, true).expect("step");
    }
    let mut before = vec![0.0; outs.len()];
    inst.get_real(&outs, &mut before).expect("outputs");
    let mut ok = vec![0i32; oks.len()];
    inst.get_boolean(&oks, &mut ok).expect(".ok");
    let b_lat = DERIVATIVES
        .iter()
        .position(|d| d.name == "B_lat")
        .expect("B_lat");
    assert!(ok[b_lat] != 0, "B_lat estimated from the window");
    let mut nan = vec![0.0; inputs.len()];
    nan[0] = f64::NAN;
    inst.set_real(&inputs, &nan)
        .expect("a NaN input is a value the estimator takes");
    CoSimulation::do_step(&inst, 80.0 * STEP, STEP, true).expect("the step goes on");
    let mut after = vec![0.0; outs.len()];
    inst.get_real(&outs, &mut after).expect("outputs");
    inst.get_boolean(&oks, &mut ok).expect(".ok");
    assert_eq!(before, after, "estimates held");
    assert!(
        ok.iter().all(|&o| o == 0),
        "every .ok false after a refused sample"
    );
    // Out of range: refused when set.
    let mut bad = instance(&import);
    assert!(matches!(
        bad.set_integer(&[vr["window"]], &[5]),
        Err(Fmi2Error::Error)
    ));
    // Contradictory (settings of the modes past appendix C in the thesis mode): refused when
    // initialization ends, with the reason logged.
    for setting in ["gyro_model", "noise_correction"] {
        let mut bad = instance(&import);
        bad.set_integer(&[vr["mode"]], &[0]).expect("mode");
        bad.set_boolean(&[vr[setting]], &[1]).expect(setting);
        Common::setup_experiment(&mut bad, None, 0.0, None).expect("setup");
        Common::enter_initialization_mode(&mut bad).expect("enter");
        assert!(
            Common::exit_initialization_mode(&mut bad).is_err(),
            "{setting} in the thesis mode"
        );
    }
}
