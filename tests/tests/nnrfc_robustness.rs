//! The shipped controller's robustness in CI, at hover and 20 m/s (the full tables are
//! `robustness-eval`): the specifications of the loop with the adaptive element in it by the
//! broken-loop sweep through cosim; and the margins by simulation (gain 0.5 and 2 and a
//! 100 ms delay at each actuator and both held, a gain of 4 lost, so the judge can tell; a
//! gain of 2 held with the derivatives frozen at a priori, where no estimate makes up for
//! it).

use evaluation::cosim::run_master;
use evaluation::loop_metrics::Axis;
use evaluation::loop_sweep::{FREQUENCIES, loop_transfer, margins, scenario_with};
use evaluation::sim_margins::{self, Actuator, Flown, Perturbation};
use testbed_tests::workspace_root;

fn closed_loop_ssp() -> std::path::PathBuf {
    testbed_tests::cosim::ssp_path("closed_loop.ssp")
}

#[test]
fn the_shipped_loop_meets_the_specifications_by_the_broken_loop_sweep_at_hover() {
    // The controller as users fly it (estimates and adaptation on, the estimator running),
    // one loop broken at a time at its actuator: the measure that the simulations below
    // confirm (a gain of 2 at the pitch actuator, 6.3 dB measured, holds; 2.6 is lost).
    let ssp = closed_loop_ssp();
    let dir = workspace_root().join("scenarios");
    for axis in [Axis::Roll, Axis::Pitch] {
        let points: Vec<_> = FREQUENCIES
            .iter()
            .map(|&w| {
                let run = run_master(&ssp, &scenario_with(0.0, axis, w, &[]), &dir).expect("run");
                (w, loop_transfer(&run.table, axis, w).expect("recorded"))
            })
            .collect();
        let m = margins(&points);
        assert!(
            m.gain_margin_db.is_none_or(|g| g >= 6.0)
                && m.phase_margin.is_some_and(|p| p >= 45.0)
                && m.crossover.is_some_and(|w| w <= 10.0),
            "{axis:?}: {m:?}"
        );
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
        // what is left is the loop's own margin, the sweep's (roll 10 dB, pitch 6.3-6.8 dB).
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
