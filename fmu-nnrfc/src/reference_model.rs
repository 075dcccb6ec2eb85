//! The reference model of one axis: a third-order command filter whose state (attitude, rate,
//! acceleration) and jerk are what the inversion tracks and feeds forward, moved back by the
//! pseudo-control the actuators could not deliver (pseudo-control hedging, Johnson and
//! Calise 2001), so the adaptive element never sees a saturation as a model error.

use serde::{Deserialize, Serialize};

use crate::config::DesiredDynamics;

/// Attitude, rate and acceleration of the reference (rad, rad/s, rad/s²).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ReferenceState {
    /// Attitude perturbation from trim (rad).
    pub y: f64,
    /// Its rate (rad/s).
    pub y_dot: f64,
    /// Its acceleration (rad/s²).
    pub y_ddot: f64,
}

/// The command filter of one axis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReferenceModel {
    gains: [f64; 3],
    state: ReferenceState,
}

impl ReferenceModel {
    /// At rest at zero with the response `dynamics`.
    pub fn new(dynamics: &DesiredDynamics) -> Self {
        Self {
            gains: dynamics.gains(),
            state: ReferenceState::default(),
        }
    }

    /// The present state.
    pub fn state(&self) -> ReferenceState {
        self.state
    }

    /// The jerk (rad/s³) for `command` (rad from trim) and hedge `hedge` (rad/s³).
    pub fn jerk(&self, command: f64, hedge: f64) -> f64 {
        jerk(&self.gains, &self.state, command, hedge)
    }

    /// Advances `h` seconds by RK4 with `command` and `hedge` held.
    pub fn advance(&mut self, command: f64, hedge: f64, h: f64) {
        let g = &self.gains;
        let f = |s: &ReferenceState| [s.y_dot, s.y_ddot, jerk(g, s, command, hedge)];
        let add = |s: &ReferenceState, d: &[f64; 3], k: f64| ReferenceState {
            y: s.y + k * d[0],
            y_dot: s.y_dot + k * d[1],
            y_ddot: s.y_ddot + k * d[2],
        };
        let s0 = self.state;
        let k1 = f(&s0);
        let k2 = f(&add(&s0, &k1, h / 2.0));
        let k3 = f(&add(&s0, &k2, h / 2.0));
        let k4 = f(&add(&s0, &k3, h));
        let mut d = [0.0; 3];
        for i in 0..3 {
            d[i] = (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) / 6.0;
        }
        self.state = add(&s0, &d, h);
    }
}

fn jerk(g: &[f64; 3], s: &ReferenceState, command: f64, hedge: f64) -> f64 {
    g[0] * (command - s.y) - g[1] * s.y_dot - g[2] * s.y_ddot - hedge
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_step_settles_on_the_command_with_the_designed_overshoot_free_response() {
        let d = DesiredDynamics {
            pole: 6.0,
            zeta: 0.9,
            omega: 4.0,
        };
        let mut m = ReferenceModel::new(&d);
        let mut peak: f64 = 0.0;
        for _ in 0..250 {
            m.advance(0.1, 0.0, 0.02);
            peak = peak.max(m.state().y);
        }
        assert!((m.state().y - 0.1).abs() < 1e-6);
        assert!(peak < 0.1 * 1.01, "overshoot {peak}");
    }

    #[test]
    fn a_hedge_holds_the_reference_back() {
        let d = DesiredDynamics {
            pole: 6.0,
            zeta: 0.9,
            omega: 4.0,
        };
        let (mut free, mut hedged) = (ReferenceModel::new(&d), ReferenceModel::new(&d));
        for _ in 0..25 {
            free.advance(0.1, 0.0, 0.02);
            hedged.advance(0.1, 2.0, 0.02);
        }
        assert!(hedged.state().y < free.state().y);
    }
}
