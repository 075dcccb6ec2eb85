//! The shipped controller's robustness in CI, at hover and 20 m/s (the trained gains at 10 and
//! 20 m/s; the full tables are `robustness-eval`): the specifications of the loop with the
//! adaptive element in it by the broken-loop sweep through cosim; the margins by simulation
//! (gain 0.5 and 2 and a 100 ms delay at each actuator and both held, a gain of 4 lost, so
//! the judge can tell; a gain of 2 held with the derivatives frozen at a priori, where no
//! estimate makes up for it); a gain of 2 and a 100 ms delay at the lateral actuator held
//! from states trained in turbulence without excitation; and two trained states (after
//! flights as users fly them) by the linear analysis.

use evaluation::cosim::run_master;
use evaluation::loop_metrics::Axis;
use evaluation::loop_sweep::{FREQUENCIES, loop_transfer, margins, scenario_with};
use evaluation::parallel;
use evaluation::robustness::linear::{self, LinearCase};
use evaluation::robustness::trained_margins;
use evaluation::sim_margins::{self, Actuator, Flown, Perturbation};
use testbed_tests::workspace_root;

fn closed_loop_ssp() -> std::path::PathBuf {
    testbed_tests::cosim::ssp_path("closed_loop.ssp")
}

#[test]
fn the_shipped_loop_meets_the_specifications_by_the_sweep_and_the_linear_analysis_agrees() {
    // The controller as users fly it (estimates and adaptation on, the estimator running),
    // one loop broken at a time at its actuator, at hover and 20 m/s: the measure that the
    // simulations below confirm (a gain of 2 at the pitch actuator, 6.8-7.1 dB measured, holds).
    let ssp = closed_loop_ssp();
    let dir = workspace_root().join("scenarios");
    let speeds = [0.0, 20.0];
    let jobs: Vec<(f64, Axis, f64)> = speeds
        .iter()
        .flat_map(|&v| [Axis::Roll, Axis::Pitch].map(|a| (v, a)))
        .flat_map(|(v, a)| FREQUENCIES.map(|w| (v, a, w)))
        .collect();
    let points = parallel::map(&jobs, |&(v, axis, w)| {
        let run = run_master(&ssp, &scenario_with(v, axis, w, &[]), &dir).expect("run");
        loop_transfer(&run.table, axis, w).expect("recorded")
    });
    // The linear analysis of the same loops at trim with zero weights (adaptive_loop.py,
    // discrete time as cosim steps it) beside each sweep.
    let cases: Vec<LinearCase> = speeds
        .iter()
        .map(|&speed| LinearCase {
            label: format!("trim {speed} m/s"),
            speed,
            snapshot: None,
            plant: Default::default(),
            controller: Default::default(),
        })
        .collect();
    let work = tempfile::tempdir().expect("work dir");
    let linear = linear::analyse(&cases, work.path()).expect("adaptive_loop.py");
    for (k, chunk) in points.chunks(FREQUENCIES.len()).enumerate() {
        let (speed, axis, _) = jobs[k * FREQUENCIES.len()];
        let measured: Vec<_> = FREQUENCIES
            .iter()
            .copied()
            .zip(chunk.iter().copied())
            .collect();
        let m = margins(&measured);
        assert!(m.meets_specs(), "{speed} m/s {axis:?}: {m:?}");
        let r = &linear[speeds.iter().position(|&v| v == speed).expect("speed")];
        let l = match axis {
            Axis::Roll => &r.roll,
            Axis::Pitch => &r.pitch,
        };
        assert!(l.meets(), "linear {speed} m/s {axis:?}: {l:?}");
        // Agreement within what the linear model leaves out (the network's slope at the
        // weights the sweep trains, the estimator, the sweep's fit). The gain margin is the
        // gain where the phase crosses -180 deg, and from 14 to 26 rad/s the roll loop's
        // phase stays within about 10 deg of it: the two may read it at different crossings
        // (20 m/s roll with the earlier 35 rad/s low-pass: the sweep 9.5 dB at 24 rad/s, the
        // linear analysis 11.5 dB at 16 rad/s, where its gain at 24 rad/s is -12 dB). Measured
        // with the shipped 30 rad/s: 0.5-1.7 dB, 1.1-2.3 deg and 1-5% (with 35: 0.5-2.0 dB,
        // 1.2-2.3 deg and 1-6%) at these speeds and axes on the 23-point grid.
        let (gm, pm, wc) = (
            m.gain_margin_db.expect("sweep GM"),
            m.phase_margin.expect("sweep PM"),
            m.crossover.expect("sweep crossover"),
        );
        let close = (l.gain_margin_db.expect("linear GM") - gm).abs() <= 2.5
            && (l.phase_margin_deg.expect("linear PM") - pm).abs() <= 5.0
            && (l.crossover_rad_s.expect("linear crossover") / wc - 1.0).abs() <= 0.1;
        assert!(close, "{speed} m/s {axis:?}: sweep {m:?}, linear {l:?}");
    }
}

#[test]
fn the_shipped_loop_holds_half_and_twice_the_gain_and_100_ms_at_every_actuator() {
    let ssp = closed_loop_ssp();
    let dir = workspace_root().join("scenarios");
    let shipped = Flown::shipped();
    for speed in [0.0, 20.0] {
        for actuator in [Actuator::Lateral, Actuator::Longitudinal, Actuator::Both] {
            for p in [
                Perturbation::Gain(0.5),
                Perturbation::Gain(2.0),
                Perturbation::Delay(0.1),
            ] {
                let o = sim_margins::fly(&ssp, &dir, speed, &shipped, actuator, p).expect("run");
                assert!(o.held, "{speed} m/s {} {p:?}: {o:?}", actuator.name());
            }
        }
        // With the derivatives frozen at a priori the estimator cannot make up for a gain:
        // what is left is the loop's own margin, the sweep's (roll 10.7-10.9 dB, pitch 6.8-7.1 dB).
        let frozen = Flown::frozen_derivatives();
        for actuator in [Actuator::Lateral, Actuator::Longitudinal] {
            let o = sim_margins::fly(
                &ssp,
                &dir,
                speed,
                &frozen,
                actuator,
                Perturbation::Gain(2.0),
            )
            .expect("run");
            assert!(
                o.held,
                "{speed} m/s {} frozen, k = 2: {o:?}",
                actuator.name()
            );
        }
        // Four times the gain at both actuators is past the margin: the judge sees a loop
        // that no longer settles.
        let o = sim_margins::fly(
            &ssp,
            &dir,
            speed,
            &shipped,
            Actuator::Both,
            Perturbation::Gain(4.0),
        )
        .expect("run");
        assert!(!o.held, "{speed} m/s: k = 4 held: {o:?}");
    }
}

#[test]
fn a_doubled_lateral_control_power_is_held_from_states_trained_in_turbulence() {
    // The weakest states of robustness-eval's trained_gains.md: 40 s of the noisy 10 deg case
    // without the excitation (the network trained in turbulence, the estimator not `.ok` on
    // B_lat), then heli.eff_lat steps to 2 and the loop flies 20 s more. With the adaptive
    // output's low-pass at 35 rad/s this grew a 24 rad/s oscillation of the network's output
    // into a 10-11 deg RMS roll limit cycle at 20 m/s with seeds 2011 and 2013 and at 10 m/s
    // with 2011; at the shipped 30 rad/s it holds with all three. Each flight repeats bit for
    // bit.
    let ssp = closed_loop_ssp();
    let jobs: Vec<(f64, u64)> = [10.0, 20.0]
        .into_iter()
        .flat_map(|speed| [2011, 2012, 2013].map(|seed| (speed, seed)))
        .collect();
    let outcomes = parallel::map(&jobs, |&(speed, seed)| {
        trained_margins::fly_step(
            &ssp,
            speed,
            10.0,
            false,
            trained_margins::Step {
                actuator: Actuator::Lateral,
                perturbation: Perturbation::Gain(2.0),
            },
            Some(seed),
        )
        .expect("run")
    });
    for ((speed, seed), o) in jobs.iter().zip(&outcomes) {
        assert!(o.held(), "{speed} m/s seed {seed}, k = 2: {o:?}");
    }
}

#[test]
fn a_100_ms_delay_is_held_from_states_trained_in_turbulence_without_excitation() {
    // The delay goal from the states users reach: 40 s of the noisy 5 deg case at 20 m/s
    // without the excitation, then 100 ms of transport delay at the lateral actuator and
    // 20 s more. With seed 2011 the estimator was `.ok` on B_lat for about 2 s at 26.3
    // (truth 35.1, its interval +-6.1 not holding it); taking the estimate itself raised
    // the roll loop gain by a third for the rest of the flight and the delay was lost
    // (0.85 deg RMS sustained oscillation). Moved half its interval toward the larger
    // magnitude (29.3, interval_shift 0.5) the loop holds it with every seed.
    let ssp = closed_loop_ssp();
    let seeds = [2011, 2012, 2013];
    let outcomes = parallel::map(&seeds, |&seed| {
        let step = trained_margins::Step {
            actuator: Actuator::Lateral,
            perturbation: Perturbation::Delay(0.1),
        };
        trained_margins::fly_step(&ssp, 20.0, 5.0, false, step, Some(seed)).expect("run")
    });
    for (seed, o) in seeds.iter().zip(&outcomes) {
        assert!(o.held(), "seed {seed}, 100 ms: {o:?}");
    }
}

#[test]
fn trained_states_meet_the_specifications_by_the_linear_analysis() {
    // Users fly the controller after it has learnt: the state nnrfc is in at the end of a
    // flight (the network trained, the estimates as the closed-loop data gave them, a fault
    // in effect since 20 s), analysed with its update law in the loop. Two of the trained
    // states robustness-eval sweeps, flown as users fly (no square-wave excitation): the
    // lateral effectiveness fault at hover and the calm 10 deg steps at 20 m/s, measured at
    // 48.6 deg / 10.8 dB (roll) and 49.8 deg / 7.2 dB (pitch) there.
    use evaluation::closed_loop_cases::{
        DURATION, Extras, Fault, VARIANTS, attitude_case, fault_cases, plant_at,
    };
    let ssp = closed_loop_ssp();
    let work = tempfile::tempdir().expect("work dir");
    let lateral = fault_cases()
        .into_iter()
        .find(|c| matches!(c.fault, Some(Fault::Input("eff_lat", _))))
        .expect("the lateral fault case");
    let mut cases = Vec::new();
    for (n, case) in [lateral, attitude_case(20.0, 10.0, false)]
        .iter()
        .enumerate()
    {
        let extras = Extras {
            no_excitation: true,
            stop: Some(DURATION + 0.1),
            ..Extras::default()
        };
        let stem = format!("trained{n}");
        let flight = evaluation::robustness::fly(
            &ssp,
            case,
            &VARIANTS[3],
            &extras,
            Some((&[DURATION], work.path(), &stem)),
        )
        .expect("flight");
        let (time, file) = flight
            .snapshots
            .first()
            .cloned()
            .expect("a snapshot at 40 s");
        let (speed, plant) = plant_at(case, time);
        cases.push(LinearCase {
            label: stem,
            speed,
            snapshot: Some(file),
            plant,
            controller: Default::default(),
        });
    }
    let results = linear::analyse(&cases, work.path()).expect("adaptive_loop.py");
    for (case, r) in cases.iter().zip(&results) {
        assert!(
            r.meets(),
            "{}: max Re {:?}, roll {:?}, pitch {:?}",
            case.label,
            r.max_real_eigenvalue,
            r.roll,
            r.pitch
        );
    }
}
