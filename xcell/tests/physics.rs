//! Physics invariants of the plant: trim, force balance, modes, control signs, the
//! flight-control hardware, integration and determinism.

use xcell::dynamics::{BodyState, airframe};
use xcell::linearize::{STATES, linearize_full, linearize_reduced};
use xcell::modes::modes;
use xcell::plant::{Plant, PlantConfig};
use xcell::report::MODE_SCALES;
use xcell::state::*;
use xcell::yaw_gyro::YawGyro;
use xcell::{Helicopter, Params, TrimError, solve_trim, trim};

fn plant(config: PlantConfig) -> Plant {
    Plant::new(
        Params::default(),
        YawGyro::default(),
        config,
        Faults::default(),
    )
    .expect("trim")
}

fn at(speed: f64) -> Plant {
    plant(PlantConfig {
        trim_speed: speed,
        ..PlantConfig::default()
    })
}

#[test]
fn trim_rates_vanish_from_hover_to_25_mps() {
    let p = Params::default();
    for speed in [0.0, 5.0, 10.0, 15.0, 20.0, 24.5, 25.0] {
        let t = solve_trim(&p, speed, &Faults::default()).expect("the trim equations converge");
        assert!(t.residual < 1e-10, "{speed} m/s: residual {}", t.residual);
        if t.limit_violation().is_some() {
            // 25 m/s needs throttle 1.016: the governor's throttle saturates at 1, so the
            // full model cannot hold it (see the next test).
            continue;
        }
        // Every rate of the full 29-state model vanishes at the trim state except the
        // along-track position rate, which is the flight speed.
        let heli = Helicopter {
            params: p.clone(),
            gyro: YawGyro::default(),
            trim: t.actuators,
        };
        let x = t.plant_state(&p, 30.0);
        let mut dx = [0.0; N_PLANT];
        heli.derivatives(
            &x,
            &Controls::default(),
            &Faults::default(),
            &Wind::default(),
            &mut dx,
        );
        for (i, d) in dx.iter().enumerate() {
            let expected = if i == XE { speed } else { 0.0 };
            assert!(
                (d - expected).abs() < 1e-9,
                "{speed} m/s: d{}/dt = {d}",
                STATE_NAMES[i]
            );
        }
    }
}

#[test]
fn the_thesis_conditions_are_physical_trims_and_25_mps_needs_more_engine() {
    let p = Params::default();
    for speed in [0.0, 10.0, 20.0, 24.5] {
        let t = trim(&p, speed, &Faults::default()).expect("physical trim");
        assert!(
            t.actuators.throttle > 0.3 && t.actuators.throttle < 1.0,
            "{speed}: throttle {}",
            t.actuators.throttle
        );
    }
    // Table 2.2 gives 2000 W; level flight at 25 m/s needs about 2030 W (fuselage drag grows
    // with V³). The trim says so instead of returning an unreachable throttle.
    match trim(&p, 25.0, &Faults::default()) {
        Err(TrimError::Infeasible { reason, .. }) => {
            assert!(reason.contains("throttle"), "{reason}")
        }
        other => panic!("expected an engine-power limit at 25 m/s, got {other:?}"),
    }
    let stronger = Params {
        P_eng_max: 2100.0,
        ..Params::default()
    };
    assert!(trim(&stronger, 25.0, &Faults::default()).is_ok());
}

#[test]
fn hover_thrust_balances_weight_plus_fuselage_download() {
    let p = Params::default();
    let t = trim(&p, 0.0, &Faults::default()).expect("hover trim");
    let af = &t.airframe;
    let download = af.fuselage_force[2] + af.stabilizer_force;
    let weight_along_thrust = p.m * p.g * t.phi.cos() * t.theta.cos();
    assert!((af.thrust - (weight_along_thrust + download)).abs() < 1e-9);
    // The download is the fuselage in the induced velocity: ρ/2 S_z V_i².
    let expected = 0.5 * p.rho * p.S_z_fus * af.v_induced * af.v_induced;
    assert!(
        (af.fuselage_force[2] - expected).abs() < 1e-9,
        "{} vs {expected}",
        af.fuselage_force[2]
    );
    assert!(
        download > 0.01 * p.m * p.g && download < 0.05 * p.m * p.g,
        "download {download} N"
    );
    // Momentum theory: V_i = √(T / (2 ρ A η_w)).
    let area = std::f64::consts::PI * p.R_mr * p.R_mr;
    let v_i = (af.thrust / (2.0 * p.rho * area * p.eta_w)).sqrt();
    assert!((af.v_induced - v_i).abs() < 1e-9);
}

#[test]
fn flapping_time_constant_and_cyclic_gains_appear_in_the_linearization() {
    for speed in [0.0, 10.0, 20.0] {
        let plant = at(speed);
        let d = |name: &str| {
            plant
                .reference_derivatives()
                .iter()
                .find(|d| d.name == name)
                .map(|d| d.value)
                .expect("derivative")
        };
        // 1/τ_e = γ_fb Ω / 16 = 8.35 1/s; A_lon/τ_e = B_lat/τ_e = 4.2 × 8.35 = 35.07 1/s.
        assert!(
            (d("A_a1") + 8.35).abs() < 1e-6,
            "{speed}: A_a1 {}",
            d("A_a1")
        );
        assert!((d("B_b1") + 8.35).abs() < 1e-6);
        assert!((d("A_lon") - 35.07).abs() < 1e-5);
        assert!((d("B_lat") - 35.07).abs() < 1e-5);
        // The flapping springs: (K_β + T h_mr) / I.
        let t = plant.trim_point().airframe.thrust;
        let p = Params::default();
        assert!((d("L_b1") - (p.K_beta + t * p.h_mr) / p.Ixx).abs() < 1e-4 * d("L_b1"));
        assert!((d("M_a1") - (p.K_beta + t * p.h_mr) / p.Iyy).abs() < 1e-4 * d("M_a1"));
    }
}

#[test]
fn derivative_signs_are_those_of_a_helicopter() {
    let plant = at(10.0);
    let d = |name: &str| {
        plant
            .reference_derivatives()
            .iter()
            .find(|d| d.name == name)
            .map(|d| d.value)
            .expect("derivative")
    };
    assert!(d("X_u") < 0.0, "speed damping");
    assert!(
        d("M_u") > 0.0,
        "speed stability: the disc flaps back with speed"
    );
    assert!(d("L_v") < 0.0, "dihedral effect: sideslip right rolls left");
    assert!(
        d("N_v") > 0.0,
        "weathercock stability of fin and tail rotor"
    );
    assert!(d("Z_w") < 0.0, "heave damping");
    assert!(d("N_r") < 0.0, "yaw damping");
    assert!(d("Z_col") < 0.0, "collective lifts");
    assert!(d("N_ped") > 0.0, "pedal yaws right");
    assert!(d("N_thr") < 0.0, "engine torque reaction yaws left");
    assert!(d("N_r_gyro") < d("N_r"), "the gyro adds yaw damping");
}

#[test]
fn coupled_flapping_modes_are_lightly_damped_near_14_and_20_rad_per_s() {
    for speed in [0.0, 10.0, 20.0] {
        let plant = at(speed);
        let a = nalgebra::DMatrix::from_fn(11, 11, |i, j| plant.reference_model().a[(i, j)]);
        let m = modes(&a, &STATES, &MODE_SCALES);
        let roll = m
            .iter()
            .find(|m| m.dominant_states.contains(&"b1".to_string()))
            .expect("roll-flap mode");
        let pitch = m
            .iter()
            .find(|m| m.dominant_states.contains(&"a1".to_string()))
            .expect("pitch-flap mode");
        assert!(
            (roll.natural_frequency - 20.2).abs() < 0.5,
            "{speed}: roll {}",
            roll.natural_frequency
        );
        assert!(
            (pitch.natural_frequency - 14.9).abs() < 0.8,
            "{speed}: pitch {}",
            pitch.natural_frequency
        );
        for mode in [roll, pitch] {
            assert!(
                mode.damping > 0.15 && mode.damping < 0.35,
                "{speed}: ζ {}",
                mode.damping
            );
        }
    }
}

#[test]
fn reduced_linearization_equals_the_full_model_rows() {
    for speed in [0.0, 20.0] {
        let plant = at(speed);
        let heli = plant.helicopter();
        let (a_full, _) = linearize_full(heli, plant.state(), &Faults::default());
        // Reduced state i is plant state map[i].
        let map = [U, V, W, PHI, THETA, PSI, P, Q, R, A1, B1];
        let reduced = linearize_reduced(heli, plant.trim_point(), &Faults::default());
        for (i, &pi) in map.iter().enumerate() {
            for (j, &pj) in map.iter().enumerate() {
                let (x, y) = (reduced.a[(i, j)], a_full[(pi, pj)]);
                // The rate rows feel the gyro's proportional path through r in the full
                // model (tail servo input) only after the servo: identical at the instant.
                assert!(
                    (x - y).abs() < 1e-5 * (1.0 + x.abs()),
                    "{speed}: A[{},{}] {x} vs {y}",
                    STATES[i],
                    STATES[j]
                );
            }
        }
    }
}

/// Responses 0.3 s after a small step on one control, from hover trim.
fn after_step(set: impl Fn(&mut Controls)) -> (Plant, Plant) {
    let mut base = at(0.0);
    let mut moved = at(0.0);
    set(&mut moved.controls);
    for _ in 0..15 {
        base.step(0.02).expect("step");
        moved.step(0.02).expect("step");
    }
    (base, moved)
}

#[test]
fn each_control_moves_the_helicopter_the_right_way() {
    let d = |b: &Plant, m: &Plant, i: usize| m.state()[i] - b.state()[i];
    let (b, m) = after_step(|c| c.lon = 0.01);
    assert!(
        d(&b, &m, Q) > 0.0 && d(&b, &m, THETA) > 0.0,
        "back cyclic pitches nose up"
    );
    let (b, m) = after_step(|c| c.lat = 0.01);
    assert!(
        d(&b, &m, P) > 0.0 && d(&b, &m, PHI) > 0.0,
        "right cyclic rolls right"
    );
    let (b, m) = after_step(|c| c.col = 0.02);
    assert!(
        d(&b, &m, W) < 0.0 && d(&b, &m, ZE) < 0.0,
        "collective climbs"
    );
    let (b, m) = after_step(|c| c.ped = 0.05);
    assert!(
        d(&b, &m, R) > 0.0 && d(&b, &m, PSI) > 0.0,
        "right pedal yaws right"
    );
    let (b, m) = after_step(|c| c.thr = 0.05);
    assert!(d(&b, &m, OMEGA) > 0.0, "throttle speeds the rotor up");
}

#[test]
fn throttle_torque_reaction_is_immediate() {
    let mut p = at(0.0);
    p.controls.thr = 0.05;
    p.refresh_outputs(false);
    // r_dot is the 17th sensed signal: the engine torque reaction acts without lag.
    let r_dot = p.outputs().truth[16];
    let expected = -0.05 * Params::default().P_eng_max / (167.0 * Params::default().Izz);
    assert!((r_dot - expected).abs() < 1e-9, "{r_dot} vs {expected}");
}

#[test]
fn governor_brings_the_rotor_back_after_a_collective_step() {
    let mut p = at(0.0);
    p.controls.col = 0.02;
    let mut lowest = f64::MAX;
    for _ in 0..1000 {
        p.step(0.02).expect("step");
        lowest = lowest.min(p.state()[OMEGA]);
    }
    assert!(
        lowest < 166.0,
        "the extra load slows the rotor first ({lowest})"
    );
    assert!(
        (p.state()[OMEGA] - 167.0).abs() < 0.05,
        "after 20 s: {}",
        p.state()[OMEGA]
    );
}

#[test]
fn heading_lock_gyro_holds_heading_in_a_side_wind() {
    let run = |gyro_on: bool| {
        let gyro = YawGyro {
            on: gyro_on,
            ..YawGyro::default()
        };
        let mut p = Plant::new(
            Params::default(),
            gyro,
            PlantConfig::default(),
            Faults::default(),
        )
        .expect("trim");
        p.wind_ned = [0.0, 2.0, 0.0];
        for _ in 0..1500 {
            p.step(0.02).expect("step");
        }
        p.state()[PSI]
    };
    let locked = run(true);
    let free = run(false);
    assert!(locked.abs() < 0.01, "heading lock: psi = {locked}");
    assert!(
        free.abs() > 10.0 * locked.abs().max(1e-3),
        "without the gyro the wind turns the nose: {free}"
    );
}

#[test]
fn servo_lag_delays_the_rotor_controls() {
    let mut p = at(0.0);
    p.controls.lat = 0.01;
    p.step(0.02).expect("step");
    let lat = p.outputs().actuators.lat - p.trim_point().actuators.lat;
    assert!(
        lat > 0.0 && lat < 0.01,
        "after 20 ms the S9402 has moved part way: {lat}"
    );
    for _ in 0..50 {
        p.step(0.02).expect("step");
    }
    let lat = p.outputs().actuators.lat - p.trim_point().actuators.lat;
    assert!((lat - 0.01).abs() < 1e-6, "unit DC gain: {lat}");
}

#[test]
fn effectiveness_faults_scale_the_control_perturbation() {
    let heli = at(0.0).helicopter().clone();
    let x = at(0.0).state().to_owned();
    let c = Controls {
        lat: 0.02,
        ..Controls::default()
    };
    let half = Faults {
        eff_lat: 0.5,
        ..Faults::default()
    };
    let full = heli.actuator_chain(&x, &c, &Faults::default()).commands[1] - heli.trim.lat;
    let faulty = heli.actuator_chain(&x, &c, &half).commands[1] - heli.trim.lat;
    assert!((faulty - 0.5 * full).abs() < 1e-15);
    // The hub stiffness fault weakens the flapping spring.
    let p = Params::default();
    let t = trim(&p, 0.0, &Faults::default()).expect("trim");
    let body = BodyState::of(&t.plant_state(&p, 30.0));
    let weak = Faults {
        hub_stiffness: 0.8,
        ..Faults::default()
    };
    let flap = BodyState {
        flapping: [0.0, 0.01],
        ..body
    };
    let l = |f: &Faults| airframe(&p, &flap, &t.actuators, f, &Wind::default()).moment[0];
    assert!(((l(&Faults::default()) - l(&weak)) - 0.2 * p.K_beta * 0.01).abs() < 1e-9);
}

fn noisy(seed: u64) -> PlantConfig {
    PlantConfig {
        trim_speed: 10.0,
        turbulence_w20: 7.6,
        sensor_noise: 0.05,
        seed,
        ..PlantConfig::default()
    }
}

fn record(mut p: Plant, n: usize) -> Vec<u64> {
    let mut out = Vec::new();
    for k in 0..n {
        p.controls.lat = if k % 50 < 25 { 0.01 } else { -0.01 };
        p.step(0.02).expect("step");
        out.extend(p.outputs().sensed.iter().map(|v| v.to_bits()));
    }
    out
}

#[test]
fn same_seed_same_bits_other_seed_other_noise() {
    let a = record(plant(noisy(3)), 200);
    let b = record(plant(noisy(3)), 200);
    let c = record(plant(noisy(4)), 200);
    assert_eq!(a, b);
    assert_ne!(a, c);
}

#[test]
fn a_serialized_plant_continues_bit_for_bit() {
    let mut p = plant(noisy(11));
    for _ in 0..50 {
        p.step(0.02).expect("step");
    }
    // bincode, as the FMU serializes its state: f64 as their bits.
    let bytes = bincode::serialize(&p).expect("serialize");
    let copy: Plant = bincode::deserialize(&bytes).expect("deserialize");
    assert_eq!(record(p, 100), record(copy, 100));
}

#[test]
fn cutting_a_span_into_other_communication_steps_keeps_the_state() {
    // Calm and noise-free: one 0.02 s step and five 0.004 s steps integrate the same five
    // RK4 steps; a step that is not a multiple of the integration step (0.007 s, two RK4
    // steps of 0.0035 s) stays within RK4 accuracy of a fine reference.
    let mut coarse = at(10.0);
    let mut fine = at(10.0);
    for p in [&mut coarse, &mut fine] {
        p.controls.lat = 0.01;
    }
    coarse.step(0.02).expect("step");
    for _ in 0..5 {
        fine.step(0.004).expect("step");
    }
    assert_eq!(coarse.state(), fine.state());
    // A master's step of (n+1) h - n h is h up to rounding and must not add a substep.
    let mut rounded = at(10.0);
    rounded.controls.lat = 0.01;
    rounded.step(26.0 * 0.02 - 25.0 * 0.02).expect("step");
    for (a, b) in rounded.state().iter().zip(coarse.state()) {
        assert!((a - b).abs() <= 1e-13 * (1.0 + b.abs()), "{a} vs {b}");
    }
    let mut odd = at(10.0);
    let mut reference = plant(PlantConfig {
        trim_speed: 10.0,
        integration_step: 0.0005,
        ..PlantConfig::default()
    });
    for p in [&mut odd, &mut reference] {
        p.controls.lat = 0.01;
        for _ in 0..100 {
            p.step(0.007).expect("step");
        }
    }
    for i in [U, V, W, P, Q, R, PHI, THETA, A1, B1] {
        let (a, b) = (odd.state()[i], reference.state()[i]);
        assert!(
            (a - b).abs() < 1e-6 * (1.0 + b.abs()),
            "{}: {a} vs {b}",
            STATE_NAMES[i]
        );
    }
}

#[test]
fn a_step_that_cannot_continue_leaves_the_plant_unchanged() {
    let mut p = at(0.0);
    p.controls.lon = 0.3;
    p.controls.lat = -0.035;
    let mut last;
    let err = loop {
        last = p.clone();
        if let Err(e) = p.step(0.02) {
            break e;
        }
        assert!(
            p.time() < 5.0,
            "full back cyclic should reach the singularity"
        );
    };
    assert!(err.to_string().contains("Euler"), "{err}");
    assert_eq!(p.state(), last.state());
    assert_eq!(p.time(), last.time());
}

/// A cyclic delay of 0.1 s shifts the response by 0.1 s and changes nothing else: the
/// delayed flight at t + 0.1 is the undelayed one at t (within rounding of the time grid).
#[test]
fn a_cyclic_delay_shifts_the_response_by_the_delay() {
    let fly = |delay: f64| -> Vec<[f64; 2]> {
        let mut p = at(0.0);
        p.cyclic_delay.delay = [delay, delay];
        let mut out = Vec::new();
        for k in 0..100 {
            let t = k as f64 * 0.02;
            p.controls.lat = if t >= 0.5 { 0.01 } else { 0.0 };
            p.controls.lon = if t >= 0.7 { -0.01 } else { 0.0 };
            p.step(0.02).expect("step");
            out.push([p.state()[B1], p.state()[A1]]);
        }
        out
    };
    let (plain, delayed) = (fly(0.0), fly(0.1));
    for k in 0..95 {
        for axis in 0..2 {
            let (a, b) = (plain[k][axis], delayed[k + 5][axis]);
            assert!(
                (a - b).abs() <= 1e-12 * a.abs().max(1e-6),
                "step {k}: {a} vs {b}"
            );
        }
    }
    // And before the delayed step arrives (0.6 s), the disc has not moved from trim.
    let moved = (delayed[28][0] - delayed[0][0]).abs();
    assert!(moved < 1e-12, "{moved}");
}
