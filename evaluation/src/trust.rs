//! Whether the estimator's outputs can be trusted as a user flies: one flight per
//! condition with the manoeuvres in turn (3211s of 0.2 s unit on the lateral cyclic at 1 s,
//! the longitudinal cyclic at 10 s and the collective at 19 s; 28 s at 50 Hz), fed to the
//! estimator library, and every derivative judged on
//!
//! - accuracy: the share of steps within 5% and 40% of the plant's reference from 3 s after
//!   its axis was excited to the end of the flight (a derivative held after its manoeuvre
//!   left the window counts with its held value);
//! - what it claims: over the steps at which it is `.ok`, how often `.ci95` holds the
//!   reference (coverage) and how often it is more than 40% off (false ok);
//! - convergence: the time from the start of its axis's manoeuvre to the first step from
//!   which it stays within 5% to the end.

use fmu_estimator::signals::{DERIVATIVES, N_DERIVATIVES};
use fmu_estimator::{Config, DerivativeOutput};

use crate::EvalError;
use crate::estimation::{Case, FlightData, STEP, multistep_3211, replay, simulate_schedule};

/// Length of the flight (s).
pub const DURATION: f64 = 28.0;
/// Unit time of every 3211 (s).
pub const UNIT: f64 = 0.2;
/// The manoeuvres in turn: (control index, start s, amplitude rad).
pub const MANOEUVRES: [(usize, f64, f64); 3] = [(1, 1.0, 0.01), (0, 10.0, 0.01), (2, 19.0, 0.02)];
/// Scoring starts this long after a derivative's axis is excited (s).
pub const SETTLE: f64 = 3.0;
/// Seed of turbulence and noise (condition c: SEED + c).
pub const SEED: u64 = 2026;

/// The derivatives judged, with the control whose manoeuvre excites each.
pub const JUDGED: [(&str, usize); 7] = [
    ("L_b1", 1),
    ("B_b1", 1),
    ("B_lat", 1),
    ("M_a1", 0),
    ("A_a1", 0),
    ("A_lon", 0),
    ("Z_col", 2),
];

/// The control perturbations of the flight at `t` (lon, lat, col, ped, thr).
pub fn controls(t: f64) -> [f64; 5] {
    let mut c = [0.0; 5];
    for (control, start, amplitude) in MANOEUVRES {
        c[control] += multistep_3211(t, start, UNIT, amplitude);
    }
    c
}

/// Flies the in-turn flight at `speed` (m/s).
pub fn fly(speed: f64, case: Case, condition: u64) -> Result<FlightData, EvalError> {
    let steps = (DURATION / STEP).round() as usize;
    simulate_schedule(speed, case, SEED + condition, steps, controls)
}

/// How one derivative fared on one flight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Judgement {
    /// Share of scored steps within 5% (%).
    pub within_5: f64,
    /// Share within 40% (%).
    pub within_40: f64,
    /// Share of all steps at which it was `.ok` (%).
    pub ok_share: f64,
    /// Over the `.ok` steps, the share at which the interval held the reference (%).
    pub coverage: Option<f64>,
    /// Over the `.ok` steps, the share more than 40% off (%).
    pub false_ok: Option<f64>,
    /// Time from its manoeuvre's start to staying within 5% to the end (s).
    pub convergence: Option<f64>,
    /// Median interval half-width over the `.ok` steps, relative to the reference (%).
    pub median_ci_percent: Option<f64>,
    /// Median error over the `.ok` steps, relative to the reference (%).
    pub median_ok_error_percent: Option<f64>,
}

/// Judges derivative `name`, excited by `control`'s manoeuvre, in a replay.
pub fn judge(
    series: &[[DerivativeOutput; N_DERIVATIVES]],
    data: &FlightData,
    name: &str,
    control: usize,
) -> Option<Judgement> {
    let k = DERIVATIVES.iter().position(|d| d.name == name)?;
    let truth = data.references[k];
    let start = MANOEUVRES.iter().find(|m| m.0 == control)?.1;
    let err = |o: &DerivativeOutput| ((o.value - truth) / truth).abs();
    let time = |i: usize| (i + 1) as f64 * STEP;
    let scored: Vec<&[DerivativeOutput; N_DERIVATIVES]> = series
        .iter()
        .enumerate()
        .filter(|(i, _)| time(*i) >= start + SETTLE - 1e-9)
        .map(|(_, o)| o)
        .collect();
    let share = |n: usize, of: usize| {
        if of == 0 {
            None
        } else {
            Some(100.0 * n as f64 / of as f64)
        }
    };
    let within = |limit: f64| scored.iter().filter(|o| err(&o[k]) <= limit).count();
    let ok: Vec<&DerivativeOutput> = series.iter().map(|o| &o[k]).filter(|o| o.ok).collect();
    let held = ok
        .iter()
        .filter(|o| (o.value - truth).abs() <= o.ci95)
        .count();
    let off = ok.iter().filter(|o| err(o) > 0.4).count();
    let mut cis: Vec<f64> = ok.iter().map(|o| 100.0 * o.ci95 / truth.abs()).collect();
    cis.sort_by(f64::total_cmp);
    let mut errors: Vec<f64> = ok.iter().map(|o| 100.0 * err(o)).collect();
    errors.sort_by(f64::total_cmp);
    let last_out = series
        .iter()
        .enumerate()
        .rev()
        .find(|(_, o)| err(&o[k]) > 0.05)
        .map(|(i, _)| i);
    let convergence = match last_out {
        None => Some(0.0),
        Some(i) if i + 1 < series.len() => Some((time(i + 1) - start).max(0.0)),
        Some(_) => None,
    };
    Some(Judgement {
        within_5: share(within(0.05), scored.len()).unwrap_or(0.0),
        within_40: share(within(0.4), scored.len()).unwrap_or(0.0),
        ok_share: share(ok.len(), series.len()).unwrap_or(0.0),
        coverage: share(held, ok.len()),
        false_ok: share(off, ok.len()),
        convergence,
        median_ci_percent: cis.get(cis.len() / 2).copied(),
        median_ok_error_percent: errors.get(errors.len() / 2).copied(),
    })
}

/// The control whose manoeuvre excites each derivative's input in the in-turn flight
/// (states: the control of their axis), or none (not excited by the flight).
pub fn exciting_control(name: &str) -> Option<usize> {
    match name {
        "Y_v" | "Y_phi" | "Y_b1" | "L_v" | "L_b1" | "B_b1" | "B_lat" => Some(1),
        "X_u" | "X_theta" | "X_a1" | "M_a1" | "A_a1" | "A_lon" => Some(0),
        "Z_w" | "Z_col" | "M_col" => Some(2),
        _ => None,
    }
}

/// Replays `data` to an estimator of `config` and judges every derivative of [`JUDGED`].
pub fn judge_all(
    data: &FlightData,
    config: &Config,
) -> Result<Vec<(&'static str, Option<Judgement>)>, EvalError> {
    let series = replay(data, config)?;
    Ok(JUDGED
        .iter()
        .map(|(name, control)| (*name, judge(&series, data, name, *control)))
        .collect())
}
