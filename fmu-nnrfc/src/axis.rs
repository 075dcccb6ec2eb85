//! Dynamic inversion of one attitude axis through its flapping state (thesis 4.5.6, 5.2):
//!
//! ```text
//! y' = rate,  rate' = S·f,  f' = F·f − rate + C·δ     (roll: S = L_b1, F = B_b1, C = B_lat)
//! ⇒ y''' = S (F f − rate + C δ)
//! δ = (ν / S − F f + rate) / C,   ν = y_r''' + k2 (y_r'' − S f) + k1 (y_r' − rate) + k0 (y_r − y) − ν_ad
//! ```
//!
//! with y, f perturbations from trim, [k0 k1 k2] the desired error dynamics and ν_ad the
//! adaptive element's estimate of the inversion error.

use serde::{Deserialize, Serialize};

use crate::reference_model::ReferenceState;

/// The model of one axis the inversion uses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AxisModel {
    /// Flapping spring S: L_b1 or M_a1 (1/s²).
    pub spring: f64,
    /// Flapping decay F: B_b1 or A_a1 (1/s).
    pub flap: f64,
    /// Control sensitivity C: B_lat or A_lon (1/s).
    pub control: f64,
}

impl AxisModel {
    /// dy'''/dδ = S·C: what one radian of cyclic buys in jerk (1/s³).
    pub fn effectiveness(&self) -> f64 {
        self.spring * self.control
    }
}

/// The measured state of one axis, as perturbations from trim.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct AxisState {
    /// Attitude y: φ or θ (rad).
    pub attitude: f64,
    /// Body rate: p or q (rad/s).
    pub rate: f64,
    /// Flapping f: b1 or a1 (rad).
    pub flapping: f64,
    /// Measured angular acceleration p' or q' (rad/s²), if the law uses it instead of the
    /// model's S·f (a wrong spring then shows as an inversion error, not as a wrong error).
    pub acceleration: Option<f64>,
}

impl AxisState {
    /// The acceleration the law tracks: measured, else the model's S·f (rad/s²).
    pub fn acceleration(&self, model: &AxisModel) -> f64 {
        self.acceleration.unwrap_or(model.spring * self.flapping)
    }
}

/// What the law gives for one axis.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct AxisCommand {
    /// Pseudo-control ν: the jerk asked for (rad/s³).
    pub nu: f64,
    /// Cyclic the inversion asks for, before the limit (rad).
    pub delta: f64,
    /// Tracking error [y_r − y, y_r' − rate, y_r'' − S f] (rad, rad/s, rad/s²).
    pub error: [f64; 3],
}

/// The inversion law for one axis with error-dynamics gains `k` = [k0, k1, k2].
pub fn invert(
    k: &[f64; 3],
    model: &AxisModel,
    reference: &ReferenceState,
    reference_jerk: f64,
    state: &AxisState,
    nu_ad: f64,
) -> AxisCommand {
    let error = [
        reference.y - state.attitude,
        reference.y_dot - state.rate,
        reference.y_ddot - state.acceleration(model),
    ];
    let nu = reference_jerk + k[2] * error[2] + k[1] * error[1] + k[0] * error[0] - nu_ad;
    let delta = (nu / model.spring - model.flap * state.flapping + state.rate) / model.control;
    AxisCommand { nu, delta, error }
}

/// dδ/d[attitude, rate, flapping, measured acceleration] of [`invert`] at fixed ν_ad, for
/// a law with (`measured`) or without the measured acceleration.
pub fn state_gains(k: &[f64; 3], model: &AxisModel, measured: bool) -> [f64; 4] {
    let c = model.control;
    let (flapping, acceleration) = if measured {
        (-model.flap / c, -k[2] / model.effectiveness())
    } else {
        (-(k[2] + model.flap) / c, 0.0)
    };
    [
        -k[0] / model.effectiveness(),
        (1.0 - k[1] / model.spring) / c,
        flapping,
        acceleration,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    const ROLL: AxisModel = AxisModel {
        spring: 407.0,
        flap: -8.35,
        control: 35.07,
    };

    #[test]
    fn the_commanded_cyclic_delivers_the_pseudo_control_on_the_model() {
        let k = [768.0, 409.0, 15.8];
        let r = ReferenceState {
            y: 0.05,
            y_dot: 0.1,
            y_ddot: -0.3,
        };
        let s = AxisState {
            attitude: 0.01,
            rate: -0.02,
            flapping: 0.003,
            acceleration: None,
        };
        let c = invert(&k, &ROLL, &r, 1.5, &s, 0.7);
        let jerk = ROLL.spring * (ROLL.flap * s.flapping - s.rate + ROLL.control * c.delta);
        assert!((jerk - c.nu).abs() < 1e-9 * c.nu.abs().max(1.0));
    }

    #[test]
    fn the_gains_are_the_law_differentiated() {
        let k = [768.0, 409.0, 15.8];
        let r = ReferenceState::default();
        for measured in [false, true] {
            let g = state_gains(&k, &ROLL, measured);
            let base = AxisState {
                acceleration: measured.then_some(0.0),
                ..AxisState::default()
            };
            for (i, gain) in g.iter().enumerate() {
                let mut s = base;
                match i {
                    0 => s.attitude = 1e-3,
                    1 => s.rate = 1e-3,
                    2 => s.flapping = 1e-3,
                    _ => s.acceleration = s.acceleration.map(|a| a + 1e-3),
                }
                let d = invert(&k, &ROLL, &r, 0.0, &s, 0.0).delta
                    - invert(&k, &ROLL, &r, 0.0, &base, 0.0).delta;
                assert!(
                    (d / 1e-3 - gain).abs() < 1e-9,
                    "{measured} {i}: {} vs {gain}",
                    d / 1e-3
                );
            }
        }
    }
}
