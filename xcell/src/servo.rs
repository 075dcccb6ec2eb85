//! Servo actuators (thesis 2.4.7): H(s) = (s/104 + 1)/(s/33 + 1) · ωn² / (s² + 2ζωn s + ωn²).
//!
//! Realised as a second-order section (position x1, rate x2) followed by the lead-lag
//! (b/a)(1 + (a − b)/(s + b)) with state z: y = (b/a)(x1 + (a − b) z), ż = x1 − b z. The output
//! depends on the states only (relative degree 2), so no input feeds through.

use serde::{Deserialize, Serialize};

/// Zero of the lead-lag (rad/s).
pub const LEAD_ZERO: f64 = 104.0;
/// Pole of the lead-lag (rad/s).
pub const LEAD_POLE: f64 = 33.0;

/// A servo model: natural frequency and damping of its second-order part.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Servo {
    /// ωn (rad/s).
    pub omega_n: f64,
    /// ζ (1).
    pub zeta: f64,
}

/// Futaba S9402 (cyclic and collective): ωn = 33 rad/s, ζ = 0.5.
pub const S9402: Servo = Servo {
    omega_n: 33.0,
    zeta: 0.5,
};
/// Futaba S9450 (tail rotor pitch): ωn = 44 rad/s, ζ = 0.6.
pub const S9450: Servo = Servo {
    omega_n: 44.0,
    zeta: 0.6,
};

/// Number of states of one servo.
pub const SERVO_STATES: usize = 3;

impl Servo {
    /// The servo output (rad) from its states [x1, x2, z].
    pub fn output(&self, x: &[f64]) -> f64 {
        LEAD_POLE / LEAD_ZERO * (x[0] + (LEAD_ZERO - LEAD_POLE) * x[2])
    }

    /// State rates for command `u` (rad).
    pub fn rates(&self, x: &[f64], u: f64, dx: &mut [f64]) {
        let w = self.omega_n;
        dx[0] = x[1];
        dx[1] = w * w * (u - x[0]) - 2.0 * self.zeta * w * x[1];
        dx[2] = x[0] - LEAD_POLE * x[2];
    }

    /// The states at rest with output `y` (rad).
    pub fn steady_state(&self, y: f64) -> [f64; SERVO_STATES] {
        [y, 0.0, y / LEAD_POLE]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_dc_gain_and_rest_state() {
        for s in [S9402, S9450] {
            let x = s.steady_state(0.07);
            assert!((s.output(&x) - 0.07).abs() < 1e-15);
            let mut dx = [0.0; 3];
            s.rates(&x, 0.07, &mut dx);
            assert!(dx.iter().all(|d| d.abs() < 1e-15));
        }
    }
}
