//! nnrfc.fmu through rust-fmi: its directional derivatives against finite differences of its
//! own outputs, NaN measurements and estimates, a missing estimator, the estimate's interval
//! in use, saturation held by the hedge, and settings refused.

use fmi::fmi2::Fmi2Error;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use std::collections::HashMap;
use testbed_tests::{fmu_path, value_references};

const STEP: f64 = 0.02;
const INPUTS: [&str; 12] = [
    "phi",
    "theta",
    "p",
    "q",
    "a1",
    "b1",
    "p_dot",
    "q_dot",
    "phi_ref",
    "theta_ref",
    "excitation.lon",
    "excitation.lat",
];

fn import() -> (Fmi2Import, HashMap<String, u32>) {
    let import: Fmi2Import = fmi::import::from_path(fmu_path("nnrfc")).expect("import");
    let vr = value_references(&import);
    (import, vr)
}

fn initialized(import: &Fmi2Import, settings: &[(u32, f64)]) -> InstanceCS {
    let mut inst = import
        .instantiate_cs("nnrfc", false, true)
        .expect("instantiate");
    for &(vr, v) in settings {
        inst.set_real(&[vr], &[v]).expect("setting");
    }
    Common::setup_experiment(&mut inst, None, 0.0, None).expect("setup");
    Common::enter_initialization_mode(&mut inst).expect("enter");
    Common::exit_initialization_mode(&mut inst).expect("exit");
    inst
}

fn real(inst: &mut InstanceCS, vr: u32) -> f64 {
    let mut v = [0.0];
    inst.get_real(&[vr], &mut v).expect("get");
    v[0]
}

/// Inputs at the hover trim with small offsets, so every term of the law is active.
fn trim_inputs(inst: &mut InstanceCS, vr: &HashMap<String, u32>) -> Vec<f64> {
    let mut t = |n: &str| real(inst, vr[n]);
    vec![
        t("trim.phi") + 0.01,
        t("trim.theta") - 0.02,
        0.05,
        -0.03,
        t("trim.a1") + 0.002,
        t("trim.b1") - 0.001,
        0.4,
        -0.2,
        0.03,
        -0.02,
        0.0,
        0.0,
    ]
}

#[test]
fn directional_derivatives_are_the_outputs_differentiated() {
    let (import, vr) = import();
    let mut inst = initialized(&import, &[]);
    let ins: Vec<u32> = INPUTS.iter().map(|n| vr[*n]).collect();
    let mut x = trim_inputs(&mut inst, &vr);
    inst.set_real(&ins, &x).expect("inputs");
    // Some steps so that the network's weights are not zero and its Jacobian counts.
    for k in 0..100 {
        CoSimulation::do_step(&inst, k as f64 * STEP, STEP, true).expect("step");
    }
    assert!(real(&mut inst, vr["weights.roll"]) > 0.0);
    for out in ["delta_lon", "delta_lat"] {
        for (j, name) in INPUTS.iter().enumerate() {
            let mut dd = [0.0];
            inst.get_directional_derivative(&[vr[out]], &[ins[j]], &[1.0], &mut dd)
                .expect("directional derivative");
            let h = 1e-6;
            let x0 = x[j];
            x[j] = x0 + h;
            inst.set_real(&ins, &x).expect("inputs");
            let up = real(&mut inst, vr[out]);
            x[j] = x0 - h;
            inst.set_real(&ins, &x).expect("inputs");
            let down = real(&mut inst, vr[out]);
            x[j] = x0;
            inst.set_real(&ins, &x).expect("inputs");
            let fd = (up - down) / (2.0 * h);
            // Central differences of a smooth law: error O(h²) and rounding 1e-16/h.
            assert!(
                (dd[0] - fd).abs() <= 1e-6 * fd.abs().max(1e-3),
                "d{out}/d{name}: directional {} vs finite difference {fd}",
                dd[0]
            );
        }
    }
    // Estimates enter through the state: no direct dependency.
    let mut dd = [1.0];
    inst.get_directional_derivative(&[vr["delta_lat"]], &[vr["B_lat"]], &[1.0], &mut dd)
        .expect("directional derivative");
    assert_eq!(dd[0], 0.0);
    // A parameter is not a known of a directional derivative.
    assert!(
        inst.get_directional_derivative(&[vr["delta_lat"]], &[vr["cyclic_limit"]], &[1.0], &mut dd)
            .is_err()
    );
}

#[test]
fn nan_measurements_hold_the_cyclic_and_nan_estimates_are_not_used() {
    let (import, vr) = import();
    let mut inst = initialized(&import, &[]);
    let ins: Vec<u32> = INPUTS.iter().map(|n| vr[*n]).collect();
    let x = trim_inputs(&mut inst, &vr);
    inst.set_real(&ins, &x).expect("inputs");
    for k in 0..10 {
        CoSimulation::do_step(&inst, k as f64 * STEP, STEP, true).expect("step");
    }
    let held = [
        real(&mut inst, vr["delta_lon"]),
        real(&mut inst, vr["delta_lat"]),
    ];
    let mut bad = x.clone();
    bad[2] = f64::NAN;
    inst.set_real(&ins, &bad)
        .expect("a NaN measurement is a value the controller takes");
    CoSimulation::do_step(&inst, 10.0 * STEP, STEP, true).expect("the step goes on");
    let now = [
        real(&mut inst, vr["delta_lon"]),
        real(&mut inst, vr["delta_lat"]),
    ];
    assert_eq!(held, now, "cyclic held");
    let mut n = [0];
    inst.get_integer(&[vr["held_steps"]], &mut n)
        .expect("held_steps");
    assert_eq!(n[0], 1);
    inst.set_real(&ins, &x).expect("inputs");
    // No estimator connected (estimates 0, .ok false): the a priori model is used.
    let apriori = real(&mut inst, vr["apriori.B_lat"]);
    assert_eq!(real(&mut inst, vr["model.B_lat"]), apriori);
    // A NaN estimate claiming to be valid is not taken.
    inst.set_real(&[vr["B_lat"]], &[f64::NAN])
        .expect("estimate");
    inst.set_boolean(&[vr["B_lat.ok"]], &[1]).expect(".ok");
    CoSimulation::do_step(&inst, 11.0 * STEP, STEP, true).expect("step");
    assert_eq!(real(&mut inst, vr["model.B_lat"]), apriori);
    let mut from = [1];
    inst.get_boolean(&[vr["from_estimate.B_lat"]], &mut from)
        .expect("flag");
    assert_eq!(from[0], 0);
    // A valid one is approached with the time constant estimate_tau (0.5 s).
    inst.set_real(&[vr["B_lat"]], &[0.5 * apriori])
        .expect("estimate");
    for k in 12..112 {
        CoSimulation::do_step(&inst, k as f64 * STEP, STEP, true).expect("step");
    }
    let expected = 0.5 * apriori + 0.5 * apriori * (-2.0f64 / 0.5).exp();
    assert!((real(&mut inst, vr["model.B_lat"]) - expected).abs() < 1e-9 * apriori);
}

#[test]
fn an_accepted_estimate_is_moved_half_its_interval_toward_the_lower_loop_gain() {
    // The estimator's .ci95 wired in as closed_loop.ssp wires it: at the default
    // interval_shift of 0.5, an accepted B_lat of 0.75 of a priori with a half-width of 0.2
    // is used as 0.85 (the loop gain raised by 18%, not by a third); the flapping term A_a1
    // is not moved by its interval but taken only if the interval excludes the a priori value
    // (rotor_significance 1): 1.1 times a priori +- 0.2 is not, +- 0.05 is; a NaN half-width
    // claiming to be valid is not taken.
    let (import, vr) = import();
    let mut inst = initialized(&import, &[(vr["estimate_tau"], 0.0)]);
    let ins: Vec<u32> = INPUTS.iter().map(|n| vr[*n]).collect();
    let x = trim_inputs(&mut inst, &vr);
    inst.set_real(&ins, &x).expect("inputs");
    let b_lat = real(&mut inst, vr["apriori.B_lat"]);
    let a_a1 = real(&mut inst, vr["apriori.A_a1"]);
    inst.set_real(
        &[
            vr["B_lat"],
            vr["B_lat.ci95_fit"],
            vr["A_a1"],
            vr["A_a1.ci95_fit"],
        ],
        &[0.75 * b_lat, 0.2 * b_lat, 1.1 * a_a1, 0.2 * a_a1.abs()],
    )
    .expect("estimates");
    inst.set_boolean(&[vr["B_lat.ok"], vr["A_a1.ok"]], &[1, 1])
        .expect(".ok");
    CoSimulation::do_step(&inst, 0.0, STEP, true).expect("step");
    let used = real(&mut inst, vr["model.B_lat"]);
    assert!(
        (used - 0.85 * b_lat).abs() < 1e-9 * b_lat,
        "{used} of {b_lat}"
    );
    let used = real(&mut inst, vr["model.A_a1"]);
    assert_eq!(used, a_a1, "the interval holds a priori");
    inst.set_real(
        &[vr["B_lat"], vr["B_lat.ci95_fit"], vr["A_a1.ci95_fit"]],
        &[0.6 * b_lat, f64::NAN, 0.05 * a_a1.abs()],
    )
    .expect("estimate");
    CoSimulation::do_step(&inst, STEP, STEP, true).expect("step");
    let used = real(&mut inst, vr["model.B_lat"]);
    assert!(
        (used - 0.85 * b_lat).abs() < 1e-9 * b_lat,
        "{used} of {b_lat}"
    );
    let used = real(&mut inst, vr["model.A_a1"]);
    assert!(
        (used - 1.1 * a_a1).abs() < 1e-9 * a_a1.abs(),
        "{used} of {a_a1}"
    );
    let mut from = [1];
    inst.get_boolean(&[vr["from_estimate.B_lat"]], &mut from)
        .expect("flag");
    assert_eq!(from[0], 0);
}

#[test]
fn a_long_saturation_stays_bounded() {
    let (import, vr) = import();
    // A cyclic authority of 0.01 rad: with the measurements frozen at trim, 1 rad of roll
    // error asks for k0/(L_b1 B_lat) = 0.055 rad of cyclic, beyond it for good.
    let mut inst = initialized(&import, &[(vr["cyclic_limit"], 0.01)]);
    let ins: Vec<u32> = INPUTS.iter().map(|n| vr[*n]).collect();
    let mut x = trim_inputs(&mut inst, &vr);
    x[8] = 1.0; // 57 degrees of roll commanded, the measurements never follow
    inst.set_real(&ins, &x).expect("inputs");
    let limit = real(&mut inst, vr["cyclic_limit"]);
    let bound = real(&mut inst, vr["weight_bound"]);
    for k in 0..3000 {
        CoSimulation::do_step(&inst, k as f64 * STEP, STEP, true).expect("step");
        for name in [
            "delta_lat",
            "delta_lon",
            "hedge.roll",
            "nu_ad.roll",
            "phi_rm",
        ] {
            assert!(real(&mut inst, vr[name]).is_finite(), "{name} at step {k}");
        }
        assert!(real(&mut inst, vr["delta_lat"]).abs() <= limit);
        assert!(real(&mut inst, vr["weights.roll"]) <= bound * (1.0 + 1e-12));
    }
    let mut sat = [0];
    inst.get_boolean(&[vr["saturated.roll"]], &mut sat)
        .expect("flag");
    assert_eq!(sat[0], 1, "still at the limit");
    assert!(real(&mut inst, vr["hedge.roll"]) > 0.0);
    // The hedge has held the reference model back to what the limited cyclic achieves, far
    // short of the 1 rad commanded.
    let reference = real(&mut inst, vr["phi_rm"]) - real(&mut inst, vr["trim.phi"]);
    assert!(reference < 0.5, "reference model at {reference} rad");
}

#[test]
fn settings_out_of_range_are_refused() {
    let (import, vr) = import();
    for (name, value) in [
        ("trim_speed", 30.0),
        ("cyclic_limit", 0.0),
        ("roll.zeta", -1.0),
        ("roll.learning_rate", f64::NAN),
        ("bound_shift", -1.0),
        ("bound_width", f64::NAN),
        ("rotor_significance", -0.5),
        ("rotor_significance", 11.0),
        ("rotor_significance", f64::NAN),
    ] {
        let mut inst = import
            .instantiate_cs("nnrfc", false, true)
            .expect("instantiate");
        assert!(
            matches!(inst.set_real(&[vr[name]], &[value]), Err(Fmi2Error::Error)),
            "{name} = {value} accepted"
        );
        // The refusal loses nothing: the instance initializes on its defaults.
        Common::setup_experiment(&mut inst, None, 0.0, None).expect("setup");
        Common::enter_initialization_mode(&mut inst).expect("enter");
        Common::exit_initialization_mode(&mut inst).expect("exit");
    }
    // In range but the nominal helicopter does not trim there (25 m/s needs more than full
    // throttle): initialization fails with the reason.
    let mut inst = import
        .instantiate_cs("nnrfc", false, true)
        .expect("instantiate");
    inst.set_real(&[vr["trim_speed"]], &[25.0])
        .expect("in range");
    Common::setup_experiment(&mut inst, None, 0.0, None).expect("setup");
    Common::enter_initialization_mode(&mut inst).expect("enter");
    assert!(Common::exit_initialization_mode(&mut inst).is_err());
}
