//! An identical causal low-pass on every input and channel before they enter the window.
//! A static linear relation y = Σ a_i x_i holds between the filtered signals exactly when it
//! holds between the raw ones (the same linear filter on both sides), while sensor noise
//! above the cut-off is removed from regressors and targets alike: the equation-error
//! practice of prefiltering (Jategaonkar 2006, ch. 5).
//!
//! The filter is a second-order Butterworth section, discretized by the bilinear transform
//! with the cut-off prewarped; it starts at rest on the first sample.

use crate::window::SAMPLE_LEN;

/// Samples of the impulse response summed for [`Prefilter::noise_gain`] (the 4 Hz filter at
/// 50 Hz has decayed below 1e-12 of its peak by then).
const IMPULSE_SAMPLES: usize = 600;

/// A Butterworth low-pass per signal.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Prefilter {
    cutoff_hz: f64,
    /// Step the coefficients were made for (s).
    h: f64,
    b: [f64; 3],
    a: [f64; 2],
    /// Direct form II transposed states, two per signal.
    z: Vec<[f64; 2]>,
    started: bool,
}

impl Prefilter {
    /// A filter with cut-off `cutoff_hz`.
    pub fn new(cutoff_hz: f64) -> Self {
        Self {
            cutoff_hz,
            h: 0.0,
            b: [1.0, 0.0, 0.0],
            a: [0.0, 0.0],
            z: vec![[0.0; 2]; SAMPLE_LEN],
            started: false,
        }
    }

    /// Whether the filter holds one state per sample value (a filter read back from a
    /// serialized state).
    pub fn check(&self) -> Result<(), String> {
        if self.z.len() == SAMPLE_LEN && self.cutoff_hz > 0.0 && self.cutoff_hz.is_finite() {
            Ok(())
        } else {
            Err(format!(
                "prefilter of {} states at {} Hz",
                self.z.len(),
                self.cutoff_hz
            ))
        }
    }

    fn design(&mut self, h: f64) {
        // Prewarped analog cut-off, then the bilinear transform of ω²/(s² + √2 ω s + ω²).
        let nyquist_fraction = (self.cutoff_hz * h).min(0.49);
        let k = (std::f64::consts::PI * nyquist_fraction).tan();
        let norm = 1.0 / (1.0 + std::f64::consts::SQRT_2 * k + k * k);
        let b0 = k * k * norm;
        self.b = [b0, 2.0 * b0, b0];
        self.a = [
            2.0 * (k * k - 1.0) * norm,
            (1.0 - std::f64::consts::SQRT_2 * k + k * k) * norm,
        ];
        self.h = h;
    }

    /// One step of the section (b, a) from states `z`: the output for input `x`.
    fn section(b: &[f64; 3], a: &[f64; 2], z: &mut [f64; 2], x: f64) -> f64 {
        let y = b[0] * x + z[0];
        z[0] = b[1] * x - a[0] * y + z[1];
        z[1] = b[2] * x - a[1] * y;
        y
    }

    /// The variance of unit white noise after this filter and, when `differenced`, the
    /// difference between samples: the energy of that chain's impulse response (`None`
    /// before the first [`Prefilter::apply`] designed the filter).
    pub fn noise_gain(&self, differenced: bool) -> Option<f64> {
        if self.h <= 0.0 {
            return None;
        }
        let (mut z, mut before, mut energy) = ([0.0; 2], 0.0, 0.0);
        for k in 0..IMPULSE_SAMPLES {
            let y = Self::section(&self.b, &self.a, &mut z, if k == 0 { 1.0 } else { 0.0 });
            let e = if differenced { y - before } else { y };
            energy += e * e;
            before = y;
        }
        Some(energy)
    }

    /// Filters one sample in place; `h` is the sampling step (s).
    pub fn apply(&mut self, sample: &mut [f64; SAMPLE_LEN], h: f64) {
        if h != self.h {
            self.design(h);
        }
        if !self.started {
            // At rest on the first sample: the output equals the input from the start.
            for (z, &x) in self.z.iter_mut().zip(sample.iter()) {
                let y = x;
                z[1] = self.b[2] * x - self.a[1] * y;
                z[0] = self.b[1] * x - self.a[0] * y + z[1];
            }
            self.started = true;
            return;
        }
        for (z, x) in self.z.iter_mut().zip(sample.iter_mut()) {
            *x = Self::section(&self.b, &self.a, z, *x);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_dc_gain_rest_start_and_attenuation_above_the_cut_off() {
        let mut f = Prefilter::new(4.0);
        for _ in 0..200 {
            let mut s = [0.3; SAMPLE_LEN];
            f.apply(&mut s, 0.02);
            assert!(
                (s[0] - 0.3).abs() < 1e-12,
                "a constant passes unchanged: {}",
                s[0]
            );
        }
        // A 20 Hz tone at 50 Hz sampling is cut by far more than 10.
        let mut f = Prefilter::new(4.0);
        let mut peak: f64 = 0.0;
        for k in 0..500 {
            let mut s = [0.0; SAMPLE_LEN];
            s[0] = (2.0 * std::f64::consts::PI * 20.0 * k as f64 * 0.02).sin();
            f.apply(&mut s, 0.02);
            if k > 100 {
                peak = peak.max(s[0].abs());
            }
        }
        assert!(peak < 0.1, "{peak}");
    }

    #[test]
    fn the_noise_gain_is_known_only_once_designed_and_bracketed_by_the_plain_cases() {
        let mut f = Prefilter::new(4.0);
        assert_eq!(f.noise_gain(false), None, "not designed yet");
        f.apply(&mut [0.0; SAMPLE_LEN], 0.02);
        let absolute = f.noise_gain(false).expect("designed");
        let differenced = f.noise_gain(true).expect("designed");
        // A low-pass passes less than all of white noise, its differences less still.
        assert!(0.0 < differenced && differenced < absolute && absolute < 1.0);
        // A pass-through section is the unfiltered case: 1, and 2 for differences.
        let mut through = Prefilter::new(4.0);
        through.apply(&mut [0.0; SAMPLE_LEN], 0.02);
        through.b = [1.0, 0.0, 0.0];
        through.a = [0.0, 0.0];
        assert_eq!(through.noise_gain(false), Some(1.0));
        assert_eq!(through.noise_gain(true), Some(2.0));
    }
}
