//! `[[metric]]`: what a run measures, computed by cosim from the recorded signals and
//! written into summary.json (`metrics`), so a study or a campaign reads numbers, not CSV.
//!
//! Each metric reads one recorded signal, or the difference of two (`signal` − `minus`),
//! over a time window (`from`, `to`; default the whole run), optionally scaled (`scale`, a
//! unit change such as 57.29577951308232 for radians to degrees).

use serde::Deserialize;

/// What a metric computes over its window, of e = scale·(signal − minus).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MetricKind {
    /// √(mean e²).
    Rms,
    /// max |e|.
    Peak,
    /// mean e.
    Mean,
    /// max e.
    Max,
    /// min e.
    Min,
    /// e at the last sample of the window.
    Final,
    /// Time (s) from the window's start until |e| stays within `band` to the window's end
    /// (0 if it never leaves the band; none if it is outside at the end).
    SettlingTime {
        /// Half-width of the band, in the units of e.
        band: f64,
    },
    /// Share (0 to 1) of the window's samples with |e| ≤ `tolerance`, or with
    /// |e| ≤ `tolerance`·|scale·minus| if `relative`.
    Within {
        /// Tolerance (units of e, or a fraction of the reference if relative).
        tolerance: f64,
        /// Whether the tolerance is a fraction of |scale·minus|.
        relative: bool,
    },
    /// Whether |e| ≤ `limit` on every sample of the window, and the run reached the
    /// window's end (a run that stopped early is not safe).
    Safe {
        /// The limit, in the units of e.
        limit: f64,
    },
    /// 10% to 90% rise time (s) of the response e to a commanded change `step` (units of e,
    /// either sign): from the first sample with e/step ≥ 0.1 to the first with e/step ≥ 0.9
    /// in the window; none if it never reaches 90%.
    RiseTime {
        /// The commanded change, in the units of e.
        step: f64,
    },
    /// Overshoot (% of `step`) beyond the commanded level: 100·(max e/step − 1), 0 if it
    /// never goes beyond.
    Overshoot {
        /// The commanded change, in the units of e.
        step: f64,
    },
}

impl MetricKind {
    /// The word a scenario writes for it.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Rms => "rms",
            Self::Peak => "peak",
            Self::Mean => "mean",
            Self::Max => "max",
            Self::Min => "min",
            Self::Final => "final",
            Self::SettlingTime { .. } => "settling_time",
            Self::Within { .. } => "within",
            Self::Safe { .. } => "safe",
            Self::RiseTime { .. } => "rise_time",
            Self::Overshoot { .. } => "overshoot",
        }
    }
}

/// A checked metric.
#[derive(Debug, Clone, PartialEq)]
pub struct Metric {
    /// Its key in summary.json.
    pub name: String,
    /// What it computes.
    pub kind: MetricKind,
    /// The recorded signal read.
    pub signal: String,
    /// A recorded signal subtracted from it (a reference, a model's output).
    pub minus: Option<String>,
    /// Window start (s; none: the run's start).
    pub from: Option<f64>,
    /// Window end (s; none: the run's end).
    pub to: Option<f64>,
    /// Factor on the difference.
    pub scale: f64,
}

/// `[[metric]]` as written.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct MetricSpec {
    name: String,
    kind: String,
    signal: String,
    minus: Option<String>,
    from: Option<f64>,
    to: Option<f64>,
    scale: Option<f64>,
    band: Option<f64>,
    tolerance: Option<f64>,
    relative: Option<bool>,
    limit: Option<f64>,
    step: Option<f64>,
}

/// A positive finite number given for `field`, or why not.
fn positive(m: &MetricSpec, field: &str, v: Option<f64>) -> Result<f64, String> {
    match v {
        Some(v) if v.is_finite() && v > 0.0 => Ok(v),
        Some(v) => Err(format!(
            "metric {}: {field} = {v} must be positive and finite",
            m.name
        )),
        None => Err(format!(
            "metric {}: kind \"{}\" needs {field}",
            m.name, m.kind
        )),
    }
}

/// A finite, non-zero `step`, or why not.
fn nonzero(m: &MetricSpec, v: Option<f64>) -> Result<f64, String> {
    match v {
        Some(v) if v.is_finite() && v != 0.0 => Ok(v),
        Some(v) => Err(format!(
            "metric {}: step = {v} must be finite and not 0",
            m.name
        )),
        None => Err(format!("metric {}: kind \"{}\" needs step", m.name, m.kind)),
    }
}

impl MetricSpec {
    /// The checked metric, or what is wrong with it.
    pub(super) fn check(&self) -> Result<Metric, String> {
        let name = &self.name;
        if name.is_empty() {
            return Err("metric: name must not be empty".into());
        }
        let allowed: &[&str] = match self.kind.as_str() {
            "settling_time" => &["band"],
            "within" => &["tolerance", "relative"],
            "safe" => &["limit"],
            "rise_time" | "overshoot" => &["step"],
            _ => &[],
        };
        for (field, set) in [
            ("band", self.band.is_some()),
            ("tolerance", self.tolerance.is_some()),
            ("relative", self.relative.is_some()),
            ("limit", self.limit.is_some()),
            ("step", self.step.is_some()),
        ] {
            if set && !allowed.contains(&field) {
                return Err(format!(
                    "metric {name}: kind \"{}\" does not use {field}",
                    self.kind
                ));
            }
        }
        let kind = match self.kind.as_str() {
            "rms" => MetricKind::Rms,
            "peak" => MetricKind::Peak,
            "mean" => MetricKind::Mean,
            "max" => MetricKind::Max,
            "min" => MetricKind::Min,
            "final" => MetricKind::Final,
            "settling_time" => MetricKind::SettlingTime {
                band: positive(self, "band", self.band)?,
            },
            "within" => {
                let relative = self.relative.unwrap_or(false);
                if relative && self.minus.is_none() {
                    return Err(format!(
                        "metric {name}: a relative tolerance needs minus (the reference it is a fraction of)"
                    ));
                }
                MetricKind::Within {
                    tolerance: positive(self, "tolerance", self.tolerance)?,
                    relative,
                }
            }
            "safe" => MetricKind::Safe {
                limit: positive(self, "limit", self.limit)?,
            },
            "rise_time" => MetricKind::RiseTime {
                step: nonzero(self, self.step)?,
            },
            "overshoot" => MetricKind::Overshoot {
                step: nonzero(self, self.step)?,
            },
            other => {
                return Err(format!(
                    "metric {name}: unknown kind \"{other}\" (rms, peak, mean, max, min, final, settling_time, within, safe, rise_time, overshoot)"
                ));
            }
        };
        for (field, v) in [("from", self.from), ("to", self.to), ("scale", self.scale)] {
            if let Some(v) = v
                && !v.is_finite()
            {
                return Err(format!("metric {name}: {field} = {v} is not finite"));
            }
        }
        if let (Some(a), Some(b)) = (self.from, self.to)
            && b <= a
        {
            return Err(format!("metric {name}: to ({b}) must be after from ({a})"));
        }
        if self.scale == Some(0.0) {
            return Err(format!("metric {name}: scale must not be 0"));
        }
        Ok(Metric {
            name: name.clone(),
            kind,
            signal: self.signal.clone(),
            minus: self.minus.clone(),
            from: self.from,
            to: self.to,
            scale: self.scale.unwrap_or(1.0),
        })
    }
}
