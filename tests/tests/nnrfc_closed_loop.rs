//! The closed loop of plant, estimator and NN-RFC through cosim on `closed_loop.ssp`: the
//! four fault scenarios (lateral and longitudinal cyclic effectiveness lost at t = 20 s, hub
//! stiffness, hover to 10 m/s), the
//! specifications with the derivatives the estimator found in flight, the broken-loop
//! frequency sweep against the linearization, and determinism.

use evaluation::closed_loop_cases::{
    VARIANTS, Variant, attitude_case, fault_cases, fault_error, metrics, scenario,
};
use evaluation::loop_metrics::Axis;
use evaluation::loop_sweep as sweep;
use master::engine::Ending;
use testbed_tests::cosim::Recorded;
use testbed_tests::cosim::{run_master, run_python_tool};
use testbed_tests::fmu_path;

fn closed_loop_ssp() -> std::path::PathBuf {
    testbed_tests::cosim::ssp_path("closed_loop.ssp")
}

fn variant(name: &str) -> Variant {
    *VARIANTS.iter().find(|v| v.name == name).expect("a variant")
}

#[test]
fn after_each_fault_the_nn_rfc_halves_the_error_of_plain_inversion() {
    let dir = tempfile::tempdir().expect("temporary directory");
    // The goal, at most half (measured 0.22, 0.37, 0.50 and 0.34). The hub-stiffness
    // case is at the edge: plain DI does not notice that fault (0.194 deg before, 0.195
    // after), so its ratio is the two controllers' nominal tracking; the runs are bit for bit
    // repeatable, so the edge is the same in every run.
    for case in &fault_cases() {
        let fly = |v: &str| {
            let run = run_master(&closed_loop_ssp(), &scenario(case, &variant(v)), dir.path());
            metrics(case, &run.table, run.outcome.ending == Ending::Completed).expect("metrics")
        };
        let (di, nn) = (fly("DI a priori"), fly("NN-RFC"));
        assert!(di.safe && nn.safe, "{}: {di:?}\n{nn:?}", case.name);
        let ratio = fault_error(case, &nn) / fault_error(case, &di);
        assert!(
            ratio <= 0.5,
            "{}: NN-RFC {nn:?}\nDI {di:?}\nratio {ratio}",
            case.name
        );
        // Before the fault the network has improved on plain inversion, never worsened it.
        for axis in 0..2 {
            assert!(nn.rms_before_deg[axis] <= di.rms_before_deg[axis] + 0.02);
        }
    }
}

#[test]
fn specifications_hold_with_the_derivatives_estimated_in_flight_and_the_sweep_agrees() {
    let dir = tempfile::tempdir().expect("temporary directory");
    let mut estimates = serde_json::Map::new();
    for speed in [0.0, 10.0, 20.0] {
        let case = attitude_case(speed, 5.0, false);
        let run = run_master(
            &closed_loop_ssp(),
            &scenario(&case, &variant("NN-RFC")),
            dir.path(),
        );
        assert_eq!(run.outcome.ending, Ending::Completed);
        let last = run.table.rows.len() - 1;
        let mut model = serde_json::Map::new();
        for name in fmu_nnrfc::derivatives::NAMES {
            let v = run.table.col(&format!("nnrfc.model.{name}"))[last];
            model.insert(name.to_string(), v.into());
        }
        estimates.insert(format!("{speed}"), model.into());
    }
    let path = dir.path().join("estimates.json");
    std::fs::write(&path, serde_json::Value::from(estimates).to_string()).expect("write");
    let out = dir.path().join("specs.json");
    run_python_tool(
        &evaluation::paths::python_tool("loop_specs.py"),
        &[
            fmu_path("heli").as_os_str(),
            fmu_path("nnrfc").as_os_str(),
            "--estimates".as_ref(),
            path.as_os_str(),
            "--json".as_ref(),
            out.as_os_str(),
        ],
    );
    let results: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).expect("read")).expect("json");
    let rows = results.as_array().expect("rows");
    // 3 speeds × (a priori, estimated) × (no delay, 30 ms).
    assert_eq!(rows.len(), 12);
    assert!(rows.iter().any(|r| r["derivatives"] == "estimated"));
    // The broken-loop sweep through cosim at hover against the linearization with the
    // 30 ms sample delay. Tolerances: crossover 10% (log-log interpolation between points
    // a factor √2 apart), phase margin 3°, gain margin 1 dB (the 50 Hz hold is modelled as a
    // 30 ms Padé delay; measured 0.2° and 0.2 dB at hover).
    let linear = rows
        .iter()
        .find(|r| r["speed"] == 0.0 && r["derivatives"] == "a priori" && r["delay_s"] != 0.0)
        .expect("hover, a priori, with delay");
    let frequencies = [
        1.0, 1.4, 2.0, 2.8, 4.0, 5.6, 8.0, 12.5, 16.0, 20.0, 25.0, 28.0, 32.0, 40.0,
    ];
    for axis in [Axis::Roll, Axis::Pitch] {
        let points: Vec<_> = frequencies
            .iter()
            .map(|&w| {
                let run = run_master(
                    &closed_loop_ssp(),
                    &sweep::scenario(0.0, axis, w),
                    dir.path(),
                );
                (
                    w,
                    sweep::loop_transfer(&run.table, axis, w).expect("recorded"),
                )
            })
            .collect();
        let m = sweep::margins(&points);
        let l = &linear[axis.name()];
        let (wc, pm, gm) = (
            m.crossover.expect("a crossover"),
            m.phase_margin.expect("a phase margin"),
            m.gain_margin_db.expect("a gain margin"),
        );
        let f = |k: &str| l[k].as_f64().expect("a number");
        assert!(
            (wc / f("crossover_rad_s") - 1.0).abs() < 0.1,
            "{axis:?} crossover {wc} vs {l}"
        );
        assert!(
            (pm - f("phase_margin_deg")).abs() < 3.0,
            "{axis:?} PM {pm} vs {l}"
        );
        assert!(
            (gm - f("gain_margin_db")).abs() < 1.0,
            "{axis:?} GM {gm} vs {l}"
        );
    }
}

#[test]
fn the_closed_loop_repeats_bit_for_bit() {
    let case = &fault_cases()[0];
    let dir = tempfile::tempdir().expect("temporary directory");
    let text = scenario(case, &variant("NN-RFC"));
    let a = run_master(&closed_loop_ssp(), &text, dir.path());
    let b = run_master(&closed_loop_ssp(), &text, dir.path());
    assert_eq!(a.table, b.table);
}
