//! How noisy each sensed input is, measured online, and how much of that noise reaches the
//! regressors: what the errors-in-variables correction of the window's least-squares fit
//! is computed from ([`crate::equation_error`], [`crate::Variant::noise_correction`]).
//!
//! The third difference of a sampled signal, x_k − 3x_{k−1} + 3x_{k−2} − x_{k−3}, is h³ times
//! its third derivative for the flight's own motion (small at 50 Hz: the rotor's fastest
//! mode, 1/τ_e = 8.35 rad/s, gives about 1% of a sensor's noise) and for white noise of
//! variance σ² has variance 20σ². Its median absolute value over the window, over 0.6745
//! (the normal's quartile), is therefore a robust estimate of σ√20 that the edges of a
//! manoeuvre (a few samples of a 3211's pulse) do not move. The commanded control deltas
//! are known exactly and have no noise.
//!
//! The regressors are the samples after the prefilter, and in the MDM their differences, so
//! the noise reaching them is the raw variance times the energy of that chain's impulse
//! response ([`crate::prefilter::Prefilter::noise_gain`]).
//!
//! The estimate is only as good as the window is long: the third differences of successive
//! samples overlap, and over the estimator's default window of 100 samples the variance of
//! unit white noise came out between 0.62 and 2.13 on ten independent signals (0.87-1.28
//! over 500). That scatter goes straight into the correction; a longer memory for the noise
//! level (it changes slowly) is the obvious improvement, not yet measured.

use crate::config::MAX_WINDOW;
use crate::signals::FIRST_CONTROL;

/// Sensed inputs (the states before the first control delta).
pub const N_SENSED: usize = FIRST_CONTROL;
/// Normal quartile: the median of |z| for z standard normal.
const NORMAL_MEDIAN_ABS: f64 = 0.674_489_750_196_081_7;
/// Variance of the third difference of unit white noise (1 + 9 + 9 + 1).
const THIRD_DIFFERENCE_GAIN: f64 = 20.0;

/// The third differences of each sensed input over the window.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NoiseMonitor {
    /// The last three raw samples of each sensed input (newest first).
    last: [[f64; 3]; N_SENSED],
    /// Raw samples seen (the first three give no difference).
    seen: u64,
    /// |third difference| per sample, ring of `capacity` rows of `N_SENSED`.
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
            last: [[0.0; 3]; N_SENSED],
            seen: 0,
            magnitudes: vec![0.0; capacity.max(1) * N_SENSED],
            capacity: capacity.max(1),
            filled: 0,
            next: 0,
        }
    }

    /// Takes the raw (unfiltered) sensed inputs of one sample.
    pub fn push(&mut self, raw: &[f64]) {
        let ready = self.seen >= 3;
        let row = self.next;
        for (i, (&x, last)) in raw.iter().zip(&mut self.last).enumerate() {
            if ready {
                let d3 = x - 3.0 * last[0] + 3.0 * last[1] - last[2];
                self.magnitudes[row * N_SENSED + i] = d3.abs();
            }
            *last = [x, last[0], last[1]];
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
        sigma * sigma / THIRD_DIFFERENCE_GAIN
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
