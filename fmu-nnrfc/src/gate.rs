//! Which derivative the inversion uses: the estimator's value while it is valid (`.ok`,
//! finite, the a priori sign, within a factor of the a priori value), else the last value
//! accepted, else the a priori one; approached through a first-order lag so that a new
//! estimate never steps the loop gain, and never falling in magnitude faster than a set rate:
//! the inversion divides by these values, so a falling one raises the loop gain, and an
//! estimate that undershoots for a second must not raise it faster than the margins allow.
//! An accepted estimate may be moved by a multiple of its 95% half-width toward the larger
//! magnitude, the side on which the inversion's loop gain falls: an estimate whose interval
//! holds the aircraft's value then raises the loop gain at most by chance. An estimate that
//! is not `.ok` is not taken, but where asked its interval still counts as evidence against
//! the value in use: when that value lies outside the interval (a derivative that has just
//! changed, whose interval is still too wide for `.ok`), the value moves to the interval's
//! nearer edge. Where asked, a `.ok` estimate whose interval holds the a priori value is no
//! evidence against it, and the a priori value stays in use (a significance test).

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
    /// `.ok` is false, but the interval rules out the value in use, which moved to the
    /// interval's nearer edge.
    Bounded,
    /// `.ok`, but within the significance band of the a priori value, which is kept.
    Consistent,
    /// NaN or infinite.
    NotFinite,
    /// The opposite sign of the a priori value, or beyond the ratio.
    Implausible,
}

/// What the gate takes from an estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Acceptance {
    /// An estimate is taken between `range.0` and `range.1` times the a priori value.
    pub range: (f64, f64),
    /// A taken estimate is moved this many half-widths (`ci95`) toward the larger magnitude.
    pub interval_shift: f64,
    /// An estimate that is not `.ok` keeps the value in use within itself ± this many
    /// half-widths (0: never) ...
    pub bound_shift: f64,
    /// ... if its half-width is at most this fraction of its value.
    pub bound_width: f64,
    /// A `.ok` estimate within this many half-widths of the a priori value is not evidence
    /// against it: the target is the a priori value (0: never).
    pub significance: f64,
}

impl Acceptance {
    /// Within `range`, the estimate itself, nothing from estimates that are not `.ok`.
    pub const fn within(range: (f64, f64)) -> Self {
        Self {
            range,
            interval_shift: 0.0,
            bound_shift: 0.0,
            bound_width: 0.0,
            significance: 0.0,
        }
    }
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
    /// rate: ln 2 halves it in no less than a second; 0 or infinite: no limit). A `.ok`
    /// estimate within the acceptance range is taken, its target the estimate moved
    /// `interval_shift` half-widths (`ci95`) toward the larger magnitude, kept within the
    /// range, unless it lies within `significance` half-widths of the a priori value: then
    /// the target is the a priori value. An estimate of the a priori sign that is not `.ok`
    /// but reports an interval no wider than `bound_width` of its value, with the target
    /// outside the estimate ± `bound_shift` half-widths, moves the target to that band's
    /// nearer edge if the edge is in the range.
    pub fn update(
        &mut self,
        estimate: Option<Estimate>,
        rule: &Acceptance,
        tau: f64,
        fall_rate: f64,
        h: f64,
    ) {
        let Acceptance {
            range,
            interval_shift,
            bound_shift,
            bound_width,
            significance,
        } = *rule;
        self.verdict = match estimate {
            None => Verdict::Disabled,
            Some(e) if !e.value.is_finite() || !e.ci95.is_finite() => {
                if e.ok {
                    Verdict::NotFinite
                } else {
                    Verdict::NotOk
                }
            }
            Some(e) if !e.ok => {
                // The value taken is the edge, not the estimate: the edge must be in the
                // acceptance range (an estimate below it, as errors in variables make a
                // noisy halved B_lat, may still bound the value from above).
                let q = e.value / self.apriori;
                let half = bound_shift * (e.ci95 / self.apriori).abs();
                let (low, high) = (q - half, q + half);
                let t = self.target / self.apriori;
                let usable = bound_shift > 0.0
                    && e.ci95 > 0.0
                    && e.ci95 <= bound_width * e.value.abs()
                    && q > 0.0;
                let edge = if high < t { high } else { low };
                if usable && (high < t || low > t) && (range.0..=range.1).contains(&edge) {
                    self.target = self.apriori * edge;
                    Verdict::Bounded
                } else {
                    Verdict::NotOk
                }
            }
            Some(e) => {
                let q = e.value / self.apriori;
                if !(q > 0.0 && q <= range.1 && q >= range.0) {
                    Verdict::Implausible
                } else if significance > 0.0
                    && (e.value - self.apriori).abs() <= significance * e.ci95
                {
                    self.target = self.apriori;
                    Verdict::Consistent
                } else {
                    let shifted = q * (1.0 + interval_shift * (e.ci95 / e.value).abs());
                    self.target = self.apriori * shifted.clamp(range.0, range.1);
                    Verdict::Accepted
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

    /// Estimates taken from a quarter to four times a priori, as they come.
    const WIDE: Acceptance = Acceptance::within((0.25, 4.0));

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
        g.update(est(20.0, false), &WIDE, 0.0, 0.0, 0.02);
        assert_eq!((g.value(), g.verdict()), (35.0, Verdict::NotOk));
        g.update(est(f64::NAN, true), &WIDE, 0.0, 0.0, 0.02);
        assert_eq!((g.value(), g.verdict()), (35.0, Verdict::NotFinite));
        g.update(est(-20.0, true), &WIDE, 0.0, 0.0, 0.02);
        assert_eq!((g.value(), g.verdict()), (35.0, Verdict::Implausible));
        g.update(est(200.0, true), &WIDE, 0.0, 0.0, 0.02);
        assert_eq!(g.verdict(), Verdict::Implausible);
        g.update(est(17.5, true), &WIDE, 0.0, 0.0, 0.02);
        assert_eq!((g.value(), g.verdict()), (17.5, Verdict::Accepted));
        // The last good value is kept when the estimator stops.
        g.update(est(0.0, false), &WIDE, 0.0, 0.0, 0.02);
        assert_eq!(g.value(), 17.5);
        g.update(None, &WIDE, 0.0, 0.0, 0.02);
        assert_eq!(g.value(), 17.5);
    }

    #[test]
    fn a_falling_value_halves_no_faster_than_the_rate_allows() {
        let mut g = Gate::new(35.0);
        let rate = std::f64::consts::LN_2;
        // An estimate of a quarter, taken at once (tau 0): 50 steps = 1 s only halve it.
        for _ in 0..50 {
            g.update(est(8.75, true), &WIDE, 0.0, rate, 0.02);
        }
        assert!((g.value() - 17.5).abs() < 1e-9, "{}", g.value());
        // Rising (a lower loop gain) is not limited.
        g.update(est(35.0, true), &WIDE, 0.0, rate, 0.02);
        assert_eq!(g.value(), 35.0);
    }

    #[test]
    fn the_value_lags_with_the_time_constant() {
        let mut g = Gate::new(10.0);
        for _ in 0..25 {
            g.update(est(20.0, true), &WIDE, 0.5, 0.0, 0.02);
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
        let whole = Acceptance {
            interval_shift: 1.0,
            ..Acceptance::within((0.45, 3.0))
        };
        let take = |g: &mut Gate, e, rule: &Acceptance| g.update(e, rule, 0.0, 0.0, 0.02);
        // An undershoot of a quarter, its interval 6 wide: the inversion takes 32.
        let mut g = Gate::new(35.0);
        take(&mut g, with_interval(26.0, 6.0), &whole);
        assert!((g.value() - 32.0).abs() < 1e-12, "{}", g.value());
        // The same for a negative derivative: toward the larger magnitude.
        let mut g = Gate::new(-35.0);
        take(&mut g, with_interval(-26.0, 6.0), &whole);
        assert!((g.value() + 32.0).abs() < 1e-12, "{}", g.value());
        // Never beyond the accepted range; without a shift, the estimate itself.
        let mut g = Gate::new(35.0);
        take(&mut g, with_interval(100.0, 20.0), &whole);
        assert_eq!(g.value(), 105.0);
        take(
            &mut g,
            with_interval(26.0, 6.0),
            &Acceptance::within((0.45, 3.0)),
        );
        assert_eq!(g.value(), 26.0);
        // An interval that is not a number is not used, nor is its estimate.
        take(&mut g, with_interval(30.0, f64::NAN), &whole);
        assert_eq!((g.value(), g.verdict()), (26.0, Verdict::NotFinite));
    }

    /// An estimate that is not `.ok`: with the rule on (bound shift 1), a halved B_lat whose
    /// interval is too wide for `.ok` but excludes the a priori value moves the target to
    /// the interval's upper edge, and a doubled one to its lower edge; nothing moves when
    /// the interval holds the value in use, when it is not reported (0: not connected) or
    /// wider than half the value, or when the edge is outside the acceptance range.
    #[test]
    fn an_interval_that_rules_out_the_value_in_use_moves_it_to_its_edge() {
        let not_ok = |value: f64, ci95: f64| {
            Some(Estimate {
                value,
                ok: false,
                ci95,
            })
        };
        let step = |g: &mut Gate, e, bound_shift| {
            g.update(
                e,
                &Acceptance {
                    range: (0.45, 3.0),
                    interval_shift: 0.5,
                    bound_shift,
                    bound_width: 0.5,
                    significance: 0.0,
                },
                0.0,
                0.0,
                0.02,
            );
        };
        let expect = |g: &Gate, value: f64, verdict: Verdict| {
            assert!(
                (g.value() - value).abs() < 1e-12,
                "{} for {value}",
                g.value()
            );
            assert_eq!(g.verdict(), verdict);
        };
        let mut g = Gate::new(35.0);
        step(&mut g, not_ok(20.0, 9.0), 0.0);
        expect(&g, 35.0, Verdict::NotOk);
        step(&mut g, not_ok(20.0, 9.0), 1.0);
        expect(&g, 29.0, Verdict::Bounded);
        // Held there while the interval allows it; lowered again when it narrows.
        step(&mut g, not_ok(22.0, 9.0), 1.0);
        expect(&g, 29.0, Verdict::NotOk);
        step(&mut g, not_ok(19.0, 6.0), 1.0);
        expect(&g, 25.0, Verdict::Bounded);
        // An estimate below the acceptance floor bounds the value if its edge is above it
        // (the edge is what is taken); never one whose edge is below the floor, one of the
        // other sign, or one without an interval.
        step(&mut g, not_ok(14.0, 3.0), 1.0);
        expect(&g, 17.0, Verdict::Bounded);
        let mut g = Gate::new(35.0);
        // Nor one whose interval is wider than half its value (bound_width 0.5): an estimate
        // of 17 ± 15 says nothing the a priori value has to yield to.
        for e in [
            not_ok(10.0, 1.0),
            not_ok(-20.0, 1.0),
            not_ok(20.0, 0.0),
            not_ok(17.0, 15.0),
        ] {
            step(&mut g, e, 1.0);
            expect(&g, 35.0, Verdict::NotOk);
        }
        // A doubled control power, not yet `.ok`: raised to the interval's lower edge (the
        // loop gain falls); not beyond the acceptance range.
        step(&mut g, not_ok(70.0, 12.0), 1.0);
        expect(&g, 58.0, Verdict::Bounded);
        step(&mut g, not_ok(140.0, 20.0), 1.0);
        expect(&g, 58.0, Verdict::NotOk);
        // A negative derivative: toward the larger magnitude as well.
        let mut g = Gate::new(-35.0);
        step(&mut g, not_ok(-20.0, 9.0), 1.0);
        expect(&g, -29.0, Verdict::Bounded);
        // A `.ok` estimate replaces the bound as before.
        g.update(
            Some(Estimate {
                value: -17.5,
                ok: true,
                ci95: 1.0,
            }),
            &Acceptance {
                range: (0.45, 3.0),
                interval_shift: 0.5,
                bound_shift: 1.0,
                bound_width: 0.5,
                significance: 0.0,
            },
            0.0,
            0.0,
            0.02,
        );
        expect(&g, -18.0, Verdict::Accepted);
    }

    /// With a significance of 1, a `.ok` flapping estimate whose interval holds the a priori
    /// value leaves (or puts) the a priori value in use; one whose interval excludes it is
    /// taken; a significance of 0 takes both.
    #[test]
    fn an_estimate_whose_interval_holds_the_apriori_value_is_not_taken() {
        let ok = |value: f64, ci95: f64| {
            Some(Estimate {
                value,
                ok: true,
                ci95,
            })
        };
        let rule = |significance| Acceptance {
            significance,
            ..Acceptance::within((1.0 / 1.3, 1.3))
        };
        let mut g = Gate::new(-8.35);
        // The trained hover state that lost k = 2: -6.86 +- 1.61 holds -8.35.
        g.update(ok(-6.86, 1.61), &rule(1.0), 0.0, 0.0, 0.02);
        assert_eq!((g.value(), g.verdict()), (-8.35, Verdict::Consistent));
        g.update(ok(-6.86, 1.61), &rule(0.0), 0.0, 0.0, 0.02);
        assert_eq!((g.value(), g.verdict()), (-6.86, Verdict::Accepted));
        // Back to a priori once an estimate is consistent with it again.
        g.update(ok(-8.0, 0.5), &rule(1.0), 0.0, 0.0, 0.02);
        assert_eq!((g.value(), g.verdict()), (-8.35, Verdict::Consistent));
        // A time constant 20% longer, identified to +-0.5: taken.
        g.update(ok(-6.96, 0.5), &rule(1.0), 0.0, 0.0, 0.02);
        assert_eq!((g.value(), g.verdict()), (-6.96, Verdict::Accepted));
        // Without an interval (not connected) nothing is consistent but a priori itself.
        g.update(ok(-8.0, 0.0), &rule(1.0), 0.0, 0.0, 0.02);
        assert_eq!((g.value(), g.verdict()), (-8.0, Verdict::Accepted));
    }
}
