//! The nominal servo models of thesis 2.4.7 (S9402 on the cyclic and collective, S9450 on the
//! tail rotor), run on the commanded control deltas so that the networks see the deflections
//! the rotor gets rather than the commands, which lead them by about 50 ms. The servo data are
//! the plant's published hardware (the `xcell::servo` models). The throttle has no servo: it
//! is delayed by one step, since the channels sampled at t_k were computed with the throttle
//! held over the step before.

use xcell::servo::{S9402, S9450, SERVO_STATES, Servo};
use xcell::yaw_gyro::YawGyro;

use crate::signals::FIRST_CONTROL;

/// Runge-Kutta substeps per communication step.
const SUBSTEPS: usize = 5;

/// The four servo filters and their states, and the throttle in effect.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ServoFilters {
    states: [[f64; SERVO_STATES]; 4],
    /// The throttle command of the previous step: the one the sampled channels were
    /// computed with (the new command acts from this instant on).
    throttle: f64,
    /// The heading-lock gyro between pedal and tail servo, when modelled, and its integrator.
    gyro: Option<YawGyro>,
    gyro_state: f64,
    /// Whether the first sample was seen (the filters start at rest on it).
    started: bool,
}

/// The servo of each filtered control: lon, lat, col, ped.
const SERVOS: [Servo; 4] = [S9402, S9402, S9402, S9450];

impl Default for ServoFilters {
    fn default() -> Self {
        Self {
            states: [[0.0; SERVO_STATES]; 4],
            throttle: 0.0,
            gyro: None,
            gyro_state: 0.0,
            started: false,
        }
    }
}

impl ServoFilters {
    /// Filters that also model the heading-lock gyro: the tail servo is driven by the gyro's
    /// output for the pedal and the sampled yaw rate (held over the step), so the pedal input
    /// the networks see is the tail rotor pitch perturbation.
    pub fn with_gyro(gyro: YawGyro) -> Self {
        Self {
            gyro: Some(gyro),
            ..Self::default()
        }
    }

    /// Replaces the four servo-driven controls of `sample` (in place) by the modelled servo
    /// outputs at this instant, then advances the filters over `h` seconds with the commands
    /// held, as the plant's servos see them.
    pub fn apply(&mut self, sample: &mut [f64], h: f64) {
        let yaw_rate = sample[crate::signals::R];
        if !self.started {
            // At rest on the first commands: a command held before the first sample is no
            // step the rotor sees.
            for (k, servo) in SERVOS.iter().enumerate() {
                let mut command = sample[FIRST_CONTROL + k];
                if k == 3
                    && let Some(gyro) = &self.gyro
                {
                    command = gyro.output(command, yaw_rate, self.gyro_state).0;
                }
                self.states[k] = servo.steady_state(command);
            }
            self.throttle = sample[FIRST_CONTROL + 4];
            self.started = true;
        }
        for (k, servo) in SERVOS.iter().enumerate() {
            let mut command = sample[FIRST_CONTROL + k];
            if k == 3
                && let Some(gyro) = &self.gyro
            {
                let (tail, rate) = gyro.output(command, yaw_rate, self.gyro_state);
                command = tail;
                self.gyro_state += h * rate;
            }
            sample[FIRST_CONTROL + k] = servo.output(&self.states[k]);
            advance(servo, &mut self.states[k], command, h);
        }
        let throttle = FIRST_CONTROL + 4;
        std::mem::swap(&mut sample[throttle], &mut self.throttle);
    }
}

/// Classical RK4 over `h` with the command held.
fn advance(servo: &Servo, x: &mut [f64; SERVO_STATES], command: f64, h: f64) {
    let dt = h / SUBSTEPS as f64;
    let rates = |x: &[f64; SERVO_STATES]| {
        let mut d = [0.0; SERVO_STATES];
        servo.rates(x, command, &mut d);
        d
    };
    for _ in 0..SUBSTEPS {
        let k1 = rates(x);
        let k2 = rates(&add(x, &k1, dt / 2.0));
        let k3 = rates(&add(x, &k2, dt / 2.0));
        let k4 = rates(&add(x, &k3, dt));
        for i in 0..SERVO_STATES {
            x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
}

fn add(x: &[f64; SERVO_STATES], k: &[f64; SERVO_STATES], s: f64) -> [f64; SERVO_STATES] {
    let mut y = *x;
    for i in 0..SERVO_STATES {
        y[i] += s * k[i];
    }
    y
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_command_is_reached_and_the_output_lags_it() {
        let mut f = ServoFilters::default();
        let mut out = Vec::new();
        for k in 0..100 {
            let mut s = [0.0; crate::signals::N_INPUTS];
            s[FIRST_CONTROL] = if k < 5 { 0.0 } else { 0.01 };
            s[FIRST_CONTROL + 4] = if k < 5 { 0.0 } else { 0.2 };
            f.apply(&mut s, 0.02);
            out.push((s[FIRST_CONTROL], s[FIRST_CONTROL + 4]));
        }
        assert_eq!(
            out[5],
            (0.0, 0.0),
            "no feedthrough at the step's first instant"
        );
        assert_eq!(out[6].1, 0.2, "the throttle one step late");
        assert!(
            out[6].0 > 0.0 && out[6].0 < 0.005,
            "the servo lags: {}",
            out[6].0
        );
        assert!((out[99].0 - 0.01).abs() < 1e-9, "{}", out[99].0);
    }
}
