//! A pure transport delay on the cyclic inputs at the plant (a latency fault, and the
//! element the time-delay margin of a closed loop is measured with): the rotor sees the
//! cyclic perturbation commanded `delay` seconds earlier. Co-Simulation only.
//!
//! The inputs are held over each communication step, so the delayed input at time τ is the
//! value of the latest step that started at or before τ − delay; the plant samples it at the
//! start of each integration substep, which gives the delay the resolution of the
//! integration step (4 ms by default).

use serde::{Deserialize, Serialize};

/// Steps of input history kept: a delay of up to [`MAX_DELAY`] at steps down to
/// `MAX_DELAY / HISTORY` (2 ms).
pub const HISTORY: usize = 256;
/// The longest delay (s).
pub const MAX_DELAY: f64 = 0.5;

/// The cyclic inputs of the last steps, newest last, and the delay of each.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CyclicDelay {
    /// Delay of [δ_lon, δ_lat] (s, 0 to [`MAX_DELAY`]).
    pub delay: [f64; 2],
    /// (step start time, [δ_lon, δ_lat]) in a ring of [`HISTORY`] entries.
    history: Vec<(f64, [f64; 2])>,
    /// Index of the oldest entry.
    head: usize,
}

impl Default for CyclicDelay {
    fn default() -> Self {
        Self {
            delay: [0.0; 2],
            history: Vec::with_capacity(HISTORY),
            head: 0,
        }
    }
}

impl CyclicDelay {
    /// Whether any delay is in force.
    pub fn active(&self) -> bool {
        self.delay.iter().any(|d| *d > 0.0)
    }

    /// Records the cyclic applied from `time` on (called at the start of each step).
    pub fn record(&mut self, time: f64, cyclic: [f64; 2]) {
        if self.history.len() < HISTORY {
            self.history.push((time, cyclic));
        } else {
            self.history[self.head] = (time, cyclic);
            self.head = (self.head + 1) % HISTORY;
        }
    }

    /// The k-th oldest entry.
    fn entry(&self, k: usize) -> (f64, [f64; 2]) {
        self.history[(self.head + k) % self.history.len()]
    }

    /// The delayed [δ_lon, δ_lat] the rotor sees at `time`, where `now` is the cyclic
    /// commanded now: 0 (trim) before the first recorded step, the oldest kept value when
    /// the history does not reach back far enough.
    pub fn at(&self, time: f64, now: [f64; 2]) -> [f64; 2] {
        let mut out = now;
        for (axis, &d) in self.delay.iter().enumerate() {
            if d <= 0.0 {
                continue;
            }
            let wanted = time - d;
            // Newest entry that started at or before `wanted` (1e-12 s: rounding of t0 + n h).
            let found = (0..self.history.len())
                .rev()
                .map(|k| self.entry(k))
                .find(|(t, _)| *t <= wanted + 1e-12);
            out[axis] = match found {
                Some((_, v)) => v[axis],
                None if self.history.len() < HISTORY => 0.0,
                None => self.entry(0).1[axis],
            };
        }
        out
    }

    /// Whether the history is consistent (a state read back from a serialized blob).
    pub fn check(&self) -> Result<(), String> {
        let delays_ok = self.delay.iter().all(|d| (0.0..=MAX_DELAY).contains(d));
        let ring_ok = self.history.len() <= HISTORY
            && (self.history.is_empty() || self.head < self.history.len());
        if delays_ok && ring_ok {
            Ok(())
        } else {
            Err(format!(
                "cyclic delay {:?} with {} history entries, head {}",
                self.delay,
                self.history.len(),
                self.head
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rotor_sees_the_input_of_one_delay_earlier() {
        let mut d = CyclicDelay {
            delay: [0.05, 0.0],
            ..CyclicDelay::default()
        };
        for k in 0..10 {
            d.record(k as f64 * 0.02, [k as f64, -(k as f64)]);
        }
        let now = [9.0, -9.0];
        // At t = 0.18 + 0.004: lon from 0.134 → the step of 0.12 (k = 6); lat undelayed.
        assert_eq!(d.at(0.184, now), [6.0, -9.0]);
        // Exactly one step and a half back lands on the step start at or before.
        assert_eq!(d.at(0.19, now), [7.0, -9.0]);
        // Before the first step: trim.
        let mut e = CyclicDelay {
            delay: [0.1, 0.1],
            ..CyclicDelay::default()
        };
        e.record(0.0, [1.0, 1.0]);
        assert_eq!(e.at(0.05, [1.0, 1.0]), [0.0, 0.0]);
        assert_eq!(e.at(0.1, [1.0, 1.0]), [1.0, 1.0]);
    }

    #[test]
    fn no_delay_is_the_input_itself() {
        let d = CyclicDelay::default();
        assert!(!d.active());
        assert_eq!(d.at(3.0, [0.25, -0.5]), [0.25, -0.5]);
    }
}
