//! Physically impossible inputs: one sample of 1e155 on a measurement (or 1e160 on a
//! command) once made every output NaN for the rest of the run. The controller holds its
//! outputs over such a sample, keeps its state, and never emits a non-finite value.

use fmu_nnrfc::controller::Commands;
use fmu_nnrfc::{Config, Controller, Measurements, Outputs};

const H: f64 = 0.02;

fn at_trim(c: &Controller) -> Measurements {
    let t = c.apriori().trim;
    Measurements {
        phi: t.phi,
        theta: t.theta,
        p: 0.0,
        q: 0.0,
        a1: t.a1,
        b1: t.b1,
        p_dot: 0.0,
        q_dot: 0.0,
    }
}

fn finite(o: &Outputs) -> bool {
    o.finite()
}

/// Flies 50 steps of a roll command, one hostile sample, 50 more: every output finite at
/// every step, and the outputs read between steps too.
fn survives(hostile: impl Fn(&mut Measurements, &mut Commands)) {
    let mut c = Controller::new(Config::default()).expect("controller");
    let m0 = at_trim(&c);
    for k in 0..101 {
        let mut m = m0;
        m.p = 0.01 * (k as f64 * 0.1).sin();
        let mut cmd = Commands {
            phi_ref: 0.05,
            ..Commands::default()
        };
        if k == 50 {
            hostile(&mut m, &mut cmd);
        }
        let o = c.step(&m, &cmd, &[None; 6], H);
        assert!(finite(&o), "step {k}: {o:?}");
        assert!(finite(&c.outputs(&m, &cmd)), "outputs after step {k}");
    }
}

#[test]
fn a_huge_roll_angle_is_held_over() {
    survives(|m, _| m.phi = 1e155);
}

#[test]
fn a_huge_roll_rate_is_held_over() {
    survives(|m, _| m.p = 1e155);
}

#[test]
fn a_huge_roll_acceleration_is_held_over() {
    survives(|m, _| m.p_dot = -1e155);
}

#[test]
fn huge_flapping_and_pitch_values_are_held_over() {
    survives(|m, _| {
        m.b1 = 1e200;
        m.q_dot = 1e300;
        m.theta = -1e160;
    });
}

#[test]
fn a_huge_command_is_replaced_by_the_last_valid_one() {
    survives(|_, c| c.phi_ref = 1e160);
    survives(|_, c| c.theta_ref = -1e160);
    survives(|_, c| c.excitation = [1e160, f64::MAX]);
}

#[test]
fn a_held_sample_counts_and_the_state_is_unchanged() {
    let mut c = Controller::new(Config::default()).expect("controller");
    let m = at_trim(&c);
    let cmd = Commands::default();
    for _ in 0..10 {
        c.step(&m, &cmd, &[None; 6], H);
    }
    let before = c.weight_norms();
    let mut bad = m;
    bad.phi = 1e155;
    let held = c.step(&bad, &cmd, &[None; 6], H);
    assert_eq!(c.held_steps(), 1);
    assert_eq!(c.weight_norms(), before);
    assert!(finite(&held));
}

/// Through the FMI layer: the step is fmi2OK with a logged warning, and every Real output
/// read after it is finite.
#[test]
fn through_the_fmu_a_huge_sample_is_warned_about_and_outputs_stay_finite() {
    use fmi2_export::{Fmi2Model, FmuKind, Instance, InstanceInfo, Logger, Status, VarType};
    use fmu_nnrfc::fmu::NnrfcFmu;
    use std::sync::{Arc, Mutex};

    let warnings = Arc::new(Mutex::new(Vec::<String>::new()));
    let store = warnings.clone();
    let sink = move |_: &str, status: Status, _: &str, text: &str| {
        if status == Status::Warning
            && let Ok(mut w) = store.lock()
        {
            w.push(text.to_owned());
        }
    };
    let info = InstanceInfo {
        instance_name: "nnrfc".into(),
        kind: FmuKind::CoSimulation,
        resource_dir: None,
    };
    let log = Logger::new(
        "nnrfc",
        Some(Box::new(sink)),
        false,
        NnrfcFmu::LOG_CATEGORIES,
    );
    let mut inst =
        Instance::<NnrfcFmu>::instantiate(info, NnrfcFmu::GUID, log).expect("instantiate");
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let table = NnrfcFmu::variables();
    let vr = |n: &str| table.by_name(n).expect("variable").vr;
    let outputs: Vec<u32> = table
        .variables()
        .iter()
        .filter(|v| v.var_type == VarType::Real && v.causality == fmi2_export::Causality::Output)
        .map(|v| v.vr)
        .collect();
    let mut values = vec![0.0; outputs.len()];
    for (k, (name, value)) in [
        ("phi", 1e155),
        ("p", 1e155),
        ("p_dot", 1e155),
        ("phi_ref", 1e160),
    ]
    .into_iter()
    .enumerate()
    {
        let t = k as f64 * H * 2.0;
        assert_eq!(inst.set_real(&[vr(name)], &[value]), Status::Ok);
        assert_eq!(inst.do_step(t, H), Status::Ok, "{name}");
        assert_eq!(inst.get_real(&outputs, &mut values), Status::Ok);
        assert!(values.iter().all(|v| v.is_finite()), "{name}: {values:?}");
        assert_eq!(inst.set_real(&[vr(name)], &[0.0]), Status::Ok);
        assert_eq!(inst.do_step(t + H, H), Status::Ok);
        assert_eq!(inst.get_real(&outputs, &mut values), Status::Ok);
        assert!(
            values.iter().all(|v| v.is_finite()),
            "after {name}: {values:?}"
        );
    }
    let w = warnings.lock().expect("warnings");
    assert_eq!(w.len(), 4, "{w:?}");
}
