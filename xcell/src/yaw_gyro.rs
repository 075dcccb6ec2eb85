//! Heading-lock yaw-rate gyro (thesis 2.5: a PI(D) loop on the yaw rate).
//!
//! The thesis gives no gains. The pedal δ_ped is scaled as tail rotor pitch: the gyro's
//! output perturbation is e + x_g with e = δ_ped − K_p^g r and ẋ_g = (K_i^g / K_p^g) e, so
//! a pedal step moves the tail pitch at once by the same amount (the bare-airframe N_ped
//! applies to the first instant), and in steady state the gyro holds r = δ_ped / K_p^g
//! (heading lock: zero drift in heading for zero pedal).

use serde::{Deserialize, Serialize};

/// Gyro gains.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct YawGyro {
    /// Tail pitch per yaw rate K_p^g (s): 0.08 s puts the yaw-rate loop crossover near
    /// 10 rad/s with the X-Cell's N_δr ≈ 130 rad/s² per rad, under the S9450 servo's 44 rad/s.
    pub kp: f64,
    /// Tail pitch per radian of heading error K_i^g (1): 0.2 places the heading-lock zero
    /// at K_i/K_p = 2.5 rad/s, a decade under the rate loop.
    pub ki: f64,
    /// Whether the gyro is in the loop; off, δ_ped goes to the tail servo directly.
    pub on: bool,
}

impl Default for YawGyro {
    fn default() -> Self {
        Self {
            kp: 0.08,
            ki: 0.2,
            on: true,
        }
    }
}

impl YawGyro {
    /// The tail pitch perturbation (rad) and the integrator rate (rad/s).
    pub fn output(&self, pedal: f64, r: f64, integrator: f64) -> (f64, f64) {
        if !self.on {
            return (pedal, 0.0);
        }
        let e = pedal - self.kp * r;
        (e + integrator, self.ki / self.kp * e)
    }
}
