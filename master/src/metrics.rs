//! The scenario's metrics computed as the rows are recorded: one accumulator per metric,
//! fed each row on its way to the CSV (no second pass, no column kept in memory), and the
//! values for summary.json at the end.

use std::collections::BTreeMap;

use serde::Serialize;

use crate::engine::{Ending, RowSink, RunOutcome};
use crate::error::CosimError;
use crate::scenario::{Metric, MetricKind};

/// A metric's value in summary.json: a number, a yes/no, or none (no sample in its window,
/// or a settling time that never came).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum MetricValue {
    /// A number.
    Number(f64),
    /// Safe or not.
    Flag(bool),
    /// Nothing to report.
    None,
}

/// Running sums of one metric.
#[derive(Debug, Clone)]
struct Accumulator {
    metric: Metric,
    /// Column of the signal and of `minus` in the rows.
    columns: (usize, Option<usize>),
    samples: u64,
    sum: f64,
    sum_sq: f64,
    largest: f64,
    smallest: f64,
    peak: f64,
    last: f64,
    within: u64,
    /// Time of the window's first sample.
    first_time: Option<f64>,
    /// Time of the first sample of the last run of samples within the band (none while
    /// outside it).
    settled_at: Option<f64>,
    /// First times e/step reached 10% and 90% (rise time).
    rose: (Option<f64>, Option<f64>),
    /// Largest e/step (overshoot).
    peak_level: f64,
}

impl Accumulator {
    fn new(metric: Metric) -> Self {
        Self {
            metric,
            columns: (usize::MAX, None),
            samples: 0,
            sum: 0.0,
            sum_sq: 0.0,
            largest: f64::NEG_INFINITY,
            smallest: f64::INFINITY,
            peak: 0.0,
            last: f64::NAN,
            within: 0,
            first_time: None,
            settled_at: None,
            rose: (None, None),
            peak_level: f64::NEG_INFINITY,
        }
    }

    fn in_window(&self, time: f64) -> bool {
        self.metric.from.is_none_or(|from| time >= from)
            && self.metric.to.is_none_or(|to| time <= to)
    }

    fn add(&mut self, time: f64, values: &[f64]) {
        if !self.in_window(time) {
            return;
        }
        let read = |c: usize| values.get(c).copied().unwrap_or(f64::NAN);
        let reference = self.columns.1.map_or(0.0, read);
        let e = self.metric.scale * (read(self.columns.0) - reference);
        self.samples += 1;
        self.sum += e;
        self.sum_sq += e * e;
        // A NaN sticks (f64::max would drop it): a metric over a NaN is not a good number,
        // and a NaN is out of every limit.
        let sticky = |acc: f64, x: f64, pick: fn(f64, f64) -> f64| {
            if acc.is_nan() || x.is_nan() {
                f64::NAN
            } else {
                pick(acc, x)
            }
        };
        self.largest = sticky(self.largest, e, f64::max);
        self.smallest = sticky(self.smallest, e, f64::min);
        self.peak = sticky(self.peak, e.abs(), f64::max);
        self.last = e;
        self.first_time.get_or_insert(time);
        match self.metric.kind {
            MetricKind::Within {
                tolerance,
                relative,
            } => {
                let bound = if relative {
                    tolerance * (self.metric.scale * reference).abs()
                } else {
                    tolerance
                };
                if e.abs() <= bound {
                    self.within += 1;
                }
            }
            MetricKind::SettlingTime { band } => {
                if e.abs() > band {
                    self.settled_at = None;
                } else if self.settled_at.is_none() {
                    self.settled_at = Some(time);
                }
            }
            MetricKind::RiseTime { step } => {
                let level = e / step;
                if level >= 0.1 {
                    self.rose.0.get_or_insert(time);
                }
                if level >= 0.9 {
                    self.rose.1.get_or_insert(time);
                }
            }
            MetricKind::Overshoot { step } => {
                self.peak_level = sticky(self.peak_level, e / step, f64::max);
            }
            _ => {}
        }
    }

    /// The value, for a run that got as far as `reached` (s; infinite if it completed).
    fn value(&self, reached: f64) -> MetricValue {
        if self.samples == 0 {
            return MetricValue::None;
        }
        let n = self.samples as f64;
        let first = self.first_time.unwrap_or(0.0);
        let start = self.metric.from.unwrap_or(first);
        match self.metric.kind {
            MetricKind::Rms => MetricValue::Number((self.sum_sq / n).sqrt()),
            MetricKind::Peak => MetricValue::Number(self.peak),
            MetricKind::Mean => MetricValue::Number(self.sum / n),
            MetricKind::Max => MetricValue::Number(self.largest),
            MetricKind::Min => MetricValue::Number(self.smallest),
            MetricKind::Final => MetricValue::Number(self.last),
            MetricKind::Within { .. } => MetricValue::Number(self.within as f64 / n),
            MetricKind::SettlingTime { .. } => self
                .settled_at
                .map_or(MetricValue::None, |t| MetricValue::Number(t - start)),
            MetricKind::Safe { limit } => {
                let reached_end = reached >= self.metric.to.unwrap_or(f64::INFINITY);
                MetricValue::Flag(self.peak <= limit && reached_end)
            }
            MetricKind::RiseTime { .. } => match self.rose {
                (Some(a), Some(b)) => MetricValue::Number(b - a),
                _ => MetricValue::None,
            },
            MetricKind::Overshoot { .. } if self.peak_level.is_nan() => {
                MetricValue::Number(f64::NAN)
            }
            MetricKind::Overshoot { .. } => {
                MetricValue::Number((100.0 * (self.peak_level - 1.0)).max(0.0))
            }
        }
    }
}

/// A [`RowSink`] that computes the metrics of the rows it passes on to `inner`.
pub struct MetricSink<'a> {
    inner: &'a mut dyn RowSink,
    accumulators: Vec<Accumulator>,
}

impl<'a> MetricSink<'a> {
    /// Computes `metrics` of what goes to `inner`.
    pub fn new(inner: &'a mut dyn RowSink, metrics: &[Metric]) -> Self {
        Self {
            inner,
            accumulators: metrics.iter().cloned().map(Accumulator::new).collect(),
        }
    }

    /// Each metric's value by name, for a run that ended with `outcome`: a completed run
    /// reached every window's end; one that stopped, its final time.
    pub fn values_after(&self, outcome: &RunOutcome) -> BTreeMap<String, MetricValue> {
        let reached = if outcome.ending == Ending::Completed {
            f64::INFINITY
        } else {
            outcome.final_time
        };
        self.values(reached)
    }

    /// Each metric's value by name, for a run that got as far as `reached` (s; infinite if it
    /// completed: a safe metric without `to` asks for the whole run).
    pub fn values(&self, reached: f64) -> BTreeMap<String, MetricValue> {
        self.accumulators
            .iter()
            .map(|a| (a.metric.name.clone(), a.value(reached)))
            .collect()
    }
}

impl RowSink for MetricSink<'_> {
    fn header(&mut self, names: &[String]) -> Result<(), CosimError> {
        let column = |name: &str| names.iter().position(|n| n == name);
        for a in &mut self.accumulators {
            let signal = column(&a.metric.signal).ok_or_else(|| {
                CosimError::Output(format!(
                    "metric {}: {} is not among the recorded columns",
                    a.metric.name, a.metric.signal
                ))
            })?;
            let minus = match &a.metric.minus {
                Some(m) => Some(column(m).ok_or_else(|| {
                    CosimError::Output(format!(
                        "metric {}: {m} is not among the recorded columns",
                        a.metric.name
                    ))
                })?),
                None => None,
            };
            a.columns = (signal, minus);
        }
        self.inner.header(names)
    }

    fn row(&mut self, time: f64, values: &[f64]) -> Result<(), CosimError> {
        for a in &mut self.accumulators {
            a.add(time, values);
        }
        self.inner.row(time, values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::record::NoRecording as Discard;

    fn metric(kind: MetricKind, minus: bool, from: Option<f64>, to: Option<f64>) -> Metric {
        Metric {
            name: "m".into(),
            kind,
            signal: "x".into(),
            minus: minus.then(|| "y".into()),
            from,
            to,
            scale: 1.0,
        }
    }

    fn fly(m: Metric, x: impl Fn(f64) -> f64) -> MetricValue {
        let mut out = Discard;
        let mut sink = MetricSink::new(&mut out, &[m]);
        sink.header(&["x".into(), "y".into()]).expect("header");
        for k in 0..=10 {
            let t = f64::from(k);
            sink.row(t, &[x(t), 2.0]).expect("row");
        }
        sink.values(10.0)["m"]
    }

    #[test]
    fn rise_time_and_overshoot_read_the_level_of_the_commanded_step() {
        let rise = |step| metric(MetricKind::RiseTime { step }, false, None, None);
        let over = |step| metric(MetricKind::Overshoot { step }, false, None, None);
        // x = t: 10% of a step of 10 at t = 1, 90% at t = 9.
        assert_eq!(fly(rise(10.0), |t| t), MetricValue::Number(8.0));
        assert_eq!(fly(rise(-10.0), |t| -t), MetricValue::Number(8.0));
        assert_eq!(
            fly(rise(20.0), |t| t),
            MetricValue::None,
            "never reaches 90%"
        );
        let twenty = fly(over(10.0), |t| 1.2 * t);
        assert!(
            matches!(twenty, MetricValue::Number(x) if (x - 20.0).abs() < 1e-9),
            "{twenty:?}"
        );
        assert_eq!(fly(over(10.0), |t| t), MetricValue::Number(0.0));
        let nan = fly(over(10.0), |t| if t > 5.0 { f64::NAN } else { t });
        assert!(
            matches!(nan, MetricValue::Number(x) if x.is_nan()),
            "{nan:?}"
        );
    }

    #[test]
    fn each_kind_over_its_window() {
        let n = |v: f64| MetricValue::Number(v);
        // e = t - 2 on t = 2..=4: 0, 1, 2.
        let w = (Some(2.0), Some(4.0));
        assert_eq!(
            fly(metric(MetricKind::Rms, true, w.0, w.1), |t| t),
            n((5.0f64 / 3.0).sqrt())
        );
        assert_eq!(fly(metric(MetricKind::Mean, true, w.0, w.1), |t| t), n(1.0));
        assert_eq!(fly(metric(MetricKind::Max, true, w.0, w.1), |t| t), n(2.0));
        assert_eq!(fly(metric(MetricKind::Min, true, w.0, w.1), |t| t), n(0.0));
        assert_eq!(
            fly(metric(MetricKind::Final, true, w.0, w.1), |t| t),
            n(2.0)
        );
        assert_eq!(
            fly(metric(MetricKind::Peak, true, None, None), |t| t),
            n(8.0)
        );
        let within = MetricKind::Within {
            tolerance: 0.5,
            relative: true,
        };
        // |t - 2| <= 1 on t = 1, 2, 3: 3 of 11.
        assert_eq!(fly(metric(within, true, None, None), |t| t), n(3.0 / 11.0));
    }

    #[test]
    fn settling_is_the_time_the_band_is_entered_for_good() {
        let settle = MetricKind::SettlingTime { band: 0.5 };
        // x = 2 + 4/(t+1) - decays into |e| <= 0.5 at t = 7 (4/8), measured from 1 s.
        let v = fly(metric(settle, true, Some(1.0), None), |t| {
            2.0 + 4.0 / (t + 1.0)
        });
        assert_eq!(v, MetricValue::Number(6.0));
        // Never inside at the end: none.
        assert_eq!(
            fly(metric(settle, true, None, None), |t| t + 3.0),
            MetricValue::None
        );
        // Always inside: 0.
        assert_eq!(
            fly(metric(settle, true, None, None), |_| 2.0),
            MetricValue::Number(0.0)
        );
    }

    #[test]
    fn safe_needs_every_sample_within_the_limit_and_the_window_flown() {
        let safe = MetricKind::Safe { limit: 5.0 };
        assert_eq!(
            fly(metric(safe, true, None, Some(6.0)), |t| t),
            MetricValue::Flag(true)
        );
        assert_eq!(
            fly(metric(safe, true, None, None), |t| t),
            MetricValue::Flag(false)
        );
        // The window ends after the run did, or the run stopped before its end: not safe.
        assert_eq!(
            fly(metric(safe, true, None, Some(20.0)), |_| 2.0),
            MetricValue::Flag(false)
        );
        assert_eq!(
            fly(metric(safe, true, None, None), |_| 2.0),
            MetricValue::Flag(false)
        );
        // A NaN is out of every limit.
        assert_eq!(
            fly(metric(safe, false, None, None), |_| f64::NAN),
            MetricValue::Flag(false)
        );
    }

    #[test]
    fn a_window_without_samples_gives_none_and_a_missing_column_is_an_error() {
        assert_eq!(
            fly(
                metric(MetricKind::Rms, false, Some(20.0), Some(30.0)),
                |t| t
            ),
            MetricValue::None
        );
        let mut out = Discard;
        let mut sink = MetricSink::new(&mut out, &[metric(MetricKind::Rms, false, None, None)]);
        assert!(sink.header(&["y".into()]).is_err());
    }
}
