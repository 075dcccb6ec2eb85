//! Signals that would silently override each other: two in set mode on one target that are
//! active at the same time (the later in the file would win). Faults count as set signals
//! from their time on; faults on one target at different times are a sequence (a fault and
//! its recovery), applied in time order, and conflict only when they share a time.

use super::signal::{EDGE_TOLERANCE, Mode, Origin, Shape, Signal};
use crate::show::number;

/// The first pair of set-mode signals on one target whose activity overlaps, as a message
/// naming both; `None` if there is none.
pub fn overlapping_sets(signals: &[Signal]) -> Option<String> {
    let sets: Vec<&Signal> = signals.iter().filter(|s| s.mode == Mode::Set).collect();
    for (i, a) in sets.iter().enumerate() {
        for b in &sets[i + 1..] {
            if a.target != b.target || sequential_faults(a, b) {
                continue;
            }
            let ((a0, a1), (b0, b1)) = (a.active(), b.active());
            let (from, until) = (a0.max(b0), a1.min(b1));
            if from < until - EDGE_TOLERANCE {
                let when = match (from.is_finite(), until.is_finite()) {
                    (false, false) => "throughout the run".to_owned(),
                    (true, false) => format!("from t = {} s on", number(from)),
                    (false, true) => format!("until t = {} s", number(until)),
                    (true, true) => {
                        format!("from t = {} s to {} s", number(from), number(until))
                    }
                };
                // Signals come before faults, each in file order: a is the earlier.
                return Some(format!(
                    "{} and {} both set {} {when}: the later would silently win; give one of them mode = \"add\", or let their windows not meet",
                    a.origin, b.origin, a.target
                ));
            }
        }
    }
    None
}

/// Two faults on one target at different times: the later replaces the earlier.
fn sequential_faults(a: &Signal, b: &Signal) -> bool {
    match (&a.origin, &b.origin, &a.shape, &b.shape) {
        (
            Origin::Fault(_),
            Origin::Fault(_),
            Shape::Step { start: ta, .. },
            Shape::Step { start: tb, .. },
        ) => (ta - tb).abs() > EDGE_TOLERANCE,
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(n: usize, shape: Shape) -> Signal {
        Signal {
            target: "x".into(),
            mode: Mode::Set,
            shape,
            end: None,
            origin: Origin::Signal(n),
        }
    }

    #[test]
    fn windows_that_meet_conflict_and_windows_apart_do_not() {
        let pulse = |n, start| {
            set(
                n,
                Shape::Doublet {
                    start,
                    amplitude: 1.0,
                    duration: 0.5,
                    period: None,
                },
            )
        };
        assert_eq!(overlapping_sets(&[pulse(1, 0.0), pulse(2, 1.0)]), None);
        let m = overlapping_sets(&[pulse(1, 0.0), pulse(2, 0.5)]).expect("overlap");
        assert!(
            m.starts_with("signal 1 and signal 2 both set x from t = 0.5 s to 1 s"),
            "{m}"
        );
        let fault = |n, start| Signal {
            end: None,
            origin: Origin::Fault(n),
            ..set(
                n,
                Shape::Step {
                    start,
                    value: 0.5,
                    initial: None,
                },
            )
        };
        // A fault and its recovery on one target are a sequence; two at one time conflict.
        assert_eq!(overlapping_sets(&[fault(1, 20.0), fault(2, 30.0)]), None);
        assert!(overlapping_sets(&[fault(1, 20.0), fault(2, 20.0)]).is_some());
        let always = set(3, Shape::Constant { value: 1.0 });
        let m = overlapping_sets(&[always.clone(), always]).expect("overlap");
        assert!(m.contains("throughout the run"), "{m}");
    }
}
