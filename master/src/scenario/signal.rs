//! Test signals: constant, step, doublet, 3211 multistep, sine sweep and tables.

use std::path::Path;

use serde::Deserialize;

/// Time tolerance of window edges (s): a communication point t = t0 + n h within this of an
/// edge counts as on it, so rounding of n h does not move a switch by a whole step.
pub const EDGE_TOLERANCE: f64 = 1e-9;

/// How a signal combines with what a connection (or the FMU's start value) delivers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Replace the delivered value while the signal is active.
    Set,
    /// Add to the delivered value while the signal is active.
    Add,
}

/// Frequency law of a sine sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Sweep {
    /// Frequency linear in time.
    Linear,
    /// Frequency exponential in time (constant time per octave).
    Exponential,
}

/// Interpolation of a table between its rows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Interpolation {
    /// Hold each row's value until the next row (zero-order hold).
    Hold,
    /// Linear between rows.
    Linear,
}

/// The form of a signal. Windowed shapes are active only inside their window.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum Shape {
    /// Always `value`.
    Constant {
        /// Value.
        value: f64,
    },
    /// `value` from `start` on; before, `initial` if given, else inactive.
    Step {
        /// Switch time (s).
        start: f64,
        /// Value after the switch.
        value: f64,
        /// Value before the switch.
        initial: Option<f64>,
    },
    /// +A for `duration`, then −A for `duration`.
    Doublet {
        /// Start (s).
        start: f64,
        /// Amplitude.
        amplitude: f64,
        /// Length of each half (s).
        duration: f64,
        /// Repeat every this many seconds from `start` on (a zero-mean pulse train), if set.
        period: Option<f64>,
    },
    /// +A for 3T, −A for 2T, +A for T, −A for T.
    Multistep3211 {
        /// Start (s).
        start: f64,
        /// Amplitude.
        amplitude: f64,
        /// T (s).
        unit_time: f64,
    },
    /// A sin(phase(τ)), τ = t − start ∈ [0, duration), frequency f0 → f1 (Hz).
    SineSweep {
        /// Start (s).
        start: f64,
        /// Amplitude.
        amplitude: f64,
        /// Length (s).
        duration: f64,
        /// Start frequency (Hz).
        f0: f64,
        /// End frequency (Hz).
        f1: f64,
        /// Frequency law.
        sweep: Sweep,
    },
    /// Rows of a CSV column; active from the first row, the last value held after the end.
    Table {
        /// Times (s), non-decreasing.
        times: Vec<f64>,
        /// Values.
        values: Vec<f64>,
        /// Interpolation.
        interpolation: Interpolation,
    },
}

/// Where a signal was declared: the n-th `[[signal]]` or `[[fault]]` (1-based).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Origin {
    /// `[[signal]]` number n.
    Signal(usize),
    /// `[[fault]]` number n.
    Fault(usize),
}

impl std::fmt::Display for Origin {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Signal(n) => write!(f, "signal {n}"),
            Self::Fault(n) => write!(f, "fault {n}"),
        }
    }
}

/// A signal on one target.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Signal {
    /// `component.variable` or a system connector name.
    pub target: String,
    /// Set or add.
    pub mode: Mode,
    /// Form.
    pub shape: Shape,
    /// The time (s) from which the signal is inactive whatever its kind (a repeating
    /// excitation for a window of the run); None: as its shape says.
    pub end: Option<f64>,
    /// Where the scenario declared it.
    pub origin: Origin,
}

fn within(t: f64, start: f64, end: f64) -> bool {
    t >= start - EDGE_TOLERANCE && t < end - EDGE_TOLERANCE
}

impl Shape {
    /// The times (s) from which and until which the shape is active, [from, until); from
    /// −∞ for a shape active from the start, until +∞ for one that never ends.
    pub fn active(&self) -> (f64, f64) {
        let always = f64::NEG_INFINITY;
        let never = f64::INFINITY;
        match *self {
            Self::Constant { .. } => (always, never),
            Self::Step {
                initial: Some(_), ..
            } => (always, never),
            Self::Step { start, .. } => (start, never),
            Self::Doublet {
                start,
                period: Some(_),
                ..
            } => (start, never),
            Self::Doublet {
                start, duration, ..
            } => (start, start + 2.0 * duration),
            Self::Multistep3211 {
                start, unit_time, ..
            } => (start, start + 7.0 * unit_time),
            Self::SineSweep {
                start, duration, ..
            } => (start, start + duration),
            Self::Table { ref times, .. } => (times.first().copied().unwrap_or(never), never),
        }
    }

    /// The value at time `t`, or `None` where the shape is inactive.
    pub fn value(&self, t: f64) -> Option<f64> {
        match *self {
            Self::Constant { value } => Some(value),
            Self::Step {
                start,
                value,
                initial,
            } => {
                if t >= start - EDGE_TOLERANCE {
                    Some(value)
                } else {
                    initial
                }
            }
            Self::Doublet {
                start,
                amplitude,
                duration,
                period,
            } => {
                let start = match period {
                    Some(p) if t >= start - EDGE_TOLERANCE => {
                        start + ((t - start + EDGE_TOLERANCE) / p).floor() * p
                    }
                    _ => start,
                };
                if within(t, start, start + duration) {
                    Some(amplitude)
                } else if within(t, start + duration, start + 2.0 * duration) {
                    Some(-amplitude)
                } else {
                    None
                }
            }
            Self::Multistep3211 {
                start,
                amplitude,
                unit_time: u,
            } => {
                let edges = [0.0, 3.0, 5.0, 6.0, 7.0];
                let signs = [1.0, -1.0, 1.0, -1.0];
                (0..4)
                    .find(|&k| within(t, start + edges[k] * u, start + edges[k + 1] * u))
                    .map(|k| signs[k] * amplitude)
            }
            Self::SineSweep {
                start,
                amplitude,
                duration,
                f0,
                f1,
                sweep,
            } => {
                if !within(t, start, start + duration) {
                    return None;
                }
                let tau = (t - start).max(0.0);
                let cycles = match sweep {
                    Sweep::Linear => f0 * tau + (f1 - f0) * tau * tau / (2.0 * duration),
                    Sweep::Exponential if (f1 - f0).abs() > 1e-12 * f0 => {
                        let k = f1 / f0;
                        f0 * duration / k.ln() * (k.powf(tau / duration) - 1.0)
                    }
                    Sweep::Exponential => f0 * tau,
                };
                Some(amplitude * (2.0 * std::f64::consts::PI * cycles).sin())
            }
            Self::Table {
                ref times,
                ref values,
                interpolation,
            } => {
                let first = *times.first()?;
                if t < first - EDGE_TOLERANCE {
                    return None;
                }
                // The last row at or before t (within the tolerance).
                let i = times
                    .partition_point(|&x| x <= t + EDGE_TOLERANCE)
                    .saturating_sub(1);
                let v = values[i];
                match interpolation {
                    Interpolation::Hold => Some(v),
                    Interpolation::Linear => match (times.get(i + 1), values.get(i + 1)) {
                        (Some(&t1), Some(&v1)) if t1 > times[i] => {
                            let w = ((t - times[i]) / (t1 - times[i])).clamp(0.0, 1.0);
                            Some(v + w * (v1 - v))
                        }
                        _ => Some(v),
                    },
                }
            }
        }
    }
}

impl Signal {
    /// The shape's value at `t`, or `None` where it is inactive (from `end` on, too).
    pub fn value(&self, t: f64) -> Option<f64> {
        match self.end {
            Some(end) if t >= end - EDGE_TOLERANCE => None,
            _ => self.shape.value(t),
        }
    }

    /// The times (s) from which and until which the signal is active: its shape's window,
    /// cut at `end`.
    pub fn active(&self) -> (f64, f64) {
        let (from, until) = self.shape.active();
        (from, self.end.map_or(until, |end| until.min(end)))
    }

    /// What the target receives when the connection (or start value) delivers `base`.
    pub fn apply(&self, t: f64, base: f64) -> f64 {
        match (self.mode, self.value(t)) {
            (_, None) => base,
            (Mode::Set, Some(v)) => v,
            (Mode::Add, Some(v)) => base + v,
        }
    }
}

/// Reads `column` of a CSV with a header row and a first column `time` (a UTF-8 byte order
/// mark before the header, as spreadsheet programs write, is skipped).
pub fn read_table(path: &Path, column: &str) -> Result<(Vec<f64>, Vec<f64>), String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines
        .next()
        .ok_or_else(|| format!("{}: empty table", path.display()))?;
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    if names.first() != Some(&"time") {
        return Err(format!(
            "{}: the first column must be \"time\"",
            path.display()
        ));
    }
    let col = names.iter().position(|n| *n == column).ok_or_else(|| {
        format!(
            "{}: no column \"{column}\" (columns: {})",
            path.display(),
            names.join(", ")
        )
    })?;
    let (mut times, mut values) = (Vec::new(), Vec::new());
    for (n, line) in lines {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let parse = |i: usize| -> Result<f64, String> {
            cells
                .get(i)
                .and_then(|c| c.parse::<f64>().ok())
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    format!(
                        "{}: line {}: column {} is not a finite number",
                        path.display(),
                        n + 1,
                        i + 1
                    )
                })
        };
        let (t, v) = (parse(0)?, parse(col)?);
        if times.last().is_some_and(|&last| t < last) {
            return Err(format!(
                "{}: line {}: time goes backwards",
                path.display(),
                n + 1
            ));
        }
        times.push(t);
        values.push(v);
    }
    if times.is_empty() {
        return Err(format!("{}: the table has no rows", path.display()));
    }
    Ok((times, values))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multistep_3211_has_its_pulses_and_is_inactive_outside() {
        let s = Shape::Multistep3211 {
            start: 1.0,
            amplitude: 2.0,
            unit_time: 0.5,
        };
        let at = |t: f64| s.value(t);
        assert_eq!(at(0.99), None);
        assert_eq!(at(1.0), Some(2.0));
        assert_eq!(at(2.49), Some(2.0));
        assert_eq!(at(2.5), Some(-2.0));
        assert_eq!(at(3.5), Some(2.0));
        assert_eq!(at(4.0), Some(-2.0));
        assert_eq!(at(4.5), None);
        // 0.02 × 125 is 2.5 only up to rounding; the edge tolerance keeps the switch there.
        assert_eq!(at(0.02 * 125.0), Some(-2.0));
    }

    #[test]
    fn sweep_starts_at_f0_and_doublet_alternates() {
        let s = Shape::SineSweep {
            start: 0.0,
            amplitude: 1.0,
            duration: 10.0,
            f0: 0.5,
            f1: 5.0,
            sweep: Sweep::Exponential,
        };
        // The first quarter period of a 0.5 Hz sine ends at 0.5 s.
        assert!((s.value(0.5).expect("active") - 1.0).abs() < 0.01);
        assert_eq!(s.value(10.0), None);
        let d = Shape::Doublet {
            start: 0.0,
            amplitude: 1.0,
            duration: 1.0,
            period: None,
        };
        assert_eq!(
            (d.value(0.5), d.value(1.5), d.value(2.5)),
            (Some(1.0), Some(-1.0), None)
        );
    }

    #[test]
    fn a_doublet_with_a_period_repeats_from_its_start() {
        let d = Shape::Doublet {
            start: 1.0,
            amplitude: 2.0,
            duration: 0.2,
            period: Some(1.0),
        };
        let at = |t: f64| d.value(t);
        assert_eq!(
            (at(0.9), at(1.1), at(1.3), at(1.5)),
            (None, Some(2.0), Some(-2.0), None)
        );
        // The communication points of a 20 ms grid hit every edge the same way each period.
        assert_eq!(
            (at(41.0), at(41.2), at(41.4)),
            (Some(2.0), Some(-2.0), None)
        );
        assert_eq!((at(1000.1), at(1000.3)), (Some(2.0), Some(-2.0)));
    }

    #[test]
    fn set_and_add_combine_with_the_delivered_value() {
        let add = Signal {
            target: "x".into(),
            mode: Mode::Add,
            shape: Shape::Constant { value: 1.0 },
            end: None,
            origin: Origin::Signal(1),
        };
        assert_eq!(add.apply(0.0, 2.0), 3.0);
        let set = Signal {
            mode: Mode::Set,
            ..add.clone()
        };
        assert_eq!(set.apply(0.0, 2.0), 1.0);
        let late = Signal {
            target: "x".into(),
            mode: Mode::Set,
            shape: Shape::Step {
                start: 5.0,
                value: 9.0,
                initial: None,
            },
            end: None,
            origin: Origin::Fault(1),
        };
        assert_eq!(late.apply(1.0, 2.0), 2.0);
        assert_eq!(late.apply(5.0, 2.0), 9.0);
    }

    #[test]
    fn tables_hold_or_interpolate() {
        let t = Shape::Table {
            times: vec![0.0, 1.0, 2.0],
            values: vec![0.0, 10.0, 20.0],
            interpolation: Interpolation::Linear,
        };
        assert_eq!(t.value(0.5), Some(5.0));
        assert_eq!(t.value(3.0), Some(20.0));
        let h = Shape::Table {
            times: vec![0.0, 1.0],
            values: vec![0.0, 10.0],
            interpolation: Interpolation::Hold,
        };
        assert_eq!(h.value(0.99), Some(0.0));
        assert_eq!(h.value(-1.0), None);
    }
}
