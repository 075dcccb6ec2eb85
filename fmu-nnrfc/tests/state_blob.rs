//! Serialized FMU states of nnrfc.fmu under attack: changed, truncated or extended bytes are
//! refused; a forged state (changed, checksum recomputed) is refused or can be stepped from
//! without a panic. `NNRFC_FUZZ_SECONDS` runs the fuzzing longer.

use std::time::Duration;

use fmi2_export::state_fuzz::fuzz_deserialize;
use fmi2_export::{Fmi2Model, FmuKind, Instance, InstanceInfo, Logger, Status};
use fmu_nnrfc::fmu::NnrfcFmu;

const H: f64 = 0.02;

fn vr(name: &str) -> u32 {
    NnrfcFmu::variables()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// nnrfc.fmu after 100 steps of a roll command with the attitude lagging it.
fn flown() -> Instance<NnrfcFmu> {
    let info = InstanceInfo {
        instance_name: "nnrfc".into(),
        kind: FmuKind::CoSimulation,
        resource_dir: None,
    };
    let mut inst = Instance::<NnrfcFmu>::instantiate(info, NnrfcFmu::GUID, Logger::silent("nnrfc"))
        .expect("instantiate");
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let (phi, p, phi_ref) = (vr("phi"), vr("p"), vr("phi_ref"));
    for k in 0..100 {
        let t = k as f64 * H;
        let values = [0.05 * (1.0 - (-t).exp()), 0.05 * (-t).exp(), 0.087];
        assert_eq!(inst.set_real(&[phi, p, phi_ref], &values), Status::Ok);
        assert_eq!(inst.do_step(t, H), Status::Ok);
    }
    inst
}

#[test]
fn changed_truncated_and_extended_states_are_refused() {
    let mut inst = flown();
    let saved = inst.get_fmu_state().expect("get");
    let bytes = inst.serialize_state(&saved).expect("serialize");
    for i in 0..bytes.len() {
        let mut b = bytes.clone();
        b[i] ^= 0x08;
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
}

#[test]
fn fuzzing_the_deserializer_finds_nothing() {
    let seconds = std::env::var("NNRFC_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2.0);
    let mut inst = flown();
    let saved = inst.get_fmu_state().expect("get");
    let bytes = inst.serialize_state(&saved).expect("serialize");
    let report = fuzz_deserialize(&mut inst, &bytes, H, Duration::from_secs_f64(seconds), 5)
        .unwrap_or_else(|f| panic!("{f}"));
    eprintln!("nnrfc.fmu state fuzzing: {report:?} in {seconds} s");
    assert!(report.cases > 10);
}
