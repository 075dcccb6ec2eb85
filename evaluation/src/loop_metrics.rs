//! Tracking metrics of a closed-loop run from its recorded table: per attitude manoeuvre the
//! rise time, overshoot and settling time of its first half; per interval the RMS tracking
//! error and the control activity; and whether the attitude stayed within safe bounds.

use crate::EvalError;
use crate::cosim::Table;

/// Largest attitude excursion from trim still counted as safe (rad): 30 degrees.
pub const SAFE_ATTITUDE: f64 = 0.5235987755982988;

/// Settling band (fraction of the step): 10%, since the estimator's cyclic excitation keeps
/// the attitude moving by about 0.4 degrees RMS, more than 5% of a 5 degree step.
pub const SETTLING_BAND: f64 = 0.10;

/// Which attitude axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// φ, commanded by `phi_ref`, flown with δ_lat.
    Roll,
    /// θ, commanded by `theta_ref`, flown with δ_lon.
    Pitch,
}

impl Axis {
    /// "roll" or "pitch".
    pub fn name(self) -> &'static str {
        match self {
            Self::Roll => "roll",
            Self::Pitch => "pitch",
        }
    }

    fn columns(self) -> (&'static str, &'static str, &'static str, &'static str) {
        match self {
            Self::Roll => (
                "heli.truth.phi",
                "nnrfc.phi_rm",
                "nnrfc.trim.phi",
                "nnrfc.delta_lat",
            ),
            Self::Pitch => (
                "heli.truth.theta",
                "nnrfc.theta_rm",
                "nnrfc.trim.theta",
                "nnrfc.delta_lon",
            ),
        }
    }
}

/// A step of the command: from `start` (s), `amplitude` (rad) above trim, held `hold` s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Manoeuvre {
    /// The axis.
    pub axis: Axis,
    /// When the step starts (s).
    pub start: f64,
    /// Its size (rad).
    pub amplitude: f64,
    /// How long it is held before the command changes again (s).
    pub hold: f64,
}

/// Step response figures of one manoeuvre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepResponse {
    /// 10% to 90% rise time (s), if reached within the hold.
    pub rise_time: Option<f64>,
    /// Overshoot beyond the commanded level (% of the step).
    pub overshoot_percent: f64,
    /// Time after the step until the attitude stays within [`SETTLING_BAND`] of the step
    /// of the commanded level until the hold ends (s), if it does.
    pub settling_time: Option<f64>,
}

fn rows_between(t: &Table, from: f64, to: f64) -> impl Iterator<Item = usize> + '_ {
    let eps = 1e-9;
    (0..t.times.len()).filter(move |&i| t.times[i] >= from - eps && t.times[i] < to - eps)
}

/// Step response of the true attitude to manoeuvre `m`.
pub fn step_response(t: &Table, m: &Manoeuvre) -> Result<StepResponse, EvalError> {
    let (att, _, trim, _) = m.axis.columns();
    let (att, trim) = (t.column(att)?, t.column(trim)?);
    let rows: Vec<usize> = rows_between(t, m.start, m.start + m.hold).collect();
    let level = |i: usize| (att[i] - trim[i]) / m.amplitude;
    let first = |x: f64| rows.iter().find(|&&i| level(i) >= x).map(|&i| t.times[i]);
    let rise_time = match (first(0.1), first(0.9)) {
        (Some(a), Some(b)) => Some(b - a),
        _ => None,
    };
    let peak = rows.iter().map(|&i| level(i)).fold(f64::MIN, f64::max);
    let last_out = rows
        .iter()
        .rev()
        .find(|&&i| (level(i) - 1.0).abs() > SETTLING_BAND);
    let settling_time = match last_out {
        None => Some(0.0),
        Some(&i) if i == *rows.last().unwrap_or(&i) => None,
        Some(&i) => Some(t.times[i + 1] - m.start),
    };
    Ok(StepResponse {
        rise_time,
        overshoot_percent: ((peak - 1.0) * 100.0).max(0.0),
        settling_time,
    })
}

/// RMS of (reference model − true attitude) over [from, to) (rad): the model-following
/// error, what the controller is responsible for.
pub fn rms_following_error(t: &Table, axis: Axis, from: f64, to: f64) -> Result<f64, EvalError> {
    let (att, rm, _, _) = axis.columns();
    let (att, rm) = (t.column(att)?, t.column(rm)?);
    Ok(rms(rows_between(t, from, to).map(|i| rm[i] - att[i])))
}

/// RMS of the cyclic rate over [from, to) (rad/s): the control activity.
pub fn control_activity(t: &Table, axis: Axis, from: f64, to: f64) -> Result<f64, EvalError> {
    let (_, _, _, cyclic) = axis.columns();
    let c = t.column(cyclic)?;
    Ok(rms(rows_between(t, from, to).filter(|&i| i > 0).map(|i| {
        (c[i] - c[i - 1]) / (t.times[i] - t.times[i - 1])
    })))
}

/// Largest |attitude − trim| of either axis over the run (rad).
pub fn largest_excursion(t: &Table) -> Result<f64, EvalError> {
    let mut largest: f64 = 0.0;
    for a in [Axis::Roll, Axis::Pitch] {
        largest = largest.max(axis_excursion_from(t, a, f64::NEG_INFINITY)?);
    }
    Ok(largest)
}

/// Largest |attitude − trim| of `axis` from `from` (s) on (rad; 0 without samples there).
pub fn axis_excursion_from(t: &Table, axis: Axis, from: f64) -> Result<f64, EvalError> {
    let (att, _, trim, _) = axis.columns();
    let (att, trim) = (t.column(att)?, t.column(trim)?);
    Ok(t.times
        .iter()
        .zip(att.iter().zip(&trim))
        .filter(|(time, _)| **time >= from)
        .map(|(_, (x, y))| (x - y).abs())
        .fold(0.0, f64::max))
}

fn rms(values: impl Iterator<Item = f64>) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for v in values {
        sum += v * v;
        n += 1;
    }
    if n == 0 {
        f64::NAN
    } else {
        (sum / n as f64).sqrt()
    }
}
