//! The reduced trust evaluation CI runs (the full table is `estimator-trust`): the FMU's
//! defaults, unchanged between conditions, on the in-turn flights (3211s on the lateral
//! cyclic, the longitudinal cyclic and the collective, one after another) at hover and
//! 20 m/s, ideal and noisy (one seed): every judged derivative meets the accuracy goals,
//! its `.ci95` holds the plant's reference on at least 90% of its `.ok` steps and it is more
//! than 40% off on at most 2% of them. A derivative never `.ok` on a flight claims nothing
//! there and passes the interval goals; it must be `.ok` somewhere in the ideal flights.

use evaluation::estimation::Case;
use evaluation::trust::{Judgement, fly, judge_all};

/// The conditions CI flies: (speed m/s, condition index of estimator-trust's seeds).
const CONDITIONS: [(f64, u64); 2] = [(0.0, 0), (20.0, 2)];

/// Issue 12's interval goals on a derivative's `.ok` steps, where it had any: its interval
/// holds the plant's reference on at least 90% of them, and it is more than 40% off on at
/// most 2%.
fn assert_interval_goals(at: &str, j: &Judgement) {
    if let Some(coverage) = j.coverage {
        assert!(coverage >= 90.0, "{at}: coverage {coverage:.1}%");
    }
    if let Some(false_ok) = j.false_ok {
        assert!(false_ok <= 2.0, "{at}: false .ok on {false_ok:.1}%");
    }
}

#[test]
fn the_shipped_default_means_what_its_interval_and_ok_say() {
    let shipped = fmu_estimator::fmu::default_config().expect("the FMU's defaults");
    let cases: Vec<(f64, u64, Case)> = CONDITIONS
        .iter()
        .flat_map(|&(speed, c)| [Case::Ideal, Case::Noisy].map(|case| (speed, c, case)))
        .collect();
    let judged = evaluation::parallel::map(&cases, |&(speed, condition, case)| {
        let data = fly(speed, case, condition).expect("the flight");
        (speed, case, judge_all(&data, &shipped).expect("the replay"))
    });
    for (speed, case, judgements) in judged {
        for (name, judgement) in judgements {
            let at = format!("{speed} m/s {} {name}", case.name());
            let j = judgement.unwrap_or_else(|| panic!("{at}: not scored"));
            match case {
                // Goals of issue 12: ideal >= 90% of steps within 5%, noisy >= 60% within
                // 40%, from 3 s after the derivative's own manoeuvre.
                Case::Ideal => {
                    assert!(j.within_5 >= 90.0, "{at}: {:.1}% within 5%", j.within_5);
                    assert!(j.ok_share > 0.0, "{at}: never .ok");
                }
                Case::Noisy => {
                    assert!(j.within_40 >= 60.0, "{at}: {:.1}% within 40%", j.within_40)
                }
            }
            assert_interval_goals(&at, &j);
        }
    }
}

#[test]
fn the_noise_correction_holds_its_estimates_with_the_narrowest_windows_correction() {
    // With noise_correction on (a setting, off by default), A_lon and B_lat are corrected
    // for the flapping angles' sensor noise; once their manoeuvre has left the window they
    // are held with the correction of the narrowest window that qualified, not of the last
    // (the window the manoeuvre was leaving, whose correction is the largest: B_lat was then
    // held 6% off in noisy air at 10 and 20 m/s, within 5% on 1.4% and 2.3% of the scored
    // steps). On the noisy flights CI flies they stay within 5% on at least 90% of them
    // (measured 98.9-100%; A_lon at 10 m/s, not flown here, is held 7% high, as its `.ok`
    // claims were), and their intervals keep the goals.
    let mut corrected = fmu_estimator::fmu::default_config().expect("the FMU's defaults");
    corrected.variant.noise_correction = true;
    let judged = evaluation::parallel::map(&CONDITIONS, |&(speed, condition)| {
        let data = fly(speed, Case::Noisy, condition).expect("the flight");
        (speed, judge_all(&data, &corrected).expect("the replay"))
    });
    for (speed, judgements) in judged {
        for (name, judgement) in judgements {
            if !fmu_estimator::estimator::NOISE_CORRECTED.contains(&name) {
                continue;
            }
            let at = format!("{speed} m/s noisy {name}");
            let j = judgement.unwrap_or_else(|| panic!("{at}: not scored"));
            assert!(j.within_5 >= 90.0, "{at}: {:.1}% within 5%", j.within_5);
            assert_interval_goals(&at, &j);
        }
    }
}
