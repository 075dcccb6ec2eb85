//! The closed loop of plant, estimator and NN-RFC through cosim on `closed_loop.ssp`: the
//! fault scenario CI runs (lateral cyclic effectiveness halved at t = 20 s), the
//! specifications with the derivatives the estimator found in flight, and determinism.

use master::engine::Ending;
use testbed_tests::closed_loop_cases::{
    VARIANTS, Variant, attitude_case, fault_cases, fault_error, metrics, scenario,
};
use testbed_tests::cosim::{run_master, run_python_tool};
use testbed_tests::{fmu_path, workspace_root};

fn closed_loop_ssp() -> std::path::PathBuf {
    let p = workspace_root().join("target/ssp/closed_loop.ssp");
    assert!(
        p.exists(),
        "{} is missing: run `cargo xtask package`",
        p.display()
    );
    p
}

fn variant(name: &str) -> Variant {
    *VARIANTS.iter().find(|v| v.name == name).expect("a variant")
}

#[test]
fn after_a_lateral_cyclic_fault_the_nn_rfc_halves_the_error_of_plain_inversion() {
    let case = &fault_cases()[0];
    let dir = tempfile::tempdir().expect("temporary directory");
    let fly = |v: &str| {
        let run = run_master(&closed_loop_ssp(), &scenario(case, &variant(v)), dir.path());
        metrics(case, &run.table, run.outcome.ending == Ending::Completed)
    };
    let (di, nn) = (fly("DI a priori"), fly("NN-RFC"));
    assert!(di.safe && nn.safe, "{di:?}\n{nn:?}");
    let ratio = fault_error(case, &nn) / fault_error(case, &di);
    // The goal: at most half. Measured 0.32 (0.263 against 0.824 deg RMS, roll).
    assert!(ratio <= 0.5, "NN-RFC {nn:?}\nDI {di:?}\nratio {ratio}");
    // Before the fault both fly the same model within the excitation's own floor.
    assert!((nn.rms_before_deg[0] - di.rms_before_deg[0]).abs() < 0.1);
}

#[test]
fn specifications_hold_with_the_derivatives_estimated_in_flight() {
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
            let v = run.table.column(&format!("nnrfc.model.{name}"))[last];
            model.insert(name.to_string(), v.into());
        }
        estimates.insert(format!("{speed}"), model.into());
    }
    let path = dir.path().join("estimates.json");
    std::fs::write(&path, serde_json::Value::from(estimates).to_string()).expect("write");
    let out = dir.path().join("specs.json");
    run_python_tool(
        "loop_specs.py",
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
