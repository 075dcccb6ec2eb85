//! What the estimator's `.ok` and `.ci95` claim in the closed loop, in CI (the full table is
//! `robustness-eval --only flights`): the shipped NN-RFC flies closed-loop-eval's 10° steps and
//! doublets at hover and 20 m/s, calm and noisy, with the injected excitation, and at 20 m/s
//! in noisy air without it, the estimator at its defaults. On the steps from 3 s on where a
//! derivative is `.ok`, it is more than 40% off the derivative in effect on at most 2% of
//! them (issue 12's goal); in calm air its interval holds that derivative on at least 90% of
//! them in every flight, and in noisy air on at least 90% pooled over the noisy flights
//! per kind, with and without the excitation (the goal is per kind of flight: one 40 s
//! flight can hold a few dozen `.ok` steps). The noisy flight without excitation is where
//! the intervals without the errors-in-variables allowance missed: A_lon held on 269 of its
//! 349 `.ok` steps there (77.1%), 344 with the allowance (98.6%); over the full table's
//! flights 84.0% and 92.7%.

use evaluation::closed_loop_cases::{Extras, VARIANTS, attitude_case};
use evaluation::robustness::{OkTally, estimate_signals, fly, ok_steps};

const JUDGED: [&str; 6] = ["B_lat", "A_lon", "L_b1", "M_a1", "A_a1", "B_b1"];

/// Fewest pooled `.ok` steps a noisy-air coverage is judged on.
const FEWEST_POOLED: usize = 20;

#[test]
fn closed_loop_ok_steps_are_rarely_wrong_and_intervals_cover() {
    let ssp = testbed_tests::cosim::ssp_path("closed_loop.ssp");
    let record = estimate_signals(&JUDGED);
    // (speed m/s, noisy, excitation)
    let mut cases: Vec<(f64, bool, bool)> = [0.0, 20.0]
        .into_iter()
        .flat_map(|speed| [false, true].map(|noisy| (speed, noisy, true)))
        .collect();
    cases.push((20.0, true, false));
    let flights = evaluation::parallel::map(&cases, |&(speed, noisy, excitation)| {
        let extras = Extras {
            record: record.clone(),
            no_excitation: !excitation,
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
        (speed, noisy, excitation, tallies)
    });
    let mut ok_anywhere = [0usize; JUDGED.len()];
    // Pooled per kind of noisy flight: [with the excitation, without it].
    let mut noisy_pooled = [[(0usize, 0usize); JUDGED.len()]; 2];
    for (speed, noisy, excitation, tallies) in flights {
        for (k, t) in tallies.iter().enumerate() {
            let at = format!(
                "{speed} m/s {}{} {}",
                if noisy { "noisy" } else { "calm" },
                if excitation {
                    ""
                } else {
                    " without excitation"
                },
                JUDGED[k]
            );
            if excitation {
                ok_anywhere[k] += t.ok;
            }
            if noisy {
                let pool = &mut noisy_pooled[usize::from(!excitation)][k];
                pool.0 += t.ok;
                pool.1 += t.covered;
            }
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
    for (kind, pools) in ["with", "without"].iter().zip(&noisy_pooled) {
        for (k, &(ok, covered)) in pools.iter().enumerate() {
            let share = 100.0 * covered as f64 / ok.max(1) as f64;
            if ok >= FEWEST_POOLED {
                assert!(
                    share >= 90.0,
                    "{} in noisy air {kind} the excitation: coverage {share:.1}% of {ok} .ok steps",
                    JUDGED[k]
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
