//! Which derivative the inversion uses: the estimator's value while it is valid (`.ok`,
//! finite, the a priori sign, within a factor of the a priori value), else the last value
//! accepted, else the a priori one; approached through a first-order lag so that a new
//! estimate never steps the loop gain, and never falling in magnitude faster than a set rate:
//! the inversion divides by these values, so a falling one raises the loop gain, and an
//! estimate that undershoots for a second must not raise it faster than the margins allow.
//! An accepted estimate may be moved by a multiple of its 95% half-width toward the larger
//! magnitude, the side on which the inversion's loop gain falls: an estimate whose interval
//! holds the aircraft's value then raises the loop gain at most by chance.

use serde::{Deserialize, Serialize};

/// One derivative's estimate as the estimator reports it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    /// The value (SI).
    pub value: f64,
    /// The estimator's `.ok`.
    pub ok: bool,
    /// The estimator's `.ci95_fit`: half-width of its fit's 95% interval, before the
    /// errors-in-variables allowance (SI; 0 when not connected).
    pub ci95: f64,
}

/// Why an estimate was not taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Verdict {
    /// Taken.
    Accepted,
    /// Estimates are switched off.
    Disabled,
    /// `.ok` is false.
    NotOk,
    /// NaN or infinite.
    NotFinite,
    /// The opposite sign of the a priori value, or beyond the ratio.
    Implausible,
}

/// The value in use for one derivative.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Gate {
    apriori: f64,
    target: f64,
    value: f64,
    verdict: Verdict,
}

impl Gate {
    /// Starts on the a priori value.
    pub fn new(apriori: f64) -> Self {
        Self {
            apriori,
            target: apriori,
            value: apriori,
            verdict: Verdict::Disabled,
        }
    }

    /// The value the inversion uses now.
    pub fn value(&self) -> f64 {
        self.value
    }

    /// The verdict on the latest estimate.
    pub fn verdict(&self) -> Verdict {
        self.verdict
    }

    /// Judges `estimate` and moves the value toward the target over `h` seconds with time
    /// constant `tau` (s), its magnitude falling at most at `fall_rate` (1/s, a logarithmic
    /// rate: ln 2 halves it in no less than a second; 0 or infinite: no limit); an estimate
    /// is accepted between `range.0` and `range.1` times the a priori value, and its target
    /// is the estimate moved `interval_shift` half-widths (`ci95`) toward the larger
    /// magnitude, kept within the range.
    pub fn update(
        &mut self,
        estimate: Option<Estimate>,
        range: (f64, f64),
        interval_shift: f64,
        tau: f64,
        fall_rate: f64,
        h: f64,
    ) {
        self.verdict = match estimate {
            None => Verdict::Disabled,
            Some(e) if !e.ok => Verdict::NotOk,
            Some(e) if !e.value.is_finite() || !e.ci95.is_finite() => Verdict::NotFinite,
            Some(e) => {
                let q = e.value / self.apriori;
                if q > 0.0 && q <= range.1 && q >= range.0 {
                    let shifted = q * (1.0 + interval_shift * (e.ci95 / e.value).abs());
                    self.target = self.apriori * shifted.clamp(range.0, range.1);
                    Verdict::Accepted
                } else {
                    Verdict::Implausible
                }
            }
        };
        let k = if tau > 0.0 {
            1.0 - (-h / tau).exp()
        } else {
            1.0
        };
        let next = self.value + k * (self.target - self.value);
        self.value = if fall_rate > 0.0 && fall_rate.is_finite() {
            // Same sign as before (the gate keeps the a priori sign): limit the shrink.
            let floor = self.value.abs() * (-fall_rate * h).exp();
            if next.abs() < floor {
                floor.copysign(self.value)
            } else {
                next
            }
        } else {
            next
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn est(value: f64, ok: bool) -> Option<Estimate> {
        Some(Estimate {
            value,
            ok,
            ci95: 0.0,
        })
    }

    #[test]
    fn only_valid_plausible_estimates_move_the_value() {
        let mut g = Gate::new(35.0);
        g.update(est(20.0, false), (0.25, 4.0), 0.0, 0.0, 0.0, 0.02);
        assert_eq!((g.value(), g.verdict()), (35.0, Verdict::NotOk));
        g.update(est(f64::NAN, true), (0.25, 4.0), 0.0, 0.0, 0.0, 0.02);
        assert_eq!((g.value(), g.verdict()), (35.0, Verdict::NotFinite));
        g.update(est(-20.0, true), (0.25, 4.0), 0.0, 0.0, 0.0, 0.02);
        assert_eq!((g.value(), g.verdict()), (35.0, Verdict::Implausible));
        g.update(est(200.0, true), (0.25, 4.0), 0.0, 0.0, 0.0, 0.02);
        assert_eq!(g.verdict(), Verdict::Implausible);
        g.update(est(17.5, true), (0.25, 4.0), 0.0, 0.0, 0.0, 0.02);
        assert_eq!((g.value(), g.verdict()), (17.5, Verdict::Accepted));
        // The last good value is kept when the estimator stops.
        g.update(est(0.0, false), (0.25, 4.0), 0.0, 0.0, 0.0, 0.02);
        assert_eq!(g.value(), 17.5);
        g.update(None, (0.25, 4.0), 0.0, 0.0, 0.0, 0.02);
        assert_eq!(g.value(), 17.5);
    }

    #[test]
    fn a_falling_value_halves_no_faster_than_the_rate_allows() {
        let mut g = Gate::new(35.0);
        let rate = std::f64::consts::LN_2;
        // An estimate of a quarter, taken at once (tau 0): 50 steps = 1 s only halve it.
        for _ in 0..50 {
            g.update(est(8.75, true), (0.25, 4.0), 0.0, 0.0, rate, 0.02);
        }
        assert!((g.value() - 17.5).abs() < 1e-9, "{}", g.value());
        // Rising (a lower loop gain) is not limited.
        g.update(est(35.0, true), (0.25, 4.0), 0.0, 0.0, rate, 0.02);
        assert_eq!(g.value(), 35.0);
    }

    #[test]
    fn the_value_lags_with_the_time_constant() {
        let mut g = Gate::new(10.0);
        for _ in 0..25 {
            g.update(est(20.0, true), (0.25, 4.0), 0.0, 0.5, 0.0, 0.02);
        }
        let expected = 20.0 - 10.0 * (-1.0f64).exp();
        assert!((g.value() - expected).abs() < 1e-9, "{}", g.value());
    }

    #[test]
    fn the_target_moves_by_the_interval_toward_the_lower_loop_gain() {
        let with_interval = |value: f64, ci95: f64| {
            Some(Estimate {
                value,
                ok: true,
                ci95,
            })
        };
        // An undershoot of a quarter, its interval 6 wide: the inversion takes 32.
        let mut g = Gate::new(35.0);
        g.update(with_interval(26.0, 6.0), (0.45, 3.0), 1.0, 0.0, 0.0, 0.02);
        assert!((g.value() - 32.0).abs() < 1e-12, "{}", g.value());
        // The same for a negative derivative: toward the larger magnitude.
        let mut g = Gate::new(-35.0);
        g.update(with_interval(-26.0, 6.0), (0.45, 3.0), 1.0, 0.0, 0.0, 0.02);
        assert!((g.value() + 32.0).abs() < 1e-12, "{}", g.value());
        // Never beyond the accepted range; without a shift, the estimate itself.
        let mut g = Gate::new(35.0);
        g.update(with_interval(100.0, 20.0), (0.45, 3.0), 1.0, 0.0, 0.0, 0.02);
        assert_eq!(g.value(), 105.0);
        g.update(with_interval(26.0, 6.0), (0.45, 3.0), 0.0, 0.0, 0.0, 0.02);
        assert_eq!(g.value(), 26.0);
        // An interval that is not a number is not used, nor is its estimate.
        g.update(
            with_interval(30.0, f64::NAN),
            (0.45, 3.0),
            1.0,
            0.0,
            0.0,
            0.02,
        );
        assert_eq!((g.value(), g.verdict()), (26.0, Verdict::NotFinite));
    }
}
