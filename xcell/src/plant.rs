//! The simulated helicopter: trimmed at construction, integrated by fixed-step RK4, with
//! turbulence, sensor noise and faults. This is the Rust API the FMU wraps.

use serde::{Deserialize, Serialize};

use crate::delay::CyclicDelay;
use crate::dynamics::{Airframe, Helicopter};
use crate::frames::{apply, earth_to_body};
use crate::linearize::{Derivative, ReducedModel, linearize_reduced};
use crate::params::Params;
use crate::rng::Gaussian;
use crate::sensors::{N_SENSED, NoiseDraw, NoiseScales, SUSPENSION_STATES, suspension_rates};
use crate::state::*;
use crate::trim::{TrimError, TrimPoint, trim};
use crate::turbulence::{Dryden, TURBULENCE_STATES, TurbulenceOutput};
use crate::yaw_gyro::YawGyro;

/// Everything that configures a flight besides the vehicle data.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlantConfig {
    /// Forward speed of the trim (m/s).
    pub trim_speed: f64,
    /// Altitude above ground (m): the start position and the turbulence scale lengths.
    pub altitude: f64,
    /// Wind speed at 6 m, W20 (m/s): 0 calm, 7.6 light, 15.3 moderate, 22.9 severe.
    pub turbulence_w20: f64,
    /// Least mean speed of the frozen-field turbulence model (m/s); hover uses this.
    pub turbulence_v_min: f64,
    /// Sensor noise fraction (0.05 in the thesis's noisy case).
    pub sensor_noise: f64,
    /// Seed of turbulence and sensor noise.
    pub seed: u64,
    /// Largest RK4 step inside a communication step (s).
    pub integration_step: f64,
    /// Whether the rate gyros sit on the resonant avionics suspension.
    pub imu_suspension: bool,
    /// Noise reference magnitudes.
    pub noise_scales: NoiseScales,
}

impl Default for PlantConfig {
    fn default() -> Self {
        Self {
            trim_speed: 0.0,
            altitude: 30.0,
            turbulence_w20: 0.0,
            turbulence_v_min: 5.0,
            sensor_noise: 0.0,
            seed: 1,
            integration_step: 0.004,
            imu_suspension: false,
            noise_scales: NoiseScales::default(),
        }
    }
}

/// Why a step could not be taken; the plant keeps the state from before the step.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StepError {
    /// A state became NaN or infinite.
    #[error("state {name} became {value} at t = {time:.4} s (inputs out of the model's range?)")]
    NonFinite {
        /// State name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// Time (s).
        time: f64,
    },
    /// The pitch attitude reached the Euler-angle singularity.
    #[error(
        "pitch attitude {theta_deg:.1} deg at t = {time:.4} s reaches the Euler-angle singularity (|theta| >= 85 deg)"
    )]
    EulerSingularity {
        /// θ (deg).
        theta_deg: f64,
        /// Time (s).
        time: f64,
    },
    /// The rotor slowed below the model's validity.
    #[error(
        "rotor speed {omega:.1} rad/s at t = {time:.4} s is below 30% of nominal: the rotor has stalled"
    )]
    RotorStall {
        /// Ω (rad/s).
        omega: f64,
        /// Time (s).
        time: f64,
    },
}

/// What the plant publishes at a communication point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    /// Sensed signals (noise and suspension applied), order of [`crate::sensors::SENSED`].
    pub sensed: [f64; N_SENSED],
    /// Noise-free values of the same signals.
    pub truth: [f64; N_SENSED],
    /// Forces, moments and rotor data.
    pub airframe: Airframe,
    /// Actuator positions at the rotor (servo outputs, governed throttle).
    pub actuators: Actuators,
    /// Gust velocities in body axes (m/s).
    pub gust: [f64; 3],
}

/// Total number of integrated states in co-simulation.
const N_ALL: usize = N_PLANT + TURBULENCE_STATES + SUSPENSION_STATES;

/// The simulated X-Cell .60.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Plant {
    heli: Helicopter,
    config: PlantConfig,
    trim: TrimPoint,
    reference: ReducedModel,
    derivatives: Vec<Derivative>,
    /// The faults of the trim (those `derivatives` were linearized with).
    trimmed_faults: Faults,
    /// The derivatives in effect under `in_effect_faults` ([`crate::fault_effects`]).
    in_effect: Vec<Derivative>,
    /// The faults `in_effect` was computed for.
    in_effect_faults: Faults,
    x: PlantState,
    turbulence: [f64; TURBULENCE_STATES],
    suspension: [f64; SUSPENSION_STATES],
    /// Control perturbations about trim.
    pub controls: Controls,
    /// Fault multipliers.
    pub faults: Faults,
    /// Steady wind in north-east-down axes (m/s), added to the turbulence.
    pub wind_ned: [f64; 3],
    /// Transport delay of the cyclic inputs (Co-Simulation), with their history.
    pub cyclic_delay: CyclicDelay,
    dryden: Dryden,
    gust_noise: [Gaussian; 3],
    sensor_rng: Gaussian,
    noise: NoiseDraw,
    time: f64,
    outputs: Outputs,
}

impl ReducedModel {
    fn empty() -> Self {
        Self {
            a: nalgebra::SMatrix::zeros(),
            b: nalgebra::SMatrix::zeros(),
        }
    }
}

// serde for the reference model: it is recomputed from the trim, never needed bit-exact
// from a state, but a plant must be serializable as a whole.
impl Serialize for ReducedModel {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        (self.a.as_slice(), self.b.as_slice()).serialize(s)
    }
}

impl<'de> Deserialize<'de> for ReducedModel {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let (a, b): (Vec<f64>, Vec<f64>) = Deserialize::deserialize(d)?;
        let mut m = Self::empty();
        if a.len() != m.a.len() || b.len() != m.b.len() {
            return Err(serde::de::Error::custom("reduced model of the wrong size"));
        }
        m.a.as_mut_slice().copy_from_slice(&a);
        m.b.as_mut_slice().copy_from_slice(&b);
        Ok(m)
    }
}

impl Plant {
    /// Trims the helicopter for `config` and sets it at the trim point at t = 0.
    pub fn new(
        params: Params,
        gyro: YawGyro,
        config: PlantConfig,
        faults: Faults,
    ) -> Result<Self, TrimError> {
        let trim = trim(&params, config.trim_speed, &faults)?;
        let heli = Helicopter {
            params,
            gyro,
            trim: trim.actuators,
        };
        let reference = linearize_reduced(&heli, &trim, &faults);
        let derivatives = reference.derivatives(heli.gyro.kp);
        let x = trim.plant_state(&heli.params, config.altitude);
        let v0 = config.trim_speed.max(config.turbulence_v_min).max(0.1);
        let dryden = Dryden::new(
            config.turbulence_w20,
            config.altitude,
            v0,
            2.0 * heli.params.R_mr,
        );
        let seed = config.seed;
        let mut gust_noise = [
            Gaussian::new(seed, 1),
            Gaussian::new(seed, 2),
            Gaussian::new(seed, 3),
        ];
        let turbulence = dryden.stationary_state(&mut gust_noise);
        let mut plant = Self {
            heli,
            config,
            trim,
            reference,
            trimmed_faults: faults,
            in_effect: derivatives.clone(),
            in_effect_faults: faults,
            derivatives,
            x,
            turbulence,
            suspension: [0.0; SUSPENSION_STATES],
            controls: Controls::default(),
            faults,
            wind_ned: [0.0; 3],
            cyclic_delay: CyclicDelay::default(),
            dryden,
            gust_noise,
            sensor_rng: Gaussian::new(seed, 4),
            noise: NoiseDraw::zero(),
            time: 0.0,
            outputs: Outputs {
                sensed: [0.0; N_SENSED],
                truth: [0.0; N_SENSED],
                airframe: Airframe::default(),
                actuators: Actuators::default(),
                gust: [0.0; 3],
            },
        };
        // The suspension filters start at rest on the trim rates (all zero).
        plant.sample_sensors();
        plant.refresh_outputs(true);
        Ok(plant)
    }

    /// The vehicle (parameters, gyro, trim actuators).
    pub fn helicopter(&self) -> &Helicopter {
        &self.heli
    }

    /// The configuration the plant was built with.
    pub fn config(&self) -> &PlantConfig {
        &self.config
    }

    /// The trim point.
    pub fn trim_point(&self) -> &TrimPoint {
        &self.trim
    }

    /// The reduced linear model at trim.
    pub fn reference_model(&self) -> &ReducedModel {
        &self.reference
    }

    /// The derivatives in effect now: the trim point's reference derivatives with the exact
    /// effect of the faults now in force ([`crate::fault_effects`]: a lost half of the
    /// lateral cyclic's effectiveness halves B_lat, a softer hub lowers L_b1 and M_a1).
    /// Equal to [`Self::reference_derivatives`] while the faults are those of the trim.
    pub fn derivatives_in_effect(&mut self) -> &[Derivative] {
        if self.in_effect_faults != self.faults {
            self.in_effect = crate::fault_effects::in_effect(
                &self.derivatives,
                &self.heli.params,
                &self.trimmed_faults,
                &self.faults,
                self.heli.gyro.kp,
            );
            self.in_effect_faults = self.faults;
        }
        &self.in_effect
    }

    /// The reference derivatives at trim, with the faults of the trim.
    pub fn reference_derivatives(&self) -> &[Derivative] {
        &self.derivatives
    }

    /// The plant state vector.
    pub fn state(&self) -> &PlantState {
        &self.x
    }

    /// The simulated time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The outputs at the last communication point.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// Replaces the plant state and time (Model Exchange); outputs are noise-free.
    pub fn set_state(&mut self, x: &PlantState, time: f64) {
        self.x = *x;
        self.time = time;
        self.refresh_outputs(false);
    }

    /// Sets the time without changing the state (Model Exchange).
    pub fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    /// The control perturbations the rotor sees at `time`: those set, with the cyclic
    /// delayed by [`Plant::cyclic_delay`].
    fn controls_at(&self, time: f64) -> Controls {
        if !self.cyclic_delay.active() {
            return self.controls;
        }
        let [lon, lat] = self
            .cyclic_delay
            .at(time, [self.controls.lon, self.controls.lat]);
        Controls {
            lon,
            lat,
            ..self.controls
        }
    }

    /// Draws the sensor noise of a new sampling instant (when the sensors are noisy).
    fn sample_sensors(&mut self) {
        if self.config.sensor_noise > 0.0 {
            self.noise = NoiseDraw::draw(&mut self.sensor_rng);
        }
    }

    /// Recomputes the outputs from the current state and inputs, with or without the noise
    /// of the current sampling instant (re-reading never draws new noise).
    pub fn refresh_outputs(&mut self, with_noise: bool) {
        let turbulence = self.active_turbulence(&self.turbulence);
        let wind = self.wind(&self.x, &turbulence);
        let mut dx = [0.0; N_PLANT];
        let controls = self.controls_at(self.time);
        let af = self
            .heli
            .derivatives(&self.x, &controls, &self.faults, &wind, &mut dx);
        let chain = self.heli.actuator_chain(&self.x, &controls, &self.faults);
        let x = &self.x;
        let truth = [
            x[U], x[V], x[W], x[PHI], x[THETA], x[PSI], x[P], x[Q], x[R], x[A1], x[B1], dx[U],
            dx[V], dx[W], dx[P], dx[Q], dx[R], dx[A1], dx[B1],
        ];
        let mut sensed = truth;
        if with_noise {
            if self.config.imu_suspension {
                sensed[6] = self.suspension[0];
                sensed[7] = self.suspension[2];
                sensed[8] = self.suspension[4];
            }
            let scales = self.config.noise_scales.per_signal();
            sensed = self.noise.apply(&sensed, self.config.sensor_noise, &scales);
        }
        self.outputs = Outputs {
            sensed,
            truth,
            airframe: af,
            actuators: chain.actuators,
            gust: turbulence.gust,
        };
    }

    fn active_turbulence(&self, states: &[f64]) -> TurbulenceOutput {
        if self.dryden.is_calm() {
            TurbulenceOutput::default()
        } else {
            self.dryden.output(states)
        }
    }

    /// The wind in body axes at state `x`: steady wind rotated into the body plus gusts.
    fn wind(&self, x: &PlantState, t: &TurbulenceOutput) -> Wind {
        let l_bi = earth_to_body(x[PHI], x[THETA], x[PSI]);
        let steady = apply(&l_bi, self.wind_ned);
        Wind {
            body: [
                steady[0] + t.gust[0],
                steady[1] + t.gust[1],
                steady[2] + t.gust[2],
            ],
            q_g: t.q_g,
            r_g: t.r_g,
        }
    }

    /// ẋ of the plant alone (Model Exchange: no turbulence, steady wind only).
    pub fn plant_derivatives(&self, dx: &mut PlantState) -> Airframe {
        let wind = self.wind(&self.x, &TurbulenceOutput::default());
        self.heli
            .derivatives(&self.x, &self.controls, &self.faults, &wind, dx)
    }

    fn all_rates(&self, y: &[f64; N_ALL], c: &Controls, eta: [f64; 3], dy: &mut [f64; N_ALL]) {
        let mut x = [0.0; N_PLANT];
        x.copy_from_slice(&y[..N_PLANT]);
        let turb = &y[N_PLANT..N_PLANT + TURBULENCE_STATES];
        let gusts = self.active_turbulence(turb);
        let wind = self.wind(&x, &gusts);
        let mut dx = [0.0; N_PLANT];
        self.heli.derivatives(&x, c, &self.faults, &wind, &mut dx);
        dy[..N_PLANT].copy_from_slice(&dx);
        if self.dryden.is_calm() {
            dy[N_PLANT..N_PLANT + TURBULENCE_STATES].fill(0.0);
        } else {
            self.dryden
                .rates(turb, eta, &mut dy[N_PLANT..N_PLANT + TURBULENCE_STATES]);
        }
        let s0 = N_PLANT + TURBULENCE_STATES;
        if self.config.imu_suspension {
            suspension_rates(
                &self.heli.params,
                &y[s0..],
                [x[P], x[Q], x[R]],
                &mut dy[s0..],
            );
        } else {
            dy[s0..].fill(0.0);
        }
    }

    fn rk4(&self, y: &mut [f64; N_ALL], c: &Controls, eta: [f64; 3], h: f64) {
        let mut k1 = [0.0; N_ALL];
        let mut k2 = [0.0; N_ALL];
        let mut k3 = [0.0; N_ALL];
        let mut k4 = [0.0; N_ALL];
        let mut tmp = [0.0; N_ALL];
        self.all_rates(y, c, eta, &mut k1);
        for i in 0..N_ALL {
            tmp[i] = y[i] + 0.5 * h * k1[i];
        }
        self.all_rates(&tmp, c, eta, &mut k2);
        for i in 0..N_ALL {
            tmp[i] = y[i] + 0.5 * h * k2[i];
        }
        self.all_rates(&tmp, c, eta, &mut k3);
        for i in 0..N_ALL {
            tmp[i] = y[i] + h * k3[i];
        }
        self.all_rates(&tmp, c, eta, &mut k4);
        for i in 0..N_ALL {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }

    fn check(&self, y: &[f64; N_ALL], time: f64) -> Result<(), StepError> {
        if let Some(i) = y.iter().position(|v| !v.is_finite()) {
            let name = if i < N_PLANT {
                STATE_NAMES[i]
            } else if i < N_PLANT + TURBULENCE_STATES {
                "turbulence filter"
            } else {
                "avionics suspension"
            };
            return Err(StepError::NonFinite {
                name,
                value: y[i],
                time,
            });
        }
        if y[THETA].abs() >= 85f64.to_radians() {
            return Err(StepError::EulerSingularity {
                theta_deg: y[THETA].to_degrees(),
                time,
            });
        }
        if y[OMEGA] < 0.3 * self.heli.params.Omega_nom {
            return Err(StepError::RotorStall {
                omega: y[OMEGA],
                time,
            });
        }
        Ok(())
    }

    /// Advances the plant by `h` seconds in equal RK4 steps no longer than the configured
    /// integration step, then samples the sensors. On error nothing changes.
    pub fn step(&mut self, h: f64) -> Result<(), StepError> {
        // A master's step is n h_int up to rounding ((n+1) h - n h is not h in floating
        // point): allow for it rather than add an extra tiny substep.
        let n = (h / self.config.integration_step * (1.0 - 1e-9))
            .ceil()
            .max(1.0) as usize;
        let dt = h / n as f64;
        let mut y = [0.0; N_ALL];
        y[..N_PLANT].copy_from_slice(&self.x);
        y[N_PLANT..N_PLANT + TURBULENCE_STATES].copy_from_slice(&self.turbulence);
        y[N_PLANT + TURBULENCE_STATES..].copy_from_slice(&self.suspension);
        let noise_backup = self.gust_noise.clone();
        let delay_backup = self.cyclic_delay.clone();
        // Always recorded, so that a delay set during a run has the inputs before it.
        self.cyclic_delay
            .record(self.time, [self.controls.lon, self.controls.lat]);
        let calm = self.dryden.is_calm();
        let scale = (std::f64::consts::PI / dt).sqrt();
        for k in 0..n {
            let eta = if calm {
                [0.0; 3]
            } else {
                [
                    self.gust_noise[0].sample() * scale,
                    self.gust_noise[1].sample() * scale,
                    self.gust_noise[2].sample() * scale,
                ]
            };
            let controls = self.controls_at(self.time + k as f64 * dt);
            self.rk4(&mut y, &controls, eta, dt);
            if let Err(e) = self.check(&y, self.time + (k + 1) as f64 * dt) {
                self.gust_noise = noise_backup;
                self.cyclic_delay = delay_backup;
                return Err(e);
            }
        }
        self.x.copy_from_slice(&y[..N_PLANT]);
        self.turbulence
            .copy_from_slice(&y[N_PLANT..N_PLANT + TURBULENCE_STATES]);
        self.suspension
            .copy_from_slice(&y[N_PLANT + TURBULENCE_STATES..]);
        self.time += h;
        self.sample_sensors();
        self.refresh_outputs(true);
        Ok(())
    }
}
