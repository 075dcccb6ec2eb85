//! Serialized FMU states of heli.fmu under attack: changed, truncated or extended bytes are
//! refused; a forged state (changed, checksum recomputed) is refused or can be stepped from
//! without a panic or a hang. `HELI_FUZZ_SECONDS` runs the fuzzing longer.

use std::time::Duration;

use fmi2_export::state_fuzz::{fuzz_deserialize, reseal};
use fmi2_export::{Fmi2Model, FmuKind, Instance, InstanceInfo, Logger, Status};
use fmu_heli::fmu::HeliFmu;

const H: f64 = 0.02;

fn vr(name: &str) -> u32 {
    HeliFmu::variables()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// heli.fmu in light turbulence with noise after 50 steps with a lateral input.
fn flown() -> Instance<HeliFmu> {
    let info = InstanceInfo {
        instance_name: "heli".into(),
        kind: FmuKind::CoSimulation,
        resource_dir: None,
    };
    let mut inst = Instance::<HeliFmu>::instantiate(info, HeliFmu::GUID, Logger::silent("heli"))
        .expect("instantiate");
    let params = [("turbulence_W20", 7.6), ("sensor_noise", 0.05)];
    for (n, v) in params {
        assert_eq!(inst.set_real(&[vr(n)], &[v]), Status::Ok);
    }
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    for k in 0..50 {
        let lat = if k < 25 { 0.01 } else { -0.01 };
        assert_eq!(inst.set_real(&[vr("delta_lat")], &[lat]), Status::Ok);
        assert_eq!(inst.do_step(k as f64 * H, H), Status::Ok);
    }
    inst
}

#[test]
fn changed_truncated_and_extended_states_are_refused() {
    let mut inst = flown();
    let saved = inst.get_fmu_state().expect("get");
    let bytes = inst.serialize_state(&saved).expect("serialize");
    for i in (0..bytes.len()).step_by(7) {
        let mut b = bytes.clone();
        b[i] ^= 0x40;
        assert!(
            inst.deserialize_state(&b).is_err(),
            "byte {i} changed accepted"
        );
    }
    for n in [0, 8, bytes.len() / 2, bytes.len() - 1] {
        assert!(
            inst.deserialize_state(&bytes[..n]).is_err(),
            "{n} bytes accepted"
        );
    }
    let mut longer = bytes.clone();
    longer.extend_from_slice(&[0; 16]);
    assert!(inst.deserialize_state(&longer).is_err());
    // A forged integration step of 1e-300 s would make a step spin for ever.
    let step = 0.004f64.to_le_bytes();
    let mut forged_any = false;
    for at in 0..bytes.len() - 8 {
        if bytes[at..at + 8] == step {
            let mut b = bytes.clone();
            b[at..at + 8].copy_from_slice(&1e-300f64.to_le_bytes());
            reseal(&mut b);
            forged_any = true;
            assert!(
                inst.deserialize_state(&b).is_err(),
                "integration step 1e-300 at {at} accepted"
            );
        }
    }
    assert!(forged_any, "no integration step found in the state");
}

#[test]
fn fuzzing_the_deserializer_finds_nothing() {
    let seconds = std::env::var("HELI_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2.0);
    let mut inst = flown();
    let saved = inst.get_fmu_state().expect("get");
    let bytes = inst.serialize_state(&saved).expect("serialize");
    let report = fuzz_deserialize(&mut inst, &bytes, H, Duration::from_secs_f64(seconds), 2011)
        .unwrap_or_else(|f| panic!("{f}"));
    eprintln!("heli.fmu state fuzzing: {report:?} in {seconds} s");
    assert!(report.cases > 10);
}
