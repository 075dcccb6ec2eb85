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

/// The commanded signals of a scenario at `t`: each target's value from a start of 0 (1 for
/// the plant's fault multipliers), every signal on it applied in file order.
fn commanded(scenario: &master::scenario::Scenario, target: &str, t: f64) -> f64 {
    let base = if target.starts_with("heli.") {
        1.0
    } else {
        0.0
    };
    scenario
        .signals
        .iter()
        .filter(|s| s.target == target)
        .fold(base, |v, s| s.apply(t, v))
}

/// The parameters of a scenario that define the flight (the seed aside), by name.
fn flight_parameters(
    scenario: &master::scenario::Scenario,
) -> Vec<(String, master::scenario::Value)> {
    let mut p: Vec<_> = scenario
        .parameters
        .iter()
        .filter(|(name, _)| name != "heli.seed")
        .cloned()
        .collect();
    p.sort_by(|a, b| a.0.cmp(&b.0));
    p
}

#[test]
fn the_closed_loop_study_campaigns_fly_the_cases_of_closed_loop_eval() {
    use evaluation::closed_loop_cases::{VARIANTS, attitude_case, fault_cases, scenario};
    use master::campaign::{Campaign, expand};
    use master::scenario::Scenario;
    // Labels of the campaigns' axes, in the order of the evaluation's cases and variants.
    let events = [
        "lateral_50pct",
        "longitudinal_60pct",
        "hub_stiffness_80pct",
        "hover_to_10ms",
    ];
    let controllers = ["di_a_priori", "di_estimates", "nn_a_priori", "nnrfc"];
    let targets = [
        "phi_ref",
        "theta_ref",
        "excitation_lat",
        "excitation_lon",
        "heli.eff_lat",
        "heli.eff_lon",
        "heli.fault_hub_stiffness",
    ];
    let dir = workspace_root().join("scenarios");
    let mut compared = 0;
    for file in ["closed_loop_faults.toml", "closed_loop_attitude.toml"] {
        let campaign = Campaign::load(&workspace_root().join("campaigns").join(file))
            .unwrap_or_else(|e| panic!("{file}: {e}"));
        for run in expand(&campaign).expect("expands") {
            let axes = &run.place.axes;
            let label = |a: &str| axes.get(a).map(String::as_str).unwrap_or_default();
            let position = |labels: &[&str], l: &str| {
                labels
                    .iter()
                    .position(|x| *x == l)
                    .unwrap_or_else(|| panic!("{file}: label {l}"))
            };
            let noisy = label("air") == "light_turbulence";
            let mut case = match axes.get("event") {
                Some(e) => fault_cases()[position(&events, e)].clone(),
                None => {
                    let degrees = if label("size") == "10_deg" { 10.0 } else { 5.0 };
                    let speed: f64 = label("speed").parse().expect("a speed");
                    attitude_case(speed, degrees, noisy)
                }
            };
            case.noisy = noisy;
            let variant = &VARIANTS[position(&controllers, label("controller"))];
            let ours = Scenario::parse(&run.scenario_text, &run.scenario_dir)
                .unwrap_or_else(|e| panic!("{file} {}: {e}", run.place.id));
            let theirs = Scenario::parse(&scenario(&case, variant), &dir).expect("parses");
            let what = format!("{file} run {} ({axes:?})", run.place.id);
            assert_eq!(ours.experiment, theirs.experiment, "{what}");
            assert_eq!(
                flight_parameters(&ours),
                flight_parameters(&theirs),
                "{what}"
            );
            for k in 0..=2000 {
                let t = f64::from(k) * 0.02;
                for target in targets {
                    let (a, b) = (commanded(&ours, target, t), commanded(&theirs, target, t));
                    assert!(
                        (a - b).abs() < 1e-12,
                        "{what}: {target} at {t} s: {a} vs {b}"
                    );
                }
            }
            compared += 1;
        }
    }
    assert_eq!(compared, 96 + 48, "every run of both campaigns");
}
