//! The reduced accuracy evaluation CI runs (the full table is `estimator-eval`): at hover and
//! 20 m/s, ideal and noisy, the adaptive mode (MDM, window 150) against the goals on
//! the rotor and flapping derivatives and Z_col, and against the thesis mode on the same
//! flights; and the evaluation is reproducible bit for bit.

use evaluation::estimation::{
    Case, FLIGHTS, Row, SPEEDS, Setting, evaluate_flight, replay, simulate,
};
use fmu_estimator::{Method, Mode};

const GOALS: [&str; 7] = ["L_b1", "M_a1", "A_a1", "A_lon", "B_b1", "B_lat", "Z_col"];

fn rows(speed: usize, case: Case, settings: &[Setting]) -> Vec<Row> {
    let mut all = Vec::new();
    for (f, flight) in FLIGHTS.iter().enumerate() {
        let data = simulate(speed, case, f).expect("the flight");
        for (r, _) in
            evaluate_flight(&data, case, SPEEDS[speed], flight, settings).expect("replays")
        {
            all.extend(r);
        }
    }
    all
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
            let settings = if case == Case::Ideal {
                vec![ADAPTIVE, THESIS]
            } else {
                vec![ADAPTIVE]
            };
            let rows = rows(speed, case, &settings);
            for d in GOALS {
                let get = |s: &Setting| {
                    rows.iter()
                        .find(|r| r.derivative == d && r.setting == *s)
                        .unwrap_or_else(|| panic!("{d} not scored"))
                        .score
                };
                let a = get(&ADAPTIVE);
                let at = format!("{} {} m/s {d}", case.name(), SPEEDS[speed]);
                match case {
                    Case::Ideal => {
                        assert!(a.within_5 >= 90.0, "{at}: {:.0}% within 5%", a.within_5);
                        let t = get(&THESIS);
                        assert!(
                            a.within_5 > t.within_5,
                            "{at}: the thesis mode does as well"
                        );
                    }
                    Case::Noisy => {
                        assert!(a.within_40 >= 60.0, "{at}: {:.0}% within 40%", a.within_40);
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
