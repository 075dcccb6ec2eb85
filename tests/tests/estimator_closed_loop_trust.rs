//! What the estimator's `.ok` and `.ci95` claim in the closed loop, in CI (the full table is
//! `robustness-eval --only flights`): the shipped NN-RFC flies closed-loop-eval's 10° steps and
//! doublets at hover and 20 m/s, calm and noisy, with the injected excitation, the estimator
//! at its defaults. On the steps from 3 s on where a derivative is `.ok`, it is more than 40%
//! off the derivative in effect on at most 2% of them (issue 12's goal), and in calm air its
//! interval holds that derivative on at least 90%. In noisy air the full table reports
//! coverage without asserting it: pooled over its flights with the excitation it is
//! 91.3-100% in the last run (M_a1 91.3%), and without the excitation A_lon (84.0%) and
//! B_lat (89.6%) are under the 90% goal (the README says so).

use evaluation::closed_loop_cases::{Extras, VARIANTS, attitude_case};
use evaluation::robustness::{OkTally, estimate_signals, fly, ok_steps};

const JUDGED: [&str; 6] = ["B_lat", "A_lon", "L_b1", "M_a1", "A_a1", "B_b1"];

#[test]
fn closed_loop_ok_steps_are_rarely_wrong_and_calm_intervals_cover() {
    let ssp = testbed_tests::cosim::ssp_path("closed_loop.ssp");
    let record = estimate_signals(&JUDGED);
    let cases: Vec<(f64, bool)> = [0.0, 20.0]
        .into_iter()
        .flat_map(|speed| [false, true].map(|noisy| (speed, noisy)))
        .collect();
    let flights = evaluation::parallel::map(&cases, |&(speed, noisy)| {
        let extras = Extras {
            record: record.clone(),
            ..Extras::default()
        };
        let flight = fly(
            &ssp,
            &attitude_case(speed, 10.0, noisy),
            &VARIANTS[3],
            &extras,
            None,
        )
        .expect("the closed-loop flight");
        let tallies: Vec<OkTally> = JUDGED
            .iter()
            .map(|d| {
                ok_steps(
                    &flight.table,
                    &format!("estimator.{d}"),
                    &format!("heli.truth.{d}"),
                    3.0,
                )
                .expect("recorded")
                .tally
            })
            .collect();
        (speed, noisy, tallies)
    });
    let mut ok_anywhere = [0usize; JUDGED.len()];
    for (speed, noisy, tallies) in flights {
        for (k, t) in tallies.iter().enumerate() {
            let at = format!(
                "{speed} m/s {} {}",
                if noisy { "noisy" } else { "calm" },
                JUDGED[k]
            );
            ok_anywhere[k] += t.ok;
            if t.ok == 0 {
                continue;
            }
            let share = |n: usize| 100.0 * n as f64 / t.ok as f64;
            assert!(
                share(t.false_ok) <= 2.0,
                "{at}: more than 40% off on {:.1}% of {} .ok steps",
                share(t.false_ok),
                t.ok
            );
            if !noisy {
                assert!(
                    share(t.covered) >= 90.0,
                    "{at}: coverage {:.1}% of {} .ok steps",
                    share(t.covered),
                    t.ok
                );
            }
        }
    }
    // With the excitation every judged derivative is identified somewhere: the goals above
    // are not met by an estimator that is never `.ok`.
    for (k, n) in ok_anywhere.iter().enumerate() {
        assert!(*n > 0, "{} never .ok", JUDGED[k]);
    }
}
