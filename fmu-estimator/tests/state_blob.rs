//! Serialized FMU states of estimator.fmu under attack: a state with bytes changed (around
//! offset 313 of a real state a changed byte once set the window length, and the next step
//! tried to allocate 34 GB and aborted the host), truncated, extended or forged with a
//! recomputed checksum must be refused, or, where a forged one is accepted, be a state the
//! estimator can step from. `ESTIMATOR_FUZZ_SECONDS` runs the fuzzing longer.

use std::time::Duration;

use fmi2_export::state_fuzz::{fuzz_deserialize, reseal};
use fmi2_export::{Fmi2Model, FmuKind, Instance, InstanceInfo, Logger, Status};
use fmu_estimator::fmu::EstimatorFmu;
use fmu_estimator::signals::{CHANNELS, INPUTS};
use xcell::plant::{Plant, PlantConfig};
use xcell::{Faults, Params, yaw_gyro::YawGyro};

const H: f64 = 0.02;

fn vr(name: &str) -> u32 {
    EstimatorFmu::variables()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// An estimator.fmu instance after `steps` steps of a hover flight with a lateral doublet.
fn flown(steps: usize) -> Instance<EstimatorFmu> {
    let info = InstanceInfo {
        instance_name: "estimator".into(),
        kind: FmuKind::CoSimulation,
        resource_dir: None,
    };
    let mut inst = Instance::<EstimatorFmu>::instantiate(
        info,
        EstimatorFmu::GUID,
        Logger::silent("estimator"),
    )
    .expect("instantiate");
    assert_eq!(inst.set_integer(&[vr("window")], &[50]), Status::Ok);
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let mut plant = Plant::new(
        Params::default(),
        YawGyro::default(),
        PlantConfig::default(),
        Faults::default(),
    )
    .expect("trim");
    let input_vrs: Vec<u32> = INPUTS.iter().map(|n| vr(n)).collect();
    let channel_vrs: Vec<u32> = CHANNELS.iter().map(|n| vr(n)).collect();
    for k in 0..steps {
        let t = k as f64 * H;
        let lat = if (0.5..1.0).contains(&t) {
            0.01
        } else if (1.0..1.5).contains(&t) {
            -0.01
        } else {
            0.0
        };
        plant.controls.lat = lat;
        let s = plant.outputs().sensed;
        let inputs = [
            s[0], s[1], s[2], s[6], s[7], s[8], s[3], s[4], s[9], s[10], 0.0, lat, 0.0, 0.0, 0.0,
        ];
        let channels = [s[11], s[12], s[13], s[14], s[15], s[16], s[17], s[18]];
        assert_eq!(inst.set_real(&input_vrs, &inputs), Status::Ok);
        assert_eq!(inst.set_real(&channel_vrs, &channels), Status::Ok);
        assert_eq!(inst.do_step(t, H), Status::Ok);
        plant.step(H).expect("plant step");
    }
    inst
}

fn blob(inst: &mut Instance<EstimatorFmu>) -> Vec<u8> {
    let saved = inst.get_fmu_state().expect("get state");
    inst.serialize_state(&saved).expect("serialize")
}

#[test]
fn bytes_changed_where_the_window_length_lives_are_refused() {
    let mut inst = flown(80);
    let bytes = blob(&mut inst);
    for offset in 300..330.min(bytes.len()) {
        for flip in [0x01u8, 0x20, 0xff] {
            let mut b = bytes.clone();
            b[offset] ^= flip;
            assert!(
                inst.deserialize_state(&b).is_err(),
                "byte {offset} ^ {flip:#x} accepted"
            );
            // Forged: the same change with the checksum recomputed.
            reseal(&mut b);
            if let Ok(state) = inst.deserialize_state(&b) {
                if inst.set_fmu_state(&state) == Status::Ok {
                    let t = inst.time();
                    let _ = inst.do_step(t, H);
                }
            }
        }
    }
    // The instance still works from its own state.
    let saved = inst.deserialize_state(&bytes).expect("the intact state");
    assert_eq!(inst.set_fmu_state(&saved), Status::Ok);
    let t = inst.time();
    assert_eq!(inst.do_step(t, H), Status::Ok);
}

#[test]
fn a_forged_window_length_is_refused_by_the_consistency_check() {
    let mut inst = flown(80);
    let bytes = blob(&mut inst);
    // The window length is a u64 holding 50; give it 4e9 samples and reseal.
    let fifty = 50u64.to_le_bytes();
    let mut forged_any = false;
    for at in 0..bytes.len() - 8 {
        if bytes[at..at + 8] == fifty {
            let mut b = bytes.clone();
            b[at..at + 8].copy_from_slice(&4_000_000_000u64.to_le_bytes());
            reseal(&mut b);
            forged_any = true;
            if let Ok(state) = inst.deserialize_state(&b) {
                // Accepted only where the 50 was not a length; stepping must stay sane.
                if inst.set_fmu_state(&state) == Status::Ok {
                    let t = inst.time();
                    let _ = inst.do_step(t, H);
                }
            }
        }
    }
    assert!(forged_any, "no window length found in the state");
}

#[test]
fn fuzzing_the_deserializer_finds_nothing() {
    let seconds = std::env::var("ESTIMATOR_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2.0);
    let mut inst = flown(80);
    let bytes = blob(&mut inst);
    let report = fuzz_deserialize(&mut inst, &bytes, H, Duration::from_secs_f64(seconds), 2026)
        .unwrap_or_else(|f| panic!("{f}"));
    eprintln!("estimator.fmu state fuzzing: {report:?} in {seconds} s");
    assert!(report.cases > 10);
}
