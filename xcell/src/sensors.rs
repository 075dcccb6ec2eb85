//! IMU/GPS sensor models (thesis 2.4.8 and 4.1.4): a mixture of multiplicative and additive
//! seeded Gaussian noise on every sensed signal, and the optional avionics-suspension
//! resonance (f_p^s, f_q^s, f_r^s, ξ^s of Table 2.2) on the rate gyros.

use serde::{Deserialize, Serialize};

use crate::params::Params;
use crate::rng::Gaussian;

/// Number of sensed signals.
pub const N_SENSED: usize = 19;

/// The sensed signals, in output order: the names heli.fmu publishes and the estimator and
/// controller connect to.
pub const SENSED: [&str; N_SENSED] = [
    "u", "v", "w", "phi", "theta", "psi", "p", "q", "r", "a1", "b1", "ax", "ay", "az", "p_dot",
    "q_dot", "r_dot", "a1_dot", "b1_dot",
];

/// Units of the sensed signals.
pub const SENSED_UNITS: [&str; N_SENSED] = [
    "m/s", "m/s", "m/s", "rad", "rad", "rad", "rad/s", "rad/s", "rad/s", "rad", "rad", "m/s2",
    "m/s2", "m/s2", "rad/s2", "rad/s2", "rad/s2", "rad/s", "rad/s",
];

/// What each sensed signal is.
pub const SENSED_DESCRIPTIONS: [&str; N_SENSED] = [
    "body velocity u (GPS-derived)",
    "body velocity v (GPS-derived)",
    "body velocity w (GPS-derived)",
    "roll angle phi (attitude estimate)",
    "pitch angle theta (attitude estimate)",
    "heading psi (attitude estimate)",
    "roll rate p (rate gyro)",
    "pitch rate q (rate gyro)",
    "yaw rate r (rate gyro)",
    "longitudinal flapping a1, positive disc back",
    "lateral flapping b1, positive disc right",
    "body-axis acceleration du/dt as in thesis 4.5.6 (not the specific force an accelerometer reads)",
    "body-axis acceleration dv/dt as in thesis 4.5.6 (not the specific force an accelerometer reads)",
    "body-axis acceleration dw/dt as in thesis 4.5.6 (not the specific force an accelerometer reads)",
    "roll acceleration dp/dt",
    "pitch acceleration dq/dt",
    "yaw acceleration dr/dt",
    "longitudinal flapping rate da1/dt",
    "lateral flapping rate db1/dt",
];

/// Reference magnitudes that set the additive noise of each group of signals.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NoiseScales {
    /// Velocities u v w (m/s).
    pub velocity: f64,
    /// Attitude φ θ ψ (rad).
    pub attitude: f64,
    /// Rates p q r (rad/s).
    pub rate: f64,
    /// Flapping a1 b1 (rad).
    pub flapping: f64,
    /// Accelerations ax ay az (m/s²).
    pub acceleration: f64,
    /// Angular accelerations ṗ q̇ ṙ (rad/s²).
    pub angular_acceleration: f64,
    /// Flapping rates ȧ1 ḃ1 (rad/s).
    pub flapping_rate: f64,
}

impl Default for NoiseScales {
    /// Magnitudes of the responses to the identification flights of thesis 4.6, so that
    /// `sensor_noise` = 0.05 gives noise of 5% of a typical excursion.
    fn default() -> Self {
        Self {
            velocity: 1.0,
            attitude: 0.05,
            rate: 0.2,
            flapping: 0.01,
            acceleration: 1.0,
            angular_acceleration: 5.0,
            flapping_rate: 0.1,
        }
    }
}

impl NoiseScales {
    /// Every scale times `factor` (the additive noise made larger or smaller, the
    /// multiplicative part unchanged).
    pub fn scaled(&self, factor: f64) -> Self {
        Self {
            velocity: self.velocity * factor,
            attitude: self.attitude * factor,
            rate: self.rate * factor,
            flapping: self.flapping * factor,
            acceleration: self.acceleration * factor,
            angular_acceleration: self.angular_acceleration * factor,
            flapping_rate: self.flapping_rate * factor,
        }
    }

    /// The scale of each sensed signal.
    pub fn per_signal(&self) -> [f64; N_SENSED] {
        let s = self;
        [
            s.velocity,
            s.velocity,
            s.velocity,
            s.attitude,
            s.attitude,
            s.attitude,
            s.rate,
            s.rate,
            s.rate,
            s.flapping,
            s.flapping,
            s.acceleration,
            s.acceleration,
            s.acceleration,
            s.angular_acceleration,
            s.angular_acceleration,
            s.angular_acceleration,
            s.flapping_rate,
            s.flapping_rate,
        ]
    }
}

/// The normal samples of one sensor sampling instant: drawn once per communication point,
/// so re-reading the outputs never changes them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NoiseDraw {
    /// n₁ of each signal (multiplicative part).
    pub multiplicative: [f64; N_SENSED],
    /// n₂ of each signal (additive part).
    pub additive: [f64; N_SENSED],
}

impl NoiseDraw {
    /// No noise.
    pub fn zero() -> Self {
        Self {
            multiplicative: [0.0; N_SENSED],
            additive: [0.0; N_SENSED],
        }
    }

    /// Fresh samples from `rng`.
    pub fn draw(rng: &mut Gaussian) -> Self {
        let mut d = Self::zero();
        for i in 0..N_SENSED {
            d.multiplicative[i] = rng.sample();
            d.additive[i] = rng.sample();
        }
        d
    }

    /// Applies y (1 + f n₁) + f s n₂ to each signal: `fraction` f, reference scales s.
    pub fn apply(
        &self,
        truth: &[f64; N_SENSED],
        fraction: f64,
        scales: &[f64; N_SENSED],
    ) -> [f64; N_SENSED] {
        let mut out = *truth;
        for i in 0..N_SENSED {
            out[i] = truth[i] * (1.0 + fraction * self.multiplicative[i])
                + fraction * scales[i] * self.additive[i];
        }
        out
    }
}

/// Number of states of the suspension model (three second-order filters).
pub const SUSPENSION_STATES: usize = 6;

/// Rates of the suspension filters driven by the true body rates; the IMU reads x[0], x[2], x[4].
pub fn suspension_rates(p: &Params, x: &[f64], rates: [f64; 3], dx: &mut [f64]) {
    let f = [p.f_p_s, p.f_q_s, p.f_r_s];
    for i in 0..3 {
        let w = 2.0 * std::f64::consts::PI * f[i];
        dx[2 * i] = x[2 * i + 1];
        dx[2 * i + 1] = w * w * (rates[i] - x[2 * i]) - 2.0 * p.xi_s * w * x[2 * i + 1];
    }
}
