//! The communication grid t_n = t0 + n h: how many whole steps of h fit from start to stop,
//! and a refusal that names the steps and stop times that would fit when h does not.

use crate::error::CosimError;
use crate::show::number;

/// Relative tolerance of "a whole number of steps": (stop − start)/h may differ from an
/// integer by this fraction of itself (rounding of decimal steps such as 0.02).
pub const FIT_TOLERANCE: f64 = 1e-9;

/// The largest step count a run can have: beyond 2^53, t0 + n h no longer tells the
/// communication points apart (n itself is not exact in an f64).
pub const MAX_COUNTABLE_STEPS: f64 = 9_007_199_254_740_992.0;

fn steps_word(n: f64) -> &'static str {
    if n == 1.0 { "step" } else { "steps" }
}

/// The number of steps of `step` (s) from `start` to `stop` (s), or a usage error naming
/// the nearest steps and stop times that fit when `step` does not divide the interval.
pub fn step_count(start: f64, stop: f64, step: f64) -> Result<u64, CosimError> {
    let span = stop - start;
    let exact = span / step;
    if !exact.is_finite() || exact > MAX_COUNTABLE_STEPS {
        return Err(CosimError::Usage(format!(
            "the step {} s makes {} steps from {} s to {} s, more than a run can count ({}); take a longer step",
            number(step),
            number(exact),
            number(start),
            number(stop),
            number(MAX_COUNTABLE_STEPS)
        )));
    }
    let nearest = exact.round();
    if nearest >= 1.0 && (exact - nearest).abs() <= FIT_TOLERANCE * exact {
        // Within the tolerance of a whole number, below 2^53: exact as u64.
        return Ok(nearest as u64);
    }
    let (below, above) = (exact.floor(), exact.ceil());
    let mut fitting = Vec::new();
    for n in [below, above] {
        if n >= 1.0 {
            fitting.push(format!("{} s ({n} {})", number(span / n), steps_word(n)));
        }
    }
    let mut stops: Vec<String> = [below, above]
        .iter()
        .filter(|&&n| n >= 1.0)
        .map(|&n| format!("{} s", number(start + n * step)))
        .collect();
    stops.dedup();
    Err(CosimError::Usage(format!(
        "the step {} s does not fit the run from {} s to {} s a whole number of times ({} steps); steps that fit: {}; or keep the step and stop at {}",
        number(step),
        number(start),
        number(stop),
        number(exact),
        fitting.join(" or "),
        stops.join(" or ")
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimal_steps_fit_up_to_rounding() {
        assert_eq!(step_count(0.0, 10.0, 0.02).ok(), Some(500));
        assert_eq!(step_count(0.0, 0.3, 0.1).ok(), Some(3));
        assert_eq!(step_count(5.0, 5.5, 0.01).ok(), Some(50));
    }

    #[test]
    fn a_misfit_names_what_fits() {
        let m = step_count(0.0, 1.0, 0.3)
            .expect_err("0.3 does not divide 1")
            .to_string();
        assert!(m.contains("stop at 0.9 s or 1.2 s"), "{m}");
        let m = step_count(0.0, 1.0, 5.0)
            .expect_err("longer than the run")
            .to_string();
        assert!(m.contains("steps that fit: 1 s (1 step)"), "{m}");
        assert!(m.contains("stop at 5 s"), "{m}");
    }

    #[test]
    fn uncountable_runs_are_refused() {
        let m = step_count(0.0, 1.0, 1e-300)
            .expect_err("too many")
            .to_string();
        assert!(m.contains("more than a run can count"), "{m}");
    }
}
