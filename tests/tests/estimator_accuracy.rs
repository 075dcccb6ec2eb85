//! The reduced accuracy evaluation CI runs (the full table is `estimator-eval`): at hover and
//! 20 m/s, ideal and noisy, the adaptive mode (MDM, window 150) against the goals on
//! the rotor and flapping derivatives and Z_col, and against the thesis mode (the study's
//! algorithm as reproduced) on the same flights: in ideal air it may lose a few points to the
//! thesis mode, which is within 5% on A_lon, B_lat and Z_col at nearly every step; in noisy
//! air it must do better. And the evaluation is reproducible bit for bit.

use evaluation::estimation::{
    Case, FLIGHTS, Row, SPEEDS, Setting, evaluate_flight, replay, simulate,
};
use fmu_estimator::{Method, Mode};

const GOALS: [&str; 7] = ["L_b1", "M_a1", "A_a1", "A_lon", "B_b1", "B_lat", "Z_col"];

fn rows(speed: usize, case: Case, settings: &[Setting]) -> Vec<Row> {
    let flights: Vec<usize> = (0..FLIGHTS.len()).collect();
    // One flight per core: the thesis mode in noisy air costs about 15 ms a step.
    evaluation::parallel::map(&flights, |&f| {
        let data = simulate(speed, case, f).expect("the flight");
        evaluate_flight(&data, case, SPEEDS[speed], &FLIGHTS[f], settings)
            .expect("replays")
            .into_iter()
            .flat_map(|(r, _)| r)
            .collect::<Vec<Row>>()
    })
    .into_iter()
    .flatten()
    .collect()
}

const ADAPTIVE: Setting = Setting {
    mode: Mode::Adaptive,
    method: Method::ModifiedDelta,
    window: 150,
};
const THESIS: Setting = Setting {
    mode: Mode::Thesis,
    method: Method::ModifiedDelta,
    window: 150,
};

#[test]
fn the_adaptive_mode_meets_the_goals_at_hover_and_20_m_s() {
    for speed in [0, 2] {
        for case in [Case::Ideal, Case::Noisy] {
            let rows = rows(speed, case, &[ADAPTIVE, THESIS]);
            for d in GOALS {
                let get = |s: &Setting| {
                    rows.iter()
                        .find(|r| r.derivative == d && r.setting == *s)
                        .unwrap_or_else(|| panic!("{d} not scored"))
                        .score
                };
                let (a, t) = (get(&ADAPTIVE), get(&THESIS));
                let at = format!("{} {} m/s {d}", case.name(), SPEEDS[speed]);
                match case {
                    Case::Ideal => {
                        assert!(a.within_5 >= 90.0, "{at}: {:.0}% within 5%", a.within_5);
                        // The adaptive mode's excitation gate and phased training cost it up
                        // to 4 points at the start of a manoeuvre (measured); more is a loss.
                        assert!(
                            a.within_5 + 5.0 >= t.within_5,
                            "{at}: {:.0}% within 5%, the thesis mode {:.0}%",
                            a.within_5,
                            t.within_5
                        );
                    }
                    Case::Noisy => {
                        assert!(a.within_40 >= 60.0, "{at}: {:.0}% within 40%", a.within_40);
                        assert!(
                            a.within_40 > t.within_40,
                            "{at}: the thesis mode does as well in noise ({:.0}%)",
                            t.within_40
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn a_replay_is_the_same_bit_for_bit() {
    let data = simulate(1, Case::Noisy, 1).expect("the flight");
    let config = ADAPTIVE.config();
    let (a, b) = (
        replay(&data, &config).expect("replay"),
        replay(&data, &config).expect("replay"),
    );
    for (x, y) in a.iter().zip(&b) {
        for (p, q) in x.iter().zip(y) {
            assert_eq!(
                (p.value.to_bits(), p.ci95.to_bits()),
                (q.value.to_bits(), q.ci95.to_bits())
            );
        }
    }
    let again = simulate(1, Case::Noisy, 1).expect("the flight");
    assert!(data.samples.iter().zip(&again.samples).all(|(p, q)| {
        p.0.iter()
            .zip(&q.0)
            .all(|(x, y)| x.to_bits() == y.to_bits())
            && p.1
                .iter()
                .zip(&q.1)
                .all(|(x, y)| x.to_bits() == y.to_bits())
    }));
}
