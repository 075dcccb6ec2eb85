//! How noisy each sensed input is, measured online, and how much of that noise reaches the
//! regressors: what the errors-in-variables bias of the window's least-squares fit is
//! computed from ([`crate::equation_error`]), for the intervals' allowance
//! ([`crate::Variant::eiv_allowance`]) and the correction ([`crate::Variant::noise_correction`]).
//!
//! The fifth difference of a sampled signal, Σ (−1)^j C(5, j) x_{k−j}, is h⁵ times its fifth
//! derivative for the flight's own motion and for white noise of variance σ² has variance
//! C(10, 5) σ² = 252σ². Its median absolute value over the window, over 0.6745 (the normal's
//! quartile), is therefore a robust estimate of σ√252 that the edges of a manoeuvre (a few
//! samples of a 3211's pulse) do not move. Fifth, not third, differences: the closed loop's
//! injected square wave (31 and 39 rad/s) puts a response into the flapping angles that the
//! third difference read as noise where there was none (calm air, 20 m/s: σ 1.3e-4 rad on
//! b1, a fifth of the 5% sensors' 6.6e-4), which the correction then took out of B_lat (the
//! estimate in use ended 6-13% high); the fifth difference attenuates a 6 Hz component 12
//! times more relative to white noise and read 3.7e-5 there, and the same flight's noise
//! within the estimate's scatter in turbulence (measured on the recorded b1 and a1 of
//! closed-loop-eval's 5° case at 20 m/s with the excitation, seed 2011, calm and noisy). The commanded control deltas are known
//! exactly and have no noise.
//!
//! The regressors are the samples after the prefilter, and in the MDM their differences, so
//! the noise reaching them is the raw variance times the energy of that chain's impulse
//! response ([`crate::prefilter::Prefilter::noise_gain`]).
//!
//! The estimate is only as good as the window is long: the differences of successive samples
//! overlap, and over the estimator's default window of 100 samples the variance of unit
//! white noise came out between 0.64 and 1.46 on ten independent signals (0.81-1.30 over
//! 500; the third differences' 0.57-1.55 and 0.75-1.21 on draws of the same kind). That
//! scatter goes straight into the correction; a longer memory for the noise level (it
//! changes slowly) is the obvious improvement, not yet measured.

use crate::config::MAX_WINDOW;
use crate::signals::FIRST_CONTROL;

/// Sensed inputs (the states before the first control delta).
pub const N_SENSED: usize = FIRST_CONTROL;
/// Normal quartile: the median of |z| for z standard normal.
const NORMAL_MEDIAN_ABS: f64 = 0.674_489_750_196_081_7;
/// Order of the differences the noise is measured on.
const ORDER: usize = 5;
/// The fifth difference's coefficients, newest sample first.
const COEFFICIENTS: [f64; ORDER + 1] = [1.0, -5.0, 10.0, -10.0, 5.0, -1.0];
/// Variance of the fifth difference of unit white noise (the squared coefficients' sum).
const DIFFERENCE_GAIN: f64 = 252.0;

/// The fifth differences of each sensed input over the window.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NoiseMonitor {
    /// The last `ORDER` raw samples of each sensed input (newest first).
    last: [[f64; ORDER]; N_SENSED],
    /// Raw samples seen (the first `ORDER` give no difference).
    seen: u64,
    /// |fifth difference| per sample, ring of `capacity` rows of `N_SENSED`.
    magnitudes: Vec<f64>,
    capacity: usize,
    /// Rows filled and the next row written.
    filled: usize,
    next: usize,
}

impl NoiseMonitor {
    /// A monitor over the last `capacity` samples.
    pub fn new(capacity: usize) -> Self {
        Self {
            last: [[0.0; ORDER]; N_SENSED],
            seen: 0,
            magnitudes: vec![0.0; capacity.max(1) * N_SENSED],
            capacity: capacity.max(1),
            filled: 0,
            next: 0,
        }
    }

    /// Takes the raw (unfiltered) sensed inputs of one sample.
    pub fn push(&mut self, raw: &[f64]) {
        let ready = self.seen >= ORDER as u64;
        let row = self.next;
        for (i, (&x, last)) in raw.iter().zip(&mut self.last).enumerate() {
            if ready {
                let older: f64 = COEFFICIENTS[1..]
                    .iter()
                    .zip(last.iter())
                    .map(|(c, v)| c * v)
                    .sum();
                self.magnitudes[row * N_SENSED + i] = (x + older).abs();
            }
            last.rotate_right(1);
            last[0] = x;
        }
        self.seen += 1;
        if ready {
            self.next = (self.next + 1) % self.capacity;
            self.filled = (self.filled + 1).min(self.capacity);
        }
    }

    /// The raw noise variance of sensed input `input` over the window (0 before any
    /// difference).
    pub fn variance(&self, input: usize) -> f64 {
        let n = self.filled.min(MAX_WINDOW);
        if n == 0 || input >= N_SENSED {
            return 0.0;
        }
        let mut magnitudes = [0.0; MAX_WINDOW];
        for (m, r) in magnitudes.iter_mut().zip(0..n) {
            *m = self.magnitudes[r * N_SENSED + input];
        }
        let (_, median, _) = magnitudes[..n].select_nth_unstable_by(n / 2, f64::total_cmp);
        let sigma = *median / NORMAL_MEDIAN_ABS;
        sigma * sigma / DIFFERENCE_GAIN
    }

    /// Whether a monitor read back from a serialized state is sized for `capacity` samples
    /// and holds finite values; what is wrong if not.
    pub fn check(&self, capacity: usize) -> Result<(), String> {
        let sized = self.capacity == capacity.max(1)
            && self.magnitudes.len() == self.capacity * N_SENSED
            && self.filled <= self.capacity
            && self.next < self.capacity;
        if !sized {
            return Err(format!(
                "sensor-noise ring of {} values over {} samples for a window of {capacity}",
                self.magnitudes.len(),
                self.capacity
            ));
        }
        let finite = self.magnitudes.iter().all(|m| m.is_finite() && *m >= 0.0)
            && self.last.iter().flatten().all(|x| x.is_finite());
        if finite {
            Ok(())
        } else {
            Err("sensor-noise ring holds non-finite values".into())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use xcell::rng::Gaussian;

    #[test]
    fn white_noise_variance_is_recovered_and_a_smooth_manoeuvre_adds_little() {
        let sigma = 6.6e-4;
        let mut rng = Gaussian::new(7, 0);
        // Over 500 samples; over a 100-sample window the estimate scatters about twice as
        // widely (module documentation).
        let mut noisy = NoiseMonitor::new(500);
        let mut smooth = NoiseMonitor::new(500);
        for k in 0..600 {
            let t = k as f64 * 0.02;
            // A 1 Hz flapping excursion of 0.01 rad: ~50x the noise.
            let truth = 0.01 * (2.0 * std::f64::consts::PI * t).sin();
            let mut raw = [truth; N_SENSED];
            smooth.push(&raw);
            raw.iter_mut().for_each(|x| *x += sigma * rng.sample());
            noisy.push(&raw);
        }
        for i in 0..N_SENSED {
            let ratio = noisy.variance(i) / (sigma * sigma);
            assert!((0.75..1.35).contains(&ratio), "{ratio}");
        }
        for i in 0..N_SENSED {
            let v = smooth.variance(i);
            assert!(v < 0.01 * sigma * sigma, "{v}");
        }
    }
}
