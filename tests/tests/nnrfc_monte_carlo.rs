//! Flights of the closed-loop Monte Carlo study (`campaigns/closed_loop_monte_carlo.toml`)
//! made as its campaign makes them: the lateral fault in the noisiest air, where the halved
//! B_lat is found within a second or two but its fit interval stays over a quarter of the
//! halved value, so the estimate is not `.ok` for 20 s or more.

use master::campaign::execute::execute;
use master::campaign::expand::{RunSpec, expand};
use master::campaign::file::Campaign;
use master::campaign::journal::Status;

/// The study's runs with the campaign's seed set to `seed`.
fn runs(seed: u64) -> Vec<RunSpec> {
    let path = testbed_tests::workspace_root().join("campaigns/closed_loop_monte_carlo.toml");
    let mut campaign = Campaign::load(&path).expect("the Monte Carlo campaign loads");
    campaign.seed = seed;
    expand(&campaign).expect("the campaign expands")
}

/// The run of `sample` with the lateral fault and `controller`.
fn lateral<'a>(runs: &'a [RunSpec], sample: usize, controller: &str) -> &'a RunSpec {
    runs.iter()
        .find(|r| {
            r.place.sample == Some(sample)
                && r.place.axes.get("fault").map(String::as_str) == Some("lateral_50pct")
                && r.place.axes.get("controller").map(String::as_str) == Some(controller)
        })
        .expect("the run is in the campaign")
}

/// The same run with nnrfc's `bound_shift` at `value`.
fn with_bound_shift(spec: &RunSpec, value: f64) -> RunSpec {
    let header = "[parameters]\n";
    assert!(
        spec.scenario_text.contains(header),
        "{}",
        spec.scenario_text
    );
    let mut spec = spec.clone();
    spec.scenario_text = spec.scenario_text.replacen(
        header,
        &format!("{header}\"nnrfc.bound_shift\" = {value:?}\n"),
        1,
    );
    spec
}

/// The roll model-following error RMS after the fault (deg).
fn roll_rms_after(spec: &RunSpec) -> f64 {
    let Ok(row) = execute(spec, "test", &|| None) else {
        panic!("{} interrupted", spec.place.id);
    };
    assert!(matches!(row.status, Status::Ok), "{:?}", row.error);
    row.metrics["roll_error_rms_deg_after"]
        .as_f64()
        .expect("the metric has a value")
}

/// Seed 20261224, sample 43 (sensor noise 5.0%, W20 7.2 m/s, the fault at 21.6 s): the
/// worst lateral flight of that seed at the defaults (0.696 of plain DI's roll error after
/// the fault, goal at most ½), where the gate keeps the a priori B_lat, twice the plant's,
/// while the estimate is not `.ok`. With `bound_shift` 1 (off by default: it costs margins
/// from trained states, README) the interval's edge is taken and it meets the goal (0.193).
#[test]
fn a_halved_b_lat_too_uncertain_for_ok_is_flown_at_its_intervals_edge_only_when_asked() {
    let runs = runs(20261224);
    let sample = 43;
    let di = roll_rms_after(lateral(&runs, sample, "plain_di"));
    let nnrfc = lateral(&runs, sample, "nnrfc");
    let shipped = roll_rms_after(nnrfc) / di;
    let bounded = roll_rms_after(&with_bound_shift(nnrfc, 1.0)) / di;
    assert!(
        shipped > 0.5 && bounded <= 0.5,
        "sample {sample}: NN-RFC / plain DI {shipped:.3} shipped, {bounded:.3} with the bound"
    );
}
