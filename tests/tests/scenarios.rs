//! The scenarios the README runs, each against its system: they resolve (every target,
//! parameter, recorded signal and plot exists) and fly to the end. The main job's scenario
//! also has to leave the estimator with its lateral flapping derivatives near the plant's.

use master::engine::Ending;
use testbed_tests::cosim::Recorded;
use testbed_tests::cosim::run_master;
use testbed_tests::workspace_root;

fn scenario(name: &str) -> String {
    let path = workspace_root().join("scenarios").join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn ssp(name: &str) -> std::path::PathBuf {
    testbed_tests::cosim::ssp_path(name)
}

#[test]
fn hover_identification_flies_the_plant_alone() {
    let dir = workspace_root().join("scenarios");
    let run = run_master(
        &ssp("heli.ssp"),
        &scenario("hover_identification.toml"),
        &dir,
    );
    assert_eq!(run.outcome.ending, Ending::Completed);
    assert_eq!(run.table.rows.len(), 2001);
}

#[test]
fn hover_estimation_flies_the_plant_with_the_estimator_and_finds_b_lat() {
    let dir = workspace_root().join("scenarios");
    let run = run_master(
        &ssp("heli_estimator.ssp"),
        &scenario("hover_estimation.toml"),
        &dir,
    );
    assert_eq!(run.outcome.ending, Ending::Completed);
    let t = &run.table;
    let (estimate, reference) = (t.col("B_lat"), t.col("heli.ref.B_lat"));
    let last = estimate.len() - 1;
    // Noisy case: the goal is 40%; after the lateral 3211 (30 s to 33.5 s) the estimate is
    // much closer than that.
    assert!(
        ((estimate[last] - reference[last]) / reference[last]).abs() < 0.2,
        "B_lat {} for {}",
        estimate[last],
        reference[last]
    );
}

#[test]
fn hover_fault_flies_the_closed_loop_and_reconfigures() {
    let dir = workspace_root().join("scenarios");
    let run = run_master(&ssp("closed_loop.ssp"), &scenario("hover_fault.toml"), &dir);
    assert_eq!(run.outcome.ending, Ending::Completed);
    let t = &run.table;
    let (model, reference) = (t.col("nnrfc.model.B_lat"), t.col("heli.ref.B_lat"));
    let in_effect = t.col("heli.truth.B_lat");
    let last = model.len() - 1;
    // The plant publishes the damaged B_lat from the fault on: half its trim reference.
    let fault = t
        .times
        .iter()
        .position(|&time| time > 20.0 + 1e-9)
        .expect("after the fault");
    assert_eq!(in_effect[fault - 2], reference[fault - 2]);
    assert_eq!(in_effect[last], 0.5 * reference[last]);
    // The inversion flies on the estimate of the damaged B_lat: the value in effect,
    // within 10%.
    let ratio = model[last] / in_effect[last];
    assert!(
        (ratio - 1.0).abs() < 0.1,
        "B_lat in use {} for {}",
        model[last],
        reference[last]
    );
}

#[test]
fn the_monte_carlo_flight_flies_alone_and_follows_the_model_through_its_fault() {
    let dir = workspace_root().join("scenarios");
    let run = run_master(
        &ssp("closed_loop.ssp"),
        &scenario("monte_carlo_fault.toml"),
        &dir,
    );
    assert_eq!(run.outcome.ending, Ending::Completed);
    let t = &run.table;
    let (phi, model) = (t.col("heli.truth.phi"), t.col("nnrfc.phi_rm"));
    // After the lateral cyclic loses half its effectiveness at 20 s, through the roll
    // doublet at 32 s, roll stays within 2 degrees of the reference model (measured 0.82,
    // the scenario's roll_error_peak_deg_after metric).
    let peak = t
        .times
        .iter()
        .zip(phi.iter().zip(&model))
        .filter(|(time, _)| **time >= 20.0)
        .map(|(_, (a, b))| (a - b).abs().to_degrees())
        .fold(0.0, f64::max);
    assert!(peak < 2.0, "roll error peak after the fault {peak} deg");
}
